//! The model's parameters and constitutive closures.
//!
//! - [`Params`]: the six numbers of the paper's closure (φm, φM, F0, μT0, μ, μN/μT),
//!   validated once.
//! - [`Compaction`]: a volume fraction carried together with its distance to random close
//!   packing, u = φM − φ, so that formulas singular at φM keep their digits.
//! - [`Closure`]: the four functions of φ of eqs. (tzz) and (txz) — F, μ, μT, μN — that the
//!   general numeric solvers accept; [`PaperClosure`] is the paper's choice (eq. eq:FmuT).

mod closure;
mod compaction;
pub mod mu_i;
mod params;

pub use closure::{Closure, LinearFrictionClosure, PaperClosure};
pub use compaction::Compaction;
pub use params::Params;
