//! The nonlocal fluidity between walls (plane shear with gravity, the vertical chute)
//! against independent references.
//!
//! - every value against `tools/reference/ngf_confined.py` (mpmath: Chebyshev collocation and
//!   superposition shooting at high precision, agreeing to 1e-25), both wall conditions, with
//!   yield points near a wall, h ≪ ξ to h ≫ ξ and deep creep: the error within the solver's
//!   estimate, or 1e-12 relative where that is larger, and the estimate not absurd;
//! - the local limit: as A → 0 the chute's plug velocity tends to μ(I)'s closed form;
//! - the creep tail: −γ̇/γ̇′ → 1/(1/ξ + φ/P) deep below the yield depth;
//! - the edges as typed errors, and the flows at rest as exact zeros with a warning.

use granshear::analytic::mu_i::chute::Chute as LocalChute;
use granshear::eval::{evaluate_with, Inputs, Options, Quantity};
use granshear::model::ngf::{NgfForm, NgfParams, NgfWall};
use granshear::numeric::flows::ngf_confined::{Confined, Solved};
use granshear::{Error, Params};
use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Deserialize)]
struct Case {
    quantity: String,
    params: NgfParams,
    inputs: BTreeMap<String, f64>,
    value: f64,
    note: String,
}

#[derive(Deserialize)]
struct File {
    cases: Vec<Case>,
}

fn load() -> Vec<Case> {
    let path = format!("{}/tests/data/ngf_confined.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    serde_json::from_str::<File>(&text).unwrap().cases
}

/// Our value of a reference case and the scale its error is judged against: through
/// `evaluate_with` where it is a registered quantity (its own value), else (the velocity at a
/// point, a profile's value) through the library's solver, against the profile's largest
/// velocity, V(0) − V(h) or 1.
fn ours(case: &Case) -> (Solved, f64) {
    let input = |name: &str| case.inputs[name];
    let solved = |e: granshear::eval::Evaluation| Solved {
        value: e.value.unwrap(),
        error_estimate: e.error_estimate.unwrap_or(0.0),
        nodes: 0,
        reached: e.warnings.is_empty(),
    };
    let eval = |q: Quantity, inputs: Inputs| {
        let options = Options { ngf: case.params, ..Options::default() };
        let s = solved(evaluate_with(q, &Params::default(), &inputs, &options).unwrap());
        (s, s.value.abs())
    };
    let gravity =
        || Inputs { h: Some(input("h")), s: Some(input("s")), p: Some(input("p")), ..Inputs::default() };
    let chute = || Inputs { p: Some(input("p")), half_width: Some(input("half_width")), ..Inputs::default() };
    match case.quantity.as_str() {
        "ngf-gravity-velocity-drop" => eval(Quantity::NgfGravityVelocityDrop, gravity()),
        "ngf-gravity-yield-depth" => eval(Quantity::NgfGravityYieldDepth, gravity()),
        "ngf-gravity-creep-length" => {
            eval(Quantity::NgfGravityCreepLength, Inputs { z: Some(input("z")), ..gravity() })
        }
        "ngf-chute-plug-velocity" => eval(Quantity::NgfChutePlugVelocity, chute()),
        "ngf-chute-layer-width" => eval(Quantity::NgfChuteLayerWidth, chute()),
        "ngf-gravity-velocity" => {
            let flow = Confined::gravity(&case.params, input("h"), input("s"), input("p")).unwrap();
            let (v, e) = flow.velocities(&[0.0, input("z")]).unwrap();
            (Solved { value: v[1], error_estimate: e, nodes: 0, reached: true }, v[0])
        }
        "ngf-chute-velocity" => {
            let flow = Confined::chute(&case.params, input("p"), input("half_width")).unwrap();
            let (v, e) = flow.velocities(&[0.0, input("x")]).unwrap();
            (Solved { value: v[1] / v[0], error_estimate: 2.0 * e / v[0], nodes: 0, reached: true }, 1.0)
        }
        other => panic!("a reference case of an unknown quantity {other}"),
    }
}

#[test]
fn every_value_matches_mpmath_within_its_estimate() {
    let cases = load();
    assert!(cases.len() >= 40, "{} cases", cases.len());
    let mut worst: BTreeMap<&str, (f64, f64)> = BTreeMap::new();
    let mut failures = Vec::new();
    for case in &cases {
        let (got, scale) = ours(case);
        let error = (got.value - case.value).abs();
        let allowed = got.error_estimate.max(1e-12 * scale);
        let entry = worst.entry(case.quantity.as_str()).or_default();
        entry.0 = entry.0.max(error / scale);
        entry.1 = entry.1.max(got.error_estimate / scale);
        // Honest and not absurd: the estimate bounds the error and stays far below the value.
        if error > allowed || got.error_estimate > 1e-8 * scale {
            failures.push(format!(
                "{} {:?} [{}, {}]: got {} want {} (error {error:e}, estimate {:e})",
                case.quantity,
                case.inputs,
                case.params.ngf_wall.name(),
                case.note,
                got.value,
                case.value,
                got.error_estimate
            ));
        }
    }
    for (quantity, (error, estimate)) in &worst {
        println!("{quantity:28} worst relative error {error:.1e}, worst relative estimate {estimate:.1e}");
    }
    assert!(failures.is_empty(), "{} of {} cases:\n{}", failures.len(), cases.len(), failures.join("\n"));
}

#[test]
fn the_chute_tends_to_mu_i_as_the_cooperativity_length_vanishes() {
    // ξ ∝ A: the wall layer's nonlocal correction shrinks with it, to μ(I)'s closed form.
    let local = granshear::model::mu_i::MuIParams::default();
    let want = LocalChute::new(&local, 10.0, 9.0).unwrap().plug_velocity();
    let mut last = f64::INFINITY;
    for a in [0.1, 0.03, 0.01, 0.003] {
        let params = NgfParams::with_local(&local, a, NgfForm::Steady);
        let got = Confined::chute(&params, 10.0, 9.0).unwrap().velocity_drop().unwrap().value;
        let gap = (got / want - 1.0).abs();
        println!("A = {a}: |V_plug/V_plug(mu(I)) - 1| = {gap:.2e}");
        assert!(gap < last, "A = {a}: {gap:e} after {last:e}");
        last = gap;
    }
    assert!(last < 1e-2, "{last:e}");
}

#[test]
fn the_creep_tail_decays_over_the_cooperativity_length() {
    // Deep below z_y, g ≈ √ξ exp(−∫dz/ξ) (WKB) and γ̇ = μg with μ′/μ = −φ/P, so
    // −γ̇/γ̇′ → 1/(1/ξ − ξ′/(2ξ) + φ/P), up to O(ξ′², ξξ″) terms that shrink with depth.
    for wall in [NgfWall::Neumann, NgfWall::Dirichlet] {
        let params = NgfParams { ngf_wall: wall, ..NgfParams::default() };
        let (h, s, p) = (200.0, 50.0, 120.0);
        let flow = Confined::gravity(&params, h, s, p).unwrap();
        let top = flow.yield_point().unwrap();
        let mut last = f64::INFINITY;
        for below in [40.0, 80.0, 120.0] {
            let y = top + below;
            let length = flow.decay_length(y).unwrap().value;
            let slope = (flow.xi(y + 1e-3) - flow.xi(y - 1e-3)) / 2e-3;
            let xi = flow.xi(y);
            let wkb = 1.0 / (1.0 / xi - slope / (2.0 * xi) + params.phi / (p + params.phi * y));
            let gap = (length / wkb - 1.0).abs();
            println!("{wall:?} {below} below z_y: -rate/rate' = {length}, WKB {wkb}, xi {xi}: {gap:.1e}");
            assert!(gap < last.min(1e-3), "{wall:?} y = {y}: {length} vs {wkb}");
            last = gap;
        }
    }
}

fn eval(q: Quantity, params: NgfParams, inputs: Inputs) -> Result<granshear::eval::Evaluation, Error> {
    evaluate_with(q, &Params::default(), &inputs, &Options { ngf: params, ..Options::default() })
}

fn gravity(h: f64, s: f64, p: f64) -> Inputs {
    Inputs { h: Some(h), s: Some(s), p: Some(p), ..Inputs::default() }
}

#[test]
fn the_edges_are_typed_errors() {
    let p = NgfParams::default();
    let out_of_range = |r: Result<_, Error>, name: &str| match r {
        Err(Error::OutOfRange { name: got, .. }) => assert_eq!(got, name),
        other => panic!("expected {name} out of range, got {other:?}"),
    };
    out_of_range(eval(Quantity::NgfGravityVelocityDrop, p, gravity(10.0, p.mu_2 * 2.0, 2.0)), "s");
    out_of_range(eval(Quantity::NgfGravityVelocityDrop, p, gravity(0.0, 1.0, 2.0)), "h");
    out_of_range(eval(Quantity::NgfGravityVelocityDrop, p, gravity(10.0, 1.0, 0.0)), "p");
    out_of_range(
        eval(Quantity::NgfGravityVelocityDrop, NgfParams { ngf_a: 0.0, ..p }, gravity(10.0, 1.0, 2.0)),
        "ngf_a",
    );
    // z is measured below the yield depth and must stay in the layer.
    let z_y = (1.0 / p.mu_s - 2.0) / p.phi;
    let creep = |z: f64| Inputs { z: Some(z), ..gravity(10.0, 1.0, 2.0) };
    out_of_range(eval(Quantity::NgfGravityCreepLength, p, creep(10.0 - z_y + 1e-9)), "z");
    assert!(eval(Quantity::NgfGravityCreepLength, p, creep(10.0 - z_y)).is_ok());
    let chute = |w: f64| Inputs { p: Some(10.0), half_width: Some(w), ..Inputs::default() };
    out_of_range(eval(Quantity::NgfChutePlugVelocity, p, chute(p.mu_2 * 10.0 / p.phi)), "half_width");
    // The dynamic form is the incline's only.
    let dynamic = NgfParams { ngf_form: NgfForm::Dynamic, ..p };
    for q in [Quantity::NgfGravityVelocityDrop, Quantity::NgfChuteLayerWidth] {
        let inputs = if q == Quantity::NgfChuteLayerWidth { chute(8.0) } else { gravity(10.0, 1.0, 2.0) };
        assert!(matches!(eval(q, dynamic, inputs), Err(Error::InvalidInput { name: "ngf_form", .. })));
    }
    // Sheared to the lower plate: no yield depth (null with a warning), no creep length.
    let sheared = eval(Quantity::NgfGravityYieldDepth, p, gravity(0.5, 1.0, 2.0)).unwrap();
    assert!(sheared.value.is_none() && sheared.warnings[0].starts_with("sheared throughout"));
    let no_creep =
        eval(Quantity::NgfGravityCreepLength, p, Inputs { z: Some(0.0), ..gravity(0.5, 1.0, 2.0) });
    assert!(matches!(no_creep, Err(Error::InvalidInput { name: "s", .. })));
}

#[test]
fn flows_at_rest_give_exact_zeros_with_a_warning() {
    let p = NgfParams::default();
    // S/P ≤ μs: μ < μs throughout, g_loc = 0, so g = 0.
    let rest = eval(Quantity::NgfGravityVelocityDrop, p, gravity(10.0, 0.5, 2.0)).unwrap();
    assert_eq!(rest.value, Some(0.0));
    assert!(rest.warnings[0].starts_with("at rest"));
    // φW/P ≤ μs: the walls hold the chute.
    let chute = Inputs { p: Some(10.0), half_width: Some(5.0), ..Inputs::default() };
    for q in [Quantity::NgfChutePlugVelocity, Quantity::NgfChuteLayerWidth] {
        let e = eval(q, p, chute).unwrap();
        assert_eq!(e.value, Some(0.0));
        assert!(e.warnings[0].starts_with("at rest"));
    }
}

#[test]
fn a_zero_fluidity_wall_slows_the_flow_and_profiles_agree_with_the_drop() {
    for wall in [NgfWall::Neumann, NgfWall::Dirichlet] {
        let params = NgfParams { ngf_wall: wall, ..NgfParams::default() };
        let flow = Confined::gravity(&params, 20.0, 1.0, 2.0).unwrap();
        let drop = flow.velocity_drop().unwrap();
        let (v, e) = flow.velocities(&[0.0, 10.0, 20.0]).unwrap();
        assert!((v[0] - drop.value).abs() <= 2.0 * (e + drop.error_estimate) + 1e-13 * drop.value);
        assert_eq!(v[2], 0.0);
        assert!(v[1] > 0.0 && v[1] < v[0]);
    }
    let drop = |wall| {
        let params = NgfParams { ngf_wall: wall, ..NgfParams::default() };
        Confined::chute(&params, 10.0, 8.0).unwrap().velocity_drop().unwrap().value
    };
    assert!(drop(NgfWall::Dirichlet) < drop(NgfWall::Neumann));
}
