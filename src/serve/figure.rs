//! The explorer's figure: the profile of the page's flow as the reports draw profiles, with
//! the μ(I) profile of the same flow overlaid on request.
//!
//! Why served: the page shows the same figure writer's output as `reports/`
//! ([`crate::report::figure`], used through its public model only), so what a reader sees
//! in the browser is what a scene would print, with no chart library in the page. What:
//! [`figure`] computes the profile through the request layer, the μ(I) flow that
//! [`super::overlay`] pairs with it, and draws V, φ, u = φM − φ and the stresses against z.
//! Tested through `/api/figure` in `tests/serve.rs`.

use super::backend::{self, Outcome, Pairs};
use super::overlay::{counterpart_query, mu_i_counterpart};
use crate::api::{Name, ProfileOutcome};
use crate::format::shortest;
use crate::report::figure::{Figure, Panel, Series};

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

/// The page's figure of one request: `flow`, its inputs and parameters, `points`, `depth`,
/// and `overlay=mui` for the μ(I) profile of the same flow beside it (the μ(I) parameters
/// `mu_s`, … then apply to that one).
pub fn figure(pairs: &Pairs) -> Outcome<Drawn> {
    let overlay = match backend::key(pairs, "overlay") {
        None | Some("none") => false,
        Some("mui") => true,
        Some(other) => return Err(format!("invalid value '{other}' for overlay: none or mui")),
    };
    let is_mu_i = |k: &str| matches!(Name::resolve(k), Ok(Name::MuIParam(_)));
    let (mu_i, own): (Vec<_>, Vec<_>) =
        pairs.iter().filter(|(k, _)| k != "overlay").cloned().partition(|(k, _)| overlay && is_mu_i(k));
    let paper = backend::profile_outcome(&own)?;
    let mut note = None;
    let mut other = None;
    if overlay {
        match mu_i_counterpart(paper.meta.flow) {
            Err(reason) => note = Some(reason.to_string()),
            Ok(mu_i_flow) => {
                let query = counterpart_query(mu_i_flow, &own, &mu_i, paper.profile.z.last().copied());
                let given: Vec<String> = query
                    .iter()
                    .filter(|(k, _)| k != "flow" && k != "points")
                    .map(|(k, v)| format!("{k} = {v}"))
                    .collect();
                let slip = if paper.meta.flow == "plate" && paper.meta.inputs.vs.is_some_and(|v| v != 0.0) {
                    " (no slip: the μ(I) plate has no Vs)"
                } else {
                    ""
                };
                match backend::profile_outcome(&query) {
                    Ok(profile) => {
                        note = Some(format!("μ(I): {mu_i_flow} at {}{slip}", given.join(", ")));
                        other = Some(profile);
                    }
                    Err(error) => note = Some(format!("μ(I) {mu_i_flow}: {error}")),
                }
            }
        }
    }
    let svg = draw(&title(&own), &paper, other.as_ref()).to_svg().map_err(|e| crate::api::message(&e))?;
    let mut warnings = paper.meta.warnings.clone();
    if let Some(o) = &other {
        warnings.extend(o.meta.warnings.iter().map(|w| format!("μ(I): {w}")));
    }
    Ok(Drawn { svg, note, warnings })
}

/// `heap: θ = 25°, μ = 0.4`: the flow and what the request set, in the paper's symbols.
fn title(pairs: &Pairs) -> String {
    let flow = backend::key(pairs, "flow").unwrap_or_default();
    let parts: Vec<String> = pairs
        .iter()
        .filter_map(|(k, v)| {
            let value = v.trim().parse::<f64>().ok().map(shortest)?;
            match Name::resolve(k).ok()? {
                Name::Input(i) if i.spec().unit == crate::eval::Unit::Angle => {
                    Some(format!("{} = {value}°", i.spec().symbol))
                }
                Name::Input(i) => Some(format!("{} = {value}", i.spec().symbol)),
                Name::Param(p) => Some(format!("{} = {value}", p.symbol)),
                Name::MuIParam(p) => Some(format!("{} = {value}", p.symbol)),
                Name::MuLoose => Some(format!("μ(φ_{{m}}) = {value}")),
                _ => None,
            }
        })
        .collect();
    format!("{flow}: {}", parts.join(", "))
}

/// The figure, 2 × 2: V, φ, u = φM − φ and the stresses against z. The paper's model is
/// solid and μ(I) dashed in every panel (one case, one style); in the stress panel the
/// colour tells τxz from τzz. μ(I) has no gap u (it is incompressible).
fn draw(title: &str, paper: &ProfileOutcome, mu_i: Option<&ProfileOutcome>) -> Figure {
    let model = |p: &ProfileOutcome| if p.meta.closure.is_none() { "μ(I)" } else { "JLL 2004" };
    let curve = |p: &ProfileOutcome, name: &str, label: String| -> Option<Series> {
        let (_, values) = p.columns().into_iter().find(|(n, _)| *n == name)?;
        let series = Series::new(label, p.profile.z.iter().copied().zip(values.iter().copied()).collect());
        Some(if std::ptr::eq(p, paper) { series } else { series.dashed() })
    };
    let both = |name: &str, label: &dyn Fn(&ProfileOutcome) -> String| -> Vec<Series> {
        let mut series: Vec<Series> = curve(paper, name, label(paper)).into_iter().collect();
        series.extend(mu_i.and_then(|p| curve(p, name, label(p))));
        series
    };
    let single = |name: &str| both(name, &|p: &ProfileOutcome| model(p).to_string());
    let mut panels =
        vec![Panel::new("z (D)", "V (√(gD))", single("velocity")), Panel::new("z (D)", "φ", single("phi"))];
    let gap = single("gap");
    if !gap.is_empty() {
        panels.push(Panel::new("z (D)", "u = φ_{M} − φ", gap));
    }
    let mut stresses = both("tau_xz", &|p: &ProfileOutcome| format!("τ_{{xz}}, {}", model(p)));
    stresses.extend(both("tau_zz", &|p: &ProfileOutcome| format!("τ_{{zz}}, {}", model(p))));
    panels.push(Panel::new("z (D)", "τ (ρgD)", stresses));
    Figure::new(title, panels).in_columns(2)
}
