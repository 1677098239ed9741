//! Rows of the angle range and the scalings of the discussion (section 6): θmin < θ < θmax,
//! L ~ Q^{2/5}, the Bagnold-like region near the surface and the exponential tail.

use super::support::{
    default_theta, derivative, paper_closure_flow, paper_heap_integral, richardson, row, stencil, verdict,
    Check, Status,
};
use crate::analytic::heap::{self, Heap};
use crate::error::Result;
use crate::model::{PaperClosure, Params};
use crate::numeric::free_surface::FreeSurface;
use crate::numeric::roots::Brent;

/// θmin < θ < θmax: flow just inside, an error just outside, K and s change sign.
pub(super) fn angle_range(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (low, high) = (heap::theta_min(p)?, heap::theta_max(p)?);
    let s = |t: f64| t.sin() - p.mu * t.cos();
    let k = |t: f64| 1.0 - p.dilatancy * (t.tan() - p.mu);
    let s_root = Brent::default().find(s, 0.0, 1.0)?.value;
    let k_root = Brent::default().find(k, low, 1.5)?.value;
    let d = 1e-9;
    let flows = |t: f64| Heap::new(p, t).is_ok() && FreeSurface::new(&closure, t).is_ok();
    let inside = flows(low + d) && flows(high - d);
    let outside = !flows(low - d) && !flows(high + d);
    let signs = s(low - d) < 0.0 && s(low + d) > 0.0 && k(high - d) > 0.0 && k(high + d) < 0.0;
    let error = (s_root - low).abs().max((k_root - high).abs());
    let computed = format!(
        "θmin = {:.10}°, θmax = {:.10}° (μ = 0.36, μN/μT = 4.7); roots of s and K by Brent off by \
         {error:.1e} rad; flows at ±1e-9 rad inside: {inside}, errors outside: {outside}; sign changes: {signs}",
        low.to_degrees(),
        high.to_degrees()
    );
    let status = if inside && outside && signs {
        verdict(error, 1e-14, "θ range", &format!("{error:.1e}"))
    } else {
        Status::Disagrees { paper: "flow exactly on (θmin, θmax)".into(), computed: computed.clone() }
    };
    Ok(row(
        "angle range",
        "a stationary flow exists for θmin < θ < θmax, tanθmin = μ, tanθmax = μ + μT/μN",
        "Brent roots of s(θ) = sinθ − μ cosθ and K(θ) = 1 − (μN/μT)(tanθ − μ); Heap and FreeSurface \
         built 1e-9 rad inside and outside the bounds",
        computed,
        status,
        true,
    ))
}

/// L ~ Q^{2/5}: the local exponent d ln L/d ln Q across the angle range.
pub(super) fn thickness_flux_scaling(p: &Params) -> Result<Check> {
    let (low, high) = (heap::theta_min(p)?, heap::theta_max(p)?);
    let mut report = Vec::new();
    let mut largest = (0.0, 0.0);
    for fraction in [0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999] {
        let theta = low + fraction * (high - low);
        let step = 0.01 * f64::min(fraction, 1.0 - fraction) * (high - low);
        let ln_l = |t: f64| Ok(Heap::new(p, t)?.thickness().ln());
        let ln_q = |t: f64| Ok(Heap::new(p, t)?.flux().ln());
        let exponent = derivative(ln_l, theta, step)? / derivative(ln_q, theta, step)?;
        report.push(format!("{:.1}%: {exponent:.3}", 100.0 * fraction));
        if fraction >= 0.25 && (exponent - 0.4).abs() > largest.0 {
            largest = ((exponent - 0.4).abs(), theta);
        }
    }
    Ok(row(
        "L ~ Q^(2/5)",
        "\"our model predicts L ~ (Q_heap)^{2/5} when θ is not close to θmin\"",
        "local exponent d ln L/d ln Q by Richardson differences in θ (eqs. ltetha, qheap), at fractions of \
         (θmin, θmax); the deviation from 2/5 is taken over fractions ≥ 25%",
        format!("{}: 0 as θ → θmin, 2/5 only as θ → θmax (K → 0 dominates s)", report.join(", ")),
        Status::Approximation { max_error: largest.0, at: format!("θ = {:.2}°", largest.1.to_degrees()) },
        false,
    ))
}

/// The Bagnold-like region near the surface: V(0) − V(z) ∝ z^{3/2}.
pub(super) fn bagnold_region(p: &Params) -> Result<Check> {
    let theta = default_theta();
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    // V(0) − V(z) ∝ ∫ from φm to φ(z), positive pieces from the surface side (eq. vprof).
    let drop = |t: f64| -> Result<f64> {
        let gap = heap.compaction(t.exp() * l)?.gap;
        Ok(paper_heap_integral(p, 1, gap, p.delta()).value.ln())
    };
    let mut report = Vec::new();
    let mut at_edge = 0.0;
    for ratio in [1e-3, 1e-2, 0.05, 0.1, 0.2, 0.5, 1.0] {
        let exponent = derivative(drop, f64::ln(ratio), 0.05)?;
        report.push(format!("z/L = {ratio}: {exponent:.4}"));
        if ratio == 0.2 {
            at_edge = exponent;
        }
    }
    Ok(row(
        "Bagnold region z/L ≲ 0.2",
        "a Bagnold-like region of inverse concavity for z/L ≲ 0.2 (V(0) − V ∝ z^{3/2})",
        "local exponent d ln(V(0) − V(z))/d ln z, V(0) − V by tanh-sinh of eq. vprof's integrand from φm to φ(z)",
        format!("{}: → 3/2 at the surface", report.join(", ")),
        Status::Approximation { max_error: (at_edge - 1.5).abs(), at: "z/L = 0.2".into() },
        false,
    ))
}

/// The exponential tail: V ∝ z^{1/2} e^{−z/L} deep down.
pub(super) fn exponential_tail(p: &Params) -> Result<Check> {
    let theta = default_theta();
    let closure = PaperClosure::new(*p)?;
    let flow = paper_closure_flow(&closure, theta)?;
    let l = Heap::new(p, theta)?.thickness();
    let mut report = Vec::new();
    let mut at_two = 0.0;
    for ratio in [2.0, 5.0, 10.0, 20.0] {
        let h = 0.05 * ratio * l;
        let profile = flow.profile(&stencil(ratio * l, h))?;
        let ln_v: Vec<f64> = profile.velocity.iter().map(|v| v.ln()).collect();
        let rate = -l * richardson(&ln_v, h);
        // The algebraic prefactor: d ln(V e^{z/L})/d ln z.
        let prefactor = (1.0 - rate) * ratio;
        report.push(format!("z/L = {ratio}: −L d ln V/dz = {rate:.4}, prefactor exponent {prefactor:.3}"));
        if ratio == 2.0 {
            at_two = rate;
        }
    }
    Ok(row(
        "exponential tail z/L ≳ 2",
        "the relative velocity profile is exponential-like for z/L ≳ 2",
        "local decay rate −L d ln V/dz on the general solver's profile (Richardson differences)",
        format!("{}: V ∝ z^{{1/2}} e^{{−z/L}}, exponential with an algebraic prefactor", report.join("; ")),
        Status::Approximation { max_error: (at_two - 1.0).abs(), at: "z/L = 2 (rate vs 1)".into() },
        false,
    ))
}
