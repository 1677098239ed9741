//! Numerical building blocks and the general-closure solvers.
//!
//! - [`quad`]: tanh-sinh quadrature whose integrand sees its exact distance to each end,
//!   for the endpoint singularities of every flow integral (log at φM, square-root zeros).
//! - [`roots`]: bracketed Brent (zeroin) with relative and absolute tolerances.
//! - [`ode`]: adaptive DOP853 with dense output and event location.
//! - [`cumulative`]: running integrals at many points from piecewise Chebyshev
//!   antiderivatives, for profiles.
//!
//! All three exist because the crates we measured lose digits exactly where granshear's
//! integrands and equations are delicate (`quadrature` 0.1.2 cuts its transform short of
//! the ends; `roots` 0.0.8 uses one absolute tolerance for x and f; `ode_solvers` 0.6.2
//! extrapolated its last point; `russell_ode` needs BLAS/LAPACK). Each module's docs list
//! what was measured; the tests in `tests/numeric_*.rs` reproduce those numbers.
//!
//! ```
//! use granshear::numeric::{quad::TanhSinh, roots::Brent};
//! let i = TanhSinh::default().integrate_fn(|x| x.cos(), 0.0, 1.0);
//! let r = Brent::default().find(|x| x.cos() - x, 0.0, 1.0).unwrap();
//! assert!((i.value - 1f64.sin()).abs() < 1e-15 && (r.value.cos() - r.value).abs() < 1e-15);
//! ```

pub mod chute;
pub mod cumulative;
pub mod free_surface;
pub mod gravity;
pub mod ode;
pub mod profile;
pub mod quad;
pub mod roots;

use crate::model::Compaction;
use quad::{Integral, TanhSinh};

/// ∫ f(φ) dφ over the gaps [u_low, u_high], each node's compaction built from its exact
/// gap, as every flow integral is taken. The error estimate adds to the rule's own a floor
/// of 8 ulps of the value for the rounding inside the integrand (logarithms, square roots,
/// quotients), which no refinement of the rule can see.
pub(crate) fn integrate_over_gap(
    rule: &TanhSinh,
    phi_max: f64,
    f: impl Fn(Compaction) -> f64,
    u_low: f64,
    u_high: f64,
) -> Integral {
    let integral = rule.integrate(|u, _, _| f(Compaction::from_gap(phi_max, u)), u_low, u_high);
    Integral {
        error_estimate: integral.error_estimate + 8.0 * f64::EPSILON * integral.value.abs(),
        ..integral
    }
}
