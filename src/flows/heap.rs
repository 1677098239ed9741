//! The heap: a layer flowing down a free surface at angle θ (section 2.1), as one problem.

use super::estimate::Estimate;
use super::problem::FlowProblem;
use super::quantity::Evaluation;
use super::request::{Request, Rheology};
use super::spec::{flow, general_profile, ProfileGrid, ProfileSpec};
use crate::analytic::heap::{self as closed_heap, Heap as ClosedHeap};
use crate::error::{check, Range, Result};
use crate::model::inputs::Input;
use crate::model::{AnyClosure, Closure, ClosureSpec, Params};
use crate::numeric::flows::free_surface::FreeSurface;
use crate::numeric::flows::profile::Profile;
use crate::numeric::grid::uniform_grid;

/// A heap at angle θ for a closure.
///
/// ```
/// use granshear::{Params, flows::{heap::HeapFlow, FlowProblem}, model::ClosureSpec};
/// let heap = HeapFlow::new(&Params::default(), ClosureSpec::Paper, 0.45)?;
/// let (exact, general) = (heap.closed_form().unwrap()?, heap.solve()?);
/// assert!((general.flux.value / exact.flux.value - 1.0).abs() < 1e-12);
/// assert!(general.flux.error_estimate.is_some() && exact.flux.error_estimate.is_none());
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct HeapFlow<C: Closure = AnyClosure> {
    closure: C,
    theta: f64,
    closed: Option<ClosedHeap>,
}

/// What a heap gives: V_heap(0) (eq. vheap) and Q_heap (eq. qheap).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct HeapSolution {
    /// V_heap(0), the free-surface velocity.
    pub surface_velocity: Estimate,
    /// Q_heap, the grain volume flux.
    pub flux: Estimate,
}

impl HeapFlow<AnyClosure> {
    /// θ must lie in the closure's stationary range (θmin, θmax).
    ///
    /// ```
    /// use granshear::{Params, flows::heap::HeapFlow, model::ClosureSpec};
    /// assert!(HeapFlow::new(&Params::default(), ClosureSpec::Paper, 0.9).is_err());
    /// ```
    pub fn new(params: &Params, spec: ClosureSpec, theta: f64) -> Result<Self> {
        let closed = if spec.is_paper() { Some(ClosedHeap::new(params, theta)?) } else { None };
        let closure = spec.build(params)?;
        FreeSurface::new(&closure, theta)?;
        Ok(HeapFlow { closure, theta, closed })
    }
}

impl<C: Closure> HeapFlow<C> {
    /// Any closure (no closed form).
    ///
    /// ```
    /// use granshear::{Params, flows::{heap::HeapFlow, FlowProblem}, model::PaperClosure};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let heap = HeapFlow::with_closure(&closure, 0.45)?;
    /// assert!(heap.closed_form().is_none() && heap.solve()?.flux.value > 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn with_closure(closure: C, theta: f64) -> Result<Self> {
        FreeSurface::new(&closure, theta)?;
        Ok(HeapFlow { closure, theta, closed: None })
    }

    /// The general solver underneath, for profiles and values at a depth.
    pub fn solver(&self) -> Result<FreeSurface<'_, C>> {
        FreeSurface::new(&self.closure, self.theta)
    }

    /// The closed form underneath, for the paper's closure.
    pub fn closed(&self) -> Option<&ClosedHeap> {
        self.closed.as_ref()
    }
}

impl<C: Closure> FlowProblem for HeapFlow<C> {
    type Solution = HeapSolution;

    /// The closed forms (eqs. vheap, qheap in exact series form), for the paper's closure.
    fn closed_form(&self) -> Option<Result<HeapSolution>> {
        self.closed.map(|heap| {
            Ok(HeapSolution {
                surface_velocity: Estimate::exact(heap.surface_velocity()),
                flux: Estimate::exact(heap.flux()),
            })
        })
    }

    /// The general solve: tanh-sinh on eqs. vheap and qheap for the closure.
    fn solve(&self) -> Result<HeapSolution> {
        let surface = self.solver()?;
        Ok(HeapSolution { surface_velocity: surface.surface_velocity().into(), flux: surface.flux().into() })
    }
}

flow! {
    /// The heap's registration: θmin, θmax and the heap quantities, and its profile.
    pub static FLOW = "heap", Rheology::Paper, profile: Some(ProfileSpec {
        inputs: &[Input::Theta],
        method: "numeric: DOP853 on eq. dens, cumulative quadrature on eq. velo",
        depth: true,
        compute: general_profile!(profile),
    });
    ThetaMin = "theta-min", [], Angle, "θmin = atan μ, the lowest flowing angle",
        closed: theta_min_closed, general: theta_min;
    ThetaMax = "theta-max", [], Angle, "θmax = atan(μ + μT/μN), the highest stationary angle",
        closed: theta_max_closed, general: theta_max;
    HeapThickness = "heap-thickness", [Theta], Length, "L(θ), thickness of the flowing layer (eq. ltetha)",
        closed: thickness_closed;
    HeapPhi = "heap-phi", [Theta, Z], One, "φ_heap(z), compaction at depth z (eq. plog)",
        closed: phi_closed, general: phi;
    HeapVelocityFit = "heap-velocity-fit", [Theta, Z], One, "V/V(0) by the paper's fit (eq. vsimpl)",
        closed: velocity_fit_closed;
    HeapVelocityCoefficient = "heap-velocity-coefficient", [], One,
        "∫(F/μT)^½ F′ dφ/φ with F0 = μT0 = 1 (eq. vheap), exact series",
        closed: velocity_coefficient_closed;
    HeapFluxCoefficient = "heap-flux-coefficient", [], One,
        "∫(F³/μT)^½ F′ dφ/φ with F0 = μT0 = 1 (eq. qheap), exact series",
        closed: flux_coefficient_closed;
    HeapSurfaceVelocity = "heap-surface-velocity", [Theta], Velocity, "V_heap(0), free-surface velocity (eq. vheap)",
        closed: surface_velocity_closed, general: surface_velocity;
    HeapFlux = "heap-flux", [Theta], Flux, "Q_heap, grain volume flux (eq. qheap)",
        closed: flux_closed, general: flux;
    HeapVelocity = "heap-velocity", [Theta, Z], Velocity, "V_heap(z), exact velocity at depth z (eq. vprof)",
        general: velocity;
}

// The closed forms. Each quantity computes only itself: the closed heap validates θ as the
// general solver would (θmin < θ < θmax), without building that solver.

/// The closed heap at the request's θ.
fn heap_at(request: &Request) -> Result<ClosedHeap> {
    ClosedHeap::new(request.params, request.need(Input::Theta)?)
}

fn theta_min_closed(request: &Request) -> Result<Evaluation> {
    let theta = closed_heap::theta_min(request.params)?;
    Ok(Evaluation::closed_form(theta, "closed form: tan(theta_min) = mu"))
}

fn theta_max_closed(request: &Request) -> Result<Evaluation> {
    let theta = closed_heap::theta_max(request.params)?;
    Ok(Evaluation::closed_form(theta, "closed form: tan(theta_max) = mu + muT/muN"))
}

fn thickness_closed(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(heap_at(request)?.thickness(), "closed form (eq. ltetha)"))
}

fn phi_closed(request: &Request) -> Result<Evaluation> {
    let phi = heap_at(request)?.compaction(request.need(Input::Z)?)?.phi;
    Ok(Evaluation::closed_form(phi, "closed form (eq. plog)"))
}

fn velocity_fit_closed(request: &Request) -> Result<Evaluation> {
    let ratio = heap_at(request)?.velocity_fit(request.need(Input::Z)?)?;
    Ok(Evaluation::closed_form(ratio, "paper's fit (eq. vsimpl)"))
}

fn velocity_coefficient_closed(request: &Request) -> Result<Evaluation> {
    let coefficient = closed_heap::velocity_coefficient(request.params)?;
    Ok(Evaluation::closed_form(coefficient, "exact series: Gamma(3/2) Li_{3/2}(x)/Delta"))
}

fn flux_coefficient_closed(request: &Request) -> Result<Evaluation> {
    let coefficient = closed_heap::flux_coefficient(request.params)?;
    Ok(Evaluation::closed_form(coefficient, "exact series: Gamma(5/2) Li_{5/2}(x)/Delta"))
}

fn surface_velocity_closed(request: &Request) -> Result<Evaluation> {
    let velocity = heap_at(request)?.surface_velocity();
    Ok(Evaluation::closed_form(velocity, "closed form (eq. vheap), exact series"))
}

fn flux_closed(request: &Request) -> Result<Evaluation> {
    let flux = heap_at(request)?.flux();
    closed_heap::finite_or_overflow(flux, "heap-flux", "f0 (Q grows like F0^{5/2}/muT0^{1/2})")?;
    Ok(Evaluation::closed_form(flux, "closed form (eq. qheap), exact series"))
}

// The general path, for any closure.

/// θmin or θmax: atan of the closure's bound on tanθ (no root), with the rounding of the
/// bound carried through atan (d atan x = dx/(1 + x²)) and of atan itself.
fn stationary_bound<C: Closure>(closure: &C, upper: bool) -> Result<Evaluation> {
    let (low, high) = closure.free_surface_tan_range();
    let (tan, method) = if upper {
        (high, "closed form in the closure: theta_max = atan(inf(mu + muT/muN))")
    } else {
        (low, "closed form in the closure: theta_min = atan(sup mu)")
    };
    closed_heap::no_stationary_range(low.atan(), high.atan())?;
    let theta = tan.atan();
    // x/(1 + x²) as 1/(1/x + x): finite for x = 0 and x = ∞ (μ + μT/μN overflowing).
    let rounding = 2.0 * f64::EPSILON * (theta + 1.0 / (tan.recip() + tan));
    Ok(Evaluation::solved(theta, rounding, method))
}

fn theta_min<C: Closure>(closure: &C, _: &Request) -> Result<Evaluation> {
    stationary_bound(closure, false)
}

fn theta_max<C: Closure>(closure: &C, _: &Request) -> Result<Evaluation> {
    stationary_bound(closure, true)
}

/// The general solver at the request's θ.
fn surface<'c, C: Closure>(closure: &'c C, request: &Request) -> Result<FreeSurface<'c, C>> {
    FreeSurface::new(closure, request.need(Input::Theta)?)
}

fn phi<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let found = surface(closure, request)?.compactions(&[request.need(Input::Z)?])?;
    // The ODE's error in u, plus the rounding of φ = φM − u itself (an ulp of φM).
    let estimate = found.gap_errors[0] + 2.0 * f64::EPSILON * closure.phi_max();
    Ok(Evaluation::solved(found.points[0].phi, estimate, "numeric: DOP853 on eq. dens"))
}

fn velocity<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let velocity = surface(closure, request)?.velocity_at_depth(request.need(Input::Z)?)?;
    Ok(Evaluation::estimated(velocity.into(), "numeric: DOP853 on eq. dens, tanh-sinh on eq. velo"))
}

// One solver, one integral: HeapFlow::solve would give both V(0) and Q.

fn surface_velocity<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    let velocity = surface(closure, request)?.surface_velocity();
    Ok(Evaluation::estimated(velocity.into(), "numeric: tanh-sinh on eq. vheap"))
}

fn flux<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::estimated(surface(closure, request)?.flux().into(), "numeric: tanh-sinh on eq. qheap"))
}

/// The heap's profile down to `depth`·L(θ).
fn profile<C: Closure>(closure: &C, request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let surface = FreeSurface::new(closure, request.need(Input::Theta)?)?;
    // The grid's extent depth·L(θ) must be a finite double (beyond, z = NaN).
    let reachable = Range::open(0.0, f64::MAX / surface.depth_scale());
    check("depth", grid.depth, reachable, "(in units of L(theta): depth L(theta) must stay below 1.8e308)")?;
    surface.profile(&uniform_grid(0.0, grid.depth * surface.depth_scale(), grid.points))
}
