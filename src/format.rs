//! Numbers as text for tables: the shortest decimal that reads back to the same `f64`.
//!
//! Rust's `{}` never uses an exponent (`4.9185e-19` prints as 36 characters) and `{:e}`
//! always does (`0.5` prints as `5e-1`); both print the shortest digits that round-trip.
//! [`shortest`] takes whichever text is shorter, so CSV cells stay short at any magnitude
//! and parse back bit for bit. Both the profile CSV (`numeric::flows::profile`) and the figure
//! CSV (`report::figure`) use it, and [`csv_text`], the one CSV writer (the `csv` crate); tested by its doctest and `tests/figures.rs` (round trip
//! of random bit patterns).
//!
//! [`suggest`] finds the names close to a mistyped one, for every unknown-name error.

pub mod suggest;

/// The shorter of `{v}` and `{v:e}`, both shortest round-trip: `0.5`, `1e-3`, `4.9185e-19`,
/// `100`, `1e20`.
///
/// ```
/// use granshear::format::shortest;
/// assert_eq!(shortest(0.5), "0.5");
/// assert_eq!(shortest(0.0), "0");
/// assert_eq!(shortest(1e20), "1e20");
/// assert_eq!(shortest(0.0000000000000000004918500705361256), "4.918500705361256e-19");
/// assert_eq!(shortest(-2.5e-7).parse::<f64>(), Ok(-2.5e-7));
/// ```
pub fn shortest(v: f64) -> String {
    let mut out = String::with_capacity(24);
    write_shortest(&mut out, v);
    out
}

/// Appends [`shortest`]`(v)` to `out` without allocating: the shortest round-trip digits,
/// laid out as plain decimal (as `{}` prints) unless the exponent form (`{:e}`) is shorter.
///
/// Why: a profile of 10⁶ points writes 6·10⁶ numbers, and two formatted `String`s per
/// number were most of the CSV's time. The digits come from `ryu` (the shortest
/// round-trip digits, as serde_json prints them, so a profile's CSV and JSON carry the
/// same digits), and both layouts are laid out from those digits and their decimal
/// exponent. Where two 17-digit strings are equally close (an exact tie, as for
/// 1658206780088562.25), ryu keeps the even last digit and Rust's formatter rounds up; both
/// read back to the same double. The unit test checks the result against `format!("{v}")`
/// and `format!("{v:e}")` on 4·10⁵ values: equal, or a tie of the same length that reads
/// back to the same bits.
///
/// ```
/// let mut line = String::from("z=");
/// granshear::format::write_shortest(&mut line, 1e-300);
/// assert_eq!(line, "z=1e-300");
/// ```
pub fn write_shortest(out: &mut String, v: f64) {
    use std::fmt::Write;
    if !v.is_finite() {
        let _ = write!(out, "{v}");
        return;
    }
    if v == 0.0 {
        out.push_str(if v.is_sign_negative() { "-0" } else { "0" });
        return;
    }
    let mut buffer = ryu::Buffer::new();
    let text = buffer.format_finite(v);
    let negative = text.starts_with('-');
    let (mantissa, exponent) = text.split_once('e').unwrap_or((text, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    // The significant digits (at most 17) and the power of ten of the first one.
    let mut digits = [0u8; 24];
    let mut count = 0usize;
    // Digits before the decimal point, less the leading zeros (before or after the point).
    let mut point_after: i32 = 0;
    let mut seen_point = false;
    let mut leading = true;
    for b in mantissa.bytes() {
        match b {
            b'.' => seen_point = true,
            b'0'..=b'9' => {
                if !seen_point {
                    point_after += 1;
                }
                if leading && b == b'0' {
                    // A leading zero moves the first significant digit one place right.
                    point_after -= 1;
                    continue;
                }
                leading = false;
                digits[count] = b;
                count += 1;
            }
            _ => {}
        }
    }
    while count > 1 && digits[count - 1] == b'0' {
        count -= 1;
    }
    let digits = std::str::from_utf8(&digits[..count]).unwrap_or("0");
    // The value is 0.d1d2… × 10^(point_after + exponent); the first digit's power is one less.
    let power = point_after + exponent - 1;
    let n = count as i32;
    let sign = i32::from(negative);
    let exponent_text_len = sign + n + i32::from(n > 1) + 1 + decimal_len(power);
    let plain_len = sign
        + if power >= 0 {
            if power + 1 >= n {
                power + 1
            } else {
                n + 1
            }
        } else {
            2 + (-power - 1) + n
        };
    if negative {
        out.push('-');
    }
    if exponent_text_len < plain_len {
        out.push_str(&digits[..1]);
        if n > 1 {
            out.push('.');
            out.push_str(&digits[1..]);
        }
        let _ = write!(out, "e{power}");
    } else if power >= 0 {
        let point = (power + 1) as usize;
        if point >= digits.len() {
            out.push_str(digits);
            out.extend(std::iter::repeat_n('0', point - digits.len()));
        } else {
            out.push_str(&digits[..point]);
            out.push('.');
            out.push_str(&digits[point..]);
        }
    } else {
        out.push_str("0.");
        out.extend(std::iter::repeat_n('0', (-power - 1) as usize));
        out.push_str(digits);
    }
}

/// The length of an exponent as `{:e}` prints it (`-7`, `20`).
fn decimal_len(power: i32) -> i32 {
    let magnitude = power.unsigned_abs();
    let digits = if magnitude == 0 { 1 } else { magnitude.ilog10() as i32 + 1 };
    digits + i32::from(power < 0)
}

/// At most `max` characters of `text`, on one line, with `…` where it was cut: how a
/// message echoes what a user typed without quoting a whole file back.
///
/// ```
/// assert_eq!(granshear::format::one_line_prefix("steep\nslope", 40), "steep slope");
/// assert_eq!(granshear::format::one_line_prefix("abcdef", 4), "abc…");
/// ```
pub fn one_line_prefix(text: &str, max: usize) -> String {
    let flat: String = text.split_whitespace().collect::<Vec<_>>().join(" ");
    if flat.chars().count() <= max {
        return flat;
    }
    let mut cut: String = flat.chars().take(max.saturating_sub(1)).collect();
    cut.push('…');
    cut
}

/// `v` rounded to `digits` significant digits, in the shorter of plain and exponent form
/// (`29.8`, `1e-7`, `1e308`): the degrees of an angle computed from radians
/// (`29.799999999999997`) print as the degrees the user typed.
///
/// ```
/// use granshear::format::rounded;
/// assert_eq!(rounded(29.799999999999997, 7), "29.8");
/// assert_eq!(rounded(1.0000000000000002e-7, 7), "1e-7");
/// assert_eq!(rounded(1e308, 7), "1e308");
/// assert_eq!(rounded(f64::INFINITY, 7), "inf");
/// ```
pub fn rounded(v: f64, digits: usize) -> String {
    let text = format!("{:.*e}", digits.max(1) - 1, v);
    shortest(text.parse().unwrap_or(v))
}

/// Rows of text cells as RFC 4180 CSV: a cell holding a comma, a quote or a line break is
/// quoted, quotes inside doubled. Rows are written as given (they may differ in length).
///
/// ```
/// let text = granshear::format::csv_text(&[vec!["a,b".to_string(), "1".to_string()]]);
/// assert_eq!(text, "\"a,b\",1\n");
/// ```
pub fn csv_text(rows: &[Vec<String>]) -> String {
    let mut writer = csv::WriterBuilder::new()
        .flexible(true)
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    for row in rows {
        // Writing to memory has no I/O to fail.
        writer.write_record(row).expect("a CSV record written to memory");
    }
    let bytes = writer.into_inner().map_err(|e| e.into_error()).expect("a CSV buffer in memory");
    // The cells are Rust strings, so the bytes are UTF-8.
    String::from_utf8(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::shortest;

    /// The two layouts Rust prints, the shorter chosen: what `write_shortest` must equal.
    fn by_formatting_twice(v: f64) -> String {
        let plain = format!("{v}");
        let exponent = format!("{v:e}");
        if exponent.len() < plain.len() {
            exponent
        } else {
            plain
        }
    }

    #[test]
    fn write_shortest_is_the_shorter_of_rusts_two_layouts() {
        // A fixed xorshift stream over every binade, plus round values and their neighbours.
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut values = vec![0.0, -0.0, 1.0, -1.0, 10.0, 100.0, 1e15, 1e16, 1e17, 1e-5, 1e-4, 0.1, 123456.0];
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let v = f64::from_bits(state);
            if v.is_finite() {
                values.push(v);
            }
            // And a value of ordinary size with few digits.
            values.push(((state % 20001) as f64 - 10000.0) * 10f64.powi((state % 41) as i32 - 20));
        }
        let mut ties = 0;
        for v in values {
            let (ours, rusts) = (shortest(v), by_formatting_twice(v));
            assert_eq!(ours.parse::<f64>().map(f64::to_bits), Ok(v.to_bits()), "{v:e}: {ours}");
            if ours != rusts {
                // An exact tie between two shortest strings: the same length, the same double.
                assert_eq!(ours.len(), rusts.len(), "{v:e}: {ours} vs {rusts}");
                ties += 1;
            }
        }
        assert!(ties < 100, "{ties} ties: more than ties explain");
    }

    #[test]
    fn numbers_round_trip_in_the_shorter_form() {
        for (x, want) in
            [(0.5, "0.5"), (1e-300, "1e-300"), (145.0833, "145.0833"), (1e20, "1e20"), (0.0, "0")]
        {
            assert_eq!(shortest(x), want);
        }
        for x in [std::f64::consts::PI * 1e-200, 1.0 / 3.0, 6.02e23, -2.5e-7, f64::MIN_POSITIVE] {
            assert_eq!(shortest(x).parse::<f64>().unwrap(), x);
        }
    }
}
