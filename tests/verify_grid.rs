//! `verify` answers at every parameter set `Params` accepts (issue 22): over a grid of each
//! parameter's whole range (the ends of every range, subnormals, 1e±300, values near the
//! defaults) taken one at a time and in random combinations, the report has every row of
//! the default report, in order; a row that cannot be computed says why in its own cell in
//! the model's terms, never with a solver's internal message; and nothing panics.
//!
//! Bounded: the grid is 6 parameters × 15 values plus 150 random sets, each report in a few
//! tens of milliseconds (well under a minute in all).

use granshear::report::model_terms::SOLVER_WORDS;
use granshear::report::verify::{self, Check, Status};
use granshear::Params;

/// Values across each parameter's range, the ends included (those a range excludes are
/// refused by `Params::validate` and skipped).
fn values(low: f64, high: f64) -> Vec<f64> {
    let mut v = vec![
        low,
        f64::from_bits(1),
        f64::MIN_POSITIVE,
        1e-300,
        1e-7,
        1e-3,
        0.05,
        0.5,
        0.9,
        0.999999,
        2.0,
        10.0,
        1e3,
        1e300,
        f64::MAX,
        high,
    ];
    v.retain(|&x| x >= low && x <= high);
    v
}

/// A parameter's name, the ends of its range and how to set it.
type Setter = (&'static str, f64, f64, fn(&mut Params, f64));

fn setters() -> Vec<Setter> {
    vec![
        ("phi_m", 0.0, 0.65, |p, x| p.phi_m = x),
        ("phi_max", 0.5, 1.0, |p, x| p.phi_max = x),
        ("f0", 0.0, f64::INFINITY, |p, x| p.f0 = x),
        ("mu_t0", 0.0, f64::INFINITY, |p, x| p.mu_t0 = x),
        ("mu", 0.0, f64::INFINITY, |p, x| p.mu = x),
        ("dilatancy", 0.0, f64::INFINITY, |p, x| p.dilatancy = x),
    ]
}

/// The report at `p`, with what is wrong with it pushed to `problems`: rows missing or out
/// of order, a cell with a solver's own message, an empty reason.
fn check_report(p: &Params, labels: &[&str], problems: &mut Vec<String>) -> Vec<Check> {
    let checks = match verify::run_with(p) {
        Ok(checks) => checks,
        Err(e) => {
            problems.push(format!("{p:?}: verify refused a valid set: {e}"));
            return Vec::new();
        }
    };
    let got: Vec<&str> = checks.iter().map(|c| c.label).collect();
    if got != labels {
        problems.push(format!("{p:?}: rows missing or out of order: {got:?}"));
    }
    for c in &checks {
        let text = c.status.text();
        if let Some(word) = SOLVER_WORDS.iter().find(|w| text.contains(*w)) {
            problems
                .push(format!("{p:?}: {}: a solver's message ({word}) reached the cell: {text}", c.label));
        }
        if matches!(&c.status, Status::NotApplicable { reason } if reason.trim().is_empty()) {
            problems.push(format!("{p:?}: {}: no reason", c.label));
        }
    }
    checks
}

#[test]
fn verify_answers_at_every_parameter_set_of_a_grid() {
    let default = verify::run().unwrap();
    let labels: Vec<&str> = default.iter().map(|c| c.label).collect();
    assert!(default.iter().all(|c| !matches!(c.status, Status::NotApplicable { .. })));
    let (mut sets, mut not_applicable, mut failing, mut problems) = (0, 0, Vec::new(), Vec::new());
    for (name, low, high, set) in setters() {
        for x in values(low, high) {
            let mut p = Params::default();
            set(&mut p, x);
            if p.validate().is_err() {
                assert!(verify::run_with(&p).is_err(), "{name} = {x:e}: an invalid set was reported");
                continue;
            }
            let checks = check_report(&p, &labels, &mut problems);
            sets += 1;
            not_applicable +=
                checks.iter().filter(|c| matches!(c.status, Status::NotApplicable { .. })).count();
            failing.extend(verify::failures(&checks).iter().map(|c| format!("{name} = {x:e}: {}", c.label)));
        }
    }
    // Random combinations, log-uniform over 600 decades where the range is a half line.
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut uniform = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..150 {
        let phi_max = 0.01 + 0.98 * uniform();
        let decade = |u: f64| 10f64.powf(-300.0 + 600.0 * u);
        let p = Params {
            phi_max,
            phi_m: phi_max * uniform().max(1e-3),
            f0: decade(uniform()),
            mu_t0: decade(uniform()),
            mu: if uniform() < 0.1 { 0.0 } else { decade(uniform()) },
            dilatancy: decade(uniform()),
        };
        if p.validate().is_err() {
            continue;
        }
        check_report(&p, &labels, &mut problems);
        sets += 1;
    }
    // Found by fuzz/fuzz_targets/verify_params.rs (tiny φm, φM, F0; huge μT0, μN/μT).
    let found = Params {
        phi_m: 2.78127866326028e-309,
        phi_max: 7.271461406009744e-304,
        f0: 2.2250738585072014e-308,
        mu_t0: 1.01220461131072e140,
        mu: 1.6791417874881495e-82,
        dilatancy: 1e300,
    };
    check_report(&found, &labels, &mut problems);
    // Found by the same target as slow reports (428 s and 24 s before the cumulative
    // integrator's work was capped; well under a second since): subnormal or
    // near-underflow φM, F0 and μN/μT at once. Here they must give a whole report.
    for (phi_m, phi_max, f0, mu, dilatancy) in [
        (7.2911115895226865e-304, 3.6683860366350676e-270, 3.85602537e-315, 1e-300, 2.76636250212e-312),
        (
            7.702254868406599e-290,
            3.771440973164341e-270,
            6.6056846222499886e-307,
            2.55572340071979e127,
            1.0000419353965156e-300,
        ),
    ] {
        let slow = Params { phi_m, phi_max, f0, mu_t0: 4.6483008495805313e-07, mu, dilatancy };
        check_report(&slow, &labels, &mut problems);
    }
    eprintln!("{sets} parameter sets, {not_applicable} not-applicable cells in the one-at-a-time grid");
    eprintln!("rows expected to hold that fail at one-at-a-time sets: {failing:#?}");
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
    assert!(sets > 200, "{sets}");
}
