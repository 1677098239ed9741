//! Every closed form against the independent mpmath reference (`tools/reference/closed_forms.py`).
//!
//! Each case must agree to 1e-13 relative. Where rounding the inputs to doubles already
//! moves the exact value by more than that (the generator writes the condition number κ,
//! e.g. a wall compaction 1e-9 from φ*), the bound is 8κε, what any algorithm that is
//! exact for its rounded intermediates can reach; such cases are few and named in the output.

mod common;

use common::{load, quantities_with_references, relative_error};
use granshear::eval::evaluate;

const TOLERANCE: f64 = 1e-13;

/// The plane shear rate at an excess stress S − μP0 = 8εS, the most a double evaluation
/// of the threshold can misjudge: (u0/Δ)(8εS/(μT0(1 + μ μN/μT)))^{1/2}.
fn branch_ambiguity(p: &granshear::Params, inputs: &granshear::eval::Inputs) -> f64 {
    let (phi0, s) = (inputs.phi0.unwrap(), inputs.s.unwrap());
    (p.phi_max - phi0) / p.delta() * (8.0 * f64::EPSILON * s / (p.mu_t0 * (1.0 + p.mu * p.dilatancy))).sqrt()
}

#[test]
fn every_closed_form_matches_the_mpmath_reference() {
    let mut failures = Vec::new();
    println!("{:<28} {:>6} {:>11}  worst case", "quantity", "cases", "max rel err");
    // Every `tests/data/<quantity>.json`: the closed forms of the foundation issue and the
    // library's beside them (`tools/reference/closed_forms.py`).
    let quantities = quantities_with_references("");
    assert!(quantities.len() >= 25, "only {} closed-form reference files", quantities.len());
    for quantity in quantities {
        let name = &quantity.name();
        assert!(quantity.has_closed_form(), "{name}: a reference file for a quantity without a closed form");
        let reference = load(name);
        assert_eq!(&reference.quantity, name);
        assert!(!reference.cases.is_empty(), "{name}: no cases");
        let mut worst = (0.0f64, String::new());
        let mut conditioned = (0usize, 0.0f64); // cases beyond 1e-13 that conditioning allows
        let mut well_conditioned_worst = 0.0f64; // over cases whose 8κε is below 1e-13
        for case in &reference.cases {
            let label = format!("set {} inputs {:?} {}", case.set, case.inputs, case.note);
            let want = case.value.expect("closed forms always have a value");
            let got = match evaluate(quantity, &case.params, &case.inputs) {
                Ok(e) => e.value.expect("closed forms always have a value"),
                Err(e) => {
                    failures.push(format!("{name}: {label}: error {e}"));
                    continue;
                }
            };
            let err = relative_error(got, want);
            let bound = TOLERANCE.max(8.0 * case.condition.unwrap_or(0.0) * f64::EPSILON);
            if *name == "plane-shear-rate" && case.note.contains("either branch") {
                // S within rounding of μP0: an input one ulp away flips static/moving, so
                // the answer may be either 0 or the rate at an excess stress of a few ulps.
                let ambiguous = branch_ambiguity(&case.params, &case.inputs);
                let within = (got - want).abs() <= ambiguous; // false for NaN
                if !within {
                    failures.push(format!("{name}: {label}: got {got:e}, want {:e} ± {ambiguous:e}", want));
                }
                continue;
            }
            if 8.0 * case.condition.unwrap_or(0.0) * f64::EPSILON <= TOLERANCE {
                well_conditioned_worst = well_conditioned_worst.max(err);
            }
            if err > TOLERANCE && err <= bound {
                conditioned = (conditioned.0 + 1, conditioned.1.max(case.condition.unwrap_or(0.0)));
            }
            let within = err <= bound; // false for NaN
            if !within {
                failures.push(format!(
                    "{name}: {label}: got {got:e}, want {:e}, rel err {err:.2e} > {bound:.1e}",
                    want
                ));
            }
            if err > worst.0 {
                worst = (err, label);
            }
        }
        let label = if conditioned.0 > 0 {
            format!(
                "{} cases past 1e-13 within 8κε (κ ≤ {:.1e}); well-conditioned max {:.2e}",
                conditioned.0, conditioned.1, well_conditioned_worst
            )
        } else {
            worst.1
        };
        println!("{name:<28} {:>6} {:>11.2e}  {label}", reference.cases.len(), worst.0);
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
