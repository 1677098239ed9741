//! The rough inclined plate (section 2.2): a core layer of height h on a plate at θ
//! sliding at Vs, as one problem. The paper's closed form is the small-h flux (eq. qsimp),
//! an approximation; the general solve integrates the exact flux (eq. qplate).

use super::estimate::Estimate;
use super::problem::FlowProblem;
use super::quantity::Evaluation;
use super::request::{Request, Rheology};
use super::spec::{flow, general_profile, ProfileGrid, ProfileSpec};
use crate::analytic::heap::finite_or_overflow;
use crate::analytic::plate::Plate as ClosedPlate;
use crate::error::{check, Range, Result};
use crate::model::inputs::Input;
use crate::model::{AnyClosure, Closure, ClosureSpec, PaperClosure, Params};
use crate::numeric::flows::free_surface::{sliding_angle, FreeSurface};
use crate::numeric::flows::profile::Profile;
use crate::numeric::grid::uniform_grid;

/// A plate at θ with a core layer of height h sliding at Vs, for a closure.
///
/// ```
/// use granshear::{Params, flows::{plate::PlateFlow, FlowProblem}, model::ClosureSpec};
/// let plate = PlateFlow::new(&Params::default(), ClosureSpec::Paper, 0.45, 0.05, 0.0)?;
/// let (small_h, exact) = (plate.closed_form().unwrap()?.flux, plate.solve()?.flux);
/// assert!((small_h.value / exact.value - 1.0).abs() < 0.05); // eq. qsimp holds for h ≪ L
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct PlateFlow<C: Closure = AnyClosure> {
    closure: C,
    theta: f64,
    h: f64,
    vs: f64,
    closed: Option<ClosedPlate>,
}

/// What a plate gives: its flux.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PlateSolution {
    /// Q_plate: by eq. qsimp from the closed form, by eq. qplate from the general solve.
    pub flux: Estimate,
}

impl PlateFlow<AnyClosure> {
    /// θ in the closure's stationary range, h > 0, Vs ≥ 0.
    ///
    /// ```
    /// use granshear::{Params, flows::plate::PlateFlow, model::ClosureSpec};
    /// assert!(PlateFlow::new(&Params::default(), ClosureSpec::Paper, 0.45, -1.0, 0.0).is_err());
    /// ```
    pub fn new(params: &Params, spec: ClosureSpec, theta: f64, h: f64, vs: f64) -> Result<Self> {
        let closed = if spec.is_paper() { Some(ClosedPlate::new(params, theta, h, vs)?) } else { None };
        let flow = PlateFlow::with_closure(spec.build(params)?, theta, h, vs)?;
        Ok(PlateFlow { closed, ..flow })
    }
}

impl<C: Closure> PlateFlow<C> {
    /// Any closure (no closed form).
    pub fn with_closure(closure: C, theta: f64, h: f64, vs: f64) -> Result<Self> {
        FreeSurface::new(&closure, theta)?;
        check("h", h, Range::positive_from(0.0), "")?;
        check("vs", vs, Range::at_least(0.0), "")?;
        Ok(PlateFlow { closure, theta, h, vs, closed: None })
    }

    /// The general solver underneath (the free surface at θ), for profiles.
    pub fn solver(&self) -> Result<FreeSurface<'_, C>> {
        FreeSurface::new(&self.closure, self.theta)
    }
}

impl<C: Closure> FlowProblem for PlateFlow<C> {
    type Solution = PlateSolution;

    /// The small-h flux (eq. qsimp), for the paper's closure.
    fn closed_form(&self) -> Option<Result<PlateSolution>> {
        self.closed.map(|plate| Ok(PlateSolution { flux: Estimate::exact(plate.flux_small_h()) }))
    }

    /// The exact flux (eq. qplate): DOP853 for φ(h), tanh-sinh for the integral.
    fn solve(&self) -> Result<PlateSolution> {
        Ok(PlateSolution { flux: self.solver()?.plate_flux(self.h, self.vs)?.into() })
    }
}

/// The relative error of the small-h flux (eq. qsimp) against the exact plate flux
/// (eq. qplate) for the paper's closure: (Q_qsimp − Q_plate)/Q_plate.
///
/// ```
/// use granshear::{Params, flows::plate::small_h_error};
/// let p = Params::default();
/// let (thin, thick) = (small_h_error(&p, 0.45, 0.01, 0.0)?, small_h_error(&p, 0.45, 1.0, 0.0)?);
/// assert!(thin.abs() < thick.abs());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn small_h_error(params: &Params, theta: f64, h: f64, vs: f64) -> Result<f64> {
    let small_h = ClosedPlate::new(params, theta, h, vs)?.flux_small_h();
    let closure = PaperClosure::new(*params)?;
    let exact = FreeSurface::new(&closure, theta)?.plate_flux(h, vs)?.value;
    Ok((small_h - exact) / exact)
}

flow! {
    /// The plate's registration: its fluxes, the immature sliding angle, and its profile.
    pub static FLOW = "plate", Rheology::Paper, profile: Some(ProfileSpec {
        inputs: &[Input::Theta, Input::H, Input::Vs],
        method: "numeric: DOP853 on eq. dens, cumulative quadrature on eq. velo",
        depth: false,
        compute: general_profile!(profile),
    });
    PlateFluxSmallH = "plate-flux-small-h", [Theta, H, Vs], Flux, "Q_plate for h/L ≲ 0.2 (eq. qsimp)",
        closed: flux_small_h_closed;
    PlateFlux = "plate-flux", [Theta, H, Vs], Flux, "Q_plate, exact flux of a core layer h (eq. qplate)",
        general: flux;
    PlateSlidingAngle = "plate-sliding-angle", [Theta, Q], Angle, "α with Q_heap(θ + α) = Q (immature sliding)",
        general: sliding;
}

/// θ, h and Vs of a request.
fn plate_inputs(request: &Request) -> Result<(f64, f64, f64)> {
    Ok((request.need(Input::Theta)?, request.need(Input::H)?, request.need(Input::Vs)?))
}

fn flux_small_h_closed(request: &Request) -> Result<Evaluation> {
    // The closed plate alone (it validates θ, h and Vs): building PlateFlow would build the
    // general solver too, only to validate, at 20 times the closed form's cost.
    let (theta, h, vs) = plate_inputs(request)?;
    let flux = ClosedPlate::new(request.params, theta, h, vs)?.flux_small_h();
    finite_or_overflow(flux, "plate-flux-small-h", "h or vs (Q grows like h^{5/2} and Vs h)")?;
    Ok(Evaluation::closed_form(flux, "small-h form (eq. qsimp)"))
}

fn flux<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let (theta, h, vs) = plate_inputs(request)?;
    Ok(Evaluation::estimated(
        PlateFlow::with_closure(closure, theta, h, vs)?.solve()?.flux,
        "numeric: DOP853 for phi(h), tanh-sinh on eq. qplate",
    ))
}

fn sliding<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let theta_max = closure.free_surface_tan_range().1.atan();
    let flux = |t: f64| Ok(FreeSurface::new(closure, t)?.flux().value);
    let theta = request.need(Input::Theta)?;
    let root = sliding_angle(flux, theta, theta_max, request.need(Input::Q)?)?;
    // α = θ′ − θ carries the rounding of θ′ as well as the root's bracket.
    let estimate = root.error_estimate + 4.0 * f64::EPSILON * (theta + root.value);
    Ok(Evaluation::solved(root.value, estimate, "numeric: Brent on Q_heap(theta + alpha) = Q"))
}

/// The core layer's profile, 0 ≤ z ≤ h above the slip velocity.
fn profile<C: Closure>(closure: &C, request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let surface = FreeSurface::new(closure, request.need(Input::Theta)?)?;
    let h = check("h", request.need(Input::H)?, Range::positive_from(0.0), "")?;
    surface.plate_profile(&uniform_grid(0.0, h, grid.points), request.need(Input::Vs)?)
}
