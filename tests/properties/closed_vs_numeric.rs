//! Every closed form against the general numeric path, within the tolerance its docs state.

use crate::strategies::{angle_at, config, decades, fraction, frictional_params, params};
use granshear::analytic::chute::VerticalChute;
use granshear::analytic::gravity;
use granshear::analytic::heap::Heap;
use granshear::model::PaperClosure;
use granshear::numeric::flows::chute::ChuteSolver;
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::numeric::flows::gravity::{GravityShear, ShearState};
use proptest::prelude::*;

fn relative(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn heap_surface_velocity_and_flux(p in params(), f in fraction()) {
        let theta = angle_at(&p, f);
        let exact = Heap::new(&p, theta).unwrap();
        let closure = PaperClosure::new(p).unwrap();
        let flow = FreeSurface::new(&closure, theta).unwrap();
        let (v, q) = (flow.surface_velocity(), flow.flux());
        // Where Δ ≪ φM the integrand carries the rounding of φ − φm (ε φM/Δ relative, 2e-13 at
        // Δ/φM = 1e-3), so tanh-sinh may not certify its 1e-14; it must still certify 1e-12.
        for i in [v, q] {
            prop_assert!(i.converged || i.error_estimate <= 1e-12 * i.value.abs(), "{i:?}");
        }
        prop_assert!(relative(v.value, exact.surface_velocity()) <= 1e-12, "V(0) {} vs {}", v.value, exact.surface_velocity());
        prop_assert!(relative(q.value, exact.flux()) <= 1e-12, "Q {} vs {}", q.value, exact.flux());
    }

    #[test]
    fn heap_compaction_profile(p in params(), f in fraction(), depth in decades(-3.0, 1.5)) {
        let theta = angle_at(&p, f);
        let exact = Heap::new(&p, theta).unwrap();
        let closure = PaperClosure::new(p).unwrap();
        let flow = FreeSurface::new(&closure, theta).unwrap();
        let z = depth * exact.thickness();
        let got = flow.compactions(&[z]).unwrap().points;
        let want = exact.compaction(z).unwrap();
        prop_assert!(relative(got[0].gap, want.gap) <= 1e-10, "gap {} vs {}", got[0].gap, want.gap);
    }

    #[test]
    fn gravity_top_compaction_of_a_moving_layer(p in params(), reduced in 0.0..0.99f64, h in decades(-2.0, 1.0)) {
        let phi0 = p.phi_m + reduced * p.delta();
        let h = h * gravity::static_length(&p).unwrap();
        // φ* far beyond φ(h) (u* at most half of the closed form's u(h)): the whole layer moves.
        let exact_top = gravity::phi_top_uniform(&p, h, phi0).unwrap();
        let bottom_gap = gravity::moving_profile(&p, exact_top.phi, h).unwrap().gap;
        let s = (p.mu * p.contact_stress_at_gap((1e-12 * p.delta()).min(0.5 * bottom_gap))).max(1e-300);
        let closure = PaperClosure::new(p).unwrap();
        let solution = GravityShear::new(&closure, h, phi0, s).unwrap().solve().unwrap();
        prop_assert_eq!(solution.state, ShearState::Moving);
        let exact = exact_top.phi;
        let error = (solution.phi_top.phi - exact).abs();
        prop_assert!(exact < p.phi_m || error <= 1e-12 * exact, "{} vs {exact}, estimate {:e}", solution.phi_top.phi, solution.phi_top_error);
        // The solver's estimate must bound its error. The closed form has rounding of its own:
        // φ(0)/φM = e^{λ ln(1 − u0(1 − e^{−H})/φM)}·(ratio of two expm1), whose exponent carries
        // ~3ε relative, i.e. 3ε|λ ln(…)| in the result, plus ~16ε for the other operations.
        let log_mean = ((p.phi_max - phi0) * (-h / gravity::static_length(&p).unwrap()).exp_m1() / p.phi_max).ln_1p();
        let reference_rounding = (3.0 * (1.0 + p.mu * p.dilatancy) * log_mean.abs() + 16.0) * f64::EPSILON * exact;
        prop_assert!(error <= solution.phi_top_error + reference_rounding, "error {error:e} above the estimate {:e} + the reference's rounding {reference_rounding:e} ({} vs {exact})", solution.phi_top_error, solution.phi_top.phi);
    }

    #[test]
    fn chute_layer_width(p in frictional_params(), pressure in decades(-1.0, 1.3), reduced in 0.01..0.99f64) {
        let pressure = pressure * p.f0;
        let closure = PaperClosure::new(p).unwrap();
        let solver = ChuteSolver::new(&closure, pressure).unwrap();
        let star = solver.plug();
        let phi_w = p.phi_m + reduced * (star.phi - p.phi_m);
        let exact = VerticalChute::new(&p, pressure, phi_w).unwrap();
        let width = solver.layer_width(phi_w).unwrap();
        // A narrow dense range costs digits of φ − φm (see docs/accuracy.md, the edge table).
        let tolerance = if p.delta() >= 1e-2 { 1e-11 } else { 1e-9 };
        prop_assert!(relative(width.value, exact.layer_width()) <= tolerance, "{} vs {}", width.value, exact.layer_width());
        prop_assert!(relative(solver.plug_half_width(), exact.plug_half_width()) <= 1e-13);
    }
}
