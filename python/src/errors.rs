//! The library's errors as Python exceptions, and the package's warning category.
//!
//! Bad input (a value outside its range, a missing or unknown input, a malformed scene) is
//! a `ValueError` with the CLI's one-line message; a numerical method that fails to
//! converge, or a root that cannot be bracketed, is a `granshear.ConvergenceError` (a
//! `RuntimeError`). For arrays the message ends with the first offending element's index.

use granshear::Error;
use pyo3::exceptions::{PyRuntimeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    granshear,
    ConvergenceError,
    PyRuntimeError,
    "A numerical method of granshear did not converge (or found no bracket) for these inputs."
);

pyo3::create_exception!(
    granshear,
    GranshearWarning,
    PyUserWarning,
    "A validity warning of granshear, e.g. a compaction outside the dense range (φm, φM)."
);

/// The Python exception of a library error; `index` is the first offending element.
pub fn to_py_error(error: &Error, index: Option<String>) -> PyErr {
    let message = match index {
        Some(index) => format!("{error} (first offending element at index {index})"),
        None => error.to_string(),
    };
    match error {
        Error::NoConvergence { .. } | Error::NoSolution(_) => ConvergenceError::new_err(message),
        _ => PyValueError::new_err(message),
    }
}
