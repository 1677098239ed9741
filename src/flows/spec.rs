//! How a flow registers itself: one [`FlowSpec`] per flow, read by `eval`, `profile`, `fit`,
//! the CLI and the Python package, so that none of them holds a row or a match arm per flow.
//!
//! A flow's file (`src/flows/<flow>.rs`) defines its problem type and one `static FLOW:
//! FlowSpec` naming
//!
//! - its model ([`Rheology`]) and its quantities (rows of [`crate::flows::quantity`]);
//! - `closed_form`, the function that computes its quantities in closed form (for the
//!   paper's flows, the closed forms of the paper's closure);
//! - `general`, the two instantiations (the paper's closure, any closure) of the function that
//!   computes them on the general path, or `None` for a model with closed forms only;
//! - `profile`, its profile over z, if it has one.
//!
//! The flow is one entry of [`crate::flows::ALL`]. Evaluation is then one dispatch through the row's
//! flow ([`crate::eval::evaluate_with`]); the general path is monomorphised for the paper's
//! closure (no indirect call per closure evaluation) and for [`AnyClosure`]. Tested through
//! `granshear::eval` and `granshear::profile` (every quantity and profile), and by
//! `tests/registry.rs`, which checks that the registry and the quantity table agree.

use super::quantity::{Evaluation, Quantity};
use crate::error::{Error, Result};
use crate::model::inputs::{Input, Inputs};
use crate::model::mu_i::MuIParams;
use crate::model::ngf::NgfParams;
use crate::model::{AnyClosure, ClosureSpec, PaperClosure, Params};
use crate::numeric::profile::Profile;

/// Which model a flow belongs to, and so which parameters it reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Rheology {
    /// The paper's model (its closure from [`Params`] and [`Options::closure`]).
    Paper,
    /// μ(I) rheology ([`Options::mu_i`]).
    MuI,
    /// The nonlocal granular fluidity ([`Options::ngf`]: μ(I)'s parameters and A).
    Ngf,
    /// A fit to glass-bead measurements: reads no parameter.
    Data,
}

/// How to compute a quantity.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Method {
    /// The closed form of the paper's closure where there is one, else the general path.
    #[default]
    Analytic,
    /// The general numeric path (quadrature, roots, ODE) for any closure.
    Numeric,
}

/// The method and the closure of an evaluation.
///
/// The closure is [`Options::closure`]; the older [`Options::mu_loose`] still works and
/// means the same as `closure: ClosureSpec::LinearFriction { mu_loose }`. Given both, they
/// must agree (or `closure` be the default, the paper's, which `mu_loose` then overrides);
/// otherwise the evaluation is refused with [`Error::Conflict`].
///
/// ```
/// use granshear::{Params, Error, eval::{evaluate_with, Inputs, Method, Options, Quantity}};
/// use granshear::model::ClosureSpec;
/// let options = Options { method: Method::Numeric, mu_loose: Some(0.46), ..Options::default() };
/// assert_eq!(options.closure_spec()?, ClosureSpec::LinearFriction { mu_loose: 0.46 });
/// let both = Options { closure: ClosureSpec::LinearFriction { mu_loose: 0.5 }, ..options };
/// let inputs = Inputs { theta: Some(0.45), ..Inputs::default() };
/// let err = evaluate_with(Quantity::HeapFlux, &Params::default(), &inputs, &both).unwrap_err();
/// assert!(matches!(err, Error::Conflict { first: "closure", second: "mu_loose", .. }));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Options {
    /// Analytic (default) or numeric.
    pub method: Method,
    /// With `Some(μ(φm))`, the [`LinearFrictionClosure`](crate::model::LinearFrictionClosure)
    /// from μ(φm) to μ(φM) = `params.mu` instead of the paper's constant μ; every quantity
    /// then takes the general path. Kept for the CLI's `--mu-loose`; see [`Options::closure`].
    pub mu_loose: Option<f64>,
    /// The closure (default: the paper's). Any closure but the paper's takes the general
    /// path for every quantity.
    pub closure: ClosureSpec,
    /// The μ(I) parameters of the `mui-` quantities (default: Jop et al.'s glass beads).
    pub mu_i: MuIParams,
    /// The NGF parameters of the `ngf-` quantities (default: glass beads, A = 0.48, steady).
    pub ngf: NgfParams,
}

impl Options {
    /// The closure these options choose, from [`Options::closure`] and
    /// [`Options::mu_loose`]: `mu_loose` alone means the linear-friction closure; both
    /// given must name the same one.
    ///
    /// ```
    /// use granshear::{eval::Options, model::ClosureSpec};
    /// assert_eq!(Options::default().closure_spec()?, ClosureSpec::Paper);
    /// let same = ClosureSpec::LinearFriction { mu_loose: 0.4 };
    /// assert_eq!(Options { closure: same, mu_loose: Some(0.4), ..Options::default() }.closure_spec()?, same);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn closure_spec(&self) -> Result<ClosureSpec> {
        match (self.closure, self.mu_loose) {
            (spec, None) => Ok(spec),
            (ClosureSpec::Paper, Some(mu_loose)) => Ok(ClosureSpec::LinearFriction { mu_loose }),
            (ClosureSpec::LinearFriction { mu_loose: a }, Some(b)) if a == b => Ok(self.closure),
            (spec, Some(mu_loose)) => Err(Error::Conflict {
                first: "closure",
                second: "mu_loose",
                detail: format!(
                    "closure = {} ({spec:?}) and mu_loose = {mu_loose} choose different closures; give one",
                    spec.name()
                ),
            }),
        }
    }
}

/// What is asked of a flow: the parameters of both models and the inputs given, with the
/// name of what asks (a quantity, or `profile <flow>`) for the errors.
///
/// ```
/// use granshear::{Error, Params, eval::{Input, Inputs}, flows::spec::Request, model::mu_i::MuIParams};
/// let (params, mu_i) = (Params::default(), MuIParams::default());
/// let inputs = Inputs { theta: Some(0.4), ..Inputs::default() };
/// let request = Request::new("heap-phi", &params, &mu_i, &inputs);
/// assert_eq!(request.need(Input::Theta)?, 0.4);
/// assert!(matches!(request.need(Input::Z), Err(Error::MissingInput { name: "z", .. })));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Request<'a> {
    /// What asks: a quantity's name or `profile <flow>`.
    pub consumer: &'a str,
    /// The paper's parameters.
    pub params: &'a Params,
    /// The μ(I) parameters.
    pub mu_i: &'a MuIParams,
    /// The NGF parameters.
    pub ngf: &'a NgfParams,
    /// The inputs given.
    pub inputs: &'a Inputs,
}

impl<'a> Request<'a> {
    /// A request by `consumer`, with the default NGF parameters (see [`Request::with_ngf`]).
    pub fn new(consumer: &'a str, params: &'a Params, mu_i: &'a MuIParams, inputs: &'a Inputs) -> Self {
        Request { consumer, params, mu_i, ngf: default_ngf(), inputs }
    }

    /// The same request with the NGF parameters `ngf`.
    pub fn with_ngf(self, ngf: &'a NgfParams) -> Self {
        Request { ngf, ..self }
    }

    /// The value of `input`, or an [`Error::MissingInput`] naming it and the consumer.
    pub fn need(&self, input: Input) -> Result<f64> {
        self.inputs
            .get(input)
            .ok_or_else(|| Error::MissingInput { quantity: self.consumer.to_string(), name: input.name() })
    }
}

/// NGF's default parameters, built once.
fn default_ngf() -> &'static NgfParams {
    static DEFAULT: std::sync::OnceLock<NgfParams> = std::sync::OnceLock::new();
    DEFAULT.get_or_init(NgfParams::default)
}

/// A flow's quantities on the general path, for the paper's closure and for any closure
/// (one generic function, instantiated twice).
#[derive(Clone, Copy)]
pub struct GeneralPath {
    /// For the paper's closure (statically dispatched).
    pub paper: fn(Quantity, &PaperClosure, &Request) -> Result<Evaluation>,
    /// For any closure a [`ClosureSpec`] builds.
    pub any: fn(Quantity, &AnyClosure, &Request) -> Result<Evaluation>,
}

/// The grid of a profile: its number of points and, for a flow whose extent is a multiple
/// of its own length scale ([`ProfileSpec::depth`]), that multiple.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileGrid {
    /// Grid points (2 to 10⁷).
    pub points: usize,
    /// The extent in units of the flow's length scale (0 where it has none).
    pub depth: f64,
}

/// How a profile is computed.
#[derive(Clone, Copy)]
pub enum ProfileCompute {
    /// By closed forms of the flow's own model (or of the paper's closure): any other
    /// closure is refused with `refusal`, the reason.
    ClosedForm {
        /// The profile.
        compute: fn(&Request, ProfileGrid) -> Result<Profile>,
        /// Why a closure other than the paper's is refused.
        refusal: &'static str,
    },
    /// By the general solvers, for the paper's closure and for any closure.
    General {
        /// For the paper's closure.
        paper: fn(&PaperClosure, &Request, ProfileGrid) -> Result<Profile>,
        /// For any closure.
        any: fn(&AnyClosure, &Request, ProfileGrid) -> Result<Profile>,
    },
}

/// A flow's profile z ↦ (φ, u, V, τxz, τzz).
#[derive(Clone, Copy)]
pub struct ProfileSpec {
    /// The inputs it reads; any other input given is refused.
    pub inputs: &'static [Input],
    /// How it is computed, for the JSON output's `meta.method`.
    pub method: &'static str,
    /// Whether its extent is `--depth` times its own length scale (the heap's L(θ)); the
    /// other profiles span their flow and refuse `--depth`.
    pub depth: bool,
    /// The computation.
    pub compute: ProfileCompute,
}

/// One flow: what the registry knows of it.
#[derive(Clone, Copy)]
pub struct FlowSpec {
    /// Its name (`heap`, `mui-chute`, …), as `granshear profile` takes it.
    pub name: &'static str,
    /// Its model.
    pub rheology: Rheology,
    /// Its quantities (each listed by exactly one flow).
    pub quantities: &'static [Quantity],
    /// Its quantities in closed form (only those whose row says `closed` are asked).
    pub closed_form: fn(Quantity, &Request) -> Result<Evaluation>,
    /// Its quantities on the general path, for any closure; `None` for a model with closed
    /// forms only (μ(I), the glass-bead fits), which reads no closure.
    pub general: Option<GeneralPath>,
    /// Its profile, if it has one.
    pub profile: Option<ProfileSpec>,
}

impl std::fmt::Debug for FlowSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FlowSpec").field("name", &self.name).field("rheology", &self.rheology).finish()
    }
}

/// The error of a quantity asked on a path its flow does not give it on: a closed form or
/// fit of the paper's closure has no general-closure counterpart.
pub(crate) fn no_general_path(quantity: Quantity) -> Error {
    Error::Unavailable {
        quantity: quantity.name().to_string(),
        reason: "it is a closed form or fit of the paper's closure, with no general-closure counterpart; \
                 use the default method and the paper's closure"
            .to_string(),
    }
}

/// The error of a quantity whose row says it has no closed form, asked for one (the
/// registry never does: `tests/registry.rs`).
pub(crate) fn no_closed_form(quantity: Quantity) -> Error {
    Error::Unavailable {
        quantity: quantity.name().to_string(),
        reason: "it has no closed form; the general path gives it".to_string(),
    }
}

/// The closed form of a problem built for the paper's closure (always there).
pub(crate) fn paper<T>(closed: Option<T>) -> Result<T> {
    closed.ok_or_else(|| Error::Unavailable {
        quantity: "closed form".to_string(),
        reason: "the closure is not the paper's".to_string(),
    })
}
