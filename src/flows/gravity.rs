//! Plane shear with gravity (section "With gravity"), as one problem, and its one answer
//! type, [`GravitySolution`], which both the closed-form layer
//! ([`crate::analytic::gravity::layer`]) and the general solve
//! ([`crate::numeric::flows::gravity::GravityShear`]) are read into.

use super::estimate::Estimate;
use super::problem::FlowProblem;
use super::quantity::Evaluation;
use super::request::{Request, Rheology};
use super::spec::{flow, general_profile, ProfileGrid, ProfileSpec};
use crate::analytic::gravity::{self as closed, GravityLayer};
use crate::error::Result;
use crate::model::inputs::Input;
use crate::model::{loose_top_warning, AnyClosure, Closure, ClosureSpec, Compaction, Params, ShearState};
use crate::numeric::flows::gravity::{phi_star_estimated, GravityShear, GravityShearSolution};
use crate::numeric::flows::profile::Profile;

/// A layer of height h, at rest with φ0(0) at the upper plate, under shear stress S.
///
/// ```
/// use granshear::{Params, flows::{gravity::GravityFlow, FlowProblem}, model::{ClosureSpec, ShearState}};
/// let flow = GravityFlow::new(&Params::default(), ClosureSpec::Paper, 60.0, 0.55, 0.9)?;
/// let (exact, general) = (flow.closed_form().unwrap()?, flow.solve()?);
/// assert_eq!((exact.state, general.state), (ShearState::Localized, ShearState::Localized));
/// assert!((general.phi_top.value / exact.phi_top.value - 1.0).abs() < 1e-11);
/// assert!(exact.velocity_drop.is_none() && general.velocity_drop.is_some());
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct GravityFlow<C: Closure = AnyClosure> {
    closure: C,
    h: f64,
    phi0: f64,
    s: f64,
    params: Option<Params>,
}

/// The solved layer, from either method.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GravitySolution {
    /// Static, moving all the way down, or localized.
    pub state: ShearState,
    /// φ(0), the compaction at the upper plate.
    pub phi_top: Estimate,
    /// φ(h), the compaction at the lower plate.
    pub phi_bottom: Estimate,
    /// The depth where the shear stops (0 at rest, None when the whole layer moves).
    pub localization_depth: Option<Estimate>,
    /// φ* with S = μF(φ*) where the general solve found it (None at rest or without
    /// friction, and from the closed form).
    pub phi_star: Option<Compaction>,
    /// V(0) − V(h), from the general solve only (the closed form has no velocity).
    pub velocity_drop: Option<Estimate>,
    /// Closure evaluations (general solve) or mass-balance evaluations (closed form).
    pub evaluations: u32,
    /// Validity warnings: φ(0) below φm.
    pub warnings: Vec<String>,
}

impl GravitySolution {
    /// The closed-form layer, with the loose-top warning for φm.
    pub fn from_layer(layer: &GravityLayer, phi_m: f64) -> Self {
        // A localized layer's root search carries estimates; the other states are closed forms.
        let with = |value: f64, error: Option<f64>| match error {
            Some(e) => Estimate::estimated(value, e, layer.evaluations),
            None => Estimate::exact(value),
        };
        let errors = layer.errors;
        GravitySolution {
            state: layer.state,
            phi_top: with(layer.phi_top.phi, errors.map(|e| e.phi_top)),
            phi_bottom: with(layer.phi_bottom.phi, errors.map(|e| e.phi_bottom)),
            localization_depth: layer
                .localization_depth
                .map(|z| with(z, errors.map(|e| e.localization_depth))),
            phi_star: None,
            velocity_drop: None,
            evaluations: layer.evaluations,
            warnings: loose_top_warning(layer.phi_top.phi, phi_m).into_iter().collect(),
        }
    }

    /// The general solve's answer, its error estimates attached.
    pub fn from_general(solution: &GravityShearSolution) -> Self {
        let with = |value: f64, error: f64| Estimate::estimated(value, error, solution.evaluations);
        GravitySolution {
            state: solution.state,
            phi_top: with(solution.phi_top.phi, solution.phi_top_error),
            phi_bottom: with(solution.phi_bottom.phi, solution.phi_bottom_error),
            localization_depth: solution
                .localization_depth
                .map(|z| with(z, solution.localization_depth_error)),
            phi_star: solution.phi_star,
            velocity_drop: Some(with(solution.velocity_drop, solution.velocity_drop_error)),
            evaluations: solution.evaluations,
            warnings: solution.warnings.clone(),
        }
    }
}

impl GravityFlow<AnyClosure> {
    /// h > 0, φm ≤ φ0(0) < φM, S ≥ 0.
    ///
    /// ```
    /// use granshear::{Params, flows::gravity::GravityFlow, model::ClosureSpec};
    /// assert!(GravityFlow::new(&Params::default(), ClosureSpec::Paper, 60.0, 0.7, 0.9).is_err());
    /// ```
    pub fn new(params: &Params, spec: ClosureSpec, h: f64, phi0: f64, s: f64) -> Result<Self> {
        let flow = GravityFlow::with_closure(spec.build(params)?, h, phi0, s)?;
        Ok(GravityFlow { params: spec.is_paper().then_some(*params), ..flow })
    }
}

impl<C: Closure> GravityFlow<C> {
    /// Any closure (no closed form).
    pub fn with_closure(closure: C, h: f64, phi0: f64, s: f64) -> Result<Self> {
        GravityShear::new(&closure, h, phi0, s)?;
        Ok(GravityFlow { closure, h, phi0, s, params: None })
    }

    /// The general solver underneath, for profiles.
    pub fn solver(&self) -> Result<GravityShear<'_, C>> {
        GravityShear::new(&self.closure, self.h, self.phi0, self.s)
    }
}

impl<C: Closure> FlowProblem for GravityFlow<C> {
    type Solution = GravitySolution;

    /// The closed-form layer of the paper's closure (closed-form masses, Brent on ln u(0),
    /// which can in principle fail to bracket, hence the inner `Result`).
    fn closed_form(&self) -> Option<Result<GravitySolution>> {
        let params = self.params?;
        Some(
            closed::layer(&params, self.h, self.phi0, self.s)
                .map(|layer| GravitySolution::from_layer(&layer, params.phi_m)),
        )
    }

    /// The general solve: Brent on mass conservation, DOP853 on the moving and static laws.
    fn solve(&self) -> Result<GravitySolution> {
        Ok(GravitySolution::from_general(&self.solver()?.solve()?))
    }
}

flow! {
    /// The registration of plane shear with gravity: the compaction lengths, φ*, the logistic
    /// profiles, the solved layer, and its profile.
    pub static FLOW = "gravity", Rheology::Paper, profile: Some(ProfileSpec {
        inputs: &[Input::H, Input::Phi0, Input::S],
        method: "numeric: mass conservation by Brent, moving and static laws, running integral for V",
        depth: false,
        compute: general_profile!(profile),
    });
    GravityStaticLength = "gravity-static-length", [], Length, "L0 = F0/φM, static compaction length",
        closed: static_length_closed;
    GravityMovingLength = "gravity-moving-length", [], Length,
        "L = L0/(1 + μ μN/μT), moving compaction length",
        closed: moving_length_closed;
    GravityPhiStar = "gravity-phi-star", [S], One, "φ* with S = μF(φ*)",
        closed: phi_star_closed, general: phi_star;
    GravityStaticPhi = "gravity-static-phi", [Phi0, Z], One, "φ0(z), static profile through φ0(0)",
        closed: static_phi_closed;
    GravityMovingPhi = "gravity-moving-phi", [PhiTop, Z], One, "φ(z), moving profile through φ(0)",
        closed: moving_phi_closed;
    GravityPhiTopUniform = "gravity-phi-top-uniform", [H, Phi0], One,
        "φ(0) by mass conservation if the whole layer moves (closed form)",
        closed: phi_top_uniform_closed;
    GravityPhiTop = "gravity-phi-top", [H, Phi0, S], One, "φ(0) by mass conservation, with localization",
        closed: phi_top_closed, general: phi_top;
    GravityPhiBottom = "gravity-phi-bottom", [H, Phi0, S], One, "φ(h) at the lower plate, with localization",
        closed: phi_bottom_closed, general: phi_bottom;
    GravityLocalizationDepth = "gravity-localization-depth", [H, Phi0, S], Length,
        "depth where the shear stops (null if none)",
        closed: localization_depth_closed, general: localization_depth;
    GravityVelocityDrop = "gravity-velocity-drop", [H, Phi0, S], Velocity, "V(0) − V(h)",
        general: velocity_drop;
}

/// h, φ0(0) and S of a request.
fn layer_inputs(request: &Request) -> Result<(f64, f64, f64)> {
    Ok((request.need(Input::H)?, request.need(Input::Phi0)?, request.need(Input::S)?))
}

fn static_length_closed(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(closed::static_length(request.params)?, "closed form: L0 = F0/phi_M"))
}

fn moving_length_closed(request: &Request) -> Result<Evaluation> {
    let length = closed::moving_length(request.params)?;
    Ok(Evaluation::closed_form(length, "closed form: L = L0/(1 + mu muN/muT)"))
}

fn phi_star_closed(request: &Request) -> Result<Evaluation> {
    let phi = closed::phi_star(request.params, request.need(Input::S)?)?.phi;
    Ok(Evaluation::closed_form(phi, "closed form: S = mu F(phi*)"))
}

fn static_phi_closed(request: &Request) -> Result<Evaluation> {
    let found = closed::static_profile(request.params, request.need(Input::Phi0)?, request.need(Input::Z)?)?;
    Ok(Evaluation::closed_form(found.phi, "closed form: static logistic profile"))
}

fn moving_phi_closed(request: &Request) -> Result<Evaluation> {
    let found =
        closed::moving_profile(request.params, request.need(Input::PhiTop)?, request.need(Input::Z)?)?;
    Ok(Evaluation::closed_form(found.phi, "closed form: moving logistic profile"))
}

fn phi_top_uniform_closed(request: &Request) -> Result<Evaluation> {
    let found = closed::phi_top_uniform(request.params, request.need(Input::H)?, request.need(Input::Phi0)?)?;
    Ok(Evaluation::closed_form(found.phi, "closed form: mass conservation of two logistic profiles"))
}

/// Which value of a solved layer a quantity reads.
type Pick = fn(&GravitySolution) -> Option<Estimate>;

/// A value of the closed-form layer at the request's h, φ0(0) and S.
fn layer_closed(request: &Request, pick: Pick) -> Result<Evaluation> {
    let (h, phi0, s) = layer_inputs(request)?;
    let params = request.params;
    // The closed-form layer alone: building the general solver (GravityFlow::new) only to
    // validate cost more than the closed forms themselves.
    let solution = GravitySolution::from_layer(&closed::layer(params, h, phi0, s)?, params.phi_m);
    // Only a localized layer needs the root search; at rest or moving all the way down the
    // layer is the closed forms alone.
    let method = match solution.state {
        ShearState::Localized => "closed-form masses of the logistic profiles, Brent on ln(u(0)/u*)",
        _ => "closed form: logistic profiles (at rest, or moving through the whole layer)",
    };
    Ok(layer_evaluation(solution, pick, method))
}

fn phi_top_closed(request: &Request) -> Result<Evaluation> {
    layer_closed(request, |s| Some(s.phi_top))
}

fn phi_bottom_closed(request: &Request) -> Result<Evaluation> {
    layer_closed(request, |s| Some(s.phi_bottom))
}

fn localization_depth_closed(request: &Request) -> Result<Evaluation> {
    layer_closed(request, |s| s.localization_depth)
}

fn phi_star<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    Ok(match phi_star_estimated(closure, request.need(Input::S)?)? {
        Some((star, error)) => Evaluation::solved(star.phi, error, "numeric: Brent on S = mu F(phi*)"),
        // Without friction at φM the layer always moves: φ* = φM exactly, no root.
        None => Evaluation::solved(closure.phi_max(), 0.0, "exact: phi* = phi_M without friction at phi_M"),
    })
}

/// A value of the layer solved on the general path for `closure`.
fn layer_general<C: Closure>(closure: &C, request: &Request, pick: Pick) -> Result<Evaluation> {
    let (h, phi0, s) = layer_inputs(request)?;
    Ok(layer_evaluation(
        GravityFlow::with_closure(closure, h, phi0, s)?.solve()?,
        pick,
        "numeric: Brent on mass conservation, DOP853 on the moving and static laws",
    ))
}

fn phi_top<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    layer_general(closure, request, |s| Some(s.phi_top))
}

fn phi_bottom<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    layer_general(closure, request, |s| Some(s.phi_bottom))
}

fn localization_depth<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    layer_general(closure, request, |s| s.localization_depth)
}

fn velocity_drop<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    layer_general(closure, request, |s| s.velocity_drop)
}

/// The value `pick` reads of a solved layer (φ(0), φ(h), the localization depth or the
/// velocity drop), with its warnings and the note that a layer at rest did not move.
fn layer_evaluation(solution: GravitySolution, pick: Pick, method: &'static str) -> Evaluation {
    let estimate = pick(&solution);
    let mut warnings = solution.warnings;
    if solution.state == ShearState::Static {
        warnings.push("S <= mu F(phi0(0)): the whole layer is at rest".to_string());
    }
    Evaluation {
        value: estimate.map(|e| e.value),
        method,
        error_estimate: estimate.and_then(|e| e.error_estimate),
        warnings,
    }
}

/// The layer's profile from the upper plate to h.
fn profile<C: Closure>(closure: &C, request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let (h, phi0, s) = layer_inputs(request)?;
    GravityShear::new(closure, h, phi0, s)?.profile(grid.points)
}
