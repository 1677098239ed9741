//! Figures as data (panels of labelled series) and their SVG rendering with plotters.
//!
//! A figure is computed first and drawn second, so that the same numbers go to the SVG and
//! the CSV, and nothing is written before everything has been computed.

use crate::error::{Error, Result};
use plotters::prelude::*;
use std::fmt::Write as _;

/// One curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend entry.
    pub label: String,
    /// (x, y) points, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Drawn dashed (the paper's fits are dashed).
    pub dashed: bool,
}

/// One set of axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The x-axis label, with symbol and unit.
    pub x_label: String,
    /// The y-axis label, with symbol and unit.
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// The curves.
    pub series: Vec<Series>,
}

/// A titled row of panels.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The title drawn above the panels.
    pub title: String,
    /// The panels, left to right.
    pub panels: Vec<Panel>,
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

fn bounds(values: impl Iterator<Item = f64>, log: bool) -> Result<(f64, f64)> {
    let (low, high) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !(low.is_finite() && high.is_finite()) {
        return Err(Error::Render {
            what: "a panel".to_string(),
            message: "no finite points to draw".to_string(),
        });
    }
    if log {
        return Ok((low / 1.5, high * 1.5));
    }
    let pad = if high > low { 0.03 * (high - low) } else { 0.5 * low.abs().max(1.0) };
    Ok((low - pad, high + pad))
}

impl Figure {
    /// The figure as CSV in long form: `panel,series,x,y`, one row per point.
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Panel, Series};
    /// let f = Figure { title: "t".into(), panels: vec![Panel { x_label: "x".into(), y_label: "y".into(),
    ///     log_x: false, log_y: false,
    ///     series: vec![Series { label: "a".into(), points: vec![(0.0, 1.0)], dashed: false }] }] };
    /// assert_eq!(f.to_csv(), "panel,series,x,y\n1,a,0,1\n");
    /// ```
    pub fn to_csv(&self) -> String {
        let mut out = String::from("panel,series,x,y\n");
        for (i, panel) in self.panels.iter().enumerate() {
            for series in &panel.series {
                for (x, y) in &series.points {
                    let _ = writeln!(out, "{},{},{x},{y}", i + 1, series.label.replace(',', ";"));
                }
            }
        }
        out
    }

    /// The figure as an SVG document, 640 px wide per panel.
    ///
    /// ```
    /// use granshear::report::figure::{Figure, Panel, Series};
    /// let f = Figure { title: "t".into(), panels: vec![Panel { x_label: "x".into(), y_label: "y".into(),
    ///     log_x: false, log_y: false,
    ///     series: vec![Series { label: "a".into(), points: vec![(0.0, 1.0), (1.0, 2.0)], dashed: true }] }] };
    /// assert!(f.to_svg()?.starts_with("<svg"));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn to_svg(&self) -> Result<String> {
        let mut svg = String::new();
        let width = 640 * self.panels.len().max(1) as u32;
        {
            let root = SVGBackend::with_string(&mut svg, (width, 460)).into_drawing_area();
            draw(&root, self)
                .map_err(|e| Error::Render { what: self.title.clone(), message: e.to_string() })?;
            root.present().map_err(|e| Error::Render { what: self.title.clone(), message: e.to_string() })?;
        }
        Ok(svg)
    }
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn draw(root: &Area, figure: &Figure) -> std::result::Result<(), Box<dyn std::error::Error>> {
    root.fill(&WHITE)?;
    let titled = root.titled(&figure.title, ("sans-serif", 20))?;
    let areas = titled.split_evenly((1, figure.panels.len().max(1)));
    for (panel, area) in figure.panels.iter().zip(areas.iter()) {
        let (x0, x1) = bounds(panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)), panel.log_x)?;
        let (y0, y1) = bounds(panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)), panel.log_y)?;
        match (panel.log_x, panel.log_y) {
            (false, false) => draw_panel(area, panel, x0..x1, y0..y1)?,
            (true, false) => draw_panel(area, panel, (x0..x1).log_scale(), y0..y1)?,
            (false, true) => draw_panel(area, panel, x0..x1, (y0..y1).log_scale())?,
            (true, true) => draw_panel(area, panel, (x0..x1).log_scale(), (y0..y1).log_scale())?,
        }
    }
    Ok(())
}

fn draw_panel<X, Y>(
    area: &Area,
    panel: &Panel,
    x: X,
    y: Y,
) -> std::result::Result<(), Box<dyn std::error::Error>>
where
    X: plotters::coord::ranged1d::AsRangedCoord<Value = f64>,
    Y: plotters::coord::ranged1d::AsRangedCoord<Value = f64>,
    X::CoordDescType: plotters::coord::ranged1d::ValueFormatter<f64>,
    Y::CoordDescType: plotters::coord::ranged1d::ValueFormatter<f64>,
{
    let legend = emptiest_corner(panel);
    let mut chart = ChartBuilder::on(area)
        .margin(14)
        .x_label_area_size(46)
        .y_label_area_size(64)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .light_line_style(WHITE.mix(0.0))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()?;
    // A dashed fit takes the colour of the exact curve before it.
    let mut color_index = 0usize;
    for (i, series) in panel.series.iter().enumerate() {
        if i > 0 && !series.dashed {
            color_index += 1;
        }
        let color = PALETTE[color_index % PALETTE.len()];
        let style = color.stroke_width(2);
        let points = series.points.iter().copied().filter(|(a, b)| a.is_finite() && b.is_finite());
        let drawn = if series.dashed {
            chart.draw_series(DashedLineSeries::new(points, 8, 5, style))?
        } else {
            chart.draw_series(LineSeries::new(points, style))?
        };
        let dashed = series.dashed;
        drawn.label(series.label.as_str()).legend(move |(x, y)| {
            let first = if dashed { x + 9 } else { x + 22 };
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (first - x, 0)], style)
                + PathElement::new(if dashed { vec![(13, 0), (22, 0)] } else { vec![] }, style)
        });
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(legend)
        .draw()?;
    Ok(())
}

/// A tick label with at most four significant digits: 0.25, 1e-5, 100000 → 1e5.
fn tick(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let magnitude = v.abs();
    if (1e-3..1e5).contains(&magnitude) {
        let text = format!("{v:.4}");
        let text = text.trim_end_matches('0').trim_end_matches('.');
        if text == "-0" {
            "0".to_string()
        } else {
            text.to_string()
        }
    } else {
        format!("{v:.0e}")
    }
}

/// The legend corner with the fewest curve points under it (a third of the width, a
/// third of the height), so that the legend hides as little as possible.
fn emptiest_corner(panel: &Panel) -> SeriesLabelPosition {
    let points: Vec<(f64, f64)> = panel.series.iter().flat_map(|s| s.points.iter().copied()).collect();
    let scale = |v: f64, log: bool| if log { v.max(f64::MIN_POSITIVE).ln() } else { v };
    let xs: Vec<f64> = points.iter().map(|p| scale(p.0, panel.log_x)).collect();
    let ys: Vec<f64> = points.iter().map(|p| scale(p.1, panel.log_y)).collect();
    let span = |v: &[f64]| {
        let (a, b) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        (a, (b - a).max(f64::MIN_POSITIVE))
    };
    let ((x0, dx), (y0, dy)) = (span(&xs), span(&ys));
    let corners = [
        (SeriesLabelPosition::UpperRight, (2.0 / 3.0, 1.0), (2.0 / 3.0, 1.0)),
        (SeriesLabelPosition::MiddleRight, (2.0 / 3.0, 1.0), (1.0 / 3.0, 2.0 / 3.0)),
        (SeriesLabelPosition::LowerRight, (2.0 / 3.0, 1.0), (0.0, 1.0 / 3.0)),
        (SeriesLabelPosition::UpperLeft, (0.0, 1.0 / 3.0), (2.0 / 3.0, 1.0)),
        (SeriesLabelPosition::LowerLeft, (0.0, 1.0 / 3.0), (0.0, 1.0 / 3.0)),
    ];
    let count = |(xa, xb): (f64, f64), (ya, yb): (f64, f64)| {
        xs.iter()
            .zip(&ys)
            .filter(|(&x, &y)| {
                let (u, w) = ((x - x0) / dx, (y - y0) / dy);
                (xa..=xb).contains(&u) && (ya..=yb).contains(&w)
            })
            .count()
    };
    let mut best = (SeriesLabelPosition::UpperRight, usize::MAX);
    for (position, x, y) in corners {
        let n = count(x, y);
        if n < best.1 {
            best = (position, n);
        }
    }
    best.0
}
