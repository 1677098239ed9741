//! Parameter fitting: calibrate the model's parameters to data, with uncertainties
//! (`granshear fit`).
//!
//! Why: a model is useful on real data only once its parameters (φm, φM, F0, μT0, μ,
//! μN/μT) are calibrated, and a calibration is useful only with its standard errors and
//! correlations. What: nonlinear least squares by Levenberg–Marquardt, in the style of
//! argmin — a problem trait and a pluggable solver:
//!
//! - [`problem`]: the [`FitProblem`](problem::FitProblem) trait (names, weighted
//!   residuals, a Jacobian defaulting to central differences);
//! - [`transform`]: bounds from each parameter's valid range, by transformation;
//! - [`solver`]: Levenberg–Marquardt (the `levenberg-marquardt` crate) with the checks
//!   that name why a fit cannot be done, and the covariance at the optimum;
//! - [`result`]: [`FitResult`](result::FitResult) (values, errors, correlation, χ², …);
//! - [`data`]: CSV data (swept inputs, `value`, optional `sigma`);
//! - [`quantity`]: the problems of any named quantity and of a profile column;
//! - [`inertial`]: the model as a μ(I) law and its fit to (I, μ_eff) data;
//! - [`cli`]: `granshear fit` as a library function, and [`plot`] its figure.
//!
//! How it was tested: `tests/fit.rs` recovers known parameters from synthetic noisy data
//! of several quantities within 3 standard errors, checks the standard errors against a
//! Monte-Carlo spread over noisy replicas, recovers exact data to 1e-8, and takes every
//! error path; `benches/fit.rs` times a closed-form and a profile fit.
//!
//! ```
//! use granshear::fit::{data::Dataset, quantity::{QuantityFit, ModelChoice}, solver::fit};
//! use granshear::{Params, eval::Inputs};
//! // θmin = atan μ measured three times: the fit returns μ = tan(mean).
//! let data = Dataset::new(vec![], vec![vec![]; 3], vec![0.340, 0.345, 0.350], None, "x")?;
//! let problem = QuantityFit::new("theta-min", data, &["mu"], Params::default(),
//!     Inputs::default(), ModelChoice::default())?;
//! let result = fit(&problem, &problem.start(&[])?)?;
//! assert!((result.values[0] - 0.345f64.tan()).abs() < 1e-4);
//! # Ok::<(), granshear::Error>(())
//! ```

#[cfg(feature = "cli")]
pub mod cli;
pub mod data;
pub mod inertial;
#[cfg(feature = "plots")]
pub mod plot;
pub mod problem;
pub mod quantity;
pub mod result;
pub mod solver;
pub mod transform;
