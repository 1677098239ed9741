//! Shared by the benches that write reports: the mpmath references and criterion's results.
#![allow(dead_code)] // each bench uses part of this module

use std::path::{Path, PathBuf};

/// Every case of `tests/data/<quantity>.json`.
pub fn cases(quantity: &str) -> Vec<serde_json::Value> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(format!("{quantity}.json"));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    v["cases"].as_array().unwrap().clone()
}

/// The first case of `tests/data/<quantity>.json` that `pick` accepts.
pub fn reference(quantity: &str, pick: impl Fn(&serde_json::Value) -> bool) -> serde_json::Value {
    cases(quantity).into_iter().find(|c| pick(c)).unwrap()
}

/// A time in seconds with the unit a reader expects.
pub fn human(seconds: f64) -> String {
    match seconds {
        t if t < 1e-6 => format!("{:.0} ns", t * 1e9),
        t if t < 1e-3 => format!("{:.2} µs", t * 1e6),
        t if t < 1.0 => format!("{:.2} ms", t * 1e3),
        t => format!("{t:.2} s"),
    }
}

/// Criterion's median time in seconds of the benchmark `group/function[/setting]`, read
/// from its estimates file under the target directory.
pub fn median_seconds(id: &str) -> f64 {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    let path = target.join("criterion").join(id).join("new/estimates.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["median"]["point_estimate"].as_f64().unwrap() * 1e-9
}

/// `reports/` of the crate, created if missing.
pub fn reports_dir() -> PathBuf {
    let reports = Path::new(env!("CARGO_MANIFEST_DIR")).join("reports");
    std::fs::create_dir_all(&reports).unwrap();
    reports
}
