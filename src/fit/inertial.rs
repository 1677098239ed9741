//! The paper's model as a μ(I) law, and its fit to (I, μ_eff) data: the calibration of
//! μ, μN/μT and μT0 to a measured rheology (e.g. Jop's μ(I)) at a given P/F0.
//!
//! Plane shear without gravity at pressure P and shear rate γ̇ (section "Without
//! gravity": P = F(φ) + μN γ̇², eq. (tzzbis), and S = μP + μT γ̇², eq. (txz)) with the
//! paper's closure (eq. eq:FmuT), in units D = ρ = g = 1, and the inertial number
//! I = γ̇/√P:
//!
//! $$ P = F_0 \ln x + \frac{\mu_N}{\mu_T}\mu_{T0}\\, x^2 I^2 P, \qquad
//!    \mu_{\rm eff} = \frac{S}{P} = \mu + \mu_{T0}\\, x^2 I^2, $$
//!
//! with x = Δ/(φM − φ) ≥ 1. With w = ln x and Π = P/F0 the first is
//! w + c e^{2w} = Π, c = (μN/μT) μT0 Π I², solved by Newton from w = Π (the left side is
//! increasing and convex, so the iterates fall monotonically onto the root). A root
//! w ≥ 0 (φ ≥ φm) exists iff (μN/μT) μT0 I² ≤ 1; μ_eff then runs from μ (I → 0) to
//! μ + μT/μN, the bounds of the plane-shear friction. Only μ, μN/μT, μT0 and Π enter: φm, φM
//! and F0 (at fixed Π) are not read, so freeing them is refused.
//!
//! Tested in `tests/fit.rs` against the plane-shear closed forms of
//! [`crate::analytic::plane`] (an independent route through P(S) and γ̇(S)) and by
//! recovering exact data.

use super::problem::{params_with, FitProblem};
use super::result::FitResult;
use super::solver::fit;
use crate::error::{check, Error, Range, Result};
use crate::model::Params;

/// μ_eff(I) of the paper's model at Π = P/F0 (see the module doc).
///
/// ```
/// use granshear::{Params, fit::inertial::effective_friction};
/// let p = Params::default();
/// assert!((effective_friction(&p, 10.0, 1e-12)? - p.mu).abs() < 1e-12); // quasi-static: μ
/// assert!(effective_friction(&p, 10.0, 0.1)? > p.mu);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn effective_friction(params: &Params, pressure_over_f0: f64, inertial_number: f64) -> Result<f64> {
    params.validate()?;
    let pi = check("p_over_f0", pressure_over_f0, Range::positive_from(0.0), "(P/F0)")?;
    let limit = 1.0 / (params.dilatancy * params.mu_t0).sqrt();
    let i =
        check("i", inertial_number, Range::closed(0.0, limit), "(0, (muN/muT muT0)^(-1/2)): phi >= phi_m")?;
    let c = params.dilatancy * params.mu_t0 * pi * i * i;
    let mut w = pi;
    for _ in 0..100 {
        let e = (2.0 * w).exp();
        let step = (w + c * e - pi) / (1.0 + 2.0 * c * e);
        w -= step;
        if step.abs() <= 4.0 * f64::EPSILON * w.abs().max(1.0) {
            break;
        }
    }
    Ok(params.mu + params.mu_t0 * (2.0 * w).exp() * i * i)
}

/// The names μ(I) reads.
const NAMES: [&str; 3] = ["mu", "dilatancy", "mu_t0"];

/// The fit problem of [`effective_friction`] to (I, μ_eff) points.
struct InertialFit<'a> {
    params: Params,
    pressure_over_f0: f64,
    points: &'a [(f64, f64)],
    sigma: Option<&'a [f64]>,
    free: Vec<&'static str>,
}

impl FitProblem for InertialFit<'_> {
    fn parameter_names(&self) -> &[&'static str] {
        &self.free
    }
    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>> {
        let params = params_with(&self.params, &self.free, p)?;
        self.points
            .iter()
            .enumerate()
            .map(|(k, &(i, mu))| {
                let r = effective_friction(&params, self.pressure_over_f0, i)? - mu;
                Ok(self.sigma.map_or(r, |s| r / s[k]))
            })
            .collect()
    }
    fn description(&self) -> String {
        "mu(I)".to_string()
    }
    fn weighted(&self) -> bool {
        self.sigma.is_some()
    }
    fn parameter_ranges(&self) -> Vec<Range> {
        self.free
            .iter()
            .map(|&n| if n == "mu" { Range::at_least(0.0) } else { Range::positive_from(0.0) })
            .collect()
    }
    fn parameter_scales(&self) -> Vec<f64> {
        let params = self.params;
        self.free
            .iter()
            .map(|&n| match n {
                "mu" => params.mu.max(1e-3),
                "dilatancy" => params.dilatancy,
                _ => params.mu_t0,
            })
            .collect()
    }
}

/// Fits μ(I) of the paper's model at Π = P/F0 to `points` (I, μ_eff), with optional σ,
/// freeing some of `mu`, `dilatancy`, `mu_t0`; the others (and the start) from `params`.
/// The start of μ is the μ_eff of the smallest I (μ_eff → μ as I → 0).
///
/// ```
/// use granshear::{Params, fit::inertial::{effective_friction, fit_inertial_friction}};
/// let truth = Params { mu: 0.38, mu_t0: 0.8, ..Params::default() };
/// let points: Vec<(f64, f64)> = [1e-3, 1e-2, 0.05, 0.1, 0.2, 0.3]
///     .iter().map(|&i| Ok((i, effective_friction(&truth, 20.0, i)?))).collect::<granshear::error::Result<_>>()?;
/// let result = fit_inertial_friction(&points, None, 20.0, &["mu", "mu_t0"], &Params::default())?;
/// assert!((result.values[0] - 0.38).abs() < 1e-9 && (result.values[1] - 0.8).abs() < 1e-9);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn fit_inertial_friction(
    points: &[(f64, f64)],
    sigma: Option<&[f64]>,
    pressure_over_f0: f64,
    free: &[&str],
    params: &Params,
) -> Result<FitResult> {
    let mut names = Vec::new();
    for &name in free {
        match NAMES.iter().find(|&&n| n == name) {
            Some(&n) => names.push(n),
            None if crate::model::inputs::ParamSpec::from_name(name).is_some() => {
                return Err(Error::UnusedParameter { quantity: "mu(I)".to_string(), name: name.to_string() })
            }
            None => return Err(Error::UnknownParameter { name: name.to_string(), known: NAMES.join(", ") }),
        }
    }
    for (k, &(i, mu)) in points.iter().enumerate() {
        let bad = [("I", i), ("mu_eff", mu)]
            .into_iter()
            .chain(sigma.map(|s| ("sigma", s[k])))
            .find(|(_, v)| !v.is_finite());
        if let Some((name, v)) = bad {
            return Err(Error::Input {
                file: "mu(I) data".to_string(),
                line: k + 1,
                message: format!("{name} = {v} is not finite"),
            });
        }
    }
    if sigma.is_some_and(|s| s.len() != points.len()) {
        return Err(Error::Input {
            file: "mu(I) data".to_string(),
            line: 0,
            message: "sigma and points differ in length".to_string(),
        });
    }
    let problem = InertialFit { params: *params, pressure_over_f0, points, sigma, free: names };
    let lowest = points.iter().min_by(|a, b| a.0.total_cmp(&b.0)).map(|p| p.1);
    let start: Vec<f64> = problem
        .free
        .iter()
        .map(|&n| match n {
            "mu" => lowest.filter(|&m| m > 0.0).unwrap_or(params.mu),
            "dilatancy" => params.dilatancy,
            _ => params.mu_t0,
        })
        .collect();
    fit(&problem, &start)
}
