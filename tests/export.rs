//! PDF and PNG export produce valid files of the figure's print size: `granshear scene
//! --format svg,pdf,png` writes all three; the PDF is vector with its font embedded and a
//! page of the declared size; the PNG is at 600 dpi of the print width. (Valid, not
//! byte-identical: only SVG and CSV are committed under reports/.)
#![cfg(feature = "cli")]

use granshear::report::figure::{export, Figure, Format, Panel, Series};
use std::process::Command;

fn figure() -> Figure {
    let curve = Series::new(
        "V_{heap}/V(0)",
        (0..50).map(|i| (f64::from(i) / 10.0, (-f64::from(i) / 10.0).exp())).collect(),
    );
    Figure::new("t", vec![Panel::new("z/L(θ)", "V/V(0)", vec![curve]).log_y()])
}

/// The PNG's width and height from its IHDR chunk.
fn png_size(png: &[u8]) -> (u32, u32) {
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n") && &png[12..16] == b"IHDR");
    let be = |i: usize| u32::from_be_bytes([png[i], png[i + 1], png[i + 2], png[i + 3]]);
    (be(16), be(20))
}

/// The page's MediaBox of a one-page PDF, in pt.
fn media_box(pdf: &[u8]) -> Vec<f64> {
    let text = String::from_utf8_lossy(pdf);
    let at = text.find("/MediaBox [").expect("a MediaBox") + 11;
    text[at..at + text[at..].find(']').unwrap()].split_whitespace().map(|v| v.parse().unwrap()).collect()
}

#[test]
fn pdf_is_vector_with_the_font_embedded_at_print_size() {
    let pdf = figure().render(Format::Pdf).unwrap();
    assert!(pdf.starts_with(b"%PDF-") && pdf.trim_ascii_end().ends_with(b"%%EOF"));
    assert!(pdf.windows(9).any(|w| w == b"/FontFile"), "the font is embedded");
    assert!(!pdf.windows(7).any(|w| w == b"/Image"), "no raster image inside");
    let b = media_box(&pdf);
    assert!((b[2] - b[0] - 8.5 / 2.54 * 72.0).abs() < 0.5, "{b:?}");
}

#[test]
fn png_is_600_dpi_at_print_width() {
    let png = figure().render(Format::Png).unwrap();
    let (w, h) = png_size(&png);
    assert_eq!(w, (8.5 / 2.54 * 600.0f64).round() as u32);
    assert!(h > w / 2 && h < w);
    assert!(export::png(&figure().to_svg().unwrap(), 10.0).is_err(), "dpi out of range");
}

#[test]
fn scene_writes_every_format_asked_for() {
    let out = std::env::temp_dir().join(format!("granshear-export-{}", std::process::id()));
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/reports/scenes/fig2-heap-profiles.toml");
    let run = Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["scene", scene, "--out", out.to_str().unwrap(), "--format", "svg,pdf,png"])
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    for ext in ["svg", "pdf", "png", "csv", "json"] {
        let file = out.join(format!("fig2-heap-profiles.{ext}"));
        assert!(std::fs::metadata(&file).map(|m| m.len() > 100).unwrap_or(false), "{}", file.display());
    }
    assert!(png_size(&std::fs::read(out.join("fig2-heap-profiles.png")).unwrap()).0 >= 2000);
    let bad = Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["scene", scene, "--out", out.to_str().unwrap(), "--format", "jpg"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("svg, pdf, png"));
    let _ = std::fs::remove_dir_all(&out);
}
