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
//! it can sweep are the rows of one table ([`LAYOUTS`]); each row is computed by its own
//! function. An input the row does not read, a sweep over another input, or a value given
//! both fixed and swept is refused, naming it. With a closure other than the paper's, only
//! the outputs the general solvers compute are offered (the fits and closed-form
//! compactions belong to the paper's closure).
//!
//! A scene asking for the compaction only runs no velocity quadrature, and a profile is
//! computed in one sweep (one ODE pass and cumulative quadrature), never one integral per
//! point from scratch. A malformed scene is an [`Error::Input`] naming the file, the line
//! and the field. Tested by `tests/scenes.rs` and by `granshear reproduce` (byte-identical
//! reports in CI).

use super::figure::{Figure, Marker, Panel, Series};
use super::rheology_panels::{
    chute_profiles, chute_widths, flow_rule, friction_law, heap_statement, Drawn, Models,
};
use crate::analytic::chute::{self as closed_chute, VerticalChute};
use crate::analytic::glass_beads::GlassBeads;
use crate::analytic::heap::Heap;
use crate::analytic::plate::Plate;
use crate::asymptotics::heap_surface;
use crate::error::{Error, Result};
use crate::eval::refuse_unused;
use crate::model::inputs::{Input, Inputs, ParamSpec};
use crate::model::mu_i::MuIParams;
use crate::model::{AnyClosure, LinearFrictionClosure, PaperClosure, Params};
use crate::numeric::chute::ChuteSolver;
use crate::numeric::flows::friction_law::calibrated_params;
use crate::numeric::free_surface::FreeSurface;
use crate::numeric::gravity::GravityShear;
use crate::numeric::profile::uniform_grid;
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

/// The closure of a scene's `[closure]` table (to become the library's closure
/// specification when it lands; the same TOML shape).
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum SceneClosure {
    /// The paper's closure (eq. eq:FmuT).
    #[default]
    Paper,
    /// μ linear in φ from `mu_loose` at φm to the parameter μ at φM.
    LinearFriction {
        /// μ(φm).
        mu_loose: f64,
    },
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

/// Every (flow, layout) a scene can ask for.
pub const LAYOUTS: &[LayoutSpec] = &[
    LayoutSpec {
        flow: SceneFlow::Heap,
        layout: Layout::Profiles,
        outputs: &[
            Output::Velocity,
            Output::VelocityFit,
            Output::Compaction,
            Output::VelocityLoss,
            Output::AbsoluteVelocity,
            Output::MuI,
        ],
        general: &[Output::Velocity, Output::AbsoluteVelocity, Output::MuI],
        reads: &[Input::Theta],
        sweeps: Some(Input::Theta),
        column_per: None,
        draw: Scene::heap_profiles,
    },
    LayoutSpec {
        flow: SceneFlow::Heap,
        layout: Layout::Sweep,
        outputs: &[Output::Flux, Output::Thickness],
        general: &[],
        reads: &[Input::Theta],
        sweeps: Some(Input::Theta),
        column_per: None,
        draw: Scene::heap_sweep,
    },
    LayoutSpec {
        flow: SceneFlow::Heap,
        layout: Layout::FitError,
        outputs: &[Output::VelocityFit],
        general: &[],
        reads: &[Input::Theta],
        sweeps: Some(Input::Theta),
        column_per: None,
        draw: Scene::heap_fit_error,
    },
    LayoutSpec {
        flow: SceneFlow::Chute,
        layout: Layout::Profiles,
        outputs: &[Output::Velocity, Output::VelocityFit, Output::Compaction],
        general: &[],
        reads: &[Input::P, Input::PhiW],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::chute_profiles,
    },
    LayoutSpec {
        flow: SceneFlow::Chute,
        layout: Layout::FitError,
        outputs: &[Output::VelocityFit],
        general: &[],
        reads: &[Input::P, Input::PhiW],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::chute_fit_error,
    },
    LayoutSpec {
        flow: SceneFlow::Gravity,
        layout: Layout::Profiles,
        outputs: &[Output::Velocity, Output::Compaction],
        general: &[Output::Velocity, Output::Compaction],
        reads: &[Input::H, Input::Phi0, Input::S],
        sweeps: Some(Input::S),
        column_per: Some(Input::S),
        draw: Scene::gravity_profiles,
    },
    LayoutSpec {
        flow: SceneFlow::Plate,
        layout: Layout::Profiles,
        outputs: &[Output::Velocity, Output::Compaction],
        general: &[Output::Velocity, Output::Compaction],
        reads: &[Input::Theta, Input::H, Input::Vs],
        sweeps: None,
        column_per: None,
        draw: Scene::plate_profiles,
    },
    LayoutSpec {
        flow: SceneFlow::Plate,
        layout: Layout::PlateRatio,
        outputs: &[Output::Flux],
        general: &[],
        reads: &[Input::Theta],
        sweeps: None,
        column_per: None,
        draw: Scene::plate_ratio,
    },
    LayoutSpec {
        flow: SceneFlow::Plane,
        layout: Layout::FrictionLaw,
        outputs: &[Output::PaperModel, Output::LowInertiaLaw, Output::MuI],
        general: &[Output::PaperModel, Output::LowInertiaLaw, Output::MuI],
        reads: &[Input::P],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::friction_law_panels,
    },
    LayoutSpec {
        flow: SceneFlow::Plate,
        layout: Layout::FlowRule,
        outputs: &[Output::PaperModel, Output::MuI, Output::DataLaw],
        general: &[Output::MuI, Output::DataLaw],
        reads: &[Input::Theta, Input::H],
        sweeps: Some(Input::Theta),
        column_per: Some(Input::Theta),
        draw: Scene::flow_rule_panels,
    },
    LayoutSpec {
        flow: SceneFlow::Chute,
        layout: Layout::Rheologies,
        outputs: &[Output::PaperModel, Output::MuI],
        general: &[Output::MuI],
        reads: &[Input::P, Input::PhiW],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::rheologies_panels,
    },
    LayoutSpec {
        flow: SceneFlow::Chute,
        layout: Layout::Widths,
        outputs: &[Output::PaperModel, Output::MuI],
        general: &[Output::MuI],
        reads: &[Input::P, Input::PhiW],
        sweeps: Some(Input::P),
        column_per: None,
        draw: Scene::widths_panels,
    },
];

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
    #[serde(default)]
    closure: SceneClosure,
    #[serde(default)]
    inputs: Inputs,
    sweep: Option<Sweep>,
    #[serde(default = "default_points")]
    points: usize,
    extent: Option<f64>,
}

/// The swept inputs' names with units, for the figure CSV's `parameter` column.
const THETA: &str = "θ (deg)";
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
            Error::Input { file: file.to_string(), line, message: format!("{} (in `{source}`)", e.message()) }
        })?;
        let fail = |key: &str, message: String| Error::Input {
            file: file.to_string(),
            line: line_of(text, key),
            message,
        };
        if let Some(unknown) = scene.params.keys().find(|k| ParamSpec::from_name(k).is_none()) {
            return Err(fail(unknown, format!("params: unknown parameter `{unknown}`")));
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
        if let SceneClosure::LinearFriction { mu_loose } = scene.closure {
            LinearFrictionClosure::new(scene.params()?, mu_loose, scene.params()?.mu)
                .map_err(|e| fail("mu_loose", format!("closure: {e}")))?;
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
        let allowed = if scene.closure == SceneClosure::Paper { spec.outputs } else { spec.general };
        if let Some(bad) = scene.outputs.iter().find(|o| !allowed.contains(o)) {
            let allowed: Vec<_> = allowed.iter().map(|o| o.name()).collect();
            let closure = if scene.closure == SceneClosure::Paper { "" } else { " and closure" };
            let message = format!(
                "output `{}` is not available for this flow{closure} and layout; allowed: {}",
                bad.name(),
                if allowed.is_empty() { "none".to_string() } else { allowed.join(", ") }
            );
            return Err(fail("outputs", message));
        }
        let consumer = format!("scene {:?}", scene.title);
        if let Err(e) = refuse_unused(consumer, &scene.inputs, spec.reads) {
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
                message: format!("params: unknown parameter `{name}`"),
            })?;
            (spec.set)(&mut params, value);
        }
        params.validate()?;
        if self.calibrate_to_mu_i {
            params = calibrated_params(&params, &self.mu_i.params()?)?;
        }
        Ok(params)
    }

    /// The row of [`LAYOUTS`] of this scene's flow and layout, if it has one.
    fn spec(&self) -> Option<&'static LayoutSpec> {
        LAYOUTS.iter().find(|s| s.flow == self.flow && s.layout == self.layout)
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
    /// the [`LayoutSpec::draw`] function of its row of [`LAYOUTS`].
    pub fn compute(&self) -> Result<Computed> {
        let params = self.params()?;
        let spec = self.spec().ok_or_else(|| Error::Unavailable {
            quantity: format!("scene {:?}", self.title),
            reason: format!("layout {:?} is not available for flow {:?}", self.layout, self.flow),
        })?;
        let closure = match self.closure {
            SceneClosure::Paper => AnyClosure::Paper(PaperClosure::new(params)?),
            SceneClosure::LinearFriction { mu_loose } => {
                AnyClosure::LinearFriction(LinearFrictionClosure::new(params, mu_loose, params.mu)?)
            }
        };
        let mut run = Run::new(params, closure);
        let panels = (spec.draw)(self, &mut run)?;
        let columns = match spec.column_per {
            Some(input) => self.cases(input)?.len(),
            None => 0,
        };
        Ok(Computed {
            figure: Figure::new(self.title.clone(), panels).in_columns(columns),
            evaluations: run.evaluations,
            params,
            notes: run.notes,
        })
    }

    /// μ_eff(I) of plane shear against I, beside μ(I), drawn by [`super::rheology_panels`].
    fn friction_law_panels(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let (mu_i, ps) = (self.mu_i.params()?, self.cases(Input::P)?);
        let drawn = friction_law(&run.params, &run.closure, &mu_i, &ps, self.points, self.models())?;
        Ok(run.take(drawn))
    }

    /// The flow rule on a rough incline beside μ(I) and the data law, drawn by
    /// [`super::rheology_panels`].
    fn flow_rule_panels(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let (mu_i, thetas, h) = (self.mu_i.params()?, self.cases(Input::Theta)?, self.need(Input::H)?);
        let beads = GlassBeads::default();
        let drawn = flow_rule(&run.params, &mu_i, &beads, &thetas, h, self.points, self.models())?;
        Ok(run.take(drawn))
    }

    /// Chute profiles of the paper's model and of μ(I), drawn by [`super::rheology_panels`].
    fn rheologies_panels(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let (mu_i, ps, phi_w) = (self.mu_i.params()?, self.cases(Input::P)?, self.need(Input::PhiW)?);
        let drawn = chute_profiles(&run.params, &mu_i, &ps, phi_w, self.points, self.models())?;
        Ok(run.take(drawn))
    }

    /// Chute plug and shear-layer widths of both models, drawn by [`super::rheology_panels`].
    fn widths_panels(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let (mu_i, ps, phi_w) = (self.mu_i.params()?, self.cases(Input::P)?, self.need(Input::PhiW)?);
        let drawn = chute_widths(&run.params, &mu_i, &ps, phi_w, self.models())?;
        Ok(run.take(drawn))
    }

    /// The models a comparison layout draws, from the outputs asked for.
    fn models(&self) -> Models {
        Models {
            paper: self.wants(Output::PaperModel),
            low_inertia: self.wants(Output::LowInertiaLaw),
            mu_i: self.wants(Output::MuI),
            data: self.wants(Output::DataLaw),
        }
    }

    fn grid(&self, end: f64) -> Vec<f64> {
        uniform_grid(0.0, end, self.points)
    }

    fn heap_profiles(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let mut curves = Vec::new();
        let mut loss = Vec::new();
        let mut absolute = Vec::new();
        for theta in self.cases(Input::Theta)? {
            let heap = run.heap(theta)?;
            let l = match &heap {
                Some(heap) => heap.thickness(),
                None => FreeSurface::new(&run.closure, theta.to_radians())?.depth_scale(),
            };
            let zeta = self.grid(self.extent.unwrap_or(5.0));
            let depths: Vec<f64> = zeta.iter().map(|x| x * l).collect();
            let tag = format!("θ = {theta}°");
            let profile = if [Output::Velocity, Output::VelocityLoss, Output::AbsoluteVelocity]
                .iter()
                .any(|&o| self.wants(o))
            {
                let profile = FreeSurface::new(&run.closure, theta.to_radians())?.profile(&depths)?;
                run.evaluations += u64::from(profile.evaluations);
                Some(profile)
            } else {
                None
            };
            if let (true, Some(profile)) = (self.wants(Output::Velocity), &profile) {
                let v0 = profile.velocity[0];
                let points = zeta.iter().zip(&profile.velocity).map(|(&x, &v)| (x, v / v0)).collect();
                curves.push(
                    series(format!("V/V(0), exact, {tag}"), points, false).with_parameter(THETA, theta),
                );
            }
            if let (true, Some(profile)) = (self.wants(Output::AbsoluteVelocity), &profile) {
                let points = depths.iter().copied().zip(profile.velocity.iter().copied()).collect();
                absolute.push(series(format!("V, {tag}"), points, false).with_parameter(THETA, theta));
            }
            if let (true, Some(profile)) = (self.wants(Output::VelocityLoss), &profile) {
                // z = 0 has no place on the log axis; the law is the leading term of
                // heap_surface::velocity_loss, its coefficient exact (not fitted).
                let heap = paper_only(&heap)?;
                let v0 = profile.velocity[0];
                let below: Vec<_> =
                    zeta.iter().zip(&depths).zip(&profile.velocity).filter(|((&x, _), _)| x > 0.0).collect();
                let exact = below.iter().map(|((&x, _), &v)| (x, (v0 - v) / v0)).collect();
                let law = below
                    .iter()
                    .map(|((&x, &z), _)| Ok((x, heap_surface::velocity_loss(heap, z)?.leading / v0)))
                    .collect::<Result<_>>()?;
                loss.push(
                    series(format!("(V(0) − V)/V(0), exact, {tag}"), exact, false)
                        .with_parameter(THETA, theta),
                );
                loss.push(
                    series(format!("z^{{3/2}} law (Bagnold layer), {tag}"), law, true)
                        .with_parameter(THETA, theta),
                );
            }
            if self.wants(Output::VelocityFit) {
                let heap = paper_only(&heap)?;
                let points = zeta
                    .iter()
                    .zip(&depths)
                    .map(|(&x, &z)| Ok((x, heap.velocity_fit(z)?)))
                    .collect::<Result<_>>()?;
                curves.push(
                    series(format!("fit (eq. vsimpl), {tag}"), points, true).with_parameter(THETA, theta),
                );
            }
            if self.wants(Output::Compaction) {
                let heap = paper_only(&heap)?;
                let points = zeta
                    .iter()
                    .zip(&depths)
                    .map(|(&x, &z)| Ok((x, heap.reduced_compaction(z)?)))
                    .collect::<Result<_>>()?;
                curves.push(
                    series(format!("(φ − φ_{{m}})/(φ_{{M}} − φ_{{m}}), {tag}"), points, false)
                        .with_parameter(THETA, theta),
                );
            }
        }
        if self.wants(Output::MuI) {
            run.notes.push(heap_statement(&self.mu_i.params()?, &self.cases(Input::Theta)?)?);
        }
        let mut panels = Vec::new();
        if !curves.is_empty() {
            let y = match (
                self.wants(Output::Compaction),
                self.wants(Output::Velocity) || self.wants(Output::VelocityFit),
            ) {
                (true, true) => "V/V(0), (φ − φ_{m})/(φ_{M} − φ_{m})",
                (true, false) => "(φ − φ_{m})/(φ_{M} − φ_{m})",
                _ => "V/V(0)",
            };
            panels.push(panel("z/L(θ)", y, curves));
        }
        if !loss.is_empty() {
            panels.push(panel("z/L(θ)", "(V(0) − V)/V(0)", loss).log_x().log_y());
        }
        if !absolute.is_empty() {
            panels.push(panel("z/D (free surface at 0)", "V/√(gD)", absolute));
        }
        Ok(panels)
    }

    fn heap_sweep(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let thetas = self.cases(Input::Theta)?;
        let heaps = thetas.iter().map(|&t| paper_only(&run.heap(t)?).cloned()).collect::<Result<Vec<_>>>()?;
        let mut curves = Vec::new();
        if self.wants(Output::Flux) {
            let points = thetas.iter().zip(&heaps).map(|(&t, h)| (t, h.flux())).collect();
            curves.push(series("Q_{heap}/(D√(gD))".to_string(), points, false));
        }
        if self.wants(Output::Thickness) {
            let points =
                thetas.iter().zip(&heaps).map(|(&t, h)| (t, run.params.phi_max * h.thickness())).collect();
            curves.push(series("l(θ) = φ_{M} L(θ)/D".to_string(), points, false));
        }
        Ok(vec![panel("θ (deg)", "Q_{heap}/(D√(gD)), l(θ)", curves).log_y()])
    }

    fn heap_fit_error(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let mut curves = Vec::new();
        for theta in self.cases(Input::Theta)? {
            let heap = run.heap(theta)?;
            let heap = paper_only(&heap)?;
            let zeta = self.grid(self.extent.unwrap_or(5.0));
            let depths: Vec<f64> = zeta.iter().map(|x| x * heap.thickness()).collect();
            let profile = FreeSurface::new(&run.closure, theta.to_radians())?.profile(&depths)?;
            run.evaluations += u64::from(profile.evaluations);
            let v0 = profile.velocity[0];
            let points = zeta
                .iter()
                .zip(&depths)
                .zip(&profile.velocity)
                .map(|((&x, &z), &v)| Ok((x, heap.velocity_fit(z)? - v / v0)))
                .collect::<Result<_>>()?;
            curves.push(
                series(format!("eq. vsimpl − exact, θ = {theta}°"), points, false)
                    .with_parameter(THETA, theta),
            );
        }
        Ok(vec![panel("z/L(θ)", "V/V(0): fit − exact", curves)])
    }

    /// The chute's profiles and fit error share the exact profile, so one function draws
    /// both rows (the layout picks the panels).
    fn chute_profiles(&self, run: &mut Run) -> Result<Vec<Panel>> {
        self.chute(run, Layout::Profiles)
    }

    fn chute_fit_error(&self, run: &mut Run) -> Result<Vec<Panel>> {
        self.chute(run, Layout::FitError)
    }

    fn chute(&self, run: &mut Run, layout: Layout) -> Result<Vec<Panel>> {
        let params = run.params;
        let phi_w = self.need(Input::PhiW)?;
        let length = closed_chute::layer_length(&params)?;
        let mut velocity = Vec::new();
        let mut compaction = Vec::new();
        for p in self.cases(Input::P)? {
            let solver = ChuteSolver::new(&run.closure, p)?;
            let fit = VerticalChute::new(&params, p, phi_w)?;
            let tag = format!("P/(ρgDF_{{0}}) = {}", p / params.f0);
            let needs_velocity = self.wants(Output::Velocity) || layout == Layout::FitError;
            let profile = if needs_velocity { Some(solver.profile(phi_w, self.points)?) } else { None };
            let z: Vec<f64> = self.grid(fit.wall_position());
            if let Some(profile) = &profile {
                run.evaluations += u64::from(profile.evaluations);
                let exact: Vec<(f64, f64)> =
                    z.iter().zip(&profile.velocity).map(|(&x, &v)| (x / length, v)).collect();
                if layout == Layout::FitError {
                    let points = exact
                        .iter()
                        .zip(&z)
                        .map(|(&(x, v), &zz)| Ok((x, fit.velocity_fit(zz)? - v)))
                        .collect::<Result<_>>()?;
                    velocity.push(
                        series(format!("eq. eq:fit − exact, {tag}"), points, false)
                            .with_parameter(P, p / params.f0),
                    );
                    continue;
                }
                velocity.push(series(format!("exact, {tag}"), exact, false).with_parameter(P, p / params.f0));
            }
            if self.wants(Output::VelocityFit) && layout == Layout::Profiles {
                let points =
                    z.iter().map(|&zz| Ok((zz / length, fit.velocity_fit(zz)?))).collect::<Result<_>>()?;
                velocity.push(
                    series(format!("fit (eq. eq:fit), {tag}"), points, true).with_parameter(P, p / params.f0),
                );
            }
            if self.wants(Output::Compaction) && layout == Layout::Profiles {
                let points = z
                    .iter()
                    .map(|&zz| {
                        Ok((zz / length, closed_chute::compaction(&params, p, zz)?.phi / params.phi_max))
                    })
                    .collect::<Result<_>>()?;
                compaction.push(
                    series(format!("φ/φ_{{M}}, {tag}"), points, false).with_parameter(P, p / params.f0),
                );
            }
        }
        let x = "z μ_{N} φ_{M}/(D μ_{T} F_{0})";
        let mut panels = Vec::new();
        if !velocity.is_empty() {
            let y = if layout == Layout::FitError {
                "(V − V_{w})/(V_{plug} − V_{w}): fit − exact"
            } else {
                "(V − V_{w})/(V_{plug} − V_{w})"
            };
            panels.push(panel(x, y, velocity));
        }
        if !compaction.is_empty() {
            panels.push(panel(x, "φ/φ_{M}", compaction));
        }
        Ok(panels)
    }

    /// One column per S case (the paper's "left large S, right small S"), rows V, φ and
    /// u = φM − φ on a log axis, where a localized layer's resting part shows as the static
    /// law's steeper decay; the localization depth z_c from the solver marked.
    fn gravity_profiles(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let h = self.need(Input::H)?;
        let phi0 = self.need(Input::Phi0)?;
        let (mut velocity, mut compaction, mut gap) = (Vec::new(), Vec::new(), Vec::new());
        let x = "z/D (upper plate at 0)";
        for s in self.cases(Input::S)? {
            let shear = GravityShear::new(&run.closure, h, phi0, s)?;
            let solution = shear.solve()?;
            let profile = shear.profile(self.points)?;
            run.evaluations += u64::from(solution.evaluations) + u64::from(profile.evaluations);
            let depth = solution.localization_depth.filter(|&d| d > 0.0 && d < h);
            let tag = match depth {
                Some(_) => format!("S/(ρgD) = {s}: localized"),
                None => format!("S/(ρgD) = {s}: the whole layer moves"),
            };
            let mark = |panel: Panel| match depth {
                Some(d) => panel.with_marker(Marker { x: d, label: format!("z_{{c}} = {d:.2} D") }),
                None => panel,
            };
            let curve = |name: &str, values: &[f64]| {
                let points = profile.z.iter().copied().zip(values.iter().copied()).collect();
                vec![series(format!("{name}, {tag}"), points, false).with_parameter(S, s)]
            };
            if self.wants(Output::Velocity) {
                // Linear: on a log axis the resting part's exact zeros and V(h)'s rounding
                // residue would dominate; u below shows the two cases apart.
                velocity.push(mark(panel(x, "V/√(gD)", curve("V", &profile.velocity))));
            }
            if self.wants(Output::Compaction) {
                compaction.push(mark(panel(x, "φ (volume fraction)", curve("φ", &profile.phi))));
                gap.push(mark(panel(x, "u = φ_{M} − φ", curve("u", &profile.gap)).log_y()));
            }
        }
        Ok(velocity.into_iter().chain(compaction).chain(gap).collect())
    }

    fn plate_ratio(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let theta = self.need(Input::Theta)?;
        let heap = run.heap(theta)?;
        let heap = paper_only(&heap)?;
        let flow = FreeSurface::new(&run.closure, theta.to_radians())?;
        let q_heap = heap.flux();
        let l = heap.thickness();
        let ratios: Vec<f64> =
            uniform_grid(-3.0, 1.0, self.points).into_iter().map(|e| 10f64.powf(e)).collect();
        let mut exact = Vec::new();
        let mut small_h = Vec::new();
        for &r in &ratios {
            let q = flow.plate_flux(r * l, 0.0)?;
            run.evaluations += u64::from(q.evaluations);
            exact.push((r, q.value / q_heap));
            small_h
                .push((r, Plate::new(&run.params, theta.to_radians(), r * l, 0.0)?.flux_small_h() / q_heap));
        }
        let curves = vec![
            series("Q_{plate}/Q_{heap}, exact (eq. qplate)".to_string(), exact, false),
            series("h^{5/2} law (eq. qsimp)".to_string(), small_h, true),
        ];
        Ok(vec![panel("h/L(θ)", "Q_{plate}/Q_{heap} (V_{s} = 0)", curves).log_x().log_y()])
    }

    fn plate_profiles(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let theta = self.need(Input::Theta)?;
        let h = self.need(Input::H)?;
        let vs = self.need(Input::Vs)?;
        let profile = FreeSurface::new(&run.closure, theta.to_radians())?.plate_profile(&self.grid(h), vs)?;
        run.evaluations += u64::from(profile.evaluations);
        let mut panels = Vec::new();
        if self.wants(Output::Velocity) {
            let points = profile.z.iter().copied().zip(profile.velocity.iter().copied()).collect();
            panels.push(panel(
                "z/D (free surface at 0)",
                "V/√(gD)",
                vec![series("V".to_string(), points, false)],
            ));
        }
        if self.wants(Output::Compaction) {
            let points = profile.z.iter().copied().zip(profile.phi.iter().copied()).collect();
            panels.push(panel(
                "z/D (free surface at 0)",
                "φ (volume fraction)",
                vec![series("φ".to_string(), points, false)],
            ));
        }
        Ok(panels)
    }
}

/// What one computation shares: the parameters, the closure (one type for every kind, so
/// that the drawing functions of [`LayoutSpec::draw`] are plain `fn`s; each of its methods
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
