//! Shared by the benches that write reports: the mpmath references and criterion's results.
#![allow(dead_code)] // each bench uses part of this module

use criterion::Criterion;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Criterion as the target and peer benches run it: 300 ms warm-up, 20 samples over 1 s.
pub fn criterion() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .sample_size(20)
        .configure_from_args()
}

fn input(case: &serde_json::Value, key: &str) -> f64 {
    case["inputs"][key].as_f64().unwrap()
}

fn value(case: &serde_json::Value) -> f64 {
    case["value"].as_f64().unwrap()
}

/// The heap every bench times, 3D set at f = 0.5 of (θmin, θmax): (θ, V(0), Q) from mpmath.
pub fn heap_case() -> (f64, f64, f64) {
    let flux = reference("heap-flux", |c| c["set"] == "3d" && c["note"] == "f=0.5");
    let v0 = reference("heap-surface-velocity", |c| c["set"] == "3d" && c["inputs"] == flux["inputs"]);
    (input(&flux, "theta"), value(&v0), value(&flux))
}

/// The localized gravity layer every bench times, 3D set, h = 60: ((h, φ0(0), S), φ(0)).
pub fn localized_case() -> ((f64, f64, f64), f64) {
    let loc = reference("gravity-layer-localized", |c| c["set"] == "3d" && c["inputs"]["h"] == 60.0);
    ((input(&loc, "h"), input(&loc, "phi0"), input(&loc, "s")), value(&loc))
}

/// A 10⁴-depth heap profile grid (3D set, f = 0.7): even from 0 to the deepest of the
/// seven mpmath depths, with those depths merged in.
pub struct ProfileReference {
    pub theta: f64,
    pub depths: Vec<f64>,
    /// (depth, V) of the mpmath cases.
    pub cases: Vec<(f64, f64)>,
}

impl ProfileReference {
    pub fn load() -> Self {
        let picked: Vec<serde_json::Value> = cases("numeric-heap-velocity")
            .into_iter()
            .filter(|c| c["set"] == "3d" && c["note"].as_str().unwrap().starts_with("f=0.7,"))
            .collect();
        let cases: Vec<(f64, f64)> = picked.iter().map(|c| (input(c, "z"), value(c))).collect();
        let deepest = cases.iter().map(|c| c.0).fold(0.0, f64::max);
        let even = 10_000 - cases.len();
        let mut depths: Vec<f64> = (0..even)
            .map(|i| deepest * i as f64 / (even - 1) as f64)
            .chain(cases.iter().map(|c| c.0))
            .collect();
        depths.sort_by(f64::total_cmp);
        ProfileReference { theta: input(&picked[0], "theta"), depths, cases }
    }

    /// The deepest mpmath depth.
    pub fn deepest(&self) -> f64 {
        self.cases.iter().map(|c| c.0).fold(0.0, f64::max)
    }

    /// The largest relative error of a profile's V (on `depths`) at the mpmath depths.
    pub fn worst_error(&self, velocity: &[f64]) -> f64 {
        self.cases
            .iter()
            .map(|&(z, want)| {
                let i = self.depths.iter().position(|&d| d == z).unwrap();
                ((velocity[i] - want) / want).abs()
            })
            .fold(0.0, f64::max)
    }
}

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
