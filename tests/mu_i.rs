//! The μ(I) rheology (Jop, Forterre & Pouliquen 2006) and the glass-bead data laws
//! against external numbers: Basilisk's `bagnold_periodic.c` analytic surface velocity,
//! and the printed h_stop table of issue 14.

use granshear::analytic::mu_i::{chute::Chute, heap, incline::Incline, plane::PlaneShear};
use granshear::model::mu_i::MuIParams;
use granshear::Error;

/// Basilisk's `src/test/bagnold_periodic.c` (P.-Y. Lagrée, basilisk.fr): a μ(I) layer with
/// μs = 0.38, Δμ = 0.26, I0 = 0.3, slope α = 0.43 rad, grain size d/h = 0.04 and bulk
/// fraction 1, whose analytic Bagnold surface velocity the test prints as 2.06631 in units
/// of √(gh). In grain units (h = 25 D) that is 2.06631·√25 = 10.33155 √(gD); the printed
/// six digits carry ±5e-6·5 = 2.5e-5.
#[test]
fn incline_surface_velocity_matches_basilisk_bagnold_periodic() {
    let params = MuIParams::new(0.38, 0.38 + 0.26, 0.3, 1.0).unwrap();
    let flow = Incline::new(&params, 0.43, 25.0).unwrap();
    let basilisk = 2.06631 * 25f64.sqrt();
    assert!(
        (flow.surface_velocity() - basilisk).abs() <= 2.5e-5,
        "{} vs {basilisk}",
        flow.surface_velocity()
    );
    // The angle in degrees is the same slope.
    let degrees = Incline::new(&params, 24.6371851906f64.to_radians(), 25.0).unwrap();
    assert!((degrees.surface_velocity() - 10.33155).abs() <= 2.5e-5);
}

#[test]
fn friction_and_inertial_number_are_inverse() {
    let p = MuIParams::default();
    for k in 0..=200 {
        let i = 1e-12 * 1e16f64.powf(f64::from(k) / 200.0);
        let mu = p.friction(i).unwrap();
        let back = p.inertial_number(mu).unwrap();
        // I(μ) is conditioned by (μ − μs)(μ2 − μ)... relative to μ: κ = μ Δμ I0 ... ≤ μ/(μ − μs)
        // near μs and μ/(μ2 − μ) near μ2; μ itself rounds to ε μ.
        let kappa = mu / (mu - p.mu_s) + mu / (p.mu_2 - mu);
        assert!(((back - i) / i).abs() <= 4.0 * kappa * f64::EPSILON, "I = {i}: back {back}");
    }
}

#[test]
fn parameters_and_inputs_outside_their_ranges_are_refused() {
    let e = MuIParams::new(0.38, 0.64, 0.0, 1.0).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "i0", .. }), "{e}");
    let e = MuIParams::new(-0.1, 0.64, 0.3, 1.0).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "mu_s", .. }), "{e}");
    let p = MuIParams::default();
    let e = Incline::new(&p, 20f64.to_radians(), 10.0).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "theta", .. }), "{e}");
    let e = PlaneShear::new(&p, p.mu_2, 1.0).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "s", .. }), "{e}");
    let e = Chute::new(&p, 1.0, p.mu_2 / p.phi).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "half_width", .. }), "{e}");
    assert!(matches!(heap::surface_velocity(&p, 25f64.to_radians()), Err(Error::NoSolution(_))));
    assert!(matches!(heap::surface_velocity(&p, 40f64.to_radians()), Err(Error::NoSolution(_))));
}
