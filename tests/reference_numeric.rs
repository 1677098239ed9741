//! The general numeric path against the independent mpmath references: the closed-form
//! files (`tools/reference/closed_forms.py`) through `--method numeric`, and the files of
//! quantities without closed forms (`tools/reference/numeric_flows.py`). Each numeric value
//! must agree to 1e-12 relative (or 8κε where the case is ill-conditioned), and where the
//! method reports an error estimate, the estimate must bound the true error.

mod common;

use common::{load, quantities_with_references, relative_error, Case, ReferenceFile};
use granshear::eval::{evaluate_with, Method, Options, Quantity};

const TOLERANCE: f64 = 1e-12;

struct Tally {
    cases: usize,
    worst: f64,
    estimated: usize,
    failures: Vec<String>,
}

fn check(name: &str, file: &ReferenceFile, options_of: impl Fn(&Case) -> Options, tally: &mut Tally) {
    let quantity = Quantity::from_name(name).unwrap();
    for case in &file.cases {
        let label = format!("{name}: set {} {:?} {}", case.set, case.inputs, case.note);
        let result = match evaluate_with(quantity, &case.params, &case.inputs, &options_of(case)) {
            Ok(r) => r,
            Err(e) => {
                tally.failures.push(format!("{label}: error {e}"));
                continue;
            }
        };
        let (got, want) = match (result.value, case.value) {
            (Some(got), Some(want)) => (got, want),
            (None, None) => {
                tally.cases += 1;
                continue;
            }
            (got, want) => {
                tally.failures.push(format!("{label}: got {got:?}, want {want:?}"));
                continue;
            }
        };
        let err = relative_error(got, want);
        let bound = TOLERANCE.max(8.0 * case.condition.unwrap_or(0.0) * f64::EPSILON);
        let within = err <= bound;
        if !within {
            tally.failures.push(format!("{label}: got {got:e}, want {:e} ({err:.2e} > {bound:.1e})", want));
        }
        if let Some(estimate) = result.error_estimate {
            tally.estimated += 1;
            let bounded = (got - want).abs() <= estimate;
            if !bounded {
                tally.failures.push(format!(
                    "{label}: error estimate {estimate:e} below the true error {:e}",
                    (got - want).abs()
                ));
            }
        }
        tally.cases += 1;
        tally.worst = tally.worst.max(err);
    }
}

#[test]
fn closed_form_references_through_the_numeric_path() {
    let numeric = |_: &Case| Options { method: Method::Numeric, ..Options::default() };
    let mut all_failures = Vec::new();
    println!("{:<24} {:>6} {:>10} {:>9}", "quantity", "cases", "max err", "estimated");
    // The closed-form reference files of every quantity that also has a general path.
    let quantities: Vec<Quantity> =
        quantities_with_references("").into_iter().filter(|q| q.has_general_path()).collect();
    assert!(quantities.len() >= 9, "only {} closed-form files with a general path", quantities.len());
    for name in quantities.iter().map(|q| q.name()) {
        let mut tally = Tally { cases: 0, worst: 0.0, estimated: 0, failures: vec![] };
        check(name, &load(name), numeric, &mut tally);
        println!("{name:<24} {:>6} {:>10.2e} {:>9}", tally.cases, tally.worst, tally.estimated);
        all_failures.extend(tally.failures);
    }
    assert!(all_failures.is_empty(), "{} failures:\n{}", all_failures.len(), all_failures.join("\n"));
}
#[test]
fn numeric_flow_references() {
    let mut all_failures = Vec::new();
    let quantities = quantities_with_references("numeric-");
    assert!(!quantities.is_empty(), "no numeric-*.json reference files");
    for name in quantities.iter().map(|q| q.name()) {
        let stem = &format!("numeric-{name}");
        let reference = load(stem);
        let options = |case: &Case| {
            // `--mu-loose` builds μ(φm) = mu_loose, μ(φM) = params.mu: the case must agree.
            assert_eq!(
                case.mu_dense.unwrap_or(case.params.mu),
                case.params.mu,
                "{stem}: mu_dense is not params.mu"
            );
            Options { method: Method::Numeric, mu_loose: case.mu_loose, ..Options::default() }
        };
        let mut tally = Tally { cases: 0, worst: 0.0, estimated: 0, failures: vec![] };
        check(name, &reference, options, &mut tally);
        println!(
            "{stem:<40} {:>6} cases, max err {:.2e}, {} with estimates",
            tally.cases, tally.worst, tally.estimated
        );
        all_failures.extend(tally.failures);
    }
    assert!(all_failures.is_empty(), "{} failures:\n{}", all_failures.len(), all_failures.join("\n"));
}

#[test]
fn heap_profiles_match_the_reference_at_every_point_to_1e_12() {
    use granshear::model::PaperClosure;
    use granshear::numeric::flows::free_surface::FreeSurface;
    use std::collections::BTreeMap;
    let reference = load("numeric-heap-velocity");
    // One profile per (set, θ): all its depths in one ODE pass and one cumulative sweep.
    let mut groups: BTreeMap<(String, u64), Vec<&Case>> = BTreeMap::new();
    for case in &reference.cases {
        groups.entry((case.set.clone(), case.inputs.theta.unwrap().to_bits())).or_default().push(case);
    }
    let mut worst = 0.0f64;
    for cases in groups.values() {
        let mut cases = cases.clone();
        cases.sort_by(|a, b| a.inputs.z.unwrap().total_cmp(&b.inputs.z.unwrap()));
        let closure = PaperClosure::new(cases[0].params).unwrap();
        let flow = FreeSurface::new(&closure, cases[0].inputs.theta.unwrap()).unwrap();
        let depths: Vec<f64> = cases.iter().map(|c| c.inputs.z.unwrap()).collect();
        let profile = flow.profile(&depths).unwrap();
        for (case, v) in cases.iter().zip(&profile.velocity) {
            let e = relative_error(*v, case.value.unwrap());
            assert!(
                e <= 1e-12,
                "{} {:?}: V = {v:e} vs {:e} ({e:e})",
                case.set,
                case.inputs,
                case.value.unwrap()
            );
            worst = worst.max(e);
        }
    }
    println!("{} heap profiles, max relative error of V over every point: {worst:.2e}", groups.len());
}

#[test]
fn general_path_references_through_the_closed_forms() {
    // The general-path references of the quantities that also have a closed form (e.g. the
    // localized layer of the paper's closure, analytic::gravity::layer), by the default
    // method, against the same references as the numeric path.
    let mut all_failures = Vec::new();
    let quantities = quantities_with_references("numeric-");
    let names: Vec<&str> = quantities.iter().filter(|q| q.has_closed_form()).map(|q| q.name()).collect();
    assert!(names.len() >= 4, "only {names:?} have both a closed form and general-path references");
    for name in names {
        let mut reference = load(&format!("numeric-{name}"));
        reference.cases.retain(|c| c.mu_loose.is_none());
        let mut tally = Tally { cases: 0, worst: 0.0, estimated: 0, failures: vec![] };
        check(name, &reference, |_| Options::default(), &mut tally);
        println!("{name:<28} closed form: {:>4} cases, max err {:.2e}", tally.cases, tally.worst);
        assert!(tally.cases > 0, "{name}: no case of the paper's closure");
        all_failures.extend(tally.failures);
    }
    assert!(all_failures.is_empty(), "{} failures:\n{}", all_failures.len(), all_failures.join("\n"));
}
