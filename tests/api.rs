//! The request layer (`granshear::api`) against the library called directly: every
//! quantity and every profile through the layer gives the library's values, in the
//! clients' units, with the meta the CLI prints; the name resolver knows every input,
//! parameter and option in both spellings; the streamed CSV and JSON hold the columns.

mod common;

use granshear::api::{self, Name, Settings, Value};
use granshear::eval::{evaluate_with, Input, Options, Quantity};
use granshear::model::inputs::{INPUTS, MU_I_PARAMETERS, PARAMETERS};
use granshear::report::profile::{flow_profile, Flow};
use granshear::{Error, Params};

/// The settings of `inputs` as a client gives them (θ in degrees).
fn settings_of(inputs: &granshear::eval::Inputs) -> Settings {
    let mut settings = Settings::new();
    for (input, value) in inputs.given() {
        let value = if input == Input::Theta { value.to_degrees() } else { value };
        settings.set(input.name(), Value::Number(value)).unwrap();
    }
    settings
}

#[test]
fn every_quantity_through_the_layer_is_the_library_value_in_client_units() {
    for &q in Quantity::ALL {
        let inputs = common::valid_inputs(q);
        let direct = evaluate_with(q, &Params::default(), &inputs, &Options::default());
        let settings = settings_of(&inputs);
        match (direct, api::eval(q.name(), &settings)) {
            (Ok(direct), Ok(outcome)) => {
                // θ goes to degrees and back: the library sees θ.to_degrees().to_radians().
                let round_trip = settings.library_inputs();
                let direct =
                    evaluate_with(q, &Params::default(), &round_trip, &Options::default()).unwrap_or(direct);
                let want = direct.value.map(|v| if q.is_angle() { v.to_degrees() } else { v });
                assert_eq!(outcome.value.map(f64::to_bits), want.map(f64::to_bits), "{}", q.name());
                assert_eq!(outcome.unit, q.unit().cli(), "{}", q.name());
                assert_eq!(outcome.method, direct.method, "{}", q.name());
                assert_eq!(outcome.warnings, direct.warnings, "{}", q.name());
            }
            (Err(_), Err(_)) => {}
            (direct, layer) => panic!("{}: library {direct:?}, layer {layer:?}", q.name()),
        }
    }
}

#[test]
fn every_profile_through_the_layer_is_the_library_profile() {
    let values = common::valid_values(Quantity::HeapPhi);
    for flow in Flow::all() {
        let mut inputs = granshear::eval::Inputs::default();
        for &input in flow.inputs() {
            *inputs.slot_mut(input) = values.get(input);
        }
        let settings = settings_of(&inputs).with("points", 21.0).unwrap();
        let depth = if flow.has_depth() { api::DEFAULT_HEAP_DEPTH } else { 0.0 };
        let library_inputs = settings.library_inputs();
        let direct = flow_profile(flow, &Params::default(), &Options::default(), &library_inputs, 21, depth);
        match (direct, api::profile(flow.name(), &settings)) {
            (Ok(direct), Ok(outcome)) => {
                assert_eq!(outcome.profile, direct, "{}", flow.name());
                assert_eq!(outcome.meta.points, 21);
                assert_eq!(outcome.meta.depth.is_some(), flow.has_depth());
                let mut csv = Vec::new();
                outcome.write_csv(&mut csv).unwrap();
                let csv = String::from_utf8(csv).unwrap();
                let mut lines = csv.lines();
                let header: Vec<&str> = lines.next().unwrap().split(',').collect();
                let columns = outcome.columns();
                assert_eq!(header, columns.iter().map(|c| c.0).collect::<Vec<_>>());
                for (k, line) in lines.enumerate() {
                    for (c, cell) in line.split(',').enumerate() {
                        assert_eq!(cell.parse::<f64>().unwrap().to_bits(), columns[c].1[k].to_bits());
                    }
                }
                let mut json = Vec::new();
                outcome.write_json(&mut json).unwrap();
                let json: serde_json::Value = serde_json::from_slice(&json).unwrap();
                for (name, values) in &columns {
                    let got: Vec<f64> = json["columns"][name]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|v| v.as_f64().unwrap())
                        .collect();
                    assert_eq!(&got, values, "{} {name}", flow.name());
                }
                assert_eq!(json["meta"], serde_json::to_value(&outcome.meta).unwrap());
            }
            (Err(_), Err(_)) => {}
            (direct, layer) => panic!("{}: library {:?}, layer {:?}", flow.name(), direct.err(), layer.err()),
        }
    }
}

#[test]
fn every_name_resolves_in_both_spellings() {
    let names = INPUTS.iter().map(|s| s.name).chain(PARAMETERS.iter().map(|s| s.name));
    for name in names.chain(MU_I_PARAMETERS.iter().map(|s| s.name)) {
        let by_code = Name::resolve(name).unwrap();
        assert_eq!(Name::resolve(&name.replace('_', "-")).unwrap(), by_code);
        assert_eq!(by_code.code_name(), name);
    }
    assert!(matches!(Name::resolve("heap_flux"), Err(Error::UnknownName { .. })));
}

#[test]
fn the_other_models_parameters_and_a_closure_are_refused_by_name() {
    let paper_on_mu_i =
        Settings::new().with("theta", 25.0).unwrap().with("h", 10.0).unwrap().with("mu", 0.4).unwrap();
    let err = api::eval("mui-plate-flux", &paper_on_mu_i).unwrap_err();
    assert!(matches!(err, Error::UnusedInput { ref unused, .. } if unused == &["mu"]), "{err}");
    let mu_i_on_paper = Settings::new().with("theta", 25.0).unwrap().with("mu_s", 0.4).unwrap();
    assert!(matches!(api::eval("heap-flux", &mu_i_on_paper), Err(Error::UnusedInput { .. })));
    let closure_on_data = Settings::new().with("theta", 25.0).unwrap().with("mu_loose", 0.3).unwrap();
    assert!(matches!(
        api::eval("data-h-stop", &closure_on_data),
        Err(Error::Conflict { first: "closure", .. })
    ));
    let twice = Settings::from_pairs([("theta", "25"), ("theta", "26")]);
    assert!(matches!(twice, Err(Error::InvalidInput { name: "theta", .. })));
    let not_a_number = Settings::from_pairs([("points", "many")]);
    assert!(matches!(not_a_number, Err(Error::InvalidInput { name: "points", .. })));
    let fractional = Settings::new().with("points", 10.5);
    assert!(matches!(fractional, Err(Error::OutOfRange { name: "points", .. })));
}

#[test]
fn the_eval_json_is_the_outcome_with_todays_field_names() {
    let outcome = api::eval("heap-flux", &Settings::new().with("theta", 25.0).unwrap()).unwrap();
    let json = serde_json::to_value(&outcome).unwrap();
    let keys: Vec<&str> = json.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        [
            "quantity",
            "value",
            "unit",
            "inputs",
            "params",
            "closure",
            "method",
            "error_estimate",
            "warnings",
            "schema_version"
        ]
    );
    assert_eq!(json["closure"], serde_json::json!({"kind": "paper"}));
    assert_eq!(json["inputs"], serde_json::json!({"theta": 25.0}));
}

#[test]
fn ranges_follow_the_parameters() {
    let loose = api::ranges("heap-flux", &Settings::new().with("mu", 0.2).unwrap()).unwrap();
    let theta = &loose.inputs[0];
    assert!((theta.low.unwrap() - 0.2f64.atan().to_degrees()).abs() < 1e-12);
    let want_high = (0.2 + 1.0 / Params::default().dilatancy).atan().to_degrees();
    assert!((theta.high.unwrap() - want_high).abs() < 1e-9, "{theta:?}");
    let chute = api::ranges("chute-layer-width", &Settings::new().with("p", 3.0).unwrap()).unwrap();
    let phi_w = chute.inputs.iter().find(|r| r.name == "phi_w").unwrap();
    let star = api::eval("chute-phi-star", &Settings::new().with("p", 3.0).unwrap()).unwrap().value.unwrap();
    assert_eq!(phi_w.high, Some(star));
    assert!(api::ranges("silo", &Settings::new()).is_err());
}

#[test]
fn the_nonlocal_fluidity_reads_its_local_law_and_amplitude() {
    let base = Settings::new().with("theta", 25.0).unwrap().with("h", 20.0).unwrap();
    let default = api::eval("ngf-plate-flux", &base).unwrap();
    let set = base.clone().with("mu_s", 0.35).unwrap().with("ngf_a", 0.3).unwrap();
    let changed = api::eval("ngf-plate-flux", &set).unwrap();
    assert_ne!(changed.value, default.value);
    let json = serde_json::to_value(&changed).unwrap();
    assert_eq!((json["params"]["mu_s"].as_f64(), json["params"]["ngf_a"].as_f64()), (Some(0.35), Some(0.3)));
    let dynamic = base.clone().with("ngf_form", "dynamic").unwrap();
    assert_eq!(
        serde_json::to_value(api::eval("ngf-plate-flux", &dynamic).unwrap()).unwrap()["params"]["ngf_form"],
        "dynamic"
    );
    let on_paper = base.with("mu", 0.4).unwrap();
    assert!(matches!(api::eval("ngf-plate-flux", &on_paper), Err(Error::UnusedInput { .. })));
}

#[test]
fn ranges_follow_each_flows_own_checks() {
    let plane = api::ranges("plane-pressure", &Settings::new()).unwrap();
    let phi0 = plane.inputs.iter().find(|r| r.name == "phi0").unwrap();
    assert!(phi0.low_open && phi0.high_open);
    let gravity = api::ranges("gravity-phi-top", &Settings::new()).unwrap();
    assert!(!gravity.inputs.iter().find(|r| r.name == "phi0").unwrap().low_open);
    let chute = api::ranges("mui-chute-layer-width", &Settings::new().with("p", 3.0).unwrap()).unwrap();
    let w = chute.inputs.iter().find(|r| r.name == "half_width").unwrap();
    let mu_i = granshear::model::mu_i::MuIParams::default();
    assert_eq!(w.high, Some(mu_i.mu_2 * 3.0 / mu_i.phi));
    // Just inside is accepted and at the bound refused, by the flow itself.
    let at = |width: f64| Settings::new().with("p", 3.0).unwrap().with("half_width", width).unwrap();
    assert!(api::eval("mui-chute-layer-width", &at(w.high.unwrap() * (1.0 - 1e-9))).is_ok());
    assert!(api::eval("mui-chute-layer-width", &at(w.high.unwrap())).is_err());
}
