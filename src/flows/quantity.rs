//! A named quantity of the model ([`Quantity`]), what it is declared with
//! ([`QuantitySpec`]), and what evaluating one gives ([`Evaluation`]).
//!
//! A quantity is declared once, in its flow's file, by the `flow!` macro of
//! [`crate::flows::spec`]: its name, inputs, unit and summary, and the functions that compute
//! it — in closed form (`closed:`), on the general path for any closure (`general:`), or
//! both. Which paths it has is which functions are set; nothing dispatches on it by a match,
//! so there is no fallback arm to miss and no table to keep in step with the flows. Each
//! declaration is an associated constant, `Quantity::HeapFlux`, and [`Quantity::ALL`]
//! (in `flows/mod.rs`) gathers them from the registry at compile time.
//!
//! Tested by the doctests, `tests/registry.rs` (names unique, every quantity evaluable on
//! the paths it declares) and every test that evaluates a quantity by name.

use super::estimate::Estimate;
use super::request::{Request, Rheology};
use crate::error::{Error, Result};
use crate::model::inputs::{Input, Inputs, Unit};
use crate::model::{AnyClosure, PaperClosure};
use serde::Serialize;

/// The result of one evaluation.
///
/// ```
/// use granshear::{Params, eval::{evaluate, Inputs, Quantity}};
/// let r = evaluate(Quantity::ThetaMin, &Params::default(), &Inputs::default())?;
/// assert_eq!(r.method, "closed form: tan(theta_min) = mu");
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// The value (radians for angles), or `None` where the quantity does not exist for
    /// these inputs (e.g. no localization depth when the shear does not localize).
    pub value: Option<f64>,
    /// How it was computed (closed form and equation, or numeric method).
    pub method: &'static str,
    /// An estimate of the absolute error, where the method gives one. Closed forms in
    /// floating point give none; their measured error is in docs/accuracy.md.
    pub error_estimate: Option<f64>,
    /// Validity warnings (e.g. a compaction outside the dense range).
    pub warnings: Vec<String>,
}

impl Evaluation {
    /// A closed-form value: no error estimate, no warning.
    pub fn closed_form(value: f64, method: &'static str) -> Self {
        Evaluation { value: Some(value), method, error_estimate: None, warnings: Vec::new() }
    }

    /// A value with its error estimate and no warning.
    pub fn solved(value: f64, error_estimate: f64, method: &'static str) -> Self {
        Evaluation { value: Some(value), method, error_estimate: Some(error_estimate), warnings: Vec::new() }
    }

    /// A problem type's [`Estimate`], warning when its method fell short of its tolerance.
    pub fn estimated(estimate: Estimate, method: &'static str) -> Self {
        let mut warnings = Vec::new();
        if !estimate.converged {
            warnings.push(format!(
                "quadrature did not reach its tolerance after {} evaluations",
                estimate.evaluations
            ));
        }
        if estimate.value == 0.0 && estimate.error_estimate.is_some_and(|e| e > 0.0) {
            // A deep-layer value below what a double carries (see FreeSurface::velocity_at_depth).
            warnings.push(format!(
                "underflow: the value is below {:e}, given as 0",
                estimate.error_estimate.unwrap_or_default()
            ));
        }
        Evaluation { value: Some(estimate.value), method, error_estimate: estimate.error_estimate, warnings }
    }
}

/// A quantity computed by closed forms: of the paper's closure, or of its flow's own model.
pub(crate) type ClosedFn = fn(&Request) -> Result<Evaluation>;

/// A quantity on the general path, for the paper's closure and for any closure: one generic
/// function instantiated twice (no indirect call per closure evaluation for the paper's).
#[derive(Clone, Copy)]
pub(crate) struct GeneralFn {
    /// For the paper's closure (statically dispatched).
    pub(crate) paper: fn(&PaperClosure, &Request) -> Result<Evaluation>,
    /// For any closure a [`ClosureSpec`](crate::model::ClosureSpec) builds.
    pub(crate) any: fn(&AnyClosure, &Request) -> Result<Evaluation>,
}

/// What a quantity is declared with, in its flow's file (the `flow!` macro).
pub(crate) struct QuantitySpec {
    /// Its Rust name (`HeapFlux`), for `Debug`.
    pub(crate) variant: &'static str,
    /// Its CLI name (`heap-flux`).
    pub(crate) name: &'static str,
    /// The inputs it reads.
    pub(crate) inputs: &'static [Input],
    /// The unit of its value.
    pub(crate) unit: Unit,
    /// One line saying what it is.
    pub(crate) summary: &'static str,
    /// The name of the flow that declares it.
    pub(crate) flow: &'static str,
    /// The model of that flow.
    pub(crate) rheology: Rheology,
    /// Its closed form, if it has one.
    pub(crate) closed_form: Option<ClosedFn>,
    /// Its general path, if it has one.
    pub(crate) general: Option<GeneralFn>,
}

/// A named quantity of the model: `Quantity::HeapFlux`, …, [`Quantity::ALL`], or
/// [`Quantity::from_name`].
///
/// ```
/// use granshear::eval::{Input, Quantity, Unit};
/// let q = Quantity::HeapFlux;
/// assert_eq!((q.name(), q.inputs(), q.unit()), ("heap-flux", &[Input::Theta][..], Unit::Flux));
/// assert_eq!(format!("{q:?}"), "HeapFlux");
/// assert!(Quantity::ALL.contains(&q));
/// ```
#[derive(Clone, Copy)]
pub struct Quantity(pub(crate) &'static QuantitySpec);

impl PartialEq for Quantity {
    fn eq(&self, other: &Self) -> bool {
        // Names are unique (tests/registry.rs); the pointers are equal in practice, but a
        // constant's data may be duplicated across codegen units, so the name decides.
        std::ptr::eq(self.0, other.0) || self.0.name == other.0.name
    }
}

impl Eq for Quantity {}

impl std::hash::Hash for Quantity {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.0.name.hash(state);
    }
}

impl std::fmt::Debug for Quantity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0.variant)
    }
}

impl Quantity {
    /// The CLI name (`heap-thickness`, …).
    ///
    /// ```
    /// assert_eq!(granshear::eval::Quantity::HeapFlux.name(), "heap-flux");
    /// ```
    pub fn name(self) -> &'static str {
        self.0.name
    }

    /// The inputs it needs.
    ///
    /// ```
    /// use granshear::eval::{Input, Quantity};
    /// assert_eq!(Quantity::HeapPhi.inputs(), &[Input::Theta, Input::Z]);
    /// ```
    pub fn inputs(self) -> &'static [Input] {
        self.0.inputs
    }

    /// The unit of its value (an angle is radians in the library, degrees in the CLI).
    ///
    /// ```
    /// use granshear::eval::{Quantity, Unit};
    /// assert_eq!(Quantity::HeapFlux.unit(), Unit::Flux);
    /// assert_eq!(Quantity::PlaneShearRate.unit().cli(), "√(g/D)");
    /// ```
    pub fn unit(self) -> Unit {
        self.0.unit
    }

    /// One line saying what it is.
    ///
    /// ```
    /// assert!(granshear::eval::Quantity::HeapThickness.summary().contains("ltetha"));
    /// ```
    pub fn summary(self) -> &'static str {
        self.0.summary
    }

    /// The model it belongs to, its flow's.
    ///
    /// ```
    /// use granshear::eval::{Quantity, Rheology};
    /// assert_eq!(Quantity::MuIPlateFlux.rheology(), Rheology::MuI);
    /// assert_eq!(Quantity::PlaneEffectiveFriction.rheology(), Rheology::Paper);
    /// assert_eq!(Quantity::DataHStop.rheology(), Rheology::Data);
    /// ```
    pub fn rheology(self) -> Rheology {
        self.0.rheology
    }

    /// Whether the paper's closure (or the flow's own model) gives it in closed form;
    /// else only the general path does.
    ///
    /// ```
    /// use granshear::eval::Quantity;
    /// assert!(Quantity::HeapFlux.has_closed_form() && !Quantity::PlateFlux.has_closed_form());
    /// ```
    pub fn has_closed_form(self) -> bool {
        self.0.closed_form.is_some()
    }

    /// Whether it is computed on the general path, for any closure (else only the closed
    /// form of the paper's closure or of the flow's own model gives it).
    ///
    /// ```
    /// use granshear::eval::Quantity;
    /// assert!(Quantity::HeapFlux.has_general_path() && !Quantity::HeapThickness.has_general_path());
    /// ```
    pub fn has_general_path(self) -> bool {
        self.0.general.is_some()
    }

    /// Its closed form, if it has one.
    pub(crate) fn closed_form(self) -> Option<ClosedFn> {
        self.0.closed_form
    }

    /// Its general path, if it has one.
    pub(crate) fn general(self) -> Option<GeneralFn> {
        self.0.general
    }

    /// Whether its value is an angle (radians in the library, degrees in the CLI).
    ///
    /// ```
    /// assert!(granshear::eval::Quantity::ThetaMax.is_angle());
    /// ```
    pub fn is_angle(self) -> bool {
        self.unit() == Unit::Angle
    }

    /// The quantity of a CLI name.
    ///
    /// ```
    /// use granshear::eval::Quantity;
    /// assert_eq!(Quantity::from_name("theta-max")?, Quantity::ThetaMax);
    /// assert!(Quantity::from_name("theta-mux").is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn from_name(name: &str) -> Result<Quantity> {
        Quantity::ALL.iter().copied().find(|q| q.name() == name).ok_or_else(|| Error::UnknownQuantity {
            name: name.to_string(),
            known: Quantity::ALL.iter().map(|q| q.name()).collect::<Vec<_>>().join(", "),
        })
    }
}

/// An [`Error::UnusedInput`] naming every input given that `reads` does not contain.
///
/// ```
/// use granshear::{Error, eval::{refuse_unused, Input, Inputs}};
/// let inputs = Inputs { theta: Some(0.4), p: Some(3.0), z: Some(9.0), ..Inputs::default() };
/// let err = refuse_unused("heap-thickness", &inputs, &[Input::Theta]).unwrap_err();
/// assert!(matches!(err, Error::UnusedInput { ref unused, .. } if unused == &["z", "p"]));
/// ```
pub fn refuse_unused(consumer: &str, inputs: &Inputs, reads: &[Input]) -> Result<()> {
    // Names are collected (and the consumer's copied) only for an error: eval calls this on
    // every evaluation.
    if inputs.given().all(|(i, _)| reads.contains(&i)) {
        return Ok(());
    }
    let unused: Vec<&'static str> =
        inputs.given().filter(|(i, _)| !reads.contains(i)).map(|(i, _)| i.name()).collect();
    let names: Vec<&str> = reads.iter().map(|i| i.name()).collect();
    let reads = if names.is_empty() { "nothing".to_string() } else { names.join(", ") };
    Err(Error::UnusedInput { consumer: consumer.to_string(), unused, reads })
}
