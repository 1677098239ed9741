//! Rows of the numbers the paper prints without an equation: the heap-flux coefficient
//! "1.4" (section 3.1) and the wall compaction φw/φM = 0.7 of Fig. 8, each compared with
//! what we compute under the given parameters.

use super::support::{half_unit, paper_heap_integral, rounds_text, rounds_to, row, verdict, Check, Status};
use crate::analytic::chute::VerticalChute;
use crate::analytic::heap;
use crate::error::Result;
use crate::model::Params;

/// The printed heap-flux coefficient "1.4" (section 3.1), to the printed digit.
pub(super) const PRINTED_FLUX_COEFFICIENT: f64 = 1.4;

/// The wall compaction of Fig. 8, φw/φM = 0.7.
pub(super) const FIGURE_8_WALL_RATIO: f64 = 0.7;

/// The printed heap-flux coefficient "1.4" against ∫ (F³/μT)^{1/2} F′ dφ/φ (F0 = μT0 = 1)
/// under the given φm, φM: it holds when the integral prints as 1.4 (within half a unit of
/// the printed digit, ±0.05); the prose says whether φM times it, or the integral without
/// the 1/φ (Γ(5/2)), would print as 1.4 instead.
pub(super) fn printed_flux_coefficient(p: &Params) -> Result<Check> {
    let unit = Params { f0: 1.0, mu_t0: 1.0, ..*p };
    let quadrature = paper_heap_integral(&unit, 3, 0.0, unit.delta()).value;
    let series = heap::flux_coefficient(&unit)?;
    let scaled = p.phi_max * series;
    let gamma = 0.75 * std::f64::consts::PI.sqrt(); // Γ(5/2), the integral without 1/φ
    let printed = PRINTED_FLUX_COEFFICIENT;
    let (direct, by_phi_max) = (rounds_to(series, printed, 1), rounds_to(scaled, printed, 1));
    let mut computed = format!(
        "with φm = {}, φM = {}: {quadrature:.5} (quadrature), {series:.5} (series), which {} to {printed} \
         (within ±0.05, half a unit of the printed digit); φM × {series:.5} = {scaled:.4}, which {} to {printed}",
        p.phi_m,
        p.phi_max,
        rounds_text(direct),
        rounds_text(by_phi_max)
    );
    if !direct && by_phi_max {
        computed.push_str(", so the printed value likely carries a stray factor φM");
    }
    computed.push_str(&format!(
        " (without the 1/φ the integral is Γ(5/2) = {gamma:.4}, which {} to {printed})",
        rounds_text(rounds_to(gamma, printed, 1))
    ));
    Ok(row(
        "printed 1.4",
        "with φm = 0.5, φM = 0.65: Q_heap/(D√(gD)) = 1.4 F0^{5/2}/μT0^{1/2} · s^{1/2}/K^{5/2}",
        "∫_{φm}^{φM} (F³/μT)^{1/2} F′ dφ/φ with F0 = μT0 = 1 by tanh-sinh and by its exact series, \
         against 1.4 to its printed digit",
        computed,
        verdict((series - printed).abs(), half_unit(1), "1.4", &format!("{series:.5}")),
        false,
    ))
}

/// The wall compaction of Fig. 8, φw/φM = 0.7, against the text's φw > φm: it holds when
/// 0.7 φM > φm under the given parameters and the chute at P = 3 accepts that wall.
pub(super) fn figure_8_wall(p: &Params) -> Result<Check> {
    let two_d = Params::two_d();
    let (wall, wall_2d) = (FIGURE_8_WALL_RATIO * p.phi_max, FIGURE_8_WALL_RATIO * two_d.phi_max);
    let order = |a: f64, b: f64| {
        if a > b {
            ">"
        } else if a < b {
            "<"
        } else {
            "="
        }
    };
    let accepted = VerticalChute::new(p, 3.0, wall).is_ok();
    let dense = wall > p.phi_m;
    let computed = format!(
        "φw = 0.7 φM = {wall:.4} {} φm = {}; VerticalChute::new at P = 3 {} it; with the 2D set \
         (φm = {}, φM = {}) φw = {wall_2d:.4} {} φm",
        order(wall, p.phi_m),
        p.phi_m,
        if accepted { "accepts" } else { "rejects" },
        two_d.phi_m,
        two_d.phi_max,
        order(wall_2d, two_d.phi_m)
    );
    let status = if dense && accepted {
        verdict(0.0, 0.0, "φw > φm", "")
    } else {
        Status::Disagrees {
            paper: "φw/φM = 0.7 with φw > φm".into(),
            computed: format!("φw = {wall:.4} {} φm = {}", order(wall, p.phi_m), p.phi_m),
        }
    };
    Ok(row(
        "Fig. 8 φw/φM = 0.7",
        "Fig. 8: \"reduced compaction profiles φ/φM with φw/φM = 0.7\"; the text: \"the wall compaction φw \
         must be larger than φm\" for the flow to be dense up to the plates",
        "φw = 0.7 φM with the given parameters (and the 2D set), against φm",
        computed,
        status,
        false,
    ))
}
