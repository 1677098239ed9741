//! The verification report: every row present, nothing expected to hold fails, and each
//! row's numbers, verdict and prose follow from the parameters it was computed under.
//!
//! The numbers the rows are compared with come from elsewhere: θmin, θmax and the exponent
//! of L ~ Q^{2/5} from their closed forms with `std`'s trigonometry, the heap-flux
//! coefficient from the mpmath data in `tests/data`, the small-h error from the public
//! `small_h_error`, μN(φm) from the closure's definition.

mod common;

use granshear::analytic::heap;
use granshear::flows::plate::small_h_error;
use granshear::report::verify::{self, Check, Status};
use granshear::Params;

fn checks() -> Vec<Check> {
    verify::run().expect("the report runs")
}

fn find<'a>(checks: &'a [Check], label: &str) -> &'a Check {
    checks.iter().find(|c| c.label == label).unwrap_or_else(|| panic!("no row {label}"))
}

/// The parameters of the example, `verify --mu 0.5 --dilatancy 3`.
fn example() -> Params {
    Params { mu: 0.5, dilatancy: 3.0, ..Params::default() }
}

/// The number that follows `key` in `text` (up to the next character that is not part of it).
fn number_after(text: &str, key: &str) -> f64 {
    let start = text.find(key).unwrap_or_else(|| panic!("no `{key}` in {text}")) + key.len();
    let digits: String = text[start..]
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | 'e' | '+'))
        .collect();
    digits.parse().unwrap_or_else(|e| panic!("`{digits}` after `{key}`: {e}"))
}

#[test]
fn nothing_expected_to_hold_fails() {
    for p in [Params::default(), example()] {
        let checks = verify::run_with(&p).expect("the report runs");
        let failed: Vec<String> =
            verify::failures(&checks).iter().map(|c| format!("{}: {}", c.label, c.status.text())).collect();
        assert!(failed.is_empty(), "{p:?}: {failed:?}");
    }
}

#[test]
fn run_is_run_with_the_defaults() {
    assert_eq!(checks(), verify::run_with(&Params::default()).expect("the report runs"));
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
        "μN(φm) = 0 expectation",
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
        "Fig. 8 φw/φM = 0.7",
        "angle range",
        "L ~ Q^(2/5)",
        "Bagnold region z/L ≲ 0.2",
        "exponential tail z/L ≳ 2",
        "Basilisk bagnold_periodic.c",
    ] {
        let row = find(&checks, label);
        assert!(!row.statement.is_empty() && !row.route.is_empty() && !row.computed.is_empty(), "{label}");
    }
    let table = verify::render_table(&checks);
    assert!(!table.to_lowercase().contains("not checked"));
    assert_eq!(table.lines().count(), checks.len() + 2);
}

/// The external row compares with Basilisk's printed six digits, whatever the paper's
/// parameters (μ(I) has its own): the same verdict under another parameter set.
#[test]
fn the_basilisk_row_holds_to_the_printed_digits_under_any_parameters() {
    for params in [Params::default(), example()] {
        let checks = verify::run_with(&params).unwrap();
        let row = find(&checks, "Basilisk bagnold_periodic.c");
        assert!(matches!(row.status, Status::Holds { tolerance } if tolerance <= 1e-5), "{:?}", row.status);
        assert!((number_after(&row.computed, "V(0) = ") - 2.06631).abs() <= 5e-6, "{}", row.computed);
    }
}

#[test]
fn equations_hold_to_their_measured_tolerance() {
    let checks = checks();
    // The Basilisk row compares with a number printed to six digits: it holds to the
    // printing (its own test above), not to 1e-9.
    for c in checks.iter().filter(|c| c.expected_to_hold && c.label != "Basilisk bagnold_periodic.c") {
        match c.status {
            Status::Holds { tolerance } => assert!(tolerance <= 1e-9, "{}: {tolerance:e}", c.label),
            _ => panic!("{} does not hold: {}", c.label, c.status.text()),
        }
    }
}

#[test]
fn the_angle_range_is_that_of_the_given_parameters() {
    for p in [Params::default(), example()] {
        let row = find(&verify::run_with(&p).expect("the report runs"), "angle range").clone();
        let (low, high) = (p.mu.atan().to_degrees(), (p.mu + 1.0 / p.dilatancy).atan().to_degrees());
        assert!((number_after(&row.computed, "θmin = ") - low).abs() < 1e-9, "{}", row.computed);
        assert!((number_after(&row.computed, "θmax = ") - high).abs() < 1e-9, "{}", row.computed);
        assert!(
            row.computed.contains(&format!("(μ = {}, μN/μT = {})", p.mu, p.dilatancy)),
            "{}",
            row.computed
        );
    }
}

#[test]
fn free_surface_rows_move_to_the_mid_angle_when_25_degrees_is_outside_the_range() {
    let p = example(); // θmin = atan 0.5 = 26.57° > 25°
    let middle = 0.5 * (p.mu.atan() + (p.mu + 1.0 / p.dilatancy).atan());
    let rows = verify::run_with(&p).expect("the report runs");
    for label in ["eq. dens", "eq. vheap", "eq. qsimp", "Bagnold region z/L ≲ 0.2"] {
        let computed = &find(&rows, label).computed;
        assert!((number_after(computed, "θ = ") - middle.to_degrees()).abs() < 1e-4, "{label}: {computed}");
        assert!(computed.contains("the middle of (θmin, θmax)"), "{label}: {computed}");
    }
    // At the defaults 25° is inside and no row mentions another angle.
    assert!(checks().iter().all(|c| !c.computed.contains("the middle of (θmin, θmax)")));
}

#[test]
fn mu_n_at_phi_m_is_evaluated() {
    // μN = (μN/μT) μT0 (Δ/(φM − φ))², so μN(φm) = (μN/μT) μT0.
    let p = Params { mu_t0: 2.0, dilatancy: 3.0, ..Params::default() };
    let row = find(&verify::run_with(&p).expect("the report runs"), "μN(φm) = 0 expectation").clone();
    assert!(row.computed.contains("μN(φm) = (μN/μT) μT(φm) = 3 × 2 = 6"), "{}", row.computed);
    assert_eq!(row.status, Status::Disagrees { paper: "μN(φm) = 0".into(), computed: "μN(φm) = 6".into() });
}

#[test]
fn the_printed_flux_coefficient_is_compared_with_1_4() {
    // mpmath (tests/data/heap-flux-coefficient.json, tools/reference/closed_forms.py): 3D and 2D sets.
    let data = common::load("heap-flux-coefficient");
    for case in data.cases.iter().filter(|c| c.set == "3d" || c.set == "2d") {
        let p = Params::new(
            case.params.phi_m,
            case.params.phi_max,
            case.params.f0,
            case.params.mu_t0,
            case.params.mu,
            case.params.dilatancy,
        )
        .expect("valid parameters");
        let row = find(&verify::run_with(&p).expect("the report runs"), "printed 1.4").clone();
        let want = case.value.expect("the coefficient exists");
        assert!(row.computed.contains(&format!("{want:.5} (series)")), "{}: {}", case.set, row.computed);
        let scaled = format!("φM × {want:.5} = {:.4}, which rounds to 1.4", p.phi_max * want);
        assert!(row.computed.contains(&scaled), "{}: {}", case.set, row.computed);
        assert!((want - 1.4).abs() > 0.05);
        assert_eq!(row.status, Status::Disagrees { paper: "1.4".into(), computed: format!("{want:.5}") });
    }
    // φm = 0.9, φM = 0.98: Γ(5/2) Li_{5/2}(Δ/φM)/Δ = 1.37664873283644256… (mpmath, 40 digits),
    // which prints as 1.4: the verdict flips.
    let p = Params { phi_m: 0.9, phi_max: 0.98, ..Params::default() };
    let checks = verify::run_with(&p).expect("the report runs");
    let row = find(&checks, "printed 1.4");
    assert!(row.computed.contains("1.37665 (series), which rounds to 1.4"), "{}", row.computed);
    assert_eq!(row.status, Status::Holds { tolerance: 0.1 });
    // The rows' fixed inputs outside this dense range are replaced, and the rows say so.
    let chute = &find(&checks, "eq. velochute").computed;
    assert!(chute.contains("(φw = 0.55 is outside (φm, φ*))"), "{chute}");
    let plane = &find(&checks, "P(S)").computed;
    assert!(plane.contains("(φ0 = 0.6 is outside (φm, φM))"), "{plane}");
}

#[test]
fn the_figure_8_wall_is_compared_with_phi_m() {
    // 0.7 φM = 0.455 < φm = 0.5 by default; with φm = 0.4 the wall is dense.
    let default = find(&checks(), "Fig. 8 φw/φM = 0.7").status.clone();
    assert!(
        matches!(default, Status::Disagrees { ref computed, .. } if computed == "φw = 0.4550 < φm = 0.5")
    );
    let p = Params { phi_m: 0.4, ..Params::default() };
    let row = find(&verify::run_with(&p).expect("the report runs"), "Fig. 8 φw/φM = 0.7").clone();
    assert!(matches!(row.status, Status::Holds { .. }), "{:?}", row.status);
    assert!(row.computed.contains("φw = 0.7 φM = 0.4550 > φm = 0.4"), "{}", row.computed);
}

#[test]
fn approximations_are_approximations_only_within_ten_percent() {
    for p in [Params::default(), example()] {
        let checks = verify::run_with(&p).expect("the report runs");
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
            match &row.status {
                Status::Approximation { max_error, .. } => {
                    assert!(*max_error <= 0.1, "{label}: {max_error}");
                    assert!(row.computed.contains("within"), "{label}: {}", row.computed);
                }
                Status::Disagrees { computed, .. } => {
                    let error = number_after(computed, "max error ");
                    assert!(error > 0.1 && computed.contains("above the 10 %"), "{label}: {computed}");
                }
                other => panic!("{label} is {other:?}"),
            }
        }
    }
}

#[test]
fn the_thickness_flux_exponent_follows_from_the_closed_forms() {
    // L ∝ 1/K and Q ∝ s^{1/2}/K^{5/2} (eqs. ltetha, qheap): d ln L/d ln Q = (−K′/K)/(s′/2s − 5K′/2K).
    for p in [Params::default(), example()] {
        let row = find(&verify::run_with(&p).expect("the report runs"), "L ~ Q^(2/5)").clone();
        let (low, high) = (heap::theta_min(&p).expect("θmin"), heap::theta_max(&p).expect("θmax"));
        let exponent = |fraction: f64| {
            let t: f64 = low + fraction * (high - low);
            let (k, dk) = (1.0 - p.dilatancy * (t.tan() - p.mu), -p.dilatancy / t.cos().powi(2));
            let (s, ds) = (t.sin() - p.mu * t.cos(), t.cos() + p.mu * t.sin());
            (-dk / k) / (ds / (2.0 * s) - 2.5 * dk / k)
        };
        for fraction in [0.25, 0.5, 0.9] {
            let printed = number_after(&row.computed, &format!("{:.1}%: ", 100.0 * fraction));
            assert!(
                (printed - exponent(fraction)).abs() <= 6e-4,
                "{fraction}: {printed} vs {}",
                exponent(fraction)
            );
        }
        // The largest deviation over the upper three quarters is at 25 %, and decides the verdict.
        let deviation = (exponent(0.25) - 0.4).abs() / 0.4;
        assert_eq!(matches!(row.status, Status::Approximation { .. }), deviation <= 0.1, "{deviation}");
    }
}

#[test]
fn the_small_h_order_is_measured() {
    let p = Params::default();
    let theta = 25f64.to_radians();
    let l = heap::Heap::new(&p, theta).expect("heap").thickness();
    let error = |ratio: f64| small_h_error(&p, theta, ratio * l, 0.0).expect("qsimp error");
    let fall = (error(0.2) / error(0.02)).abs();
    let row = find(&checks(), "eq. qsimp").clone();
    assert!(
        row.computed.contains(&format!("{fall:.1}-fold at Vs = 0 (order {:.2} in h/L)", fall.log10())),
        "{}",
        row.computed
    );
}

#[test]
fn the_cli_takes_the_parameters() {
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["verify", "--mu", "0.5", "--dilatancy", "3"])
        .output()
        .expect("granshear runs");
    let table = String::from_utf8(output.stdout).expect("UTF-8");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(table.contains("(μ = 0.5, μN/μT = 3)"), "{table}");
    let low = 0.5f64.atan().to_degrees();
    assert!((number_after(&table, "bounds: θmin = ") - low).abs() < 1e-9, "{table}");
    assert_eq!(table, verify::render_table(&verify::run_with(&example()).expect("the report runs")));
    // A parameter outside its range is an error (exit 2) with nothing on stdout.
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["verify", "--mu", "-1"])
        .output()
        .expect("granshear runs");
    assert_eq!(bad.status.code(), Some(2));
    assert!(bad.stdout.is_empty());
    // The report checks the paper's closure: a linear-friction closure is refused, not ignored.
    let loose = std::process::Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["verify", "--mu-loose", "0.3"])
        .output()
        .expect("granshear runs");
    assert_eq!(loose.status.code(), Some(2));
    assert!(loose.stdout.is_empty() && String::from_utf8_lossy(&loose.stderr).contains("--mu-loose"));
}

#[test]
fn the_report_is_deterministic() {
    assert_eq!(checks(), checks());
}
