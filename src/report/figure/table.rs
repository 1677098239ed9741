//! The figure's numbers as CSV (RFC 4180, written by the `csv` crate), in long form: one
//! row per drawn point, with the panel's axes, the series' role and its swept parameter as columns.

use super::markup::plain;
use super::Figure;
use crate::format::{csv_text, shortest};

/// The header row of [`Figure::to_csv`].
pub const HEADER: [&str; 9] =
    ["panel", "x_axis", "y_axis", "series", "role", "parameter", "parameter_value", "x", "y"];

pub(super) fn figure_csv(figure: &Figure) -> String {
    let mut rows = vec![HEADER.iter().map(|h| h.to_string()).collect::<Vec<_>>()];
    for (i, panel) in figure.panels.iter().enumerate() {
        let (x_axis, y_axis) = (plain(&panel.x_label), plain(&panel.y_label));
        for series in &panel.series {
            let label = plain(&series.label);
            let (name, value) = match &series.parameter {
                Some((name, value)) => (plain(name), shortest(*value)),
                None => (String::new(), String::new()),
            };
            for &(x, y) in &series.points {
                rows.push(vec![
                    (i + 1).to_string(),
                    x_axis.clone(),
                    y_axis.clone(),
                    label.clone(),
                    series.role.name().to_string(),
                    name.clone(),
                    value.clone(),
                    shortest(x),
                    shortest(y),
                ]);
            }
        }
    }
    csv_text(&rows)
}
