//! What the fuzz targets share: reading a number slot of the input bytes.

/// The slot of 9 bytes at `start`: its selector byte, the raw 64 bits of the next 8, and
/// those bits as a fraction in [0, 1) (missing bytes read as 0).
pub fn slot(data: &[u8], start: usize) -> (u8, u64, f64) {
    let byte = |i: usize| data.get(start + i).copied().unwrap_or(0);
    let mut bits = [0u8; 8];
    for (i, b) in bits.iter_mut().enumerate() {
        *b = byte(i + 1);
    }
    let raw = u64::from_le_bytes(bits);
    (byte(0), raw, (raw >> 11) as f64 / (1u64 << 53) as f64)
}
