//! Every call from the bindings into the granshear library, in one file.
//!
//! The library is being reshaped (problem types per flow, a closure specification); the
//! bindings reach it only through the functions here, so that a change of its public API
//! touches this file and nothing else. Everything here is plain Rust: no Python types.

use crate::heap_kernel::HeapColumn;
use granshear::eval::{evaluate_with, Evaluation, Input, Inputs, Method, Options, Quantity};
use granshear::numeric::profile::Profile;
use granshear::report::profile::{flow_profile, Flow};
use granshear::{Error, Params};

/// Every input of [`Inputs`], in the order of its fields (the CLI's `--theta … --phi-top`).
pub const INPUTS: [Input; 10] = [
    Input::Theta,
    Input::Z,
    Input::H,
    Input::Vs,
    Input::Phi0,
    Input::S,
    Input::P,
    Input::PhiW,
    Input::Q,
    Input::PhiTop,
];

/// The code names of the [`Params`] fields, in the order of [`params_from`] and [`params_values`].
pub const PARAM_NAMES: [&str; 6] = ["phi_m", "phi_max", "f0", "mu_t0", "mu", "dilatancy"];

/// The parameter values, in the order of [`PARAM_NAMES`].
pub fn params_values(p: &Params) -> [f64; 6] {
    [p.phi_m, p.phi_max, p.f0, p.mu_t0, p.mu, p.dilatancy]
}

/// A parameter set from values in the order of [`PARAM_NAMES`] (not yet validated).
pub fn params_from(v: &[f64; 6]) -> Params {
    Params { phi_m: v[0], phi_max: v[1], f0: v[2], mu_t0: v[3], mu: v[4], dilatancy: v[5] }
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

/// The flows of `granshear profile`, by their CLI names, with the inputs each reads.
pub const FLOWS: [(&str, Flow, &[Input]); 5] = [
    ("heap", Flow::Heap, &[Input::Theta]),
    ("plate", Flow::Plate, &[Input::Theta, Input::H, Input::Vs]),
    ("plane", Flow::Plane, &[Input::Phi0, Input::S, Input::H]),
    ("gravity", Flow::Gravity, &[Input::H, Input::Phi0, Input::S]),
    ("chute", Flow::Chute, &[Input::P, Input::PhiW]),
];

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

/// How each flow's profile is computed, for the profile's metadata.
pub fn profile_method(flow: Flow) -> &'static str {
    match flow {
        Flow::Plane => "closed form (section Without gravity)",
        Flow::Heap | Flow::Plate => "numeric: DOP853 on eq. dens, tanh-sinh on eq. velo (general closure)",
        Flow::Gravity => "numeric: Brent on mass conservation, DOP853 on the moving and static laws",
        Flow::Chute => "numeric: DOP853 on eq. denschute, tanh-sinh on eq. velochute (general closure)",
    }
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
