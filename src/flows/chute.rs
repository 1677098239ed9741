//! The vertical chute (section 3): grains between two walls under wall pressure P, with
//! wall compaction φw, as one problem.

use super::estimate::Estimate;
use super::problem::FlowProblem;
use super::quantity::Evaluation;
use super::request::{Request, Rheology};
use super::spec::{flow, general_profile, ProfileGrid, ProfileSpec};
use crate::analytic::chute::{self as closed, VerticalChute};
use crate::error::Result;
use crate::model::inputs::Input;
use crate::model::{AnyClosure, Closure, ClosureSpec, Params};
use crate::numeric::flows::chute::ChuteSolver;
use crate::numeric::flows::profile::Profile;

/// A chute under pressure P with wall compaction φw, for a closure.
///
/// ```
/// use granshear::{Params, flows::{chute::ChuteFlow, FlowProblem}, model::ClosureSpec};
/// let chute = ChuteFlow::new(&Params::default(), ClosureSpec::Paper, 3.0, 0.55)?;
/// let (exact, general) = (chute.closed_form().unwrap()?, chute.solve()?);
/// assert!((general.layer_width.value / exact.layer_width.value - 1.0).abs() < 1e-12);
/// assert!(exact.velocity_jump.is_none() && general.velocity_jump.is_some());
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct ChuteFlow<C: Closure = AnyClosure> {
    closure: C,
    pressure: f64,
    phi_w: f64,
    closed: Option<VerticalChute>,
}

/// What a chute gives.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ChuteSolution {
    /// φ*, the plug compaction (P = F(φ*)).
    pub plug_compaction: Estimate,
    /// z* = μF(φ*)/φ*, the plug half-width.
    pub plug_half_width: Estimate,
    /// zw − z*, the shear-layer width.
    pub layer_width: Estimate,
    /// Vplug − Vw, from the general solve only (no closed form).
    pub velocity_jump: Option<Estimate>,
}

impl ChuteFlow<AnyClosure> {
    /// P > 0 and φm < φw < φ*.
    ///
    /// ```
    /// use granshear::{Params, flows::chute::ChuteFlow, model::ClosureSpec};
    /// assert!(ChuteFlow::new(&Params::default(), ClosureSpec::Paper, 3.0, 0.7).is_err());
    /// ```
    pub fn new(params: &Params, spec: ClosureSpec, pressure: f64, phi_w: f64) -> Result<Self> {
        let closed = if spec.is_paper() { Some(VerticalChute::new(params, pressure, phi_w)?) } else { None };
        let flow = ChuteFlow::with_closure(spec.build(params)?, pressure, phi_w)?;
        Ok(ChuteFlow { closed, ..flow })
    }
}

impl<C: Closure> ChuteFlow<C> {
    /// Any closure (no closed form).
    pub fn with_closure(closure: C, pressure: f64, phi_w: f64) -> Result<Self> {
        ChuteSolver::new(&closure, pressure)?.check_wall(phi_w)?;
        Ok(ChuteFlow { closure, pressure, phi_w, closed: None })
    }

    /// The general solver underneath, for profiles.
    pub fn solver(&self) -> Result<ChuteSolver<'_, C>> {
        ChuteSolver::new(&self.closure, self.pressure)
    }
}

impl<C: Closure> FlowProblem for ChuteFlow<C> {
    type Solution = ChuteSolution;

    /// The closed forms of the paper's closure.
    fn closed_form(&self) -> Option<Result<ChuteSolution>> {
        self.closed.map(|chute| {
            Ok(ChuteSolution {
                plug_compaction: Estimate::exact(chute.plug().phi),
                plug_half_width: Estimate::exact(chute.plug_half_width()),
                layer_width: Estimate::exact(chute.layer_width()),
                velocity_jump: None,
            })
        })
    }

    /// The general solve: Brent on P = F(φ*), tanh-sinh on eqs. denschute and velochute.
    fn solve(&self) -> Result<ChuteSolution> {
        let solver = self.solver()?;
        Ok(ChuteSolution {
            plug_compaction: Estimate::estimated(solver.plug().phi, solver.plug_error(), 0),
            plug_half_width: plug_half_width_estimate(&solver),
            layer_width: solver.layer_width(self.phi_w)?.into(),
            velocity_jump: Some(solver.velocity_jump(self.phi_w)?.into()),
        })
    }
}

/// z* = μ(φ*) P/φ* with the error that φ*'s carries, |dz*/dφ| δφ* with
/// dz*/dφ = P (μ′/φ − μ/φ²), plus 4 ulps of z* for its own rounding.
fn plug_half_width_estimate<C: Closure + ?Sized>(solver: &ChuteSolver<'_, C>) -> Estimate {
    let (cl, plug, width) = (solver.closure(), solver.plug(), solver.plug_half_width());
    let slope = (cl.friction_slope(plug) / plug.phi - cl.friction(plug) / (plug.phi * plug.phi)).abs();
    let error = solver.pressure() * slope * solver.plug_error() + 4.0 * f64::EPSILON * width;
    Estimate::estimated(width, error, 0)
}

flow! {
    /// The chute's registration: the plug, the shear layer, the velocity jump, and its profile.
    pub static FLOW = "chute", Rheology::Paper, profile: Some(ProfileSpec {
        inputs: &[Input::P, Input::PhiW],
        method: "numeric: DOP853 on eq. denschute, running integral on eq. velochute",
        depth: false,
        compute: general_profile!(profile),
    });
    ChutePhiStar = "chute-phi-star", [P], One, "φ*, plug compaction, P = F(φ*)",
        closed: phi_star_closed, general: phi_star;
    ChutePlugHalfWidth = "chute-plug-half-width", [P], Length, "z* = μF(φ*)/φ*, plug half-width",
        closed: plug_half_width_closed, general: plug_half_width;
    ChuteLayerLength = "chute-layer-length", [], Length, "L* = μT F0/(μN φM), shear-layer length",
        closed: layer_length_closed;
    ChuteLayerWidth = "chute-layer-width", [P, PhiW], Length, "zw − z*, shear-layer width from φw",
        closed: layer_width_closed, general: layer_width;
    ChutePhi = "chute-phi", [P, Z], One, "φ(z) from the mid-plane (eq. eq:phic)",
        closed: phi_closed;
    ChuteVelocityFit = "chute-velocity-fit", [P, PhiW, Z], One,
        "(V − Vw)/(Vplug − Vw) by the paper's fit (eq. eq:fit)",
        closed: velocity_fit_closed;
    ChuteVelocityJump = "chute-velocity-jump", [P, PhiW], Velocity, "Vplug − Vw across the shear layer",
        general: velocity_jump;
}

fn phi_star_closed(request: &Request) -> Result<Evaluation> {
    let phi = closed::plug_compaction(request.params, request.need(Input::P)?)?.phi;
    Ok(Evaluation::closed_form(phi, "closed form: P = F(phi*)"))
}

fn plug_half_width_closed(request: &Request) -> Result<Evaluation> {
    let width = closed::plug_half_width(request.params, request.need(Input::P)?)?;
    Ok(Evaluation::closed_form(width, "closed form: z* = mu F(phi*)/phi*"))
}

fn layer_length_closed(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(closed::layer_length(request.params)?, "closed form: L* = muT F0/(muN phi_M)"))
}

fn layer_width_closed(request: &Request) -> Result<Evaluation> {
    // The closed chute alone (it checks φm < φw < φ*): ChuteFlow would also find φ* by
    // Brent on the general path, only to check φw again.
    let chute = VerticalChute::new(request.params, request.need(Input::P)?, request.need(Input::PhiW)?)?;
    Ok(Evaluation::closed_form(chute.layer_width(), "closed form: shear-layer width"))
}

fn phi_closed(request: &Request) -> Result<Evaluation> {
    let phi = closed::compaction(request.params, request.need(Input::P)?, request.need(Input::Z)?)?.phi;
    Ok(Evaluation::closed_form(phi, "closed form (eq. eq:phic)"))
}

fn velocity_fit_closed(request: &Request) -> Result<Evaluation> {
    let chute = VerticalChute::new(request.params, request.need(Input::P)?, request.need(Input::PhiW)?)?;
    Ok(Evaluation::closed_form(chute.velocity_fit(request.need(Input::Z)?)?, "paper's fit (eq. eq:fit)"))
}

// The general path builds the solver and checks the wall once, and computes only the
// quantity asked (ChuteFlow::solve would find φ* twice and give the layer width and the
// jump both).

fn phi_star<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let chute = ChuteSolver::new(closure, request.need(Input::P)?)?;
    Ok(Evaluation::solved(chute.plug().phi, chute.plug_error(), "numeric: Brent on P = F(phi*)"))
}

fn plug_half_width<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let chute = ChuteSolver::new(closure, request.need(Input::P)?)?;
    Ok(Evaluation::estimated(
        plug_half_width_estimate(&chute),
        "numeric: Brent on P = F(phi*), z* = mu P/phi*",
    ))
}

/// The solver at the request's P, and φw checked against it.
fn at_wall<'c, C: Closure>(closure: &'c C, request: &Request) -> Result<(ChuteSolver<'c, C>, f64)> {
    let (solver, phi_w) = (ChuteSolver::new(closure, request.need(Input::P)?)?, request.need(Input::PhiW)?);
    solver.check_wall(phi_w)?;
    Ok((solver, phi_w))
}

fn layer_width<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let (solver, phi_w) = at_wall(closure, request)?;
    Ok(Evaluation::estimated(solver.layer_width(phi_w)?.into(), "numeric: tanh-sinh on eq. denschute"))
}

fn velocity_jump<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let (solver, phi_w) = at_wall(closure, request)?;
    Ok(Evaluation::estimated(solver.velocity_jump(phi_w)?.into(), "numeric: tanh-sinh on eq. velochute"))
}

/// The chute's profile from the mid-plane to the wall; V is (V − Vw)/(Vplug − Vw).
fn profile<C: Closure>(closure: &C, request: &Request, grid: ProfileGrid) -> Result<Profile> {
    ChuteSolver::new(closure, request.need(Input::P)?)?.profile(request.need(Input::PhiW)?, grid.points)
}
