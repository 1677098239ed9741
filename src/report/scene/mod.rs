//! Scenes: a TOML file describes one figure — the flow, its parameters, its closure, an
//! optional sweep, and the outputs wanted — and [`Scene::compute`] computes exactly those
//! outputs.
//!
//! ```toml
//! title = "Fig. 2: heap velocity and compaction"
//! caption = "V/V(0) and (φ − φm)/Δ against z/L(θ); the fit of eq. vsimpl dashed."
//! departures = "…"           # optional: where the figure departs from the paper, and why
//! flow = "heap"              # heap | plate | gravity | chute | plane
//! layout = "profiles"        # profiles | sweep | fit-error | plate-ratio | friction-law
//!                            # | flow-rule | rheologies | widths
//! outputs = ["velocity", "velocity_fit", "compaction"]
//! extent = 5.0               # profiles: z range in the flow's own length (L, L*, h)
//! points = 201               # 2 to 100000
//! [params]                   # overrides of Params::default(), by code name
//! mu = 0.36
//! [closure]                  # optional, default kind = "paper"
//! kind = "linear-friction"   # paper | linear-friction (μ from mu_loose at φm to mu at φM)
//! mu_loose = 0.3
//! [inputs]                   # flow inputs by code name (model::inputs), θ in degrees
//! theta = 25.0
//! [sweep]                    # optional: one input over values, or from/to/count
//! input = "theta"
//! values = [21.0, 25.0]
//! ```
//!
//! The comparisons with μ(I) and glass-bead data (the report's "Beyond the paper") add
//! `section = "beyond"`, an optional `[mu_i]` table (`mu_s`, `mu_2`, `i0`, `phi` over
//! [`MuIParams::default`]) and `calibrate_to_mu_i = true` (μ = μs, μN/μT = 1/(μ2 − μs));
//! their layouts are drawn by [`super::rheology_panels`], whose computed sentences come
//! back as [`Computed::notes`].
//!
//! Which layouts each flow has, the outputs each offers, the inputs each reads and the one
//! it can sweep are the rows of one table ([`layouts`]); each row carries the function that
//! draws it, and a flow's rows and functions are one file of this folder (`heap.rs`,
//! `chute.rs`, `gravity.rs`, `plate.rs`, and `comparison.rs` for the comparisons with
//! μ(I)), listed once in [`layouts`]. An input the row does not read, a sweep over another input, or a value given
//! both fixed and swept is refused, naming it. With a closure other than the paper's, only
//! the outputs the general solvers compute are offered (the fits and closed-form
//! compactions belong to the paper's closure).
//!
//! A scene asking for the compaction only runs no velocity quadrature, and a profile is
//! computed in one sweep (one ODE pass and cumulative quadrature), never one integral per
//! point from scratch. A malformed scene is an [`Error::Input`] naming the file, the line
//! and the field. Tested by `tests/scenes.rs` and by `granshear reproduce` (byte-identical
//! reports in CI).

mod chute;
mod comparison;
mod gravity;
mod heap;
mod plate;

use super::figure::{Figure, Panel, Series};
use super::rheology_panels::Drawn;
use crate::analytic::heap::Heap;
use crate::error::{Error, Result};
use crate::eval::refuse_unused;
use crate::model::inputs::{Input, Inputs, ParamSpec};
use crate::model::mu_i::MuIParams;
use crate::model::{AnyClosure, ClosureSpec, Params};
use crate::numeric::flows::friction_law::calibrated_params;
use crate::numeric::flows::profile::uniform_grid;
use serde::Deserialize;
use std::collections::BTreeMap;

/// The flow a scene shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SceneFlow {
    /// Heap flow.
    Heap,
    /// Rough plate.
    Plate,
    /// Plane shear with gravity.
    Gravity,
    /// Vertical chute.
    Chute,
    /// Plane shear without gravity (the model read as a friction law).
    Plane,
}

/// What the figure plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Layout {
    /// Profiles across the flow.
    Profiles,
    /// Scalars against a swept input.
    Sweep,
    /// The error of the paper's fit against the exact profile.
    FitError,
    /// Q_plate/Q_heap against h/L with the small-h law.
    PlateRatio,
    /// μ_eff(I) = S/P of plane shear at each P, beside μ(I).
    FrictionLaw,
    /// Fr = ū/√(g h cosθ) against h/h_stop on a rough incline, beside μ(I) and the data law.
    FlowRule,
    /// Chute velocity profiles of the paper's model and of μ(I) at the same P.
    Rheologies,
    /// Chute plug and shear-layer widths against P, both models.
    Widths,
}

/// One quantity a scene asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Output {
    /// The exact velocity profile (relative where the paper plots it relative).
    Velocity,
    /// The paper's velocity fit (eq. vsimpl, eq. eq:fit), dashed.
    VelocityFit,
    /// The compaction profile (reduced where the paper plots it reduced).
    Compaction,
    /// Q_heap against θ.
    Flux,
    /// l(θ) = φM L(θ)/D against θ.
    Thickness,
    /// (V(0) − V)/V(0) on log–log axes with the z^{3/2} law of the Bagnold-like layer.
    VelocityLoss,
    /// The exact velocity V/√(gD) against z/D (heap), in absolute units.
    AbsoluteVelocity,
    /// The paper's model, in a comparison of rheologies.
    PaperModel,
    /// Jop's μ(I) rheology in a comparison (on the heap: the statement that it has no
    /// profile).
    MuI,
    /// The model's small-I friction law μ + c I².
    LowInertiaLaw,
    /// The glass-bead data law (Pouliquen 1999; Forterre & Pouliquen 2003).
    DataLaw,
}

impl Output {
    /// The name as written in a scene file.
    fn name(self) -> &'static str {
        match self {
            Output::Velocity => "velocity",
            Output::VelocityFit => "velocity_fit",
            Output::Compaction => "compaction",
            Output::Flux => "flux",
            Output::Thickness => "thickness",
            Output::VelocityLoss => "velocity_loss",
            Output::AbsoluteVelocity => "absolute_velocity",
            Output::PaperModel => "paper_model",
            Output::MuI => "mu_i",
            Output::LowInertiaLaw => "low_inertia_law",
            Output::DataLaw => "data_law",
        }
    }
}

/// One row of the scene table: a layout of a flow, what it offers and what it reads.
#[derive(Debug, Clone, Copy)]
pub struct LayoutSpec {
    /// The flow.
    pub flow: SceneFlow,
    /// The layout.
    pub layout: Layout,
    /// The outputs it can draw.
    pub outputs: &'static [Output],
    /// Those of them the general solvers compute, i.e. available with any closure.
    pub general: &'static [Output],
    /// The inputs it reads.
    pub reads: &'static [Input],
    /// The input it can sweep (one curve per value), if any.
    pub sweeps: Option<Input>,
    /// The input with one figure column per value (gravity's S cases side by side); `None`
    /// puts the panels in one row.
    pub column_per: Option<Input>,
    /// The function that computes its panels.
    draw: Draw,
}

/// How a row computes its panels: from the scene and the computation's shared state.
type Draw = fn(&Scene, &mut Run) -> Result<Vec<Panel>>;

/// Every (flow, layout) a scene can ask for: the rows of each flow's file, in this order.
///
/// ```
/// use granshear::report::scene::{layouts, Layout, SceneFlow};
/// let rows: Vec<_> = layouts().map(|s| (s.flow, s.layout)).collect();
/// assert!(rows.contains(&(SceneFlow::Gravity, Layout::Profiles)));
/// assert!(rows.iter().enumerate().all(|(i, row)| !rows[..i].contains(row))); // each once
/// ```
pub fn layouts() -> impl Iterator<Item = &'static LayoutSpec> {
    [heap::LAYOUTS, chute::LAYOUTS, gravity::LAYOUTS, plate::LAYOUTS, comparison::LAYOUTS]
        .into_iter()
        .flatten()
}

/// The report section a scene's figure goes to.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Section {
    /// "Figures": the paper's figures reproduced.
    #[default]
    Figures,
    /// "Beyond the paper": the model beside μ(I) and glass-bead data.
    Beyond,
}

/// A scene's `[mu_i]` table: overrides of the glass-bead μ(I) parameters
/// ([`MuIParams::default`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MuITable {
    mu_s: Option<f64>,
    mu_2: Option<f64>,
    i0: Option<f64>,
    phi: Option<f64>,
}

impl MuITable {
    /// The μ(I) parameters: the defaults with these overrides, validated.
    fn params(&self) -> Result<MuIParams> {
        let d = MuIParams::default();
        MuIParams::new(
            self.mu_s.unwrap_or(d.mu_s),
            self.mu_2.unwrap_or(d.mu_2),
            self.i0.unwrap_or(d.i0),
            self.phi.unwrap_or(d.phi),
        )
    }
}

/// A swept input: explicit values or `count` equally spaced from `from` to `to`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sweep {
    input: String,
    values: Option<Vec<f64>>,
    from: Option<f64>,
    to: Option<f64>,
    count: Option<usize>,
}

/// A scene as written in its file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// The figure's title.
    pub title: String,
    /// One line for the report.
    pub caption: String,
    /// Where this figure departs from the paper's, and why (e.g. an invalid parameter).
    #[serde(default)]
    pub departures: Option<String>,
    /// The report section of the figure.
    #[serde(default)]
    pub section: Section,
    /// μ(I) parameters, for the outputs that draw μ(I).
    #[serde(default)]
    mu_i: MuITable,
    /// Set μ = μs and μN/μT = 1/(μ2 − μs) of the `[mu_i]` parameters, so that the model's
    /// θmin, θmax are μ(I)'s angles ([`calibrated_params`]); refused with `mu` or
    /// `dilatancy` in `[params]`.
    #[serde(default)]
    calibrate_to_mu_i: bool,
    flow: SceneFlow,
    layout: Layout,
    outputs: Vec<Output>,
    #[serde(default)]
    params: BTreeMap<String, f64>,
    /// The `[closure]` table: the library's closure specification, which refuses a stray
    /// parameter (`kind = "paper"` with a `mu_loose`) instead of ignoring it.
    #[serde(default)]
    closure: ClosureSpec,
    #[serde(default)]
    inputs: Inputs,
    sweep: Option<Sweep>,
    #[serde(default = "default_points")]
    points: usize,
    extent: Option<f64>,
}

/// The swept inputs' names with units, for the figure CSV's `parameter` column.
const THETA: &str = "θ/°";
const P: &str = "P/(ρgDF_{0})";
const S: &str = "S/(ρgD)";

fn default_points() -> usize {
    201
}

/// What a computed scene holds: its figure and the closure evaluations it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Computed {
    /// The figure's data.
    pub figure: Figure,
    /// Closure evaluations spent by the numeric solvers (0 when only closed forms ran).
    pub evaluations: u64,
    /// The parameters used.
    pub params: Params,
    /// Computed sentences for the caption (misfits, widths, limits), in order.
    pub notes: Vec<String>,
}

/// The 1-based line of the first occurrence of `key` at the start of a line, else 1.
fn line_of(text: &str, key: &str) -> usize {
    text.lines().position(|l| l.trim_start().starts_with(key)).map_or(1, |i| i + 1)
}

impl Scene {
    /// Parses and validates a scene; `file` names it in errors.
    ///
    /// ```
    /// use granshear::report::scene::Scene;
    /// let err = Scene::parse("title = 1\n", "bad.toml").unwrap_err();
    /// assert!(err.to_string().starts_with("bad.toml:1:"));
    /// ```
    pub fn parse(text: &str, file: &str) -> Result<Scene> {
        let scene: Scene = toml::from_str(text).map_err(|e| {
            let line = e.span().map_or(1, |s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            let source = text.lines().nth(line - 1).unwrap_or("").trim();
            let message = format!("{}{} (in `{source}`)", e.message(), unknown_field_suggestion(e.message()));
            Error::Input { file: file.to_string(), line, message }
        })?;
        let fail = |key: &str, message: String| Error::Input {
            file: file.to_string(),
            line: line_of(text, key),
            message,
        };
        if let Some(unknown) = scene.params.keys().find(|k| ParamSpec::from_name(k).is_none()) {
            return Err(fail(unknown, unknown_parameter(unknown)));
        }
        if scene.calibrate_to_mu_i {
            if let Some(set) = ["mu", "dilatancy"].iter().find(|k| scene.params.contains_key(**k)) {
                return Err(fail(
                    set,
                    format!("params: {set} is set by calibrate_to_mu_i; give one or the other"),
                ));
            }
        }
        scene.mu_i.params().map_err(|e| fail("[mu_i]", format!("mu_i: {e}")))?;
        scene.params().map_err(|e| fail("[params]", format!("params: {e}")))?;
        if !scene.closure.is_paper() {
            scene.closure.build(&scene.params()?).map_err(|e| fail("mu_loose", format!("closure: {e}")))?;
        }
        if scene.outputs.is_empty() {
            return Err(fail("outputs", "outputs: ask for at least one output".to_string()));
        }
        if !(2..=100_000).contains(&scene.points) {
            return Err(fail("points", format!("points = {} is outside [2, 100000]", scene.points)));
        }
        if let Some(extent) = scene.extent {
            if !(extent > 0.0 && extent.is_finite()) {
                return Err(fail("extent", format!("extent = {extent} must be positive")));
            }
        }
        let Some(spec) = scene.spec() else {
            let (flow, layout) =
                (format!("{:?}", scene.flow).to_lowercase(), format!("{:?}", scene.layout).to_lowercase());
            return Err(fail("layout", format!("layout `{layout}` is not available for flow `{flow}`")));
        };
        let allowed = if scene.closure.is_paper() { spec.outputs } else { spec.general };
        if let Some(bad) = scene.outputs.iter().find(|o| !allowed.contains(o)) {
            let allowed: Vec<_> = allowed.iter().map(|o| o.name()).collect();
            let closure = if scene.closure.is_paper() { "" } else { " and closure" };
            let message = format!(
                "output `{}` is not available for this flow{closure} and layout; allowed: {}",
                bad.name(),
                if allowed.is_empty() { "none".to_string() } else { allowed.join(", ") }
            );
            return Err(fail("outputs", message));
        }
        let consumer = format!("scene {:?}", scene.title);
        if let Err(e) = refuse_unused(&consumer, &scene.inputs, spec.reads) {
            let key = match &e {
                Error::UnusedInput { unused, .. } => unused[0],
                _ => "[inputs]",
            };
            return Err(fail(key, format!("inputs: {e}")));
        }
        if let Some(sweep) = &scene.sweep {
            let values = sweep.values().map_err(|m| fail("[sweep]", m))?;
            let swept = Input::from_name(&sweep.input);
            if swept.is_none() || swept != spec.sweeps {
                let can = spec.sweeps.map_or("no input".to_string(), |i| format!("only {}", i.name()));
                return Err(fail(
                    "input",
                    format!("sweep input `{}`: this flow and layout can sweep {can}", sweep.input),
                ));
            }
            if let Some(both) = swept.filter(|&i| scene.inputs.get(i).is_some()) {
                return Err(fail(
                    both.name(),
                    format!("inputs: {} is both fixed and swept; give it in one place", both.name()),
                ));
            }
            if values.is_empty() {
                return Err(fail("[sweep]", "sweep: no values".to_string()));
            }
        }
        // A dry run on the cheapest grid catches inputs outside their ranges before any file
        // is written, with the file and the input named.
        let mut probe = scene.clone();
        probe.points = 2;
        if let Some(sweep) = probe.sweep.as_mut() {
            let values = sweep.values().map_err(|m| fail("[sweep]", m))?;
            sweep.values = Some(vec![values[0], values[values.len() - 1]]);
            (sweep.from, sweep.to, sweep.count) = (None, None, None);
        }
        probe.compute().map_err(|e| fail("[inputs]", format!("inputs: {e}")))?;
        Ok(scene)
    }

    /// The parameters: [`Params::default`] with the scene's overrides, validated.
    pub fn params(&self) -> Result<Params> {
        let mut params = Params::default();
        for (name, &value) in &self.params {
            let spec = ParamSpec::from_name(name).ok_or_else(|| Error::Input {
                file: format!("scene {:?}", self.title),
                line: 0,
                message: unknown_parameter(name),
            })?;
            (spec.set)(&mut params, value);
        }
        params.validate()?;
        if self.calibrate_to_mu_i {
            params = calibrated_params(&params, &self.mu_i.params()?)?;
        }
        Ok(params)
    }

    /// The row of [`layouts`] of this scene's flow and layout, if it has one.
    fn spec(&self) -> Option<&'static LayoutSpec> {
        layouts().find(|s| s.flow == self.flow && s.layout == self.layout)
    }

    /// Whether the scene asks for an output.
    fn wants(&self, output: Output) -> bool {
        self.outputs.contains(&output)
    }

    fn need(&self, input: Input) -> Result<f64> {
        self.inputs.get(input).ok_or_else(|| Error::MissingInput {
            quantity: format!("scene {:?}", self.title),
            name: input.name(),
        })
    }

    /// The values of the swept input (θ in degrees), or the single fixed value.
    fn cases(&self, input: Input) -> Result<Vec<f64>> {
        match &self.sweep {
            Some(sweep) if sweep.input == input.name() => sweep.values().map_err(Error::NoSolution),
            _ => Ok(vec![self.need(input)?]),
        }
    }

    /// Computes the scene's figure, and only what its outputs ask for, with its closure:
    /// the drawing function of its row of [`layouts`].
    pub fn compute(&self) -> Result<Computed> {
        let params = self.params()?;
        let spec = self.spec().ok_or_else(|| Error::Unavailable {
            quantity: format!("scene {:?}", self.title),
            reason: format!("layout {:?} is not available for flow {:?}", self.layout, self.flow),
        })?;
        let closure = self.closure.build(&params)?;
        let mut run = Run::new(params, closure);
        // A solver that has nothing to solve at these parameters (a bracket without a sign
        // change, a step size that underflows) is said in the model's terms.
        let panels = (spec.draw)(self, &mut run).map_err(|e| {
            if crate::report::model_terms::speaks_of_the_model(&e) {
                e
            } else {
                Error::Unavailable {
                    quantity: format!("scene {:?}", self.title),
                    reason: crate::report::model_terms::in_model_terms(&e, &params, "its figure"),
                }
            }
        })?;
        let columns = match spec.column_per {
            Some(input) => self.cases(input)?.len(),
            None => 0,
        };
        Ok(Computed {
            figure: Figure::new(self.title.clone(), panels)
                .in_columns(columns)
                .with_model(params, self.closure_name()),
            evaluations: run.evaluations,
            params,
            notes: run.notes,
        })
    }

    /// The closure as the JSON sidecar names it: its kind, with its parameter if it has one.
    fn closure_name(&self) -> String {
        match self.closure {
            ClosureSpec::LinearFriction { mu_loose } => {
                format!("{} (mu_loose = {mu_loose})", self.closure.name())
            }
            _ => self.closure.name().to_string(),
        }
    }

    fn grid(&self, end: f64) -> Vec<f64> {
        uniform_grid(0.0, end, self.points)
    }
}

/// What one computation shares: the parameters, the closure (one type for every kind, so
/// that the drawing functions of the rows, `LayoutSpec::draw`, are plain `fn`s; each of its methods
/// forwards to the closure's own), and the evaluations and notes so far.
struct Run {
    params: Params,
    closure: AnyClosure,
    evaluations: u64,
    notes: Vec<String>,
}

impl Run {
    fn new(params: Params, closure: AnyClosure) -> Self {
        Run { params, closure, evaluations: 0, notes: Vec::new() }
    }

    /// The panels of a comparison, its notes and evaluations kept.
    fn take(&mut self, drawn: Drawn) -> Vec<Panel> {
        self.evaluations += drawn.evaluations;
        self.notes.extend(drawn.notes);
        drawn.panels
    }

    /// The paper's closed-form heap at θ (degrees) when the closure is the paper's.
    fn heap(&self, theta: f64) -> Result<Option<Heap>> {
        if matches!(self.closure, AnyClosure::Paper(_)) {
            Heap::new(&self.params, theta.to_radians()).map(Some)
        } else {
            Ok(None)
        }
    }
}

/// The closed-form heap, or the error for a scene that asks for a paper-only output with
/// another closure (parsing refuses such scenes first).
fn paper_only(heap: &Option<Heap>) -> Result<&Heap> {
    heap.as_ref().ok_or_else(|| Error::Unavailable {
        quantity: "scene output".to_string(),
        reason: "it is a closed form of the paper's closure".to_string(),
    })
}

fn series(label: String, points: Vec<(f64, f64)>, dashed: bool) -> Series {
    let curve = Series::new(label, points);
    if dashed {
        curve.dashed()
    } else {
        curve
    }
}

impl Sweep {
    fn values(&self) -> std::result::Result<Vec<f64>, String> {
        match (&self.values, self.from, self.to, self.count) {
            (Some(v), None, None, None) => Ok(v.clone()),
            (None, Some(a), Some(b), Some(n)) if (2..=100_000).contains(&n) => Ok(uniform_grid(a, b, n)),
            _ => Err("sweep: give either `values` or `from`, `to` and `count` (2 to 100000)".to_string()),
        }
    }
}

fn panel(x: &str, y: &str, series: Vec<Series>) -> Panel {
    Panel::new(x, y, series)
}

/// The message for a `[params]` key that names no parameter, with the closest names.
fn unknown_parameter(name: &str) -> String {
    let names = || crate::model::inputs::PARAMETERS.iter().map(|p| p.name);
    format!(
        "params: unknown parameter `{name}`{}; parameters: {}",
        crate::format::suggest::did_you_mean(name, names()),
        names().collect::<Vec<_>>().join(", ")
    )
}

/// The "did you mean" of serde's `unknown field `x`, expected one of `a`, `b`` (or
/// `expected `a``), from the names that message lists; empty for any other message.
fn unknown_field_suggestion(message: &str) -> String {
    let Some(rest) = message.strip_prefix("unknown field `") else { return String::new() };
    let Some((name, expected)) = rest.split_once('`') else { return String::new() };
    let known = expected.split('`').skip(1).step_by(2);
    crate::format::suggest::did_you_mean(name, known)
}
