//! The library's errors as Python exceptions, and its warnings through Python's `warnings`.
//!
//! Bad input (a value outside its range, a missing, unused or unknown input, a malformed
//! scene) is a `ValueError` with the CLI's one-line message; a numerical method that fails
//! to converge, or a root that cannot be bracketed, is a `granshear.ConvergenceError` (a
//! `RuntimeError`). For arrays the message ends with the first offending element's index.
//!
//! Warnings: one `GranshearWarning` per call, reported at the line of the user's code that
//! made the call (the stack level follows how the call reached Rust, [`Stack`]), with how
//! many elements and distinct messages it covers. Tested by `python/tests/test_warnings.py`
//! (a call in a function, at module level and in an IPython cell).

use crate::batch::index_text;
use granshear::Error;
use pyo3::exceptions::{PyRuntimeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use std::ffi::CString;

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

/// How the user's call reached the Rust function that warns, which fixes the warning's
/// stack level (1 is the Python frame that called the Rust function).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stack {
    /// The user called the Rust function itself (`granshear.eval` is `_granshear.eval`).
    Direct,
    /// Through one Python function of the package (`granshear.profile`, `granshear.fit`).
    Wrapped,
}

/// At most this many distinct messages are quoted in a call's warning; the rest are counted.
const QUOTED: usize = 5;

/// The text of a call's one warning, or `None` without warnings. `warnings` are (element,
/// message) in element order; `shape` is the broadcast shape (empty for a scalar call) of
/// `n` elements.
pub fn warning_text(warnings: &[(usize, String)], shape: &[usize], n: usize) -> Option<String> {
    let mut distinct: Vec<(&str, usize, usize)> = Vec::new();
    let mut elements = 0;
    let mut last = None;
    for (i, message) in warnings {
        if last != Some(*i) {
            elements += 1;
            last = Some(*i);
        }
        match distinct.iter_mut().find(|(m, _, _)| m == message) {
            Some(entry) => entry.1 += 1,
            None => distinct.push((message, 1, *i)),
        }
    }
    let array = !shape.is_empty();
    let one = |(message, count, first): (&str, usize, usize)| match array {
        true => {
            format!("{message} (at {count} of {n} elements, first at index {})", index_text(first, shape))
        }
        false => message.to_string(),
    };
    match distinct.len() {
        0 => None,
        1 => Some(one(distinct[0])),
        k => {
            let mut text = match array {
                true => {
                    format!("{k} distinct warnings at {elements} of {n} elements (full=True lists each):")
                }
                false => format!("{k} warnings:"),
            };
            for entry in distinct.iter().take(QUOTED) {
                text.push_str("\n  - ");
                text.push_str(&one(*entry));
            }
            if k > QUOTED {
                let left: usize = distinct.iter().skip(QUOTED).map(|d| d.1).sum();
                text.push_str(&format!("\n  - and {} more distinct warnings at {left} elements", k - QUOTED));
            }
            Some(text)
        }
    }
}

/// Issues a call's warnings as one `GranshearWarning` ([`warning_text`]) at the user's line.
pub fn emit_warnings(
    py: Python<'_>,
    warnings: &[(usize, String)],
    shape: &[usize],
    n: usize,
    stack: Stack,
) -> PyResult<()> {
    if warnings.is_empty() {
        return Ok(());
    }
    let Some(text) = warning_text(warnings, shape, n) else {
        return Ok(());
    };
    let text = CString::new(text.replace('\0', " ")).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let level = match stack {
        Stack::Direct => 1,
        Stack::Wrapped => 2,
    };
    PyErr::warn(py, py.get_type::<GranshearWarning>().as_any(), &text, level)
}
