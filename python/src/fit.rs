//! `granshear.fit`: the CLI's `granshear fit` on data from NumPy or pandas.
//!
//! The Python wrapper (`granshear/__init__.py`) turns a DataFrame or a dict of arrays into
//! named float64 columns; this function reads the fixed parameters, inputs, closure and
//! method through the request layer ([`scalar_settings`], `api::Settings`, the CLI's
//! rules), hands them with the columns to [`library::fit_columns`] (the library's
//! `fit::cli::fit_columns`, the code path of `granshear fit`), with the GIL released, and
//! returns the result as a dict. Every error is the CLI's, as a `ValueError` (bad input, a
//! fit that leaves the valid range, a singular Jacobian) or a `ConvergenceError`.

use crate::errors::{emit_warnings, to_py_error, Stack};
use crate::library;
use crate::scalar_settings;
use granshear::api::Name;
use granshear::eval::Method;
use granshear::model::ClosureSpec;
use numpy::{PyArray2, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The fit of `quantity` (or of a `profile` column) to `columns`; see `granshear.fit`.
#[pyfunction]
#[pyo3(signature = (quantity, columns, *, free, start=None, profile=None, column=None, labels=None, **fixed))]
// The arguments are the Python signature's, one each.
#[allow(clippy::too_many_arguments)]
pub fn fit<'py>(
    py: Python<'py>,
    quantity: Option<String>,
    columns: Vec<(String, PyReadonlyArray1<'py, f64>)>,
    free: Vec<String>,
    start: Option<Vec<(String, f64)>>,
    profile: Option<String>,
    column: Option<String>,
    labels: Option<Vec<String>>,
    fixed: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let settings = scalar_settings("fit", fixed, &[Name::Points, Name::Depth])?;
    let model = |e: granshear::Error| to_py_error(&e, None);
    settings.refuse_other_model_for_fit(quantity.as_deref(), profile.as_deref()).map_err(model)?;
    if column.is_some() && profile.is_none() {
        return Err(PyValueError::new_err("column= selects a profile column; give profile= too"));
    }
    let mu_loose = match settings.closure().map_err(model)? {
        ClosureSpec::LinearFriction { mu_loose } => Some(mu_loose),
        _ => None,
    };
    let data: Vec<(String, Vec<f64>)> =
        columns.iter().map(|(name, array)| (name.clone(), array.as_array().to_vec())).collect();
    let args = library::FitRequest {
        quantity,
        profile,
        column,
        free,
        start: start.unwrap_or_default(),
        params: settings.params().map_err(model)?,
        // θ stays in degrees: the CLI's arguments (FitArgs) take it so.
        inputs: settings.given_inputs(),
        numeric: settings.method() == Method::Numeric,
        mu_loose,
        mu_i: settings.mu_i().map_err(model)?,
        ngf: settings.ngf().map_err(model)?,
    };
    let result = py.detach(|| library::fit_columns(&args, data, labels)).map_err(model)?;
    let warnings: Vec<(usize, String)> = result.warnings.iter().map(|w| (0, w.clone())).collect();
    emit_warnings(py, &warnings, &[], 1, Stack::Wrapped)?;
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
