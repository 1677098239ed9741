//! `granshear.eval`: one quantity over NumPy-broadcast inputs and parameters.
//!
//! Why: the package used to parse its keywords itself and disagreed with the CLI (it
//! refused `mu_s`). Now every keyword — inputs, the paper's parameters, μ(I)'s, `method`,
//! `closure`, `mu_loose` — is resolved by the request layer ([`Name::resolve`]) into one
//! [`Settings`], checked by [`PreparedEval::new`] as the CLI's are, and evaluated by the
//! library's `evaluate_with` ([`PreparedEval::evaluate`]) and [`PreparedEval::outcome`]
//! per element, so a scalar call gives the CLI's value, unit, error and warnings by
//! construction.
//!
//! What: every input or parameter is a scalar or an array; the arrays broadcast together by
//! NumPy's rules (shapes aligned on the right, each axis equal or 1) and the quantity is
//! evaluated once per element of the broadcast shape, in C order, with the GIL released in
//! chunks ([`chunks`]) between which Ctrl-C is honoured. The settings are prepared from the
//! first element; an array parameter changes the request's fields per element. The first
//! element that fails raises, naming its index. Tested by `python/tests/` (broadcasting,
//! errors, agreement with `granshear eval --json` over the whole quantity table).

use crate::chunks::for_each_chunk;
use crate::errors::{emit_warnings, to_py_error, Stack};
use crate::last_request;
use granshear::analytic::heap_batch::{HeapColumn, HeapKernel};
use granshear::api::{EvalOutcome, Name, PreparedEval, Settings, Value};
use granshear::eval::{refuse_unused, Input, Quantity, Unit};
use granshear::model::inputs::ParamSpec;
use granshear::model::mu_i::MuIParams;
use granshear::{Error, Params};
use numpy::ndarray::IxDyn;
use numpy::{AllowTypeChange, PyArrayLikeDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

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
}

/// A numeric keyword as given: a number, or an array converted to float64.
pub enum Given<'py> {
    Number(f64),
    Array(PyArrayLikeDyn<'py, f64, AllowTypeChange>),
}

/// A number or an array of numbers; bools and strings are refused (`TypeError`).
pub fn given<'py>(name: &str, value: &Bound<'py, PyAny>) -> PyResult<Given<'py>> {
    if value.is_instance_of::<PyFloat>() {
        return Ok(Given::Number(value.extract::<f64>()?));
    }
    if value.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a number or an array of numbers, not bool"
        )));
    }
    if value.is_instance_of::<PyInt>() {
        return Ok(Given::Number(value.extract::<f64>()?));
    }
    if value.is_instance_of::<PyString>() || value.is_instance_of::<PyBytes>() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a number or an array of numbers, not a string"
        )));
    }
    value.extract::<PyArrayLikeDyn<'py, f64, AllowTypeChange>>().map(Given::Array).map_err(|_| {
        PyTypeError::new_err(format!(
            "{name} must be a number or an array of numbers, not {}",
            type_name(value)
        ))
    })
}

fn type_name(value: &Bound<'_, PyAny>) -> String {
    value.get_type().name().map_or_else(|_| "this type".to_string(), |n| n.to_string())
}

/// The name of a keyword, by the request layer's resolver; an unknown one is Python's
/// `TypeError` for an unexpected keyword, with the layer's list of known names.
pub fn resolve(function: &str, key: &str) -> PyResult<Name> {
    Name::resolve(key).map_err(|e| {
        PyTypeError::new_err(format!("{function}() got an unexpected keyword argument '{key}': {e}"))
    })
}

/// Sets an option (`closure`, `method`: text; `mu_loose`, `points`, `depth`: a number) from
/// a Python value; `None` leaves it unset.
pub fn set_option(settings: &mut Settings, name: Name, key: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
    if value.is_none() {
        return Ok(());
    }
    let set =
        |settings: &mut Settings, v: Value| settings.set_name(name, v).map_err(|e| to_py_error(&e, None));
    if let Ok(text) = value.cast::<PyString>() {
        return set(settings, Value::Text(text.to_str()?));
    }
    if value.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!("{key} must be a number or a name, not bool")));
    }
    match value.extract::<f64>() {
        Ok(v) => set(settings, Value::Number(v)),
        Err(_) => Err(PyTypeError::new_err(format!(
            "{key} must be a number or a name (one value per call), not {}",
            type_name(value)
        ))),
    }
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
#[derive(Default)]
struct Outcome {
    values: Vec<f64>,
    errors: Vec<f64>,
    exists: Vec<bool>,
    methods: Vec<&'static str>,
    /// (element, message), in element order.
    warnings: Vec<(usize, String)>,
}

/// The evaluation of one quantity over `n` elements: the request prepared from element 0,
/// and the columns that change it per element.
struct Batch<'a> {
    request: PreparedEval,
    /// Inputs that are arrays, with whether they are angles (degrees to radians).
    inputs: Vec<(Input, bool, Column<'a>)>,
    params: Vec<(&'static ParamSpec<Params>, Column<'a>)>,
    mu_i: Vec<(&'static ParamSpec<MuIParams>, Column<'a>)>,
    n: usize,
    full: bool,
}

impl Batch<'_> {
    /// The heap kernel when it applies (an array of angles, one parameter set, the
    /// default method and the paper's closure, `full=False`): the angle-free parts once,
    /// three libm calls an angle. `None` when it does not apply or an angle is out of range
    /// (the general loop then names it). A scalar call stays one library evaluation.
    fn heap_kernel(&self) -> Option<HeapKernel> {
        let columns = [
            (Quantity::HeapThickness, HeapColumn::Thickness),
            (Quantity::HeapSurfaceVelocity, HeapColumn::SurfaceVelocity),
            (Quantity::HeapFlux, HeapColumn::Flux),
        ];
        let column = columns.into_iter().find(|&(q, _)| q == self.request.quantity)?.1;
        let default = granshear::eval::Options::default();
        let options = &self.request.options;
        let plain = options.method == default.method
            && options.closure == default.closure
            && options.mu_loose.is_none();
        if self.n < 2 || self.full || !plain || !self.params.is_empty() || self.inputs.len() != 1 {
            return None;
        }
        HeapKernel::new(&self.request.params, column).ok()
    }

    /// Elements `range` by the heap kernel; `false` if one is outside its range.
    fn kernel_chunk(
        &self,
        kernel: &HeapKernel,
        range: std::ops::Range<usize>,
        values: &mut Vec<f64>,
    ) -> bool {
        let theta = &self.inputs[0].2;
        for i in range {
            match kernel.at(theta.at(i).to_radians()) {
                Some(v) => values.push(v),
                None => return false,
            }
        }
        true
    }

    /// Elements `range`, one library evaluation each, into `outcome`.
    fn chunk(
        &self,
        request: &mut PreparedEval,
        range: std::ops::Range<usize>,
        outcome: &mut Outcome,
    ) -> Result<(), (usize, Error)> {
        for i in range {
            for (spec, column) in &self.params {
                (spec.set)(&mut request.params, column.at(i));
            }
            if !self.mu_i.is_empty() {
                for (spec, column) in &self.mu_i {
                    (spec.set)(&mut request.options.mu_i, column.at(i));
                }
                request.options.mu_i.validate().map_err(|e| (i, e))?;
                // The nonlocal fluidity carries its own copy of the local law.
                let ngf = request.options.ngf;
                request.options.ngf = ngf.over(&request.options.mu_i);
            }
            for (input, angle, column) in &self.inputs {
                let v = column.at(i);
                request.inputs.set(*input, if *angle { v.to_radians() } else { v });
            }
            let evaluation = request.evaluate().map_err(|e| (i, e))?;
            let exists = evaluation.value.is_some();
            let method = evaluation.method;
            let element = request.outcome(evaluation).map_err(|e| (i, e))?;
            outcome.values.push(element.value.unwrap_or(f64::NAN));
            if self.full {
                outcome.errors.push(element.error_estimate.unwrap_or(f64::NAN));
                outcome.exists.push(exists);
                outcome.methods.push(method);
            }
            outcome.warnings.extend(element.warnings.into_iter().map(|w| (i, w)));
        }
        Ok(())
    }
}

/// Runs the batch: one call for a scalar, else chunks with the GIL released and Ctrl-C
/// checked between them.
fn run(py: Python<'_>, batch: &Batch<'_>) -> PyResult<Result<Outcome, (usize, Error)>> {
    let mut outcome = Outcome { values: Vec::with_capacity(batch.n), ..Outcome::default() };
    let mut request = batch.request.clone();
    if batch.n <= 1 {
        return Ok(batch.chunk(&mut request, 0..batch.n, &mut outcome).map(|()| outcome));
    }
    if let Some(kernel) = batch.heap_kernel() {
        let mut inside = true;
        for_each_chunk(py, batch.n, |range| {
            inside = batch.kernel_chunk(&kernel, range, &mut outcome.values);
            inside
        })?;
        if inside {
            return Ok(Ok(outcome));
        }
        outcome.values.clear(); // an angle out of range: the general loop names it
    }
    let mut failed = None;
    for_each_chunk(py, batch.n, |range| match batch.chunk(&mut request, range, &mut outcome) {
        Ok(()) => true,
        Err(e) => {
            failed = Some(e);
            false
        }
    })?;
    Ok(match failed {
        Some(e) => Err(e),
        None => Ok(outcome),
    })
}

/// Evaluates a quantity of the model over scalars or NumPy arrays.
///
/// `granshear.eval(quantity, *, full=False, **inputs_params_and_options)`: see the
/// package's documentation and `_granshear.pyi`.
#[pyfunction]
#[pyo3(signature = (quantity, *, full=false, **kwargs))]
pub fn eval<'py>(
    py: Python<'py>,
    quantity: &Bound<'py, PyString>,
    full: bool,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    if !full {
        if let Some(outcome) = last_request::repeat(quantity, kwargs)? {
            return scalar(py, outcome.map_err(|e| to_py_error(&e, None))?, false);
        }
    }
    let quantity_text = quantity;
    let quantity = quantity.to_str()?;
    let mut settings = Settings::new();
    let mut arrays: Vec<(Name, String, PyArrayLikeDyn<'py, f64, AllowTypeChange>)> = Vec::new();
    if let Some(kwargs) = kwargs {
        for (key, value) in kwargs.iter() {
            let key = key.cast::<PyString>()?.to_str()?;
            let name = resolve("eval", key)?;
            match name {
                Name::Input(_) | Name::Param(_) | Name::MuIParam(_) => match given(key, &value)? {
                    Given::Number(v) => {
                        settings.set_name(name, Value::Number(v)).map_err(|e| to_py_error(&e, None))?
                    }
                    Given::Array(a) => arrays.push((name, key.to_string(), a)),
                },
                Name::Points | Name::Depth => {
                    let q = Quantity::from_name(quantity).map_err(|e| to_py_error(&e, None))?;
                    let error = Error::UnusedInput {
                        consumer: q.name().to_string(),
                        unused: vec![name.code_name()],
                        reads: "inputs, parameters, method and closure (points and depth are a profile's)"
                            .into(),
                    };
                    return Err(to_py_error(&error, None));
                }
                _ => set_option(&mut settings, name, key, &value)?,
            }
        }
    }
    let shapes: Vec<(&str, Vec<usize>)> =
        arrays.iter().map(|(_, key, a)| (key.as_str(), a.shape().to_vec())).collect();
    let shape = broadcast_shape(&shapes)?;
    let n: usize = shape.iter().product();
    let mut columns: Vec<(Name, Column)> = Vec::with_capacity(arrays.len());
    for (name, key, a) in &arrays {
        let column = if a.len() == 1 {
            Column::Scalar(a.as_array().iter().copied().next().unwrap_or(f64::NAN))
        } else if a.shape() == shape.as_slice() && a.is_c_contiguous() {
            Column::Slice(a.as_slice().map_err(|e| PyValueError::new_err(format!("{key}: {e}")))?)
        } else {
            let view = a.as_array();
            let broadcast = view.broadcast(IxDyn(&shape)).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "{key} of shape {:?} does not broadcast to {shape:?}",
                    a.shape()
                ))
            })?;
            Column::Owned(broadcast.iter().copied().collect())
        };
        // The request is prepared from the first element (an empty broadcast evaluates
        // nothing, so its names are checked at a placeholder).
        let first = if n == 0 { 1.0 } else { column.at(0) };
        settings.set_name(*name, Value::Number(first)).map_err(|e| to_py_error(&e, None))?;
        columns.push((*name, column));
    }
    let any_array = !shape.is_empty();
    let at = |i: usize| any_array.then(|| index_text(i, &shape));
    let vary =
        columns.iter().any(|(name, c)| !matches!(name, Name::Input(_)) && !matches!(c, Column::Scalar(_)));
    let request = PreparedEval::new(quantity, &settings).map_err(|e| {
        // A bad parameter set from an array names its element; a bad name names none.
        let bad_set =
            Some(&e) == settings.params().err().as_ref() || Some(&e) == settings.mu_i().err().as_ref();
        to_py_error(&e, at(0).filter(|_| vary && bad_set && n > 0))
    })?;
    let q = request.quantity;
    refuse_unused(q.name(), &request.inputs, q.inputs()).map_err(|e| to_py_error(&e, None))?;
    if let Some(missing) = q.inputs().iter().find(|i| request.inputs.get(**i).is_none()) {
        let error = Error::MissingInput { quantity: q.name().to_string(), name: missing.name() };
        return Err(to_py_error(&error, None));
    }
    let mut batch = Batch { request, inputs: Vec::new(), params: Vec::new(), mu_i: Vec::new(), n, full };
    for (name, column) in columns {
        if matches!(column, Column::Scalar(_)) {
            continue; // set once in the request
        }
        match name {
            Name::Input(input) => batch.inputs.push((input, input.spec().unit == Unit::Angle, column)),
            Name::Param(spec) => batch.params.push((spec, column)),
            Name::MuIParam(spec) => batch.mu_i.push((spec, column)),
            _ => {}
        }
    }
    if shape.is_empty() {
        let outcome = batch.request.evaluate().and_then(|e| batch.request.outcome(e));
        let value = scalar(py, outcome.map_err(|e| to_py_error(&e, None))?, full)?;
        if !full {
            last_request::remember(quantity_text, kwargs, &batch.request)?;
        }
        return Ok(value);
    }
    let outcome = run(py, &batch)?.map_err(|(i, e)| to_py_error(&e, at(i)))?;
    emit_warnings(py, &outcome.warnings, &shape, n, Stack::Direct)?;
    if !full {
        return float_or_array(py, outcome.values, &shape);
    }
    let dict = PyDict::new(py);
    dict.set_item("value", float_or_array(py, outcome.values, &shape)?)?;
    dict.set_item("unit", q.unit().cli())?;
    dict.set_item("error_estimate", float_or_array(py, outcome.errors, &shape)?)?;
    let method = methods(py, &outcome.methods, &shape)?;
    let exists = numpy::PyArray1::from_vec(py, outcome.exists).reshape(shape.clone())?;
    dict.set_item("exists", exists)?;
    let list = PyList::empty(py);
    for (i, message) in &outcome.warnings {
        list.append((PyTuple::new(py, unravel(*i, &shape))?, message))?;
    }
    dict.set_item("warnings", list)?;
    dict.set_item("method", method)?;
    dict.set_item("quantity", q.name())?;
    Ok(dict.into_any())
}

/// One element's outcome (the library's evaluation, the request layer's outcome): its
/// warnings issued, the value as a float (NaN where the quantity does not exist); with
/// `full`, the outcome's JSON object (`granshear eval --json`'s fields) with `value` and
/// `error_estimate` NaN for `null`, and `exists`.
fn scalar<'py>(py: Python<'py>, outcome: EvalOutcome, full: bool) -> PyResult<Bound<'py, PyAny>> {
    if !outcome.warnings.is_empty() {
        let warnings: Vec<(usize, String)> = outcome.warnings.iter().map(|w| (0, w.clone())).collect();
        emit_warnings(py, &warnings, &[], 1, Stack::Direct)?;
    }
    let value = PyFloat::new(py, outcome.value.unwrap_or(f64::NAN));
    if !full {
        return Ok(value.into_any());
    }
    let dict = crate::from_json(py, &outcome)?.cast_into::<PyDict>()?;
    dict.set_item("exists", outcome.value.is_some())?;
    dict.set_item("value", value)?;
    dict.set_item("error_estimate", outcome.error_estimate.unwrap_or(f64::NAN))?;
    Ok(dict.into_any())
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
        return Ok(PyString::new(py, first).into_any());
    }
    let numpy = py.import("numpy")?;
    let kwargs = PyDict::new(py);
    kwargs.set_item("dtype", "object")?;
    numpy.call_method("array", (methods.to_vec(),), Some(&kwargs))?.call_method1("reshape", (shape.to_vec(),))
}
