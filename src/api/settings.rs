//! What a request sets: inputs, parameters of either model, the closure, the method and a
//! profile's grid, each by name, checked as it is set and assembled once.
//!
//! Why: the closure used to be read from `--closure`/`--mu-loose` in four places (the CLI's
//! flags, the library's options, the Python batch and the Python profile), with four sets
//! of rules and messages; the parameters of the other model were refused twice. A
//! [`Settings`] is filled by any client from (name, value) pairs — CLI flags, Python
//! keywords, an HTTP query — and gives the library's [`Params`], [`MuIParams`],
//! [`ClosureSpec`], [`Options`] and [`Inputs`] with one set of rules. Angles are given in
//! degrees, as every client speaks them; [`Settings::library_inputs`] converts them exactly
//! as the CLI always has (`f64::to_radians`). Tested by the doctests and `tests/api.rs`.

use super::names::Name;
use crate::error::{Error, Result};
use crate::eval::{Method, Options, Rheology};
use crate::model::inputs::{Input, Inputs, ParamSpec, Unit, MU_I_PARAMETERS, NGF_PARAMETERS, PARAMETERS};
use crate::model::mu_i::MuIParams;
use crate::model::ngf::{NgfForm, NgfParams, NgfWall};
use crate::model::{ClosureSpec, Params};

/// A value as a client hands it: a number, or text (a closure's kind, a method, or a
/// number still in text, as in an HTTP query).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value<'a> {
    /// A number.
    Number(f64),
    /// Text: a kind (`linear-friction`, `numeric`) or a number to parse.
    Text(&'a str),
}

impl From<f64> for Value<'_> {
    fn from(v: f64) -> Self {
        Value::Number(v)
    }
}

impl<'a> From<&'a str> for Value<'a> {
    fn from(text: &'a str) -> Self {
        Value::Text(text)
    }
}

/// The closure's kind as a request names it (its parameter `mu_loose` is set on its own).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ClosureKind {
    Paper,
    LinearFriction,
}

/// Everything a request sets besides what it asks for.
///
/// ```
/// use granshear::api::Settings;
/// use granshear::model::ClosureSpec;
/// let s = Settings::new().with("theta", 25.0)?.with("mu-loose", 0.45)?;
/// assert_eq!(s.closure()?, ClosureSpec::LinearFriction { mu_loose: 0.45 });
/// assert_eq!(s.library_inputs().theta, Some(25f64.to_radians()));
/// let paper = Settings::new().with("closure", "paper")?.with("mu_loose", 0.4)?;
/// assert!(paper.closure().is_err()); // mu_loose is not a parameter of the paper's closure
/// let query = Settings::from_pairs([("theta", "25"), ("mu", "0.4")])?;
/// assert_eq!(query.params()?.mu, 0.4);
/// assert!(Settings::from_pairs([("theta", "steep")]).is_err());
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Settings {
    params: Vec<(&'static ParamSpec<Params>, f64)>,
    mu_i: Vec<(&'static ParamSpec<MuIParams>, f64)>,
    ngf: Vec<(&'static ParamSpec<NgfParams>, f64)>,
    ngf_form: Option<NgfForm>,
    ngf_wall: Option<NgfWall>,
    inputs: Inputs,
    closure: Option<ClosureKind>,
    mu_loose: Option<f64>,
    method: Option<Method>,
    points: Option<usize>,
    depth: Option<f64>,
}

/// The number a value holds, or an error naming `name`.
fn number(name: Name, value: Value) -> Result<f64> {
    match value {
        Value::Number(v) => Ok(v),
        Value::Text(text) => text.trim().parse::<f64>().map_err(|_| Error::InvalidInput {
            name: name.code_name(),
            reason: format!("`{}` is not a number", crate::format::one_line_prefix(text, 40)),
        }),
    }
}

impl Settings {
    /// Nothing set: the default parameters of both models, the paper's closure, the default
    /// method, no input.
    pub fn new() -> Self {
        Settings::default()
    }

    /// From (name, text) pairs, as an HTTP query or a form gives them.
    pub fn from_pairs<'a>(pairs: impl IntoIterator<Item = (&'a str, &'a str)>) -> Result<Self> {
        let mut settings = Settings::new();
        for (name, text) in pairs {
            settings.set(name, Value::Text(text))?;
        }
        Ok(settings)
    }

    /// These settings with one more name set ([`Settings::set`]).
    pub fn with<'a>(mut self, name: &str, value: impl Into<Value<'a>>) -> Result<Self> {
        self.set(name, value.into())?;
        Ok(self)
    }

    /// Sets `name` (a code name or CLI spelling, [`Name::resolve`]) to `value`. Each name
    /// may be set once; a number that is not one is refused here, ranges later, where the
    /// model knows them.
    pub fn set(&mut self, name: &str, value: Value) -> Result<()> {
        self.set_name(Name::resolve(name)?, value)
    }

    /// Sets a resolved name (see [`Settings::set`]).
    pub fn set_name(&mut self, name: Name, value: Value) -> Result<()> {
        let twice =
            || Error::InvalidInput { name: name.code_name(), reason: "given twice; give it once".into() };
        match name {
            Name::Input(input) => {
                let slot = self.inputs.slot_mut(input);
                if slot.is_some() {
                    return Err(twice());
                }
                *slot = Some(number(name, value)?);
            }
            Name::Param(spec) => {
                push_once(&mut self.params, spec, number(name, value)?).map_err(|()| twice())?;
            }
            Name::MuIParam(spec) => {
                push_once(&mut self.mu_i, spec, number(name, value)?).map_err(|()| twice())?;
            }
            Name::NgfParam(spec) => {
                push_once(&mut self.ngf, spec, number(name, value)?).map_err(|()| twice())?;
            }
            Name::NgfForm => {
                let form = NgfForm::from_name(text(name, value)?)?;
                once(&mut self.ngf_form, form).map_err(|()| twice())?;
            }
            Name::NgfWall => {
                let wall = NgfWall::from_name(text(name, value)?)?;
                once(&mut self.ngf_wall, wall).map_err(|()| twice())?;
            }
            Name::MuLoose => {
                once(&mut self.mu_loose, number(name, value)?).map_err(|()| twice())?;
            }
            Name::Depth => {
                once(&mut self.depth, number(name, value)?).map_err(|()| twice())?;
            }
            Name::Points => {
                let v = number(name, value)?;
                if !(v.fract() == 0.0 && (2.0..=1e7).contains(&v)) {
                    return Err(Error::out_of_range(
                        "points",
                        v,
                        crate::error::Range::closed(2.0, 1e7),
                        "(a whole number of grid points)",
                    ));
                }
                once(&mut self.points, v as usize).map_err(|()| twice())?;
            }
            Name::Closure => {
                let kind = match text(name, value)? {
                    "paper" => ClosureKind::Paper,
                    "linear-friction" | "linear_friction" => ClosureKind::LinearFriction,
                    other => {
                        return Err(Error::InvalidInput {
                            name: "closure",
                            reason: format!(
                                "unknown closure `{}`; closures: paper, linear-friction",
                                crate::format::one_line_prefix(other, 40)
                            ),
                        })
                    }
                };
                once(&mut self.closure, kind).map_err(|()| twice())?;
            }
            Name::Method => {
                let method = match text(name, value)? {
                    "analytic" => Method::Analytic,
                    "numeric" => Method::Numeric,
                    other => {
                        return Err(Error::InvalidInput {
                            name: "method",
                            reason: format!(
                                "unknown method `{}`; methods: analytic, numeric",
                                crate::format::one_line_prefix(other, 40)
                            ),
                        })
                    }
                };
                once(&mut self.method, method).map_err(|()| twice())?;
            }
        }
        Ok(())
    }

    /// The paper's parameters: the defaults with those set, validated.
    pub fn params(&self) -> Result<Params> {
        let params: Params = assembled(&self.params);
        params.validate()?;
        Ok(params)
    }

    /// The μ(I) parameters: the defaults with those set, validated.
    pub fn mu_i(&self) -> Result<MuIParams> {
        let mu_i: MuIParams = assembled(&self.mu_i);
        mu_i.validate()?;
        Ok(mu_i)
    }

    /// The nonlocal fluidity's parameters: its local law from the μ(I) parameters, A and the
    /// form and the wall condition set here (defaults otherwise), validated.
    pub fn ngf(&self) -> Result<NgfParams> {
        let own: NgfParams = assembled(&self.ngf);
        let params = NgfParams {
            ngf_wall: self.ngf_wall.unwrap_or_default(),
            ..NgfParams::with_local(&self.mu_i()?, own.ngf_a, self.ngf_form.unwrap_or_default())
        };
        params.validate()?;
        Ok(params)
    }

    /// The closure: `mu_loose` alone chooses the linear-friction closure; `closure =
    /// linear-friction` needs it; `closure = paper` refuses it.
    pub fn closure(&self) -> Result<ClosureSpec> {
        match (self.closure, self.mu_loose) {
            (None | Some(ClosureKind::LinearFriction), Some(mu_loose)) => {
                Ok(ClosureSpec::LinearFriction { mu_loose })
            }
            (None | Some(ClosureKind::Paper), None) => Ok(ClosureSpec::Paper),
            (Some(ClosureKind::Paper), Some(_)) => Err(Error::Conflict {
                first: "closure",
                second: "mu_loose",
                detail: "mu_loose is a parameter of the linear-friction closure, not of the paper's".into(),
            }),
            (Some(ClosureKind::LinearFriction), None) => {
                Err(Error::MissingInput { quantity: "the linear-friction closure".into(), name: "mu_loose" })
            }
        }
    }

    /// Whether a closure (or its `mu_loose`) was named at all.
    pub fn closure_given(&self) -> bool {
        self.closure.is_some() || self.mu_loose.is_some()
    }

    /// The method (analytic by default).
    pub fn method(&self) -> Method {
        self.method.unwrap_or_default()
    }

    /// The inputs as given (θ in degrees).
    pub fn given_inputs(&self) -> Inputs {
        self.inputs
    }

    /// The inputs as the library takes them: angles converted to radians.
    pub fn library_inputs(&self) -> Inputs {
        let mut inputs = self.inputs;
        for (input, value) in self.inputs.given() {
            if input.spec().unit == Unit::Angle {
                inputs.set(input, value.to_radians());
            }
        }
        inputs
    }

    /// The value of one input as given, if set.
    pub fn input(&self, input: Input) -> Option<f64> {
        self.inputs.get(input)
    }

    /// The library's options: method, closure, μ(I)'s and the nonlocal fluidity's parameters.
    pub fn options(&self) -> Result<Options> {
        Ok(Options {
            method: self.method(),
            closure: self.closure()?,
            mu_i: self.mu_i()?,
            ngf: self.ngf()?,
            ..Options::default()
        })
    }

    /// A profile's grid points, if set.
    pub fn points(&self) -> Option<usize> {
        self.points
    }

    /// A heap profile's depth, if set.
    pub fn depth(&self) -> Option<f64> {
        self.depth
    }

    /// The code names of the paper's, μ(I)'s and the nonlocal fluidity's own parameters
    /// (A, the form, the wall condition) that were set.
    pub fn given_parameters(&self) -> (Vec<&'static str>, Vec<&'static str>, Vec<&'static str>) {
        let mut ngf: Vec<&'static str> = self.ngf.iter().map(|(s, _)| s.name).collect();
        if self.ngf_form.is_some() {
            ngf.push("ngf_form");
        }
        if self.ngf_wall.is_some() {
            ngf.push("ngf_wall");
        }
        (
            self.params.iter().map(|(s, _)| s.name).collect(),
            self.mu_i.iter().map(|(s, _)| s.name).collect(),
            ngf,
        )
    }

    /// Refuses, for a fit of `quantity` (or of the profile of `flow`), the fixed parameters
    /// of another model than the one it reads, as `eval` does: a value the user meant to
    /// matter is never silently ignored. (A free one is refused by the fit itself: the
    /// model does not depend on it.)
    ///
    /// ```
    /// use granshear::api::{Settings, Value};
    /// let mut s = Settings::default();
    /// s.set("mu_s", Value::Number(0.4))?;
    /// assert!(s.refuse_other_model_for_fit(Some("mui-plate-flux"), None).is_ok());
    /// let err = s.refuse_other_model_for_fit(Some("heap-thickness"), None).unwrap_err();
    /// assert!(err.to_string().starts_with("fit of heap-thickness does not use the input mu_s"));
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn refuse_other_model_for_fit(&self, quantity: Option<&str>, flow: Option<&str>) -> Result<()> {
        match (quantity, flow) {
            (Some(q), _) => {
                let quantity = crate::eval::Quantity::from_name(q)?;
                self.refuse_other_model(&format!("fit of {q}"), quantity.rheology(), quantity.flow().name)
            }
            (None, Some(f)) => {
                let flow = crate::profile::Flow::from_name(f)?;
                self.refuse_other_model(&format!("fit of profile {f}"), flow.rheology(), flow.name())
            }
            (None, None) => Ok(()),
        }
    }

    /// Refuses the parameters of a model other than `rheology` (the paper's for a μ(I),
    /// NGF or data quantity; μ(I)'s and NGF's for the paper's; NGF's own for μ(I)), like an
    /// unused input, NGF's wall condition for a flow of `flow` without walls, and a closure
    /// for a model that reads none.
    pub(crate) fn refuse_other_model(&self, consumer: &str, rheology: Rheology, flow: &str) -> Result<()> {
        let (paper, mu_i, ngf) = self.given_parameters();
        if rheology == Rheology::Ngf && !crate::flows::ngf::WALLED.contains(&flow) && self.ngf_wall.is_some()
        {
            let reads = "the wall condition ngf_wall only between walls (ngf-gravity, ngf-chute); \
                         the incline's rough base is g = 0";
            return Err(Error::UnusedInput {
                consumer: consumer.to_string(),
                unused: vec!["ngf_wall"],
                reads: reads.into(),
            });
        }
        let names = |table: Vec<&str>| format!("the parameters {}", table.join(", "));
        let mu_i_names = || MU_I_PARAMETERS.iter().map(|s| s.name).collect::<Vec<_>>();
        let (unused, reads) = match rheology {
            Rheology::MuI => ([paper, ngf].concat(), names(mu_i_names())),
            Rheology::Ngf => {
                let own = NGF_PARAMETERS.iter().map(|s| s.name).chain(["ngf_form", "ngf_wall"]);
                (paper, names(mu_i_names().into_iter().chain(own).collect()))
            }
            Rheology::Paper => ([mu_i, ngf].concat(), names(PARAMETERS.iter().map(|s| s.name).collect())),
            _ => ([paper, mu_i, ngf].concat(), "no parameter (a fit to glass-bead data)".to_string()),
        };
        if !unused.is_empty() {
            return Err(Error::UnusedInput { consumer: consumer.to_string(), unused, reads });
        }
        if rheology != Rheology::Paper && self.closure_given() && self.closure()? != ClosureSpec::Paper {
            return Err(Error::Conflict {
                first: "closure",
                second: "quantity",
                detail: format!("{consumer} does not read a closure of the paper's model; drop the closure"),
            });
        }
        Ok(())
    }
}

/// Sets an empty slot; `Err(())` if it was set already.
fn once<T>(slot: &mut Option<T>, value: T) -> std::result::Result<(), ()> {
    match slot.replace(value) {
        None => Ok(()),
        Some(_) => Err(()),
    }
}

/// Adds a parameter row's value; `Err(())` if that row was given already.
fn push_once<T: 'static>(
    rows: &mut Vec<(&'static ParamSpec<T>, f64)>,
    spec: &'static ParamSpec<T>,
    value: f64,
) -> std::result::Result<(), ()> {
    if rows.iter().any(|(s, _)| *s == spec) {
        return Err(());
    }
    rows.push((spec, value));
    Ok(())
}

/// A parameter set: the defaults with the rows given written over them (not validated).
fn assembled<T: Default + 'static>(rows: &[(&'static ParamSpec<T>, f64)]) -> T {
    let mut set = T::default();
    for (spec, value) in rows {
        (spec.set)(&mut set, *value);
    }
    set
}

/// The text a value holds, or an error naming `name`.
fn text<'a>(name: Name, value: Value<'a>) -> Result<&'a str> {
    match value {
        Value::Text(text) => Ok(text.trim()),
        Value::Number(v) => Err(Error::InvalidInput {
            name: name.code_name(),
            reason: format!("takes a name, not the number {}", crate::format::shortest(v)),
        }),
    }
}
