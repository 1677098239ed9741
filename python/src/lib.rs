//! `granshear._granshear`: the Rust extension behind the `granshear` Python package.
//!
//! Why: granular physicists work in notebooks, and a subprocess per value loses the speed
//! that makes granshear worth having. What: [`batch::eval`] evaluates any quantity of
//! `granshear quantities` over NumPy-broadcast inputs and parameters with the GIL released;
//! `_profile` returns a flow profile's columns; `quantities`, `verify`, `scene`,
//! `reproduce` are the CLI's subcommands. Angles are degrees, as on the CLI. Every call into
//! the library goes through [`library`]. How it is tested: `python/tests/` (pytest) checks
//! broadcasting, every error path and bit-for-bit agreement with `granshear eval --json` at
//! the committed mpmath reference cases of `tests/data/`.

mod batch;
mod errors;
mod fit;
mod heap_kernel;
mod library;

use batch::parse_options;
use errors::{to_py_error, ConvergenceError, GranshearWarning};
use granshear::eval::{Inputs, Quantity, Rheology};
use granshear::model::inputs::MU_I_PARAMETERS;
use granshear::Params;
use library::{INPUTS, PARAM_NAMES};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

/// The default parameters, `granshear::Params::default()`, as a dict of code names.
#[pyfunction]
fn default_params(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    params_dict(py, &Params::default())
}

fn params_dict<'py>(py: Python<'py>, p: &Params) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (name, value) in PARAM_NAMES.iter().zip(library::params_values(p)) {
        dict.set_item(name, value)?;
    }
    Ok(dict)
}

/// Raises `ValueError` with the library's message if the parameter set is invalid.
#[pyfunction]
fn validate_params(phi_m: f64, phi_max: f64, f0: f64, mu_t0: f64, mu: f64, dilatancy: f64) -> PyResult<()> {
    library::params_from(&[phi_m, phi_max, f0, mu_t0, mu, dilatancy])
        .validate()
        .map_err(|e| to_py_error(&e, None))
}

/// Every quantity: name, inputs, unit, description, closed_form.
#[pyfunction]
fn quantities(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for q in Quantity::ALL {
        let dict = PyDict::new(py);
        dict.set_item("name", q.name())?;
        dict.set_item("inputs", q.inputs().iter().map(|i| i.name()).collect::<Vec<_>>())?;
        dict.set_item("unit", if q.is_angle() { "degree" } else { "dimensionless" })?;
        dict.set_item("description", q.summary())?;
        dict.set_item("closed_form", q.has_closed_form())?;
        list.append(dict)?;
    }
    Ok(list)
}

/// Every row of `granshear verify`, as dicts.
#[pyfunction]
fn verify(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let rows = py.detach(library::verify).map_err(|e| to_py_error(&e, None))?;
    let list = PyList::empty(py);
    for row in rows {
        let dict = PyDict::new(py);
        dict.set_item("label", row.label)?;
        dict.set_item("statement", row.statement)?;
        dict.set_item("route", row.route)?;
        dict.set_item("computed", row.computed)?;
        dict.set_item("status", row.status)?;
        dict.set_item("holds", row.holds)?;
        dict.set_item("expected_to_hold", row.expected_to_hold)?;
        list.append(dict)?;
    }
    Ok(list)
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

/// One flow's profile: (columns, meta), scalars only.
#[pyfunction]
#[pyo3(signature = (flow, *, points=101, depth=None, closure=None, mu_loose=None, **kwargs))]
fn profile<'py>(
    py: Python<'py>,
    flow: &str,
    points: usize,
    depth: Option<f64>,
    closure: Option<&str>,
    mu_loose: Option<f64>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    let kind = library::flow_named(flow).ok_or_else(|| {
        PyValueError::new_err(format!(
            "unknown flow `{flow}`; known flows: {}",
            library::flow_names().join(", ")
        ))
    })?;
    let uses = kind.inputs();
    // Only a profile whose extent is a multiple of its own length scale (the heap's) reads it.
    let has_depth = kind.has_depth();
    if depth.is_some() && !has_depth {
        return Err(PyValueError::new_err(format!("depth applies to the heap profile only, not to {flow}")));
    }
    let mu_i_flow = kind.rheology() == Rheology::MuI;
    if mu_i_flow && (closure.is_some() || mu_loose.is_some()) {
        return Err(PyValueError::new_err(format!(
            "the {flow} profile is mu(I)'s: it takes no closure of the paper's model"
        )));
    }
    let (mut options, _) = parse_options(None, closure, mu_loose)?;
    let mut values = library::params_values(&Params::default());
    let mut inputs = Inputs::default();
    let given = PyDict::new(py);
    if let Some(kwargs) = kwargs {
        for (key, value) in kwargs.iter() {
            let name: String = key.extract()?;
            let number = || {
                value.extract::<f64>().map_err(|_| {
                    PyTypeError::new_err(format!("{name} must be a number (profiles take scalar inputs)"))
                })
            };
            let mu_i_spec = MU_I_PARAMETERS.iter().find(|p| p.name == name);
            if let Some(k) = PARAM_NAMES.iter().position(|p| *p == name) {
                if mu_i_flow {
                    return Err(PyValueError::new_err(format!(
                        "the {flow} profile does not use the parameter {name}; it reads the mu(I) parameters {}",
                        MU_I_PARAMETERS.iter().map(|p| p.name).collect::<Vec<_>>().join(", ")
                    )));
                }
                values[k] = number()?;
            } else if let (Some(spec), true) = (mu_i_spec, mu_i_flow) {
                (spec.set)(&mut options.mu_i, number()?);
            } else if let Some(input) = INPUTS.iter().find(|i| i.name() == name) {
                if !uses.contains(input) {
                    return Err(PyValueError::new_err(format!(
                        "the {flow} profile does not use the input {name}; it reads {}",
                        uses.iter().map(|i| i.name()).collect::<Vec<_>>().join(", ")
                    )));
                }
                library::set_input(&mut inputs, *input, number()?);
                given.set_item(&name, number()?)?;
            } else {
                return Err(PyTypeError::new_err(format!(
                    "profile() got an unexpected keyword argument '{name}'"
                )));
            }
        }
    }
    let params = library::params_from(&values);
    options.mu_i.validate().map_err(|e| to_py_error(&e, None))?;
    let depth = depth.unwrap_or(5.0);
    let result = py.detach(|| library::profile(kind, &params, &options, &inputs, points, depth));
    let profile = result.map_err(|e| to_py_error(&e, None))?;
    let warnings: Vec<(usize, String)> = profile.warnings.iter().map(|w| (0, w.clone())).collect();
    batch::emit_warnings(py, &warnings, &[], 1)?;
    let columns = PyDict::new(py);
    for (name, column) in [
        ("z", profile.z),
        ("phi", profile.phi),
        ("gap", profile.gap),
        ("velocity", profile.velocity),
        ("tau_xz", profile.tau_xz),
        ("tau_zz", profile.tau_zz),
    ] {
        // A column the flow does not fill (mu(I)'s gap) is left out, as on the CLI.
        if kind.columns().contains(&name) {
            columns.set_item(name, numpy::PyArray1::from_vec(py, column))?;
        }
    }
    let meta = PyDict::new(py);
    meta.set_item("flow", flow)?;
    meta.set_item("method", kind.method())?;
    meta.set_item("velocity_error", profile.velocity_error)?;
    meta.set_item("evaluations", profile.evaluations)?;
    meta.set_item("warnings", profile.warnings)?;
    if mu_i_flow {
        let dict = PyDict::new(py);
        for spec in MU_I_PARAMETERS {
            dict.set_item(spec.name, (spec.get)(&options.mu_i))?;
        }
        meta.set_item("params", dict)?;
    } else {
        meta.set_item("params", params_dict(py, &params)?)?;
    }
    meta.set_item("inputs", given)?;
    if has_depth {
        meta.set_item("depth", depth)?;
    }
    if mu_i_flow {
        meta.set_item("closure", py.None())?;
    } else {
        meta.set_item("closure", options.mu_loose.map_or("paper", |_| "linear-friction"))?;
    }
    meta.set_item("mu_loose", options.mu_loose)?;
    Ok((columns, meta))
}

/// The Rust core of the `granshear` package (import `granshear`, not this module).
#[pymodule]
fn _granshear(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(batch::eval, m)?)?;
    m.add_function(wrap_pyfunction!(profile, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    m.add_function(wrap_pyfunction!(quantities, m)?)?;
    m.add_function(wrap_pyfunction!(verify, m)?)?;
    m.add_function(wrap_pyfunction!(scene, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(default_params, m)?)?;
    m.add_function(wrap_pyfunction!(validate_params, m)?)?;
    m.add("ConvergenceError", m.py().get_type::<ConvergenceError>())?;
    m.add("GranshearWarning", m.py().get_type::<GranshearWarning>())?;
    m.add("PARAM_NAMES", PARAM_NAMES.to_vec())?;
    m.add("INPUT_NAMES", INPUTS.iter().map(|i| i.name()).collect::<Vec<_>>())?;
    Ok(())
}
