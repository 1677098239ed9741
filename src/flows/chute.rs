//! The vertical chute (section 3): grains between two walls under wall pressure P, with
//! wall compaction φw, as one problem.

use super::estimate::Estimate;
use super::quantity::{Evaluation, Quantity};
use super::spec::{
    no_closed_form, no_general_path, paper, FlowSpec, GeneralPath, ProfileCompute, ProfileGrid, ProfileSpec,
    Request, Rheology,
};
use crate::analytic::chute::{self as closed, VerticalChute};
use crate::error::Result;
use crate::model::inputs::Input;
use crate::model::{AnyClosure, Closure, ClosureSpec, PaperClosure, Params};
use crate::numeric::chute::ChuteSolver;
use crate::numeric::profile::Profile;

/// A chute under pressure P with wall compaction φw, for a closure.
///
/// ```
/// use granshear::{Params, flows::chute::ChuteFlow, model::ClosureSpec};
/// let chute = ChuteFlow::new(&Params::default(), ClosureSpec::Paper, 3.0, 0.55)?;
/// let (exact, general) = (chute.closed_form().unwrap(), chute.solve()?);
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

    /// The closed forms of the paper's closure.
    pub fn closed_form(&self) -> Option<ChuteSolution> {
        self.closed.map(|chute| ChuteSolution {
            plug_compaction: Estimate::exact(chute.plug().phi),
            plug_half_width: Estimate::exact(chute.plug_half_width()),
            layer_width: Estimate::exact(chute.layer_width()),
            velocity_jump: None,
        })
    }

    /// The general solve: Brent on P = F(φ*), tanh-sinh on eqs. denschute and velochute.
    pub fn solve(&self) -> Result<ChuteSolution> {
        let solver = self.general()?;
        Ok(ChuteSolution {
            plug_compaction: Estimate::estimated(solver.plug().phi, solver.plug_error(), 0),
            plug_half_width: plug_half_width_estimate(&solver),
            layer_width: solver.layer_width(self.phi_w)?.into(),
            velocity_jump: Some(solver.velocity_jump(self.phi_w)?.into()),
        })
    }

    /// The general solver underneath, for profiles.
    pub fn general(&self) -> Result<ChuteSolver<'_, C>> {
        ChuteSolver::new(&self.closure, self.pressure)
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

/// The chute's registration: the plug, the shear layer, the velocity jump, and its profile.
pub static FLOW: FlowSpec = FlowSpec {
    name: "chute",
    rheology: Rheology::Paper,
    quantities: &[
        Quantity::ChutePhiStar,
        Quantity::ChutePlugHalfWidth,
        Quantity::ChuteLayerLength,
        Quantity::ChuteLayerWidth,
        Quantity::ChutePhi,
        Quantity::ChuteVelocityFit,
        Quantity::ChuteVelocityJump,
    ],
    closed_form,
    general: Some(GeneralPath { paper: general::<PaperClosure>, any: general::<AnyClosure> }),
    profile: Some(ProfileSpec {
        inputs: &[Input::P, Input::PhiW],
        method: "numeric: DOP853 on eq. denschute, running integral on eq. velochute",
        depth: false,
        compute: ProfileCompute::General { paper: profile::<PaperClosure>, any: profile::<AnyClosure> },
    }),
};

fn closed_form(quantity: Quantity, request: &Request) -> Result<Evaluation> {
    let (params, need) = (request.params, |input| request.need(input));
    let exact = Evaluation::closed_form;
    Ok(match quantity {
        Quantity::ChutePhiStar => {
            exact(closed::plug_compaction(params, need(Input::P)?)?.phi, "closed form: P = F(phi*)")
        }
        Quantity::ChutePlugHalfWidth => {
            exact(closed::plug_half_width(params, need(Input::P)?)?, "closed form: z* = mu F(phi*)/phi*")
        }
        Quantity::ChuteLayerLength => {
            exact(closed::layer_length(params)?, "closed form: L* = muT F0/(muN phi_M)")
        }
        Quantity::ChuteLayerWidth => {
            let flow = ChuteFlow::new(params, ClosureSpec::Paper, need(Input::P)?, need(Input::PhiW)?)?;
            Evaluation::estimated(paper(flow.closed_form())?.layer_width, "closed form: shear-layer width")
        }
        Quantity::ChutePhi => exact(
            closed::compaction(params, need(Input::P)?, need(Input::Z)?)?.phi,
            "closed form (eq. eq:phic)",
        ),
        Quantity::ChuteVelocityFit => exact(
            VerticalChute::new(params, need(Input::P)?, need(Input::PhiW)?)?.velocity_fit(need(Input::Z)?)?,
            "paper's fit (eq. eq:fit)",
        ),
        _ => return Err(no_closed_form(quantity)),
    })
}

fn general<C: Closure>(quantity: Quantity, closure: &C, request: &Request) -> Result<Evaluation> {
    let need = |input| request.need(input);
    let chute = || ChuteSolver::new(closure, need(Input::P)?);
    // The solver and the wall once, and only the quantity asked (ChuteFlow::solve would
    // find φ* twice and compute the layer width and the jump both).
    let at_wall = || -> Result<(ChuteSolver<'_, C>, f64)> {
        let (solver, phi_w) = (chute()?, need(Input::PhiW)?);
        solver.check_wall(phi_w)?;
        Ok((solver, phi_w))
    };
    Ok(match quantity {
        Quantity::ChutePhiStar => {
            let chute = chute()?;
            Evaluation::solved(chute.plug().phi, chute.plug_error(), "numeric: Brent on P = F(phi*)")
        }
        Quantity::ChutePlugHalfWidth => Evaluation::estimated(
            plug_half_width_estimate(&chute()?),
            "numeric: Brent on P = F(phi*), z* = mu P/phi*",
        ),
        Quantity::ChuteLayerWidth => {
            let (solver, phi_w) = at_wall()?;
            Evaluation::estimated(solver.layer_width(phi_w)?.into(), "numeric: tanh-sinh on eq. denschute")
        }
        Quantity::ChuteVelocityJump => {
            let (solver, phi_w) = at_wall()?;
            Evaluation::estimated(solver.velocity_jump(phi_w)?.into(), "numeric: tanh-sinh on eq. velochute")
        }
        _ => return Err(no_general_path(quantity)),
    })
}

/// The chute's profile from the mid-plane to the wall; V is (V − Vw)/(Vplug − Vw).
fn profile<C: Closure>(closure: &C, request: &Request, grid: ProfileGrid) -> Result<Profile> {
    ChuteSolver::new(closure, request.need(Input::P)?)?.profile(request.need(Input::PhiW)?, grid.points)
}
