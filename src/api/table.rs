//! The quantity table and each input's valid range at given parameters: what
//! `granshear quantities --json`, `granshear.quantities()`, `GET /api/quantities` and
//! `GET /api/ranges` give.
//!
//! Why: the Python package named 44 units `dimensionless` where the CLI printed D, √(gD),
//! D√(gD), …; one table read by every client cannot disagree. The ranges are for sliders
//! and for a first check: the flows' own constructors stay the authority (a value inside a
//! range here can still be refused, with a message, where the range depends on another
//! input). Tested by the doctests and `tests/api.rs`.

use super::meta::SCHEMA_VERSION;
use super::settings::Settings;
use crate::analytic::glass_beads::GlassBeads;
use crate::error::{Error, Result};
use crate::eval::evaluate_with;
use crate::eval::Quantity;
use crate::eval::{Options, Rheology};
use crate::model::inputs::{Input, Inputs};
use crate::profile::Flow;
use serde::Serialize;

/// The name of a model, as the JSON's `model` field spells it.
///
/// ```
/// use granshear::{api::model_name, eval::Rheology};
/// assert_eq!(model_name(Rheology::MuI), "mu(I)");
/// ```
pub fn model_name(rheology: Rheology) -> &'static str {
    match rheology {
        Rheology::Paper => "paper",
        Rheology::MuI => "mu(I)",
        Rheology::Ngf => "ngf",
        _ => "data",
    }
}

/// One row of the quantity table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QuantityRow {
    /// The quantity's name.
    pub name: &'static str,
    /// The flow that computes it.
    pub flow: &'static str,
    /// Its model: `paper`, `mu(I)`, `ngf` or `data`.
    pub model: &'static str,
    /// The code names of the inputs it needs.
    pub inputs: Vec<&'static str>,
    /// Its unit as the CLI prints it.
    pub unit: &'static str,
    /// One line saying what it is.
    pub summary: &'static str,
    /// Whether a closed form gives it.
    pub closed_form: bool,
    /// Whether the general path gives it (for any closure).
    pub general_path: bool,
}

/// Every quantity, in the table's order.
///
/// ```
/// let rows = granshear::api::quantities();
/// let flux = rows.iter().find(|r| r.name == "heap-flux").unwrap();
/// assert_eq!((flux.unit, flux.flow, flux.closed_form, flux.general_path), ("D√(gD)", "heap", true, true));
/// ```
pub fn quantities() -> Vec<QuantityRow> {
    Quantity::ALL
        .iter()
        .map(|&q| QuantityRow {
            name: q.name(),
            flow: q.flow().name,
            model: model_name(q.rheology()),
            inputs: q.inputs().iter().map(|i| i.name()).collect(),
            unit: q.unit().cli(),
            summary: q.summary(),
            closed_form: q.has_closed_form(),
            general_path: q.has_general_path(),
        })
        .collect()
}

/// The quantity table as one JSON-ready object: `{"schema_version": 1, "quantities": […]}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QuantityTable {
    /// The version of this JSON schema.
    pub schema_version: u32,
    /// The rows.
    pub quantities: Vec<QuantityRow>,
}

/// [`quantities`] with its schema version.
pub fn quantity_table() -> QuantityTable {
    QuantityTable { schema_version: SCHEMA_VERSION, quantities: quantities() }
}

/// One input's valid range at given parameters, in the clients' units (degrees for θ).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputRange {
    /// The input's code name.
    pub name: &'static str,
    /// Its symbol.
    pub symbol: &'static str,
    /// Its unit as the CLI prints it.
    pub unit: &'static str,
    /// The lower bound (`None` for −∞).
    pub low: Option<f64>,
    /// The upper bound (`None` for +∞).
    pub high: Option<f64>,
    /// Whether the lower bound is excluded.
    pub low_open: bool,
    /// Whether the upper bound is excluded.
    pub high_open: bool,
    /// The range as the input table writes it.
    pub text: &'static str,
}

/// The ranges of what `target` (a quantity or a flow with a profile) reads, at `settings`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ranges {
    /// The quantity or flow.
    pub target: String,
    /// Its model.
    pub model: &'static str,
    /// One range per input it reads, in the input table's order.
    pub inputs: Vec<InputRange>,
    /// The version of this JSON schema.
    pub schema_version: u32,
}

/// The valid range of every input `target` reads — a quantity's name or a profile's flow —
/// under the parameters and closure of `settings` (θ in degrees).
///
/// ```
/// use granshear::api::{ranges, Settings};
/// let r = ranges("heap", &Settings::new().with("mu", 0.4)?)?;
/// let theta = &r.inputs[0];
/// assert_eq!(theta.name, "theta");
/// assert!((theta.low.unwrap() - 0.4f64.atan().to_degrees()).abs() < 1e-12);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn ranges(target: &str, settings: &Settings) -> Result<Ranges> {
    let (flow, rheology, reads): (&str, Rheology, Vec<Input>) = match Quantity::from_name(target) {
        Ok(q) => (q.flow().name, q.rheology(), q.inputs().to_vec()),
        Err(_) => match Flow::from_name(target) {
            Ok(flow) => (flow.name(), flow.rheology(), flow.inputs().to_vec()),
            Err(_) => {
                return Err(Error::Unavailable {
                    quantity: target.to_string(),
                    reason: "neither a quantity (`granshear quantities`) nor a flow with a profile".into(),
                })
            }
        },
    };
    settings.refuse_other_model(target, rheology, flow)?;
    let params = settings.params()?;
    let options = settings.options()?;
    let inputs = reads
        .iter()
        .map(|&i| input_range(i, flow, rheology, &params, &options, settings))
        .collect::<Result<_>>()?;
    Ok(Ranges {
        target: target.to_string(),
        model: model_name(rheology),
        inputs,
        schema_version: SCHEMA_VERSION,
    })
}

/// One input's range under a model's parameters.
fn input_range(
    input: Input,
    flow: &str,
    rheology: Rheology,
    params: &crate::Params,
    options: &Options,
    settings: &Settings,
) -> Result<InputRange> {
    let spec = input.spec();
    let open = |low: f64, high: f64| (Some(low), (high.is_finite()).then_some(high), true, true);
    let from = |low: f64, low_open: bool| (Some(low), None, low_open, true);
    let angle_of = |quantity: Quantity| -> Result<f64> {
        let value = evaluate_with(quantity, params, &Inputs::default(), options)?.value.unwrap_or(f64::NAN);
        Ok(value.to_degrees())
    };
    let (low, high, low_open, high_open) = match (input, rheology) {
        (Input::Theta, Rheology::Paper) => {
            let (low, high) = (angle_of(Quantity::ThetaMin)?, angle_of(Quantity::ThetaMax)?);
            open(low, high)
        }
        (Input::Theta, Rheology::MuI | Rheology::Ngf) => {
            open(options.mu_i.mu_s.atan().to_degrees(), options.mu_i.mu_2.atan().to_degrees())
        }
        (Input::Theta, _) => {
            let beads = GlassBeads::default();
            open(beads.theta_1.to_degrees(), beads.theta_2.to_degrees())
        }
        // Plane shear without gravity needs a dense start, (φm, φM); a layer at rest may
        // start at φm, [φm, φM).
        (Input::Phi0, _) if flow == "plane" => open(params.phi_m, params.phi_max),
        (Input::Phi0, _) => (Some(params.phi_m), Some(params.phi_max), false, true),
        // A μ(I) chute is stationary only while the wall friction φW/P stays below μ2.
        (Input::HalfWidth, Rheology::MuI | Rheology::Ngf) => match settings.input(Input::P) {
            Some(p) => open(0.0, options.mu_i.mu_2 * p / options.mu_i.phi),
            None => from(0.0, true),
        },
        // NGF's gravity shear is stationary while S/P stays below μ2: [0, μ2 P).
        (Input::S, Rheology::Ngf) => match settings.input(Input::P) {
            Some(p) => (Some(0.0), Some(options.ngf.mu_2 * p), false, true),
            None => from(0.0, false),
        },
        (Input::PhiTop, _) => open(0.0, params.phi_max),
        (Input::PhiW, _) => {
            // (φm, φ*(P)): φ* from P where P is given, else the widest, (φm, φM).
            let high = match settings.input(Input::P) {
                Some(p) => {
                    let at = Inputs { p: Some(p), ..Inputs::default() };
                    evaluate_with(Quantity::ChutePhiStar, params, &at, options)?
                        .value
                        .unwrap_or(params.phi_max)
                }
                None => params.phi_max,
            };
            open(params.phi_m, high)
        }
        (Input::Z | Input::Vs | Input::S, _) => from(0.0, false),
        _ => from(0.0, true),
    };
    Ok(InputRange {
        name: spec.name,
        symbol: spec.symbol,
        unit: spec.unit.cli(),
        low,
        high,
        low_open,
        high_open,
        text: spec.range,
    })
}
