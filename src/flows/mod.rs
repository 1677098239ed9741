//! One problem type per flow — [`heap`], [`plate`], [`plane`], [`gravity`], [`chute`] —
//! above the closed forms of [`crate::analytic`] and the general-closure solvers of
//! [`crate::numeric::flows`], which stay the two implementations underneath.
//!
//! Each problem is built once from validated parameters and inputs and a closure
//! (`new` from [`Params`](crate::Params) and a [`ClosureSpec`](crate::model::ClosureSpec),
//! or `with_closure` from any [`Closure`](crate::model::Closure)); then
//!
//! - `closed_form()` gives the paper's closed form, infallibly, as `Some` when the closure
//!   is the paper's (`None` otherwise: there is no closed form to give);
//! - `solve()` gives the general-closure solution, for any closure;
//!
//! and both return the same solution type, whose [`Estimate`]s carry an error estimate
//! where the method gives one (closed forms in floating point give none). Tested by the
//! doctests here (closed form against general solve for the paper's closure) and through
//! `granshear::eval`, which computes every flow quantity with them.
//!
//! ## The registry
//!
//! Each flow also registers itself: its file ends in one `static FLOW:`
//! [`FlowSpec`] that lists its quantities and carries the functions computing
//! them (closed form, general path) and its profile, and [`ALL`] below lists every flow.
//! `eval`, `profile`, `fit`, the CLI and the Python package read these, so adding a flow is
//! its file, its line here, its rows in the quantity table ([`quantity`]) and its tests
//! (docs/developing.md, "Adding a flow"). The μ(I) rheology ([`mu_i`]) and the glass-bead fits
//! ([`glass_beads`]) register the same way, with closed forms only.

pub mod chute;
pub mod estimate;
pub mod glass_beads;
pub mod gravity;
pub mod heap;
pub mod mu_i;
pub mod ngf;
pub mod plane;
pub mod plate;
pub mod quantity;
pub mod spec;

pub use estimate::Estimate;
use quantity::Quantity;
use spec::{FlowSpec, Rheology};
use std::sync::OnceLock;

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

impl Quantity {
    /// The flow that computes it: the one in [`ALL`] that lists it.
    ///
    /// ```
    /// assert_eq!(granshear::eval::Quantity::HeapFlux.flow().name, "heap");
    /// ```
    pub fn flow(self) -> &'static FlowSpec {
        // Found once per quantity; `tests/registry.rs` checks that every quantity has
        // exactly one flow, so the lookup cannot miss.
        static FLOW_OF: OnceLock<Vec<&'static FlowSpec>> = OnceLock::new();
        let table = FLOW_OF.get_or_init(|| {
            Quantity::ALL
                .iter()
                .map(|q| {
                    let found = ALL.iter().find(|f| f.quantities.contains(q));
                    *found.unwrap_or_else(|| panic!("{} is listed by no flow in flows::ALL", q.name()))
                })
                .collect()
        });
        table[self as usize]
    }

    /// The model it belongs to, its flow's.
    ///
    /// ```
    /// use granshear::eval::{Quantity, Rheology};
    /// assert_eq!(Quantity::MuIPlateFlux.rheology(), Rheology::MuI);
    /// assert_eq!(Quantity::PlaneEffectiveFriction.rheology(), Rheology::Paper);
    /// assert_eq!(Quantity::DataHStop.rheology(), Rheology::Data);
    /// ```
    pub fn rheology(self) -> Rheology {
        self.flow().rheology
    }
}
