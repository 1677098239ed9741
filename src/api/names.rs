//! The one name resolver: every name a request may carry — the flow inputs, the paper's
//! parameters, μ(I)'s, the closure and its `mu_loose`, the method, a profile's points and
//! depth — found from its code name (`phi_w`) or its CLI spelling (`phi-w`).
//!
//! Why: the CLI, the Python package and the HTTP explorer used to map names onto the
//! library each in its own way, and disagreed (Python refused `mu_s`). Now each hands its
//! names to [`Name::resolve`] and gets the same answer, the same refusal and the same
//! message. Tested by the doctests and through every client (`tests/api.rs`).

use crate::error::{Error, Result};
use crate::model::inputs::{Input, ParamSpec, INPUTS, MU_I_PARAMETERS, NGF_PARAMETERS, PARAMETERS};
use crate::model::mu_i::MuIParams;
use crate::model::ngf::NgfParams;
use crate::model::Params;

/// What a name in a request stands for.
///
/// ```
/// use granshear::api::Name;
/// use granshear::eval::Input;
/// assert_eq!(Name::resolve("phi-w")?, Name::Input(Input::PhiW));
/// assert_eq!(Name::resolve("mu_s")?.code_name(), "mu_s");
/// assert!(matches!(Name::resolve("mu")?, Name::Param(spec) if spec.symbol == "μ"));
/// assert!(Name::resolve("bogus").is_err());
/// assert!(Name::resolve("mu-S").unwrap_err().to_string().contains("did you mean mu_s"));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Name {
    /// A flow input (θ in degrees where a client speaks degrees).
    Input(Input),
    /// A parameter of the paper's closure.
    Param(&'static ParamSpec<Params>),
    /// A parameter of the μ(I) rheology (also the local law of the nonlocal fluidity).
    MuIParam(&'static ParamSpec<MuIParams>),
    /// A parameter of the nonlocal granular fluidity beyond its local law (A).
    NgfParam(&'static ParamSpec<NgfParams>),
    /// The nonlocal fluidity's form: `steady` or `dynamic`.
    NgfForm,
    /// The nonlocal fluidity's wall condition: `neumann` or `dirichlet`.
    NgfWall,
    /// The closure's kind: `paper` or `linear-friction`.
    Closure,
    /// μ(φm) of the linear-friction closure.
    MuLoose,
    /// `analytic` or `numeric`.
    Method,
    /// A profile's number of grid points.
    Points,
    /// A heap profile's extent in units of L(θ).
    Depth,
}

/// The names that are neither inputs nor parameters, with what they take.
const OPTIONS: &[(&str, Name, &str)] = &[
    ("ngf_form", Name::NgfForm, "steady or dynamic"),
    ("ngf_wall", Name::NgfWall, "neumann or dirichlet"),
    ("closure", Name::Closure, "paper or linear-friction"),
    ("mu_loose", Name::MuLoose, "μ(φm) of the linear-friction closure"),
    ("method", Name::Method, "analytic or numeric"),
    ("points", Name::Points, "profile grid points"),
    ("depth", Name::Depth, "heap profile depth in units of L(θ)"),
];

impl Name {
    /// The name's meaning, from its code name or its CLI spelling (`-` for `_`); an unknown
    /// name is an [`Error::UnknownName`] listing every known one.
    pub fn resolve(name: &str) -> Result<Name> {
        let code = name.trim().replace('-', "_");
        if let Some(spec) = INPUTS.iter().find(|s| s.name == code) {
            return Ok(Name::Input(spec.input));
        }
        if let Some(spec) = PARAMETERS.iter().find(|s| s.name == code) {
            return Ok(Name::Param(spec));
        }
        if let Some(spec) = MU_I_PARAMETERS.iter().find(|s| s.name == code) {
            return Ok(Name::MuIParam(spec));
        }
        if let Some(spec) = NGF_PARAMETERS.iter().find(|s| s.name == code) {
            return Ok(Name::NgfParam(spec));
        }
        if let Some((_, option, _)) = OPTIONS.iter().find(|(n, _, _)| *n == code) {
            return Ok(*option);
        }
        let known = Name::all_code_names();
        let hint = crate::format::suggest::did_you_mean(name, known.iter().copied());
        Err(Error::UnknownName {
            name: crate::format::one_line_prefix(name, 40),
            hint,
            known: known.join(", "),
        })
    }

    /// Its code name, as the JSON output and the Python keywords spell it.
    pub fn code_name(self) -> &'static str {
        match self {
            Name::Input(input) => input.name(),
            Name::Param(spec) => spec.name,
            Name::MuIParam(spec) => spec.name,
            Name::NgfParam(spec) => spec.name,
            other => OPTIONS.iter().find(|(_, n, _)| *n == other).map_or("", |(name, _, _)| name),
        }
    }

    /// Every code name a request may carry: inputs, the paper's parameters, μ(I)'s, NGF's, options.
    ///
    /// ```
    /// let names = granshear::api::Name::all_code_names();
    /// assert!(names.contains(&"theta") && names.contains(&"i0") && names.contains(&"closure"));
    /// ```
    pub fn all_code_names() -> Vec<&'static str> {
        let inputs = INPUTS.iter().map(|s| s.name);
        let paper = PARAMETERS.iter().map(|s| s.name);
        let mu_i = MU_I_PARAMETERS.iter().map(|s| s.name);
        let ngf = NGF_PARAMETERS.iter().map(|s| s.name);
        inputs.chain(paper).chain(mu_i).chain(ngf).chain(OPTIONS.iter().map(|(n, _, _)| *n)).collect()
    }
}
