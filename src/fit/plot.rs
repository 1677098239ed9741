//! The figure of `granshear fit --plot`: data (markers) and best fit (line) on the left,
//! residuals data − fit on the right, drawn with plotters' SVG backend.
//!
//! It does not use [`crate::report::figure`], whose series are all drawn as lines: data
//! points need markers, and residuals a zero line.

use crate::error::{Error, Result};
use plotters::prelude::*;

/// What the two panels show.
///
/// ```
/// use granshear::fit::plot::{two_panels, FitFigure};
/// let f = FitFigure { title: "t".into(), x_label: "x".into(), y_label: "y".into(),
///     data: vec![(0.0, 1.0), (1.0, 2.1)], fit: vec![(0.0, 1.0), (1.0, 2.0)],
///     residuals: vec![(0.0, 0.0), (1.0, 0.1)] };
/// assert!(two_panels(&f)?.starts_with("<svg"));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FitFigure {
    /// The title over both panels.
    pub title: String,
    /// The x-axis label.
    pub x_label: String,
    /// The fitted quantity's label.
    pub y_label: String,
    /// The data points.
    pub data: Vec<(f64, f64)>,
    /// The best-fit curve.
    pub fit: Vec<(f64, f64)>,
    /// Data − fit at the data points.
    pub residuals: Vec<(f64, f64)>,
}

fn span(values: impl Iterator<Item = f64>) -> Result<(f64, f64)> {
    let (low, high) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !(low.is_finite() && high.is_finite()) {
        return Err(Error::NoSolution("the fit figure has no finite points".to_string()));
    }
    let pad = if high > low { 0.05 * (high - low) } else { 0.5 * low.abs().max(1e-12) };
    Ok((low - pad, high + pad))
}

/// The SVG of a [`FitFigure`], 1280 × 480 px.
pub fn two_panels(figure: &FitFigure) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1280, 480)).into_drawing_area();
        draw(&root, figure).map_err(|e| Error::NoSolution(format!("drawing the fit: {e}")))?;
        root.present().map_err(|e| Error::NoSolution(format!("drawing the fit: {e}")))?;
    }
    Ok(svg)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn draw(root: &Area, f: &FitFigure) -> std::result::Result<(), Box<dyn std::error::Error>> {
    root.fill(&WHITE)?;
    let titled = root.titled(&f.title, ("sans-serif", 18))?;
    let (left, right) = titled.split_horizontally(640);
    let blue = RGBColor(31, 119, 180);
    let red = RGBColor(214, 39, 40);
    let (x0, x1) = span(f.data.iter().chain(&f.fit).map(|p| p.0))?;
    let (y0, y1) = span(f.data.iter().chain(&f.fit).map(|p| p.1))?;
    let mut chart = ChartBuilder::on(&left)
        .margin(14)
        .x_label_area_size(46)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart.configure_mesh().x_desc(f.x_label.as_str()).y_desc(f.y_label.as_str()).draw()?;
    chart
        .draw_series(f.data.iter().map(|&(x, y)| Circle::new((x, y), 3, blue.filled())))?
        .label("data")
        .legend(move |(x, y)| Circle::new((x + 10, y), 3, blue.filled()));
    chart
        .draw_series(LineSeries::new(f.fit.iter().copied(), red.stroke_width(2)))?
        .label("best fit")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], red.stroke_width(2)));
    chart.configure_series_labels().background_style(WHITE.mix(0.9)).border_style(BLACK).draw()?;

    let (r0, r1) = span(f.residuals.iter().map(|p| p.1).chain([0.0]))?;
    let mut chart = ChartBuilder::on(&right)
        .margin(14)
        .x_label_area_size(46)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, r0..r1)?;
    chart.configure_mesh().x_desc(f.x_label.as_str()).y_desc("data − fit").draw()?;
    chart.draw_series(LineSeries::new([(x0, 0.0), (x1, 0.0)], BLACK.stroke_width(1)))?;
    chart.draw_series(f.residuals.iter().map(|&(x, y)| Circle::new((x, y), 3, blue.filled())))?;
    Ok(())
}
