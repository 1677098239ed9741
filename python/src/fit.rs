//! `granshear.fit`: the CLI's `granshear fit` on data from NumPy or pandas.
//!
//! The Python wrapper (`granshear/__init__.py`) turns a DataFrame or a dict of arrays into
//! named float64 columns; this function hands them, with the CLI's arguments, to
//! [`library::fit_columns`] (the library's `fit::cli::fit_columns`, the code path of
//! `granshear fit`), with the GIL released, and returns the result as a dict. Every
//! error is the CLI's, as a `ValueError` (bad input, a fit that leaves the valid range,
//! a singular Jacobian) or a `ConvergenceError`.

use crate::batch::{emit_warnings, parse_options};
use crate::errors::to_py_error;
use crate::library::{self, PARAM_NAMES};
use granshear::eval::{Input, Inputs};
use numpy::{PyArray2, PyReadonlyArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict};

/// The fit of `quantity` (or of a `profile` column) to `columns`; see `granshear.fit`.
#[pyfunction]
#[pyo3(signature = (quantity, columns, *, free, start=None, closure=None, mu_loose=None, method=None, profile=None, column=None, **fixed))]
#[allow(clippy::too_many_arguments)]
pub fn fit<'py>(
    py: Python<'py>,
    quantity: Option<String>,
    columns: Vec<(String, PyReadonlyArray1<'py, f64>)>,
    free: Vec<String>,
    start: Option<Vec<(String, f64)>>,
    closure: Option<&str>,
    mu_loose: Option<f64>,
    method: Option<&str>,
    profile: Option<String>,
    column: Option<String>,
    fixed: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (options, _) = parse_options(method, closure, mu_loose)?;
    if column.is_some() && profile.is_none() {
        return Err(PyValueError::new_err("column= selects a profile column; give profile= too"));
    }
    let mut values = library::params_values(&granshear::Params::default());
    let mut inputs = Inputs::default();
    if let Some(fixed) = fixed {
        for (key, value) in fixed.iter() {
            let name: String = key.extract()?;
            if value.is_instance_of::<PyBool>() {
                return Err(PyTypeError::new_err(format!("{name} must be a number, not bool")));
            }
            let number = value.extract::<f64>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{name} must be a number (fixed parameters and inputs are scalars)"
                ))
            })?;
            if let Some(k) = PARAM_NAMES.iter().position(|p| *p == name) {
                values[k] = number;
            } else if let Some(input) = Input::from_name(&name) {
                // θ stays in degrees: the CLI's arguments (FitArgs) take it so.
                inputs.set(input, number);
            } else {
                return Err(PyTypeError::new_err(format!(
                    "fit() got an unexpected keyword argument '{name}'; fixed values are parameters ({}) or inputs ({})",
                    PARAM_NAMES.join(", "),
                    Input::ALL.iter().map(|i| i.name()).collect::<Vec<_>>().join(", ")
                )));
            }
        }
    }
    let data: Vec<(String, Vec<f64>)> =
        columns.iter().map(|(name, array)| (name.clone(), array.as_array().to_vec())).collect();
    let args = library::FitRequest {
        quantity,
        profile,
        column,
        free,
        start: start.unwrap_or_default(),
        params: library::params_from(&values),
        inputs,
        options,
    };
    let result = py.detach(|| library::fit_columns(&args, data)).map_err(|e| to_py_error(&e, None))?;
    let warnings: Vec<(usize, String)> = result.warnings.iter().map(|w| (0, w.clone())).collect();
    emit_warnings(py, &warnings, &[], 1)?;
    let n = result.names.len();
    let dict = PyDict::new(py);
    for (key, list) in [("names", &result.names), ("warnings", &result.warnings)] {
        dict.set_item(key, list.clone())?;
    }
    for (key, values) in [("values", &result.values), ("standard_errors", &result.standard_errors)] {
        dict.set_item(key, values.clone())?;
    }
    let rows: Vec<Vec<f64>> = (0..n).map(|a| (0..n).map(|b| result.correlation[(a, b)]).collect()).collect();
    let correlation =
        if n == 0 { PyArray2::zeros(py, [0, 0], false) } else { PyArray2::from_vec2(py, &rows)? };
    dict.set_item("correlation", correlation)?;
    let goodness =
        [("chi2", result.chi2), ("reduced_chi2", result.reduced_chi2), ("residual_rms", result.residual_rms)];
    for (key, value) in goodness {
        dict.set_item(key, value)?;
    }
    for (key, count) in
        [("dof", result.dof), ("iterations", result.iterations), ("evaluations", result.evaluations)]
    {
        dict.set_item(key, count)?;
    }
    dict.set_item("weighted", result.weighted)?;
    dict.set_item("termination", result.termination.to_string())?;
    Ok(dict)
}
