//! The figure laid out in points at its print width and drawn through plotters.
//!
//! plotters' backends address whole units (`BackendCoord = (i32, i32)`), so the canvas has
//! [`PT`] = 100 units per point: its coordinates are 0.01 pt apart and curves do not
//! stair-step, and the `<svg>` declares `width`/`height` in cm at print size. Every
//! absolute size (fonts, strokes, ticks, markers, gaps) is given in points below and
//! scaled by that one constant. Lines, markers and boxes are plotters elements; text is the
//! crate's own element (rich-text `<text>` with shifted `<tspan>`s, [`super::markup`]) on
//! top of them, because plotters draws no sub- or superscripts.
//!
//! Panels of one figure share one frame size, aligned in rows and columns, and share the
//! range of an axis whose label (quantity) and scale are the same.

use super::axis::{Axis, Tick};
use super::font::FONT_FAMILY;
use super::legend::{self, Entry, Obstacles, Rect};
use super::markup::{self, svg_text, Anchor};
use super::style::{self, Shape, Style};
use super::{Figure, Panel};
use crate::error::{Error, Result};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::fmt::Write as _;

/// The attribute that marks an axis label (the figure tests read it).
const AXIS_LABEL: &str = " class=\"axis-label\"";
/// Canvas units per point: the one scale of every absolute size.
pub const PT: f64 = 100.0;
/// Tick labels, pt.
const TICK_FONT: f64 = 7.0;
/// Axis labels, pt.
const LABEL_FONT: f64 = 8.0;
/// Panel letters, pt.
const LETTER_FONT: f64 = 8.0;
/// Marker-line labels, pt.
const NOTE_FONT: f64 = 7.0;
/// Curves, pt.
const CURVE: f64 = 0.75;
/// Frames, ticks, legend boxes, pt.
const THIN: f64 = 0.5;
const MAJOR_TICK: f64 = 3.0;
const MINOR_TICK: f64 = 1.75;
/// A marker's half-size, pt.
const MARKER: f64 = 1.7;
/// Dash and gap of a dashed curve, pt.
const DASH: (f64, f64) = (3.0, 1.5);
/// Frame height over frame width.
const ASPECT: f64 = 0.7;
/// Markers along a line (the second cue).
const CUE_MARKERS: usize = 7;

/// A curve of a panel in pt: its runs of drawn points, the x of its exact zeros.
struct Curve {
    runs: Vec<Vec<(f64, f64)>>,
    zeros: Vec<f64>,
    style: Style,
    joined: bool,
    /// Drawn by an earlier curve it coincides with.
    merged: bool,
}

/// One panel placed on the page.
struct Placed<'a> {
    panel: &'a Panel,
    x: Axis,
    y: Axis,
    x_ticks: Vec<Tick>,
    y_ticks: Vec<Tick>,
    frame: Rect,
    /// The cell's left edge (the y label and the letter sit there).
    cell_x: f64,
    curves: Vec<Curve>,
    entries: Vec<Entry>,
    legend: Option<Rect>,
    /// The legend's columns of entries (more than one in a band above the frame).
    legend_columns: usize,
}

impl Placed<'_> {
    fn to_pt(&self, (vx, vy): (f64, f64)) -> (f64, f64) {
        (
            self.frame.x + self.x.fraction(vx) * self.frame.w,
            self.frame.y + (1.0 - self.y.fraction(vy)) * self.frame.h,
        )
    }
}

fn render_error(what: &str, message: impl Into<String>) -> Error {
    Error::Render { what: what.to_string(), message: message.into() }
}

/// The axes of every panel; an axis whose label and scale another panel shares takes the
/// range of both.
fn axes(figure: &Figure) -> Result<Vec<(Axis, Axis)>> {
    let panels = &figure.panels;
    let fit = |x: bool, i: usize| -> Result<Axis> {
        let key = |p: &Panel| if x { (p.x_label.clone(), p.log_x) } else { (p.y_label.clone(), p.log_y) };
        let own = key(&panels[i]);
        let values = panels.iter().filter(|p| key(p) == own).flat_map(|p| {
            let data =
                p.series.iter().flat_map(move |s| s.points.iter().map(move |q| if x { q.0 } else { q.1 }));
            let markers = p.markers.iter().filter(move |_| x).map(|m| m.x);
            data.chain(markers)
        });
        Axis::fit(values, own.1).map_err(|e| match e {
            Error::Render { message, .. } => render_error(&own.0, message),
            e => e,
        })
    };
    (0..panels.len())
        .map(|i| {
            let p = &panels[i];
            if p.log_x && p.series.iter().any(|s| s.points.iter().any(|q| q.0 == 0.0)) {
                return Err(render_error(&p.x_label, "x = 0 cannot be drawn on a log axis"));
            }
            Ok((fit(true, i)?, fit(false, i)?))
        })
        .collect()
}

/// Blanks the labels of ticks that would overlap, keeping every k-th for the smallest k
/// that leaves `gap` pt between neighbours; `extent` gives a label's size along the axis.
fn thin(ticks: &mut [Tick], position: impl Fn(f64) -> f64, extent: impl Fn(&str) -> f64, gap: f64) {
    let labelled: Vec<usize> = (0..ticks.len()).filter(|&i| !ticks[i].label.is_empty()).collect();
    for stride in 1..=labelled.len().max(1) {
        let kept: Vec<usize> = labelled.iter().copied().step_by(stride).collect();
        let clear = kept.windows(2).all(|w| {
            let (a, b) = (&ticks[w[0]], &ticks[w[1]]);
            (position(b.value) - position(a.value)).abs() >= (extent(&a.label) + extent(&b.label)) / 2.0 + gap
        });
        if clear {
            for &i in labelled.iter().filter(|i| !kept.contains(i)) {
                ticks[i].label.clear();
            }
            return;
        }
    }
}

/// The figure as an SVG document.
pub(super) fn render(figure: &Figure) -> Result<String> {
    let styles = style::styles(figure);
    let axes = axes(figure)?;
    let n = figure.panels.len();
    let columns = if figure.columns == 0 { n } else { figure.columns.min(n) }.max(1);
    let rows = n.div_ceil(columns);
    let width = figure.width.points();
    let cell_w = width / columns as f64;
    let lettered = n > 1;
    let widest_y = axes
        .iter()
        .flat_map(|(_, y)| y.ticks())
        .map(|t| markup::width(&t.label, TICK_FONT))
        .fold(0.0, f64::max);
    let left = 1.0 + 1.2 * LABEL_FONT + 2.0 + widest_y + 2.0 + MAJOR_TICK;
    let bottom = MAJOR_TICK + 2.0 + TICK_FONT + 3.0 + 1.2 * LABEL_FONT;
    let marked = figure.panels.iter().any(|p| !p.markers.is_empty());
    let top = if lettered || marked { 11.0 } else { 5.0 };
    // First every legend is tried inside its axes. Those that fit nowhere go beside, in a
    // right margin every panel then shares (so that the frames stay aligned), or, where
    // that would leave the axes too narrow, above the frame in columns, in a top band
    // every panel shares.
    // Room on the right for half the widest x tick label, centred on the frame's edge.
    let widest_x = axes
        .iter()
        .flat_map(|(x, _)| x.ticks())
        .map(|t| markup::width(&t.label, TICK_FONT))
        .fold(0.0, f64::max);
    let base_right = f64::max(6.0, widest_x / 2.0 + 1.0);
    let mut right = base_right;
    // The band above each row's frames that holds the legends placed above them.
    let mut bands = vec![0.0; rows];
    let mut above = false;
    let mut placed = Vec::new();
    for pass in 0..2 {
        let frame_w = cell_w - left - right;
        let frame_h = ASPECT * frame_w;
        let row_tops: Vec<f64> = (0..rows)
            .scan(0.0, |y, r| {
                let at = *y;
                *y += top + bands[r] + frame_h + bottom;
                Some(at)
            })
            .collect();
        placed = figure
            .panels
            .iter()
            .zip(&axes)
            .zip(&styles)
            .enumerate()
            .map(|(i, ((panel, &(x, y)), styles))| {
                let (row, column) = (i / columns, i % columns);
                let cell_x = column as f64 * cell_w;
                let frame =
                    Rect { x: cell_x + left, y: row_tops[row] + top + bands[row], w: frame_w, h: frame_h };
                place(panel, x, y, frame, cell_x, styles)
            })
            .collect::<Vec<_>>();
        let outside: Vec<usize> = (0..placed.len()).filter(|&i| placed[i].legend.is_none()).collect();
        if pass == 1 || outside.is_empty() {
            break;
        }
        let beside = outside.iter().map(|&i| legend::size(&placed[i].entries, 1).0).fold(0.0, f64::max);
        if cell_w - left - (5.0 + beside) >= 0.55 * cell_w {
            right = f64::max(base_right, 5.0 + beside);
        } else {
            above = true;
            for &i in &outside {
                let entries = &legend::wrapped(&placed[i].entries, frame_w);
                let h = legend::size(entries, legend::columns_within(entries, frame_w)).1 + 2.0;
                bands[i / columns] = f64::max(bands[i / columns], h);
            }
        }
    }
    for p in placed.iter_mut().filter(|p| p.legend.is_none()) {
        if above {
            p.entries = legend::wrapped(&p.entries, p.frame.w);
            p.legend_columns = legend::columns_within(&p.entries, p.frame.w);
            let (_, h) = legend::size(&p.entries, p.legend_columns);
            p.legend = Some(Rect { x: p.frame.x, y: p.frame.y - 2.0 - h, w: p.frame.w, h });
        } else {
            let (w, h) = legend::size(&p.entries, 1);
            p.legend = Some(Rect { x: p.frame.x + p.frame.w + 3.0, y: p.frame.y, w, h });
        }
    }
    let height = bands.iter().map(|b| top + b + placed[0].frame.h + bottom).sum::<f64>();
    draw(figure, &placed, width, height, lettered)
}

/// Maps a panel's series to pt inside `frame`, merges curves that coincide at print size,
/// and finds its legend a place inside the frame.
fn place<'a>(panel: &'a Panel, x: Axis, y: Axis, frame: Rect, cell_x: f64, styles: &[Style]) -> Placed<'a> {
    let mut p = Placed {
        panel,
        x,
        y,
        x_ticks: x.ticks(),
        y_ticks: y.ticks(),
        frame,
        cell_x,
        curves: Vec::new(),
        entries: Vec::new(),
        legend: None,
        legend_columns: 1,
    };
    let (px, py) = (
        |v: f64| p.frame.x + p.x.fraction(v) * p.frame.w,
        |v: f64| p.frame.y + (1.0 - p.y.fraction(v)) * p.frame.h,
    );
    let mut x_ticks = p.x_ticks.clone();
    thin(&mut x_ticks, px, |l| markup::width(l, TICK_FONT), 3.0);
    let mut y_ticks = p.y_ticks.clone();
    thin(&mut y_ticks, py, |_| TICK_FONT, 1.5);
    (p.x_ticks, p.y_ticks) = (x_ticks, y_ticks);
    for (series, &style) in panel.series.iter().zip(styles) {
        let mut runs = vec![Vec::new()];
        let mut zeros = Vec::new();
        for &(vx, vy) in &series.points {
            if !(vx.is_finite() && vy.is_finite()) {
                runs.push(Vec::new());
            } else if panel.log_y && vy == 0.0 {
                zeros.push(p.to_pt((vx, p.y.low)).0);
                runs.push(Vec::new());
            } else if let Some(run) = runs.last_mut() {
                run.push(p.to_pt((vx, vy)));
            }
        }
        runs.retain(|r| !r.is_empty());
        let joined = series.joined && runs.iter().any(|r| r.len() > 1);
        p.curves.push(Curve { runs, zeros, style, joined, merged: false });
    }
    // Curves within a curve's width of an earlier one everywhere are drawn once.
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for i in 0..p.curves.len() {
        let home = groups.iter_mut().find(|g| coincide(&p.curves[g[0]], &p.curves[i]));
        match home {
            Some(g) => g.push(i),
            None => groups.push(vec![i]),
        }
    }
    for g in &groups {
        for &j in &g[1..] {
            p.curves[j].merged = true;
        }
    }
    let styles_of: Vec<(Style, bool)> = p.curves.iter().map(|c| (c.style, c.joined)).collect();
    p.entries = match legend::factored(panel, &styles_of, groups.len() == p.curves.len()) {
        Some(entries) => entries,
        None => groups
            .iter()
            .map(|g| {
                let labels: Vec<&str> = g.iter().map(|&i| panel.series[i].label.as_str()).collect();
                let label = if g.len() == 1 { labels[0].to_string() } else { legend::merged(&labels) };
                let curve = &p.curves[g[0]];
                Entry { label, style: curve.style, line: curve.joined, zero_marker: false, neutral: false }
            })
            .collect(),
    };
    if p.curves.iter().any(|c| !c.zeros.is_empty()) {
        let style = Style { colour: 6, dashed: false, marker: None, every_point: false };
        p.entries.push(Entry {
            label: "exact (0), drawn at the axis floor".to_string(),
            style,
            line: false,
            zero_marker: true,
            neutral: false,
        });
    }
    let marker_columns = panel.markers.iter().map(|m| p.to_pt((m.x, p.y.low)).0);
    let obstacles = Obstacles {
        runs: p.curves.iter().flat_map(|c| c.runs.iter().map(move |r| (r.as_slice(), c.joined))).collect(),
        columns: p.curves.iter().flat_map(|c| c.zeros.iter().copied()).chain(marker_columns).collect(),
    };
    let size = legend::size(&p.entries, 1);
    p.legend = legend::inside(frame, size, &obstacles).map(|(x, y)| Rect { x, y, w: size.0, h: size.1 });
    p
}

/// Whether two curves are drawn within a curve's width of each other at every point (the
/// later would hide under the earlier).
fn coincide(a: &Curve, b: &Curve) -> bool {
    let (pa, pb): (Vec<_>, Vec<_>) = (a.runs.iter().flatten().collect(), b.runs.iter().flatten().collect());
    a.joined == b.joined
        && a.style.dashed == b.style.dashed
        && !pa.is_empty()
        && pa.len() == pb.len()
        && pa.iter().zip(&pb).all(|(p, q)| (p.0 - q.0).hypot(p.1 - q.1) < CURVE)
}

/// A length in canvas units.
fn c(v: f64) -> i32 {
    (v * PT).round() as i32
}

fn point(p: (f64, f64)) -> (i32, i32) {
    (c(p.0), c(p.1))
}

fn rgb(hex: &str) -> RGBColor {
    let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).unwrap_or(0);
    RGBColor(byte(1), byte(3), byte(5))
}

/// The elements one plotters canvas of the figure's size draws, without the `<svg>`
/// wrapper: each layer of the figure is drawn on its own canvas so that it can be grouped.
fn layer(
    size: (u32, u32),
    paint: impl FnOnce(&DrawingArea<SVGBackend, plotters::coord::Shift>) -> Result<()>,
) -> Result<String> {
    let mut buffer = String::new();
    {
        let area = SVGBackend::with_string(&mut buffer, size).into_drawing_area();
        paint(&area)?;
        area.present().map_err(|e| render_error("figure", e.to_string()))?;
    }
    let body = buffer.find('>').map_or("", |start| &buffer[start + 1..]);
    Ok(body.trim_end().trim_end_matches("</svg>").trim().to_string())
}

fn drawn<E: std::fmt::Display>(r: std::result::Result<(), E>) -> Result<()> {
    r.map_err(|e| render_error("figure", e.to_string()))
}

/// A marker of `shape` centred on `at` (pt).
fn marker(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    at: (f64, f64),
    shape: Shape,
    colour: RGBColor,
) -> Result<()> {
    let r = MARKER;
    let fill = ShapeStyle::from(colour).filled();
    let outline = ShapeStyle::from(colour).stroke_width(c(THIN) as u32);
    let polygon = |vertices: &[(f64, f64)]| -> Vec<(i32, i32)> {
        vertices.iter().map(|&(dx, dy)| point((at.0 + dx, at.1 + dy))).collect()
    };
    let square = [(-0.85 * r, -0.85 * r), (0.85 * r, -0.85 * r), (0.85 * r, 0.85 * r), (-0.85 * r, 0.85 * r)];
    match shape {
        Shape::Circle => drawn(area.draw(&Circle::new(point(at), c(r) as u32, fill))),
        Shape::Square => drawn(area.draw(&Polygon::new(polygon(&square), fill))),
        Shape::TriangleUp => {
            drawn(area.draw(&Polygon::new(
                polygon(&[(0.0, -1.2 * r), (1.1 * r, 0.8 * r), (-1.1 * r, 0.8 * r)]),
                fill,
            )))
        }
        Shape::TriangleDown => drawn(area.draw(&Polygon::new(
            polygon(&[(0.0, 1.2 * r), (1.1 * r, -0.8 * r), (-1.1 * r, -0.8 * r)]),
            fill,
        ))),
        Shape::Diamond => drawn(area.draw(&Polygon::new(
            polygon(&[(0.0, -1.2 * r), (1.2 * r, 0.0), (0.0, 1.2 * r), (-1.2 * r, 0.0)]),
            fill,
        ))),
        Shape::OpenCircle => {
            drawn(area.draw(&Circle::new(point(at), c(r) as u32, ShapeStyle::from(WHITE).filled())))?;
            drawn(area.draw(&Circle::new(point(at), c(r - THIN / 2.0) as u32, outline)))
        }
        Shape::OpenSquare => {
            let mut ring = polygon(&square);
            drawn(area.draw(&Polygon::new(ring.clone(), ShapeStyle::from(WHITE).filled())))?;
            ring.push(ring[0]);
            drawn(area.draw(&PathElement::new(ring, outline)))
        }
    }
}

/// A line through `points` (pt) in `style`.
fn line(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    points: &[(f64, f64)],
    colour: RGBColor,
    dashed: bool,
    width: f64,
) -> Result<()> {
    let stroke = ShapeStyle::from(colour).stroke_width(c(width) as u32);
    let canvas: Vec<(i32, i32)> = points.iter().copied().map(point).collect();
    if dashed {
        drawn(area.draw(&DashedPathElement::new(canvas, c(DASH.0), c(DASH.1), stroke)))
    } else {
        drawn(area.draw(&PathElement::new(canvas, stroke)))
    }
}

/// An open triangle standing on the floor at `x` (pt): an exact zero on a log axis.
fn zero_marker(
    area: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    x: f64,
    floor: f64,
    colour: RGBColor,
) -> Result<()> {
    let r = 1.2 * MARKER;
    let ring =
        [(x - r, floor - 2.0 * r), (x + r, floor - 2.0 * r), (x, floor - 0.3), (x - r, floor - 2.0 * r)];
    let ring: Vec<(i32, i32)> = ring.into_iter().map(point).collect();
    drawn(area.draw(&Polygon::new(ring[..3].to_vec(), ShapeStyle::from(WHITE).filled())))?;
    drawn(area.draw(&PathElement::new(ring, ShapeStyle::from(colour).stroke_width(c(THIN) as u32))))
}

/// Indices of the points that carry the second-cue markers: a few spread along the run,
/// shifted by the colour so that markers of neighbouring curves do not stack.
fn cue_points(len: usize, colour: usize) -> Vec<usize> {
    if len < 2 {
        return (0..len).collect();
    }
    let k = CUE_MARKERS.min(len);
    let phase = 0.25 + 0.5 * ((colour * 37) % 10) as f64 / 10.0;
    (0..k).map(|i| (((i as f64 + phase) / k as f64) * (len - 1) as f64).round() as usize).collect()
}

fn draw(figure: &Figure, placed: &[Placed], width: f64, height: f64, lettered: bool) -> Result<String> {
    let size = (c(width) as u32, c(height) as u32);
    let black = RGBColor(0, 0, 0);
    let thin = ShapeStyle::from(black).stroke_width(c(THIN) as u32);
    let mut s = String::new();
    let (w_cm, h_cm) = (width / 72.0 * 2.54, f64::from(size.1) / PT / 72.0 * 2.54);
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}cm\" height=\"{}cm\" viewBox=\"0 0 {} {}\" \
         font-family=\"{FONT_FAMILY}\">",
        trim(w_cm, 3),
        trim(h_cm, 3),
        size.0,
        size.1
    );
    let _ = writeln!(s, "<title>{}</title>", markup::escape(&markup::plain(&figure.title)));
    let background = layer(size, |area| drawn(area.fill(&WHITE)))?;
    let _ = writeln!(s, "<g class=\"background\">{background}</g>");
    for (i, p) in placed.iter().enumerate() {
        let f = p.frame;
        let (right, bottom) = (f.x + f.w, f.y + f.h);
        let _ = writeln!(s, "<g class=\"panel\" data-panel=\"{}\">", i + 1);
        // Ticks, markers and the frame.
        let axes = layer(size, |area| {
            for t in &p.x_ticks {
                let x = p.to_pt((t.value, p.y.low)).0;
                let len = if t.label.is_empty() && is_minor(&p.x, t) { MINOR_TICK } else { MAJOR_TICK };
                drawn(
                    area.draw(&PathElement::new(vec![point((x, bottom)), point((x, bottom - len))], thin)),
                )?;
            }
            for t in &p.y_ticks {
                let y = p.to_pt((p.x.low, t.value)).1;
                let len = if t.label.is_empty() && is_minor(&p.y, t) { MINOR_TICK } else { MAJOR_TICK };
                drawn(area.draw(&PathElement::new(vec![point((f.x, y)), point((f.x + len, y))], thin)))?;
            }
            for m in &p.panel.markers {
                let x = p.to_pt((m.x, p.y.low)).0;
                line(area, &[(x, f.y), (x, bottom)], RGBColor(0x55, 0x55, 0x55), true, THIN)?;
            }
            Ok(())
        })?;
        let _ = writeln!(s, "<g class=\"axes\">{axes}</g>");
        let curves = layer(size, |area| {
            for curve in p.curves.iter().filter(|c| !c.merged) {
                let colour = rgb(curve.style.hex());
                if curve.joined {
                    for run in curve.runs.iter().filter(|r| r.len() > 1) {
                        line(area, run, colour, curve.style.dashed, CURVE)?;
                    }
                }
                if let Some(shape) = curve.style.marker {
                    for run in &curve.runs {
                        let at: Vec<usize> = if curve.style.every_point || !curve.joined {
                            (0..run.len()).collect()
                        } else {
                            cue_points(run.len(), curve.style.colour)
                        };
                        for i in at {
                            marker(area, run[i], shape, colour)?;
                        }
                    }
                }
                for &x in &curve.zeros {
                    zero_marker(area, x, bottom, colour)?;
                }
            }
            Ok(())
        })?;
        let _ = writeln!(s, "<g class=\"curves\">{curves}</g>");
        let frame = layer(size, |area| {
            let ring = vec![
                point((f.x, f.y)),
                point((right, f.y)),
                point((right, bottom)),
                point((f.x, bottom)),
                point((f.x, f.y)),
            ];
            drawn(area.draw(&PathElement::new(ring, thin)))
        })?;
        let _ = writeln!(s, "<g class=\"frame\">{frame}</g>");
        if let Some(box_) = p.legend {
            let legend = layer(size, |area| draw_legend(area, p, box_))?;
            let _ = writeln!(
                s,
                "<g class=\"legend\" data-box=\"{} {} {} {}\">{legend}",
                c(box_.x),
                c(box_.y),
                c(box_.w),
                c(box_.h)
            );
            for (k, e) in p.entries.iter().enumerate() {
                let (x, row) = legend::slot(&p.entries, p.legend_columns, box_, k);
                let x = x + legend::SAMPLE + legend::GAP;
                let _ = writeln!(
                    s,
                    "{}",
                    text(x, row + 0.35 * legend::FONT, legend::FONT, Anchor::Start, &e.label, "")
                );
            }
            s.push_str("</g>\n");
        }
        // Text: tick labels, axis labels, marker labels, the panel letter.
        for t in p.x_ticks.iter().filter(|t| !t.label.is_empty()) {
            let x = p.to_pt((t.value, p.y.low)).0;
            let _ = writeln!(
                s,
                "{}",
                text(x, bottom + 2.0 + 0.8 * TICK_FONT, TICK_FONT, Anchor::Middle, &t.label, "")
            );
        }
        for t in p.y_ticks.iter().filter(|t| !t.label.is_empty()) {
            let y = p.to_pt((p.x.low, t.value)).1;
            let _ = writeln!(
                s,
                "{}",
                text(f.x - 2.0, y + 0.35 * TICK_FONT, TICK_FONT, Anchor::End, &t.label, "")
            );
        }
        let x_label_y = bottom + 2.0 + TICK_FONT + 3.0 + 0.85 * LABEL_FONT;
        let _ = writeln!(
            s,
            "{}",
            text(f.x + f.w / 2.0, x_label_y, LABEL_FONT, Anchor::Middle, &p.panel.x_label, AXIS_LABEL)
        );
        let (ly, lx) = (f.y + f.h / 2.0, p.cell_x + 1.0 + 0.85 * LABEL_FONT);
        let rotate = format!("{AXIS_LABEL} transform=\"rotate(-90 {} {})\"", c(lx), c(ly));
        let _ = writeln!(s, "{}", text(lx, ly, LABEL_FONT, Anchor::Middle, &p.panel.y_label, &rotate));
        // A marker's label sits just above the frame, or above the legend where that
        // is placed above the frame (the two would overlap).
        // 3 pt above: a subscript (z_c) reaches some 1.9 pt below the label's baseline, and at
        // 2 pt it touched the frame (measured on the print-size PNG).
        let label_y = match p.legend {
            Some(b) if b.y < f.y => b.y - 3.0,
            _ => f.y - 3.0,
        };
        for m in &p.panel.markers {
            let x = p.to_pt((m.x, p.y.low)).0;
            let _ =
                writeln!(s, "{}", text(x, label_y, NOTE_FONT, Anchor::Middle, &m.label, " fill=\"#333333\""));
        }
        if lettered {
            let letter = format!("({})", char::from(b'a' + (i % 26) as u8));
            let _ = writeln!(
                s,
                "{}",
                text(p.cell_x + 1.0, f.y - 3.0, LETTER_FONT, Anchor::Start, &letter, " class=\"letter\"")
            );
        }
        s.push_str("</g>\n");
    }
    s.push_str("</svg>\n");
    Ok(s)
}

/// Whether an unlabelled tick is a minor one (not a major one whose label was thinned).
fn is_minor(axis: &Axis, t: &Tick) -> bool {
    axis.log && {
        let l = t.value.log10();
        (l - l.round()).abs() > 1e-9
    }
}

fn draw_legend(area: &DrawingArea<SVGBackend, plotters::coord::Shift>, p: &Placed, b: Rect) -> Result<()> {
    let corners = [(b.x, b.y), (b.x + b.w, b.y), (b.x + b.w, b.y + b.h), (b.x, b.y + b.h)];
    let ring: Vec<(i32, i32)> = corners.iter().copied().map(point).collect();
    drawn(area.draw(&Polygon::new(ring.clone(), ShapeStyle::from(WHITE.mix(0.9)).filled())))?;
    let mut closed = ring;
    closed.push(closed[0]);
    drawn(area.draw(&PathElement::new(
        closed,
        ShapeStyle::from(RGBColor(0x99, 0x99, 0x99)).stroke_width(c(THIN) as u32),
    )))?;
    for (k, e) in p.entries.iter().enumerate() {
        let (a, row) = legend::slot(&p.entries, p.legend_columns, b, k);
        let z = a + legend::SAMPLE;
        let colour = if e.neutral { RGBColor(0x44, 0x44, 0x44) } else { rgb(e.style.hex()) };
        if e.line {
            line(area, &[(a, row), (z, row)], colour, e.style.dashed, CURVE)?;
        }
        if let Some(shape) = e.style.marker {
            marker(area, ((a + z) / 2.0, row), shape, colour)?;
        }
        if e.zero_marker {
            zero_marker(area, (a + z) / 2.0, row + 1.2 * MARKER, colour)?;
        }
    }
    Ok(())
}

/// A rich-text label at (x, y) pt of `size` pt, in canvas units.
fn text(x: f64, y: f64, size: f64, anchor: Anchor, label: &str, attributes: &str) -> String {
    svg_text(x * PT, y * PT, size * PT, anchor, label, attributes)
}

/// `v` to `digits` decimals without trailing zeros.
fn trim(v: f64, digits: usize) -> String {
    let text = format!("{v:.digits$}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    text.to_string()
}
