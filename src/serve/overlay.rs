//! Which μ(I) flow the explorer sets beside a flow of the paper's model, and with what inputs.
//!
//! Why: the page overlays μ(I) where that model has the same flow (the rough plate at the
//! same θ and h; the chute at the same P and the same half-width W, the paper's wall
//! position), and says why where it has none (a heap). What: [`mu_i_counterpart`] and the
//! request of that flow. Tested by the doctest and through `/api/figure` in `tests/serve.rs`.

use super::query::Setup;

/// The μ(I) flow of the same geometry as `flow`, or why there is none.
///
/// ```
/// use granshear::serve::overlay::mu_i_counterpart;
/// assert_eq!(mu_i_counterpart("plate"), Ok("mui-plate"));
/// assert!(mu_i_counterpart("heap").is_err());
/// ```
pub fn mu_i_counterpart(flow: &str) -> Result<&'static str, &'static str> {
    match flow {
        "plate" => Ok("mui-plate"),
        "chute" => Ok("mui-chute"),
        "heap" => {
            Err("μ(I) has no heap state: under a free surface μ(I) = tan θ at every depth, so I and the \
                       shear rate are uniform and V does not decay into a layer")
        }
        name if name.starts_with("mui-") => Err("this is a μ(I) flow"),
        _ => Err("the registry has no μ(I) flow of this geometry"),
    }
}

/// The μ(I) request of the same flow as `s`: its geometry's inputs, the μ(I) parameters
/// given (the paper's are dropped), and for the chute the paper's wall position `wall` as W.
pub(super) fn counterpart_setup(s: &Setup, mu_i_flow: &str, wall: Option<f64>) -> Result<Setup, String> {
    let mut other = s.clone();
    other.params = crate::Params::default();
    other.paper_given.clear();
    other.closure = None;
    other.mu_loose = None;
    other.extra.retain(|(k, _)| *k == "points");
    other.extra.push(("flow", mu_i_flow.to_string()));
    other.inputs = Default::default();
    match mu_i_flow {
        "mui-plate" => {
            other.inputs.theta = s.inputs.theta;
            other.inputs.h = s.inputs.h;
        }
        "mui-chute" => {
            other.inputs.p = s.inputs.p;
            other.inputs.half_width = wall;
        }
        _ => return Err(format!("no μ(I) counterpart of {mu_i_flow}")),
    }
    Ok(other)
}
