//! Rows of plane shear without gravity (section 4): the shear rate, P(S) and S/P against
//! Brent on the two constitutive equations.

use super::support::{pick, relative, row, verdict, Check, Status};
use crate::analytic::plane::PlaneShear;
use crate::error::Result;
use crate::model::{Closure, Compaction, PaperClosure, Params};
use crate::numeric::roots::Brent;

/// Plane shear without gravity: the two constitutive equations solved by Brent.
pub(super) fn plane_without_gravity(p: &Params) -> Result<Vec<Check>> {
    let closure = PaperClosure::new(*p)?;
    let inside = |phi: f64| p.phi_m < phi && phi < p.phi_max;
    let (phi0, phi0_note) = pick("φ0", 0.6, inside(0.6), p.phi_m + 2.0 / 3.0 * p.delta(), "(φm, φM)");
    let c = Compaction::from_phi(p.phi_max, phi0);
    let (f, mu, mu_t, mu_n) = (
        closure.contact_stress(c),
        closure.friction(c),
        closure.shear_coefficient(c),
        closure.normal_coefficient(c),
    );
    // A moving layer needs S > μP0 and one at rest S ≤ μP0, P0 = F(φ0).
    let (s, s_note) = pick("S", 2.0, 2.0 > mu * f, 5.0 * mu * f, "(μP0, ∞)");
    let (s_rest, rest_note) = pick("S at rest", 0.3, 0.3 <= mu * f, 0.5 * mu * f, "(0, μP0]");
    let notes = format!("{phi0_note}{s_note}{rest_note}");
    // μT γ̇² = S − μP and μN γ̇² = P − F(φ0): eliminate γ̇², solve for P.
    let residual = |pressure: f64| mu_t * (pressure - f) / mu_n - (s - mu * pressure);
    // The root lies below both s/μ (S − μP ≥ 0) and F + S μN/μT (P − F ≤ S μN/μT), the
    // second finite at μ = 0.
    let root = Brent::default().find(residual, f, (s / mu).min(f + s * mu_n / mu_t))?;
    let pressure = root.value;
    let rate = ((pressure - f) / mu_n).sqrt();
    let rate_check = ((s - mu * pressure) / mu_t).sqrt();
    let shear = PlaneShear::new(p, phi0, s)?;
    let at_rest = PlaneShear::new(p, phi0, s_rest)?;
    let rate_error = relative(shear.shear_rate(), rate).max(relative(rate_check, rate));
    let static_ok =
        at_rest.is_static() && at_rest.shear_rate() == 0.0 && at_rest.pressure() == at_rest.rest_pressure();
    let pressure_error = relative(shear.pressure(), pressure);
    let printed_friction = mu + mu_t / mu_n * (1.0 - f / pressure);
    // The printed form's rounding error, relative to S/P: (μT/μN) ε F/P.
    let amplified_rounding = mu_t / mu_n * f64::EPSILON * (f / pressure) / (s / pressure);
    let friction_error =
        relative(shear.friction(), s / pressure).max(relative(printed_friction, s / pressure));
    let route = format!(
        "Brent on the two constitutive equations μT γ̇² = S − μP, μN γ̇² = P − F(φ0), φ0 = {phi0}, S = {s}"
    );
    let route = route.as_str();
    Ok(vec![
        row(
            "no-gravity shear rate",
            "ρD² γ̇² = (S − μP0)/(μT + μ μN) when S > μP0; at rest for S ≤ μP0",
            route,
            format!(
                "{notes}γ̇ = {rate:.15} (Brent), {:.15} (formula); S = {s_rest} ≤ μP0 = {:.4}: at rest {}",
                shear.shear_rate(),
                mu * f,
                if static_ok { "with γ̇ = 0, P = P0" } else { "NOT reported" }
            ),
            if static_ok {
                verdict(rate_error, 1e-12, "γ̇", &format!("{rate_error:.1e}"))
            } else {
                Status::Disagrees { paper: "at rest for S ≤ μP0".into(), computed: "motion".into() }
            },
            true,
        ),
        row(
            "P(S)",
            "P(S) = P0 + (S − μP0)/(μ + μT/μN)",
            route,
            format!("{notes}P = {pressure:.15} (Brent), {:.15} (formula)", shear.pressure()),
            verdict(pressure_error, 1e-12, "P(S)", &format!("{pressure_error:.1e}")),
            true,
        ),
        row(
            "S/P",
            "S/P = μ + (μT/μN)(1 − ρgD F(φ0)/P)",
            route,
            format!("{notes}S/P = {:.15} (Brent), {printed_friction:.15} (printed form)", s / pressure),
            if amplified_rounding > 1e-13 {
                Status::NotApplicable {
                    reason: format!(
                        "μT/μN = {} times the rounding of 1 − F(φ0)/P is {amplified_rounding:.1e} of S/P, \
                         above the 1e-12 the row checks (dilatancy too small for f64)",
                        crate::format::rounded(mu_t / mu_n, 4)
                    ),
                }
            } else {
                verdict(friction_error, 1e-12, "S/P", &format!("{friction_error:.1e}"))
            },
            true,
        ),
    ])
}
