//! The heap: a layer flowing down a free surface at angle θ (section 2.1), as one problem.

use super::Estimate;
use crate::analytic::heap::Heap as ClosedHeap;
use crate::error::Result;
use crate::model::{AnyClosure, Closure, ClosureSpec, Params};
use crate::numeric::free_surface::FreeSurface;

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
