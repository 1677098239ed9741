//! The general-closure flow solvers: each flow's first-order equations for φ and V
//! integrated for any [`Closure`](crate::model::Closure), on top of the numeric building
//! blocks of [`crate::numeric`] and the model of [`crate::model`].
//!
//! - [`free_surface`]: the heap and the rough inclined plate (eqs. vheap, qheap, qplate).
//! - [`gravity`]: plane shear with gravity, with localization.
//! - [`chute`]: the vertical chute (section 3).
//! - [`ngf`]: the nonlocal fluidity's boundary-value problems (incline, steady and dynamic).
//! - [`ngf_confined`]: the nonlocal fluidity between walls (gravity shear, vertical chute).
//! - [`profile`]: the [`profile::Profile`] table every solver returns.
//! - `running` (crate-private): running integrals over the gaps, for the velocity and flux columns.
//!
//! Tested against the closed forms of [`crate::analytic`] for the paper's closure
//! (`tests/numeric_*.rs`, `tests/properties/closed_vs_numeric.rs`) and against independent
//! mpmath references for other closures (`tests/reference_numeric.rs`).

pub mod chute;
pub mod free_surface;
pub mod friction_law;
pub mod gravity;
pub mod ngf;
pub mod ngf_confined;
pub mod profile;
pub(crate) mod running;
