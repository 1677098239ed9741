//! The calls from the bindings into the library that are not requests of `granshear::api`
//! (yet): scenes, `reproduce` and fits, in one file, so that a change of their public API
//! touches this file only. Everything here is plain Rust: no Python types.

use granshear::model::inputs::Inputs;
use granshear::{Error, Params};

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
    /// The general numeric path even where a closed form exists.
    pub numeric: bool,
    /// μ(φm) of the linear-friction closure, or None for the paper's.
    pub mu_loose: Option<f64>,
    /// μ(I)'s parameters (the `mui-` quantities, and the `ngf-` ones' local law).
    pub mu_i: granshear::model::mu_i::MuIParams,
    /// The nonlocal fluidity's amplitude and form.
    pub ngf: granshear::model::ngf::NgfParams,
}

/// `granshear fit` on named columns, as the CLI fits a CSV file; `labels` are the rows'
/// names in messages (a DataFrame's index), their positions when None.
pub fn fit_columns(
    request: &FitRequest,
    columns: Vec<(String, Vec<f64>)>,
    labels: Option<Vec<String>>,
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
            numeric: request.numeric,
            mu_loose: request.mu_loose,
            mu_i: request.mu_i,
            ngf: request.ngf,
        },
        ..FitArgs::default()
    };
    granshear::fit::cli::fit_labelled_columns(&args, columns, labels)
}
