//! The general chute path against the closed forms, for the paper's closure.

use granshear::analytic::chute::{self, VerticalChute};
use granshear::model::PaperClosure;
use granshear::numeric::flows::chute::ChuteSolver;
use granshear::Params;

fn sets() -> [Params; 3] {
    [
        Params::default(),
        Params::two_d(),
        Params { phi_m: 0.3, phi_max: 0.9, f0: 2.5, mu_t0: 0.4, mu: 0.6, dilatancy: 1.3 },
    ]
}

#[test]
fn plug_and_layer_width_agree_with_the_closed_forms_to_1e_12() {
    let mut worst = 0.0f64;
    for p in sets() {
        let closure = PaperClosure::new(p).unwrap();
        for pressure in [0.3, 1.0, 3.0, 10.0, 40.0] {
            let solver = ChuteSolver::new(&closure, pressure).unwrap();
            let z_star = chute::plug_half_width(&p, pressure).unwrap();
            assert!(((solver.plug_half_width() - z_star) / z_star).abs() < 1e-13);
            let plug = solver.plug().phi;
            for f in [0.1, 0.5, 0.9] {
                let phi_w = p.phi_m + f * (plug - p.phi_m);
                let exact = VerticalChute::new(&p, pressure, phi_w).unwrap().layer_width();
                let got = solver.layer_width(phi_w).unwrap();
                let e = ((got.value - exact) / exact).abs();
                assert!(e < 1e-12, "{p:?} P={pressure} φw={phi_w}: {e:e}");
                worst = worst.max(e);
            }
        }
    }
    println!("max relative difference of the layer width: {worst:.2e}");
}

#[test]
fn relative_velocity_runs_from_one_in_the_plug_to_zero_at_the_wall() {
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let solver = ChuteSolver::new(&closure, 3.0).unwrap();
    let profile = solver.profile(0.55, 101).unwrap();
    assert!((profile.velocity[0] - 1.0).abs() < 1e-13);
    assert!(profile.velocity[100].abs() < 1e-13);
    assert!(profile.velocity.windows(2).all(|w| w[1] <= w[0]));
    let fit = VerticalChute::new(&p, 3.0, 0.55).unwrap();
    let max_fit_error = profile
        .z
        .iter()
        .zip(&profile.velocity)
        .map(|(&z, &v)| (fit.velocity_fit(z.min(fit.wall_position())).unwrap() - v).abs())
        .fold(0.0, f64::max);
    println!("max |fit - exact| of eq. eq:fit at P = 3, φw = 0.55: {max_fit_error:.3e}");
}

#[test]
fn profile_velocity_agrees_with_pointwise_jumps_to_1e_13() {
    // Vplug − V(z) is the jump across the layer for a wall at φ(z): the relative velocity
    // at each point is 1 − jump(φ(z))/jump(φw), each jump its own tanh-sinh quadrature.
    let mut worst = 0.0f64;
    for p in sets() {
        let closure = PaperClosure::new(p).unwrap();
        for pressure in [0.3, 3.0, 40.0] {
            let solver = ChuteSolver::new(&closure, pressure).unwrap();
            let plug = solver.plug();
            for f in [0.1, 0.9] {
                let phi_w = p.phi_m + f * (plug.phi - p.phi_m);
                let profile = solver.profile(phi_w, 1000).unwrap();
                let wall_jump = solver.velocity_jump(phi_w).unwrap().value;
                for (phi, v) in profile.phi.iter().zip(&profile.velocity).step_by(7) {
                    let pointwise = if *phi >= plug.phi {
                        1.0
                    } else {
                        1.0 - solver.velocity_jump(*phi).unwrap().value / wall_jump
                    };
                    let e = (v - pointwise).abs();
                    assert!(e <= 1e-13, "{p:?} P={pressure} φw={phi_w} φ={phi}: {v} vs {pointwise}");
                    worst = worst.max(e);
                }
            }
        }
    }
    println!("chute profiles against pointwise jumps: max difference {worst:.2e} (in units of the jump)");
}
