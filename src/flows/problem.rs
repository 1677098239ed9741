//! The one shape of a flow's problem type: [`FlowProblem`].
//!
//! Each of the paper's flows ([`HeapFlow`](super::heap::HeapFlow),
//! [`PlateFlow`](super::plate::PlateFlow), [`PlaneFlow`](super::plane::PlaneFlow),
//! [`GravityFlow`](super::gravity::GravityFlow), [`ChuteFlow`](super::chute::ChuteFlow)) is
//! built once from validated inputs and a closure, then gives its answer two ways, as the same
//! solution type: the paper's closed form and the general solve. Code that compares the two,
//! or that wants whichever is there, is written once against this trait. Tested by the
//! doctests of each flow and here.

use crate::error::Result;

/// A flow's problem: the paper's closed form and the general-closure solve, one solution type.
///
/// ```
/// use granshear::prelude::*;
///
/// /// The closed form where the closure has one, else the general solve.
/// fn best<F: FlowProblem>(flow: &F) -> Result<F::Solution> {
///     flow.closed_form().unwrap_or_else(|| flow.solve())
/// }
/// let paper = HeapFlow::new(&Params::default(), ClosureSpec::Paper, 0.45)?;
/// let linear = HeapFlow::new(&Params::default(), ClosureSpec::LinearFriction { mu_loose: 0.36 }, 0.45)?;
/// assert!(best(&paper)?.flux.error_estimate.is_none()); // closed form: no estimate
/// assert!(best(&linear)?.flux.error_estimate.is_some()); // general solve
/// # Ok::<(), granshear::Error>(())
/// ```
pub trait FlowProblem {
    /// What the flow gives: an [`Estimate`](super::Estimate) per value, with an error
    /// estimate where the method gives one.
    type Solution;

    /// The paper's closed form: `None` when the closure is not the paper's (there is no
    /// closed form to give), `Some(Err)` only where the closed form itself needs a root that
    /// can fail to bracket (the gravity layer's mass balance).
    fn closed_form(&self) -> Option<Result<Self::Solution>>;

    /// The general solve, for any closure (quadrature, roots, ODE, with error estimates).
    fn solve(&self) -> Result<Self::Solution>;
}
