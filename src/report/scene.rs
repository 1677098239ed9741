//! Scenes: a TOML file describes one figure — the flow, its parameters, an optional sweep,
//! and the outputs wanted — and [`Scene::compute`] computes exactly those outputs.
//!
//! ```toml
//! title = "Fig. 2: heap velocity and compaction"
//! caption = "V/V(0) and (φ − φm)/Δ against z/L(θ); the fit of eq. vsimpl dashed."
//! flow = "heap"              # heap | plate | gravity | chute
//! layout = "profiles"        # profiles | sweep | fit-error | plate-ratio
//! outputs = ["velocity", "velocity_fit", "compaction"]
//! extent = 5.0               # profiles: z range in the flow's own length (L, L*, h)
//! points = 201
//! [params]                   # overrides of MODEL.md's defaults
//! mu = 0.36
//! [inputs]                   # flow inputs, θ in degrees
//! theta = 25.0
//! [sweep]                    # optional: one input over values, or from/to/count
//! input = "theta"
//! values = [21.0, 25.0]
//! ```
//!
//! A scene asking for the compaction only runs no velocity quadrature, and a profile is
//! computed in one sweep (one ODE pass and cumulative quadrature), never one integral per
//! point from scratch. A malformed scene is an [`Error::Input`] naming the file, the line
//! and the field.

use super::figure::{Figure, Panel, Series};
use crate::analytic::chute::{self as closed_chute, VerticalChute};
use crate::analytic::heap::Heap;
use crate::analytic::plate::Plate;
use crate::error::{Error, Result};
use crate::model::{PaperClosure, Params};
use crate::numeric::chute::ChuteSolver;
use crate::numeric::free_surface::FreeSurface;
use crate::numeric::gravity::GravityShear;
use crate::numeric::profile::uniform_grid;
use serde::Deserialize;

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
        }
    }
}

/// Parameter overrides; absent fields keep MODEL.md's defaults.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParamOverrides {
    phi_m: Option<f64>,
    phi_max: Option<f64>,
    f0: Option<f64>,
    mu_t0: Option<f64>,
    mu: Option<f64>,
    dilatancy: Option<f64>,
}

/// Flow inputs of a scene (θ in degrees).
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneInputs {
    theta: Option<f64>,
    h: Option<f64>,
    vs: Option<f64>,
    phi0: Option<f64>,
    s: Option<f64>,
    p: Option<f64>,
    phi_w: Option<f64>,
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
    flow: SceneFlow,
    layout: Layout,
    outputs: Vec<Output>,
    #[serde(default)]
    params: ParamOverrides,
    #[serde(default)]
    inputs: SceneInputs,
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
        scene.params().map_err(|e| fail("[params]", format!("params: {e}")))?;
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
        if let Some(sweep) = &scene.sweep {
            let values = sweep.values().map_err(|m| fail("[sweep]", m))?;
            if !["theta", "s", "p", "h"].contains(&sweep.input.as_str()) {
                return Err(fail(
                    "input",
                    format!("sweep input `{}` is not one of theta, s, p, h", sweep.input),
                ));
            }
            if values.is_empty() {
                return Err(fail("[sweep]", "sweep: no values".to_string()));
            }
        }
        let allowed: &[Output] = match (scene.flow, scene.layout) {
            (SceneFlow::Heap, Layout::Profiles) | (SceneFlow::Chute, Layout::Profiles) => {
                &[Output::Velocity, Output::VelocityFit, Output::Compaction]
            }
            (SceneFlow::Gravity, Layout::Profiles) | (SceneFlow::Plate, Layout::Profiles) => {
                &[Output::Velocity, Output::Compaction]
            }
            (SceneFlow::Heap, Layout::Sweep) => &[Output::Flux, Output::Thickness],
            (SceneFlow::Heap, Layout::FitError) | (SceneFlow::Chute, Layout::FitError) => {
                &[Output::VelocityFit]
            }
            (SceneFlow::Plate, Layout::PlateRatio) => &[Output::Flux],
            (flow, layout) => {
                let (flow, layout) =
                    (format!("{flow:?}").to_lowercase(), format!("{layout:?}").to_lowercase());
                return Err(fail("layout", format!("layout `{layout}` is not available for flow `{flow}`")));
            }
        };
        if let Some(bad) = scene.outputs.iter().find(|o| !allowed.contains(o)) {
            let allowed: Vec<_> = allowed.iter().map(|o| o.name()).collect();
            let message = format!(
                "output `{}` is not available for this flow and layout; allowed: {}",
                bad.name(),
                allowed.join(", ")
            );
            return Err(fail("outputs", message));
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

    /// The parameters: MODEL.md's defaults with the scene's overrides, validated.
    pub fn params(&self) -> Result<Params> {
        let d = Params::default();
        let o = &self.params;
        Params::new(
            o.phi_m.unwrap_or(d.phi_m),
            o.phi_max.unwrap_or(d.phi_max),
            o.f0.unwrap_or(d.f0),
            o.mu_t0.unwrap_or(d.mu_t0),
            o.mu.unwrap_or(d.mu),
            o.dilatancy.unwrap_or(d.dilatancy),
        )
    }

    /// Whether the scene asks for an output.
    fn wants(&self, output: Output) -> bool {
        self.outputs.contains(&output)
    }

    fn need(&self, value: Option<f64>, name: &'static str) -> Result<f64> {
        value.ok_or_else(|| Error::MissingInput { quantity: format!("scene {:?}", self.title), name })
    }

    /// The values of the swept input (θ in degrees), or the single fixed value.
    fn cases(&self, input: &str, fixed: Option<f64>) -> Result<Vec<f64>> {
        match &self.sweep {
            Some(sweep) if sweep.input == input => sweep.values().map_err(Error::NoSolution),
            _ => Ok(vec![self.need(fixed, input_name(input))?]),
        }
    }

    /// Computes the scene's figure, and only what its outputs ask for.
    pub fn compute(&self) -> Result<Computed> {
        let params = self.params()?;
        let closure = PaperClosure::new(params)?;
        let mut evaluations = 0u64;
        let n = self.points;
        let grid = |end: f64| uniform_grid(0.0, end, n);
        let series = |label: String, points: Vec<(f64, f64)>, dashed: bool| {
            let curve = Series::new(label, points);
            if dashed {
                curve.dashed()
            } else {
                curve
            }
        };
        let panels = match (self.flow, self.layout) {
            (SceneFlow::Heap, Layout::Profiles) => {
                let mut curves = Vec::new();
                for theta in self.cases("theta", self.inputs.theta)? {
                    let heap = Heap::new(&params, theta.to_radians())?;
                    let l = heap.thickness();
                    let zeta = grid(self.extent.unwrap_or(5.0));
                    let depths: Vec<f64> = zeta.iter().map(|x| x * l).collect();
                    let tag = format!("θ = {theta}°");
                    if self.wants(Output::Velocity) {
                        let profile = FreeSurface::new(&closure, theta.to_radians())?.profile(&depths)?;
                        evaluations += u64::from(profile.evaluations);
                        let v0 = profile.velocity[0];
                        let points = zeta.iter().zip(&profile.velocity).map(|(&x, &v)| (x, v / v0)).collect();
                        curves.push(
                            series(format!("V/V(0), exact, {tag}"), points, false)
                                .with_parameter(THETA, theta),
                        );
                    }
                    if self.wants(Output::VelocityFit) {
                        let points = zeta
                            .iter()
                            .zip(&depths)
                            .map(|(&x, &z)| Ok((x, heap.velocity_fit(z)?)))
                            .collect::<Result<_>>()?;
                        curves.push(
                            series(format!("fit (eq. vsimpl), {tag}"), points, true)
                                .with_parameter(THETA, theta),
                        );
                    }
                    if self.wants(Output::Compaction) {
                        let points = zeta
                            .iter()
                            .zip(&depths)
                            .map(|(&x, &z)| Ok((x, heap.reduced_compaction(z)?)))
                            .collect::<Result<_>>()?;
                        curves.push(
                            series(format!("(φ − φm)/(φM − φm), {tag}"), points, false)
                                .with_parameter(THETA, theta),
                        );
                    }
                }
                vec![panel("z/L(θ)", "V/V(0), (φ − φm)/(φM − φm)", curves)]
            }
            (SceneFlow::Heap, Layout::Sweep) => {
                let thetas = self.cases("theta", self.inputs.theta)?;
                let heaps =
                    thetas.iter().map(|t| Heap::new(&params, t.to_radians())).collect::<Result<Vec<_>>>()?;
                let mut curves = Vec::new();
                if self.wants(Output::Flux) {
                    let points = thetas.iter().zip(&heaps).map(|(&t, h)| (t, h.flux())).collect();
                    curves.push(series("Q_heap/(D√(gD))".to_string(), points, false));
                }
                if self.wants(Output::Thickness) {
                    let points = thetas
                        .iter()
                        .zip(&heaps)
                        .map(|(&t, h)| (t, params.phi_max * h.thickness()))
                        .collect();
                    curves.push(series("l(θ) = φM L(θ)/D".to_string(), points, false));
                }
                vec![Panel { log_y: true, ..panel("θ (degrees)", "Q_heap, l(θ)", curves) }]
            }
            (SceneFlow::Heap, Layout::FitError) => {
                let mut curves = Vec::new();
                for theta in self.cases("theta", self.inputs.theta)? {
                    let heap = Heap::new(&params, theta.to_radians())?;
                    let zeta = grid(self.extent.unwrap_or(5.0));
                    let depths: Vec<f64> = zeta.iter().map(|x| x * heap.thickness()).collect();
                    let profile = FreeSurface::new(&closure, theta.to_radians())?.profile(&depths)?;
                    evaluations += u64::from(profile.evaluations);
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
                vec![panel("z/L(θ)", "fit − exact, V/V(0)", curves)]
            }
            (SceneFlow::Chute, layout) => {
                let phi_w = self.need(self.inputs.phi_w, "phi_w")?;
                let length = closed_chute::layer_length(&params)?;
                let mut velocity = Vec::new();
                let mut compaction = Vec::new();
                for p in self.cases("p", self.inputs.p)? {
                    let solver = ChuteSolver::new(&closure, p)?;
                    let fit = VerticalChute::new(&params, p, phi_w)?;
                    let tag = format!("P/(ρgDF0) = {}", p / params.f0);
                    let needs_velocity = self.wants(Output::Velocity) || layout == Layout::FitError;
                    let profile = if needs_velocity { Some(solver.profile(phi_w, n)?) } else { None };
                    let z: Vec<f64> = grid(fit.wall_position());
                    if let Some(profile) = &profile {
                        evaluations += u64::from(profile.evaluations);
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
                        velocity.push(
                            series(format!("exact, {tag}"), exact, false).with_parameter(P, p / params.f0),
                        );
                    }
                    if self.wants(Output::VelocityFit) && layout == Layout::Profiles {
                        let points = z
                            .iter()
                            .map(|&zz| Ok((zz / length, fit.velocity_fit(zz)?)))
                            .collect::<Result<_>>()?;
                        velocity.push(
                            series(format!("fit (eq. eq:fit), {tag}"), points, true)
                                .with_parameter(P, p / params.f0),
                        );
                    }
                    if self.wants(Output::Compaction) && layout == Layout::Profiles {
                        let points = z
                            .iter()
                            .map(|&zz| {
                                Ok((
                                    zz / length,
                                    closed_chute::compaction(&params, p, zz)?.phi / params.phi_max,
                                ))
                            })
                            .collect::<Result<_>>()?;
                        compaction.push(
                            series(format!("φ/φM, {tag}"), points, false).with_parameter(P, p / params.f0),
                        );
                    }
                }
                let x = "z μN φM/(D μT F0)";
                let mut panels = Vec::new();
                if !velocity.is_empty() {
                    let y = if layout == Layout::FitError {
                        "fit − exact"
                    } else {
                        "(V − Vw)/(Vplug − Vw)"
                    };
                    panels.push(panel(x, y, velocity));
                }
                if !compaction.is_empty() {
                    panels.push(panel(x, "φ/φM", compaction));
                }
                panels
            }
            (SceneFlow::Gravity, _) => {
                let h = self.need(self.inputs.h, "h")?;
                let phi0 = self.need(self.inputs.phi0, "phi0")?;
                let mut velocity = Vec::new();
                let mut compaction = Vec::new();
                for s in self.cases("s", self.inputs.s)? {
                    let profile = GravityShear::new(&closure, h, phi0, s)?.profile(n)?;
                    evaluations += u64::from(profile.evaluations);
                    let tag = format!("S/(ρgD) = {s}");
                    if self.wants(Output::Velocity) {
                        velocity.push(
                            series(
                                tag.clone(),
                                profile.z.iter().copied().zip(profile.velocity.iter().copied()).collect(),
                                false,
                            )
                            .with_parameter(S, s),
                        );
                    }
                    if self.wants(Output::Compaction) {
                        compaction.push(
                            series(
                                tag,
                                profile.z.iter().copied().zip(profile.phi.iter().copied()).collect(),
                                false,
                            )
                            .with_parameter(S, s),
                        );
                    }
                }
                let mut panels = Vec::new();
                if !velocity.is_empty() {
                    panels.push(panel("z/D (upper plate at 0)", "V/√(gD)", velocity));
                }
                if !compaction.is_empty() {
                    panels.push(panel("z/D (upper plate at 0)", "φ", compaction));
                }
                panels
            }
            (SceneFlow::Plate, Layout::PlateRatio) => {
                let theta = self.need(self.inputs.theta, "theta")?;
                let heap = Heap::new(&params, theta.to_radians())?;
                let flow = FreeSurface::new(&closure, theta.to_radians())?;
                let q_heap = heap.flux();
                let l = heap.thickness();
                let ratios: Vec<f64> =
                    uniform_grid(-3.0, 1.0, n).into_iter().map(|e| 10f64.powf(e)).collect();
                let mut exact = Vec::new();
                let mut small_h = Vec::new();
                for &r in &ratios {
                    let q = flow.plate_flux(r * l, 0.0)?;
                    evaluations += u64::from(q.evaluations);
                    exact.push((r, q.value / q_heap));
                    small_h.push((
                        r,
                        Plate::new(&params, theta.to_radians(), r * l, 0.0)?.flux_small_h() / q_heap,
                    ));
                }
                let curves = vec![
                    series("Q_plate/Q_heap, exact (eq. qplate)".to_string(), exact, false),
                    series("h^{5/2} law (eq. qsimp)".to_string(), small_h, true),
                ];
                vec![Panel {
                    log_x: true, log_y: true, ..panel("h/L(θ)", "Q_plate/Q_heap (Vs = 0)", curves)
                }]
            }
            (SceneFlow::Heap, Layout::PlateRatio) => {
                return Err(Error::NoSolution("layout plate-ratio needs flow plate".to_string()))
            }
            (SceneFlow::Plate, _) => {
                let theta = self.need(self.inputs.theta, "theta")?;
                let h = self.need(self.inputs.h, "h")?;
                let vs = self.need(self.inputs.vs, "vs")?;
                let profile = FreeSurface::new(&closure, theta.to_radians())?.plate_profile(&grid(h), vs)?;
                evaluations += u64::from(profile.evaluations);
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
                        "φ",
                        vec![series("φ".to_string(), points, false)],
                    ));
                }
                panels
            }
        };
        Ok(Computed { figure: Figure::new(self.title.clone(), panels), evaluations, params })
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

/// The static name of a sweepable input.
fn input_name(input: &str) -> &'static str {
    match input {
        "theta" => "theta",
        "s" => "s",
        "p" => "p",
        _ => "h",
    }
}
