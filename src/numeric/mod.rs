//! Numerical building blocks, and below them in [`flows`] the general-closure solvers.
//!
//! - [`quad`]: tanh-sinh quadrature whose integrand sees its exact distance to each end,
//!   for the endpoint singularities of every flow integral (log at φM, square-root zeros).
//! - [`roots`]: bracketed Brent (zeroin) with relative and absolute tolerances.
//! - [`ode`]: adaptive DOP853 with dense output and event location.
//! - [`cumulative`]: running integrals at many points from piecewise Chebyshev
//!   antiderivatives, for profiles.
//! - [`grid`]: equally spaced grids with exact ends.
//! - [`bvp`]: two-point boundary-value problems g″ = S(z, g), finite volumes, Newton, Richardson.
//!
//! The building blocks know nothing of the model (no `crate::model` import); the flow
//! solvers of [`flows`] (free surface, gravity shear, chute, and the [`flows::profile::Profile`]
//! they return) sit one layer up, on top of the model, at one path each
//! (`numeric::flows::free_surface`, …).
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

pub mod bvp;
pub mod cumulative;
pub mod flows;
pub mod grid;
pub mod ode;
pub mod quad;
pub mod roots;
