//! One problem type per flow — [`heap`], [`plate`], [`plane`], [`gravity`], [`chute`] —
//! above the closed forms of [`crate::analytic`] and the general-closure solvers of
//! [`crate::numeric::flows`], which stay the two implementations underneath.
//!
//! Each problem is built once from validated parameters and inputs and a closure
//! (`new` from [`Params`](crate::Params) and a [`ClosureSpec`](crate::model::ClosureSpec),
//! or `with_closure` from any [`Closure`](crate::model::Closure)); then
//!
//! - `closed_form()` gives the paper's closed form, as `Some` when the closure is the
//!   paper's (`None` otherwise: there is no closed form to give);
//! - `solve()` gives the general-closure solution, for any closure;
//! - `solver()` (heap, plate, gravity, chute) is the general solver underneath, for profiles
//!   and values at a depth;
//!
//! the first two through the one trait [`FlowProblem`], both returning the same solution
//! type, whose [`Estimate`]s carry an error estimate where the method gives one (closed
//! forms in floating point give none). Tested by the
//! doctests here (closed form against general solve for the paper's closure) and through
//! `granshear::eval`, which computes every flow quantity with them.
//!
//! ## The registry
//!
//! Each flow also registers itself: its file ends in one `flow!` block declaring its
//! [`FlowSpec`] (name, model, profile) and each of its quantities once, with the functions
//! computing it (closed form, general path), and [`ALL`] below lists every flow.
//! `eval`, `profile`, `fit`, the CLI and the Python package read these, so adding a quantity
//! is one entry in its flow's `flow!` block, and adding a flow is its file, its line here and
//! its tests (docs/developing.md, "Adding a flow"). The μ(I) rheology ([`mu_i`]), the
//! nonlocal fluidity ([`ngf`]) and the glass-bead fits ([`glass_beads`]) register the same
//! way, with closed forms only.

pub mod chute;
mod estimate;
pub mod glass_beads;
pub mod gravity;
pub mod heap;
pub mod mu_i;
pub mod ngf;
pub mod plane;
pub mod plate;
mod problem;
pub(crate) mod quantity;
pub(crate) mod request;
mod spec;

pub use estimate::Estimate;
pub use problem::FlowProblem;
use quantity::Quantity;
pub use request::Request;
pub(crate) use spec::{flow, no_general_path};
pub use spec::{FlowSpec, ProfileCompute, ProfileGrid, ProfileSpec};

/// Every flow, in the order `granshear profile` lists them.
///
/// ```
/// let names: Vec<&str> = granshear::flows::ALL.iter().map(|f| f.name).collect();
/// assert_eq!(&names[..3], ["heap", "plate", "plane"]);
/// ```
pub static ALL: &[&FlowSpec] = &[
    &heap::FLOW,
    &plate::FLOW,
    &plane::FLOW,
    &gravity::FLOW,
    &chute::FLOW,
    &mu_i::PLATE,
    &mu_i::PLANE,
    &mu_i::CHUTE,
    &mu_i::HEAP,
    &ngf::PLATE,
    &ngf::GRAVITY,
    &ngf::CHUTE,
    &glass_beads::FLOW,
];

/// The number of quantities the flows of `flows` declare.
const fn count(flows: &[&FlowSpec]) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < flows.len() {
        n += flows[i].quantities.len();
        i += 1;
    }
    n
}

/// The quantities of `flows`, flow by flow, in one array (built at compile time).
const fn gather<const N: usize>(flows: &[&FlowSpec]) -> [Quantity; N] {
    let mut all = [Quantity::ThetaMin; N];
    let (mut k, mut i) = (0, 0);
    while i < flows.len() {
        let mut j = 0;
        while j < flows[i].quantities.len() {
            all[k] = flows[i].quantities[j];
            k += 1;
            j += 1;
        }
        i += 1;
    }
    all
}

impl Quantity {
    /// Every quantity, flow by flow in the order of [`ALL`], as docs/quantities.md lists them.
    ///
    /// ```
    /// use granshear::eval::Quantity;
    /// assert_eq!(&Quantity::ALL[..2], [Quantity::ThetaMin, Quantity::ThetaMax]);
    /// ```
    pub const ALL: &'static [Quantity] = &gather::<{ count(ALL) }>(ALL);

    /// The flow that declares it.
    ///
    /// ```
    /// assert_eq!(granshear::eval::Quantity::HeapFlux.flow().name, "heap");
    /// ```
    pub fn flow(self) -> &'static FlowSpec {
        // A quantity's constant names its flow. Only a constant of a flow left out of ALL
        // could miss here, and such a flow's quantities are in no list (Quantity::ALL is
        // gathered from ALL): forgetting the line in ALL is the one way to reach the panic.
        let flow = ALL.iter().find(|f| f.name == self.0.flow);
        flow.unwrap_or_else(|| {
            panic!("{} is declared by flow {}, which flows::ALL lacks", self.0.name, self.0.flow)
        })
    }
}
