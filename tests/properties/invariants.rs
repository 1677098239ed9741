//! Physical invariants across the parameter space.

use crate::strategies::{angle_at, config, decades, fraction, frictional_params, params};
use granshear::analytic::gravity;
use granshear::analytic::heap::Heap;
use granshear::analytic::plane::PlaneShear;
use granshear::model::{Compaction, PaperClosure};
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::numeric::flows::gravity::{GravityShear, ShearState};
use granshear::Params;
use proptest::prelude::*;

/// ∫₀ʰ φ dz of the logistic through φ(0) = φM − u0 with length ℓ:
/// φM h + φM ℓ ln((φ(0) + u0 e^{−h/ℓ})/φM). The logarithm's argument is 1 − u0(1 − e^{−h/ℓ})/φM:
/// through ln_1p where that is above 1/2 (no cancellation for small h), else from φ(0) and
/// u0 separately (no cancellation when φ(0) ≪ φM, which φM − u0 could not carry).
fn logistic_mass(phi_max: f64, top: Compaction, length: f64, h: f64) -> f64 {
    let drop = top.gap * (-h / length).exp_m1() / phi_max;
    let log =
        if drop >= -0.5 { drop.ln_1p() } else { ((top.phi + top.gap * (-h / length).exp()) / phi_max).ln() };
    phi_max * h + phi_max * length * log
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn heap_profile_is_monotone_dense_and_on_the_free_surface_line(p in params(), f in fraction()) {
        let theta = angle_at(&p, f);
        let l = Heap::new(&p, theta).unwrap().thickness();
        let closure = PaperClosure::new(p).unwrap();
        let flow = FreeSurface::new(&closure, theta).unwrap();
        let depths: Vec<f64> = (0..40).map(|i| l * 0.25 * f64::from(i)).collect();
        let profile = flow.profile(&depths).unwrap();
        // φ = φM − u rounds: at the surface u = Δ exactly and φ may sit an ulp below φm.
        prop_assert!(profile.phi.iter().all(|&x| p.phi_m - 2.0 * f64::EPSILON * p.phi_max <= x && x <= p.phi_max));
        prop_assert!(profile.gap.iter().all(|&u| u > 0.0 && u <= p.delta() * (1.0 + 4.0 * f64::EPSILON)));
        prop_assert!(profile.gap.windows(2).all(|w| w[1] < w[0]), "φ not increasing with depth");
        prop_assert!(profile.velocity.windows(2).all(|w| w[1] < w[0]), "V not decreasing: {:?}", profile.velocity);
        for (xz, zz) in profile.tau_xz.iter().zip(&profile.tau_zz) {
            prop_assert!((xz - theta.tan() * zz).abs() <= 4.0 * f64::EPSILON * xz.abs());
        }
    }

    #[test]
    fn gravity_shear_conserves_mass(p in frictional_params(), reduced in 0.0..0.95f64, k in 0.2..8.0f64, h in decades(-1.0, 1.5)) {
        let phi0 = p.phi_m + reduced * p.delta();
        let rest_gap = p.phi_max - phi0;
        let s = p.mu * p.contact_stress_at_gap(rest_gap * 10f64.powf(-k));
        let (l0, l) = (gravity::static_length(&p).unwrap(), gravity::moving_length(&p).unwrap());
        let h = h * l0;
        let closure = PaperClosure::new(p).unwrap();
        let solution = GravityShear::new(&closure, h, phi0, s).unwrap().solve().unwrap();
        prop_assert!(solution.state != ShearState::Static);
        let at_rest = logistic_mass(p.phi_max, Compaction::from_phi(p.phi_max, phi0), l0, h);
        let moving = match solution.localization_depth {
            Some(depth) => {
                let star = gravity::phi_star(&p, s).unwrap();
                logistic_mass(p.phi_max, solution.phi_top, l, depth) + logistic_mass(p.phi_max, star, l0, h - depth)
            }
            None => logistic_mass(p.phi_max, solution.phi_top, l, h),
        };
        prop_assert!(((moving - at_rest) / at_rest).abs() <= 1e-12, "mass {moving} vs {at_rest} ({:?})", solution.state);
        prop_assert!(solution.phi_top.phi < phi0, "dilatancy loosens the top");
        // The paper's φ(h) > φ0(h) is a statement about a layer that moves all the way down.
        if solution.state == ShearState::Moving {
            prop_assert!(solution.phi_bottom.phi > gravity::static_profile(&p, phi0, h).unwrap().phi);
        }
    }

    #[test]
    fn gravity_profile_is_monotone(p in frictional_params(), reduced in 0.0..0.95f64, k in 0.2..8.0f64, h in decades(-1.0, 1.5)) {
        let phi0 = p.phi_m + reduced * p.delta();
        let s = p.mu * p.contact_stress_at_gap((p.phi_max - phi0) * 10f64.powf(-k));
        let closure = PaperClosure::new(p).unwrap();
        let solver = GravityShear::new(&closure, h * gravity::static_length(&p).unwrap(), phi0, s).unwrap();
        let profile = solver.profile(300).unwrap();
        prop_assert!(profile.gap.windows(2).all(|w| w[1] <= w[0]), "φ not increasing downwards");
        prop_assert!(profile.velocity.windows(2).all(|w| w[1] <= w[0]), "V not decreasing downwards");
        prop_assert!(profile.gap.iter().all(|&u| u > 0.0));
        // The running integral up the profile ends at the drop the solver integrates at once.
        let solution = solver.solve().unwrap();
        let (top, drop) = (profile.velocity[0], solution.velocity_drop);
        let bound = profile.velocity_error + solution.velocity_drop_error + 1e-13 * drop;
        prop_assert!((top - drop).abs() <= bound, "V(0) = {top:e} vs drop {drop:e} (bound {bound:e})");
    }

    #[test]
    fn dilatancy_raises_the_pressure(p in params(), reduced in 0.01..0.99f64, s in decades(-3.0, 3.0)) {
        let shear = PlaneShear::new(&p, p.phi_m + reduced * p.delta(), s).unwrap();
        prop_assert!(shear.pressure() >= shear.rest_pressure());
        if !shear.is_static() {
            prop_assert!(shear.pressure() > shear.rest_pressure());
            let f = shear.friction();
            prop_assert!(f > p.mu && f < p.mu + 1.0 / p.dilatancy, "S/P = {f}");
        }
    }

    #[test]
    fn a_plate_never_carries_more_than_the_heap(p in params(), f in fraction(), h in decades(-2.0, 1.3), slip in 0.0..=1.0f64) {
        let theta = angle_at(&p, f);
        let heap = Heap::new(&p, theta).unwrap();
        let h = h * heap.thickness();
        let closure = PaperClosure::new(p).unwrap();
        let flow = FreeSurface::new(&closure, theta).unwrap();
        let v_heap = flow.velocity_at_gap(heap.compaction(h).unwrap().gap).value;
        let q_plate = flow.plate_flux(h, slip * v_heap).unwrap().value;
        prop_assert!(q_plate <= heap.flux() * (1.0 + 1e-12), "{q_plate} > {}", heap.flux());
    }

    #[test]
    fn f0_and_mu_t0_enter_as_the_prefactors_say(p in params(), f in fraction(), k in decades(-2.0, 2.0), m in decades(-2.0, 2.0)) {
        // V(0) ∝ F0^{3/2} μT0^{−1/2}, Q ∝ F0^{5/2} μT0^{−1/2}, L ∝ F0, φ(z) a function of z/F0.
        let theta = angle_at(&p, f);
        let scaled = Params { f0: k * p.f0, mu_t0: m * p.mu_t0, ..p };
        let (a, b) = (Heap::new(&p, theta).unwrap(), Heap::new(&scaled, theta).unwrap());
        let close = |x: f64, y: f64| ((x - y) / y).abs() <= 1e-13;
        prop_assert!(close(b.thickness(), k * a.thickness()));
        prop_assert!(close(b.surface_velocity(), k.powf(1.5) / m.sqrt() * a.surface_velocity()));
        prop_assert!(close(b.flux(), k.powf(2.5) / m.sqrt() * a.flux()));
        prop_assert!(close(b.compaction(k * 2.0).unwrap().gap, a.compaction(2.0).unwrap().gap));
        // The general path obeys the same scaling.
        let (ca, cb) = (PaperClosure::new(p).unwrap(), PaperClosure::new(scaled).unwrap());
        let (fa, fb) = (FreeSurface::new(&ca, theta).unwrap(), FreeSurface::new(&cb, theta).unwrap());
        prop_assert!(((fb.flux().value / fa.flux().value) / (k.powf(2.5) / m.sqrt()) - 1.0).abs() <= 1e-12);
    }
}

/// Found by `gravity_shear_conserves_mass` at λ = 1 + μ μN/μT ≈ 35: mass conservation needs
/// φ(0) ≈ 6e-16, which the solver once refused as "within rounding of 0" (it searched φ(0)
/// in ln u, where φ = φM − u has no digits left there). In the log-odds ln(u/φ) it is an
/// ordinary root: the mass balances to 1e-12 and φ(0) matches the closed form.
#[test]
fn mass_conservation_that_drives_the_top_near_zero_is_solved() {
    let p = Params {
        phi_m: 0.06900543739892659,
        phi_max: 0.37092380340518705,
        f0: 0.05183941018400443,
        mu_t0: 1.0,
        mu: 1.413285792360204,
        dilatancy: 23.848537597810854,
    };
    let (phi0, h) = (p.phi_m, 1.0);
    let s = p.mu * p.contact_stress_at_gap(p.delta() * 10f64.powf(-0.2));
    let closure = PaperClosure::new(p).unwrap();
    let solution = GravityShear::new(&closure, h, phi0, s).unwrap().solve().unwrap();
    let (l0, l) = (gravity::static_length(&p).unwrap(), gravity::moving_length(&p).unwrap());
    let at_rest = logistic_mass(p.phi_max, Compaction::from_phi(p.phi_max, phi0), l0, h);
    let moving = match solution.localization_depth {
        Some(depth) => {
            let star = gravity::phi_star(&p, s).unwrap();
            logistic_mass(p.phi_max, solution.phi_top, l, depth)
                + logistic_mass(p.phi_max, star, l0, h - depth)
        }
        None => logistic_mass(p.phi_max, solution.phi_top, l, h),
    };
    assert!(solution.phi_top.phi > 0.0 && solution.phi_top.phi < 1e-14, "{:?}", solution.phi_top);
    assert!(((moving - at_rest) / at_rest).abs() <= 1e-12, "mass {moving} vs {at_rest}");
}
