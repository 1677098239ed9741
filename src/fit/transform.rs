//! Bounds by transformation: each bounded parameter p is moved by the solver through an
//! unbounded coordinate y, so that no trial step can leave its valid range.
//!
//! We **transform, never clamp**: a clamp would stall the solver on the bound with a
//! zero Jacobian column and hide that the data pull the parameter out of its range. The
//! maps, chosen from each parameter's [`Range`] (the ranges of
//! [`Params::validate`](crate::Params::validate)):
//!
//! | range | map | dp/dy |
//! |---|---|---|
//! | (a, b), e.g. φM ∈ (0, 1), φm ∈ (0, 1) | p = a + (b − a)/(1 + e^{−y}) (logistic) | (p − a)(b − p)/(b − a) |
//! | (a, ∞) or [a, ∞), e.g. F0, μT0, μN/μT > 0, μ ≥ 0 | p = a + e^{y} | p − a |
//! | (−∞, b) | p = b − e^{−y} | b − p |
//! | (−∞, ∞) | p = y | 1 |
//!
//! A closed bound (μ ≥ 0) is treated as open: μ = 0 exactly is reached only as y → −∞,
//! which the solver reports as the fit leaving the valid range ([`Bound::at_edge`]).
//! Constraints that couple parameters or involve the data (φm < φM; θmin < θ < θmax,
//! which move with μ and μN/μT) are not transformed: a trial step that violates them is
//! rejected by the solver (see [`super::solver`]).
//!
//! Standard errors are mapped back by the delta method at the optimum: with
//! D = diag(dp/dy), Cov(p) = D Cov(y) D = (JₚᵀJₚ)⁻¹, so the solver computes the
//! covariance directly from the Jacobian in the natural parameters, which is the same
//! to first order and does not depend on the transform.

use crate::error::Range;

/// The map of one parameter between its natural value p and the solver's coordinate y.
///
/// ```
/// use granshear::{error::Range, fit::transform::Bound};
/// let b = Bound::from_range(&Range::open(0.0, 1.0));
/// let y = b.to_internal(0.65);
/// assert!((b.to_natural(y) - 0.65).abs() < 1e-15);
/// assert!(b.to_natural(1e3) < 1.0 || b.to_natural(1e3) == 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// p = y.
    Free,
    /// p = low + e^y.
    Lower(f64),
    /// p = high − e^{−y}.
    Upper(f64),
    /// p = low + (high − low)·logistic(y).
    Interval(f64, f64),
}

/// |y| beyond which a parameter counts as driven to its bound: e^{−25} ≈ 1.4e-11 of the
/// interval (or of the distance scale 1) is closer than any physical fit resolves.
const EDGE: f64 = 25.0;

impl Bound {
    /// The map for a valid range (openness of the ends aside, see the module doc).
    ///
    /// ```
    /// use granshear::{error::Range, fit::transform::Bound};
    /// assert_eq!(Bound::from_range(&Range::at_least(0.0)), Bound::Lower(0.0));
    /// ```
    pub fn from_range(range: &Range) -> Bound {
        match (range.low.is_finite(), range.high.is_finite()) {
            (true, true) => Bound::Interval(range.low, range.high),
            (true, false) => Bound::Lower(range.low),
            (false, true) => Bound::Upper(range.high),
            (false, false) => Bound::Free,
        }
    }

    /// y of a natural value p (p must lie strictly inside the range).
    ///
    /// ```
    /// use granshear::fit::transform::Bound;
    /// assert_eq!(Bound::Lower(0.0).to_internal(1.0), 0.0);
    /// ```
    pub fn to_internal(&self, p: f64) -> f64 {
        match *self {
            Bound::Free => p,
            Bound::Lower(a) => (p - a).ln(),
            Bound::Upper(b) => -(b - p).ln(),
            Bound::Interval(a, b) => ((p - a) / (b - p)).ln(),
        }
    }

    /// p of a coordinate y.
    ///
    /// ```
    /// use granshear::fit::transform::Bound;
    /// assert_eq!(Bound::Interval(0.0, 2.0).to_natural(0.0), 1.0);
    /// ```
    pub fn to_natural(&self, y: f64) -> f64 {
        match *self {
            Bound::Free => y,
            Bound::Lower(a) => a + y.exp(),
            Bound::Upper(b) => b - (-y).exp(),
            // 1/(1 + e^{−y}) without overflow for large |y|.
            Bound::Interval(a, b) => {
                let s = if y >= 0.0 { 1.0 / (1.0 + (-y).exp()) } else { y.exp() / (1.0 + y.exp()) };
                a + (b - a) * s
            }
        }
    }

    /// dp/dy at the natural value p (the delta method's factor).
    ///
    /// ```
    /// use granshear::fit::transform::Bound;
    /// assert_eq!(Bound::Lower(0.0).slope(3.0), 3.0);
    /// ```
    pub fn slope(&self, p: f64) -> f64 {
        match *self {
            Bound::Free => 1.0,
            Bound::Lower(a) => p - a,
            Bound::Upper(b) => b - p,
            Bound::Interval(a, b) => (p - a) * (b - p) / (b - a),
        }
    }

    /// Whether the coordinate y has run so far that p sits at its bound (see the module doc).
    ///
    /// ```
    /// use granshear::fit::transform::Bound;
    /// assert!(Bound::Lower(0.0).at_edge(-40.0) && !Bound::Free.at_edge(-40.0));
    /// ```
    pub fn at_edge(&self, y: f64) -> bool {
        match *self {
            Bound::Free => false,
            // Both ends: a parameter run off to e^{25} times its scale left the range too.
            Bound::Lower(_) | Bound::Upper(_) | Bound::Interval(..) => y.abs() > EDGE,
        }
    }
}
