//! The closed-form gravity layer (`analytic::gravity::layer`) against the mpmath
//! references of the localized case (`tools/reference/gravity_layer.py`, masses by 40-digit
//! quadrature of the profiles) and against the general numeric path (DOP853 + Brent) for
//! the paper's closure: static, moving and localized states.

mod common;

use granshear::analytic::gravity;
use granshear::model::PaperClosure;
use granshear::numeric::flows::gravity::{GravityShear, ShearState};
use granshear::Params;

fn sets() -> Vec<Params> {
    vec![
        Params::default(),
        Params::two_d(),
        Params { phi_m: 0.3, phi_max: 0.9, f0: 2.5, mu_t0: 0.4, mu: 0.6, dilatancy: 1.3 },
    ]
}

fn rel(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        a.abs()
    } else {
        ((a - b) / b).abs()
    }
}

#[test]
fn closed_form_layer_matches_the_numeric_path() {
    let (mut worst, mut counts) = (0.0f64, [0usize; 3]);
    for p in sets() {
        let closure = PaperClosure::new(p).unwrap();
        for reduced in [0.0, 0.2, 0.5, 0.8] {
            let phi0 = p.phi_m + reduced * p.delta();
            for h in [0.5, 5.0, 20.0, 60.0, 200.0] {
                let f0 = p.contact_stress(granshear::model::Compaction::from_phi(p.phi_max, phi0));
                for s_over in [0.5, 1.05, 1.5, 3.0, 8.0] {
                    let s = p.mu * (f0 * s_over + 0.2 * s_over);
                    let numeric = GravityShear::new(&closure, h, phi0, s).unwrap().solve().unwrap();
                    let closed = gravity::layer(&p, h, phi0, s).unwrap();
                    assert_eq!(closed.state, numeric.state, "{p:?} h={h} φ0={phi0} S={s}");
                    let e = rel(closed.phi_top.phi, numeric.phi_top.phi)
                        .max(rel(closed.phi_bottom.phi, numeric.phi_bottom.phi));
                    // The numeric depth carries the ODE's error amplified by
                    // dz_loc/d ln u = L/(1 − u/φM): measured up to 7e-12 relative off
                    // mpmath, where the closed form is within 1e-15 (test below).
                    if let (Some(a), Some(b)) = (closed.localization_depth, numeric.localization_depth) {
                        assert!(rel(a, b) <= 2e-11, "{p:?} h={h} φ0={phi0} S={s}: depth {a} vs {b}");
                    }
                    // The numeric path's own error (DOP853 at rtol 1e-13 and its root): up to 1.2e-12.
                    assert!(e <= 3e-12, "{p:?} h={h} φ0={phi0} S={s}: {e:e}");
                    worst = worst.max(e);
                    counts[match closed.state {
                        ShearState::Static => 0,
                        ShearState::Moving => 1,
                        ShearState::Localized => 2,
                    }] += 1;
                }
            }
        }
    }
    println!("static/moving/localized cases {counts:?}; worst relative difference {worst:.2e}");
    assert!(counts.iter().all(|&n| n >= 10), "{counts:?}");
}

#[test]
fn localized_layer_matches_mpmath() {
    let path = common::data_dir().join("gravity-layer-localized.json");
    let raw: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let file = common::load("gravity-layer-localized");
    let (mut worst_top, mut worst_depth) = (0.0f64, 0.0f64);
    for (case, raw) in file.cases.iter().zip(raw["cases"].as_array().unwrap()) {
        let i = &case.inputs;
        let layer = gravity::layer(&case.params, i.h.unwrap(), i.phi0.unwrap(), i.s.unwrap()).unwrap();
        assert_eq!(layer.state, ShearState::Localized, "{} {:?}", case.set, i);
        let depth = raw["localization_depth"].as_f64().unwrap();
        worst_top = worst_top.max(rel(layer.phi_top.phi, case.value.expect("phi(0) always has a value")));
        worst_depth = worst_depth.max(rel(layer.localization_depth.unwrap(), depth));
    }
    println!("localized: worst relative error φ(0) {worst_top:.2e}, depth {worst_depth:.2e}");
    assert!(worst_top <= 1e-14 && worst_depth <= 1e-13, "{worst_top:e} {worst_depth:e}");
}

#[test]
fn closed_form_layer_rejects_bad_inputs() {
    let p = Params::default();
    assert!(gravity::layer(&p, -1.0, 0.55, 0.9).is_err());
    assert!(gravity::layer(&p, 60.0, 0.7, 0.9).is_err());
    assert!(gravity::layer(&p, 60.0, 0.55, -0.1).is_err());
}
