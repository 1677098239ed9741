//! Reading the reference data that `tools/reference/*.py` writes into `tests/data/`.
#![allow(dead_code)] // each test crate uses part of this module

use granshear::eval::Inputs;
use granshear::Params;
use serde::Deserialize;
use std::path::PathBuf;

/// One reference case: a parameter set, inputs (radians for angles), and the value.
#[derive(Debug, Deserialize)]
pub struct Case {
    #[serde(default)]
    pub closure: Option<String>,
    #[serde(default)]
    pub mu_dense: Option<f64>,
    #[serde(default)]
    pub state: Option<String>,
    pub set: String,
    pub params: Params,
    pub inputs: Inputs,
    /// The exact value; null where the quantity does not exist (no localization).
    pub value: Option<f64>,
    #[serde(default)]
    pub note: String,
    /// Relative condition number Σ|x ∂ln f/∂x| over the inputs, where the generator gives it:
    /// the error that rounding the inputs alone would cause is about `condition`·ε.
    #[serde(default, alias = "cond")]
    pub condition: Option<f64>,
    /// μ(φm) of the linear-friction closure, for cases of that closure.
    #[serde(default)]
    pub mu_loose: Option<f64>,
}

#[derive(Debug, Deserialize)]
pub struct ReferenceFile {
    pub quantity: String,
    pub cases: Vec<Case>,
}

pub fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests").join("data")
}

/// The reference file of one quantity, `tests/data/<quantity>.json`.
pub fn load(quantity: &str) -> ReferenceFile {
    let path = data_dir().join(format!("{quantity}.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Relative error, with an absolute floor for values that are exactly zero.
pub fn relative_error(got: f64, want: f64) -> f64 {
    if want == 0.0 {
        got.abs()
    } else {
        ((got - want) / want).abs()
    }
}
