//! The random audit of issue 11 (item 6): every quantity of `granshear quantities`, over
//! random parameter sets and inputs with a third of the draws at the edges of the valid
//! space, against the 30+-digit mpmath references of `tools/reference/audit.py` (each
//! computed by two independent routes; `tests/data/audit.json`, one case per line).
//!
//! Every case is evaluated through the public eval API by the default method and, where the
//! quantity has one, by `Method::Numeric`. A value must be within max(1e-12, 4κ·2⁻⁵³)
//! relative of the reference (κ: the case's condition number, so 4κ·2⁻⁵³ is the error that
//! rounding the inputs alone can cause), or, for a numeric result, within its
//! `error_estimate` plus that rounding floor. An estimate must never be exceeded (beyond the
//! floor) and never be absurd: not larger than the value where the value is accurate. A
//! reference `null` ("does not exist", e.g. no localization) must come back as `None`.
//!
//! Violations of the quantities and paths listed in [`KNOWN_OPEN`] (open bullets of issue
//! 11) are printed, not asserted; every other violation fails the test. Run with
//! `cargo test --release --test audit -- --nocapture` for the per-quantity table (max and
//! median relative error, the worst error over its allowed bound, estimate violations,
//! numeric results without an estimate, failures, known-open violations).

mod common;

use common::data_dir;
use granshear::eval::{evaluate_with, Inputs, Method, Options, Quantity};
use granshear::{Error, Params};
use serde::Deserialize;
use std::collections::BTreeMap;

/// One reference case of `tests/data/audit.json`.
#[derive(Debug, Deserialize)]
struct Case {
    quantity: String,
    family: String,
    /// Which edge the draw sits at (empty for an interior draw).
    edge: String,
    params: Params,
    inputs: Inputs,
    /// The double nearest the exact value; `None`: the quantity does not exist.
    value: Option<f64>,
    /// κ = Σ|x ∂f/∂x|/|f| over every input and parameter.
    cond: Option<f64>,
    /// The exact value is below the smallest normal double (subnormal or flushed to 0).
    tiny: bool,
}

#[derive(Debug, Deserialize)]
struct AuditFile {
    cases: Vec<Case>,
}

/// Which evaluation path a known-open entry covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Path {
    Default,
    Numeric,
}

/// Open bullets of issue 11, measured by this audit on `main`: (quantity, path, reason).
/// Their violations are printed in the table (column "open"), not asserted. The coordinator
/// removes an entry when the fix lands; an entry with no violation left is reported as
/// stale so that it is removed.
const KNOWN_OPEN: &[(&str, Path, &str)] = &[
    // Empty: the last entry (plate-flux at h/L ≈ 760 near θmin, a NaN estimate) is held
    // to the audit like every other case since the plate flux works in ln u.
];

/// Quantities this audit does not draw, each with the test that holds it to independent
/// mpmath references instead (the μ(I) rheology, the friction-law reading of plane shear and
/// the glass-bead laws came after the audit's generator; their references are
/// `tools/reference/mu_i.py`). A quantity with reference files of its own name
/// (`tests/data/<quantity>.json`, `numeric-<quantity>.json`, which the reference tests read)
/// needs no entry here: [`own_reference_cases`] counts them.
const AUDITED_ELSEWHERE: &[(&str, &str)] = &[
    ("plane-effective-friction", "tests/mu_i.rs"),
    ("plane-effective-compaction", "tests/mu_i.rs"),
    ("plane-max-inertial-number", "tests/mu_i.rs"),
    ("mui-plate-velocity", "tests/mu_i.rs"),
    ("mui-plate-surface-velocity", "tests/mu_i.rs"),
    ("mui-plate-flux", "tests/mu_i.rs"),
    ("mui-plane-shear-rate", "tests/mu_i.rs"),
    ("mui-plane-friction", "tests/mu_i.rs"),
    ("mui-chute-plug-half-width", "tests/mu_i.rs"),
    ("mui-chute-layer-width", "tests/mu_i.rs"),
    ("mui-chute-plug-velocity", "tests/mu_i.rs"),
    ("mui-heap-surface-velocity", "tests/mu_i.rs"),
    ("data-h-stop", "tests/mu_i.rs"),
    ("data-flow-rule-velocity", "tests/mu_i.rs"),
    ("ngf-plate-velocity", "tests/ngf.rs"),
    ("ngf-plate-surface-velocity", "tests/ngf.rs"),
    ("ngf-plate-flux", "tests/ngf.rs"),
    ("ngf-h-stop", "tests/ngf.rs"),
    ("ngf-gravity-velocity-drop", "tests/ngf_confined.rs"),
    ("ngf-gravity-yield-depth", "tests/ngf_confined.rs"),
    ("ngf-gravity-creep-length", "tests/ngf_confined.rs"),
    ("ngf-chute-plug-velocity", "tests/ngf_confined.rs"),
    ("ngf-chute-layer-width", "tests/ngf_confined.rs"),
];

/// 2⁻⁵³, the unit roundoff of a double.
const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;

/// The accuracy every value must reach.
const ABSOLUTE_FLOOR: f64 = 1e-12;

/// The cases of `tests/data/<quantity>.json` and `tests/data/numeric-<quantity>.json`, which
/// `tests/reference_closed_forms.rs` and `tests/reference_numeric.rs` check.
fn own_reference_cases(quantity: Quantity) -> usize {
    ["", "numeric-"]
        .iter()
        .map(|prefix| format!("{prefix}{}", quantity.name()))
        .filter(|stem| data_dir().join(format!("{stem}.json")).exists())
        .map(|stem| common::load(&stem).cases.len())
        .sum()
}

fn load() -> AuditFile {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/audit.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// What one evaluation of one case measured.
#[derive(Default)]
struct Tally {
    cases: usize,
    errors: Vec<f64>,
    /// The largest error relative to the allowed max(1e-12, 4κ·2⁻⁵³).
    worst_ratio: f64,
    estimate_violations: usize,
    violations: Vec<String>,
    without_estimate: usize,
}

/// Checks one evaluation against the reference; returns the violations (empty: it passed).
fn check(case: &Case, path: Path, tally: &mut Tally) -> Option<Vec<String>> {
    let quantity = Quantity::from_name(&case.quantity).expect("the generator writes known names");
    let method = if path == Path::Numeric { Method::Numeric } else { Method::Analytic };
    let options = Options { method, ..Options::default() };
    let result = match evaluate_with(quantity, &case.params, &case.inputs, &options) {
        Err(Error::Unavailable { .. }) if path == Path::Numeric => return None,
        Err(e) => return Some(vec![format!("error: {e}")]),
        Ok(r) => r,
    };
    tally.cases += 1;
    let (got, want) = match (result.value, case.value) {
        (None, None) => return Some(vec![]),
        (Some(got), Some(want)) => (got, want),
        (got, want) => return Some(vec![format!("value {got:?}, reference {want:?}")]),
    };
    if !got.is_finite() {
        return Some(vec![format!("non-finite value {got}")]);
    }
    let kappa = case.cond.unwrap_or(0.0);
    let rounding = 4.0 * kappa * UNIT_ROUNDOFF;
    let floor = ABSOLUTE_FLOOR.max(rounding);
    let diff = (got - want).abs();
    // Tiny references: the double is subnormal or 0, so only an absolute bound at the
    // scale of the smallest normal double is meaningful (a flushed 0 passes).
    let scale = if case.tiny { f64::MIN_POSITIVE } else { want.abs() };
    let err = if scale == 0.0 { diff } else { diff / scale };
    tally.errors.push(err);
    tally.worst_ratio = tally.worst_ratio.max(err / floor);
    let mut found = Vec::new();
    match result.error_estimate {
        Some(estimate) => {
            let covered = diff <= estimate + rounding * scale;
            if !(estimate >= 0.0 && estimate.is_finite()) {
                tally.estimate_violations += 1;
                found.push(format!("error estimate {estimate:e} is not a finite bound"));
            } else if !covered {
                tally.estimate_violations += 1;
                found.push(format!("error {diff:.2e} exceeds the estimate {estimate:.2e}"));
            } else if err <= floor && want != 0.0 && estimate > got.abs() {
                tally.estimate_violations += 1;
                found.push(format!(
                    "absurd estimate {estimate:.2e} > |value| {:.2e} (error {err:.1e})",
                    got.abs()
                ));
            }
            if err > floor && !covered {
                found.push(format!("value {got:e}, reference {want:e}: error {err:.2e} > {floor:.1e}"));
            }
        }
        None => {
            // A result is numeric when its method names a numeric method (on either path).
            let numeric =
                ["numeric", "Brent", "DOP853", "tanh-sinh"].iter().any(|m| result.method.contains(m));
            if numeric {
                tally.without_estimate += 1;
            }
            if err > floor {
                found.push(format!("value {got:e}, reference {want:e}: error {err:.2e} > {floor:.1e}"));
            }
        }
    }
    Some(found)
}

fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

#[test]
fn every_quantity_against_the_random_audit() {
    let file = load();
    let mut per_quantity: BTreeMap<(usize, Path), (Tally, Vec<String>)> = BTreeMap::new();
    let index = |name: &str| Quantity::ALL.iter().position(|q| q.name() == name).expect("known quantity");
    for case in &file.cases {
        for path in [Path::Default, Path::Numeric] {
            let key = (index(&case.quantity), path);
            let (tally, open) = per_quantity.entry(key).or_default();
            let Some(found) = check(case, path, tally) else { continue };
            let label = format!(
                "{} [{path:?}] {} params {:?} inputs {:?}{}",
                case.quantity,
                case.family,
                case.params,
                case.inputs,
                if case.edge.is_empty() { String::new() } else { format!(" ({})", case.edge) }
            );
            let known = KNOWN_OPEN.iter().any(|(q, p, _)| *q == case.quantity && *p == path);
            for violation in found {
                if known {
                    open.push(format!("{label}: {violation}"));
                } else {
                    tally.violations.push(format!("{label}: {violation}"));
                }
            }
        }
    }
    // Every quantity is audited, on the default path with enough cases.
    let mut failures = Vec::new();
    for q in Quantity::ALL {
        if let Some((_, test)) = AUDITED_ELSEWHERE.iter().find(|(name, _)| *name == q.name()) {
            println!("{}: not drawn here; its mpmath references are checked by {test}", q.name());
            continue;
        }
        let n = per_quantity.get(&(index(q.name()), Path::Default)).map_or(0, |(t, _)| t.cases);
        let own = own_reference_cases(*q);
        if n == 0 && own >= 15 {
            println!("{}: not drawn here; {own} cases of its own reference files", q.name());
            continue;
        }
        if n < 15 {
            failures.push(format!("{}: only {n} audit cases", q.name()));
        }
    }
    println!(
        "{:<27} {:>7} {:>5} {:>9} {:>9} {:>9} {:>8} {:>6} {:>6} {:>6}",
        "quantity", "path", "cases", "max err", "median", "err/bound", "est.viol", "no-est", "fail", "open"
    );
    let mut open_all = Vec::new();
    for ((i, path), (tally, open)) in per_quantity.iter_mut() {
        if tally.cases == 0 {
            continue;
        }
        let name = Quantity::ALL[*i].name();
        let max = tally.errors.iter().copied().fold(0.0, f64::max);
        println!(
            "{:<27} {:>7} {:>5} {:>9.1e} {:>9.1e} {:>9.2} {:>8} {:>6} {:>6} {:>6}",
            name,
            format!("{path:?}").to_lowercase(),
            tally.cases,
            max,
            median(&mut tally.errors),
            tally.worst_ratio,
            tally.estimate_violations,
            tally.without_estimate,
            tally.violations.len(),
            open.len()
        );
        // Every result not a closed form carries an estimate (a root without one hides its
        // bracket and its conditioning).
        if tally.without_estimate > 0 {
            failures.push(format!(
                "{name} [{path:?}]: {} numeric results without an error estimate",
                tally.without_estimate
            ));
        }
        failures.append(&mut tally.violations);
        open_all.append(open);
    }
    for (q, p, reason) in KNOWN_OPEN {
        let still = open_all.iter().any(|v| v.starts_with(&format!("{q} [{p:?}]")));
        println!(
            "known open {q} [{p:?}]: {reason}{}",
            if still { "" } else { " (STALE: no violation left)" }
        );
    }
    for v in &open_all {
        println!("open: {v}");
    }
    assert!(failures.is_empty(), "{} audit violations:\n{}", failures.len(), failures.join("\n"));
}
