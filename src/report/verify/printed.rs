//! Rows of the numbers the paper prints without an equation: the heap-flux coefficient
//! "1.4" (section 3.1) and the wall compaction φw/φM = 0.7 of Fig. 8, each compared with
//! what we compute under the given parameters.

use super::support::{paper_heap_integral, row, Check, Status};
use crate::analytic::chute::VerticalChute;
use crate::analytic::heap;
use crate::error::Result;
use crate::model::Params;

/// The printed heap-flux coefficient "1.4".
pub(super) fn printed_flux_coefficient(p: &Params) -> Result<Check> {
    let unit = Params { f0: 1.0, mu_t0: 1.0, ..*p };
    let quadrature = paper_heap_integral(&unit, 3, 0.0, unit.delta()).value;
    let series = heap::flux_coefficient(&unit)?;
    let gamma = 0.75 * std::f64::consts::PI.sqrt(); // Γ(5/2), the integral without 1/φ
    Ok(row(
        "printed 1.4",
        "with φm = 0.5, φM = 0.65: Q_heap/(D√(gD)) = 1.4 F0^{5/2}/μT0^{1/2} · s^{1/2}/K^{5/2}",
        "∫_{φm}^{φM} (F³/μT)^{1/2} F′ dφ/φ with F0 = μT0 = 1 by tanh-sinh and by its exact series",
        format!(
            "{quadrature:.5} (quadrature), {series:.5} (series); φM × {series:.5} = {:.4} ≈ 1.4, so the \
             printed value likely carries a stray factor φM (without the 1/φ the integral is \
             Γ(5/2) = {gamma:.4}, which would print as 1.3)",
            p.phi_max * series
        ),
        Status::Disagrees { paper: "1.4".to_string(), computed: format!("{series:.5}") },
        false,
    ))
}

/// The wall compaction of Fig. 8, φw/φM = 0.7, against the dense range φw > φm.
pub(super) fn figure_8_wall(p: &Params) -> Result<Check> {
    let two_d = Params::two_d();
    let (wall_3d, wall_2d) = (0.7 * p.phi_max, 0.7 * two_d.phi_max);
    let rejected =
        VerticalChute::new(p, 3.0, wall_3d).is_err() && VerticalChute::new(&two_d, 3.0, wall_2d).is_err();
    Ok(row(
        "Fig. 8 φw/φM = 0.7",
        "Fig. 8 uses φw/φM = 0.7, while the text needs φw > φm for the flow to be dense up to the plates",
        "φw = 0.7 φM with the 3D and 2D parameter sets, against φm; VerticalChute::new",
        format!(
            "φw = {wall_3d:.3} < φm = {} (3D), φw = {wall_2d:.2} < φm = {} (2D); rejected by the solver: {rejected}",
            p.phi_m, two_d.phi_m
        ),
        Status::Disagrees {
            paper: "φw/φM = 0.7 with φw > φm".into(),
            computed: format!("φw = {wall_3d:.3} < φm = {} (3D)", p.phi_m),
        },
        false,
    ))
}
