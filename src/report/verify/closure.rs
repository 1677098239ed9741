//! Rows of the closure (section 2, eq. eq:FmuT): its limits at φm and φM, and the general
//! expectation that F and μN vanish at φm, decided by evaluating the closure there.

use super::support::{derivative, relative, row, verdict, Check};
use crate::error::Result;
use crate::model::{Closure, Compaction, PaperClosure, Params};

/// eq. (eq:FmuT): F(φm) = 0 and the divergence of F and μT at φM.
pub(super) fn closure_limits(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let at_phi_m = closure.contact_stress(Compaction::from_phi(p.phi_max, p.phi_m)).abs();
    // The rates of divergence: dF/d ln(1/u) → F0 and d ln μT/d ln(1/u) → 2, by differences
    // in ln u far into the approach to φM.
    let (mut slope_error, mut report) = (0f64, Vec::new());
    for log_gap in [-20.0, -100.0, -600.0] {
        let f = |t: f64| Ok(closure.contact_stress(closure.at_gap(t.exp())));
        let m = |t: f64| Ok(closure.shear_coefficient(closure.at_gap(t.exp())).ln());
        let f_rate = -derivative(f, log_gap, 0.5)?;
        let m_rate = -derivative(m, log_gap, 0.5)?;
        slope_error = slope_error.max(relative(f_rate, p.f0)).max(relative(m_rate, 2.0));
        report.push(format!(
            "u = e^{log_gap}: F = {:.4}, μT = {:.3e}",
            f(log_gap)?,
            closure.shear_coefficient(closure.at_gap(log_gap.exp()))
        ));
    }
    let error = at_phi_m.max(slope_error);
    Ok(row(
        "eq. eq:FmuT",
        "F = F0 ln(Δ/(φM − φ)), μT = μT0 (Δ/(φM − φ))²: F(φm) = 0, F and μT infinite at φM",
        "PaperClosure evaluated at φm and towards φM; divergence rates dF/d ln(1/u) = F0, \
         d ln μT/d ln(1/u) = 2 by differences",
        format!("F(φm) = {at_phi_m:e}; {}; rates off by {slope_error:.1e}", report.join("; ")),
        verdict(error, 1e-10, "F(φm) = 0, log and 1/u² divergence", &format!("error {error:.1e}")),
        true,
    ))
}

/// The general expectation "F and μN vanish at φm" (section 2), decided by evaluating the
/// closure of eq. (eq:FmuT) at φm: it holds when F(φm) and μN(φm) are zero to 1e-12 of their
/// values at the middle gap u = Δ/2.
pub(super) fn closure_expectation(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let loose = Compaction::from_phi(p.phi_max, p.phi_m);
    let middle = Compaction::from_gap(p.phi_max, 0.5 * p.delta());
    let (f, normal, shear) =
        (closure.contact_stress(loose), closure.normal_coefficient(loose), closure.shear_coefficient(loose));
    let error =
        (f / closure.contact_stress(middle)).abs().max((normal / closure.normal_coefficient(middle)).abs());
    let mut computed = format!(
        "F(φm) = {f}, μN(φm) = (μN/μT) μT(φm) = {} × {shear} = {normal}; relative to their values at \
         u = Δ/2: {error:.1e}",
        p.dilatancy
    );
    if normal != 0.0 {
        computed.push_str(&format!(
            "; with constant μN/μT = {}, μN vanishes only where μT does, and μT(φm) = μT0 = {}",
            p.dilatancy, p.mu_t0
        ));
    }
    Ok(row(
        "μN(φm) = 0 expectation",
        "\"We also expect F and μN to vanish for φ = φm\" (section 2)",
        "the closure of eq. eq:FmuT with constant μN/μT, evaluated at φm",
        computed,
        verdict(error, 1e-12, "μN(φm) = 0", &format!("μN(φm) = {normal}")),
        false,
    ))
}
