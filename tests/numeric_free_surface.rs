//! The general free-surface path against the closed forms, for the paper's closure.

use granshear::analytic::heap::{self, Heap};
use granshear::model::{Closure, PaperClosure};
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::Params;

fn sets() -> Vec<Params> {
    vec![
        Params::default(),
        Params::two_d(),
        Params { phi_m: 0.3, phi_max: 0.9, f0: 2.5, mu_t0: 0.4, mu: 0.6, dilatancy: 1.3 },
        Params { phi_m: 0.02, phi_max: 0.97, f0: 0.7, mu_t0: 3.0, mu: 0.1, dilatancy: 12.0 },
    ]
}

fn angles(p: &Params) -> Vec<f64> {
    let (low, high) = (heap::theta_min(p).unwrap(), heap::theta_max(p).unwrap());
    [0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99].iter().map(|f| low + f * (high - low)).collect()
}

#[test]
fn surface_velocity_and_flux_agree_with_the_closed_forms_to_1e_12() {
    let mut worst = (0.0f64, 0.0f64);
    for p in sets() {
        let closure = PaperClosure::new(p).unwrap();
        for theta in angles(&p) {
            let exact = Heap::new(&p, theta).unwrap();
            let flow = FreeSurface::new(&closure, theta).unwrap();
            let (v, q) = (flow.surface_velocity(), flow.flux());
            let ev = ((v.value - exact.surface_velocity()) / exact.surface_velocity()).abs();
            let eq = ((q.value - exact.flux()) / exact.flux()).abs();
            assert!(v.converged && q.converged);
            assert!(ev <= 1e-12 && eq <= 1e-12, "{p:?} θ={theta}: {ev:e} {eq:e}");
            worst = (worst.0.max(ev), worst.1.max(eq));
        }
    }
    println!("max relative difference numeric vs analytic: V(0) {:.2e}, Q {:.2e}", worst.0, worst.1);
}

#[test]
fn compaction_profile_agrees_with_eq_plog_to_1e_10() {
    for p in sets() {
        let closure = PaperClosure::new(p).unwrap();
        for theta in angles(&p) {
            let exact = Heap::new(&p, theta).unwrap();
            let l = exact.thickness();
            let depths: Vec<f64> = (0..200).map(|i| l * 0.05 * f64::from(i)).collect();
            let flow = FreeSurface::new(&closure, theta).unwrap();
            let got = flow.compactions(&depths).unwrap().points;
            for (z, c) in depths.iter().zip(&got) {
                let want = exact.compaction(*z).unwrap();
                let e = ((c.gap - want.gap) / want.gap).abs();
                assert!(e <= 1e-10, "{p:?} θ={theta} z={z}: gap {:e} vs {:e} ({e:e})", c.gap, want.gap);
            }
        }
    }
}

#[test]
fn velocity_profile_starts_at_the_surface_velocity() {
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let flow = FreeSurface::new(&closure, 0.45).unwrap();
    let profile = flow.profile(&[0.0, 0.5, 3.0, 30.0]).unwrap();
    let v0 = Heap::new(&p, 0.45).unwrap().surface_velocity();
    assert!(((profile.velocity[0] - v0) / v0).abs() < 1e-13);
    assert!(profile.velocity.windows(2).all(|w| w[1] < w[0]));
    let _ = closure.phi_m();
}

/// The relative difference, at many points, between a 10⁴-point profile (one ODE pass,
/// one running Chebyshev integral) and V found point by point (tanh-sinh from u = 0, the
/// path checked against mpmath in `reference_numeric.rs`), both at the same compactions.
fn worst_profile_difference<C: Closure>(flow: &FreeSurface<C>, depths: &[f64], vs: Option<f64>) -> f64 {
    let profile = match vs {
        Some(vs) => flow.plate_profile(depths, vs).unwrap(),
        None => flow.profile(depths).unwrap(),
    };
    let bottom = flow.velocity_at_gap(*profile.gap.last().unwrap()).value;
    let mut worst = 0.0f64;
    // Every 9th point, and every one of the ten deepest, where V is smallest.
    let n = profile.gap.len();
    for (gap, v) in profile
        .gap
        .iter()
        .zip(&profile.velocity)
        .enumerate()
        .filter(|(i, _)| i % 9 == 0 || *i + 10 >= n)
        .map(|(_, p)| p)
    {
        let pointwise = match vs {
            Some(vs) => vs + flow.velocity_at_gap(*gap).value - bottom,
            None => flow.velocity_at_gap(*gap).value,
        };
        // Above a base, the pointwise V is a difference that loses the digits the profile
        // keeps near the base; it is measured against the velocity the heap has there.
        let scale = vs.map_or(pointwise, |vs| vs + flow.velocity_at_gap(*gap).value);
        if scale > 0.0 {
            worst = worst.max((v - pointwise).abs() / scale);
        }
    }
    worst
}

#[test]
fn ten_thousand_point_profiles_agree_with_pointwise_quadrature_to_1e_12() {
    use granshear::model::LinearFrictionClosure;
    let mut worst = 0.0f64;
    for p in sets() {
        let paper = PaperClosure::new(p).unwrap();
        let linear = LinearFrictionClosure::new(p, p.mu, p.mu + 0.3 / p.dilatancy).unwrap();
        for theta in angles(&p) {
            let length = Heap::new(&p, theta).unwrap().thickness();
            // 5 L evenly, 500 L evenly, and a grid crowded at the surface.
            let grids: [Vec<f64>; 3] = [
                (0..10_000).map(|i| 5.0 * length * i as f64 / 9_999.0).collect(),
                (0..10_000).map(|i| 500.0 * length * i as f64 / 9_999.0).collect(),
                (0..10_000).map(|i| 5.0 * length * (i as f64 / 9_999.0).powi(4)).collect(),
            ];
            let flow = FreeSurface::new(&paper, theta).unwrap();
            for depths in &grids {
                worst = worst.max(worst_profile_difference(&flow, depths, None));
            }
            // The plate's core layer above a still or a sliding base.
            for vs in [0.0, 0.1] {
                worst = worst.max(worst_profile_difference(&flow, &grids[0], Some(vs)));
            }
            let (low, high) = linear.free_surface_tan_range();
            if theta.tan() > low && theta.tan() < high {
                let flow = FreeSurface::new(&linear, theta).unwrap();
                worst = worst.max(worst_profile_difference(&flow, &grids[0], None));
            }
            assert!(worst <= 1e-12, "{p:?} θ={theta}: {worst:e}");
        }
    }
    println!("10⁴-point profiles against pointwise V: max relative difference {worst:.2e}");
}

#[test]
fn constant_factors_give_what_the_per_node_path_gives() {
    // A linear-friction closure with μ(φm) = μ(φM) is the paper's closure without the
    // promise of constant μ and μN/μT, so it takes the per-node path.
    use granshear::model::LinearFrictionClosure;
    for p in sets() {
        let (paper, linear) =
            (PaperClosure::new(p).unwrap(), LinearFrictionClosure::new(p, p.mu, p.mu).unwrap());
        assert!(
            paper.constant_friction_and_dilatancy().is_some()
                && linear.constant_friction_and_dilatancy().is_none()
        );
        for theta in angles(&p) {
            let (a, b) =
                (FreeSurface::new(&paper, theta).unwrap(), FreeSurface::new(&linear, theta).unwrap());
            for (x, y) in
                [(a.surface_velocity().value, b.surface_velocity().value), (a.flux().value, b.flux().value)]
            {
                assert!(((x - y) / y).abs() <= 4.0 * f64::EPSILON, "{p:?} θ={theta}: {x} vs {y}");
            }
        }
    }
}

#[test]
fn depths_an_ulp_apart_give_finite_monotone_profiles() {
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let flow = FreeSurface::new(&closure, 0.45).unwrap();
    let mut depths = vec![0.0];
    for k in 1..=20 {
        let z = k as f64 * 0.3;
        depths.extend([z, f64::from_bits(z.to_bits() + 1), f64::from_bits(z.to_bits() + 2)]);
    }
    for profile in [flow.profile(&depths).unwrap(), flow.plate_profile(&depths, 0.0).unwrap()] {
        assert!(profile.velocity.iter().all(|v| v.is_finite() && *v >= 0.0), "{:?}", profile.velocity);
        assert!(profile.velocity.windows(2).all(|w| w[1] <= w[0]));
    }
}
