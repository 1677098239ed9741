//! Reading the reference data that `tools/reference/*.py` writes into `tests/data/`.
#![allow(dead_code)] // each test crate uses part of this module

use granshear::eval::{Inputs, Quantity};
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

/// The quantities with a reference file `tests/data/<prefix><quantity>.json`, in name order:
/// a new flow's generator writes its files there and the reference tests find them, with no
/// list to edit.
pub fn quantities_with_references(prefix: &str) -> Vec<Quantity> {
    let mut found: Vec<Quantity> = std::fs::read_dir(data_dir())
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().to_string()))
        .filter_map(|f| Some(f.strip_suffix(".json")?.strip_prefix(prefix)?.to_string()))
        .filter_map(|stem| match Quantity::from_name(&stem) {
            Ok(q) => Some(q),
            // Files of other kinds (special functions, μ(I), audits) have names of their own;
            // under a prefix every file must name a quantity.
            Err(_) if prefix.is_empty() => None,
            Err(e) => panic!("tests/data/{prefix}{stem}.json: {e}"),
        })
        .collect();
    found.sort_by_key(|q| q.name());
    found
}

/// Relative error, with an absolute floor for values that are exactly zero.
pub fn relative_error(got: f64, want: f64) -> f64 {
    if want == 0.0 {
        got.abs()
    } else {
        ((got - want) / want).abs()
    }
}

/// Values valid for every quantity at the default parameters.
pub fn valid_values(quantity: Quantity) -> Inputs {
    let plane_shear =
        [Quantity::PlanePressure, Quantity::PlaneShearRate, Quantity::PlaneFriction].contains(&quantity);
    // NGF's gravity shear: S/P = 0.5 > μs, a yield depth at 1.03 D in a 20 D layer.
    let ngf_gravity = quantity.name().starts_with("ngf-gravity-");
    let pick = |ngf: f64, other: f64| Some(if ngf_gravity { ngf } else { other });
    Inputs {
        theta: Some(0.45),
        z: pick(3.0, 1.0),
        // A glass-bead flow rule needs h above h_stop(0.45 rad) ≈ 2.7.
        h: pick(20.0, if quantity == Quantity::DataFlowRuleVelocity { 5.0 } else { 2.0 }),
        vs: Some(0.1),
        phi0: Some(0.55),
        s: pick(1.0, if plane_shear { 1.0 } else { 0.9 }),
        p: pick(2.0, 3.0),
        phi_w: Some(0.55),
        q: Some(10.0),
        phi_top: Some(0.52),
        inertial_number: Some(0.1),
        half_width: Some(2.5),
    }
}

/// The inputs `quantity` reads, at valid values (an input it does not read is refused).
///
/// Where the shared values are not valid for a quantity (a new flow's, say) and it has a
/// reference file of its own name, the inputs of that file's first case at the default
/// parameters are taken instead, so that a new flow's tests need no entry here.
pub fn valid_inputs(quantity: Quantity) -> Inputs {
    let all = valid_values(quantity);
    let mut inputs = Inputs::default();
    for &input in quantity.inputs() {
        *inputs.slot_mut(input) = all.get(input);
    }
    let params = Params::default();
    if granshear::eval::evaluate(quantity, &params, &inputs).is_err() {
        for prefix in ["", "numeric-"] {
            let stem = format!("{prefix}{}", quantity.name());
            if !data_dir().join(format!("{stem}.json")).exists() {
                continue;
            }
            if let Some(case) =
                load(&stem).cases.into_iter().find(|c| c.params == params && c.mu_loose.is_none())
            {
                return case.inputs;
            }
        }
    }
    inputs
}
