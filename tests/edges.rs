//! The edges of issue 11: deep layers where u = φM − φ underflows, overflowing inputs,
//! and the error estimates there. References from `tools/reference/edges.py` (mpmath,
//! 40 digits, two routes each) in `tests/data/edges.json`.

mod common;

use granshear::eval::{evaluate_with, Inputs, Options, Quantity};
use granshear::model::PaperClosure;
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::Params;
use serde::Deserialize;

#[derive(Debug, Deserialize)]
struct Case {
    kind: String,
    params: Params,
    theta: f64,
    #[serde(default)]
    z: f64,
    #[serde(default)]
    h: f64,
    #[serde(default)]
    vs: f64,
    value: f64,
}

fn cases(kind: &str) -> Vec<Case> {
    let text = std::fs::read_to_string(common::data_dir().join("edges.json")).expect("tests/data/edges.json");
    let all: Vec<Case> = serde_json::from_str(&text).expect("edges.json parses");
    let picked: Vec<Case> = all.into_iter().filter(|c| c.kind == kind).collect();
    assert!(!picked.is_empty(), "no {kind} cases");
    picked
}

fn eval(q: &str, p: &Params, inputs: Inputs) -> granshear::error::Result<granshear::eval::Evaluation> {
    let quantity = Quantity::from_name(q).expect("known quantity");
    evaluate_with(quantity, p, &inputs, &Options::default())
}

#[test]
fn deep_heap_stress_keeps_growing_and_velocity_is_finite() {
    for case in cases("heap-tau-zz") {
        let closure = PaperClosure::new(case.params).unwrap();
        let flow = FreeSurface::new(&closure, case.theta).unwrap();
        let profile = flow.profile(&[0.0, 0.5 * case.z, case.z]).unwrap();
        let got = profile.tau_zz[2];
        let err = common::relative_error(got, case.value);
        assert!(err < 1e-11, "tau_zz at z = {}: {got} vs {} ({err:e})", case.z, case.value);
        assert!((profile.tau_xz[2] - case.theta.tan() * got).abs() <= 1e-15 * got);
        for v in &profile.velocity {
            assert!(v.is_finite() && *v >= 0.0, "velocity {v} at depth");
        }
        // V(0) is the surface velocity, however deep the profile goes.
        let surface = flow.surface_velocity().value;
        assert!((profile.velocity[0] - surface).abs() < 1e-12 * surface);
        assert!(profile.warnings.iter().any(|w| w.starts_with("underflow")));
        assert!(profile.velocity_error.is_finite());
    }
}

#[test]
fn deep_heap_log_gap_matches_the_closed_form() {
    for case in cases("heap-log-gap") {
        let closure = PaperClosure::new(case.params).unwrap();
        let found = FreeSurface::new(&closure, case.theta).unwrap().compactions(&[case.z]).unwrap();
        let err = common::relative_error(found.log_gaps[0], case.value);
        assert!(err < 1e-12, "ln u at z = {}: {} vs {} ({err:e})", case.z, found.log_gaps[0], case.value);
    }
}

#[test]
fn deep_heap_velocity_is_zero_with_an_underflow_warning() {
    let p = Params::default();
    for z in [2500.0, 1e5, 1e300] {
        let inputs = Inputs { theta: Some(25f64.to_radians()), z: Some(z), ..Inputs::default() };
        let e = eval("heap-velocity", &p, inputs).unwrap();
        assert_eq!(e.value, Some(0.0), "z = {z}");
        let estimate = e.error_estimate.unwrap();
        assert!(estimate > 0.0 && estimate < 1e-300, "estimate {estimate:e}");
        assert!(e.warnings.iter().any(|w| w.starts_with("underflow")), "{:?}", e.warnings);
    }
}

#[test]
fn deep_plate_flux_with_slip_matches_mpmath() {
    for case in cases("plate-flux") {
        let inputs =
            Inputs { theta: Some(case.theta), h: Some(case.h), vs: Some(case.vs), ..Inputs::default() };
        let e = eval("plate-flux", &case.params, inputs).unwrap();
        let got = e.value.unwrap();
        let err = (got - case.value).abs();
        assert!(err < 1e-11 * case.value, "h = {}: {got} vs {} ({:e})", case.h, case.value, err / case.value);
        let estimate = e.error_estimate.unwrap();
        assert!(
            err <= estimate.max(4.0 * f64::EPSILON * case.value),
            "estimate {estimate:e} < error {err:e}"
        );
        assert!(estimate < 1e-6 * case.value, "absurd estimate {estimate:e}");
    }
}

#[test]
fn theta_max_is_finite_where_mu_plus_inverse_dilatancy_overflows() {
    // μ + μT/μN = 0.36 + 1/5e-324 overflows; θmax = atan of it is π/2 − 5e-324, whose
    // nearest double is the one nearest π/2.
    let p = Params { dilatancy: f64::from_bits(1), ..Params::default() };
    let e = eval("theta-max", &p, Inputs::default()).unwrap();
    assert_eq!(e.value, Some(std::f64::consts::FRAC_PI_2));
    // With μ = 1e308 as well, θmin = atan μ rounds to that same double (mpmath: θmax − θmin
    // = 1e-308 − 1e-308·… ≪ an ulp of π/2): no stationary range, refused naming μ (issue 22).
    for case in cases("theta-max") {
        let err = eval("theta-max", &case.params, Inputs::default()).unwrap_err().to_string();
        assert!(case.value == std::f64::consts::FRAC_PI_2 && err.contains("no stationary range"), "{err}");
        assert!(err.starts_with("mu:"), "{err}");
    }
}

#[test]
fn overflowing_results_are_typed_errors_naming_the_cause() {
    use granshear::Error;
    let theta = Some(25f64.to_radians());
    let big_f0 = Params { f0: 1e308, ..Params::default() };
    let e = eval("heap-flux", &big_f0, Inputs { theta, ..Inputs::default() }).unwrap_err();
    assert!(matches!(&e, Error::Overflow { name: cause, .. } if cause.starts_with("f0")), "{e}");
    let inputs = Inputs { theta, h: Some(1e308), vs: Some(0.0), ..Inputs::default() };
    let e = eval("plate-flux-small-h", &Params::default(), inputs).unwrap_err();
    assert!(matches!(&e, Error::Overflow { name: cause, .. } if cause.starts_with('h')), "{e}");
    let long = Params { f0: 1e308, dilatancy: 1e-308, ..Params::default() };
    let e = eval("chute-layer-length", &long, Inputs::default()).unwrap_err();
    assert!(matches!(&e, Error::Overflow { name: cause, .. } if cause.contains("f0")), "{e}");
}

#[test]
fn an_impossible_friction_blames_mu_not_theta() {
    use granshear::Error;
    let steep = Params { mu: 1e308, ..Params::default() };
    let theta = Some(25f64.to_radians());
    for options in
        [Options::default(), Options { method: granshear::eval::Method::Numeric, ..Options::default() }]
    {
        let q = Quantity::from_name("heap-flux").unwrap();
        let e = evaluate_with(q, &steep, &Inputs { theta, ..Inputs::default() }, &options).unwrap_err();
        assert!(matches!(e, Error::OutOfRange { name: "mu", .. }), "{e}");
    }
}

#[test]
fn deep_depths_are_reached_or_refused_never_nan() {
    let closure = PaperClosure::new(Params::default()).unwrap();
    let flow = FreeSurface::new(&closure, 25f64.to_radians()).unwrap();
    let found = flow.compactions(&[1e300]).unwrap();
    assert!(found.log_gaps[0].is_finite() && found.log_gaps[0] < -1e299);
    let profile = flow.profile(&[0.0, 1e300]).unwrap();
    assert!(profile.tau_zz[1].is_finite() && profile.tau_zz[1] > 1e299);
    // |d ln u/dz| < 1 here, so even the largest double depth keeps ln u finite.
    let end = flow.compactions(&[f64::MAX]).unwrap();
    assert!(end.log_gaps[0].is_finite() && end.points[0].gap == 0.0);
}

#[test]
fn deep_gravity_layer_keeps_its_weight_and_solves() {
    use granshear::numeric::flows::gravity::GravityShear;
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    // At rest deep down, τzz = F(φ) with dτzz/dz = φ → φM: over the static logistic
    // u/φ = (u*/φ*) e^{−(z − z_loc)/L0}, F0 ln(Δ/u) gains exactly φM Δz once u ≪ φM.
    let profile = GravityShear::new(&closure, 5000.0, 0.6, 2.0).unwrap().profile(5).unwrap();
    for i in 2..5 {
        let gain = profile.tau_zz[i] - profile.tau_zz[i - 1];
        let want = p.phi_max * (profile.z[i] - profile.z[i - 1]);
        assert!((gain - want).abs() < 1e-11 * want, "tau_zz gain {gain} vs {want}");
    }
    // Thick layers: the drop of a localized layer does not depend on h, within the estimate.
    let thin = GravityShear::new(&closure, 100.0, 0.6, 2.0).unwrap().solve().unwrap();
    for h in [1e6, 1e8] {
        let thick = GravityShear::new(&closure, h, 0.6, 2.0).unwrap().solve().unwrap();
        let diff = (thick.velocity_drop - thin.velocity_drop).abs();
        assert!(diff <= thick.velocity_drop_error + thin.velocity_drop_error, "h = {h}: {diff:e}");
    }
}

#[derive(Debug, Deserialize)]
struct LayerCase {
    kind: String,
    params: Params,
    h: f64,
    phi0: f64,
    s: f64,
    phi_top: f64,
    value: f64,
}

#[test]
fn closed_form_localized_layers_near_phi_max_and_with_underflowing_u_star() {
    let text = std::fs::read_to_string(common::data_dir().join("edges.json")).unwrap();
    let all: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    let layers: Vec<LayerCase> = all
        .into_iter()
        .filter(|c| c["kind"] == "gravity-localized")
        .map(|c| serde_json::from_value(c).unwrap())
        .collect();
    assert!(layers.len() >= 4);
    for case in layers {
        assert_eq!(case.kind, "gravity-localized");
        let inputs = Inputs { h: Some(case.h), phi0: Some(case.phi0), s: Some(case.s), ..Inputs::default() };
        let z = eval("gravity-localization-depth", &case.params, inputs).unwrap().value.unwrap();
        let err = common::relative_error(z, case.value);
        // z_loc = L ln(a(0)/a*): one ulp of S moves it by L S ε/(μF0), 6.5e-12 relative for
        // the thin layer; 2e-12 covers every case with margin.
        assert!(err < 2e-12, "h = {}, s = {}: z_loc {z} vs {} ({err:e})", case.h, case.s, case.value);
        let top = eval("gravity-phi-top", &case.params, inputs).unwrap().value.unwrap();
        assert!((top - case.phi_top).abs() <= 4.0 * f64::EPSILON, "phi(0) {top} vs {}", case.phi_top);
        // The root search carries estimates that cover the error and are not absurd.
        for (q, want) in [("gravity-localization-depth", case.value), ("gravity-phi-top", case.phi_top)] {
            let e = eval(q, &case.params, inputs).unwrap();
            assert!(e.method.contains("Brent"), "{q}: {}", e.method);
            let (got, estimate) =
                (e.value.unwrap(), e.error_estimate.expect("a Brent root carries an estimate"));
            let input_rounding = if q == "gravity-localization-depth" { 6.5e-12 * want } else { 0.0 };
            assert!(
                (got - want).abs() <= estimate + input_rounding,
                "{q}: error {:e} > {estimate:e}",
                got - want
            );
            assert!(estimate < 1e-10 * want.abs(), "{q} h = {}: absurd estimate {estimate:e}", case.h);
        }
    }
}

#[test]
fn every_numeric_result_carries_an_estimate_and_names_its_method() {
    let numeric = Options { method: granshear::eval::Method::Numeric, ..Options::default() };
    let p = Params::default();
    for (q, exact) in [("theta-min", p.mu.atan()), ("theta-max", (p.mu + 1.0 / p.dilatancy).atan())] {
        let e = evaluate_with(Quantity::from_name(q).unwrap(), &p, &Inputs::default(), &numeric).unwrap();
        let (got, estimate) = (e.value.unwrap(), e.error_estimate.expect("an estimate"));
        assert!(e.method.starts_with("closed form in the closure"), "{q}: {}", e.method);
        assert!((got - exact).abs() <= estimate && estimate < 1e-15, "{q}: {got} {exact} {estimate:e}");
    }
    // Without friction at φM, φ* = φM exactly: no Brent root, and the method says so.
    let frictionless = Params { mu: 0.0, ..p };
    let linear = Options { mu_loose: Some(0.3), ..numeric };
    let inputs = Inputs { s: Some(2.0), ..Inputs::default() };
    let e = evaluate_with(Quantity::from_name("gravity-phi-star").unwrap(), &frictionless, &inputs, &linear)
        .unwrap();
    assert_eq!((e.value, e.error_estimate), (Some(p.phi_max), Some(0.0)));
    assert!(!e.method.contains("Brent"), "{}", e.method);
}

#[test]
fn general_gravity_path_refuses_an_underflowing_u_star_naming_s() {
    use granshear::Error;
    let q = Quantity::from_name("gravity-localization-depth").unwrap();
    let inputs = Inputs { h: Some(1000.0), phi0: Some(0.64999999), s: Some(300.0), ..Inputs::default() };
    let numeric = Options { method: granshear::eval::Method::Numeric, ..Options::default() };
    let e = evaluate_with(q, &Params::default(), &inputs, &numeric).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "s", .. }), "{e}");
}

#[derive(Debug, Deserialize)]
struct ChuteCase {
    kind: String,
    params: Params,
    p: f64,
    phi_w: f64,
    value: f64,
}

#[test]
fn numeric_chute_estimates_cover_the_error_and_are_not_absurd_at_high_pressure() {
    let text = std::fs::read_to_string(common::data_dir().join("edges.json")).unwrap();
    let all: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    let numeric = Options { method: granshear::eval::Method::Numeric, ..Options::default() };
    let mut seen = 0;
    for raw in all.into_iter().filter(|c| c["kind"].as_str().is_some_and(|k| k.starts_with("chute-"))) {
        let case: ChuteCase = serde_json::from_value(raw).unwrap();
        let q = Quantity::from_name(&case.kind).unwrap();
        let inputs = Inputs { p: Some(case.p), phi_w: Some(case.phi_w), ..Inputs::default() };
        let e = evaluate_with(q, &case.params, &inputs, &numeric).unwrap();
        let (got, estimate) = (e.value.unwrap(), e.error_estimate.expect("an estimate"));
        let err = (got - case.value).abs();
        assert!(
            err < 1e-12 * case.value,
            "{} P = {}: {got} vs {} ({:e})",
            case.kind,
            case.p,
            case.value,
            err / case.value
        );
        assert!(
            err <= estimate.max(2.0 * f64::EPSILON * case.value),
            "{}: estimate {estimate:e} < {err:e}",
            case.kind
        );
        assert!(estimate < 1e-10 * case.value, "{} P = {}: absurd estimate {estimate:e}", case.kind, case.p);
        seen += 1;
    }
    assert_eq!(seen, 8);
    // Beyond u* = e^-680 the general path refuses P, naming the range.
    let inputs = Inputs { p: Some(800.0), phi_w: Some(0.6), ..Inputs::default() };
    let q = Quantity::from_name("chute-velocity-jump").unwrap();
    let e = evaluate_with(q, &Params::default(), &inputs, &numeric).unwrap_err();
    assert!(matches!(e, granshear::Error::OutOfRange { name: "p", .. }), "{e}");
}

#[test]
fn a_loose_top_under_linear_friction_is_bounded_where_h_prime_vanishes() {
    use granshear::Error;
    let text = std::fs::read_to_string(common::data_dir().join("edges.json")).unwrap();
    let all: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    let case = all.iter().find(|c| c["kind"] == "loosest-moving-top").expect("a loosest-moving-top case");
    let (s, mu_loose, phi_c) =
        (case["s"].as_f64().unwrap(), case["mu_loose"].as_f64().unwrap(), case["value"].as_f64().unwrap());
    let inputs = Inputs { h: Some(10.0), phi0: Some(0.6), s: Some(s), ..Inputs::default() };
    let linear = Options { mu_loose: Some(mu_loose), ..Options::default() };
    for q in ["gravity-phi-top", "gravity-phi-bottom", "gravity-localization-depth", "gravity-velocity-drop"]
    {
        let quantity = Quantity::from_name(q).unwrap();
        let e = evaluate_with(quantity, &Params::default(), &inputs, &linear).unwrap_err();
        let text = e.to_string();
        assert!(matches!(e, Error::NoSolution(_)), "{q}: {e:?}");
        assert!(text.len() <= 200 && text.contains("mu_loose") && !text.contains("NaN"), "{q}: {text}");
        assert_eq!(text.matches("no solution").count(), 1, "{text}");
        // The bound it names is φ_c with H'(φ_c) = 0, to Brent's tolerance.
        let named: f64 =
            text.split("phi = ").nth(1).and_then(|t| t.split(',').next()).unwrap().parse().unwrap();
        assert!((named - phi_c).abs() < 1e-12, "{q}: {named} vs {phi_c}");
    }
    // A layer whose conserving top lies between φ_c and φm: a value, warned as below φm.
    let closer = Options { mu_loose: Some(0.33), ..Options::default() };
    let e =
        evaluate_with(Quantity::from_name("gravity-phi-top").unwrap(), &Params::default(), &inputs, &closer)
            .unwrap();
    let top = e.value.unwrap();
    assert!(top > 0.45 && top < Params::default().phi_m, "{top}");
    assert!(e.warnings.iter().any(|w| w.contains("below phi_m")), "{:?}", e.warnings);
    let profile = granshear::report::profile::flow_profile(
        granshear::report::profile::Flow::from_name("gravity").unwrap(),
        &Params::default(),
        &linear,
        &inputs,
        3,
        0.0,
    );
    assert!(matches!(profile, Err(Error::NoSolution(_))), "{profile:?}");
}

#[test]
fn profile_extents_beyond_the_largest_double_are_refused_naming_the_flag() {
    use granshear::report::profile::{flow_profile, Flow};
    use granshear::Error;
    let p = Params::default();
    let heap = Inputs { theta: Some(25f64.to_radians()), ..Inputs::default() };
    // L(25°) = F0/(φM K) with K = 1 − (μN/μT)(tanθ − μ) > 0 for these parameters.
    let k = 1.0 - p.dilatancy * (25f64.to_radians().tan() - p.mu);
    let largest = f64::MAX / (p.f0 / (p.phi_max * k));
    let e =
        flow_profile(Flow::from_name("heap").unwrap(), &p, &Options::default(), &heap, 3, 1e308).unwrap_err();
    match &e {
        Error::OutOfRange { name: "depth", range, .. } => {
            assert!((range.high - largest).abs() <= 1e-12 * largest, "{} vs {largest:e}", range.high)
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().len() <= 200 && !e.to_string().contains("NaN"), "{e}");
    // Just inside, the deep rows are finite (V = 0 with an underflow warning).
    let deep =
        flow_profile(Flow::from_name("heap").unwrap(), &p, &Options::default(), &heap, 3, 0.5 * largest)
            .unwrap();
    assert!(deep.velocity.iter().chain(&deep.tau_zz).all(|v| v.is_finite()), "{deep:?}");
    assert!(deep.warnings.iter().any(|w| w.contains("underflow") && w.len() < 200), "{:?}", deep.warnings);
    // Plane shear: V(0) = h dV/dz, with dV/dz = ((P − F(φ0))/μN(φ0))^{1/2} (P from S = μP + (P − F)/r).
    let plane = Inputs { h: Some(1e308), phi0: Some(0.6), s: Some(100.0), ..Inputs::default() };
    let e =
        flow_profile(Flow::from_name("plane").unwrap(), &p, &Options::default(), &plane, 3, 0.0).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "h", .. }), "{e}");
    let inside = Inputs { h: Some(1e300), ..plane };
    let profile =
        flow_profile(Flow::from_name("plane").unwrap(), &p, &Options::default(), &inside, 3, 0.0).unwrap();
    assert!(profile.velocity.iter().all(|v| v.is_finite()), "{:?}", profile.velocity);
    // Gravity: the general path (which profiles use) refuses h beyond 1e10 L0, by name.
    let thick = Inputs { h: Some(1e300), phi0: Some(0.6), s: Some(2.0), ..Inputs::default() };
    let e = flow_profile(Flow::from_name("gravity").unwrap(), &p, &Options::default(), &thick, 3, 0.0)
        .unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "h", .. }), "{e}");
}

#[test]
fn linear_friction_heap_flux_near_theta_min_is_covered_by_its_estimate() {
    let text = std::fs::read_to_string(common::data_dir().join("edges.json")).unwrap();
    let all: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    let case = all.iter().find(|c| c["kind"] == "heap-flux-linear-friction").expect("the case");
    let params: Params = serde_json::from_value(case["params"].clone()).unwrap();
    let (theta, want) = (case["theta"].as_f64().unwrap(), case["value"].as_f64().unwrap());
    let options = Options { mu_loose: case["mu_loose"].as_f64(), ..Options::default() };
    let inputs = Inputs { theta: Some(theta), ..Inputs::default() };
    let e = evaluate_with(Quantity::from_name("heap-flux").unwrap(), &params, &inputs, &options).unwrap();
    let (got, estimate) = (e.value.unwrap(), e.error_estimate.unwrap());
    // The quadrature alone claimed 1.7e-17 here, against an error of 5.5e-16 (μ(φ) rounded).
    assert!((got - want).abs() <= estimate, "error {:e} > estimate {estimate:e}", got - want);
    assert!(estimate < 1e-11 * want, "absurd estimate {estimate:e} for {want}");
}

#[test]
fn chute_jump_estimates_cover_walls_near_phi_m_and_phi_star() {
    let text = std::fs::read_to_string(common::data_dir().join("edges.json")).unwrap();
    let all: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    let mut seen = 0;
    for case in all.iter().filter(|c| c["kind"] == "edge-chute-jump") {
        let params: Params = serde_json::from_value(case["params"].clone()).unwrap();
        let options = Options {
            method: granshear::eval::Method::Numeric,
            mu_loose: case["mu_loose"].as_f64(),
            ..Options::default()
        };
        let inputs = Inputs { p: case["p"].as_f64(), phi_w: case["phi_w"].as_f64(), ..Inputs::default() };
        let want = case["value"].as_f64().unwrap();
        let e =
            evaluate_with(Quantity::from_name("chute-velocity-jump").unwrap(), &params, &inputs, &options)
                .unwrap();
        let (got, estimate) = (e.value.unwrap(), e.error_estimate.unwrap());
        assert!((got - want).abs() <= estimate, "{case}: error {:e} > estimate {estimate:e}", got - want);
        assert!(estimate < 1e-6 * want, "{case}: absurd estimate {estimate:e} for {want:e}");
        seen += 1;
    }
    assert_eq!(seen, 3);
}

#[test]
fn thick_gravity_layers_closed_form_at_any_h_general_path_refused_beyond_1e10_l0() {
    use granshear::Error;
    let text = std::fs::read_to_string(common::data_dir().join("edges.json")).unwrap();
    let all: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    let numeric = Options { method: granshear::eval::Method::Numeric, ..Options::default() };
    let mut seen = 0;
    for case in all.iter().filter(|c| c["kind"] == "gravity-localized-thick") {
        let h = case["h"].as_f64().unwrap();
        let inputs =
            Inputs { h: Some(h), phi0: case["phi0"].as_f64(), s: case["s"].as_f64(), ..Inputs::default() };
        let (z_want, top_want) = (case["value"].as_f64().unwrap(), case["phi_top"].as_f64().unwrap());
        let p = Params::default();
        let z = eval("gravity-localization-depth", &p, inputs).unwrap();
        let top = eval("gravity-phi-top", &p, inputs).unwrap();
        assert!(
            common::relative_error(z.value.unwrap(), z_want) < 2e-12,
            "h = {h}: {:?} vs {z_want}",
            z.value
        );
        assert!((top.value.unwrap() - top_want).abs() <= 4.0 * f64::EPSILON, "h = {h}: {:?}", top.value);
        let general = evaluate_with(Quantity::from_name("gravity-phi-top").unwrap(), &p, &inputs, &numeric);
        // L0 = F0/φM = 1/0.65 at the defaults.
        if h < 1e10 / 0.65 {
            let e = general.unwrap();
            let err = (e.value.unwrap() - top_want).abs();
            assert!(err <= e.error_estimate.unwrap(), "h = {h}: error {err:e} > {:?}", e.error_estimate);
        } else {
            let e = general.unwrap_err();
            assert!(matches!(e, Error::OutOfRange { name: "h", .. }), "{e}");
            assert!(e.to_string().len() <= 200, "{e}");
        }
        seen += 1;
    }
    assert_eq!(seen, 3);
}

/// V_heap(z) and Q_plate(h) of the linear-friction closure at depth, from
/// tools/reference/linear_friction_depth.py (two mpmath routes, 40 digits): the general
/// path's u(z) is an ODE there, whose summed local error estimate once fell 1.5 times short
/// of the error of ln u. Every estimate must cover the error and stay far below the value.
#[test]
fn linear_friction_velocity_and_plate_flux_at_depth_are_covered_by_their_estimates() {
    let text = std::fs::read_to_string(common::data_dir().join("linear-friction-depth.json")).unwrap();
    let cases: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    assert_eq!(cases.len(), 48);
    let mut worst: f64 = 0.0;
    for case in &cases {
        let params: Params = serde_json::from_value(case["params"].clone()).unwrap();
        let options = Options { mu_loose: case["mu_loose"].as_f64(), ..Options::default() };
        let inputs: Inputs = serde_json::from_value(case["inputs"].clone()).unwrap();
        let quantity = Quantity::from_name(case["quantity"].as_str().unwrap()).unwrap();
        let e = evaluate_with(quantity, &params, &inputs, &options).unwrap();
        let (got, estimate, want) =
            (e.value.unwrap(), e.error_estimate.unwrap(), case["value"].as_f64().unwrap());
        assert!((got - want).abs() <= estimate, "{case}: error {:e} > estimate {estimate:e}", got - want);
        assert!(estimate < 1e-10 * want, "{case}: absurd estimate {estimate:e} for {want:e}");
        worst = worst.max((got - want).abs() / estimate);
    }
    assert!(worst > 0.0, "the errors cannot all be zero");
}
