//! The CLI: JSON shape, exit codes, nothing on stdout on error, unused inputs refused,
//! quiet closed pipes, one-line write failures, shortest round-trip numbers.

use std::process::{Command, Output, Stdio};

fn granshear(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_granshear")).args(args).output().expect("the binary runs")
}

#[test]
fn eval_json_has_the_documented_fields() {
    let out = granshear(&["eval", "heap-thickness", "--theta", "25", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["quantity", "value", "inputs", "method", "error_estimate"] {
        assert!(v.get(key).is_some(), "missing {key}: {v}");
    }
    assert_eq!(v["quantity"], "heap-thickness");
    assert_eq!(v["inputs"]["theta"], 25.0);
    assert_eq!(v["unit"], "D");
    assert_eq!(v["closure"], serde_json::json!({"kind": "paper"}));
    assert!(v["value"].as_f64().unwrap() > 1.0 / 0.65);
}

#[test]
fn eval_plain_prints_the_value_alone() {
    let out = granshear(&["eval", "theta-min"]);
    assert!(out.status.success());
    let value: f64 = String::from_utf8(out.stdout).unwrap().trim().parse().unwrap();
    assert!((value - 0.36f64.atan().to_degrees()).abs() < 1e-12);
}

#[test]
fn invalid_angle_exits_2_naming_theta_and_the_range() {
    let out = granshear(&["eval", "heap-thickness", "--theta", "40"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("theta") && err.contains("19.798876°") && err.contains("29.802613°"), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}

#[test]
fn bad_usage_exits_2() {
    for args in [
        &["eval", "no-such-quantity"][..],
        &["eval", "heap-phi", "--theta", "25"],
        &["eval", "heap-phi", "--theta", "abc", "--z", "1"],
        &["eval", "theta-min", "--phi-m", "0.7"],
    ] {
        let out = granshear(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

#[test]
fn verify_prints_the_table_and_succeeds() {
    let out = granshear(&["verify"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.starts_with("| statement | we computed | status |"));
    assert!(text.contains("disagrees: paper says 1.4"));
}

#[test]
fn eval_repeat_adds_seconds_per_call_and_keeps_the_value() {
    let once = granshear(&["eval", "heap-flux", "--theta", "25", "--json"]);
    let out = granshear(&["eval", "heap-flux", "--theta", "25", "--json", "--repeat", "1000"]);
    assert!(out.status.success());
    let (a, b): (serde_json::Value, serde_json::Value) =
        (serde_json::from_slice(&once.stdout).unwrap(), serde_json::from_slice(&out.stdout).unwrap());
    assert_eq!(a["value"], b["value"]);
    assert!(a.get("seconds_per_call").is_none());
    assert_eq!(b["repeat"], 1000);
    let t = b["seconds_per_call"].as_f64().unwrap();
    assert!(t > 0.0 && t < 1.0, "{t}");
    assert_eq!(granshear(&["eval", "heap-flux", "--theta", "25", "--repeat", "0"]).status.code(), Some(2));
    // Timing without a place to report it is refused, not silently done.
    let plain = granshear(&["eval", "heap-flux", "--theta", "25", "--repeat", "10"]);
    assert_eq!(plain.status.code(), Some(2));
    assert!(plain.stdout.is_empty());
}

fn stderr_of(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).to_string()
}

/// Exit 2, nothing on stdout, one line on stderr of at most 200 characters containing `needle`.
fn assert_one_line_error(args: &[&str], needle: &str) {
    let out = granshear(args);
    let err = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.trim_end().chars().count() <= 200, "{args:?}: {} chars: {err}", err.chars().count());
    assert!(err.contains(needle), "{args:?}: {err} should contain {needle}");
}

#[test]
fn unused_inputs_are_refused_by_name() {
    assert_one_line_error(&["eval", "heap-thickness", "--theta", "25", "--p", "3", "--z", "9"], " p");
    assert_one_line_error(&["eval", "theta-min", "--h", "3"], "h");
    assert_one_line_error(&["profile", "heap", "--theta", "25", "--h", "3"], "h");
    assert_one_line_error(
        &["profile", "gravity", "--h", "10", "--phi0", "0.6", "--s", "2", "--depth", "2"],
        "depth",
    );
    // No profile reads z: the flag is not offered at all.
    let out = granshear(&["profile", "heap", "--z", "1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
}

#[test]
fn a_negative_infinity_is_a_value_named_in_the_error() {
    assert_one_line_error(&["eval", "heap-thickness", "--theta", "-inf"], "theta = -inf");
    assert_one_line_error(&["eval", "plane-pressure", "--phi0", "0.55", "--s", "-inf"], "s = -inf");
}

#[test]
fn an_unknown_quantity_is_one_short_line_with_suggestions() {
    assert_one_line_error(&["eval", "heap-thicknes"], "heap-thickness");
    assert_one_line_error(&["eval", &"x".repeat(300)], "granshear quantities");
}

#[test]
fn a_non_finite_value_is_an_error_naming_the_quantity() {
    // The library refuses the overflow itself (a typed Error::Overflow naming its cause);
    // the CLI's own non-finite guard stays behind it for anything that slips through.
    let args = ["eval", "heap-flux", "--theta", "25", "--f0", "1e308"];
    assert_one_line_error(&args, "overflow: heap-flux");
    assert_one_line_error(&args, "f0");
}

#[test]
fn a_closed_pipe_ends_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["profile", "heap", "--theta", "25", "--points", "100000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut first = [0u8; 16];
    std::io::Read::read_exact(&mut stdout, &mut first).unwrap();
    drop(stdout); // the reader goes away, as `| head -1` does
    let out = child.wait_with_output().unwrap();
    assert!(matches!(out.status.code(), Some(0 | 141)), "{:?}", out.status);
    assert!(out.stderr.is_empty(), "{}", stderr_of(&out));
    assert_eq!(&first, b"z,phi,gap,veloci");
}

#[test]
fn a_failed_write_is_one_line_and_a_non_zero_exit() {
    let full = std::fs::File::options().write(true).open("/dev/full").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["eval", "heap-flux", "--theta", "25"])
        .stdout(full)
        .output()
        .unwrap();
    let err = stderr_of(&out);
    assert!(!out.status.success() && out.status.code() != Some(101), "{:?}", out.status);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("cannot write"), "{err}");
}

#[test]
fn numbers_are_printed_in_shortest_round_trip_form_with_an_exponent_when_shorter() {
    let out = granshear(&["profile", "heap", "--theta", "25", "--points", "3", "--depth", "200"]);
    assert!(out.status.success(), "{}", stderr_of(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    let last = text.lines().last().unwrap();
    let gap: &str = last.split(',').nth(2).unwrap();
    assert!(gap.contains('e') && gap.len() < 30, "{last}");
    for cell in text.lines().skip(1).flat_map(|l| l.split(',')) {
        let x: f64 = cell.parse().unwrap();
        assert!(x.is_finite());
        let (plain, exponent) = (format!("{x}"), format!("{x:e}"));
        assert_eq!(cell.len(), plain.len().min(exponent.len()), "{cell}");
    }
}

#[test]
fn the_closure_flag_selects_the_linear_friction_closure() {
    let args = ["eval", "heap-flux", "--theta", "25", "--json"];
    let paper = granshear(&[&args[..], &["--closure", "paper"]].concat());
    let by_flag = granshear(&[&args[..], &["--closure", "linear-friction", "--mu-loose", "0.3"]].concat());
    let alone = granshear(&[&args[..], &["--mu-loose", "0.3"]].concat());
    let (paper, by_flag, alone): (serde_json::Value, serde_json::Value, serde_json::Value) = (
        serde_json::from_slice(&paper.stdout).unwrap(),
        serde_json::from_slice(&by_flag.stdout).unwrap(),
        serde_json::from_slice(&alone.stdout).unwrap(),
    );
    assert_eq!(by_flag["value"], alone["value"]);
    assert_ne!(by_flag["value"], paper["value"]);
    assert_eq!(
        by_flag["closure"],
        serde_json::json!({"kind": "linear-friction", "mu_loose": 0.3, "mu_dense": 0.36})
    );
    // The request layer's words, which name the inputs by their code names.
    assert_one_line_error(
        &["eval", "heap-flux", "--theta", "25", "--closure", "linear-friction"],
        "the linear-friction closure needs the input mu_loose",
    );
    assert_one_line_error(
        &["eval", "heap-flux", "--theta", "25", "--closure", "paper", "--mu-loose", "0.3"],
        "mu_loose is a parameter of the linear-friction closure",
    );
}

#[test]
fn json_units_are_the_quantities_own() {
    for (args, unit) in [
        (&["eval", "theta-max", "--json"][..], "deg"),
        (&["eval", "heap-flux", "--theta", "25", "--json"], "D√(gD)"),
        (&["eval", "heap-surface-velocity", "--theta", "25", "--json"], "√(gD)"),
        (&["eval", "plane-pressure", "--phi0", "0.55", "--s", "1", "--json"], "ρgD"),
        (&["eval", "plane-shear-rate", "--phi0", "0.55", "--s", "1", "--json"], "√(g/D)"),
        (&["eval", "heap-phi", "--theta", "25", "--z", "1", "--json"], "1"),
    ] {
        let out = granshear(args);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["unit"], unit, "{args:?}");
    }
}

#[test]
fn profile_json_is_equal_length_columns_and_meta() {
    let out = granshear(&[
        "profile", "gravity", "--h", "10", "--phi0", "0.6", "--s", "2", "--points", "17", "--format", "json",
    ]);
    assert!(out.status.success(), "{}", stderr_of(&out));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let columns = doc["columns"].as_object().unwrap();
    let names: Vec<&str> = columns.keys().map(String::as_str).collect();
    assert_eq!(names, ["z", "phi", "gap", "velocity", "tau_xz", "tau_zz"]);
    assert!(columns.values().all(|c| c.as_array().unwrap().len() == 17), "{doc}");
    let meta = &doc["meta"];
    for key in ["method", "velocity_error", "evaluations", "warnings", "params", "inputs", "closure", "flow"]
    {
        assert!(meta.get(key).is_some(), "meta lacks {key}: {meta}");
    }
    assert_eq!(meta["flow"], "gravity");
    assert_eq!(meta["inputs"], serde_json::json!({"h": 10.0, "phi0": 0.6, "s": 2.0}));
    assert_eq!(meta["closure"]["kind"], "paper");
}

/// The value `args` print on stdout, which must succeed.
fn value_of(args: &[&str]) -> f64 {
    let out = granshear(args);
    assert!(out.status.success(), "{args:?}: {}", stderr_of(&out));
    String::from_utf8(out.stdout).unwrap().trim().parse().unwrap()
}

#[test]
fn mu_i_plate_surface_velocity_matches_basilisk_bagnold_periodic() {
    // External reference: Basilisk's bagnold_periodic.c prints the analytic surface velocity
    // 2.06631 √(gh) for μs = 0.38, Δμ = 0.26, I0 = 0.3, α = 0.43 rad, d/h = 0.04, bulk
    // fraction 1; h = 25 D gives 2.06631·5 √(gD), known to the 6 digits printed.
    let v = value_of(&[
        "eval",
        "mui-plate-surface-velocity",
        "--theta",
        "24.6371851906",
        "--h",
        "25",
        "--mu-s",
        "0.38",
        "--mu-2",
        "0.64",
        "--i0",
        "0.3",
        "--phi",
        "1",
    ]);
    assert!((v / 5.0 - 2.06631).abs() < 0.5e-5, "{v}");
}

#[test]
fn mu_i_chute_plug_half_width_is_mu_s_p_over_phi() {
    let v =
        value_of(&["eval", "mui-chute-plug-half-width", "--p", "10", "--half-width", "8", "--phi", "0.5"]);
    let mu_s = 20.9f64.to_radians().tan();
    assert!((v - mu_s * 10.0 / 0.5).abs() < 1e-13, "{v}");
}

#[test]
fn mu_i_heap_has_no_stationary_state_exit_2() {
    let out = granshear(&["eval", "mui-heap-surface-velocity", "--theta", "25"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(stderr_of(&out).contains("mu(I) has no stationary state on a heap"), "{}", stderr_of(&out));
    assert_eq!(value_of(&["eval", "mui-heap-surface-velocity", "--theta", "15"]), 0.0);
}

#[test]
fn parameters_of_the_other_model_are_refused() {
    for args in [
        &["eval", "mui-plate-flux", "--theta", "25", "--h", "10", "--dilatancy", "4"][..],
        &["eval", "heap-flux", "--theta", "25", "--i0", "0.3"][..],
        &["eval", "data-h-stop", "--theta", "25", "--mu", "0.4"][..],
    ] {
        let out = granshear(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(stderr_of(&out).contains("does not use the input"), "{args:?}: {}", stderr_of(&out));
    }
}

#[test]
fn plane_effective_friction_at_vanishing_inertia_is_mu_for_either_closure() {
    // At I = 0 the state is static: μ_eff = μ(φ0), the paper's μ = 0.36 at every φ, and
    // for linear friction μ(φ0) between --mu-loose and --mu.
    let paper = value_of(&["eval", "plane-effective-friction", "--inertial-number", "0", "--p", "2"]);
    assert!((paper - 0.36).abs() < 1e-15, "{paper}");
    let args = ["eval", "plane-effective-friction", "--inertial-number", "0", "--p", "2"];
    let linear = value_of(&[&args[..], &["--closure", "linear-friction", "--mu-loose", "0.3"]].concat());
    assert!(linear > 0.3 && linear < 0.36, "{linear}");
    let i_max = value_of(&["eval", "plane-max-inertial-number", "--p", "2"]);
    assert!((i_max - 1.0 / 4.7f64.sqrt()).abs() < 1e-15, "{i_max}");
}

#[test]
fn data_h_stop_reproduces_the_printed_table() {
    // Forterre & Pouliquen 2003's fit, as of Forterre & Pouliquen's law: h_stop(26°) ≈ 2.43 D.
    let v = value_of(&["eval", "data-h-stop", "--theta", "26"]);
    assert!((v - 2.43).abs() < 0.005, "{v}");
}

/// The μ(I) profiles: the Bagnold V(z) and the chute's relative velocity from their own
/// formulas (recomputed here), no gap column, μ(I)'s parameters in the metadata and no
/// closure; the paper's parameters and a closure refused.
#[test]
fn mu_i_profiles_follow_their_closed_forms_and_refuse_the_paper_parameters() {
    let out = granshear(&["profile", "mui-plate", "--theta", "25", "--h", "10", "--points", "11"]);
    assert!(out.status.success(), "{}", stderr_of(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("z,phi,velocity,tau_xz,tau_zz"));
    let (mu_s, mu_2, i0, phi) = (20.9f64.to_radians().tan(), 32.76f64.to_radians().tan(), 0.279, 0.6);
    let theta = 25f64.to_radians();
    let i_theta = i0 * (theta.tan() - mu_s) / (mu_2 - theta.tan());
    for line in lines {
        let row: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let (z, v) = (row[0], row[2]);
        let bagnold = 2.0 / 3.0 * i_theta * (phi * theta.cos()).sqrt() * (10f64.powf(1.5) - z.powf(1.5));
        assert!((v - bagnold).abs() <= 1e-14 * (1.0 + bagnold), "z = {z}: {v} vs {bagnold}");
        assert!((row[3] - phi * z * theta.sin()).abs() <= 1e-15 * (1.0 + z));
    }
    let out = granshear(&[
        "profile",
        "mui-chute",
        "--p",
        "4",
        "--half-width",
        "3",
        "--points",
        "31",
        "--format",
        "json",
    ]);
    assert!(out.status.success(), "{}", stderr_of(&out));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(doc["columns"].get("gap").is_none());
    assert_eq!(doc["meta"]["params"]["i0"], 0.279);
    assert!(doc["meta"]["closure"].is_null());
    let (x, v) = (doc["columns"]["z"].as_array().unwrap(), doc["columns"]["velocity"].as_array().unwrap());
    let plug_edge = mu_s * 4.0 / phi;
    for (x, v) in x.iter().zip(v) {
        let (x, v) = (x.as_f64().unwrap(), v.as_f64().unwrap());
        if x <= plug_edge {
            assert!((v - 1.0).abs() < 1e-14, "the plug moves as a block: x = {x}, {v}");
        }
    }
    assert_eq!(v.last().unwrap().as_f64(), Some(0.0));
    assert_one_line_error(&["profile", "mui-chute", "--p", "4", "--half-width", "3", "--mu", "0.3"], "mu");
    assert_one_line_error(
        &["profile", "mui-plate", "--theta", "25", "--h", "10", "--mu-loose", "0.3"],
        "closure",
    );
    assert_one_line_error(&["profile", "heap", "--theta", "25", "--mu-s", "0.3"], "mu_s");
    assert_one_line_error(&["profile", "mui-chute", "--p", "4", "--half-width", "30"], "half_width");
}
