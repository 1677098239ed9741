//! The general gravity-shear path against the closed form where the whole layer moves, and
//! the invariants of the localized case.

use granshear::analytic::gravity;
use granshear::model::{Closure, PaperClosure};
use granshear::numeric::flows::gravity::{GravityShear, ShearState};
use granshear::Params;

fn sets() -> Vec<Params> {
    vec![
        Params::default(),
        Params::two_d(),
        Params { phi_m: 0.3, phi_max: 0.9, f0: 2.5, mu_t0: 0.4, mu: 0.6, dilatancy: 1.3 },
    ]
}

#[test]
fn moving_layers_conserve_mass_as_the_closed_form_says() {
    let mut checked = 0;
    let mut worst = 0.0f64;
    for p in sets() {
        let closure = PaperClosure::new(p).unwrap();
        for reduced in [0.1, 0.5, 0.9] {
            let phi0 = p.phi_m + reduced * p.delta();
            for h in [0.01, 0.3, 1.0, 3.0] {
                // A shear stress large enough that φ* lies beyond φ(h): no localization.
                let s = p.mu * p.contact_stress_at_gap(1e-9 * p.delta());
                let solution = GravityShear::new(&closure, h, phi0, s).unwrap().solve().unwrap();
                if solution.state != ShearState::Moving {
                    continue;
                }
                let exact = gravity::phi_top_uniform(&p, h, phi0).unwrap().phi;
                let e = ((solution.phi_top.phi - exact) / exact).abs();
                assert!(e <= 1e-12, "{p:?} h={h} φ0={phi0}: {} vs {exact} ({e:e})", solution.phi_top.phi);
                assert!(
                    solution.phi_top_error >= (solution.phi_top.phi - exact).abs(),
                    "estimate {:e} does not bound {:e} at h={h} φ0={phi0} {p:?}",
                    solution.phi_top_error,
                    (solution.phi_top.phi - exact).abs()
                );
                worst = worst.max(e);
                checked += 1;
            }
        }
    }
    assert!(checked >= 30, "only {checked} moving cases");
    println!("{checked} moving cases, max relative difference of φ(0) from the closed form: {worst:.2e}");
}

#[test]
fn localized_layer_rests_below_phi_star_and_is_static_when_weakly_sheared() {
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let solved = GravityShear::new(&closure, 60.0, 0.55, 0.9).unwrap().solve().unwrap();
    assert_eq!(solved.state, ShearState::Localized);
    let depth = solved.localization_depth.unwrap();
    assert!(depth > 0.0 && depth < 60.0);
    assert!(solved.phi_top.phi < closure.phi_m(), "mass conservation loosens the top below φm here");
    assert!(!solved.warnings.is_empty());
    let at_rest = GravityShear::new(&closure, 60.0, 0.55, 0.1).unwrap().solve().unwrap();
    assert_eq!(at_rest.state, ShearState::Static);
    assert_eq!(at_rest.velocity_drop, 0.0);
}
