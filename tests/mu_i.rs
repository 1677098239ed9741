//! The μ(I) rheology (Jop, Forterre & Pouliquen 2006) and the glass-bead data laws
//! against external numbers: Basilisk's `bagnold_periodic.c` analytic surface velocity,
//! and the printed h_stop table of issue 14.

use granshear::analytic::glass_beads::GlassBeads;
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

/// Issue 14's table of h_stop (Pouliquen 1999's law with Forterre & Pouliquen 2003's fit),
/// each value to half a unit of its last printed digit.
#[test]
fn h_stop_reproduces_the_printed_table() {
    let beads = GlassBeads::default();
    let table = [
        (22.0, "17.8"),
        (23.0, "8.48"),
        (24.0, "5.16"),
        (25.0, "3.46"),
        (26.0, "2.43"),
        (27.0, "1.73"),
        (28.0, "1.23"),
        (30.0, "0.56"),
    ];
    for (degrees, printed) in table {
        let want: f64 = printed.parse().unwrap();
        let decimals = printed.split('.').nth(1).map_or(0, str::len);
        let half_unit = 0.5 * 10f64.powi(-(decimals as i32));
        let got = beads.h_stop(f64::to_radians(degrees)).unwrap();
        assert!((got - want).abs() <= half_unit, "h_stop({degrees}°) = {got}, printed {printed}");
    }
    assert!(matches!(beads.h_stop(f64::to_radians(20.9)), Err(Error::OutOfRange { name: "theta", .. })));
    assert!(matches!(beads.h_stop(f64::to_radians(32.76)), Err(Error::OutOfRange { name: "theta", .. })));
}
