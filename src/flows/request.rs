//! What is asked of a flow: the model a quantity belongs to ([`Rheology`]), the method and
//! closure of an evaluation ([`Method`], [`Options`]), and one request's parameters and inputs
//! ([`Request`]), which every quantity's and profile's function reads.
//!
//! Tested by the doctests here and through `granshear::eval`, which builds a [`Request`] for
//! every evaluation.

use crate::error::{Error, Result};
use crate::model::inputs::{Input, Inputs};
use crate::model::mu_i::MuIParams;
use crate::model::ngf::NgfParams;
use crate::model::{ClosureSpec, Params};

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
/// use granshear::{Error, Params, eval::{Input, Inputs}, flows::Request, model::mu_i::MuIParams};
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
