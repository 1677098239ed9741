//! The last scalar request of `granshear.eval`, kept to answer the next call with the same
//! quantity and the same keyword names without resolving them again.
//!
//! Why: a notebook loop calls `eval("heap-flux", theta=t)` thousands of times; resolving
//! the names, filling a [`Settings`] and checking it ([`PreparedEval::new`]) cost more than
//! the closed form itself. What a repeat skips depends on the names alone (which names
//! exist, which model they belong to, missing and unused inputs, the closure's rules for
//! the same `closure`/`mu_loose`/`method` values, which are part of the key); what depends
//! on the numbers is checked again on every call, in the order [`PreparedEval::new`] checks
//! it: the paper's parameters ([`Params::validate`], which the library's evaluation repeats),
//! then μ(I)'s. So a repeat gives the same value, warnings and errors as a fresh request
//! (tested by `python/tests/test_broadcast.py::test_repeated_scalar_calls_equal_fresh_ones`).

use granshear::api::{EvalOutcome, Name, PreparedEval};
use granshear::error::Result;
use granshear::eval::{Input, Unit};
use granshear::model::inputs::ParamSpec;
use granshear::model::mu_i::MuIParams;
use granshear::Params;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyInt, PyString};
use std::cell::RefCell;

/// Where one keyword's value goes, or the option value it must repeat.
#[derive(Clone)]
enum Slot {
    Param(&'static ParamSpec<Params>),
    MuI(&'static ParamSpec<MuIParams>),
    /// An input, and whether it is an angle (degrees to radians).
    Input(Input, bool),
    /// An option given as text (`closure`, `method`): the same text again.
    Text(String),
    /// An option given as a number (`mu_loose`): the same number again.
    Number(u64),
    /// An option given as `None`: `None` again.
    Unset,
}

struct Last {
    quantity: Py<PyString>,
    /// Each keyword's name (the interned string Python passes, compared by identity first)
    /// and its slot.
    keys: Vec<(Py<PyString>, Slot)>,
    request: PreparedEval,
}

/// Whether two Python strings are equal: the same object (interned keyword names and
/// literals are), or the same text.
fn same_text(a: &Bound<'_, PyAny>, b: &Py<PyString>) -> PyResult<bool> {
    if a.is(b) {
        return Ok(true);
    }
    a.eq(b)
}

thread_local! {
    static LAST: RefCell<Option<Last>> = const { RefCell::new(None) };
}

/// A plain number (a float or an int, not a bool), as a repeat takes it.
fn number(value: &Bound<'_, PyAny>) -> Option<f64> {
    if let Ok(f) = value.cast::<PyFloat>() {
        return Some(f.value());
    }
    if value.is_exact_instance_of::<PyInt>() {
        return value.extract::<f64>().ok();
    }
    None
}

/// The outcome of this call if it repeats the last one's quantity and names: this call's
/// numbers set in the kept request (in place: a repeat sets every field it keeps), checked
/// and evaluated; `None` if it does not repeat.
pub fn repeat(
    quantity: &Bound<'_, PyString>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Option<Result<EvalOutcome>>> {
    LAST.with_borrow_mut(|last| {
        let Some(last) = last.as_mut() else { return Ok(None) };
        if last.keys.len() != kwargs.map_or(0, |k| k.len()) || !same_text(quantity.as_any(), &last.quantity)?
        {
            return Ok(None);
        }
        let request = &mut last.request;
        let mut mu_i = false;
        if let Some(kwargs) = kwargs {
            for ((key, value), (name, slot)) in kwargs.iter().zip(&last.keys) {
                if !same_text(&key, name)? {
                    return Ok(None);
                }
                let same = match slot {
                    Slot::Text(text) => {
                        value.cast::<PyString>().is_ok_and(|v| v.to_str().is_ok_and(|v| v == text))
                    }
                    Slot::Number(bits) => number(&value).is_some_and(|v| v.to_bits() == *bits),
                    Slot::Unset => value.is_none(),
                    Slot::Param(spec) => number(&value).map(|v| (spec.set)(&mut request.params, v)).is_some(),
                    Slot::MuI(spec) => {
                        mu_i = true;
                        number(&value).map(|v| (spec.set)(&mut request.options.mu_i, v)).is_some()
                    }
                    Slot::Input(input, angle) => number(&value)
                        .map(|v| request.inputs.set(*input, if *angle { v.to_radians() } else { v }))
                        .is_some(),
                };
                if !same {
                    return Ok(None);
                }
            }
        }
        if mu_i {
            // The nonlocal fluidity keeps its own copy of the local law (as Settings::options
            // builds it): a repeat that sets μs, μ2, I0 or φ sets that copy too, or an NGF
            // quantity would answer at the first call's local law.
            let ngf = &request.options.ngf;
            request.options.ngf = ngf.over(&request.options.mu_i);
        }
        // What depends on the numbers, in PreparedEval::new's order; then the evaluation.
        // Nothing here calls back into Python, so the borrow cannot be taken twice.
        let checked = request.params.validate().and_then(|()| match mu_i {
            true => request.options.mu_i.validate(),
            false => Ok(()),
        });
        Ok(Some(checked.and_then(|()| request.outcome(request.evaluate()?))))
    })
}

/// Keeps `request` for the next call if every keyword was a plain scalar.
pub fn remember(
    quantity: &Bound<'_, PyString>,
    kwargs: Option<&Bound<'_, PyDict>>,
    request: &PreparedEval,
) -> PyResult<()> {
    let mut keys = Vec::new();
    if let Some(kwargs) = kwargs {
        for (key, value) in kwargs.iter() {
            let key = key.cast_into::<PyString>()?;
            let Ok(name) = Name::resolve(key.to_str()?) else { return Ok(()) };
            let slot = match name {
                Name::Param(spec) => Slot::Param(spec),
                Name::MuIParam(spec) => Slot::MuI(spec),
                Name::Input(input) => Slot::Input(input, input.spec().unit == Unit::Angle),
                _ if value.is_none() => Slot::Unset,
                _ => match (value.cast::<PyString>(), number(&value)) {
                    (Ok(text), _) => Slot::Text(text.to_str()?.to_string()),
                    (_, Some(v)) => Slot::Number(v.to_bits()),
                    _ => return Ok(()),
                },
            };
            if matches!(slot, Slot::Param(_) | Slot::MuI(_) | Slot::Input(..)) && number(&value).is_none() {
                return Ok(());
            }
            keys.push((key.unbind(), slot));
        }
    }
    LAST.set(Some(Last { quantity: quantity.clone().unbind(), keys, request: request.clone() }));
    Ok(())
}
