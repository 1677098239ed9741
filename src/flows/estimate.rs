//! [`Estimate`]: a computed number with what is known of its accuracy and what it cost, the
//! field type of every flow's solution (closed form and general solve alike).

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
