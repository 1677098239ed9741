//! The explorer's figure: the profile of the page's flow as the reports draw profiles, with
//! the μ(I) profile of the same flow overlaid on request.
//!
//! Why served: the page shows the same SVG writer's output as `reports/`, so what a reader
//! sees in the browser is what a scene would print, with no chart library in the page.
//! What: [`figure`] builds a [`Figure`] (V, φ, u = φM − φ, τxz, τzz against z) from the
//! columns of the profile JSON and renders it, with the μ(I) flow that
//! [`super::overlay`] pairs with the page's flow. Tested through `/api/figure` in
//! `tests/serve.rs`.

use super::backend::{self, Outcome};
use super::overlay::{counterpart_setup, mu_i_counterpart};
use super::query::Setup;
use crate::format::shortest;
use crate::model::inputs::{MU_I_PARAMETERS, PARAMETERS};
use crate::report::figure::{Figure, Panel, Series};
use serde_json::Value;

/// A drawn figure and what the page shows beside it.
#[derive(Debug, Clone)]
pub struct Drawn {
    /// The SVG document.
    pub svg: String,
    /// On the overlay: why it is missing, or what the μ(I) flow was given.
    pub note: Option<String>,
    /// The validity warnings of the profiles drawn, as the CLI prints them.
    pub warnings: Vec<String>,
}

/// The columns of a profile object (`{"columns": {…}}`) as (name, values).
fn column(profile: &Value, name: &str) -> Option<Vec<f64>> {
    let values = profile.get("columns")?.get(name)?.as_array()?;
    values.iter().map(Value::as_f64).collect()
}

/// The page's figure of one request: `flow`, its inputs and parameters, `points`, `depth`,
/// and `overlay=mui` for the μ(I) profile beside it (its parameters `mu_s`, … apply to it).
pub fn figure(pairs: &[(String, String)]) -> Outcome<Drawn> {
    let s = backend::read(pairs, &["flow", "points", "depth", "overlay"])?;
    let overlay = match s.extra("overlay") {
        None | Some("none") => false,
        Some("mui") => true,
        Some(other) => return Err(format!("invalid value '{other}' for overlay: none or mui")),
    };
    let mut own = s.clone();
    own.extra.retain(|(k, _)| *k != "overlay");
    if overlay {
        own.mu_i = Default::default();
        own.mu_i_given.clear();
    }
    let paper = backend::profile_setup(&own)?;
    let flow = own.extra("flow").unwrap_or_default().to_string();
    let mut note = None;
    let mut other = None;
    if overlay {
        match mu_i_counterpart(&flow) {
            Err(reason) => note = Some(reason.to_string()),
            Ok(mu_i_flow) => {
                let wall = column(&paper, "z").and_then(|z| z.last().copied());
                let o = counterpart_setup(&s, mu_i_flow, wall)?;
                let dropped = if flow == "plate" && s.inputs.vs.unwrap_or(0.0) != 0.0 {
                    " (no slip: the μ(I) plate has no Vs)"
                } else {
                    ""
                };
                match backend::profile_setup(&o) {
                    Ok(profile) => {
                        let given: Vec<String> = o
                            .inputs
                            .given()
                            .map(|(i, v)| format!("{} = {}", i.name(), shortest(v)))
                            .collect();
                        note = Some(format!("μ(I): {mu_i_flow} at {}{dropped}", given.join(", ")));
                        other = Some(profile);
                    }
                    Err(error) => note = Some(format!("μ(I) {mu_i_flow}: {error}")),
                }
            }
        }
    }
    let title = title(&flow, &own);
    let svg = draw(&title, &paper, other.as_ref()).to_svg().map_err(|e| backend::message(&e))?;
    let warnings_of = |profile: &Value| -> Vec<String> {
        let list = profile.pointer("/meta/warnings").and_then(Value::as_array).cloned().unwrap_or_default();
        list.iter().filter_map(|w| w.as_str().map(str::to_string)).collect()
    };
    let mut warnings = warnings_of(&paper);
    if let Some(o) = &other {
        warnings.extend(warnings_of(o).into_iter().map(|w| format!("μ(I): {w}")));
    }
    Ok(Drawn { svg, note, warnings })
}

/// `heap: theta = 25°, mu = 0.4`.
fn title(flow: &str, s: &Setup) -> String {
    let mut parts: Vec<String> = s
        .inputs
        .given()
        .map(|(i, v)| format!("{} = {}{}", i.spec().symbol, shortest(v), backend::input_unit(i)))
        .collect();
    for row in PARAMETERS.iter().filter(|p| s.paper_given.contains(&p.name)) {
        parts.push(format!("{} = {}", row.symbol, shortest((row.get)(&s.params))));
    }
    for row in MU_I_PARAMETERS.iter().filter(|p| s.mu_i_given.contains(&p.name)) {
        parts.push(format!("{} = {}", row.symbol, shortest((row.get)(&s.mu_i))));
    }
    format!("{flow}: {}", parts.join(", "))
}

/// The figure, 2 × 2: V, φ, u = φM − φ and the stresses against z. The paper's model is
/// solid and μ(I) dashed in every panel (one case, one style); in the stress panel the
/// colour tells τxz from τzz. μ(I) has no gap u (it is incompressible).
fn draw(title: &str, paper: &Value, mu_i: Option<&Value>) -> Figure {
    let is_mu_i = |profile: &Value| profile.pointer("/meta/closure").is_none_or(Value::is_null);
    let model = |profile: &Value| if is_mu_i(profile) { "μ(I)" } else { "JLL 2004" };
    let curve = |profile: &Value, name: &str, label: String| -> Option<Series> {
        let z = column(profile, "z")?;
        let y = column(profile, name)?;
        let series = Series::new(label, z.into_iter().zip(y).collect());
        Some(if is_mu_i(profile) && !is_mu_i(paper) { series.dashed() } else { series })
    };
    let both = |name: &str, label: &dyn Fn(&Value) -> String| -> Vec<Series> {
        let mut series: Vec<Series> = curve(paper, name, label(paper)).into_iter().collect();
        series.extend(mu_i.and_then(|p| curve(p, name, label(p))));
        series
    };
    let single = |name: &str| both(name, &|p: &Value| model(p).to_string());
    let mut panels =
        vec![Panel::new("z (D)", "V (√(gD))", single("velocity")), Panel::new("z (D)", "φ", single("phi"))];
    let gap = single("gap");
    if !gap.is_empty() {
        panels.push(Panel::new("z (D)", "u = φ_{M} − φ", gap));
    }
    let mut stresses = both("tau_xz", &|p: &Value| format!("τ_{{xz}}, {}", model(p)));
    stresses.extend(both("tau_zz", &|p: &Value| format!("τ_{{zz}}, {}", model(p))));
    panels.push(Panel::new("z (D)", "τ (ρgD)", stresses));
    Figure::new(title, panels).in_columns(2)
}
