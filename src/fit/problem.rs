//! The least-squares problem a fit solves: named parameters, a residual vector and its
//! Jacobian.
//!
//! A [`FitProblem`] says only what the model predicts; the solver ([`super::solver`])
//! decides how to move the parameters. The residuals are weighted,
//! rᵢ = (model(xᵢ; p) − yᵢ)/σᵢ (σᵢ = 1 without a `sigma` column), so that χ² = Σ rᵢ².
//!
//! ## The default Jacobian: central differences
//!
//! [`FitProblem::jacobian`] defaults to [`central_difference_jacobian`]: column j is
//! (r(p + hⱼeⱼ) − r(p − hⱼeⱼ))/(2hⱼ) with hⱼ = ε^{1/3}·max(|pⱼ|, sⱼ), ε the machine epsilon
//! and sⱼ the parameter's typical scale ([`FitProblem::parameter_scales`], default 1).
//! The step balances the truncation error hⱼ² r‴/6 against the rounding ε|r|/hⱼ, so the
//! derivative carries a relative error of order ε^{2/3} ≈ 4e-11 for residuals computed to
//! full precision (more when the model itself is a quadrature or an ODE with tolerance τ:
//! then ≈ τ/hⱼ). Where one side of the step leaves the model's valid range (a parameter at
//! μ = 0, a θ right at θmin), the column falls back to the one-sided difference on the
//! valid side (error of order ε^{1/2}); if neither side is valid the error is returned.
//!
//! Tested by `tests/fit.rs` (exact data recover the parameters to 1e-8, which needs the
//! Jacobian right to better than that near the optimum only through the stopping test).

use crate::error::{Error, Range, Result};
use crate::model::Params;
use nalgebra::DMatrix;

/// A nonlinear least-squares problem: minimise χ²(p) = Σ rᵢ(p)² over the free parameters p.
///
/// ```
/// use granshear::fit::problem::FitProblem;
/// use granshear::error::Result;
/// /// y = a·x fitted to (1, 2), (2, 4).
/// struct Line;
/// impl FitProblem for Line {
///     fn parameter_names(&self) -> &[&'static str] { &["a"] }
///     fn residuals(&self, p: &[f64]) -> Result<Vec<f64>> {
///         Ok(vec![p[0] * 1.0 - 2.0, p[0] * 2.0 - 4.0])
///     }
/// }
/// let j = Line.jacobian(&[1.0])?;
/// assert!((j[(1, 0)] - 2.0).abs() < 1e-9);
/// # Ok::<(), granshear::Error>(())
/// ```
pub trait FitProblem {
    /// The free parameters' names, in the order of `p`.
    fn parameter_names(&self) -> &[&'static str];

    /// The weighted residuals rᵢ = (model − data)/σ at parameters `p`; an error where `p`
    /// (or a data point with it) leaves the model's valid range.
    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>>;

    /// What is fitted, for error messages (default "the model").
    fn description(&self) -> String {
        "the model".to_string()
    }

    /// Whether the residuals are divided by given σ (then the standard errors are not
    /// scaled by the reduced χ²). Default false.
    fn weighted(&self) -> bool {
        false
    }

    /// The valid range of each parameter (default: the whole real line). The solver maps
    /// each bounded parameter to an unbounded coordinate ([`super::transform`]).
    fn parameter_ranges(&self) -> Vec<Range> {
        vec![Range::open(f64::NEG_INFINITY, f64::INFINITY); self.parameter_names().len()]
    }

    /// A typical magnitude of each parameter, for the finite-difference step where the
    /// parameter itself is near 0 (default 1).
    fn parameter_scales(&self) -> Vec<f64> {
        vec![1.0; self.parameter_names().len()]
    }

    /// ∂rᵢ/∂pⱼ at `p`, an m × n matrix. The default is [`central_difference_jacobian`].
    fn jacobian(&self, p: &[f64]) -> Result<DMatrix<f64>> {
        central_difference_jacobian(self, p)
    }
}

/// The Jacobian of `problem`'s residuals by central differences with the per-parameter
/// step hⱼ = ε^{1/3}·max(|pⱼ|, sⱼ), one-sided where only one side is valid (see the module
/// doc for the error).
///
/// ```
/// use granshear::fit::problem::{central_difference_jacobian, FitProblem};
/// struct Square;
/// impl FitProblem for Square {
///     fn parameter_names(&self) -> &[&'static str] { &["x"] }
///     fn residuals(&self, p: &[f64]) -> granshear::error::Result<Vec<f64>> { Ok(vec![p[0] * p[0]]) }
/// }
/// let j = central_difference_jacobian(&Square, &[3.0])?;
/// assert!((j[(0, 0)] - 6.0).abs() < 1e-9); // exact for a quadratic, up to rounding
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn central_difference_jacobian<P: FitProblem + ?Sized>(problem: &P, p: &[f64]) -> Result<DMatrix<f64>> {
    let scales = problem.parameter_scales();
    let ranges = problem.parameter_ranges();
    let step_factor = f64::EPSILON.cbrt();
    let mut columns: Vec<Vec<f64>> = Vec::with_capacity(p.len());
    let mut center: Option<Vec<f64>> = None;
    for j in 0..p.len() {
        let h = step_factor * p[j].abs().max(scales.get(j).copied().unwrap_or(1.0));
        let shifted = |delta: f64| -> Option<(f64, Result<Vec<f64>>)> {
            let mut q = p.to_vec();
            q[j] = p[j] + delta;
            // The step actually taken, after rounding p + δ (so the quotient is consistent).
            let taken = q[j] - p[j];
            let inside = ranges.get(j).is_none_or(|r| r.contains(q[j]));
            inside.then(|| (taken, problem.residuals(&q)))
        };
        let column = match (shifted(h), shifted(-h)) {
            (Some((up, Ok(a))), Some((down, Ok(b)))) => {
                a.iter().zip(&b).map(|(x, y)| (x - y) / (up - down)).collect()
            }
            (forward, backward) => {
                let base = match &center {
                    Some(c) => c.clone(),
                    None => problem.residuals(p)?,
                };
                center = Some(base.clone());
                let one_sided = match (forward, backward) {
                    (Some((up, Ok(a))), _) => Ok((up, a)),
                    (_, Some((down, Ok(b)))) => Ok((down, b)),
                    (Some((_, Err(e))), _) | (_, Some((_, Err(e)))) => Err(e),
                    (None, None) => problem.residuals(p).map(|r| (0.0, r)),
                }?;
                let (step, shifted_residuals) = one_sided;
                if step == 0.0 {
                    vec![0.0; base.len()]
                } else {
                    shifted_residuals.iter().zip(&base).map(|(x, y)| (x - y) / step).collect()
                }
            }
        };
        columns.push(column);
    }
    let m = columns.first().map_or(0, Vec::len);
    Ok(DMatrix::from_fn(m, p.len(), |i, j| columns[j][i]))
}

/// `base` with the free parameters `names` set to `values`, through the one parameter
/// table ([`crate::model::inputs::PARAMETERS`]): what every fit of [`Params`] does at each
/// residual evaluation.
///
/// ```
/// use granshear::fit::problem::params_with;
/// let p = params_with(&granshear::Params::default(), &["mu", "f0"], &[0.4, 2.0])?;
/// assert_eq!((p.mu, p.f0, p.dilatancy), (0.4, 2.0, granshear::Params::default().dilatancy));
/// assert!(params_with(&p, &["speed"], &[1.0]).is_err());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn params_with(base: &Params, names: &[&str], values: &[f64]) -> Result<Params> {
    let mut params = *base;
    for (&name, &v) in names.iter().zip(values) {
        (param_spec(name)?.set)(&mut params, v);
    }
    Ok(params)
}

/// The value of the parameter `name` in `params`, through the one parameter table.
///
/// ```
/// use granshear::fit::problem::param_value;
/// assert_eq!(param_value(&granshear::Params::default(), "mu")?, 0.36);
/// assert!(param_value(&granshear::Params::default(), "speed").is_err());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn param_value(params: &Params, name: &str) -> Result<f64> {
    Ok((param_spec(name)?.get)(params))
}

fn param_spec(name: &str) -> Result<&'static crate::model::inputs::ParamSpec> {
    use crate::model::inputs::{ParamSpec, PARAMETERS};
    ParamSpec::from_name(name).ok_or_else(|| Error::UnknownParameter {
        name: name.to_string(),
        known: PARAMETERS.iter().map(|p| p.name).collect::<Vec<_>>().join(", "),
    })
}
