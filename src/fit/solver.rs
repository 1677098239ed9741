//! Levenberg–Marquardt on a [`FitProblem`], with bounds by transformation, the checks that
//! make a fit's failure say why, and the standard errors at the optimum.
//!
//! ## Which solver, and why
//!
//! The `levenberg-marquardt` crate (0.15, on the nalgebra 0.34 the crate already uses):
//! a port of MINPACK's `lmder` — a trust-region LM with a pivoted QR of J, a scaled
//! diagonal and the ftol/xtol/gtol tests — which is the reference method of nonlinear
//! least squares (scipy's `least_squares(method="lm")`, R's `nls.lm`). argmin 0.10 has
//! no Levenberg–Marquardt: its Gauss–Newton takes undamped steps (a fixed step factor or
//! a line search), which overshoot from the far starts a calibration has, and it needs
//! argmin's own operator traits on top of nalgebra. The choice is argued, not measured
//! against argmin; `benches/fit.rs` measures this solver (`-- --quick`, load average 7.5
//! on 2 cores): a 3-parameter, 200-point fit in 8.7 ms (closed form, 13 iterations) and
//! 9.7 ms (heap profile, 8 iterations), about as many model evaluations as iterations ×
//! (1 + 2n) central-difference columns.
//!
//! ## What the solver adds around it
//!
//! - Bounds by the transforms of [`super::transform`]: the solver moves y, the problem sees p.
//! - A trial step that the model refuses (a coupled or data-dependent constraint such as
//!   θmin < θ for every data angle, or φm < φM) returns 1000× the smallest residual vector
//!   seen so far: its χ² is larger, so the trust region rejects the step and shrinks — a
//!   barrier, not a clamp. A fit that ends pressed against such a constraint or a bound
//!   is reported as [`Error::FitOutOfRange`]: there the Gauss–Newton step
//!   δ = −(JᵀJ)⁻¹Jᵀr (negligible, below 1e-6 of each parameter's scale, at an interior
//!   optimum) points out of the valid region; so is a parameter whose coordinate ran to
//!   its bound.
//! - Before the fit, at the start: a finite start inside each range ([`Error::OutOfRange`]),
//!   enough points ([`Error::TooFewPoints`]), finite residuals, no identically zero
//!   Jacobian column ([`Error::UnusedParameter`]) and a non-singular Jacobian
//!   ([`Error::SingularFit`]), checked again at the optimum.
//! - A Jacobian is singular when the condition number of its column-scaled form (each
//!   column divided by its norm, so units do not matter) exceeds 1e8; the degenerate
//!   parameters are those with a component above 0.2 in the right singular vector of the
//!   smallest singular value (the null direction), largest first.
//! - The covariance s²(JᵀJ)⁻¹ from that SVD ([`super::result::FitResult`]).
//!
//! Tested in `tests/fit.rs` (recovery, Monte-Carlo standard errors, every error path).

use super::problem::FitProblem;
use super::result::{FitResult, Termination};
use super::transform::Bound;
use crate::error::{Error, Result};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt, TerminationReason};
use nalgebra::{storage::Owned, DMatrix, DVector, Dyn};
use std::cell::{Cell, RefCell};

/// The column-scaled condition number above which a Jacobian counts as singular.
const SINGULAR_CONDITION: f64 = 1e8;

/// The problem as the `levenberg-marquardt` crate sees it: coordinates y, residuals with
/// the rejection barrier, the Jacobian chained through dp/dy.
struct Transformed<'a, P: ?Sized> {
    problem: &'a P,
    bounds: Vec<Bound>,
    y: DVector<f64>,
    /// The residual vector of the smallest χ² seen, and that χ².
    best: RefCell<(f64, DVector<f64>)>,
    rejected: Cell<usize>,
    last_refusal: RefCell<Option<Error>>,
    jacobians: Cell<usize>,
    jacobian_error: RefCell<Option<Error>>,
}

impl<P: FitProblem + ?Sized> Transformed<'_, P> {
    fn natural(&self, y: &DVector<f64>) -> Vec<f64> {
        self.bounds.iter().zip(y.iter()).map(|(b, &v)| b.to_natural(v)).collect()
    }
}

impl<P: FitProblem + ?Sized> LeastSquaresProblem<f64, Dyn, Dyn> for Transformed<'_, P> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, y: &DVector<f64>) {
        self.y.copy_from(y);
    }

    fn params(&self) -> DVector<f64> {
        self.y.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let p = self.natural(&self.y);
        match self.problem.residuals(&p) {
            Ok(r) if r.iter().all(|v| v.is_finite()) => {
                let r = DVector::from_vec(r);
                let chi2 = r.norm_squared();
                let mut best = self.best.borrow_mut();
                if chi2 < best.0 {
                    *best = (chi2, r.clone());
                }
                Some(r)
            }
            refused => {
                self.rejected.set(self.rejected.get() + 1);
                *self.last_refusal.borrow_mut() = Some(match refused {
                    Err(e) => e,
                    Ok(_) => Error::NoSolution("the model gave a non-finite value".to_string()),
                });
                let best = self.best.borrow();
                // The barrier: a larger χ² than any point seen, so the step is rejected.
                best.0.is_finite().then(|| &best.1 * 1e3)
            }
        }
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobians.set(self.jacobians.get() + 1);
        let p = self.natural(&self.y);
        match self.problem.jacobian(&p) {
            Ok(mut j) => {
                for (col, (bound, &value)) in self.bounds.iter().zip(&p).enumerate() {
                    j.column_mut(col).scale_mut(bound.slope(value));
                }
                Some(j)
            }
            Err(e) => {
                *self.jacobian_error.borrow_mut() = Some(e);
                None
            }
        }
    }
}

/// Fits `problem` from `start` (natural parameters) by Levenberg–Marquardt.
///
/// ```
/// use granshear::fit::{problem::FitProblem, solver::fit};
/// use granshear::error::{Range, Result};
/// /// y = a e^{−b x} at x = 0..5, exact data of a = 2, b = 0.5.
/// struct Decay;
/// impl FitProblem for Decay {
///     fn parameter_names(&self) -> &[&'static str] { &["a", "b"] }
///     fn residuals(&self, p: &[f64]) -> Result<Vec<f64>> {
///         Ok((0..6).map(|x| p[0] * (-p[1] * x as f64).exp() - 2.0 * (-0.5 * x as f64).exp()).collect())
///     }
///     fn parameter_ranges(&self) -> Vec<Range> { vec![Range::positive_from(0.0); 2] }
/// }
/// let result = fit(&Decay, &[1.0, 1.0])?;
/// assert!((result.values[0] - 2.0).abs() < 1e-10 && (result.values[1] - 0.5).abs() < 1e-10);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn fit<P: FitProblem + ?Sized>(problem: &P, start: &[f64]) -> Result<FitResult> {
    let names = problem.parameter_names().to_vec();
    let n = names.len();
    if start.len() != n {
        return Err(Error::NoSolution(format!("{} start values for {n} free parameters", start.len())));
    }
    let ranges = problem.parameter_ranges();
    for ((&name, range), &value) in names.iter().zip(&ranges).zip(start) {
        crate::error::check(name, value, *range, "(start value)")?;
    }
    let r0 = problem.residuals(start)?;
    let m = r0.len();
    let needed = if problem.weighted() { n } else { n + 1 };
    if m < needed || n == 0 {
        return Err(Error::TooFewPoints { points: m, free: n, needed: needed.max(1) });
    }
    if let Some(i) = r0.iter().position(|v| !v.is_finite()) {
        return Err(Error::NoSolution(format!(
            "the model is not finite at data point {} at the start",
            i + 1
        )));
    }
    let j0 = problem.jacobian(start)?;
    for (col, &name) in names.iter().enumerate() {
        if j0.column(col).iter().all(|&v| v == 0.0) {
            return Err(Error::UnusedParameter { quantity: problem.description(), name: name.to_string() });
        }
    }
    check_singular(&j0, &names)?;

    let bounds: Vec<Bound> = ranges.iter().map(Bound::from_range).collect();
    let y0 = DVector::from_iterator(n, bounds.iter().zip(start).map(|(b, &p)| b.to_internal(p)));
    let adapter = Transformed {
        problem,
        bounds: bounds.clone(),
        y: y0,
        best: RefCell::new((f64::INFINITY, DVector::zeros(m))),
        rejected: Cell::new(0),
        last_refusal: RefCell::new(None),
        jacobians: Cell::new(0),
        jacobian_error: RefCell::new(None),
    };
    let solver =
        LevenbergMarquardt::new().with_ftol(1e-14).with_xtol(1e-12).with_gtol(1e-14).with_patience(200);
    let (adapter, report) = solver.minimize(adapter);
    let termination = match &report.termination {
        TerminationReason::ResidualsZero => Termination::ResidualsZero,
        TerminationReason::Orthogonal => Termination::Orthogonal,
        TerminationReason::Converged { ftol, xtol } => Termination::Converged { ftol: *ftol, xtol: *xtol },
        TerminationReason::NoImprovementPossible(what) => {
            Termination::RoundingLimit { what: what.to_string() }
        }
        TerminationReason::User(_) => {
            let error = adapter
                .jacobian_error
                .borrow_mut()
                .take()
                .or_else(|| adapter.last_refusal.borrow_mut().take());
            return Err(error.unwrap_or_else(|| Error::NoSolution("the model refused the start".to_string())));
        }
        other => {
            return Err(Error::NoConvergence {
                method: "Levenberg-Marquardt",
                detail: format!("{other:?} after {} evaluations", report.number_of_evaluations),
            })
        }
    };
    let y = adapter.y.clone();
    let p = adapter.natural(&y);
    for (i, bound) in bounds.iter().enumerate() {
        if bound.at_edge(y[i]) {
            return Err(Error::FitOutOfRange {
                name: names[i].to_string(),
                value: p[i],
                range: ranges[i].to_string(),
            });
        }
    }
    let rejected = adapter.rejected.get();
    let refusal = adapter.last_refusal.borrow().as_ref().map(ToString::to_string);
    let pressed = |e: Error| -> Error {
        match &refusal {
            Some(reason) => Error::FitOutOfRange {
                name: names.join(", "),
                value: f64::NAN,
                range: format!("the model's validity ({reason}); at the best fit: {e}"),
            },
            None => e,
        }
    };
    let r = DVector::from_vec(problem.residuals(&p).map_err(&pressed)?);
    let j = problem.jacobian(&p).map_err(&pressed)?;
    let chi2 = r.norm_squared();
    let covariance = check_singular(&j, &names)?;
    // At an interior optimum the Gauss–Newton step δ = −(JᵀJ)⁻¹Jᵀr is negligible; at a
    // bound or a constraint it points out of the valid region.
    let gradient = j.transpose() * &r;
    let step = -(&covariance * gradient);
    let scales = problem.parameter_scales();
    let trial: Vec<f64> = p.iter().zip(step.iter()).map(|(a, d)| a + d).collect();
    let significant = |k: usize| step[k].abs() > 1e-6 * p[k].abs().max(scales.get(k).copied().unwrap_or(1.0));
    if let Some(k) = (0..n).find(|&k| significant(k) && !ranges[k].contains(trial[k])) {
        return Err(Error::FitOutOfRange {
            name: names[k].to_string(),
            value: p[k],
            range: ranges[k].to_string(),
        });
    }
    if (0..n).any(significant) {
        if let Err(e) = problem.residuals(&trial) {
            let k = (0..n)
                .max_by(|&a, &b| {
                    let rel =
                        |i: usize| step[i].abs() / p[i].abs().max(scales.get(i).copied().unwrap_or(1.0));
                    rel(a).total_cmp(&rel(b))
                })
                .unwrap_or(0);
            return Err(Error::FitOutOfRange {
                name: names[k].to_string(),
                value: p[k],
                range: format!("a constraint of the model ({e})"),
            });
        }
    }
    let dof = m - n;
    let reduced_chi2 = if dof > 0 { chi2 / dof as f64 } else { 0.0 };
    let s2 = if problem.weighted() { 1.0 } else { reduced_chi2 };
    let standard_errors: Vec<f64> = (0..n).map(|i| (s2 * covariance[(i, i)]).sqrt()).collect();
    let correlation =
        DMatrix::from_fn(n, n, |a, b| covariance[(a, b)] / (covariance[(a, a)] * covariance[(b, b)]).sqrt());
    let mut warnings = Vec::new();
    if rejected > 0 {
        warnings.push(format!(
            "{rejected} trial steps left the model's valid range and were rejected (last: {})",
            refusal.unwrap_or_default()
        ));
    }
    Ok(FitResult {
        names: names.iter().map(|s| s.to_string()).collect(),
        values: p,
        standard_errors,
        correlation,
        chi2,
        dof,
        reduced_chi2,
        residual_rms: (chi2 / m as f64).sqrt(),
        weighted: problem.weighted(),
        iterations: adapter.jacobians.get(),
        evaluations: report.number_of_evaluations,
        termination,
        warnings,
    })
}

/// (JᵀJ)⁻¹ from the SVD of the column-scaled J, or [`Error::SingularFit`] naming the
/// parameters of the null direction (see the module doc).
fn check_singular(j: &DMatrix<f64>, names: &[&'static str]) -> Result<DMatrix<f64>> {
    let n = j.ncols();
    let norms: Vec<f64> = (0..n).map(|c| j.column(c).norm()).collect();
    let mut scaled = j.clone();
    for (c, &norm) in norms.iter().enumerate() {
        if norm > 0.0 {
            scaled.column_mut(c).unscale_mut(norm);
        }
    }
    let svd = scaled.svd(false, true);
    let v_t = svd.v_t.as_ref().ok_or_else(|| Error::NoSolution("SVD of the Jacobian failed".to_string()))?;
    let sigma = &svd.singular_values;
    let (max, (min_index, min)) = (
        sigma.max(),
        sigma
            .iter()
            .copied()
            .enumerate()
            .fold((0, f64::INFINITY), |a, (i, s)| if s < a.1 { (i, s) } else { a }),
    );
    let condition = if min > 0.0 { max / min } else { f64::INFINITY };
    if condition.is_nan() || condition > SINGULAR_CONDITION || norms.contains(&0.0) {
        let null = v_t.row(min_index);
        let mut parts: Vec<(f64, &str)> =
            null.iter().zip(names).map(|(v, &name)| (v.abs(), name)).filter(|(v, _)| *v > 0.2).collect();
        parts.sort_by(|a, b| b.0.total_cmp(&a.0));
        return Err(Error::SingularFit {
            parameters: parts.iter().map(|p| p.1.to_string()).collect(),
            condition,
        });
    }
    // (JᵀJ)⁻¹ = S⁻¹ V Σ⁻² Vᵀ S⁻¹, S = diag(column norms).
    Ok(DMatrix::from_fn(n, n, |a, b| {
        let sum: f64 = (0..sigma.len()).map(|k| v_t[(k, a)] * v_t[(k, b)] / (sigma[k] * sigma[k])).sum();
        sum / (norms[a] * norms[b])
    }))
}
