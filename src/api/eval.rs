//! One quantity by name: the request `granshear eval`, `granshear.eval` and
//! `GET /api/eval` make, and its outcome, whose JSON is what `eval --json` prints.
//!
//! The work is split in two so that a client timing the evaluation (`eval --repeat`) or
//! evaluating many elements (the Python batch) resolves names and builds options once:
//! [`PreparedEval::new`] checks everything that does not depend on the numbers' effect on
//! the model (the name, the other model's parameters, the closure, the parameters), then
//! [`PreparedEval::evaluate`] is the library's [`evaluate_with`] and
//! [`PreparedEval::outcome`] turns its [`Evaluation`] into an [`EvalOutcome`]. Tested by
//! the doctests, `tests/api.rs` and `tests/cli.rs`.

use super::meta::{ClosureMeta, ModelParams, SCHEMA_VERSION};
use super::settings::Settings;
use crate::error::{Error, Result};
use crate::eval::evaluate_with;
use crate::eval::{Evaluation, Quantity};
use crate::eval::{Options, Rheology};
use crate::model::inputs::Inputs;
use crate::model::Params;
use serde::Serialize;

/// A quantity request, checked and ready to evaluate.
///
/// ```
/// use granshear::api::{PreparedEval, Settings};
/// let request = PreparedEval::new("heap-flux", &Settings::new().with("theta", 25.0)?)?;
/// let evaluation = request.evaluate()?;
/// let outcome = request.outcome(evaluation)?;
/// assert_eq!((outcome.quantity, outcome.unit), ("heap-flux", "D√(gD)"));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct PreparedEval {
    /// The quantity.
    pub quantity: Quantity,
    /// The paper's parameters, validated.
    pub params: Params,
    /// Method, closure and μ(I) parameters.
    pub options: Options,
    /// The inputs in the library's units (radians).
    pub inputs: Inputs,
    given: Inputs,
}

impl PreparedEval {
    /// Checks the request: the quantity's name, the parameters of the other model (refused),
    /// both parameter sets and the closure.
    pub fn new(quantity: &str, settings: &Settings) -> Result<PreparedEval> {
        let quantity = Quantity::from_name(quantity)?;
        settings.refuse_other_model(quantity.name(), quantity.rheology(), quantity.flow().name)?;
        Ok(PreparedEval {
            quantity,
            params: settings.params()?,
            options: settings.options()?,
            inputs: settings.library_inputs(),
            given: settings.given_inputs(),
        })
    }

    /// The library's evaluation ([`evaluate_with`]), in the library's units.
    pub fn evaluate(&self) -> Result<Evaluation> {
        evaluate_with(self.quantity, &self.params, &self.inputs, &self.options)
    }

    /// The outcome of an evaluation: the value and its estimate in the clients' units
    /// (degrees for angles), refused if not finite, with the request's meta.
    pub fn outcome(&self, evaluation: Evaluation) -> Result<EvalOutcome> {
        let q = self.quantity;
        let to_client = |v: f64| if q.is_angle() { v.to_degrees() } else { v };
        let value = evaluation.value.map(to_client);
        if let Some(v) = value.filter(|v| !v.is_finite()) {
            return Err(Error::NotFiniteResult { what: q.name().to_string(), value: v });
        }
        let error_estimate = evaluation.error_estimate.map(to_client);
        if let Some(e) = error_estimate.filter(|e| !e.is_finite()) {
            return Err(Error::NotFiniteResult {
                what: format!("the error estimate of {}", q.name()),
                value: e,
            });
        }
        let rheology = q.rheology();
        Ok(EvalOutcome {
            quantity: q.name(),
            value,
            unit: q.unit().cli(),
            inputs: self.given,
            params: ModelParams::of(rheology, &self.params, &self.options),
            closure: match rheology {
                Rheology::Paper => Some(ClosureMeta::of(&self.options.closure, &self.params)),
                _ => None,
            },
            method: evaluation.method,
            error_estimate,
            warnings: evaluation.warnings,
            schema_version: SCHEMA_VERSION,
        })
    }
}

/// What an evaluation gives a client; serialised, it is `granshear eval --json`.
///
/// ```
/// use granshear::api::{eval, Settings};
/// let outcome = eval("theta-min", &Settings::new().with("mu", 0.4)?)?;
/// assert!((outcome.value.unwrap() - 0.4f64.atan().to_degrees()).abs() < 1e-12);
/// assert_eq!(outcome.unit, "deg");
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvalOutcome {
    /// The quantity's name.
    pub quantity: &'static str,
    /// The value in the clients' units (degrees for angles); `None` (JSON `null`) where the
    /// quantity does not exist at these inputs (no localization depth without localization).
    pub value: Option<f64>,
    /// Its unit as the CLI prints it (`D`, `√(gD)`, `deg`, `1`, …).
    pub unit: &'static str,
    /// The inputs given, in the clients' units.
    pub inputs: Inputs,
    /// The parameters of the quantity's model (all of them, defaults included).
    pub params: ModelParams,
    /// The closure of the paper's model; `None` (JSON `null`) for another model.
    pub closure: Option<ClosureMeta>,
    /// How it was computed.
    pub method: &'static str,
    /// An estimate of the absolute error where the method gives one.
    pub error_estimate: Option<f64>,
    /// Validity warnings.
    pub warnings: Vec<String>,
    /// The version of this JSON schema ([`SCHEMA_VERSION`]).
    pub schema_version: u32,
}

/// Evaluates the quantity named `quantity` under `settings` ([`PreparedEval`] in one call).
pub fn eval(quantity: &str, settings: &Settings) -> Result<EvalOutcome> {
    let request = PreparedEval::new(quantity, settings)?;
    let evaluation = request.evaluate()?;
    request.outcome(evaluation)
}
