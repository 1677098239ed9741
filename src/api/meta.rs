//! The parts every outcome's JSON shares: the parameters of the model asked, the closure
//! and the schema version.

use crate::eval::{Options, Rheology};
use crate::model::ngf::NgfParams;
use crate::model::{ClosureSpec, Params};
use serde::Serialize;

/// The version of the outcomes' JSON (the `schema_version` field of every object the CLI's
/// `--json`, the Python package and the HTTP API give). Fields are only ever added within a
/// version; docs/api.md lists them and the CHANGELOG every change.
pub const SCHEMA_VERSION: u32 = 1;

/// The parameters of one model, as the JSON's `params` object.
///
/// ```
/// use granshear::{api::ModelParams, eval::{Options, Rheology}, Params};
/// let p = ModelParams::of(Rheology::Data, &Params::default(), &Options::default());
/// assert_eq!(p, ModelParams::None {});
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ModelParams {
    /// The paper's closure's parameters.
    Paper(Params),
    /// μ(I)'s parameters.
    MuI(crate::model::mu_i::MuIParams),
    /// The nonlocal fluidity's: its local law, A and the form.
    Ngf(NgfParams),
    /// No parameter (a fit to glass-bead data): `{}`.
    None {},
}

impl ModelParams {
    /// The parameters `rheology` reads.
    pub fn of(rheology: Rheology, params: &Params, options: &Options) -> ModelParams {
        match rheology {
            Rheology::Paper => ModelParams::Paper(*params),
            Rheology::MuI => ModelParams::MuI(options.mu_i),
            Rheology::Ngf => ModelParams::Ngf(options.ngf),
            _ => ModelParams::None {},
        }
    }
}

/// The closure as the JSON records it: `{"kind": "paper"}` or `{"kind": "linear-friction",
/// "mu_loose": μ(φm), "mu_dense": μ(φM)}`.
///
/// ```
/// use granshear::{api::ClosureMeta, model::ClosureSpec, Params};
/// let c = ClosureMeta::of(&ClosureSpec::LinearFriction { mu_loose: 0.4 }, &Params::default());
/// assert_eq!((c.kind, c.mu_loose, c.mu_dense), ("linear-friction", Some(0.4), Some(Params::default().mu)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClosureMeta {
    /// `paper` or `linear-friction`.
    pub kind: &'static str,
    /// μ(φm) of the linear-friction closure.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu_loose: Option<f64>,
    /// μ(φM) = μ of the linear-friction closure.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mu_dense: Option<f64>,
}

impl ClosureMeta {
    /// The record of `spec` under `params`.
    pub fn of(spec: &ClosureSpec, params: &Params) -> ClosureMeta {
        match *spec {
            ClosureSpec::LinearFriction { mu_loose } => {
                ClosureMeta { kind: spec.name(), mu_loose: Some(mu_loose), mu_dense: Some(params.mu) }
            }
            _ => ClosureMeta { kind: spec.name(), mu_loose: None, mu_dense: None },
        }
    }
}
