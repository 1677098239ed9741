//! Errors of the solvers said in the model's terms: which parameters, which range, why.
//!
//! Why: a row of `granshear verify` or a scene computed at parameters far from the paper's
//! (μ = 10, μN/μT = 1e-300, F0 = 1e3) can reach a solver that has nothing to solve there: a
//! root bracket that does not change sign, a step size that underflows, a function that
//! overflows to NaN. Those messages speak of the solver (`b = inf`, `x_out.len()`,
//! "f is NaN at x = 5.43") and give a user nothing to change. [`in_model_terms`] keeps an
//! error that already names a model input or parameter and its range, and replaces any
//! other by what failed in the model (no root of its equation in its range, a profile that
//! leaves the floating-point range, an integration that does not converge) and the
//! parameters it was computed at that differ from the paper's defaults (the ones the user
//! changed).
//!
//! How tested: the unit tests below, and `tests/verify.rs`, whose parameter grid asserts
//! that no report cell carries a solver-internal message.

use crate::error::Error;
use crate::model::inputs::{Input, PARAMETERS};
use crate::model::Params;

/// Words of the solvers' own messages (root brackets, output grids, step sizes, NaN
/// arguments) that [`in_model_terms`] keeps from a user: the tests and fuzz targets assert
/// that none reaches a report cell or a scene's error.
pub const SOLVER_WORDS: [&str; 8] = [
    "x_out",
    "bracket end",
    "Brent:",
    "step size",
    "is NaN at",
    "does not change sign",
    "while searching a root",
    "DOP853 integration",
];

/// The names a user gives: the model's parameters, its inputs and the rows' fixed inputs
/// (`φw`, `φ0`, … as the verify rows name them).
fn is_model_name(name: &str) -> bool {
    PARAMETERS.iter().any(|s| s.name == name)
        || Input::from_name(name).is_some()
        || ["theta", "theta_min", "theta_max", "φw", "φ0", "P", "S", "h", "Vs", "θ"].contains(&name)
}

/// Whether `error` already speaks of the model: a model input or parameter and its
/// range, a rheology with no stationary state, a missing or unused input.
///
/// ```
/// use granshear::{Error, error::Range, report::model_terms::speaks_of_the_model};
/// assert!(speaks_of_the_model(&Error::out_of_range("mu", -1.0, Range::at_least(0.0), "")));
/// assert!(!speaks_of_the_model(&Error::out_of_range("b", f64::INFINITY, Range::open(0.0, 1.0), "")));
/// assert!(!speaks_of_the_model(&Error::NoSolution("f does not change sign".into())));
/// ```
pub fn speaks_of_the_model(error: &Error) -> bool {
    match error {
        Error::OutOfRange { name, .. } | Error::InvalidInput { name, .. } | Error::Overflow { name, .. } => {
            is_model_name(name)
        }
        Error::MissingInput { .. }
        | Error::UnusedInput { .. }
        | Error::NoStationaryState { .. }
        | Error::Conflict { .. }
        | Error::Unavailable { .. } => true,
        _ => false,
    }
}

/// The parameters of `p` that differ from [`Params::default`], as `μ = 10, F0 = 1e3`
/// (`the paper's default parameters` when none does).
///
/// ```
/// use granshear::{Params, report::model_terms::changed_parameters};
/// let p = Params { mu: 10.0, ..Params::default() };
/// assert_eq!(changed_parameters(&p), "mu = 10");
/// ```
pub fn changed_parameters(p: &Params) -> String {
    let default = Params::default();
    let changed: Vec<String> = PARAMETERS
        .iter()
        .filter(|s| (s.get)(p).to_bits() != (s.get)(&default).to_bits())
        .map(|s| format!("{} = {}", s.name, crate::format::shortest((s.get)(p))))
        .collect();
    if changed.is_empty() {
        "the paper's default parameters".to_string()
    } else {
        changed.join(", ")
    }
}

/// What failed, in the model's words, for an error that does not speak of the model.
fn cause(error: &Error) -> &'static str {
    match error {
        Error::NoSolution(_) => "the model's equation has no root in its range there",
        Error::NonFinite { .. } | Error::Overflow { .. } => {
            "the profile leaves the floating-point range there (an overflow or 0/0)"
        }
        Error::NoConvergence { .. } => "the integration in depth does not reach its accuracy there",
        _ => "its solver has no valid start there (a range end is not finite)",
    }
}

/// `error` as a user can act on it: kept when it already names a model input or
/// parameter ([`speaks_of_the_model`]); else `what` (the computation, e.g. `the chute's
/// shear layer at P = 3`) cannot be computed at the parameters the user changed, and why.
///
/// ```
/// use granshear::{Error, Params, report::model_terms::in_model_terms};
/// let p = Params { mu: 2.0, ..Params::default() };
/// let e = Error::NoSolution("f does not change sign on [0, 1]".into());
/// let text = in_model_terms(&e, &p, "the heap's surface compaction");
/// assert_eq!(text, "the heap's surface compaction cannot be computed at mu = 2: \
///                   the model's equation has no root in its range there");
/// ```
pub fn in_model_terms(error: &Error, p: &Params, what: &str) -> String {
    if speaks_of_the_model(error) {
        error.to_string()
    } else {
        format!("{what} cannot be computed at {}: {}", changed_parameters(p), cause(error))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Range;

    #[test]
    fn solver_messages_are_replaced_and_model_ones_kept() {
        let p = Params { f0: 1e3, ..Params::default() };
        let internal = [
            Error::out_of_range("x_out.len()", 0.0, Range::at_least(1.0), ""),
            Error::NonFinite { method: "Brent", detail: "f is NaN at x = 5.43".into() },
            Error::NoConvergence { method: "DOP853", detail: "step size underflow".into() },
        ];
        for e in internal {
            let text = in_model_terms(&e, &p, "the heap rows");
            assert!(
                text.contains("f0 = 1e3") && !text.contains("x_out") && !text.contains("Brent"),
                "{text}"
            );
            assert!(!text.contains("underflow") && !text.contains("NaN"), "{text}");
        }
        let model = Error::out_of_range("mu", -1.0, Range::at_least(0.0), "");
        assert_eq!(in_model_terms(&model, &p, "x"), model.to_string());
    }
}
