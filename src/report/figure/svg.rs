//! SVG rendering with coordinates in fractions of a pixel.
//!
//! plotters' backends address whole pixels (`BackendCoord = (i32, i32)`), so a curve drawn
//! through them stair-steps (`145,51 147,51 150,51`); this writer maps data to `f64` pixel
//! positions and prints them to 0.01 px. It also owns what a publication figure needs and a
//! pixel backend does not give: label markup as shifted `<tspan>`s, the legend placed where
//! no curve runs (else below the axes), exact zeros on a log axis marked at the floor, and
//! vertical marker lines.

use super::axis::{Axis, Tick};
use super::markup::{self, number, svg_text, Anchor};
use super::{Figure, Panel};
use crate::error::Result;
use std::fmt::Write as _;

/// The size of one panel's cell, px.
const CELL: (f64, f64) = (640.0, 440.0);
/// The band above the panels holding the title, px.
const TITLE_BAND: f64 = 40.0;
const FONT: &str = "DejaVu Sans, Helvetica, Arial, sans-serif";
const TICK_SIZE: f64 = 13.0;
const LABEL_SIZE: f64 = 15.0;
const LEGEND_SIZE: f64 = 13.0;
const LEGEND_ROW: f64 = 19.0;
/// Colours (matplotlib's tab10); a dashed fit takes the colour of the curve before it
/// (unless it asks for its own, [`super::Series::in_own_colour`]).
const PALETTE: [&str; 10] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22",
];

/// A rectangle in px: left, top, width, height.
#[derive(Debug, Clone, Copy)]
struct Rect {
    x: f64,
    y: f64,
    w: f64,
    h: f64,
}

impl Rect {
    fn contains(&self, (px, py): (f64, f64)) -> bool {
        (self.x..=self.x + self.w).contains(&px) && (self.y..=self.y + self.h).contains(&py)
    }
}

/// One legend row.
struct Entry {
    label: String,
    color: &'static str,
    dashed: bool,
    line: bool,
    dot: bool,
    zero_marker: bool,
}

/// One series in px: its runs of drawn points, the x of its exact zeros, its colour.
type Curve = (Vec<Vec<(f64, f64)>>, Vec<f64>, &'static str);

/// A panel with everything in pixels of its cell.
struct Laid<'a> {
    panel: &'a Panel,
    x: Axis,
    y: Axis,
    x_ticks: Vec<Tick>,
    y_ticks: Vec<Tick>,
    plot: Rect,
    /// Each series' runs of drawn points and its exact zeros (x px), with its colour.
    curves: Vec<Curve>,
    entries: Vec<Entry>,
    /// The legend's top-left corner, or `None` when it goes below the axes.
    legend_inside: Option<(f64, f64)>,
    legend_size: (f64, f64),
}

impl Laid<'_> {
    fn to_px(&self, (vx, vy): (f64, f64)) -> (f64, f64) {
        (
            self.plot.x + self.x.fraction(vx) * self.plot.w,
            self.plot.y + (1.0 - self.y.fraction(vy)) * self.plot.h,
        )
    }

    /// The height the legend adds below the cell.
    fn extra_height(&self) -> f64 {
        if self.legend_inside.is_some() {
            0.0
        } else {
            self.legend_size.1 + 8.0
        }
    }
}

fn lay_out(panel: &Panel) -> Result<Laid<'_>> {
    let xs = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .chain(panel.markers.iter().map(|m| m.x));
    let x = Axis::fit(xs, panel.log_x)?;
    let y = Axis::fit(panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)), panel.log_y)?;
    if panel.log_x && panel.series.iter().any(|s| s.points.iter().any(|p| p.0 == 0.0)) {
        return Err(crate::Error::Render {
            what: panel.x_label.clone(),
            message: "x = 0 cannot be drawn on a log axis".to_string(),
        });
    }
    let (x_ticks, y_ticks) = (x.ticks(), y.ticks());
    let widest = y_ticks.iter().map(|t| markup::width(&t.label, TICK_SIZE)).fold(0.0, f64::max);
    let left = 34.0 + widest + 12.0;
    let top = if panel.markers.is_empty() { 14.0 } else { 30.0 };
    let plot = Rect { x: left, y: top, w: CELL.0 - left - 22.0, h: CELL.1 - top - 62.0 };
    let mut laid = Laid {
        panel,
        x,
        y,
        x_ticks,
        y_ticks,
        plot,
        curves: Vec::new(),
        entries: Vec::new(),
        legend_inside: None,
        legend_size: (0.0, 0.0),
    };
    let mut color_index = 0usize;
    let mut any_zero = false;
    for (i, series) in panel.series.iter().enumerate() {
        if i > 0 && (!series.dashed || series.own_colour) {
            color_index += 1;
        }
        let color = PALETTE[color_index % PALETTE.len()];
        let mut runs = vec![Vec::new()];
        let mut zeros = Vec::new();
        for &(vx, vy) in &series.points {
            if !(vx.is_finite() && vy.is_finite()) {
                runs.push(Vec::new());
            } else if panel.log_y && vy == 0.0 {
                zeros.push(laid.to_px((vx, laid.y.low)).0);
                runs.push(Vec::new());
            } else if let Some(run) = runs.last_mut() {
                run.push(laid.to_px((vx, vy)));
            }
        }
        runs.retain(|r| !r.is_empty());
        any_zero |= !zeros.is_empty();
        let lines = series.joined && runs.iter().any(|r| r.len() > 1);
        laid.entries.push(Entry {
            label: series.label.clone(),
            color,
            dashed: series.dashed,
            line: lines,
            dot: series.marked || !lines,
            zero_marker: false,
        });
        laid.curves.push((runs, zeros, color));
    }
    if any_zero {
        laid.entries.push(Entry {
            label: "exact (0), drawn at the axis floor".to_string(),
            color: "#000000",
            dashed: false,
            line: false,
            dot: false,
            zero_marker: true,
        });
    }
    let text = laid.entries.iter().map(|e| markup::width(&e.label, LEGEND_SIZE)).fold(0.0, f64::max);
    laid.legend_size = (text + 54.0, laid.entries.len() as f64 * LEGEND_ROW + 8.0);
    laid.legend_inside = emptiest_place(&laid);
    Ok(laid)
}

/// The first of the plot's corners and side middles, then of the places nearest its edges,
/// where the legend box covers no drawn point, segment or marker; `None` if every place
/// would hide data.
fn emptiest_place(laid: &Laid) -> Option<(f64, f64)> {
    let (w, h) = laid.legend_size;
    let p = laid.plot;
    let inset = 8.0;
    if w + 2.0 * inset > p.w || h + 2.0 * inset > p.h {
        return None;
    }
    let (left, right) = (p.x + inset, p.x + p.w - inset - w);
    let (top, bottom, middle) = (p.y + inset, p.y + p.h - inset - h, p.y + (p.h - h) / 2.0);
    let corners =
        [(right, top), (left, top), (right, bottom), (left, bottom), (right, middle), (left, middle)];
    // Then every position on a 10 px grid, nearest to the plot's edges first.
    let mut grid: Vec<(f64, f64)> = (0..=((right - left) / 10.0) as usize)
        .flat_map(|i| {
            (0..=((bottom - top) / 10.0) as usize)
                .map(move |j| (left + 10.0 * i as f64, top + 10.0 * j as f64))
        })
        .collect();
    let edge_distance = |&(x, y): &(f64, f64)| (x - left).min(right - x).min(y - top).min(bottom - y);
    grid.sort_by(|a, b| edge_distance(a).total_cmp(&edge_distance(b)));
    corners.into_iter().chain(grid).find(|&(x, y)| {
        // The box grown by the stroke and a margin, so a curve does not graze it.
        let guard = Rect { x: x - 5.0, y: y - 5.0, w: w + 10.0, h: h + 10.0 };
        let hit_curve = laid.curves.iter().zip(&laid.panel.series).any(|((runs, zeros, _), series)| {
            zeros.iter().any(|&zx| guard.contains((zx, p.y + p.h - 5.0)))
                || runs.iter().any(|run| {
                    run.iter().any(|&q| guard.contains(q))
                        || (series.joined && run.windows(2).any(|s| segment_crosses(s[0], s[1], guard)))
                })
        });
        let hit_marker = laid.panel.markers.iter().any(|m| {
            let mx = laid.to_px((m.x, laid.y.low)).0;
            (guard.x..=guard.x + guard.w).contains(&mx)
        });
        !hit_curve && !hit_marker
    })
}

/// Whether the segment from `a` to `b` passes through `r` (sampled every pixel).
fn segment_crosses(a: (f64, f64), b: (f64, f64), r: Rect) -> bool {
    let steps = ((b.0 - a.0).hypot(b.1 - a.1)).ceil().max(1.0) as usize;
    (0..=steps).any(|i| {
        let t = i as f64 / steps as f64;
        r.contains((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)))
    })
}

/// The figure as an SVG document.
pub(super) fn render(figure: &Figure) -> Result<String> {
    let laid = figure.panels.iter().map(lay_out).collect::<Result<Vec<_>>>()?;
    let columns = if figure.columns == 0 { laid.len().max(1) } else { figure.columns.min(laid.len().max(1)) };
    let rows: Vec<&[Laid]> = laid.chunks(columns).collect();
    let row_heights: Vec<f64> =
        rows.iter().map(|row| CELL.1 + row.iter().map(Laid::extra_height).fold(0.0, f64::max)).collect();
    let width = CELL.0 * columns as f64;
    let height = TITLE_BAND + row_heights.iter().sum::<f64>();
    let mut s = String::new();
    let (w, h) = (number(width), number(height));
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
         font-family=\"{FONT}\">"
    );
    let _ = writeln!(s, "<title>{}</title>", markup::escape(&markup::plain(&figure.title)));
    let _ = writeln!(s, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>");
    // The title shrinks to fit the figure's width.
    let title_size = (17.0f64).min(0.94 * width / (markup::width(&figure.title, 1.0)).max(1.0));
    let _ = writeln!(s, "{}", svg_text(width / 2.0, 26.0, title_size, Anchor::Middle, &figure.title, ""));
    let mut top = TITLE_BAND;
    for (row, row_height) in rows.iter().zip(&row_heights) {
        for (column, panel) in row.iter().enumerate() {
            let _ = writeln!(
                s,
                "<g transform=\"translate({},{})\">",
                number(column as f64 * CELL.0),
                number(top)
            );
            draw_panel(&mut s, panel);
            s.push_str("</g>\n");
        }
        top += row_height;
    }
    s.push_str("</svg>\n");
    Ok(s)
}

fn draw_panel(s: &mut String, laid: &Laid) {
    let p = laid.plot;
    let (right, bottom) = (p.x + p.w, p.y + p.h);
    // Grid and ticks.
    for t in &laid.x_ticks {
        let x = laid.to_px((t.value, laid.y.low)).0;
        let major = !t.label.is_empty();
        if major {
            let _ = writeln!(
                s,
                "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#e6e6e6\"/>",
                number(x),
                number(p.y),
                number(bottom)
            );
        }
        let len = if major { 6.0 } else { 3.5 };
        let _ = writeln!(
            s,
            "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"black\"/>",
            number(x),
            number(bottom),
            number(bottom + len)
        );
        if major {
            let _ = writeln!(s, "{}", svg_text(x, bottom + 21.0, TICK_SIZE, Anchor::Middle, &t.label, ""));
        }
    }
    for t in &laid.y_ticks {
        let y = laid.to_px((laid.x.low, t.value)).1;
        let major = !t.label.is_empty();
        if major {
            let _ = writeln!(
                s,
                "<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\" stroke=\"#e6e6e6\"/>",
                number(y),
                number(p.x),
                number(right)
            );
        }
        let len = if major { 6.0 } else { 3.5 };
        let _ = writeln!(
            s,
            "<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\" stroke=\"black\"/>",
            number(y),
            number(p.x - len),
            number(p.x)
        );
        if major {
            let _ = writeln!(s, "{}", svg_text(p.x - 9.0, y + 4.5, TICK_SIZE, Anchor::End, &t.label, ""));
        }
    }
    // Axis labels.
    let _ = writeln!(
        s,
        "{}",
        svg_text(p.x + p.w / 2.0, bottom + 46.0, LABEL_SIZE, Anchor::Middle, &laid.panel.x_label, "")
    );
    let rotate = format!(" transform=\"rotate(-90 18 {})\"", number(p.y + p.h / 2.0));
    let _ = writeln!(
        s,
        "{}",
        svg_text(18.0, p.y + p.h / 2.0, LABEL_SIZE, Anchor::Middle, &laid.panel.y_label, &rotate)
    );
    // Vertical markers, labelled above the frame.
    for m in &laid.panel.markers {
        let x = laid.to_px((m.x, laid.y.low)).0;
        let _ = writeln!(
            s,
            "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#555555\" stroke-width=\"1.2\" stroke-dasharray=\"2 3\"/>",
            number(x),
            number(p.y),
            number(bottom)
        );
        let _ =
            writeln!(s, "{}", svg_text(x, p.y - 6.0, 12.0, Anchor::Middle, &m.label, " fill=\"#333333\""));
    }
    // Curves.
    for ((runs, zeros, color), series) in laid.curves.iter().zip(&laid.panel.series) {
        let dash = if series.dashed { " stroke-dasharray=\"7 4\"" } else { "" };
        for run in runs.iter().filter(|r| series.joined && r.len() > 1) {
            let points: Vec<String> =
                run.iter().map(|&(x, y)| format!("{},{}", number(x), number(y))).collect();
            let _ = writeln!(
                s,
                "<polyline fill=\"none\" stroke=\"{color}\" stroke-width=\"1.8\" stroke-linejoin=\"round\"{dash} points=\"{}\"/>",
                points.join(" ")
            );
        }
        if series.marked || !series.joined || runs.iter().all(|r| r.len() < 2) {
            for &(x, y) in runs.iter().flatten() {
                let _ = writeln!(
                    s,
                    "<circle cx=\"{}\" cy=\"{}\" r=\"3.2\" fill=\"{color}\"/>",
                    number(x),
                    number(y)
                );
            }
        }
        for &x in zeros {
            zero_marker(s, x, bottom, color);
        }
    }
    let _ = writeln!(
        s,
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>",
        number(p.x),
        number(p.y),
        number(p.w),
        number(p.h)
    );
    let (lx, ly) = laid.legend_inside.unwrap_or((p.x, CELL.1));
    draw_legend(s, laid, lx, ly);
}

/// An open triangle standing on the floor at `x`: an exact zero on a log axis.
fn zero_marker(s: &mut String, x: f64, floor: f64, color: &str) {
    let _ = writeln!(
        s,
        "<path d=\"M{},{} L{},{} L{},{} Z\" fill=\"white\" stroke=\"{color}\" stroke-width=\"1.5\"/>",
        number(x - 5.0),
        number(floor - 10.0),
        number(x + 5.0),
        number(floor - 10.0),
        number(x),
        number(floor - 1.0)
    );
}

fn draw_legend(s: &mut String, laid: &Laid, x: f64, y: f64) {
    let (w, h) = laid.legend_size;
    let _ = writeln!(
        s,
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" fill-opacity=\"0.92\" stroke=\"#999999\"/>",
        number(x),
        number(y),
        number(w),
        number(h)
    );
    for (i, e) in laid.entries.iter().enumerate() {
        let row = y + 4.0 + LEGEND_ROW * (i as f64 + 0.5);
        let (a, b) = (x + 10.0, x + 40.0);
        if e.line {
            let dash = if e.dashed { " stroke-dasharray=\"7 4\"" } else { "" };
            let _ = writeln!(
                s,
                "<line x1=\"{a}\" y1=\"{row}\" x2=\"{b}\" y2=\"{row}\" stroke=\"{color}\" stroke-width=\"1.8\"{dash}/>",
                a = number(a),
                row = number(row),
                b = number(b),
                color = e.color
            );
        }
        if e.dot {
            let _ = writeln!(
                s,
                "<circle cx=\"{}\" cy=\"{}\" r=\"3.2\" fill=\"{}\"/>",
                number((a + b) / 2.0),
                number(row),
                e.color
            );
        }
        if e.zero_marker {
            zero_marker(s, (a + b) / 2.0, row + 5.5, e.color);
        }
        let _ = writeln!(s, "{}", svg_text(b + 8.0, row + 4.5, LEGEND_SIZE, Anchor::Start, &e.label, ""));
    }
}
