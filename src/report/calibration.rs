//! The paper's model calibrated to two measured rheologies, for the report.
//!
//! Why: a fit shows what the model can and cannot describe. Jop's μ(I) and Pouliquen's
//! flow rule are the laws dense glass-bead flows are measured against; the paper's model
//! is fitted to each by [`crate::fit`] and the residuals say what it misses.
//!
//! What:
//! - **μ(I)**: Jop's μ(I) = μs + (μ2 − μs) I/(I0 + I)
//!   ([`MuIParams::default`], glass beads) at 60 log-spaced I ∈ [10⁻³, 0.5], fitted by the
//!   model's μ_eff(I) at P/F0 = Π ([`effective_friction`]) with μ, μN/μT, μT0 free, for
//!   each Π of [`PRESSURES`] ([`fit_inertial_friction`]).
//! - **Flow rule**: ū(h) of the glass-bead flow rule at θ = 25°
//!   ([`GlassBeads::mean_velocity`]) at 40 log-spaced h from h_stop(25°) to 50 D, fitted by
//!   the model's plate layer with no slip (Vs = 0, eq. qplate), whose depth-averaged
//!   velocity is the mass-weighted mean
//!   $$ \bar u(h) = \frac{Q_{plate}(h)}{\int_0^h \phi\\,dz} = \frac{Q_{plate}(h)}{G(\phi(h))},
//!   \qquad G = F/K, $$
//!   (∫₀ʰφ dz = G(φ(h)) by eq. dens), with the free parameters of [`FLOW_RULE_FREE`].
//!
//! Each fit's residuals (model − data) are drawn beside the fit, and the report text is
//! computed from the returned parameters and residuals.
//!
//! How tested: `tests/calibration.rs` recovers known parameters from the model's own
//! μ_eff(I) and ū(h) (exact data, ≤ 1e-8 relative), and recomputes the report's χ² from
//! the parameters it prints.

use super::figure::{Figure, Panel, Role, Series};
use crate::analytic::glass_beads::GlassBeads;
use crate::error::{Range, Result};
use crate::fit::inertial::{effective_friction, fit_inertial_friction};
use crate::fit::problem::{param_value, params_with, FitProblem};
use crate::fit::result::FitResult;
use crate::fit::solver::fit;
use crate::model::mu_i::MuIParams;
use crate::model::{PaperClosure, Params};
use crate::numeric::flows::free_surface::FreeSurface;
use crate::numeric::grid::log_grid;
use std::fmt::Write as _;

/// The P/F0 at which the model is fitted to μ(I).
pub const PRESSURES: [f64; 4] = [0.5, 1.0, 2.0, 4.0];

/// The parameters freed in the μ(I) fit.
pub const INERTIAL_FREE: [&str; 3] = ["mu", "dilatancy", "mu_t0"];

/// The parameters freed in the flow-rule fit.
pub const FLOW_RULE_FREE: [&str; 2] = ["mu", "mu_t0"];

/// The incline angle of the flow-rule fit, in degrees.
pub const FLOW_RULE_ANGLE_DEG: f64 = 25.0;

/// Jop's μ(I) at 60 log-spaced I ∈ [10⁻³, 0.5], as (I, μ) points.
///
/// ```
/// let data = granshear::report::calibration::inertial_data()?;
/// assert_eq!(data.len(), 60);
/// assert!((data[0].1 - 20.9f64.to_radians().tan()).abs() < 2e-3);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn inertial_data() -> Result<Vec<(f64, f64)>> {
    let law = MuIParams::default();
    log_grid(1e-3, 0.5, 60).into_iter().map(|i| Ok((i, law.friction(i)?))).collect()
}

/// The start of the μ(I) fit: μ = μs and μT/μN = μ2 − μs (the model's μ_eff runs from μ
/// to μ + μT/μN as μ(I) runs from μs to μ2), μT0 = 1/2 so that I = 0.5 lies in the range
/// I ≤ ((μN/μT) μT0)^{−1/2} where φ ≥ φm.
pub fn inertial_start() -> Params {
    let law = MuIParams::default();
    Params { mu: law.mu_s, dilatancy: 1.0 / (law.mu_2 - law.mu_s), mu_t0: 0.5, ..Params::default() }
}

/// The parameters a fit returned, applied to `base` (by [`params_with`], through the one
/// parameter table).
///
/// ```
/// use granshear::report::calibration::{fit_flow_rule, flow_rule_start, with_fitted};
/// # let points: Vec<(f64, f64)> = [1.0, 2.0, 4.0].iter().map(|&h| (h, 0.1 * h)).collect();
/// # let fit = fit_flow_rule(&points, 0.45, &["mu_t0"], &flow_rule_start())?;
/// assert_eq!(with_fitted(&flow_rule_start(), &fit)?.mu_t0, fit.values[0]);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn with_fitted(base: &Params, result: &FitResult) -> Result<Params> {
    let names: Vec<&str> = result.names.iter().map(String::as_str).collect();
    params_with(base, &names, &result.values)
}

/// The model's depth-averaged velocity of a plate layer with no slip (see the module doc),
/// ū = Q_plate(h, Vs = 0)/G(φ(h)).
///
/// ```
/// use granshear::{Params, report::calibration::plate_mean_velocity};
/// let p = Params::default();
/// // For h ≪ L(θ), φ ≈ φm and ū → (2/5) φm^{1/2} (s/μT0)^{1/2} h^{3/2} (eq. qsimp over φm h).
/// let (theta, h) = (0.45f64, 1e-3f64);
/// let s = theta.sin() - p.mu * theta.cos();
/// let small_h = 0.4 * p.phi_m.sqrt() * (s / p.mu_t0).sqrt() * h.powf(1.5);
/// assert!((plate_mean_velocity(&p, theta, h)? / small_h - 1.0).abs() < 1e-2);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn plate_mean_velocity(params: &Params, theta: f64, h: f64) -> Result<f64> {
    let closure = PaperClosure::new(*params)?;
    Ok(FreeSurface::new(&closure, theta)?.plate_mean_velocity(h)?.0)
}

/// The fit of [`plate_mean_velocity`] to (h, ū) points at θ.
struct FlowRuleFit<'a> {
    params: Params,
    theta: f64,
    points: &'a [(f64, f64)],
    free: Vec<&'static str>,
}

impl FitProblem for FlowRuleFit<'_> {
    fn parameter_names(&self) -> &[&'static str] {
        &self.free
    }
    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>> {
        let params = params_with(&self.params, &self.free, p)?;
        self.points.iter().map(|&(h, u)| Ok(plate_mean_velocity(&params, self.theta, h)? - u)).collect()
    }
    fn description(&self) -> String {
        "plate mean velocity u(h)".to_string()
    }
    fn parameter_ranges(&self) -> Vec<Range> {
        // μ < tanθ so that the layer flows at θ.
        self.free
            .iter()
            .map(|&n| if n == "mu" { Range::open(0.0, self.theta.tan()) } else { Range::positive_from(0.0) })
            .collect()
    }
    fn parameter_scales(&self) -> Vec<f64> {
        self.free.iter().map(|&n| param_value(&self.params, n).unwrap_or(1.0)).collect()
    }
}

/// Fits the model's [`plate_mean_velocity`] at θ to (h, ū) points, freeing `free` (names
/// among `mu`, `dilatancy`, `mu_t0`, `f0`), starting from `start`.
///
/// ```
/// use granshear::{Params, report::calibration::{fit_flow_rule, plate_mean_velocity}};
/// let truth = Params { mu_t0: 2.0, ..Params::default() };
/// let points: Vec<(f64, f64)> = [0.5, 1.0, 2.0, 4.0, 8.0]
///     .iter().map(|&h| Ok((h, plate_mean_velocity(&truth, 0.45, h)?)))
///     .collect::<granshear::error::Result<_>>()?;
/// let fit = fit_flow_rule(&points, 0.45, &["mu_t0"], &Params::default())?;
/// assert!((fit.values[0] / 2.0 - 1.0).abs() < 1e-8);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn fit_flow_rule(points: &[(f64, f64)], theta: f64, free: &[&str], start: &Params) -> Result<FitResult> {
    const FREEABLE: [&str; 4] = ["mu", "dilatancy", "mu_t0", "f0"];
    let names: Vec<&'static str> = free
        .iter()
        .map(|&n| {
            FREEABLE.into_iter().find(|&f| f == n).ok_or_else(|| crate::error::Error::UnknownParameter {
                name: n.to_string(),
                known: FREEABLE.join(", "),
            })
        })
        .collect::<Result<_>>()?;
    let values: Vec<f64> = names.iter().map(|&n| param_value(start, n)).collect::<Result<_>>()?;
    let problem = FlowRuleFit { params: *start, theta, points, free: names };
    fit(&problem, &values)
}

/// The glass-bead flow rule ū(h) at [`FLOW_RULE_ANGLE_DEG`], 40 log-spaced h from
/// h_stop to 50 D.
///
/// ```
/// let data = granshear::report::calibration::flow_rule_data()?;
/// assert!((data[0].0 - 3.46).abs() < 0.01 && data.len() == 40);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn flow_rule_data() -> Result<Vec<(f64, f64)>> {
    let beads = GlassBeads::default();
    let theta = FLOW_RULE_ANGLE_DEG.to_radians();
    let h_stop = beads.h_stop(theta)?;
    log_grid(h_stop, 50.0, 40).into_iter().map(|h| Ok((h, beads.mean_velocity(theta, h)?))).collect()
}

/// One calibration: its data, fit and residuals per case, for the figure and the text.
#[derive(Debug, Clone)]
pub struct Calibration {
    /// The figure: data and fits, residuals.
    pub figure: Figure,
    /// The fits that succeeded, each with its case (P/F0, or θ in degrees for the flow
    /// rule); a case whose fit fails is named with its error in the text instead.
    pub fits: Vec<(f64, FitResult)>,
    /// The report's text for this calibration (Markdown).
    pub text: String,
}

fn value_pm(result: &FitResult) -> String {
    result
        .names
        .iter()
        .zip(result.values.iter().zip(&result.standard_errors))
        .map(|(n, (v, e))| format!("{} = {} ± {}", symbol(n), sig(*v), sig(*e)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn symbol(name: &str) -> &str {
    match name {
        "mu" => "μ",
        "dilatancy" => "μN/μT",
        "mu_t0" => "μT0",
        "f0" => "F0",
        other => other,
    }
}

/// Four significant digits.
fn sig(v: f64) -> String {
    format!("{v:.4e}").parse::<f64>().map_or_else(|_| v.to_string(), crate::format::shortest)
}

/// The table cell of a μ(I) fit that failed: pressed against the model's edge, a short
/// sentence with the edge computed from the data; any other error as its message.
///
/// The model has a dense state (φ ≥ φm) at I only for (μN/μT) μT0 ≤ 1/I² (`fit::inertial`),
/// so data up to I_max confine the fit to (μN/μT) μT0 ≤ 1/I_max²; a fit ending on a
/// constraint of the model ([`crate::Error::FitOutOfRange`]) ends on that one, the only
/// constraint of μ_eff(I) beyond the parameters' own ranges.
fn inertial_failure(error: &crate::Error, data: &[(f64, f64)]) -> String {
    match error {
        crate::Error::FitOutOfRange { .. } => {
            let i_max = data.iter().map(|p| p.0).fold(0.0, f64::max);
            format!(
                "no fit: pressed against the model's edge (μN/μT) μT0 ≤ 1/I² = {} at I = {} \
                 (no dense state φ ≥ φm beyond)",
                sig(1.0 / (i_max * i_max)),
                sig(i_max)
            )
        }
        other => format!("no fit: {other}"),
    }
}

/// The μ(I) calibration: one fit per P/F0 of [`PRESSURES`].
pub fn inertial() -> Result<Calibration> {
    let data = inertial_data()?;
    let law = MuIParams::default();
    let start = inertial_start();
    let mut fits = Vec::new();
    let mut lines = Vec::new();
    let mut residuals = Vec::new();
    let mut text = String::new();
    let _ = writeln!(
        text,
        "Jop's μ(I) = μs + (μ2 − μs) I/(I0 + I) (glass beads: μs = tan 20.9°, μ2 = tan 32.76°, \
         I0 = {}) at {} log-spaced I ∈ [10⁻³, 0.5], fitted by the model's plane-shear friction \
         μ_eff(I) = μ + μT0 x² I² at fixed P/F0 (`fit::inertial`), μ, μN/μT, μT0 free, \
         unweighted (errors scaled by the residual scatter). Data: \
         [`calibration-inertial.csv`](calibration-inertial.csv).\n",
        law.i0,
        data.len()
    );
    let _ = writeln!(text, "| P/F0 | best fit ± standard error | residual RMS | χ²/dof | iterations |");
    let _ = writeln!(text, "|---|---|---|---|---|");
    let small: Vec<usize> = (0..data.len()).filter(|&k| data[k].0 < 1e-2).collect();
    let mut small_notes = Vec::new();
    for &pi in &PRESSURES {
        let result = match fit_inertial_friction(&data, None, pi, &INERTIAL_FREE, &start) {
            Ok(result) => result,
            Err(e) => {
                let _ = writeln!(text, "| {pi} | {} | – | – | – |", inertial_failure(&e, &data));
                continue;
            }
        };
        let params = with_fitted(&start, &result)?;
        let model: Vec<(f64, f64)> =
            data.iter().map(|&(i, _)| Ok((i, effective_friction(&params, pi, i)?))).collect::<Result<_>>()?;
        let r: Vec<(f64, f64)> = model.iter().zip(&data).map(|(m, d)| (d.0, m.1 - d.1)).collect();
        // What the fit misses at small I: μ_eff − μ grows as I², μ(I) − μs linearly.
        let worst = small.iter().map(|&k| r[k].1.abs() / (data[k].1 - law.mu_s)).fold(0.0f64, f64::max);
        small_notes.push(format!("{} % at P/F0 = {pi}", sig(100.0 * worst)));
        let _ = writeln!(
            text,
            "| {pi} | {} | {} | {} | {} |",
            value_pm(&result),
            sig(result.residual_rms),
            sig(result.reduced_chi2),
            result.iterations
        );
        lines.push(
            Series::new(format!("fit, P/(ρgDF_{{0}}) = {pi}"), model)
                .with_parameter("P/(ρgDF_{0})", pi)
                .with_role(Role::Fit),
        );
        residuals.push(
            Series::new(format!("P/(ρgDF_{{0}}) = {pi}"), r)
                .with_parameter("P/(ρgDF_{0})", pi)
                .with_role(Role::Data),
        );
        fits.push((pi, result));
    }
    let _ = writeln!(
        text,
        "\n*What the best fit cannot capture:* the model's μ_eff − μ grows as I² at small I \
         (μT0 x² I², x → 1), while μ(I) − μs grows linearly, (μ2 − μs) I/I0; the fit trades \
         the two ends against each other, so μ comes out above μs and the largest residual at \
         I < 0.01 is, as a fraction of μ(I) − μs there: {}. Where no fit is given, the \
         fit was driven to the model's edge I ≤ ((μN/μT) μT0)^(−1/2) (φ ≥ φm) at the data's largest I. At large I the model saturates at \
         μ + μT/μN like μ(I) at μ2, but through x² I² rather than I/(I0 + I).\n",
        small_notes.join(", ")
    );
    let mut series = vec![Series::new("Jop μ(I), sampled: the fit's target", data).with_role(Role::Data)];
    series.extend(lines);
    let figure = Figure::new(
        "The paper's model calibrated to Jop's μ(I)",
        vec![
            Panel::new("I", "μ_{eff}", series).log_x(),
            Panel::new("I", "μ_{eff} − μ(I) (fit − target)", residuals).log_x(),
        ],
    );
    Ok(Calibration { figure, fits, text })
}

/// The start of the flow-rule fit: the paper's defaults.
pub fn flow_rule_start() -> Params {
    Params::default()
}

/// The flow-rule calibration at [`FLOW_RULE_ANGLE_DEG`].
pub fn flow_rule() -> Result<Calibration> {
    let data = flow_rule_data()?;
    let beads = GlassBeads::default();
    let theta = FLOW_RULE_ANGLE_DEG.to_radians();
    let start = flow_rule_start();
    let result = match fit_flow_rule(&data, theta, &FLOW_RULE_FREE, &start) {
        Ok(result) => result,
        Err(e) => {
            let text = format!("The model's plate layer could not be fitted to the flow rule at θ = {FLOW_RULE_ANGLE_DEG}°: {e}.\n");
            let panel = Panel::new(
                "h/D",
                "ū/√(gD)",
                vec![Series::new("flow rule, sampled: the fit's target", data).with_role(Role::Data)],
            )
            .log_x();
            let figure = Figure::new("The glass-bead flow rule, θ = 25° (no fit)", vec![panel]);
            return Ok(Calibration { figure, fits: vec![], text });
        }
    };
    let params = with_fitted(&start, &result)?;
    let model: Vec<(f64, f64)> =
        data.iter().map(|&(h, _)| Ok((h, plate_mean_velocity(&params, theta, h)?))).collect::<Result<_>>()?;
    let r: Vec<(f64, f64)> = model.iter().zip(&data).map(|(m, d)| (d.0, m.1 - d.1)).collect();
    let relative: Vec<f64> = r.iter().zip(&data).map(|(r, d)| r.1 / d.1).collect();
    let worst = relative.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let h_stop = beads.h_stop(theta)?;
    let mut text = String::new();
    let _ = writeln!(
        text,
        "The glass-bead flow rule ū = β h^(3/2) (g cos θ)^(1/2)/h_stop(θ) (β = {}, h_stop(25°) = {} D) \
         at θ = {FLOW_RULE_ANGLE_DEG}° and {} log-spaced h from h_stop to 50 D, fitted by the depth-averaged \
         velocity of the model's plate layer with no slip, ū = Q_plate(h)/∫₀ʰ φ dz (eq. qplate with \
         Vs = 0; ∫₀ʰ φ dz = G(φ(h)) = F/K by eq. dens), {} free, the others at the paper's values. \
         Data: [`calibration-flow-rule.csv`](calibration-flow-rule.csv).\n",
        beads.beta,
        sig(h_stop),
        data.len(),
        result.names.iter().map(|n| symbol(n)).collect::<Vec<_>>().join(", ")
    );
    let _ = writeln!(
        text,
        "Best fit: {}; correlation {}; residual RMS {} √(gD) (largest relative residual {} %), \
         χ²/dof = {}, {} iterations.\n",
        value_pm(&result),
        sig(if result.names.len() > 1 { result.correlation[(0, 1)] } else { 1.0 }),
        sig(result.residual_rms),
        sig(100.0 * worst),
        sig(result.reduced_chi2),
        result.iterations
    );
    let small = plate_mean_velocity(&params, theta, 0.5 * h_stop)?;
    let _ = writeln!(
        text,
        "*What the best fit cannot capture:* with constant μ the model has no h_stop: at \
         h = h_stop/2 it still flows with ū = {} √(gD), where the data law has stopped. Both laws \
         grow as h^(3/2) while h ≪ L(θ) (eq. qsimp), and the fit reaches its tiny residuals by \
         driving μ to {}, next to tan θ − μT/μN = {} where L(θ) → ∞ (θ → θmax): φ then stays at \
         φm through the whole layer, the model is exactly eq. qsimp, and only (tan θ − μ)/μT0 is \
         determined (hence the correlation). The compaction of the layer, the model's own \
         signature, is absent from the fit, and the angle dependence of h_stop(θ) is outside the \
         model.\n",
        sig(small),
        sig(params.mu),
        sig(theta.tan() - 1.0 / params.dilatancy)
    );
    let figure = Figure::new(
        "The paper's model calibrated to the glass-bead flow rule, θ = 25°",
        vec![
            Panel::new(
                "h/D",
                "ū/√(gD)",
                vec![
                    Series::new("flow rule, sampled: the fit's target", data).with_role(Role::Data),
                    Series::new("model plate layer, fit", model).with_role(Role::Fit),
                ],
            )
            .log_x(),
            Panel::new(
                "h/D",
                "(ū fit − target)/√(gD)",
                vec![Series::new("residual", r).with_role(Role::Data)],
            )
            .log_x(),
        ],
    );
    let figure = figure.with_model(params, "paper");
    Ok(Calibration { figure, fits: vec![(FLOW_RULE_ANGLE_DEG, result)], text })
}

/// The report's "Calibration" section (Markdown), and its figures' files
/// (`calibration-inertial`, `calibration-flow-rule`) as (stem, figure).
pub fn section() -> Result<(String, Vec<(&'static str, Figure)>)> {
    let (inertial, flow_rule) = (inertial()?, flow_rule()?);
    let mut md = String::new();
    let _ = writeln!(md, "## Calibration\n");
    let _ = writeln!(
        md,
        "### The model against Jop's μ(I)\n\n![μ(I) fits](calibration-inertial.svg)\n\n{}",
        inertial.text
    );
    let _ = writeln!(
        md,
        "### The model against the glass-bead flow rule\n\n![flow-rule fit](calibration-flow-rule.svg)\n\n{}",
        flow_rule.text
    );
    Ok((md, vec![("calibration-inertial", inertial.figure), ("calibration-flow-rule", flow_rule.figure)]))
}
