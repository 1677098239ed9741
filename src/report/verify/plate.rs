//! Rows of the flow on a rough plate (section 3.2): the flux eq. (qplate) against ∫φV dz
//! on the depth ODE, and the small-h form eq. (qsimp) with its measured error and order.

use super::support::{
    approximation, integrate_in_depth, paper_closure_flow, paper_heap_integral, relative, row, verdict,
    within, Check, APPROXIMATE,
};
use crate::analytic::heap::Heap;
use crate::error::Result;
use crate::flows::plate::small_h_error;
use crate::model::{Closure, PaperClosure, Params};

/// eq. (qplate): ∫φV dz of the plate's core layer against the printed flux.
pub(super) fn plate_flux(p: &Params, theta: f64) -> Result<Check> {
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

/// eq. (qsimp): the small-h flux against the exact plate flux, at h/L = 0.2 and 0.02; the
/// order in h/L measured from the fall of the error between them.
pub(super) fn plate_small_h(p: &Params, theta: f64) -> Result<Check> {
    let l = Heap::new(p, theta)?.thickness();
    let (thick, thin) = (0.2, 0.02);
    let mut report = Vec::new();
    let mut orders = Vec::new();
    let mut largest = (0.0, String::new());
    for vs in [0.0, 0.3] {
        let mut errors = [0.0; 2];
        for (error, ratio) in errors.iter_mut().zip([thick, thin]) {
            *error = small_h_error(p, theta, ratio * l, vs)?;
            report.push(format!("h/L = {ratio}, Vs = {vs}: {error:+.2e}"));
            if error.abs() > largest.0 {
                largest = (error.abs(), format!("h/L = {ratio}, Vs = {vs}"));
            }
        }
        let fall = (errors[0] / errors[1]).abs();
        let order = fall.ln() / (thick / thin).ln();
        orders.push(format!("{fall:.1}-fold at Vs = {vs} (order {order:.2} in h/L)"));
    }
    Ok(row(
        "eq. qsimp",
        "for h/L ≲ 0.2: Q_plate ≈ φm Vs h + (2/5) φm^{3/2} (s/μT0)^{1/2} h^{5/2}",
        "relative error (Q_qsimp − Q_plate)/Q_plate against the exact flux of eq. qplate (general solver)",
        format!(
            "{}; from h/L = {thick} to {thin} the error falls {}; the largest is {} the {:.0} % of an \
             approximation",
            report.join("; "),
            orders.join(" and "),
            within(largest.0),
            100.0 * APPROXIMATE
        ),
        approximation(largest.0, largest.1, "eq. qsimp for h/L ≲ 0.2"),
        false,
    ))
}
