//! The model's parameters and constitutive closures.
//!
//! - [`Params`]: the six numbers of the paper's closure (φm, φM, F0, μT0, μ, μN/μT),
//!   validated once.
//! - [`Compaction`]: a volume fraction carried together with its distance to random close
//!   packing, u = φM − φ, so that formulas singular at φM keep their digits.
//! - [`Closure`]: the four functions of φ of eqs. (tzz) and (txz) — F, μ, μT, μN — that the
//!   general numeric solvers accept; [`PaperClosure`] is the paper's choice (eq. eq:FmuT).
//! - [`ngf`]: the nonlocal granular fluidity's parameters, ξ(μ) and g_loc.
//! - [`inputs`]: the table of flow inputs and parameters (name, symbol, unit, range) that
//!   the CLI, scenes and eval are built from.
//! - [`ClosureSpec`]: the closure as serialisable data (kind and own parameters), which
//!   builds an [`AnyClosure`].
//! - [`ShearState`]: state shared by the closed form and the general solver of plane shear
//!   with gravity.
//!
//! The model sits above the numeric building blocks and below every flow solver.

mod closure;
mod closure_spec;
mod compaction;
pub mod inputs;
pub mod mu_i;
pub mod ngf;
mod params;
mod shear_state;

pub use closure::{Closure, LinearFrictionClosure, PaperClosure};
pub use closure_spec::{AnyClosure, ClosureSpec};
pub use compaction::Compaction;
pub use params::Params;
pub(crate) use shear_state::loose_top_warning;
pub use shear_state::ShearState;
