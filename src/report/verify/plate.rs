//! Rows of the flow on a rough plate (section 3.2): the flux eq. (qplate) against ∫φV dz
//! on the depth ODE, and the small-h form eq. (qsimp) with its measured error and order.

use super::support::{
    default_theta, integrate_in_depth, paper_closure_flow, paper_heap_integral, relative, row, verdict,
    Check, Status,
};
use crate::analytic::heap::Heap;
use crate::error::Result;
use crate::model::{Closure, PaperClosure, Params};
use crate::flows::plate::small_h_error;

/// eq. (qplate): ∫φV dz of the plate's core layer against the printed flux.
pub(super) fn plate_flux(p: &Params) -> Result<Check> {
    let theta = default_theta();
    let closure = PaperClosure::new(*p)?;
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let (h, vs) = (5.0, 0.3);
    let ode = integrate_in_depth(&flow, h, vs, &[])?;
    let (k, s) = (heap.dilatancy_factor(), heap.driving_factor());
    let bottom = heap.compaction(h)?;
    let f_bottom = closure.contact_stress(bottom);
    let printed =
        f_bottom / k * vs + s.sqrt() / k.powf(2.5) * paper_heap_integral(p, 3, bottom.gap, p.delta()).value;
    let general = flow.plate_flux(h, vs)?.value;
    let error = relative(printed, ode.flux).max(relative(general, ode.flux));
    Ok(row(
        "eq. qplate",
        "Q_plate = F(φ_heap(h))/K · Vs + s^{1/2}/K^{5/2} ∫_{φm}^{φ_heap(h)} (F³/μT)^{1/2} F′ dφ/φ",
        "∫₀ʰ φV dz on the depth ODE (V(h) = Vs) against eq. qplate as printed (tanh-sinh) and the \
         general solver; h = 5, Vs = 0.3",
        format!("∫φV dz = {:.15}, printed form {printed:.15}, general {general:.15}", ode.flux),
        verdict(error, 1e-10, "eq. qplate", &format!("{error:.1e}")),
        true,
    ))
}

/// eq. (qsimp): the small-h flux against the exact plate flux.
pub(super) fn plate_small_h(p: &Params) -> Result<Check> {
    let theta = default_theta();
    let l = Heap::new(p, theta)?.thickness();
    let mut report = Vec::new();
    let mut largest = (0.0, String::new());
    for ratio in [0.2, 0.02] {
        for vs in [0.0, 0.3] {
            let error = small_h_error(p, theta, ratio * l, vs)?;
            report.push(format!("h/L = {ratio}, Vs = {vs}: {error:+.2e}"));
            if error.abs() > largest.0 {
                largest = (error.abs(), format!("h/L = {ratio}, Vs = {vs}"));
            }
        }
    }
    Ok(row(
        "eq. qsimp",
        "for h/L ≲ 0.2: Q_plate ≈ φm Vs h + (2/5) φm^{3/2} (s/μT0)^{1/2} h^{5/2}",
        "relative error (Q_qsimp − Q_plate)/Q_plate against the exact flux of eq. qplate (general solver)",
        format!("{}; the error falls about tenfold with h: first order in h/L", report.join("; ")),
        Status::Approximation { max_error: largest.0, at: largest.1 },
        false,
    ))
}
