//! The one font of every figure: DejaVu Sans, shipped in `assets/fonts/` with its licence,
//! named in each SVG and embedded in each PDF, so that text measures and renders the same
//! on every machine.
//!
//! Label widths come from the font's own advance widths (read with `ttf-parser`), not from
//! a count of bytes or characters: the legend box and the margins fit the text a renderer
//! draws. Tested by the doctests here and by `tests/figures.rs` (the legends of the
//! committed figures hold their text).

use std::sync::OnceLock;

/// The font file, as shipped (the export embeds it in PDFs and renders PNGs with it).
pub const FONT_BYTES: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// The family named in every SVG: the shipped font first, generic sans-serif after.
pub const FONT_FAMILY: &str = "DejaVu Sans, sans-serif";

/// The font's advance widths in em, per character, read once.
struct Metrics {
    face: ttf_parser::Face<'static>,
    units_per_em: f64,
}

fn metrics() -> Option<&'static Metrics> {
    static METRICS: OnceLock<Option<Metrics>> = OnceLock::new();
    METRICS
        .get_or_init(|| {
            let face = ttf_parser::Face::parse(FONT_BYTES, 0).ok()?;
            let units_per_em = f64::from(face.units_per_em());
            Some(Metrics { face, units_per_em })
        })
        .as_ref()
}

/// The advance width of `text` set at `size` (any unit; the width is in the same unit),
/// from the shipped font; a character the font lacks counts as the width of `0`.
///
/// ```
/// use granshear::report::figure::font::advance;
/// let (i, m) = (advance("i", 10.0), advance("m", 10.0));
/// assert!(i > 2.0 && i < 3.5 && m > 9.0 && m < 10.5); // DejaVu Sans: 0.278 em, 0.974 em
/// assert_eq!(advance("ab", 7.0), advance("a", 7.0) + advance("b", 7.0));
/// ```
pub fn advance(text: &str, size: f64) -> f64 {
    let Some(m) = metrics() else {
        // The shipped font is compiled in; this only guards a corrupt build.
        return 0.6 * size * text.chars().count() as f64;
    };
    let fallback = m.face.glyph_index('0');
    text.chars()
        .map(|c| {
            let glyph = m.face.glyph_index(c).or(fallback);
            glyph.and_then(|g| m.face.glyph_hor_advance(g)).map_or(0.6 * m.units_per_em, f64::from)
        })
        .sum::<f64>()
        * size
        / m.units_per_em
}
