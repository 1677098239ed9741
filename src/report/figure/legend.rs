//! The legend: its rows, its size at print size, and where it goes — inside the axes in
//! the first place near an edge that covers no curve, marker or zero, else beside the panel
//! (to the right of the frame), never below it. Curves that coincide at print size are one
//! row, which says so.
//!
//! Sizes are in points at the print width. Tested through `tests/figures.rs` (no committed
//! legend covers a curve or sits below its axes).

use super::markup;
use super::style::Style;

/// The legend's text size, pt.
pub(super) const FONT: f64 = 7.0;
/// One row's height, pt.
pub(super) const ROW: f64 = 8.6;
/// The length of the line sample, pt.
pub(super) const SAMPLE: f64 = 12.0;
/// Padding inside the box, pt.
pub(super) const PAD: f64 = 2.5;
/// Space between the sample and the text, pt.
pub(super) const GAP: f64 = 2.5;

/// A rectangle in pt: left, top, width, height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Rect {
    pub fn contains(&self, (px, py): (f64, f64)) -> bool {
        (self.x..=self.x + self.w).contains(&px) && (self.y..=self.y + self.h).contains(&py)
    }
}

/// One legend row.
#[derive(Debug, Clone)]
pub(super) struct Entry {
    /// The text, in the label markup.
    pub label: String,
    pub style: Style,
    /// Drawn with a line sample.
    pub line: bool,
    /// The open triangle of exact zeros on a log axis.
    pub zero_marker: bool,
    /// Drawn in a neutral grey: a row that explains a line style, not a case.
    pub neutral: bool,
}

/// The legend of a panel whose series are kinds (exact, fit, law) times cases (values of
/// a swept input), with labels `kind, name = value`: one row per case in its colour and
/// marker, then one row per kind in its dash, in grey — instead of a row per series,
/// when that is shorter; with one case, its tag once as a heading. `None` when no label
/// splits so or when some curves were merged (`distinct` false).
pub(super) fn factored(panel: &super::Panel, styles: &[(Style, bool)], distinct: bool) -> Option<Vec<Entry>> {
    if !distinct {
        return None;
    }
    let mut cases: Vec<(String, Style)> = Vec::new();
    let mut kinds: Vec<(String, bool, bool)> = Vec::new();
    let mut others: Vec<Entry> = Vec::new();
    for (series, &(style, joined)) in panel.series.iter().zip(styles) {
        let split = series.label.rsplit_once(", ").filter(|(_, tag)| tag.contains(" = "));
        match (split, &series.parameter) {
            (Some((kind, tag)), Some(_)) => {
                if !cases.iter().any(|(t, _)| t == tag) {
                    cases.push((tag.to_string(), Style { dashed: false, ..style }));
                }
                if !kinds.iter().any(|(k, _, _)| k == kind) {
                    kinds.push((kind.to_string(), style.dashed, joined));
                }
            }
            _ => others.push(Entry {
                label: series.label.clone(),
                style,
                line: joined,
                zero_marker: false,
                neutral: false,
            }),
        }
    }
    if cases.is_empty() {
        return None;
    }
    if cases.len() == 1 {
        // One case: its tag once, as the legend's heading, and each series by its kind.
        let (tag, _) = cases.remove(0);
        let mut entries = vec![Entry {
            label: tag,
            style: Style { marker: None, ..styles[0].0 },
            line: false,
            zero_marker: false,
            neutral: true,
        }];
        for (series, &(style, joined)) in panel.series.iter().zip(styles) {
            let label = match series.label.rsplit_once(", ") {
                Some((kind, tag)) if tag.contains(" = ") && series.parameter.is_some() => kind.to_string(),
                _ => series.label.clone(),
            };
            entries.push(Entry { label, style, line: joined, zero_marker: false, neutral: false });
        }
        return Some(entries);
    }
    let mut entries: Vec<Entry> = cases
        .into_iter()
        .map(|(label, style)| Entry { label, style, line: true, zero_marker: false, neutral: false })
        .collect();
    // A single solid kind is what the axis says; it needs no row.
    if kinds.len() != 1 || kinds[0].1 {
        entries.extend(kinds.into_iter().map(|(label, dashed, joined)| Entry {
            label,
            style: Style { colour: 6, dashed, marker: None, every_point: false },
            line: joined,
            zero_marker: false,
            neutral: true,
        }));
    }
    entries.extend(others);
    Some(entries)
}

/// The entries with each label too wide for a box `width` pt wide broken at spaces (outside
/// the markup's braces) into continuation rows: text only, in grey, aligned under the text
/// they continue. A legend placed above a narrow frame would otherwise write past its box.
pub(super) fn wrapped(entries: &[Entry], width: f64) -> Vec<Entry> {
    let room = width - 2.0 * PAD - SAMPLE - 3.0 * GAP;
    let mut out = Vec::new();
    for e in entries {
        let mut rest = e.label.as_str();
        let mut first = true;
        while markup::width(rest, FONT) > room {
            // The last break that fits, else the first one (a word wider than the box).
            let breaks: Vec<usize> = depth_zero_spaces(rest);
            let fits = breaks.iter().rev().find(|&&k| markup::width(&rest[..k], FONT) <= room);
            let Some(&k) = fits.or(breaks.first()) else { break };
            out.push(continued(e, &rest[..k], first));
            rest = &rest[k + 1..];
            first = false;
        }
        out.push(continued(e, rest, first));
    }
    out
}

/// Entry `e` with `label`: itself on its first row, a text-only grey row after.
fn continued(e: &Entry, label: &str, first: bool) -> Entry {
    match first {
        true => Entry { label: label.to_string(), ..e.clone() },
        false => Entry {
            label: label.to_string(),
            style: Style { marker: None, ..e.style },
            line: false,
            zero_marker: false,
            neutral: true,
        },
    }
}

/// The byte offsets of the spaces of `label` outside `{…}` groups.
fn depth_zero_spaces(label: &str) -> Vec<usize> {
    let mut depth = 0usize;
    let mut spaces = Vec::new();
    for (k, ch) in label.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => depth = depth.saturating_sub(1),
            ' ' if depth == 0 && k > 0 => spaces.push(k),
            _ => {}
        }
    }
    spaces
}

/// The width of one column of entries, pt.
fn column_width(entries: &[Entry]) -> f64 {
    SAMPLE + GAP + entries.iter().map(|e| markup::width(&e.label, FONT)).fold(0.0, f64::max) + 2.0 * GAP
}

/// The legend box's size with the entries in `columns` columns, pt.
pub(super) fn size(entries: &[Entry], columns: usize) -> (f64, f64) {
    let rows = entries.len().div_ceil(columns.max(1));
    let w = 2.0 * PAD + column_width(entries) * columns as f64 - 2.0 * GAP;
    (w, 2.0 * PAD + ROW * rows as f64)
}

/// The most columns of entries that fit in `width` pt (at least one).
pub(super) fn columns_within(entries: &[Entry], width: f64) -> usize {
    let fit = ((width - 2.0 * PAD + 2.0 * GAP) / column_width(entries)).floor() as usize;
    fit.clamp(1, entries.len().max(1))
}

/// Where entry `k` of a legend `b` of `columns` columns starts: its sample's left end and its row's
/// middle, pt (entries fill the rows first, left to right).
pub(super) fn slot(entries: &[Entry], columns: usize, b: Rect, k: usize) -> (f64, f64) {
    let columns = columns.max(1);
    let (column, row) = (k % columns, k / columns);
    let x = b.x + PAD + column as f64 * column_width(entries);
    (x, b.y + PAD + ROW * (row as f64 + 0.5))
}

/// What the legend must not cover: points and segments of the drawn curves (pt), and
/// vertical lines at x (markers, zeros' column).
pub(super) struct Obstacles<'a> {
    pub runs: Vec<(&'a [(f64, f64)], bool)>,
    pub columns: Vec<f64>,
}

/// The top-left corner of the first place inside `frame` where a box of `size` covers no
/// obstacle: the four corners and the side middles first, then every place on a 2 pt grid,
/// nearest to the frame's edges first; `None` if each would hide data.
pub(super) fn inside(frame: Rect, size: (f64, f64), obstacles: &Obstacles) -> Option<(f64, f64)> {
    let (w, h) = size;
    let inset = 2.5;
    if w + 2.0 * inset > frame.w || h + 2.0 * inset > frame.h {
        return None;
    }
    let (left, right) = (frame.x + inset, frame.x + frame.w - inset - w);
    let (top, bottom, middle) =
        (frame.y + inset, frame.y + frame.h - inset - h, frame.y + (frame.h - h) / 2.0);
    let corners =
        [(right, top), (left, top), (right, bottom), (left, bottom), (right, middle), (left, middle)];
    let step = 2.0;
    let mut grid: Vec<(f64, f64)> = (0..=((right - left) / step) as usize)
        .flat_map(|i| {
            (0..=((bottom - top) / step) as usize)
                .map(move |j| (left + step * i as f64, top + step * j as f64))
        })
        .collect();
    let edge_distance = |&(x, y): &(f64, f64)| (x - left).min(right - x).min(y - top).min(bottom - y);
    grid.sort_by(|a, b| edge_distance(a).total_cmp(&edge_distance(b)));
    corners.into_iter().chain(grid).find(|&(x, y)| {
        // The box grown by a margin, so that a curve or a marker does not graze it.
        let guard = Rect { x: x - 1.5, y: y - 1.5, w: w + 3.0, h: h + 3.0 };
        let hit_curve = obstacles.runs.iter().any(|(run, joined)| {
            run.iter().any(|&q| guard.contains(q))
                || (*joined && run.windows(2).any(|s| segment_crosses(s[0], s[1], guard)))
        });
        let hit_column = obstacles.columns.iter().any(|&cx| (guard.x..=guard.x + guard.w).contains(&cx));
        !hit_curve && !hit_column
    })
}

/// Whether the segment from `a` to `b` passes through `r` (sampled every 0.5 pt).
fn segment_crosses(a: (f64, f64), b: (f64, f64), r: Rect) -> bool {
    let (lo_x, hi_x) = (a.0.min(b.0), a.0.max(b.0));
    let (lo_y, hi_y) = (a.1.min(b.1), a.1.max(b.1));
    if hi_x < r.x || lo_x > r.x + r.w || hi_y < r.y || lo_y > r.y + r.h {
        return false;
    }
    let steps = (2.0 * (b.0 - a.0).hypot(b.1 - a.1)).ceil().max(1.0) as usize;
    (0..=steps).any(|i| {
        let t = i as f64 / steps as f64;
        r.contains((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)))
    })
}

/// The one legend row of curves drawn as one: `head = a, b, c (coincide)` when the labels
/// differ only after their last ` = `, else the labels joined by `; ` with the same note.
///
/// ```ignore
/// assert_eq!(merged(&["V, θ = 22°", "V, θ = 25°"]), "V, θ = 22°, 25° (coincide)");
/// ```
pub(super) fn merged(labels: &[&str]) -> String {
    let split: Vec<Option<(&str, &str)>> = labels.iter().map(|l| l.rsplit_once(" = ")).collect();
    if let Some(Some((head, _))) = split.first() {
        if split.iter().all(|s| s.is_some_and(|(h, _)| h == *head)) {
            let values: Vec<&str> = split.iter().filter_map(|s| s.map(|(_, v)| v)).collect();
            return format!("{head} = {} (coincide)", values.join(", "));
        }
    }
    format!("{} (coincide)", labels.join("; "))
}

#[cfg(test)]
mod wrapping {
    use super::*;

    fn entry(label: &str) -> Entry {
        let style = Style { colour: 0, dashed: false, marker: None, every_point: false };
        Entry { label: label.to_string(), style, line: true, zero_marker: false, neutral: false }
    }

    #[test]
    fn a_label_wider_than_the_box_breaks_into_rows_that_fit() {
        let width = 90.0;
        let room = width - 2.0 * PAD - SAMPLE - 3.0 * GAP;
        let label = "S/(ρgD) = 8: the whole layer moves, with φ_{0}(0 at the top) = 0.6";
        assert!(markup::width(label, FONT) > room);
        let rows = wrapped(&[entry(label), entry("V")], width);
        assert!(rows.len() >= 3, "{rows:?}");
        for row in &rows {
            assert!(markup::width(&row.label, FONT) <= room, "{row:?}");
        }
        // The words are all kept, in order; only the first row of an entry has its sample.
        let joined: Vec<&str> = rows[..rows.len() - 1].iter().map(|r| r.label.as_str()).collect();
        assert_eq!(joined.join(" "), label);
        assert!(rows[0].line && !rows[1].line && rows[1].neutral);
        assert_eq!(rows.last().unwrap().label, "V");
        // A group in braces is never cut.
        assert!(rows.iter().all(|r| r.label.matches('{').count() == r.label.matches('}').count()));
    }
}
