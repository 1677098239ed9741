//! Rows of the heap flow (section 3.1): the momentum balance and the constitutive laws on
//! the general solver's profile, the density profile eq. (plog) and its length eq. (ltetha),
//! the velocity and flux integrals eqs. (velo), (vheap), (qheap), (vprof) and the fit eq. (vsimpl).
//!
//! Each row checks the paper's formula against a route that does not use it (DOP853 in
//! depth, the general solver's quadrature, the exact series); the fit row measures its error.

use super::support::{
    approximation, derivative, integrate_in_depth, paper_closure_flow, paper_heap_integral, relative,
    richardson, row, stencil, verdict, within, worst, Check, Status, APPROXIMATE,
};
use crate::analytic::heap::{self, Heap};
use crate::error::Result;
use crate::model::{Closure, Compaction, PaperClosure, Params};

/// eqs. (stress), (tzz), (txz): residuals on the heap profile of the general solver.
pub(super) fn heap_balance(p: &Params, theta: f64) -> Result<Vec<Check>> {
    let closure = PaperClosure::new(*p)?;
    let flow = paper_closure_flow(&closure, theta)?;
    let l = Heap::new(p, theta)?.thickness();
    let (cos, sin) = (theta.cos(), theta.sin());
    let (mut stress, mut tzz, mut txz) = ((0.0, 0.0), (0.0, 0.0), (0.0, 0.0));
    for depth in [0.25, 0.5, 1.0, 2.0, 4.0] {
        // V′ ∝ z^{1/2} near the surface: the step shrinks with the depth there.
        let h = 0.025 * f64::min(depth, 1.0) * l;
        let profile = flow.profile(&stencil(depth * l, h))?;
        let c = Compaction { phi: profile.phi[4], gap: profile.gap[4] };
        let (tau_zz, tau_xz) = (profile.tau_zz[4], profile.tau_xz[4]);
        let shear = richardson(&profile.velocity, h);
        let momentum = relative(richardson(&profile.tau_zz, h), c.phi * cos)
            .max(relative(richardson(&profile.tau_xz, h), c.phi * sin));
        let normal = closure.normal_coefficient(c) * shear * shear + closure.contact_stress(c) * cos;
        let tangential = closure.shear_coefficient(c) * shear * shear + closure.friction(c) * tau_zz;
        stress = worst([stress, (momentum, depth)]);
        tzz = worst([tzz, (relative(normal, tau_zz), depth)]);
        txz = worst([txz, (relative(tangential, tau_xz), depth)]);
    }
    let route = "the general solver's heap profile (DOP853 φ, quadrature V, τzz = cosθ F/K, τxz = tanθ τzz) \
                 at z/L = 0.25…4, derivatives by Richardson differences";
    let residual_row = |label: &'static str, statement: &str, (error, depth): (f64, f64)| {
        let computed = format!("largest relative residual {error:.1e} (at z/L = {depth})");
        let status = verdict(error, 1e-7, statement, &format!("residual {error:.1e}"));
        row(label, statement, route, computed, status, true)
    };
    Ok(vec![
        residual_row(
            "eq. stress",
            "dτxz/dz = φ sinθ and dτzz/dz = φ cosθ (with τ = 0 at the free surface, τxz = tanθ τzz)",
            stress,
        ),
        residual_row("eq. tzz", "τzz = μN V′² + F cosθ", tzz),
        residual_row("eq. txz", "τxz = μT V′² + μ τzz", txz),
    ])
}

/// eq. (dens) integrated by the general solver against eq. (plog).
pub(super) fn heap_density(p: &Params, theta: f64) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    let depths: Vec<f64> = (0..=40).map(|k| 0.5 * f64::from(k) * l).collect();
    let ode = flow.compactions(&depths)?.points;
    let errors = depths.iter().zip(&ode).map(|(&z, c)| Ok((relative(c.gap, heap.compaction(z)?.gap), z / l)));
    let (error, at) = worst(errors.collect::<Result<Vec<_>>>()?);
    Ok(row(
        "eq. dens",
        "D dφ/dz = φ/∂φ[F/(1 − (μN/μT)(tanθ − μ))], φ(0) = φm",
        "DOP853 on eq. dens (general closure, in ln u) against the closed form eq. plog, z/L = 0…20",
        format!("largest relative error of u = φM − φ: {error:.1e} (at z/L = {at})"),
        verdict(error, 1e-10, "eq. plog solves eq. dens", &format!("error {error:.1e}")),
        true,
    ))
}

/// eq. (plog) as a solution of eq. (dens): residual of the closed form.
pub(super) fn logistic_residual(p: &Params, theta: f64) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    let mut residual = (0.0, 0.0);
    for depth in [0.2, 0.5, 1.0, 2.0, 5.0, 10.0] {
        let z = depth * l;
        // dφ/dz = −du/dz of the closed form, against the right side φ/G′ of eq. dens.
        let slope = -derivative(|x| Ok(heap.compaction(x)?.gap), z, 0.05 * l)?;
        let c = heap.compaction(z)?;
        residual = worst([residual, (relative(slope, c.phi / flow.weight_slope(c)), depth)]);
    }
    let surface = (heap.compaction(0.0)?.phi - p.phi_m).abs();
    let error = residual.0.max(surface);
    Ok(row(
        "eq. plog",
        "φ_heap(z) = φM/(1 + (φM/φm − 1) e^{−z/L(θ)})",
        "residual of the closed form in eq. dens (dφ/dz by Richardson differences against φ/G′ of \
         the general solver), z/L = 0.2…10, and φ(0) = φm",
        format!(
            "largest relative residual {:.1e} (at z/L = {}); |φ(0) − φm| = {surface:e}",
            residual.0, residual.1
        ),
        verdict(error, 1e-8, "eq. plog", &format!("residual {error:.1e}")),
        true,
    ))
}

/// eq. (ltetha): the e-folding length of the ODE profile deep down.
pub(super) fn heap_thickness(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (low, high) = (heap::theta_min(p)?, heap::theta_max(p)?);
    let mut error = (0.0, 0.0);
    let mut report = Vec::new();
    for fraction in [0.05, 0.25, 0.5, 0.75, 0.95] {
        let theta = low + fraction * (high - low);
        let l = Heap::new(p, theta)?.thickness();
        let flow = paper_closure_flow(&closure, theta)?;
        let c = flow.compactions(&[30.0 * l, 31.0 * l])?.points;
        let folding = l / (c[0].gap / c[1].gap).ln();
        error = worst([error, (relative(folding, l), theta.to_degrees())]);
        report.push(format!("{:.2}°: {folding:.6}", theta.to_degrees()));
    }
    // The limit θ → θmin: L → F0/φM.
    let near_min = low + 1e-9 * (high - low);
    let flow = paper_closure_flow(&closure, near_min)?;
    let l_min = Heap::new(p, near_min)?.thickness();
    let c = flow.compactions(&[30.0 * l_min, 31.0 * l_min])?.points;
    let folding_min = l_min / (c[0].gap / c[1].gap).ln();
    Ok(row(
        "eq. ltetha",
        "L(θ) = F0 D/(φM (1 − (μN/μT)(tanθ − μ))), from F0 D/φM at θmin to ∞ at θmax",
        "e-folding length of u = φM − φ between z = 30 L and 31 L on the DOP853 profile, five angles",
        format!(
            "{}; largest relative error {:.1e}; at θmin + 1e-9 (θmax − θmin): {folding_min:.9} vs F0/φM = {:.9}",
            report.join(", "),
            error.0,
            p.f0 / p.phi_max
        ),
        if relative(folding_min, p.f0 / p.phi_max) < 1e-8 {
            verdict(error.0, 1e-9, "L(θ)", &format!("{:.1e}", error.0))
        } else {
            Status::Disagrees { paper: "L(θmin) = F0 D/φM".into(), computed: format!("{folding_min}") }
        },
        true,
    ))
}

/// eqs. (velo), (vheap), (qheap), (vprof): the depth integration against the φ-quadrature
/// and the exact series.
pub(super) fn heap_velocity_and_flux(p: &Params, theta: f64) -> Result<Vec<Check>> {
    let closure = PaperClosure::new(*p)?;
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    let ratios = [0.0, 0.1, 0.5, 1.0, 2.0, 5.0];
    let depths: Vec<f64> = ratios.iter().map(|r| r * l).collect();
    let ode = integrate_in_depth(&flow, 45.0 * l, 0.0, &depths)?;
    let quadrature = flow.profile(&depths)?;
    let (k, s) = (heap.dilatancy_factor(), heap.driving_factor());

    // eq. velo: the depth ODE against the change of variables z → φ.
    let velo = worst(
        ode.velocity.iter().zip(&quadrature.velocity).zip(&ratios).map(|((a, b), &r)| (relative(*a, *b), r)),
    );
    let velo_error = velo.0.max(relative(ode.forward_drop, ode.velocity[0]));
    let velo_row = row(
        "eq. velo",
        "(D/g)^{1/2} dV/dz = −(F(sinθ − μ cosθ)/(μT (1 − (μN/μT)(tanθ − μ))))^{1/2}",
        "DOP853 in depth on eqs. dens and velo (down to 45 L and back up from V = 0) against \
         the quadrature of |V′| dz/dφ over φ, z/L = 0…5",
        format!(
            "V(0) = {:.15} (ODE up), {:.15} (ODE down), {:.15} (quadrature); largest relative \
             difference {velo_error:.1e} (at z/L = {}); round trip |Δ ln u(0)| = {:.1e}",
            ode.velocity[0], ode.forward_drop, quadrature.velocity[0], velo.1, ode.round_trip
        ),
        verdict(velo_error, 1e-10, "eq. velo", &format!("{velo_error:.1e}")),
        true,
    );

    // eq. vheap.
    let c_v = paper_heap_integral(p, 1, 0.0, p.delta());
    let series_v = heap.surface_velocity();
    let printed_v = s.sqrt() / k.powf(1.5) * c_v.value;
    let general_v = flow.surface_velocity().value;
    let vheap_error = relative(printed_v, series_v)
        .max(relative(general_v, series_v))
        .max(relative(ode.velocity[0], series_v));
    let vheap_row = row(
        "eq. vheap",
        "V_heap(0)/√(gD) = s^{1/2}/K^{3/2} ∫ (F/μT)^{1/2} F′ dφ/φ",
        "eq. vheap as printed with its integral by tanh-sinh, the general solver's quadrature and \
         the depth ODE, against the exact series Γ(3/2) Li_{3/2}(Δ/φM)/Δ",
        format!(
            "integral {:.15} (quadrature) vs {:.15} (series); V(0) = {series_v:.15} (series), \
             {printed_v:.15} (printed form), {general_v:.15} (general), {:.15} (ODE)",
            c_v.value,
            heap::velocity_coefficient(p)?,
            ode.velocity[0]
        ),
        verdict(vheap_error, 1e-11, "eq. vheap", &format!("{vheap_error:.1e}")),
        true,
    );

    // eq. qheap.
    let c_q = paper_heap_integral(p, 3, 0.0, p.delta());
    let series_q = heap.flux();
    let printed_q = s.sqrt() / k.powf(2.5) * c_q.value;
    let general_q = flow.flux().value;
    let qheap_error =
        relative(printed_q, series_q).max(relative(general_q, series_q)).max(relative(ode.flux, series_q));
    let qheap_row = row(
        "eq. qheap",
        "Q_heap/(D√(gD)) = s^{1/2}/K^{5/2} ∫ (F³/μT)^{1/2} F′ dφ/φ",
        "Q = ∫φV dz from its definition on the depth ODE, eq. qheap as printed by tanh-sinh, and \
         the general solver, against the exact series Γ(5/2) Li_{5/2}(Δ/φM)/Δ",
        format!(
            "integral {:.15} (quadrature) vs {:.15} (series); Q = {series_q:.15} (series), \
             {printed_q:.15} (printed form), {general_q:.15} (general), {:.15} (∫φV dz, ODE)",
            c_q.value,
            heap::flux_coefficient(p)?,
            ode.flux
        ),
        verdict(qheap_error, 1e-10, "eq. qheap", &format!("{qheap_error:.1e}")),
        true,
    );

    // eq. vprof: the printed ratio of integrals, with φ(z) from eq. plog.
    let mut vprof = (0.0, 0.0);
    for (i, &r) in ratios.iter().enumerate().skip(1) {
        let gap = heap.compaction(r * l)?.gap;
        let printed = paper_heap_integral(p, 1, 0.0, gap).value / c_v.value;
        vprof = worst([vprof, (relative(ode.velocity[i] / ode.velocity[0], printed), r)]);
    }
    let vprof_row = row(
        "eq. vprof",
        "V_heap(z)/V_heap(0) = ∫_{φ(z)}^{φM} (F/μT)^{1/2} F′ dφ/φ / ∫_{φm}^{φM} (…)",
        "the ratio as printed (tanh-sinh, φ(z) from eq. plog) against V(z)/V(0) of the depth ODE",
        format!("largest relative difference {:.1e} (at z/L = {})", vprof.0, vprof.1),
        verdict(vprof.0, 1e-10, "eq. vprof", &format!("{:.1e}", vprof.0)),
        true,
    );
    Ok(vec![velo_row, vheap_row, qheap_row, vprof_row])
}

/// eq. (vsimpl): the fit of the relative velocity against the exact profile.
pub(super) fn velocity_fit(p: &Params, theta: f64) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    let ratios: Vec<f64> = (0..=1000).map(|k| 0.01 * f64::from(k)).collect();
    let depths: Vec<f64> = ratios.iter().map(|r| r * l).collect();
    let profile = flow.profile(&depths)?;
    let v0 = profile.velocity[0];
    let errors = depths.iter().zip(&profile.velocity).zip(&ratios);
    let errors = errors.map(|((&z, &v), &r)| Ok(((heap.velocity_fit(z)? - v / v0).abs(), r)));
    let (error, at) = worst(errors.collect::<Result<Vec<_>>>()?);
    Ok(row(
        "eq. vsimpl",
        "1 − V_heap(z)/V_heap(0) ≈ ((φ_heap(z) − φm)/(φM − φm))^{3/2} (\"can be fitted by\")",
        "the fit against V/V(0) of the general solver on z/L = 0, 0.01, …, 10",
        format!(
            "max |fit − exact| = {error:.4} at z/L = {at:.2}, {} the {:.0} % of V(0) of an approximation",
            within(error),
            100.0 * APPROXIMATE
        ),
        approximation(error, format!("z/L = {at:.2}"), "eq. vsimpl fits V/V(0)"),
        false,
    ))
}
