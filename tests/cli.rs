//! The CLI: JSON shape, exit codes, and nothing on stdout on error.

use std::process::{Command, Output};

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
}
