//! Which μ(I) flow the explorer sets beside a flow of the paper's model, and with what inputs.
//!
//! Why: the page overlays μ(I) where that model has the same flow (the rough plate at the
//! same θ and h; the chute at the same P and the same half-width W, the paper's wall
//! position), and says why where it has none (a heap). What: [`mu_i_counterpart`] and
//! [`counterpart_query`], the query of that flow. Tested by the doctest and through
//! `/api/figure` in `tests/serve.rs`.

use crate::format::shortest;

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
        name if name.starts_with("ngf-") => {
            Err("an NGF flow: the overlay sets μ(I) beside the paper's flows only")
        }
        _ => Err("the registry has no μ(I) flow of this geometry"),
    }
}

/// The query of `mu_i_flow` beside the paper's request `pairs`: the geometry's inputs (the
/// plate's θ and h, with no slip; the chute's P, and `wall`, the paper's wall position, as
/// W), the grid points, and the μ(I) parameters `mu_i` given.
///
/// ```
/// use granshear::serve::overlay::counterpart_query;
/// let pair = |k: &str, v: &str| (k.to_string(), v.to_string());
/// let paper = [pair("flow", "chute"), pair("p", "3"), pair("phi_w", "0.55"), pair("mu", "0.4")];
/// let q = counterpart_query("mui-chute", &paper, &[pair("mu_s", "0.3")], Some(2.5));
/// assert_eq!(q, [pair("flow", "mui-chute"), pair("p", "3"), pair("half_width", "2.5"), pair("mu_s", "0.3")]);
/// ```
pub fn counterpart_query(
    mu_i_flow: &str,
    pairs: &[(String, String)],
    mu_i: &[(String, String)],
    wall: Option<f64>,
) -> Vec<(String, String)> {
    let carried: &[&str] = match mu_i_flow {
        "mui-plate" => &["theta", "h", "points"],
        _ => &["p", "points"],
    };
    let mut query = vec![("flow".to_string(), mu_i_flow.to_string())];
    query.extend(pairs.iter().filter(|(k, _)| carried.contains(&k.as_str())).cloned());
    if let (Some(w), "mui-chute") = (wall, mu_i_flow) {
        query.push(("half_width".to_string(), shortest(w)));
    }
    query.extend(mu_i.iter().cloned());
    query
}
