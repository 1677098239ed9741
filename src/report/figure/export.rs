//! A figure's SVG as PDF (vector, its font embedded, by `svg2pdf`) or PNG (by `resvg`, at a
//! resolution given in dots per inch of the print size), for a LaTeX author and a slide.
//!
//! Both read the SVG the figure writer made, with the shipped font ([`super::font`]) as the
//! only font, so the text renders the same on a fresh machine as here and the PDF carries
//! it. Built with the `export` feature (on in the default build; the lean library leaves
//! it out). Tested by the doctests here and by `tests/export.rs`, which checks that the PDF
//! and the PNG are valid files of the declared size.

use super::font::FONT_BYTES;
use crate::error::{Error, Result};
use std::sync::Arc;

/// The resolution of a PNG export, dots per inch at print size.
pub const PNG_DPI: f64 = 600.0;

fn failed(what: &str, message: impl std::fmt::Display) -> Error {
    Error::Render { what: what.to_string(), message: message.to_string() }
}

/// The SVG as a one-page PDF of its print size, vector, with the font embedded (subset).
///
/// ```
/// use granshear::report::figure::{export, Figure, Panel, Series};
/// let svg = Figure::new("t", vec![Panel::new("x", "y", vec![Series::new("V", vec![(0.0, 1.0), (1.0, 2.0)])])]).to_svg()?;
/// let pdf = export::pdf(&svg)?;
/// assert!(pdf.starts_with(b"%PDF-") && pdf.windows(8).any(|w| w == b"FontFile"));
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn pdf(svg: &str) -> Result<Vec<u8>> {
    use svg2pdf::usvg;
    // Read physical units at 72 dpi, the PDF's own unit, so that 8.5 cm stays 8.5 cm.
    let mut options = usvg::Options { dpi: 72.0, ..usvg::Options::default() };
    let mut fonts = usvg::fontdb::Database::new();
    fonts.load_font_data(FONT_BYTES.to_vec());
    fonts.set_sans_serif_family("DejaVu Sans");
    options.fontdb = Arc::new(fonts);
    options.font_family = "DejaVu Sans".to_string();
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| failed("the SVG", e))?;
    svg2pdf::to_pdf(&tree, svg2pdf::ConversionOptions::default(), svg2pdf::PageOptions::default())
        .map_err(|e| failed("the PDF", e))
}

/// The SVG as a PNG of its print size at `dpi` dots per inch (white background).
///
/// ```
/// use granshear::report::figure::{export, Figure, Panel, Series};
/// let svg = Figure::new("t", vec![Panel::new("x", "y", vec![Series::new("V", vec![(0.0, 1.0), (1.0, 2.0)])])]).to_svg()?;
/// let png = export::png(&svg, 300.0)?;
/// assert!(png.starts_with(b"\x89PNG"));
/// let width = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
/// assert_eq!(width, (8.5 / 2.54 * 300.0f64).round() as u32); // 8.5 cm at 300 dpi
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn png(svg: &str, dpi: f64) -> Result<Vec<u8>> {
    use resvg::{tiny_skia, usvg};
    if !(dpi.is_finite() && (50.0..=2400.0).contains(&dpi)) {
        return Err(Error::InvalidInput { name: "dpi", reason: format!("{dpi} is outside [50, 2400]") });
    }
    let mut fonts = usvg::fontdb::Database::new();
    fonts.load_font_data(FONT_BYTES.to_vec());
    fonts.set_sans_serif_family("DejaVu Sans");
    let resolver = usvg::FontdbResolver::new(move || fonts);
    let resolvers = usvg::Resolvers { font: &resolver, ..usvg::Resolvers::default() };
    // usvg reads physical units at `dpi`, so the tree's size in px is the print size at it.
    let options =
        usvg::Options { dpi: dpi as f32, font_family: "DejaVu Sans".to_string(), ..usvg::Options::default() };
    let tree = usvg::Tree::from_str(svg, &options, &resolvers).map_err(|e| failed("the SVG", e))?;
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| failed("the PNG", "an empty image"))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::identity(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| failed("the PNG", e))
}
