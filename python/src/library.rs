//! Every call from the bindings into the granshear library, in one file.
//!
//! The library is being reshaped (problem types per flow, a closure specification); the
//! bindings reach it only through the functions here, so that a change of its public API
//! touches this file and nothing else. Everything here is plain Rust: no Python types.

use crate::heap_kernel::HeapColumn;
use granshear::eval::{evaluate_with, Evaluation, Input, Inputs, Method, Options, Quantity};
use granshear::model::inputs::PARAMETERS;
use granshear::numeric::profile::Profile;
use granshear::report::profile::{flow_profile, Flow};
use granshear::{Error, Params};

/// Every input, from the one input table (`granshear::model::inputs`).
pub const INPUTS: [Input; 12] = Input::ALL;

/// The code names of the [`Params`] fields, from the one parameter table
/// ([`PARAMETERS`]), in the order of [`params_from`] and [`params_values`].
pub const PARAM_NAMES: [&str; 6] = {
    let mut names = [""; 6];
    let mut k = 0;
    while k < names.len() {
        names[k] = PARAMETERS[k].name;
        k += 1;
    }
    names
};

// The arrays above and below hold one slot per row of the parameter table.
const _: () = assert!(PARAMETERS.len() == 6);

/// The parameter values, in the order of [`PARAM_NAMES`].
pub fn params_values(p: &Params) -> [f64; 6] {
    std::array::from_fn(|k| (PARAMETERS[k].get)(p))
}

/// A parameter set from values in the order of [`PARAM_NAMES`] (not yet validated).
pub fn params_from(v: &[f64; 6]) -> Params {
    let mut p = Params::default();
    for (spec, &value) in PARAMETERS.iter().zip(v) {
        (spec.set)(&mut p, value);
    }
    p
}

/// Sets one input. θ arrives in degrees, as on the CLI, and is converted exactly as the
/// CLI converts it (`f64::to_radians`), so both give the same bits.
pub fn set_input(inputs: &mut Inputs, input: Input, value: f64) {
    let value = if input == Input::Theta { value.to_radians() } else { value };
    inputs.set(input, value);
}

/// The closure an evaluation or a profile uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ClosureChoice {
    /// The paper's closure (eq. eq:FmuT), constant μ.
    Paper,
    /// μ(φ) linear from μ(φm) = `mu_loose` to μ(φM) = `params.mu`.
    LinearFriction {
        /// μ(φm).
        mu_loose: f64,
    },
}

/// The library's options for a method and a closure. The one place that maps the
/// bindings' `closure=` onto the library: today `Options::mu_loose`; when the library has a
/// closure specification, only this function changes.
pub fn options(numeric: bool, closure: ClosureChoice) -> Options {
    let method = if numeric { Method::Numeric } else { Method::Analytic };
    let mu_loose = match closure {
        ClosureChoice::Paper => None,
        ClosureChoice::LinearFriction { mu_loose } => Some(mu_loose),
    };
    // Options may gain fields; the rest keep their defaults.
    #[allow(clippy::needless_update)]
    Options { method, mu_loose, ..Options::default() }
}

/// One evaluation, as `granshear eval` computes it.
pub fn evaluate(q: Quantity, p: &Params, inputs: &Inputs, options: &Options) -> Result<Evaluation, Error> {
    evaluate_with(q, p, inputs, options)
}

/// The error of a quantity called without an input it needs, as the library words it.
pub fn missing_input(q: Quantity, input: Input) -> Error {
    Error::MissingInput { quantity: q.name().to_string(), name: input.name() }
}

/// The heap column a quantity is, if the batch kernel gives it by the default method.
pub fn heap_column(q: Quantity) -> Option<HeapColumn> {
    match q {
        Quantity::HeapThickness => Some(HeapColumn::Thickness),
        Quantity::HeapSurfaceVelocity => Some(HeapColumn::SurfaceVelocity),
        Quantity::HeapFlux => Some(HeapColumn::Flux),
        _ => None,
    }
}

/// The flow of `granshear profile` by its CLI name, if there is one (names, inputs and
/// methods come from the library's [`Flow`]).
pub fn flow_named(name: &str) -> Option<Flow> {
    Flow::all().find(|f| f.name() == name)
}

/// The CLI names of every flow.
pub fn flow_names() -> Vec<&'static str> {
    Flow::all().map(Flow::name).collect()
}

/// The profile of a flow, as `granshear profile` computes it.
pub fn profile(
    flow: Flow,
    p: &Params,
    options: &Options,
    inputs: &Inputs,
    points: usize,
    depth: f64,
) -> Result<Profile, Error> {
    flow_profile(flow, p, options, inputs, points, depth)
}

/// One row of `granshear verify`, as plain strings.
pub struct VerifyRow {
    /// The paper's label.
    pub label: &'static str,
    /// What the paper says.
    pub statement: String,
    /// The independent route.
    pub route: String,
    /// What was computed.
    pub computed: String,
    /// The status as the table prints it.
    pub status: String,
    /// Whether the statement holds.
    pub holds: bool,
    /// Whether it is expected to hold.
    pub expected_to_hold: bool,
}

/// Every row of `granshear verify`.
pub fn verify() -> Result<Vec<VerifyRow>, Error> {
    use granshear::report::verify::{run, Status};
    Ok(run()?
        .into_iter()
        .map(|c| VerifyRow {
            label: c.label,
            holds: matches!(c.status, Status::Holds { .. }),
            status: c.status.text(),
            statement: c.statement,
            route: c.route,
            computed: c.computed,
            expected_to_hold: c.expected_to_hold,
        })
        .collect())
}

/// `granshear scene FILE --out DIR`: the files written.
pub fn scene(file: &std::path::Path, out: &std::path::Path) -> Result<Vec<std::path::PathBuf>, Error> {
    use granshear::report::reproduce::{load_scene, write_scenes};
    let scene = load_scene(file)?;
    Ok(write_scenes(std::slice::from_ref(&scene), out)?.1.files)
}

/// `granshear reproduce --scenes DIR --out DIR`: the files written.
pub fn reproduce(scenes: &std::path::Path, out: &std::path::Path) -> Result<Vec<std::path::PathBuf>, Error> {
    Ok(granshear::report::reproduce::reproduce(scenes, out)?.files)
}

/// What `granshear.fit` asks: the CLI's `granshear fit` arguments without the data file
/// (θ in degrees, as on the CLI).
pub struct FitRequest {
    /// The quantity's name, or None with `profile`.
    pub quantity: Option<String>,
    /// The flow of a profile fit.
    pub profile: Option<String>,
    /// The profile column (`velocity` when None).
    pub column: Option<String>,
    /// The free parameters and inputs.
    pub free: Vec<String>,
    /// Start values by name (θ in degrees).
    pub start: Vec<(String, f64)>,
    /// The fixed parameters (and the defaults of the free ones).
    pub params: Params,
    /// The fixed inputs, θ in degrees.
    pub inputs: Inputs,
    /// The method and the closure.
    pub options: Options,
}

/// `granshear fit` on named columns, as the CLI fits a CSV file.
pub fn fit_columns(
    request: &FitRequest,
    columns: Vec<(String, Vec<f64>)>,
) -> Result<granshear::fit::result::FitResult, Error> {
    use granshear::fit::cli::FitArgs;
    use granshear::fit::quantity::ModelChoice;
    let args = FitArgs {
        quantity: request.quantity.clone(),
        profile: request.profile.clone(),
        column: request.column.clone().unwrap_or_else(|| "velocity".to_string()),
        free: request.free.clone(),
        start: request.start.clone(),
        params: request.params,
        inputs: request.inputs,
        model: ModelChoice {
            numeric: request.options.method == Method::Numeric,
            mu_loose: request.options.mu_loose,
        },
        ..FitArgs::default()
    };
    granshear::fit::cli::fit_columns(&args, columns)
}
