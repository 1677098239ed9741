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
    assert!(matches!(heap::surface_velocity(&p, 25f64.to_radians()), Err(Error::NoStationaryState { .. })));
    assert!(matches!(heap::surface_velocity(&p, 40f64.to_radians()), Err(Error::NoStationaryState { .. })));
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

mod reference {
    //! The mpmath references of `tools/reference/mu_i.py` (`tests/data/mu_i_*.json`).
    use serde::Deserialize;
    use std::collections::HashMap;

    #[derive(Debug, Deserialize)]
    pub struct Case<P> {
        pub set: String,
        pub params: P,
        pub inputs: HashMap<String, f64>,
        pub value: f64,
        #[serde(default)]
        pub gap: Option<f64>,
        pub cond: f64,
        #[serde(default)]
        pub note: String,
    }

    #[derive(Debug, Deserialize)]
    pub struct File<P> {
        pub quantity: String,
        pub cases: Vec<Case<P>>,
    }

    pub fn load<P: for<'de> Deserialize<'de>>(quantity: &str) -> File<P> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data")
            .join(format!("mu_i_{quantity}.json"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let file: File<P> = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(file.quantity, quantity);
        assert!(!file.cases.is_empty(), "{quantity}: no cases");
        file
    }

    /// 1e-13 relative, or 8κε where rounding the inputs alone moves the exact value more.
    pub fn check(
        quantity: &str,
        case: &Case<impl std::fmt::Debug>,
        got: f64,
        want: f64,
    ) -> Result<f64, String> {
        let err = if want == 0.0 { got.abs() } else { ((got - want) / want).abs() };
        let bound = 1e-13f64.max(8.0 * case.cond * f64::EPSILON);
        if err <= bound {
            Ok(err)
        } else {
            Err(format!(
                "{quantity} set {} {:?} {}: got {got:e}, want {want:e}, rel err {err:e} > {bound:e}",
                case.set, case.inputs, case.note
            ))
        }
    }

    /// Runs `eval` on every case of `quantity`, prints the worst error, and fails on any miss.
    pub fn run<P: for<'de> Deserialize<'de> + std::fmt::Debug>(
        quantity: &str,
        eval: impl Fn(&P, &HashMap<String, f64>) -> f64,
    ) -> Vec<Case<P>> {
        let file = load::<P>(quantity);
        let mut failures = Vec::new();
        let mut worst = 0.0f64;
        for case in &file.cases {
            match check(quantity, case, eval(&case.params, &case.inputs), case.value) {
                Ok(err) => worst = worst.max(err),
                Err(message) => failures.push(message),
            }
        }
        println!("{quantity:<28} {:>4} cases, max rel err {worst:.2e}", file.cases.len());
        assert!(failures.is_empty(), "{}", failures.join("\n"));
        file.cases
    }
}

#[test]
fn incline_closed_forms_match_the_quadrature_reference() {
    use granshear::analytic::mu_i::incline::Incline;
    let flow = |p: &MuIParams, i: &std::collections::HashMap<String, f64>| {
        Incline::new(p, i["theta"], i["h"]).unwrap()
    };
    reference::run("incline_velocity", |p, i| flow(p, i).velocity(i["z"]).unwrap());
    reference::run("incline_surface_velocity", |p, i| flow(p, i).surface_velocity());
    reference::run("incline_flux", |p, i| flow(p, i).flux());
}

#[test]
fn plane_shear_rate_matches_the_findroot_reference() {
    reference::run("plane_shear_rate", |p: &MuIParams, i| {
        PlaneShear::new(p, i["s"], i["p"]).unwrap().shear_rate()
    });
}

#[test]
fn chute_velocities_match_the_quadrature_reference() {
    let chute = |p: &MuIParams, i: &std::collections::HashMap<String, f64>| {
        Chute::new(p, i["p"], i["half_width"]).unwrap()
    };
    reference::run("chute_velocity", |p, i| chute(p, i).velocity(i["x"]).unwrap());
    reference::run("chute_plug_velocity", |p, i| chute(p, i).plug_velocity());
    reference::run("chute_flux", |p, i| chute(p, i).flux());
}

#[test]
fn friction_law_matches_the_findroot_reference() {
    use granshear::model::PaperClosure;
    use granshear::numeric::flows::friction_law;
    use granshear::Params;
    let state = |p: &Params, i: &std::collections::HashMap<String, f64>| {
        friction_law::plane_effective_friction(&PaperClosure::new(*p).unwrap(), i["i"], i["p"]).unwrap()
    };
    let cases = reference::run("friction_law", |p, i| state(p, i).friction);
    // The compaction at that state: its gap u = φM − φ, to 1e-13 relative (the root is
    // conditioned as the friction is, or better).
    for case in &cases {
        let got = state(&case.params, &case.inputs).compaction.gap;
        let want = case.gap.unwrap();
        assert!(
            ((got - want) / want).abs() <= 1e-13f64.max(8.0 * case.cond * f64::EPSILON),
            "gap {got} vs {want}: {:?}",
            case.inputs
        );
        // The explicit inverse returns the inertial number.
        let i = case.inputs["i"];
        if i > 0.0 {
            let back =
                friction_law::paper_inertial_number(&case.params, case.value, case.inputs["p"]).unwrap();
            // I(μ_eff) reads μ_eff − μ (rounded to ε μ_eff) through a square root and
            // exp((P/F0)(μN/μT)(μ_eff − μ)): its conditioning in μ_eff.
            let (p, pressure) = (&case.params, case.inputs["p"]);
            let kappa = case.value / (2.0 * (case.value - p.mu)) + pressure / p.f0 * p.dilatancy * case.value;
            let bound = 8.0 * (kappa + case.cond) * f64::EPSILON;
            assert!(((back - i) / i).abs() <= bound.max(1e-14), "I {i} -> {back} (bound {bound:e})");
        }
    }
    reference::run("friction_law_small_i", |p: &Params, i| {
        friction_law::low_inertia_law(&PaperClosure::new(*p).unwrap(), i["p"]).unwrap().coefficient
    });
    reference::run("friction_law_max_i", |p: &Params, i| {
        friction_law::max_inertial_number(&PaperClosure::new(*p).unwrap(), i["p"]).unwrap()
    });
}

/// Issue 14's angles: the paper's parameters give θmin = 19.80°, θmax = 29.80° (printed to
/// 0.01°); calibrated to the glass beads, μ = μs and μ + μT/μN = μ2 give 20.9° and 32.76°.
#[test]
fn calibration_maps_the_two_angles() {
    use granshear::numeric::flows::friction_law::calibrated_params;
    use granshear::Params;
    let angles = |p: &Params| (p.mu.atan().to_degrees(), (p.mu + 1.0 / p.dilatancy).atan().to_degrees());
    let (low, high) = angles(&Params::default());
    assert!((low - 19.80).abs() <= 0.005 && (high - 29.80).abs() <= 0.005, "{low} {high}");
    let glass = calibrated_params(&Params::default(), &MuIParams::default()).unwrap();
    let (low, high) = angles(&glass);
    assert!((low - 20.9).abs() < 1e-12 && (high - 32.76).abs() < 1e-12, "{low} {high}");
    assert_eq!((glass.phi_m, glass.phi_max, glass.f0, glass.mu_t0), (0.5, 0.65, 1.0, 1.0));
}
