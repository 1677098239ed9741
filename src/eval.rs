//! Every quantity of the model by name: what `granshear eval QUANTITY` computes.
//!
//! [`Quantity::ALL`] lists them with the inputs each needs; [`evaluate`] computes one from
//! [`Params`] and [`Inputs`] and returns an [`Evaluation`] that says how it was computed.
//! Angles are radians here (the CLI converts from and to degrees).
//!
//! Each quantity is declared once, in its flow's file (`src/flows/`), with the functions that
//! compute it; this module only checks the inputs, chooses the path (closed form, general
//! path for the paper's closure, general path for another closure) and calls that path's
//! function, holding no per-flow or per-quantity code.
//!
//! ```
//! use granshear::{Params, eval::{evaluate, Inputs, Quantity}};
//! let q = Quantity::from_name("heap-thickness")?;
//! let inputs = Inputs { theta: Some(25f64.to_radians()), ..Inputs::default() };
//! let result = evaluate(q, &Params::default(), &inputs)?;
//! assert!(result.value.unwrap() > 1.0);
//! # Ok::<(), granshear::Error>(())
//! ```

use crate::error::{Error, Result};
use crate::flows::{no_general_path, Request};
use crate::model::{PaperClosure, Params};

pub use crate::flows::quantity::{refuse_unused, Evaluation, Quantity};
pub use crate::flows::request::{Method, Options, Rheology};
pub use crate::model::inputs::{Input, Inputs, Unit};

/// Computes `quantity` for `params` from the inputs it needs, by the default method
/// (closed forms of the paper's closure where they exist).
///
/// A missing input is an [`Error::MissingInput`]; an input outside its range an
/// [`Error::OutOfRange`] that names it; an input given that the quantity does not read an
/// [`Error::UnusedInput`].
///
/// ```
/// use granshear::{Params, Error, eval::{evaluate, Inputs, Quantity}};
/// let err = evaluate(Quantity::HeapPhi, &Params::default(), &Inputs::default()).unwrap_err();
/// assert!(matches!(err, Error::MissingInput { name: "theta", .. }));
/// ```
pub fn evaluate(quantity: Quantity, params: &Params, inputs: &Inputs) -> Result<Evaluation> {
    evaluate_with(quantity, params, inputs, &Options::default())
}

/// Computes `quantity` with a chosen method and closure.
///
/// ```
/// use granshear::{Params, eval::{evaluate, evaluate_with, Inputs, Method, Options, Quantity}};
/// let p = Params::default();
/// let inputs = Inputs { theta: Some(0.45), ..Inputs::default() };
/// let exact = evaluate(Quantity::HeapFlux, &p, &inputs)?.value.unwrap();
/// let options = Options { method: Method::Numeric, ..Options::default() };
/// let numeric = evaluate_with(Quantity::HeapFlux, &p, &inputs, &options)?;
/// assert!((numeric.value.unwrap() / exact - 1.0).abs() < 1e-12);
/// assert!(numeric.error_estimate.is_some());
/// // A root by Brent says so, and its bracket bounds the error against the closed form.
/// let s = Inputs { s: Some(0.9), ..Inputs::default() };
/// let star = evaluate_with(Quantity::GravityPhiStar, &p, &s, &options)?;
/// let exact = evaluate(Quantity::GravityPhiStar, &p, &s)?.value.unwrap();
/// assert!(star.method.contains("Brent"));
/// assert!((star.value.unwrap() - exact).abs() <= star.error_estimate.unwrap());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn evaluate_with(
    quantity: Quantity,
    params: &Params,
    inputs: &Inputs,
    options: &Options,
) -> Result<Evaluation> {
    params.validate()?;
    refuse_unused(quantity.name(), inputs, quantity.inputs())?;
    let spec = options.closure_spec()?;
    let request = Request::new(quantity.name(), params, &options.mu_i, inputs).with_ngf(&options.ngf);
    if quantity.rheology() != Rheology::Paper {
        // Another model (μ(I), the nonlocal fluidity, the glass-bead fits) reads no closure
        // of the paper's and has closed forms only.
        if !spec.is_paper() {
            return Err(Error::Conflict {
                first: "closure",
                second: "quantity",
                detail: format!(
                    "{} does not read a closure of the paper's model; drop --closure",
                    quantity.name()
                ),
            });
        }
        let closed = quantity.closed_form().filter(|_| options.method != Method::Numeric);
        let Some(closed) = closed else {
            return Err(Error::Unavailable {
                quantity: quantity.name().to_string(),
                reason: "it is a closed form with no numeric path; use the default method".to_string(),
            });
        };
        return closed(&request);
    }
    match (quantity.closed_form(), quantity.general()) {
        (Some(closed), _) if spec.is_paper() && options.method == Method::Analytic => closed(&request),
        (_, Some(general)) if spec.is_paper() => (general.paper)(&PaperClosure::new(*params)?, &request),
        (_, Some(general)) => (general.any)(&spec.build(params)?, &request),
        (_, None) => Err(no_general_path(quantity)),
    }
}
