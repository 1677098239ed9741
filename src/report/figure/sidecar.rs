//! The JSON beside a figure's CSV: what a reader who re-plots needs and the CSV does not
//! hold once per figure — the print size, the model's parameters and closure, each axis's
//! label and scale, each series' role and how it was drawn (colour, dash, marker).
//! Written with `serde_json`; tested by the doctest of [`super::Figure::to_json`] and by
//! `tests/figures.rs`, which reads every committed sidecar.

use super::markup::plain;
use super::style::{styles, PALETTE};
use super::Figure;
use crate::model::inputs::PARAMETERS;
use serde_json::{json, Map, Value};

pub(super) fn figure_json(figure: &Figure) -> String {
    let styles = styles(figure);
    let panels: Vec<Value> = figure
        .panels
        .iter()
        .zip(&styles)
        .enumerate()
        .map(|(i, (panel, styles))| {
            let scale = |log: bool| if log { "log" } else { "linear" };
            let series: Vec<Value> = panel
                .series
                .iter()
                .zip(styles)
                .map(|(s, style)| {
                    let mut entry = Map::new();
                    entry.insert("label".into(), json!(plain(&s.label)));
                    entry.insert("role".into(), json!(s.role.name()));
                    if let Some((name, value)) = &s.parameter {
                        entry.insert("parameter".into(), json!(plain(name)));
                        entry.insert("parameter_value".into(), json!(value));
                    }
                    entry.insert("colour".into(), json!(PALETTE[style.colour % PALETTE.len()]));
                    entry.insert("dashed".into(), json!(style.dashed));
                    entry.insert("marker".into(), json!(style.marker.map(|m| m.name())));
                    entry.insert("joined".into(), json!(s.joined));
                    Value::Object(entry)
                })
                .collect();
            json!({
                "panel": i + 1,
                "x_axis": { "label": plain(&panel.x_label), "scale": scale(panel.log_x) },
                "y_axis": { "label": plain(&panel.y_label), "scale": scale(panel.log_y) },
                "series": series,
            })
        })
        .collect();
    let mut root = Map::new();
    root.insert("title".into(), json!(plain(&figure.title)));
    root.insert("print_width_cm".into(), json!(figure.width.cm()));
    if let Some(model) = &figure.model {
        let params: Map<String, Value> =
            PARAMETERS.iter().map(|spec| (spec.name.to_string(), json!((spec.get)(&model.params)))).collect();
        root.insert("params".into(), Value::Object(params));
        root.insert("closure".into(), json!(model.closure));
    }
    root.insert("panels".into(), Value::Array(panels));
    let mut text = serde_json::to_string_pretty(&Value::Object(root)).unwrap_or_default();
    text.push('\n');
    text
}
