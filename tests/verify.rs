//! The verification report: every row present, nothing expected to hold fails, and the
//! known approximations and disagreements are reported as such.

use granshear::report::verify::{self, Check, Status};

fn checks() -> Vec<Check> {
    verify::run().expect("the report runs")
}

fn find<'a>(checks: &'a [Check], label: &str) -> &'a Check {
    checks.iter().find(|c| c.label == label).unwrap_or_else(|| panic!("no row {label}"))
}

#[test]
fn nothing_expected_to_hold_fails() {
    let checks = checks();
    let failed: Vec<String> =
        verify::failures(&checks).iter().map(|c| format!("{}: {}", c.label, c.status.text())).collect();
    assert!(failed.is_empty(), "{failed:?}");
}

#[test]
fn every_item_has_a_row() {
    let checks = checks();
    for label in [
        "eq. stress",
        "eq. tzz",
        "eq. txz",
        "eq. dens",
        "eq. velo",
        "eq. qheap",
        "eq. vheap",
        "eq. vprof",
        "eq. eq:FmuT",
        "eq. plog",
        "eq. ltetha",
        "eq. vsimpl",
        "printed 1.4",
        "eq. qplate",
        "eq. qsimp",
        "no-gravity shear rate",
        "P(S)",
        "S/P",
        "L0 and L",
        "mass conservation",
        "eq. velochute",
        "eq. denschute",
        "eq. eq:phic",
        "shear-layer width",
        "eq. eq:fit",
        "z*",
        "angle range",
        "L ~ Q^(2/5)",
        "Bagnold region z/L ≲ 0.2",
        "exponential tail z/L ≳ 2",
    ] {
        let row = find(&checks, label);
        assert!(!row.statement.is_empty() && !row.route.is_empty() && !row.computed.is_empty(), "{label}");
    }
    let table = verify::render_table(&checks);
    assert!(!table.to_lowercase().contains("not checked"));
    assert_eq!(table.lines().count(), checks.len() + 2);
}

#[test]
fn equations_hold_to_their_measured_tolerance() {
    let checks = checks();
    for c in checks.iter().filter(|c| c.expected_to_hold) {
        match c.status {
            Status::Holds { tolerance } => assert!(tolerance <= 1e-9, "{}: {tolerance:e}", c.label),
            _ => panic!("{} does not hold: {}", c.label, c.status.text()),
        }
    }
}

#[test]
fn known_approximations_and_disagreements_are_reported_as_such() {
    let checks = checks();
    match &find(&checks, "printed 1.4").status {
        Status::Disagrees { paper, computed } => {
            assert_eq!(paper, "1.4");
            assert!(computed.starts_with("2.1364"), "{computed}");
        }
        other => panic!("printed 1.4 is {other:?}"),
    }
    for label in ["μN(φm) = 0 expectation", "Fig. 8 φw/φM = 0.7"] {
        assert!(matches!(find(&checks, label).status, Status::Disagrees { .. }), "{label}");
    }
    for label in [
        "eq. vsimpl",
        "eq. qsimp",
        "eq. eq:fit",
        "L ~ Q^(2/5)",
        "Bagnold region z/L ≲ 0.2",
        "exponential tail z/L ≳ 2",
    ] {
        let row = find(&checks, label);
        assert!(!row.expected_to_hold, "{label}");
        match row.status {
            Status::Approximation { max_error, .. } => {
                assert!(max_error > 1e-3 && max_error < 0.5, "{label}")
            }
            ref other => panic!("{label} is {other:?}"),
        }
    }
    // The L ~ Q^{2/5} exponent reaches 2/5 only near θmax, 0 near θmin.
    let scaling = &find(&checks, "L ~ Q^(2/5)").computed;
    assert!(scaling.contains("1.0%: 0.0") && scaling.contains("0.400"), "{scaling}");
}

#[test]
fn the_report_is_deterministic() {
    assert_eq!(checks(), checks());
}
