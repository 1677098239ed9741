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
    params.validate()?;
    let p = params;
    let setting = Setting::new(p);
    let mut report = Report { params: p, checks: Vec::new() };
    // The free-surface rows need an angle in (θmin, θmax): without one, each says why.
    let heap = |rows: &dyn Fn(&Setting) -> Result<Vec<Check>>| match &setting {
        Ok(s) => rows(s).map(|r| r.into_iter().map(|c| s.at_theta(c)).collect()),
        Err(e) => Err(e.clone()),
    };
    report.add(HEAP_BALANCE, heap(&|s| heap::heap_balance(&s.params, s.theta)));
    report.add(&["eq. dens"], heap(&|s| Ok(vec![heap::heap_density(&s.params, s.theta)?])));
    report.add(&["eq. eq:FmuT"], closure::closure_limits(p).map(one));
    report.add(&["μN(φm) = 0 expectation"], closure::closure_expectation(p).map(one));
    report.add(&["eq. plog"], heap(&|s| Ok(vec![heap::logistic_residual(&s.params, s.theta)?])));
    report.add(&["eq. ltetha"], heap::heap_thickness(p).map(one));
    report.add(HEAP_VELOCITY, heap(&|s| heap::heap_velocity_and_flux(&s.params, s.theta)));
    report.add(&["eq. vsimpl"], heap(&|s| Ok(vec![heap::velocity_fit(&s.params, s.theta)?])));
    report.add(&["printed 1.4"], printed::printed_flux_coefficient(p).map(one));
    report.add(&["eq. qplate"], heap(&|s| Ok(vec![plate::plate_flux(&s.params, s.theta)?])));
    report.add(&["eq. qsimp"], heap(&|s| Ok(vec![plate::plate_small_h(&s.params, s.theta)?])));
    report.add(PLANE, plane::plane_without_gravity(p));
    report.add(&["L0 and L"], gravity::gravity_lengths(p).map(one));
    report.add(&["mass conservation"], gravity::mass_conservation(p).map(one));
    report.add(CHUTE_LAYER, chute::chute_layer(p));
    report.add(&["eq. eq:fit"], chute::chute_fit(p).map(one));
    report.add(&["z*"], chute::plug_edge(p).map(one));
    report.add(&["Fig. 8 φw/φM = 0.7"], printed::figure_8_wall(p).map(one));
    report.add(&["angle range"], scaling::angle_range(p).map(one));
    report.add(&["L ~ Q^(2/5)"], scaling::thickness_flux_scaling(p).map(one));
    report.add(
        &["Bagnold region z/L ≲ 0.2"],
        heap(&|s| Ok(vec![scaling::bagnold_region(&s.params, s.theta)?])),
    );
    report.add(
        &["exponential tail z/L ≳ 2"],
        heap(&|s| Ok(vec![scaling::exponential_tail(&s.params, s.theta)?])),
    );
    report.add(&["Basilisk bagnold_periodic.c"], external::basilisk_bagnold().map(one));
    Ok(report.checks)
}

/// The labels of the sections that give several rows, in the order they give them.
const HEAP_BALANCE: &[&str] = &["eq. stress", "eq. tzz", "eq. txz"];
const HEAP_VELOCITY: &[&str] = &["eq. velo", "eq. vheap", "eq. qheap", "eq. vprof"];
const PLANE: &[&str] = &["no-gravity shear rate", "P(S)", "S/P"];
const CHUTE_LAYER: &[&str] = &["eq. velochute", "eq. denschute", "eq. eq:phic", "shear-layer width"];

fn one(check: Check) -> Vec<Check> {
    vec![check]
}

/// The rows computed so far; a section that cannot be computed under the parameters
/// gives one [`Status::NotApplicable`] row per label, saying why in the model's terms,
/// and the report goes on.
struct Report<'a> {
    params: &'a Params,
    checks: Vec<Check>,
}

impl Report<'_> {
    fn add(&mut self, labels: &[&'static str], rows: Result<Vec<Check>>) {
        match rows {
            Ok(rows) => self.checks.extend(rows.into_iter().map(|mut row| {
                if let Status::NotApplicable { reason } = &mut row.status {
                    reason.push_str(&format!(
                        " ({})",
                        crate::report::model_terms::changed_parameters(self.params)
                    ));
                }
                row
            })),
            Err(error) => {
                let what =
                    format!("the row{} {}", if labels.len() > 1 { "s" } else { "" }, labels.join(", "));
                let reason = crate::report::model_terms::in_model_terms(&error, self.params, &what);
                self.checks.extend(labels.iter().map(|&label| Check {
                    label,
                    statement: String::new(),
                    route: "not computed".to_string(),
                    computed: String::new(),
                    status: Status::NotApplicable { reason: reason.clone() },
                    expected_to_hold: false,
                }));
            }
        }
    }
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
    let with =
        |head: String, tail: &str| if tail.is_empty() { head } else { format!("{head}: {}", cell(tail)) };
    let mut out = String::from("| statement | we computed | status |\n|---|---|---|\n");
    for c in checks {
        out.push_str(&format!(
            "| {} | {} | {} |\n",
            with(format!("**{}**", cell(c.label)), &c.statement),
            with(cell(&c.route), &c.computed),
            cell(&c.status.text())
        ));
    }
    out
}

/// The checks expected to hold whose status is not [`Status::Holds`] (a
/// [`Status::NotApplicable`] row is never expected to hold: nothing was checked).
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
    checks
        .iter()
        .filter(|c| {
            c.expected_to_hold && !matches!(c.status, Status::Holds { .. } | Status::NotApplicable { .. })
        })
        .collect()
}
