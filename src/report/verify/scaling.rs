//! Rows of the angle range and the scalings of the discussion (section 6): θmin < θ < θmax,
//! L ~ Q^{2/5}, the Bagnold-like region near the surface and the exponential tail.

use super::support::{
    approximation, derivative, paper_closure_flow, paper_heap_integral, relative, richardson, row, stencil,
    verdict, within, worst, Check, Status, APPROXIMATE,
};
use crate::analytic::heap::{self, Heap};
use crate::error::Result;
use crate::model::{PaperClosure, Params};
use crate::numeric::flows::free_surface::FreeSurface;
use crate::numeric::roots::Brent;

/// θmin < θ < θmax: flow just inside, an error just outside, K and s change sign.
pub(super) fn angle_range(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (low, high) = (heap::theta_min(p)?, heap::theta_max(p)?);
    let s = |t: f64| t.sin() - p.mu * t.cos();
    let k = |t: f64| 1.0 - p.dilatancy * (t.tan() - p.mu);
    // Both roots lie in (0, π/2): s(0) = −μ ≤ 0 < s(π/2), K(θmin) = 1 > 0 > K(π/2⁻).
    let s_root = Brent::default().find(s, 0.0, std::f64::consts::FRAC_PI_2)?.value;
    let k_root = Brent::default().find(k, low, std::f64::consts::FRAC_PI_2)?.value;
    let d = 1e-9;
    let flows = |t: f64| Heap::new(p, t).is_ok() && FreeSurface::new(&closure, t).is_ok();
    let inside = flows(low + d) && flows(high - d);
    let outside = !flows(low - d) && !flows(high + d);
    let signs = s(low - d) < 0.0 && s(low + d) > 0.0 && k(high - d) > 0.0 && k(high + d) < 0.0;
    let error = (s_root - low).abs().max((k_root - high).abs());
    let computed = format!(
        "θmin = {:.10}°, θmax = {:.10}° (μ = {}, μN/μT = {}); roots of s and K by Brent off by \
         {error:.1e} rad; flows at ±1e-9 rad inside: {inside}, errors outside: {outside}; sign changes: {signs}",
        low.to_degrees(),
        high.to_degrees(),
        p.mu,
        p.dilatancy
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

/// L ~ Q^{2/5}: the local exponent d ln L/d ln Q across the angle range, against 2/5 over
/// the angles "not close to θmin", taken as the upper three quarters of (θmin, θmax).
pub(super) fn thickness_flux_scaling(p: &Params) -> Result<Check> {
    let (low, high) = (heap::theta_min(p)?, heap::theta_max(p)?);
    let not_close = 0.25;
    let mut report = Vec::new();
    let mut exponents = Vec::new();
    for fraction in [0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999] {
        let theta = low + fraction * (high - low);
        let step = 0.01 * f64::min(fraction, 1.0 - fraction) * (high - low);
        let ln_l = |t: f64| Ok(Heap::new(p, t)?.thickness().ln());
        let ln_q = |t: f64| Ok(Heap::new(p, t)?.flux().ln());
        let exponent = derivative(ln_l, theta, step)? / derivative(ln_q, theta, step)?;
        report.push(format!("{:.1}%: {exponent:.3}", 100.0 * fraction));
        exponents.push((fraction, exponent, relative(exponent, 0.4)));
    }
    let (largest, at) = worst(exponents.iter().filter(|e| e.0 >= not_close).map(|e| (e.2, e.0)));
    // The smallest sampled fraction from which on every exponent is within the tolerance.
    let from = exponents.iter().rev().take_while(|e| e.2 <= APPROXIMATE).last().map(|e| e.0);
    let (first, last) = (exponents[0], exponents[exponents.len() - 1]);
    Ok(row(
        "L ~ Q^(2/5)",
        "\"our model predicts L ~ (Q_heap)^{2/5} when θ is not close to θmin\"",
        "local exponent d ln L/d ln Q by Richardson differences in θ (eqs. ltetha, qheap), at fractions of \
         (θmin, θmax); the relative deviation from 2/5 is taken over fractions ≥ 25%",
        format!(
            "{}: from {:.3} at {:.1}% to {:.3} at {:.1}%; within {:.0} % of 2/5 {}",
            report.join(", "),
            first.1,
            100.0 * first.0,
            last.1,
            100.0 * last.0,
            100.0 * APPROXIMATE,
            from.map_or("at no sampled angle".to_string(), |f| format!(
                "from {:.1}% of the range on",
                100.0 * f
            ))
        ),
        approximation(
            largest,
            format!("θ = {:.2}° ({:.1}% of the range)", (low + at * (high - low)).to_degrees(), 100.0 * at),
            "L ~ Q^{2/5} away from θmin",
        ),
        false,
    ))
}

/// The Bagnold-like region near the surface: V(0) − V(z) ∝ z^{3/2}, the local exponent
/// against 3/2 for z/L ≤ 0.2.
pub(super) fn bagnold_region(p: &Params, theta: f64) -> Result<Check> {
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    // V(0) − V(z) ∝ ∫ from φm to φ(z), positive pieces from the surface side (eq. vprof).
    let drop = |t: f64| -> Result<f64> {
        let gap = heap.compaction(t.exp() * l)?.gap;
        Ok(paper_heap_integral(p, 1, gap, p.delta()).value.ln())
    };
    let (region, bagnold) = (0.2, 1.5);
    let mut report = Vec::new();
    let mut exponents = Vec::new();
    for ratio in [1e-3, 1e-2, 0.05, 0.1, 0.2, 0.5, 1.0] {
        let exponent = derivative(drop, f64::ln(ratio), 0.05)?;
        report.push(format!("z/L = {ratio}: {exponent:.4}"));
        exponents.push((ratio, exponent));
    }
    let inside = exponents.iter().filter(|e| e.0 <= region);
    let (largest, at) = worst(inside.map(|&(ratio, e)| (relative(e, bagnold), ratio)));
    let monotone = exponents.windows(2).all(|w| w[1].1 < w[0].1);
    let (top, top_exponent) = exponents[0];
    Ok(row(
        "Bagnold region z/L ≲ 0.2",
        "a Bagnold-like region of inverse concavity for z/L ≲ 0.2 (V(0) − V ∝ z^{3/2})",
        "local exponent d ln(V(0) − V(z))/d ln z, V(0) − V by tanh-sinh of eq. vprof's integrand from φm to φ(z)",
        format!(
            "{}: the exponent {} towards the surface, {top_exponent:.4} at z/L = {top} ({:.1e} from 3/2); \
             over z/L ≤ {region} it is {} the {:.0} % of an approximation",
            report.join(", "),
            if monotone { "rises monotonically" } else { "does not rise monotonically" },
            relative(top_exponent, bagnold),
            within(largest),
            100.0 * APPROXIMATE
        ),
        approximation(largest, format!("z/L = {at}"), "V(0) − V ∝ z^{3/2} for z/L ≲ 0.2"),
        false,
    ))
}

/// The exponential tail: −L d ln V/dz against 1 (the e-folding of the compaction) for
/// z/L ≥ 2, and the algebraic prefactor that remains.
pub(super) fn exponential_tail(p: &Params, theta: f64) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let flow = paper_closure_flow(&closure, theta)?;
    let l = Heap::new(p, theta)?.thickness();
    let mut report = Vec::new();
    let mut rates = Vec::new();
    for ratio in [2.0, 5.0, 10.0, 20.0] {
        let h = 0.05 * ratio * l;
        let profile = flow.profile(&stencil(ratio * l, h))?;
        let ln_v: Vec<f64> = profile.velocity.iter().map(|v| v.ln()).collect();
        let rate = -l * richardson(&ln_v, h);
        // The algebraic prefactor: d ln(V e^{z/L})/d ln z.
        let prefactor = (1.0 - rate) * ratio;
        report.push(format!("z/L = {ratio}: −L d ln V/dz = {rate:.4}, prefactor exponent {prefactor:.3}"));
        rates.push((ratio, (rate - 1.0).abs(), prefactor));
    }
    let (largest, at) = worst(rates.iter().map(|r| (r.1, r.0)));
    let from = rates.iter().rev().take_while(|r| r.1 <= APPROXIMATE).last().map(|r| r.0);
    let (deepest, _, prefactor) = rates[rates.len() - 1];
    Ok(row(
        "exponential tail z/L ≳ 2",
        "the relative velocity profile is exponential-like for z/L ≳ 2",
        "local decay rate −L d ln V/dz on the general solver's profile (Richardson differences), against 1",
        format!(
            "{}: the rate is within {:.0} % of 1/L {}; what remains is an algebraic prefactor z^a, \
             a = {prefactor:.3} at z/L = {deepest}",
            report.join("; "),
            100.0 * APPROXIMATE,
            from.map_or("at no sampled depth".to_string(), |z| format!("from z/L = {z} on"))
        ),
        approximation(largest, format!("z/L = {at} (rate vs 1)"), "exponential-like, rate 1/L, for z/L ≳ 2"),
        false,
    ))
}
