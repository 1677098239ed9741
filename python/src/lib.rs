//! `granshear._granshear`: the Rust extension behind the `granshear` Python package.
//!
//! Why: granular physicists work in notebooks, and a subprocess per value loses the speed
//! that makes granshear worth having. The package is one more client of the library's
//! request layer, `granshear::api`: its keywords are resolved by `api::Name`, collected in
//! one `api::Settings` and answered by the layer's functions, and its dicts are built from
//! the same serialised outcomes the CLI prints with `--json`, so the two agree by
//! construction. What: [`batch::eval`] evaluates any quantity over NumPy-broadcast inputs
//! and parameters; `_profile`, `quantities`, `_verify`, `fit`, `scene`, `reproduce` are the
//! CLI's subcommands. Angles are degrees, as on the CLI. How it is tested: `python/tests/`
//! (pytest) checks broadcasting, every error path, warnings and Ctrl-C, and equality with
//! `granshear … --json` over the whole quantity table and every profile.

mod batch;
mod chunks;
mod errors;
mod fit;
mod last_request;
mod library;

use batch::{given, resolve, set_option, Given};
use errors::{emit_warnings, to_py_error, ConvergenceError, GranshearWarning, Stack};
use granshear::api::{self, Name, Settings, Value};
use granshear::Params;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use std::path::PathBuf;

/// A serialisable outcome as Python objects, through its JSON (`json.loads`), so that the
/// package's dicts are the CLI's `--json` objects field for field.
pub fn from_json<'py>(py: Python<'py>, value: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value).map_err(|e| PyValueError::new_err(e.to_string()))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// The settings of a call whose keywords are all scalars (profile, verify, fit): numbers
/// for inputs and parameters, a name or a number for the options; `None` leaves an option
/// unset. The names in `refuse` are not this call's (a profile has no `method`).
pub fn scalar_settings(
    function: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
    refuse: &[Name],
) -> PyResult<Settings> {
    let mut settings = Settings::new();
    let Some(kwargs) = kwargs else {
        return Ok(settings);
    };
    for (key, value) in kwargs.iter() {
        let key = key.cast::<PyString>()?.to_cow()?;
        let key: &str = &key;
        let name = resolve(function, key)?;
        if refuse.contains(&name) {
            let error = granshear::Error::UnusedInput {
                consumer: function.to_string(),
                unused: vec![name.code_name()],
                reads: format!("no {} (see help(granshear.{function}))", name.code_name()),
            };
            return Err(to_py_error(&error, None));
        }
        match name {
            Name::Input(_) | Name::Param(_) | Name::MuIParam(_) => match given(key, &value)? {
                Given::Number(v) => {
                    settings.set_name(name, Value::Number(v)).map_err(|e| to_py_error(&e, None))?
                }
                Given::Array(_) => {
                    return Err(PyTypeError::new_err(format!(
                        "{key} must be a number: {function}() takes scalar inputs and parameters"
                    )))
                }
            },
            _ => set_option(&mut settings, name, key, &value)?,
        }
    }
    Ok(settings)
}

/// The default parameters, `granshear::Params::default()`, as a dict of code names.
#[pyfunction]
fn default_params(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    from_json(py, &Params::default())
}

/// The paper's parameters given (the defaults for the rest), validated by the request
/// layer: a dict, or `ValueError` naming the first offending parameter.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn validate_params<'py>(py: Python<'py>, kwargs: Option<&Bound<'py, PyDict>>) -> PyResult<Bound<'py, PyAny>> {
    // Params() passes only its own field names (granshear/__init__.py checks them).
    let settings = scalar_settings("Params", kwargs, &[])?;
    from_json(py, &settings.params().map_err(|e| to_py_error(&e, None))?)
}

/// Every quantity, as `granshear quantities --json` lists them.
#[pyfunction]
fn quantities(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    from_json(py, &api::quantities())
}

/// `granshear verify --json` under the given parameters, and its Markdown table.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn _verify<'py>(
    py: Python<'py>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<(Bound<'py, PyAny>, String)> {
    let settings = scalar_settings("verify", kwargs, &[Name::Points, Name::Depth, Name::Method])?;
    let report = py.detach(|| api::verify(&settings)).map_err(|e| to_py_error(&e, None))?;
    Ok((from_json(py, &report)?, report.to_markdown()))
}

fn paths(files: Vec<PathBuf>) -> Vec<String> {
    files.into_iter().map(|f| f.display().to_string()).collect()
}

/// `granshear scene FILE --out DIR`: the paths written.
#[pyfunction]
fn scene(py: Python<'_>, path: PathBuf, out: PathBuf) -> PyResult<Vec<String>> {
    py.detach(|| library::scene(&path, &out)).map(paths).map_err(|e| to_py_error(&e, None))
}

/// `granshear reproduce --scenes SCENES --out OUT`: the paths written.
#[pyfunction]
#[pyo3(signature = (out, scenes))]
fn reproduce(py: Python<'_>, out: PathBuf, scenes: PathBuf) -> PyResult<Vec<String>> {
    py.detach(|| library::reproduce(&scenes, &out)).map(paths).map_err(|e| to_py_error(&e, None))
}

/// One flow's profile by the request layer (`api::profile`): (columns, meta), the meta
/// the CLI's `profile --format json` prints.
#[pyfunction]
#[pyo3(signature = (flow, **kwargs))]
fn _profile<'py>(
    py: Python<'py>,
    flow: &str,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyAny>)> {
    let settings = scalar_settings("profile", kwargs, &[Name::Method])?;
    let outcome = py.detach(|| api::profile(flow, &settings)).map_err(|e| to_py_error(&e, None))?;
    let warnings: Vec<(usize, String)> = outcome.meta.warnings.iter().map(|w| (0, w.clone())).collect();
    emit_warnings(py, &warnings, &[], 1, Stack::Wrapped)?;
    let meta = from_json(py, &outcome.meta)?;
    let names: Vec<&'static str> = outcome.columns().iter().map(|(name, _)| *name).collect();
    let profile = outcome.profile;
    let columns = PyDict::new(py);
    for (name, column) in [
        ("z", profile.z),
        ("phi", profile.phi),
        ("gap", profile.gap),
        ("velocity", profile.velocity),
        ("tau_xz", profile.tau_xz),
        ("tau_zz", profile.tau_zz),
    ] {
        // A column the flow does not fill (μ(I)'s gap) is left out, as on the CLI.
        if names.contains(&name) {
            columns.set_item(name, numpy::PyArray1::from_vec(py, column))?;
        }
    }
    Ok((columns, meta))
}

/// The Rust core of the `granshear` package (import `granshear`, not this module).
#[pymodule]
fn _granshear(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(batch::eval, m)?)?;
    m.add_function(wrap_pyfunction!(_profile, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    m.add_function(wrap_pyfunction!(quantities, m)?)?;
    m.add_function(wrap_pyfunction!(_verify, m)?)?;
    m.add_function(wrap_pyfunction!(scene, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(default_params, m)?)?;
    m.add_function(wrap_pyfunction!(validate_params, m)?)?;
    m.add("ConvergenceError", m.py().get_type::<ConvergenceError>())?;
    m.add("GranshearWarning", m.py().get_type::<GranshearWarning>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    let inputs = granshear::eval::Input::ALL.iter().map(|i| i.name()).collect::<Vec<_>>();
    m.add("INPUT_NAMES", inputs)?;
    m.add("PARAM_NAMES", granshear::model::inputs::PARAMETERS.iter().map(|p| p.name).collect::<Vec<_>>())?;
    m.add(
        "MU_I_PARAM_NAMES",
        granshear::model::inputs::MU_I_PARAMETERS.iter().map(|p| p.name).collect::<Vec<_>>(),
    )?;
    m.add("NAMES", Name::all_code_names())?;
    m.add("DEFAULT_HEAP_DEPTH", api::DEFAULT_HEAP_DEPTH)?;
    m.add("DEFAULT_POINTS", api::DEFAULT_POINTS)?;
    m.add("SCHEMA_VERSION", api::SCHEMA_VERSION)?;
    Ok(())
}
