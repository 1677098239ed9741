//! `granshear.eval`: one quantity over NumPy-broadcast inputs and parameters.
//!
//! Every keyword argument is a scalar or an array; the arrays broadcast together by NumPy's
//! rules (shapes aligned on the right, each axis equal or 1) and the quantity is evaluated
//! once per element of the broadcast shape, in C order, with the GIL released. Parameter
//! sets are validated once when the parameters are scalars, and per element only where an
//! array parameter changes the set. The first element that fails raises, naming its index.

use crate::errors::{to_py_error, GranshearWarning};
use crate::heap_kernel::HeapKernel;
use crate::library::{self, ClosureChoice, INPUTS, PARAM_NAMES};
use granshear::eval::{Input, Inputs, Options, Quantity};
use granshear::{Error, Params};
use numpy::ndarray::IxDyn;
use numpy::{AllowTypeChange, PyArrayLikeDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use std::ffi::CString;

/// One argument's values over the broadcast shape.
enum Column<'a> {
    /// The same value everywhere.
    Scalar(f64),
    /// A C-contiguous array of the broadcast shape, read in place.
    Slice(&'a [f64]),
    /// An array broadcast to the shape (or not contiguous), copied in C order.
    Owned(Vec<f64>),
}

impl Column<'_> {
    fn at(&self, i: usize) -> f64 {
        match self {
            Column::Scalar(v) => *v,
            Column::Slice(s) => s[i],
            Column::Owned(v) => v[i],
        }
    }

    fn is_scalar(&self) -> bool {
        matches!(self, Column::Scalar(_))
    }
}

/// A keyword argument as given: a number, or an array converted to float64.
enum Given<'py> {
    Number(f64),
    Array(PyArrayLikeDyn<'py, f64, AllowTypeChange>),
}

/// Which field a keyword names.
#[derive(Clone, Copy)]
enum Slot {
    Input(Input),
    Param(usize),
}

fn slot_of(name: &str) -> Option<Slot> {
    if let Some(input) = INPUTS.iter().find(|i| i.name() == name) {
        return Some(Slot::Input(*input));
    }
    PARAM_NAMES.iter().position(|p| *p == name).map(Slot::Param)
}

fn given<'py>(name: &str, value: &Bound<'py, PyAny>) -> PyResult<Given<'py>> {
    if value.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a number or an array of numbers, not bool"
        )));
    }
    if value.is_instance_of::<PyString>() || value.is_instance_of::<PyBytes>() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a number or an array of numbers, not a string"
        )));
    }
    if value.is_instance_of::<PyFloat>() || value.is_instance_of::<PyInt>() {
        return Ok(Given::Number(value.extract::<f64>()?));
    }
    value.extract::<PyArrayLikeDyn<'py, f64, AllowTypeChange>>().map(Given::Array).map_err(|_| {
        PyTypeError::new_err(format!(
            "{name} must be a number or an array of numbers, not {}",
            value.get_type().name().map_or_else(|_| "this type".to_string(), |n| n.to_string())
        ))
    })
}

/// NumPy's broadcast shape of `shapes`, or a `ValueError` naming the two that clash.
fn broadcast_shape(shapes: &[(&str, Vec<usize>)]) -> PyResult<Vec<usize>> {
    let ndim = shapes.iter().map(|(_, s)| s.len()).max().unwrap_or(0);
    let mut shape = vec![1usize; ndim];
    let mut owner: Vec<Option<usize>> = vec![None; ndim];
    for (k, (_, s)) in shapes.iter().enumerate() {
        for (axis, &extent) in s.iter().enumerate() {
            let axis = axis + ndim - s.len();
            if extent == shape[axis] || extent == 1 {
                continue;
            }
            if shape[axis] == 1 {
                shape[axis] = extent;
                owner[axis] = Some(k);
                continue;
            }
            let other = owner[axis].map_or("?", |o| shapes[o].0);
            return Err(PyValueError::new_err(format!(
                "shape mismatch: {} of shape {:?} and {} of shape {:?} cannot be broadcast together",
                other,
                owner[axis].map_or(&[][..], |o| &shapes[o].1[..]),
                shapes[k].0,
                s
            )));
        }
    }
    Ok(shape)
}

/// The index of flat element `i` of `shape`, in C order.
fn unravel(i: usize, shape: &[usize]) -> Vec<usize> {
    let mut rest = i;
    let mut index = vec![0usize; shape.len()];
    for (axis, &extent) in shape.iter().enumerate().rev() {
        index[axis] = rest % extent.max(1);
        rest /= extent.max(1);
    }
    index
}

/// The index of flat element `i` of `shape` (C order), as Python prints a tuple.
pub fn index_text(i: usize, shape: &[usize]) -> String {
    let index = unravel(i, shape);
    match index.as_slice() {
        [only] => format!("({only},)"),
        _ => format!("({})", index.iter().map(|k| k.to_string()).collect::<Vec<_>>().join(", ")),
    }
}

/// What the element loop produced.
struct Outcome {
    values: Vec<f64>,
    errors: Vec<f64>,
    exists: Vec<bool>,
    methods: Vec<&'static str>,
    /// (element, message), in element order.
    warnings: Vec<(usize, String)>,
}

/// The evaluation of one quantity over `n` elements.
struct Batch<'a> {
    quantity: Quantity,
    options: Options,
    paper_analytic: bool,
    inputs: Vec<(Input, Column<'a>)>,
    params: [Column<'a>; 6],
    n: usize,
    full: bool,
}

impl Batch<'_> {
    fn params_vary(&self) -> bool {
        self.params.iter().any(|c| !c.is_scalar())
    }

    fn params_at(&self, i: usize) -> Params {
        let mut v = [0.0; 6];
        for (slot, column) in v.iter_mut().zip(&self.params) {
            *slot = column.at(i);
        }
        library::params_from(&v)
    }

    /// The heap kernel when it applies (an array of angles, one parameter set, default
    /// method, paper's closure, `full=False`): the angle-free parts once, three libm calls an
    /// angle. `None` when it does not apply or an angle is out of range (the general loop
    /// then names it). A scalar call stays one library evaluation, the CLI's bits.
    fn heap_fast_path(&self) -> Option<Vec<f64>> {
        let column = library::heap_column(self.quantity)?;
        if self.n < 2 || self.full || !self.paper_analytic || self.params_vary() {
            return None;
        }
        let theta = &self.inputs.iter().find(|(i, _)| *i == Input::Theta)?.1;
        let kernel = HeapKernel::new(&self.params_at(0), column).ok()?;
        (0..self.n).map(|i| kernel.at(theta.at(i).to_radians())).collect()
    }

    fn run(&self) -> Result<Outcome, (Option<usize>, Error)> {
        let mut outcome = Outcome {
            values: Vec::with_capacity(self.n),
            errors: Vec::new(),
            exists: Vec::new(),
            methods: Vec::new(),
            warnings: Vec::new(),
        };
        if let Some(values) = self.heap_fast_path() {
            outcome.values = values;
            return Ok(outcome);
        }
        let vary = self.params_vary();
        let mut params = self.params_at(0);
        // One parameter set: validated once, and a bad one names no element.
        params.validate().map_err(|e| (if vary { Some(0) } else { None }, e))?;
        let angle = self.quantity.is_angle();
        let to_output = |v: f64| if angle { v.to_degrees() } else { v };
        for i in 0..self.n {
            if vary && i > 0 {
                let here = self.params_at(i);
                if library::params_values(&here).map(f64::to_bits)
                    != library::params_values(&params).map(f64::to_bits)
                {
                    here.validate().map_err(|e| (Some(i), e))?;
                    params = here;
                }
            }
            let mut inputs = Inputs::default();
            for (input, column) in &self.inputs {
                library::set_input(&mut inputs, *input, column.at(i));
            }
            let evaluation = library::evaluate(self.quantity, &params, &inputs, &self.options)
                .map_err(|e| (Some(i), e))?;
            outcome.values.push(evaluation.value.map_or(f64::NAN, to_output));
            if self.full {
                outcome.errors.push(evaluation.error_estimate.map_or(f64::NAN, to_output));
                outcome.exists.push(evaluation.value.is_some());
                outcome.methods.push(evaluation.method);
            }
            outcome.warnings.extend(evaluation.warnings.into_iter().map(|w| (i, w)));
        }
        Ok(outcome)
    }
}

/// Parses `method=` and `closure=`/`mu_loose=` into the library's options.
pub fn parse_options(
    method: Option<&str>,
    closure: Option<&str>,
    mu_loose: Option<f64>,
) -> PyResult<(Options, bool)> {
    let numeric = match method {
        None | Some("analytic") => false,
        Some("numeric") => true,
        Some(other) => {
            return Err(PyValueError::new_err(format!(
                "method must be 'analytic' or 'numeric', not {other:?}"
            )))
        }
    };
    let choice = match (closure, mu_loose) {
        (None | Some("paper"), None) => ClosureChoice::Paper,
        (None | Some("linear-friction"), Some(mu_loose)) => ClosureChoice::LinearFriction { mu_loose },
        (Some("paper"), Some(_)) => {
            return Err(PyValueError::new_err(
                "mu_loose sets the linear-friction closure; it does not apply to closure='paper'",
            ))
        }
        (Some("linear-friction"), None) => {
            return Err(PyValueError::new_err(
                "closure='linear-friction' needs mu_loose, the friction μ(φm) at the loosest compaction",
            ))
        }
        (Some(other), _) => {
            return Err(PyValueError::new_err(format!(
                "closure must be 'paper' or 'linear-friction', not {other:?}"
            )))
        }
    };
    Ok((library::options(numeric, choice), !numeric && choice == ClosureChoice::Paper))
}

/// At most this many distinct warning messages are issued by one call; the rest are
/// counted in one last warning (`full=True` lists them all).
const DISTINCT_WARNINGS: usize = 5;

/// Issues the warnings of an evaluation through Python's `warnings` module, one per
/// distinct message (with how many elements and the first index, for arrays).
pub fn emit_warnings(
    py: Python<'_>,
    warnings: &[(usize, String)],
    shape: &[usize],
    n: usize,
) -> PyResult<()> {
    let mut distinct: Vec<(&str, usize, usize)> = Vec::new();
    for (i, message) in warnings {
        match distinct.iter_mut().find(|(m, _, _)| m == message) {
            Some(entry) => entry.1 += 1,
            None => distinct.push((message, 1, *i)),
        }
    }
    let category = py.get_type::<GranshearWarning>();
    let more = distinct.len().saturating_sub(DISTINCT_WARNINGS);
    let left_out: usize = distinct.iter().skip(DISTINCT_WARNINGS).map(|d| d.1).sum();
    for (message, count, first) in distinct.into_iter().take(DISTINCT_WARNINGS) {
        let text = if shape.is_empty() {
            message.to_string()
        } else {
            format!("{message} (at {count} of {n} elements, first at index {})", index_text(first, shape))
        };
        let text = CString::new(text.replace('\0', " ")).map_err(|e| PyValueError::new_err(e.to_string()))?;
        PyErr::warn(py, category.as_any(), &text, 2)?;
    }
    if more > 0 {
        let text = format!(
            "and {more} more distinct warnings at {left_out} elements; full=True lists every warning"
        );
        let text = CString::new(text).map_err(|e| PyValueError::new_err(e.to_string()))?;
        PyErr::warn(py, category.as_any(), &text, 2)?;
    }
    Ok(())
}

/// Evaluates a quantity of the model over scalars or NumPy arrays.
///
/// `granshear.eval(quantity, *, method=None, closure=None, mu_loose=None, full=False,
/// **inputs_and_params)`: see the package's documentation and `granshear.pyi`.
#[pyfunction]
#[pyo3(signature = (quantity, *, method=None, closure=None, mu_loose=None, full=false, **kwargs))]
pub fn eval<'py>(
    py: Python<'py>,
    quantity: &str,
    method: Option<&str>,
    closure: Option<&str>,
    mu_loose: Option<f64>,
    full: bool,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let q = Quantity::from_name(quantity).map_err(|e| to_py_error(&e, None))?;
    let (options, paper_analytic) = parse_options(method, closure, mu_loose)?;
    let mut given_args: Vec<(String, Slot, Given<'py>)> = Vec::new();
    if let Some(kwargs) = kwargs {
        for (key, value) in kwargs.iter() {
            let name: String = key.extract()?;
            let slot = slot_of(&name).ok_or_else(|| {
                PyTypeError::new_err(format!(
                    "eval() got an unexpected keyword argument '{name}'; inputs are {}, parameters {}",
                    INPUTS.iter().map(|i| i.name()).collect::<Vec<_>>().join(", "),
                    PARAM_NAMES.join(", ")
                ))
            })?;
            if let Slot::Input(input) = slot {
                if !q.inputs().contains(&input) {
                    return Err(PyValueError::new_err(format!(
                        "{} does not use the input {name}; it reads {}",
                        q.name(),
                        uses(q)
                    )));
                }
            }
            given_args.push((name, slot, given(key.extract::<String>()?.as_str(), &value)?));
        }
    }
    for input in q.inputs() {
        if !given_args.iter().any(|(_, s, _)| matches!(s, Slot::Input(i) if i == input)) {
            return Err(to_py_error(&library::missing_input(q, *input), None));
        }
    }
    let shapes: Vec<(&str, Vec<usize>)> = given_args
        .iter()
        .filter_map(|(name, _, g)| match g {
            Given::Array(a) => Some((name.as_str(), a.shape().to_vec())),
            Given::Number(_) => None,
        })
        .collect();
    let shape = broadcast_shape(&shapes)?;
    let n: usize = shape.iter().product();
    let any_array = !shapes.is_empty();

    let mut params: [Column; 6] = library::params_values(&Params::default()).map(Column::Scalar);
    let mut inputs: Vec<(Input, Column)> = Vec::new();
    for (name, slot, g) in &given_args {
        let column = match g {
            Given::Number(v) => Column::Scalar(*v),
            Given::Array(a) if a.len() == 1 => {
                Column::Scalar(a.as_array().iter().copied().next().unwrap_or(f64::NAN))
            }
            Given::Array(a) if a.shape() == shape.as_slice() && a.is_c_contiguous() => {
                Column::Slice(a.as_slice().map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?)
            }
            Given::Array(a) => {
                let view = a.as_array();
                let broadcast = view.broadcast(IxDyn(&shape)).ok_or_else(|| {
                    PyValueError::new_err(format!(
                        "{name} of shape {:?} does not broadcast to {shape:?}",
                        a.shape()
                    ))
                })?;
                Column::Owned(broadcast.iter().copied().collect())
            }
        };
        match slot {
            Slot::Input(input) => inputs.push((*input, column)),
            Slot::Param(k) => params[*k] = column,
        }
    }
    let batch = Batch { quantity: q, options, paper_analytic, inputs, params, n, full };
    let outcome = if any_array && n > 1 { py.detach(|| batch.run()) } else { batch.run() };
    let outcome =
        outcome.map_err(|(i, e)| to_py_error(&e, i.filter(|_| any_array).map(|i| index_text(i, &shape))))?;
    emit_warnings(py, &outcome.warnings, &shape, n)?;
    if !full {
        return float_or_array(py, outcome.values, &shape);
    }
    let dict = PyDict::new(py);
    dict.set_item("value", float_or_array(py, outcome.values, &shape)?)?;
    dict.set_item("error_estimate", float_or_array(py, outcome.errors, &shape)?)?;
    let method = methods(py, &outcome.methods, &shape)?;
    if shape.is_empty() {
        dict.set_item("exists", outcome.exists.first().copied().unwrap_or(false))?;
        let messages: Vec<&str> = outcome.warnings.iter().map(|(_, m)| m.as_str()).collect();
        dict.set_item("warnings", messages)?;
    } else {
        let exists = numpy::PyArray1::from_vec(py, outcome.exists).reshape(shape.clone())?;
        dict.set_item("exists", exists)?;
        let list = PyList::empty(py);
        for (i, message) in &outcome.warnings {
            list.append((index_tuple(py, *i, &shape)?, message))?;
        }
        dict.set_item("warnings", list)?;
    }
    dict.set_item("method", method)?;
    Ok(dict.into_any())
}

/// "theta, z" or "no inputs".
fn uses(q: Quantity) -> String {
    if q.inputs().is_empty() {
        "no inputs (only parameters)".to_string()
    } else {
        q.inputs().iter().map(|i| i.name()).collect::<Vec<_>>().join(", ")
    }
}

fn index_tuple<'py>(py: Python<'py>, i: usize, shape: &[usize]) -> PyResult<Bound<'py, PyTuple>> {
    PyTuple::new(py, unravel(i, shape))
}

/// A Python float for the empty shape, else a float64 array of the shape.
fn float_or_array<'py>(py: Python<'py>, values: Vec<f64>, shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    if shape.is_empty() {
        return Ok(PyFloat::new(py, values.first().copied().unwrap_or(f64::NAN)).into_any());
    }
    Ok(numpy::PyArray1::from_vec(py, values).reshape(shape.to_vec())?.into_any())
}

/// The method: one string when every element used the same, else an object array of them.
fn methods<'py>(py: Python<'py>, methods: &[&'static str], shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    let first = methods.first().copied().unwrap_or("");
    if methods.iter().all(|m| *m == first) {
        return Ok(pyo3::types::PyString::new(py, first).into_any());
    }
    let numpy = py.import("numpy")?;
    let kwargs = PyDict::new(py);
    kwargs.set_item("dtype", "object")?;
    numpy.call_method("array", (methods.to_vec(),), Some(&kwargs))?.call_method1("reshape", (shape.to_vec(),))
}
