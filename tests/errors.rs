//! Every invalid input gives a typed error that names it; nothing panics.

mod common;

use common::{valid_inputs, valid_values};
use granshear::eval::{evaluate, Input, Inputs, Quantity};
use granshear::{Error, Params};

fn with(inputs: Inputs, input: Input, value: Option<f64>) -> Inputs {
    let mut i = inputs;
    *i.slot_mut(input) = value;
    i
}

/// Whether the quantity has a value at valid inputs (μ(I) on a flowing heap has none).
fn available(quantity: Quantity) -> bool {
    !matches!(
        evaluate(quantity, &Params::default(), &valid_inputs(quantity)),
        Err(Error::Unavailable { .. } | Error::NoStationaryState { .. })
    )
}

#[test]
fn valid_inputs_give_finite_values() {
    for &q in Quantity::ALL.iter().filter(|&&q| available(q)) {
        let e =
            evaluate(q, &Params::default(), &valid_inputs(q)).unwrap_or_else(|e| panic!("{}: {e}", q.name()));
        let v = e.value.unwrap_or_else(|| panic!("{}: no value", q.name()));
        assert!(v.is_finite(), "{}: {v}", q.name());
    }
}

#[test]
fn each_non_finite_input_is_named() {
    for &q in Quantity::ALL.iter().filter(|&&q| available(q)) {
        for &input in q.inputs() {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let inputs = with(valid_inputs(q), input, Some(bad));
                match evaluate(q, &Params::default(), &inputs) {
                    Err(Error::OutOfRange { name, .. }) => {
                        assert_eq!(name, input.name(), "{} with {bad}", q.name())
                    }
                    other => panic!("{} with {} = {bad}: {other:?}", q.name(), input.name()),
                }
            }
        }
    }
}

#[test]
fn each_missing_input_is_named() {
    for &q in Quantity::ALL.iter().filter(|&&q| available(q)) {
        for &input in q.inputs() {
            let inputs = with(valid_inputs(q), input, None);
            match evaluate(q, &Params::default(), &inputs) {
                Err(Error::MissingInput { name, .. }) => assert_eq!(name, input.name()),
                other => panic!("{} without {}: {other:?}", q.name(), input.name()),
            }
        }
    }
}

#[test]
fn each_invalid_parameter_is_named() {
    type Setter = fn(&mut Params, f64);
    let setters: [(&str, Setter, f64); 6] = [
        ("phi_m", |p, v| p.phi_m = v, 0.7),
        ("phi_max", |p, v| p.phi_max = v, 1.0),
        ("f0", |p, v| p.f0 = v, 0.0),
        ("mu_t0", |p, v| p.mu_t0 = v, -1.0),
        ("mu", |p, v| p.mu = v, -0.1),
        ("dilatancy", |p, v| p.dilatancy = v, 0.0),
    ];
    for &q in Quantity::ALL.iter().filter(|&&q| available(q)) {
        for (name, set, out_of_range) in setters {
            for bad in [f64::NAN, f64::INFINITY, out_of_range] {
                let mut p = Params::default();
                set(&mut p, bad);
                match evaluate(q, &p, &valid_inputs(q)) {
                    Err(Error::OutOfRange { name: got, .. }) => {
                        assert_eq!(got, name, "{} with {name} = {bad}", q.name())
                    }
                    other => panic!("{} with {name} = {bad}: {other:?}", q.name()),
                }
            }
        }
    }
}

fn error_of(q: Quantity, inputs: Inputs) -> Error {
    evaluate(q, &Params::default(), &inputs).unwrap_err()
}

#[test]
fn angles_outside_the_flowing_range_name_theta_and_the_range_in_degrees() {
    for theta in [0.0, 0.3, 0.5202, 0.7, 2.0, -0.4] {
        let e = error_of(Quantity::HeapThickness, Inputs { theta: Some(theta), ..Default::default() });
        let text = e.to_string();
        assert!(matches!(e, Error::OutOfRange { name: "theta", .. }), "{text}");
        assert!(text.contains("19.798876°") && text.contains("29.802613°"), "{text}");
    }
}

#[test]
fn domain_errors_name_the_input() {
    let cases: [(Quantity, Input, f64, &str); 10] = [
        (Quantity::HeapPhi, Input::Z, -1.0, "z"),
        (Quantity::PlateFluxSmallH, Input::H, 0.0, "h"),
        (Quantity::PlateFluxSmallH, Input::Vs, -0.1, "vs"),
        (Quantity::PlanePressure, Input::Phi0, 0.5, "phi0"),
        (Quantity::PlanePressure, Input::S, -1.0, "s"),
        (Quantity::GravityPhiStar, Input::S, 0.0, "s"),
        (Quantity::GravityPhiTopUniform, Input::Phi0, 0.49, "phi0"),
        (Quantity::ChutePhiStar, Input::P, 0.0, "p"),
        (Quantity::ChuteLayerWidth, Input::PhiW, 0.645, "phi_w"),
        (Quantity::ChutePhi, Input::Z, 100.0, "z"),
    ];
    for (q, input, value, name) in cases {
        match error_of(q, with(valid_inputs(q), input, Some(value))) {
            Error::OutOfRange { name: got, .. } => assert_eq!(got, name, "{}", q.name()),
            other => panic!("{}: {other:?}", q.name()),
        }
    }
}

#[test]
fn phi_star_without_friction_names_mu() {
    let p = Params { mu: 0.0, ..Params::default() };
    let e = evaluate(Quantity::GravityPhiStar, &p, &valid_inputs(Quantity::GravityPhiStar)).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { name: "mu", .. }), "{e}");
}

#[test]
fn unknown_quantity_lists_the_known_ones() {
    let e = Quantity::from_name("heap-thicknes").unwrap_err();
    assert!(e.to_string().contains("heap-thickness"));
}

#[test]
fn every_input_a_quantity_does_not_read_is_refused_by_name() {
    for &q in Quantity::ALL {
        for input in Input::ALL.into_iter().filter(|i| !q.inputs().contains(i)) {
            let inputs = with(valid_inputs(q), input, valid_values(q).get(input));
            match evaluate(q, &Params::default(), &inputs) {
                Err(Error::UnusedInput { unused, .. }) => assert_eq!(unused, [input.name()], "{}", q.name()),
                other => panic!("{} with the unused {}: {other:?}", q.name(), input.name()),
            }
        }
    }
}

#[test]
fn unused_inputs_are_all_named_in_one_line() {
    let inputs = Inputs { theta: Some(0.45), p: Some(3.0), z: Some(9.0), ..Inputs::default() };
    let e = evaluate(Quantity::HeapThickness, &Params::default(), &inputs).unwrap_err();
    assert_eq!(e.to_string(), "heap-thickness does not use the inputs z, p (it reads: theta)");
}

#[test]
fn profiles_refuse_inputs_their_flow_does_not_read() {
    use granshear::eval::Options;
    use granshear::report::profile::{flow_profile, Flow};
    let inputs = Inputs { theta: Some(0.45), z: Some(1.0), ..Inputs::default() };
    let e = flow_profile(
        Flow::from_name("heap").unwrap(),
        &Params::default(),
        &Options::default(),
        &inputs,
        5,
        3.0,
    )
    .unwrap_err();
    assert!(matches!(e, Error::UnusedInput { ref unused, .. } if unused == &["z"]), "{e}");
}

#[test]
fn no_stationary_state_says_why_once_in_one_short_line() {
    for theta in [25f64, 40.0] {
        let inputs = Inputs { theta: Some(theta.to_radians()), ..Inputs::default() };
        let e = evaluate(Quantity::MuIHeapSurfaceVelocity, &Params::default(), &inputs).unwrap_err();
        assert!(matches!(e, Error::NoStationaryState { .. }), "{e:?}");
        let text = e.to_string();
        assert!(text.starts_with("mu(I) has no stationary state on a heap: tan(theta) = "), "{text}");
        assert_eq!(text.matches("stationary").count(), 1, "{text}");
        assert_eq!(text.matches("heap").count(), 1, "{text}");
        assert!(text.len() <= 200, "{} chars: {text}", text.len());
    }
}
