//! One problem type per flow — [`heap`], [`plate`], [`plane`], [`gravity`], [`chute`] —
//! above the closed forms of [`crate::analytic`] and the general-closure solvers of
//! [`crate::numeric::flows`], which stay the two implementations underneath.
//!
//! Each problem is built once from validated parameters and inputs and a closure
//! (`new` from [`Params`](crate::Params) and a [`ClosureSpec`](crate::model::ClosureSpec),
//! or `with_closure` from any [`Closure`](crate::model::Closure)); then
//!
//! - `closed_form()` gives the paper's closed form, infallibly, as `Some` when the closure
//!   is the paper's (`None` otherwise: there is no closed form to give);
//! - `solve()` gives the general-closure solution, for any closure;
//!
//! and both return the same solution type, whose [`Estimate`]s carry an error estimate
//! where the method gives one (closed forms in floating point give none). Tested by the
//! doctests here (closed form against general solve for the paper's closure) and through
//! `granshear::eval`, which computes every flow quantity with them.

pub mod chute;
pub mod gravity;
pub mod heap;
pub mod plane;
pub mod plate;

use crate::numeric::quad::Integral;
use serde::Serialize;

/// A computed number with what is known of its accuracy and what it cost.
///
/// ```
/// use granshear::flows::Estimate;
/// let e = Estimate::exact(2.0);
/// assert_eq!((e.value, e.error_estimate, e.converged), (2.0, None, true));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    /// The value.
    pub value: f64,
    /// An estimate of its absolute error, where the method gives one.
    pub error_estimate: Option<f64>,
    /// Closure evaluations spent (0 for closed forms).
    pub evaluations: u32,
    /// Whether the method reached its tolerance.
    pub converged: bool,
}

impl Estimate {
    /// A closed-form value: no error estimate, no evaluations.
    pub fn exact(value: f64) -> Self {
        Estimate { value, error_estimate: None, evaluations: 0, converged: true }
    }

    /// A value with an error estimate.
    ///
    /// ```
    /// let e = granshear::flows::Estimate::estimated(1.0, 1e-15, 12);
    /// assert_eq!(e.error_estimate, Some(1e-15));
    /// ```
    pub fn estimated(value: f64, error_estimate: f64, evaluations: u32) -> Self {
        Estimate { value, error_estimate: Some(error_estimate), evaluations, converged: true }
    }
}

impl From<Integral> for Estimate {
    fn from(i: Integral) -> Self {
        Estimate {
            value: i.value,
            error_estimate: Some(i.error_estimate),
            evaluations: i.evaluations,
            converged: i.converged,
        }
    }
}
