//! The nonlocal granular fluidity (NGF) against independent references.
//!
//! - every `ngf-` closed form against `tools/reference/ngf.py` (mpmath at 40 digits, two
//!   routes: the erf/erfi closed form and a Green's-function quadrature), h/ξ from 10⁻³ to
//!   10⁶, θ from 10⁻⁶ rad above atan μs to near atan μ2, through `granshear::eval`, to
//!   1e-12 relative or 8κε (κ the generator's condition number) where that is larger;
//! - the general solver (finite volumes + Richardson) against the closed form, its error
//!   estimate bounding the true error;
//! - the Bagnold limit V(0)/V_B(0) = 1 − (3/2)ξ/h + O((ξ/h)²) against the crate's μ(I);
//! - the dynamic form: at rest at and below h_stop, flowing above, tending to the steady form,
//!   and its flowing state against `tools/reference/ngf_dynamic.py` (mpmath: spectral
//!   elements in √z with Newton, and Frobenius-started Taylor shooting) within its estimate;
//! - the typed errors of the model's edges.

use granshear::analytic::{mu_i::incline::Incline as Bagnold, ngf::incline::Incline};
use granshear::eval::{evaluate_with, Inputs, Options, Quantity};
use granshear::model::ngf::{NgfForm, NgfParams};
use granshear::numeric::flows::ngf::{dynamic_incline, h_stop, steady_incline};
use granshear::{Error, Params};
use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Deserialize)]
struct Case {
    quantity: String,
    params: NgfParams,
    inputs: Inputs,
    value: f64,
    note: String,
    /// Σ|x ∂ln f/∂x| over the inputs and parameters: rounding them alone moves the value by
    /// about cond·ε.
    cond: f64,
}

#[derive(Deserialize)]
struct File {
    cases: Vec<Case>,
}

fn load() -> Vec<Case> {
    load_file("ngf_incline.json")
}

fn load_file(name: &str) -> Vec<Case> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    serde_json::from_str::<File>(&text).unwrap().cases
}

fn rel(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

#[test]
fn closed_forms_match_mpmath() {
    let cases = load();
    assert!(cases.len() >= 300);
    let mut worst: BTreeMap<String, (f64, String)> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut well_conditioned = 0.0f64; // over the cases whose 8κε is below 1e-12
    for case in &cases {
        let quantity = Quantity::from_name(&case.quantity).unwrap();
        let options = Options { ngf: case.params, ..Options::default() };
        let got = evaluate_with(quantity, &Params::default(), &case.inputs, &options).unwrap().value.unwrap();
        let err = rel(got, case.value);
        let entry = worst.entry(case.quantity.clone()).or_insert((0.0, String::new()));
        if err > entry.0 || err.is_nan() {
            *entry = (err, case.note.clone());
        }
        // 1e-12, or 8κε where rounding the inputs already moves the value more (θ within
        // 1e-6 rad of atan μs: tanθ − μs keeps only ten digits of θ's).
        let bound = 1e-12f64.max(8.0 * case.cond * f64::EPSILON);
        if 8.0 * case.cond * f64::EPSILON <= 1e-12 {
            well_conditioned = well_conditioned.max(err);
        }
        if err > bound || err.is_nan() {
            failures.push(format!(
                "{}: {}: got {got:e}, want {:e} ({err:.1e})",
                case.quantity, case.note, case.value
            ));
        }
    }
    for (quantity, (err, note)) in &worst {
        println!("{quantity:<28} max rel err {err:.2e}  at {note}");
    }
    println!("max rel err over the well-conditioned cases (8κε ≤ 1e-12): {well_conditioned:.2e}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn general_solver_matches_closed_form_within_its_estimate() {
    let p = NgfParams::default();
    for theta_deg in [21.0, 25.0, 31.0] {
        let theta = f64::to_radians(theta_deg);
        let xi = Incline::new(&p, theta, 1.0).unwrap().xi();
        for ratio in [1e-3, 0.5, 3.0, 100.0, 1e4, 1e6] {
            let flow = Incline::new(&p, theta, ratio * xi).unwrap();
            let depth = 0.3 * flow.h();
            let solved = steady_incline(&flow, Some(depth)).unwrap();
            let exact = [flow.surface_velocity(), flow.flux(), flow.velocity(depth).unwrap()];
            let got = [solved.surface_velocity, solved.flux, solved.velocity.unwrap()];
            for k in 0..3 {
                let err = (got[k] - exact[k]).abs();
                let estimate = solved.error_estimates[k];
                println!(
                    "θ = {theta_deg}°, h/ξ = {ratio:e}, value {k}: rel err {:.1e}, estimate {:.1e}, {} nodes",
                    err / exact[k],
                    estimate / exact[k],
                    solved.nodes
                );
                assert!(
                    err <= estimate + 1e-13 * exact[k],
                    "θ {theta_deg} h/ξ {ratio} value {k}: {err:e} > {estimate:e}"
                );
                assert!(err <= 1e-9 * exact[k]);
            }
        }
    }
}

#[test]
fn thick_layers_tend_to_the_bagnold_profile() {
    let p = NgfParams::default();
    let theta = f64::to_radians(25.0);
    for ratio in [1e2, 1e3, 1e4, 1e5, 1e6, 1e8] {
        let xi = Incline::new(&p, theta, 1.0).unwrap().xi();
        let h = ratio * xi;
        let ngf = Incline::new(&p, theta, h).unwrap().surface_velocity();
        let bagnold = Bagnold::new(&p.local(), theta, h).unwrap().surface_velocity();
        let gap = (ngf / bagnold - (1.0 - 1.5 / ratio)) * ratio * ratio;
        println!("h/ξ = {ratio:e}: (V/V_B − 1 + 1.5ξ/h)(h/ξ)² = {gap:.4}");
        assert!(gap.abs() < 1.0, "h/ξ = {ratio}: {gap}");
    }
}

#[test]
fn dynamic_form_rests_below_h_stop_and_flows_above() {
    let p = NgfParams { ngf_form: NgfForm::Dynamic, ..NgfParams::default() };
    let theta = f64::to_radians(25.0);
    let stop = h_stop(&Incline::new(&p, theta, 1.0).unwrap());
    let at = |h: f64| dynamic_incline(&Incline::new(&p, theta, h).unwrap(), None).unwrap();
    for h in [0.5 * stop, stop] {
        let rest = at(h);
        assert!(rest.at_rest && rest.surface_velocity == 0.0 && rest.flux == 0.0);
    }
    // Flowing above, continuously from zero: V(0) grows with h − h_stop from 0.
    let (near, farther) = (at(1.01 * stop), at(1.1 * stop));
    assert!(!near.at_rest && near.surface_velocity > 0.0);
    assert!(farther.surface_velocity > 5.0 * near.surface_velocity);
    // The dynamic and steady forms meet as h/ξ grows (both tend to the local law).
    let mut last = f64::INFINITY;
    for factor in [10.0, 100.0, 1000.0] {
        let h = factor * stop;
        let steady = Incline::new(&p, theta, h).unwrap().surface_velocity();
        let gap = (at(h).surface_velocity / steady - 1.0).abs();
        println!("h = {factor} h_stop: |V_dyn/V_steady − 1| = {gap:.2e}");
        assert!(gap < last);
        last = gap;
    }
    assert!(last < 1e-2);
}

#[test]
fn the_edges_are_typed_errors() {
    let p = NgfParams::default();
    let eval = |q: Quantity, params: NgfParams, theta_deg: f64, h: f64| {
        let inputs = Inputs { theta: Some(theta_deg.to_radians()), h: Some(h), ..Inputs::default() };
        evaluate_with(q, &Params::default(), &inputs, &Options { ngf: params, ..Options::default() })
    };
    let out_of_range = |r: Result<_, Error>, name: &str| match r {
        Err(Error::OutOfRange { name: got, .. }) => assert_eq!(got, name),
        other => panic!("expected {name} out of range, got {other:?}"),
    };
    let theta_s = p.mu_s.atan().to_degrees();
    let theta_2 = p.mu_2.atan().to_degrees();
    out_of_range(eval(Quantity::NgfPlateSurfaceVelocity, p, theta_s, 10.0), "theta");
    out_of_range(eval(Quantity::NgfPlateFlux, p, 20.0, 10.0), "theta");
    out_of_range(eval(Quantity::NgfPlateFlux, p, theta_2 + 0.1, 10.0), "theta");
    out_of_range(eval(Quantity::NgfPlateFlux, NgfParams { ngf_a: 0.0, ..p }, 25.0, 10.0), "ngf_a");
    out_of_range(eval(Quantity::NgfPlateFlux, NgfParams { ngf_a: -1.0, ..p }, 25.0, 10.0), "ngf_a");
    out_of_range(eval(Quantity::NgfPlateFlux, p, 25.0, 0.0), "h");
    let inputs = Inputs { theta: Some(0.2), ..Inputs::default() };
    out_of_range(
        evaluate_with(Quantity::NgfHStop, &Params::default(), &inputs, &Options::default()),
        "theta",
    );
}

#[test]
fn the_dynamic_form_matches_mpmath_within_its_estimate() {
    let cases = load_file("ngf_dynamic.json");
    assert!(cases.len() >= 40, "{} cases", cases.len());
    let mut worst: BTreeMap<&str, (f64, f64)> = BTreeMap::new();
    let mut failures = Vec::new();
    for case in &cases {
        let q = Quantity::from_name(&case.quantity).unwrap();
        let options = Options { ngf: case.params, ..Options::default() };
        let e = evaluate_with(q, &Params::default(), &case.inputs, &options).unwrap();
        let (got, estimate) = (e.value.unwrap(), e.error_estimate.unwrap());
        let error = (got - case.value).abs();
        // Rounding the inputs alone moves the value by about cond·ε; near h_stop cond is 10⁶.
        let allowed = estimate.max(1e-12 * case.value).max(8.0 * case.cond * f64::EPSILON * case.value);
        let entry = worst.entry(case.quantity.as_str()).or_default();
        entry.0 = entry.0.max(error / case.value);
        entry.1 = entry.1.max(estimate / case.value);
        if error > allowed || estimate > 1e-7 * case.value {
            failures.push(format!(
                "{} {:?} [{}]: got {got} want {} (error {error:e}, estimate {estimate:e}, cond {:e})",
                case.quantity, case.inputs, case.note, case.value, case.cond
            ));
        }
    }
    for (quantity, (error, estimate)) in &worst {
        println!(
            "dynamic {quantity:28} worst relative error {error:.1e}, worst relative estimate {estimate:.1e}"
        );
    }
    assert!(failures.is_empty(), "{} of {} cases:\n{}", failures.len(), cases.len(), failures.join("\n"));
}
