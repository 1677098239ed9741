//! Properties of the nonlocal fluidity between walls over random parameter sets: every
//! quantity answers (a finite value with an estimate within the solver's tolerance, or a
//! typed error naming an input), the velocity drop is positive exactly when some μ exceeds
//! μs, a zero-fluidity wall never speeds the flow, and the creep length is positive.

use crate::strategies::{config, decades, fraction};
use granshear::eval::{evaluate_with, Inputs, Options, Quantity};
use granshear::model::mu_i::MuIParams;
use granshear::model::ngf::{NgfForm, NgfParams, NgfWall};
use granshear::{Error, Params};
use proptest::prelude::*;

/// A valid NGF set: μ(I)'s ranges of the μ(I) suite and A over three decades.
fn ngf_params() -> impl Strategy<Value = NgfParams> {
    (0.05..1.2f64, decades(-1.5, 0.5), decades(-2.0, 1.0), 0.3..=1.0f64, decades(-1.5, 1.0)).prop_map(
        |(mu_s, span, i0, phi, a)| {
            NgfParams::with_local(&MuIParams { mu_s, mu_2: mu_s + span, i0, phi }, a, NgfForm::Steady)
        },
    )
}

fn eval(q: Quantity, params: NgfParams, inputs: Inputs) -> Result<granshear::eval::Evaluation, Error> {
    evaluate_with(q, &Params::default(), &inputs, &Options { ngf: params, ..Options::default() })
}

/// A value, finite, with an estimate below 10⁻⁸ of it (or of the velocity scale).
fn answered(e: &granshear::eval::Evaluation) -> bool {
    e.value.is_none_or(|v| v.is_finite() && e.error_estimate.is_none_or(|x| x <= 1e-8 * v.abs().max(1e-300)))
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn gravity_shear_answers_and_creeps_only_below_its_yield_depth(
        p in ngf_params(), h in decades(-1.0, 2.3), p_top in decades(-1.0, 2.0), f in fraction(), below in fraction(),
        dirichlet in any::<bool>(),
    ) {
        let params = NgfParams { ngf_wall: if dirichlet { NgfWall::Dirichlet } else { NgfWall::Neumann }, ..p };
        // S/P anywhere in [0, μ2): at rest for S/P ≤ μs.
        let s = f * p.mu_2 * p_top;
        let inputs = Inputs { h: Some(h), s: Some(s), p: Some(p_top), ..Inputs::default() };
        let drop = eval(Quantity::NgfGravityVelocityDrop, params, inputs).unwrap();
        prop_assert!(answered(&drop), "{drop:?}");
        let v = drop.value.unwrap();
        prop_assert!(if s / p_top > p.mu_s { v > 0.0 } else { v == 0.0 && !drop.warnings.is_empty() }, "{v}");
        let depth = eval(Quantity::NgfGravityYieldDepth, params, inputs).unwrap();
        if let (Some(z_y), true) = (depth.value, s / p_top > p.mu_s) {
            let z = below * (h - z_y);
            match eval(Quantity::NgfGravityCreepLength, params, Inputs { z: Some(z), ..inputs }) {
                Ok(e) => prop_assert!(answered(&e) && e.value.unwrap() >= 0.0, "{e:?}"),
                // Deep in the tail the rate can fall below the normal doubles: said so.
                Err(Error::InvalidInput { name: "z", .. }) => {}
                Err(other) => prop_assert!(false, "creep length at z = {z}: {other}"),
            }
        }
    }

    #[test]
    fn a_chute_answers_and_a_zero_fluidity_wall_never_speeds_it(
        p in ngf_params(), pressure in decades(-1.0, 2.0), f in 0.001..0.999f64,
    ) {
        let w = f * p.mu_2 * pressure / p.phi;
        let inputs = Inputs { p: Some(pressure), half_width: Some(w), ..Inputs::default() };
        let speed = |wall| eval(Quantity::NgfChutePlugVelocity, NgfParams { ngf_wall: wall, ..p }, inputs).unwrap();
        let (free, pinned) = (speed(NgfWall::Neumann), speed(NgfWall::Dirichlet));
        prop_assert!(answered(&free) && answered(&pinned));
        let (a, b) = (free.value.unwrap(), pinned.value.unwrap());
        prop_assert!(b <= a * (1.0 + 1e-9), "dirichlet {b} > neumann {a}");
        let width = eval(Quantity::NgfChuteLayerWidth, p, inputs).unwrap();
        prop_assert!(answered(&width));
        let d = width.value.unwrap();
        prop_assert!((0.0..=w).contains(&d), "layer width {d} outside [0, W = {w}]");
    }
}
