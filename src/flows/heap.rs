//! The heap: a layer flowing down a free surface at angle θ (section 2.1), as one problem.

use super::estimate::Estimate;
use super::quantity::{Evaluation, Quantity};
use super::spec::{
    no_closed_form, no_general_path, FlowSpec, GeneralPath, ProfileCompute, ProfileGrid, ProfileSpec,
    Request, Rheology,
};
use crate::analytic::heap::{self as closed_heap, Heap as ClosedHeap};
use crate::error::{check, Range, Result};
use crate::model::inputs::Input;
use crate::model::{AnyClosure, Closure, ClosureSpec, PaperClosure, Params};
use crate::numeric::free_surface::FreeSurface;
use crate::numeric::grid::uniform_grid;
use crate::numeric::profile::Profile;

/// A heap at angle θ for a closure.
///
/// ```
/// use granshear::{Params, flows::heap::HeapFlow, model::ClosureSpec};
/// let heap = HeapFlow::new(&Params::default(), ClosureSpec::Paper, 0.45)?;
/// let (exact, general) = (heap.closed_form().unwrap(), heap.solve()?);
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
    /// use granshear::{Params, flows::heap::HeapFlow, model::PaperClosure};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let heap = HeapFlow::with_closure(&closure, 0.45)?;
    /// assert!(heap.closed_form().is_none() && heap.solve()?.flux.value > 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn with_closure(closure: C, theta: f64) -> Result<Self> {
        FreeSurface::new(&closure, theta)?;
        Ok(HeapFlow { closure, theta, closed: None })
    }

    /// The closed forms (eqs. vheap, qheap in exact series form), for the paper's closure.
    pub fn closed_form(&self) -> Option<HeapSolution> {
        self.closed.map(|heap| HeapSolution {
            surface_velocity: Estimate::exact(heap.surface_velocity()),
            flux: Estimate::exact(heap.flux()),
        })
    }

    /// The general solve: tanh-sinh on eqs. vheap and qheap for the closure.
    pub fn solve(&self) -> Result<HeapSolution> {
        let surface = self.free_surface()?;
        Ok(HeapSolution { surface_velocity: surface.surface_velocity().into(), flux: surface.flux().into() })
    }

    /// The general solver underneath, for profiles and values at a depth.
    pub fn free_surface(&self) -> Result<FreeSurface<'_, C>> {
        FreeSurface::new(&self.closure, self.theta)
    }

    /// The closed form underneath, for the paper's closure.
    pub fn closed(&self) -> Option<&ClosedHeap> {
        self.closed.as_ref()
    }
}

/// The heap's registration: θmin, θmax and the heap quantities, and its profile.
pub static FLOW: FlowSpec = FlowSpec {
    name: "heap",
    rheology: Rheology::Paper,
    quantities: &[
        Quantity::ThetaMin,
        Quantity::ThetaMax,
        Quantity::HeapThickness,
        Quantity::HeapPhi,
        Quantity::HeapVelocityFit,
        Quantity::HeapVelocityCoefficient,
        Quantity::HeapFluxCoefficient,
        Quantity::HeapSurfaceVelocity,
        Quantity::HeapFlux,
        Quantity::HeapVelocity,
    ],
    closed_form,
    general: Some(GeneralPath { paper: general::<PaperClosure>, any: general::<AnyClosure> }),
    profile: Some(ProfileSpec {
        inputs: &[Input::Theta],
        method: "numeric: DOP853 on eq. dens, cumulative quadrature on eq. velo",
        depth: true,
        compute: ProfileCompute::General { paper: profile::<PaperClosure>, any: profile::<AnyClosure> },
    }),
};

fn closed_form(quantity: Quantity, request: &Request) -> Result<Evaluation> {
    let params = request.params;
    let heap = || ClosedHeap::new(params, request.need(Input::Theta)?);
    let closed = Evaluation::closed_form;
    Ok(match quantity {
        Quantity::ThetaMin => closed(closed_heap::theta_min(params)?, "closed form: tan(theta_min) = mu"),
        Quantity::ThetaMax => {
            closed(closed_heap::theta_max(params)?, "closed form: tan(theta_max) = mu + muT/muN")
        }
        Quantity::HeapThickness => closed(heap()?.thickness(), "closed form (eq. ltetha)"),
        Quantity::HeapPhi => {
            closed(heap()?.compaction(request.need(Input::Z)?)?.phi, "closed form (eq. plog)")
        }
        Quantity::HeapVelocityFit => {
            closed(heap()?.velocity_fit(request.need(Input::Z)?)?, "paper's fit (eq. vsimpl)")
        }
        Quantity::HeapVelocityCoefficient => {
            closed(closed_heap::velocity_coefficient(params)?, "exact series: Gamma(3/2) Li_{3/2}(x)/Delta")
        }
        Quantity::HeapFluxCoefficient => {
            closed(closed_heap::flux_coefficient(params)?, "exact series: Gamma(5/2) Li_{5/2}(x)/Delta")
        }
        // Each quantity computes only itself: the closed heap validates θ as the general
        // solver would (θmin < θ < θmax), without building that solver.
        Quantity::HeapSurfaceVelocity => {
            closed(heap()?.surface_velocity(), "closed form (eq. vheap), exact series")
        }
        Quantity::HeapFlux => {
            let flux = heap()?.flux();
            closed_heap::finite_or_overflow(flux, "heap-flux", "f0 (Q grows like F0^{5/2}/muT0^{1/2})")?;
            closed(flux, "closed form (eq. qheap), exact series")
        }
        _ => return Err(no_closed_form(quantity)),
    })
}

fn general<C: Closure>(quantity: Quantity, closure: &C, request: &Request) -> Result<Evaluation> {
    let theta = || request.need(Input::Theta);
    let surface = || FreeSurface::new(closure, theta()?);
    Ok(match quantity {
        // atan of the closure's bounds on tanθ (no root): the rounding of the bound carried
        // through atan (d atanx = dx/(1 + x²)) and of atan itself.
        Quantity::ThetaMin | Quantity::ThetaMax => {
            let (low, high) = closure.free_surface_tan_range();
            let (tan, method) = if quantity == Quantity::ThetaMin {
                (low, "closed form in the closure: theta_min = atan(sup mu)")
            } else {
                (high, "closed form in the closure: theta_max = atan(inf(mu + muT/muN))")
            };
            let theta = tan.atan();
            // x/(1 + x²) as 1/(1/x + x): finite for x = 0 and x = ∞ (μ + μT/μN overflowing).
            let rounding = 2.0 * f64::EPSILON * (theta + 1.0 / (tan.recip() + tan));
            Evaluation::solved(theta, rounding, method)
        }
        Quantity::HeapPhi => {
            let found = surface()?.compactions(&[request.need(Input::Z)?])?;
            // The ODE's error in u, plus the rounding of φ = φM − u itself (an ulp of φM).
            let estimate = found.gap_errors[0] + 2.0 * f64::EPSILON * closure.phi_max();
            Evaluation::solved(found.points[0].phi, estimate, "numeric: DOP853 on eq. dens")
        }
        Quantity::HeapVelocity => Evaluation::estimated(
            surface()?.velocity_at_depth(request.need(Input::Z)?)?.into(),
            "numeric: DOP853 on eq. dens, tanh-sinh on eq. velo",
        ),
        // One solver, one integral: HeapFlow::solve would validate twice and give both.
        Quantity::HeapSurfaceVelocity => {
            Evaluation::estimated(surface()?.surface_velocity().into(), "numeric: tanh-sinh on eq. vheap")
        }
        Quantity::HeapFlux => {
            Evaluation::estimated(surface()?.flux().into(), "numeric: tanh-sinh on eq. qheap")
        }
        _ => return Err(no_general_path(quantity)),
    })
}

/// The heap's profile down to `depth`·L(θ).
fn profile<C: Closure>(closure: &C, request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let surface = FreeSurface::new(closure, request.need(Input::Theta)?)?;
    // The grid's extent depth·L(θ) must be a finite double (beyond, z = NaN).
    let reachable = Range::open(0.0, f64::MAX / surface.depth_scale());
    check("depth", grid.depth, reachable, "(in units of L(theta): depth L(theta) must stay below 1.8e308)")?;
    surface.profile(&uniform_grid(0.0, grid.depth * surface.depth_scale(), grid.points))
}
