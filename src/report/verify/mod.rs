//! The verification report: every numbered equation and printed number of the paper,
//! each checked by a route independent of the formula it checks.
//!
//! A row states what the paper says, how we checked it (the general-closure numeric path,
//! an ODE residual on a computed profile, or a limit), what we computed, and a status:
//!
//! - [`Status::Holds`]: the measured largest error, rounded up to a power of ten;
//! - [`Status::Approximation`]: a fit or scaling the paper presents as approximate ("can be
//!   fitted by", "≈", "∼", "-like"), whose largest error, relative to the quantity's scale, is
//!   within 10 %, with that error and where it occurs;
//! - [`Status::Disagrees`]: the paper's statement and what we compute instead (also a fit or
//!   scaling whose error exceeds 10 %, and a printed number that does not round to what the
//!   paper prints).
//!
//! Every verdict and every number in the prose is computed under the parameters given to
//! [`run_with`] ([`run`]: the default 3D set φm = 0.5, φM = 0.65, F0 = μT0 = 1, μ = 0.36,
//! μN/μT = 4.7). The free-surface rows use θ = 25°, or the middle of (θmin, θmax) when 25° is
//! outside it, and then say so; a fixed input of a row that falls outside its range under
//! the given parameters is replaced, and the row says by what.
//!
//! Derivatives of computed profiles are central fourth-order differences with one Richardson
//! step (sixth order), on the profile the general solvers return, so a residual measures the
//! solver against the equation, never the formula against itself.
//!
//! The rows live by section: `support` (status, row and verdict helpers, stencils, the
//! Richardson derivative), then `closure`, `heap`, `printed`, `plate`, `plane`, `gravity`,
//! `chute`, `scaling` (the angle range and the scalings of the discussion) and `external`
//! (numbers published outside the paper: Basilisk's μ(I) `bagnold_periodic.c`).
//!
//! ```
//! use granshear::report::verify;
//! let checks = verify::run()?;
//! assert!(verify::failures(&checks).is_empty());
//! println!("{}", verify::render_table(&checks));
//! # Ok::<(), granshear::Error>(())
//! ```

mod chute;
mod closure;
mod external;
mod gravity;
mod heap;
mod plane;
mod plate;
mod printed;
mod scaling;
mod support;

use crate::error::Result;
use crate::model::Params;
use support::Setting;
pub use support::{Check, Status};

/// Every check of the report at the default parameters, in the paper's order; deterministic.
///
/// ```
/// let checks = granshear::report::verify::run()?;
/// assert!(checks.iter().any(|c| c.label == "eq. qheap"));
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn run() -> Result<Vec<Check>> {
    run_with(&Params::default())
}

/// Every check of the report under `params`, in the paper's order; deterministic.
///
/// Each row compares the paper's printed number or claim with what is computed under
/// `params`. The free-surface rows use θ = 25° when θmin < 25° < θmax, else the middle of
/// (θmin, θmax), and then say so; a row's fixed input (φ0 = 0.6, P = 3, φw = 0.55, …) that
/// falls outside its range under `params` is replaced, and the row says by what.
///
/// ```
/// use granshear::{report::verify, Params};
/// let p = Params { mu: 0.5, dilatancy: 3.0, ..Params::default() };
/// let checks = verify::run_with(&p)?;
/// let angles = checks.iter().find(|c| c.label == "angle range").expect("a row");
/// assert!(angles.computed.contains("μ = 0.5, μN/μT = 3"));
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn run_with(params: &Params) -> Result<Vec<Check>> {
    let setting = Setting::new(params)?;
    let (p, theta) = (&setting.params, setting.theta);
    let at_theta = |rows: Vec<Check>| rows.into_iter().map(|c| setting.at_theta(c));
    let mut checks = Vec::new();
    checks.extend(at_theta(heap::heap_balance(p, theta)?));
    checks.extend(at_theta(vec![heap::heap_density(p, theta)?]));
    checks.push(closure::closure_limits(p)?);
    checks.push(closure::closure_expectation(p)?);
    checks.extend(at_theta(vec![heap::logistic_residual(p, theta)?]));
    checks.push(heap::heap_thickness(p)?);
    checks.extend(at_theta(heap::heap_velocity_and_flux(p, theta)?));
    checks.extend(at_theta(vec![heap::velocity_fit(p, theta)?]));
    checks.push(printed::printed_flux_coefficient(p)?);
    checks.extend(at_theta(vec![plate::plate_flux(p, theta)?, plate::plate_small_h(p, theta)?]));
    checks.extend(plane::plane_without_gravity(p)?);
    checks.push(gravity::gravity_lengths(p)?);
    checks.push(gravity::mass_conservation(p)?);
    checks.extend(chute::chute_layer(p)?);
    checks.push(chute::chute_fit(p)?);
    checks.push(chute::plug_edge(p)?);
    checks.push(printed::figure_8_wall(p)?);
    checks.push(scaling::angle_range(p)?);
    checks.push(scaling::thickness_flux_scaling(p)?);
    checks.extend(at_theta(vec![scaling::bagnold_region(p, theta)?, scaling::exponential_tail(p, theta)?]));
    checks.push(external::basilisk_bagnold()?);
    Ok(checks)
}

/// The report as a Markdown table: statement | we computed | status.
///
/// ```
/// use granshear::report::verify::{render_table, Check, Status};
/// let row = Check { label: "eq. plog", statement: "φ(0) = φm".into(), route: "ODE".into(),
///                   computed: "0.5".into(), status: Status::Holds { tolerance: 1e-16 },
///                   expected_to_hold: true };
/// let table = render_table(&[row]);
/// assert!(table.contains("| **eq. plog**: φ(0) = φm | ODE: 0.5 | holds to 1e-16 |"));
/// ```
pub fn render_table(checks: &[Check]) -> String {
    let cell = |s: &str| s.replace('|', "\\|").replace('\n', " ");
    let mut out = String::from("| statement | we computed | status |\n|---|---|---|\n");
    for c in checks {
        out.push_str(&format!(
            "| **{}**: {} | {}: {} | {} |\n",
            cell(c.label),
            cell(&c.statement),
            cell(&c.route),
            cell(&c.computed),
            cell(&c.status.text())
        ));
    }
    out
}

/// The checks expected to hold whose status is not [`Status::Holds`].
///
/// ```
/// use granshear::report::verify::{failures, Check, Status};
/// let row = Check { label: "x", statement: String::new(), route: String::new(),
///                   computed: String::new(),
///                   status: Status::Approximation { max_error: 0.1, at: "z = 0".into() },
///                   expected_to_hold: true };
/// assert_eq!(failures(&[row]).len(), 1);
/// ```
pub fn failures(checks: &[Check]) -> Vec<&Check> {
    checks.iter().filter(|c| c.expected_to_hold && !matches!(c.status, Status::Holds { .. })).collect()
}
