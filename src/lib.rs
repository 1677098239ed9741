//! # granshear
//!
//! Verify, solve and plot the continuum model of dense granular shear flows of Josserand,
//! Lagrée & Lhuillier, *Stationary shear flows of dense granular materials: a tentative
//! continuum modelling*.
//!
//! A heap's compaction and velocity profile, in five lines:
//!
//! ```
//! use granshear::prelude::*;
//! let heap = HeapFlow::new(&Params::default(), ClosureSpec::Paper, 25f64.to_radians())?;
//! let profile = heap.solver()?.profile(&[0.0, 1.0, 2.0, 4.0, 8.0])?;
//! println!("{}", profile.to_csv()); // z, φ, u = φM − φ, V, τxz, τzz
//! # assert!(profile.velocity[0] > profile.velocity[4]);
//! # Ok::<(), granshear::Error>(())
//! ```
//!
//! The model keeps two fields, the compaction φ(z) and the velocity V(z), between the
//! loosest contact network φm and random close packing φM. The granular stress is a
//! rate-independent contact part ρgD F(φ) (compressive), a Coulomb friction μ(φ), and
//! Bagnold-like impact stresses ρD² μT(φ) V′² (shear) and ρD² μN(φ) V′² (normal, Reynolds
//! dilatancy), eqs. (tzz) and (txz). With the momentum balance of each geometry this gives
//! first-order equations for φ and V that hold for any closure (F, μ, μT, μN), and closed
//! forms for the paper's closure (eq. eq:FmuT) with constant μ and μN/μT.
//!
//! Everything is dimensionless: lengths in grain diameters D, velocities in √(gD), stresses
//! in ρgD, fluxes in D√(gD); angles in radians (the CLI speaks degrees).
//!
//! ## Where each flow lives
//!
//! | flow | problem type | closed forms | general closure | inputs |
//! |---|---|---|---|---|
//! | heap (free surface, V → 0 deep down) | [`flows::heap`] | [`analytic::heap`] | [`numeric::flows::free_surface`] | θ |
//! | rough inclined plate | [`flows::plate`] | [`analytic::plate`] | [`numeric::flows::free_surface`] | θ, h, Vs |
//! | plane shear without gravity | [`flows::plane`] | [`analytic::plane`] | (algebraic, in [`flows::plane`]) | φ0, S |
//! | plane shear with gravity | [`flows::gravity`] | [`analytic::gravity`] | [`numeric::flows::gravity`] | h, φ0(0), S |
//! | vertical chute | [`flows::chute`] | [`analytic::chute`] | [`numeric::flows::chute`] | P, φw |
//!
//! Each flow registers itself in its problem type's file (a
//! [`flows::FlowSpec`]: its quantities, how each is computed, its profile), and
//! [`flows::ALL`] lists them; [`eval`], [`profile`], [`fit`], the CLI and the Python package
//! dispatch through that registry. The μ(I) flows ([`flows::mu_i`]) and the glass-bead fits
//! ([`flows::glass_beads`]) register the same way.
//!
//! ## Layers (every import points down)
//!
//! [`special`] → numeric building blocks ([`numeric::quad`], [`numeric::roots`],
//! [`numeric::ode`], [`numeric::cumulative`], [`numeric::grid`]) → [`model`] (parameters,
//! closures, [`model::ClosureSpec`], state shared by flows) → closed forms ([`analytic`])
//! and general-closure solvers ([`numeric::flows`]) → problem types ([`flows`]) →
//! [`asymptotics`] → [`eval`] and [`report`] → the binary.
//!
//! - [`prelude`]: the names most programs need.
//! - [`asymptotics`]: the limits the paper states or implies, leading law and first correction.
//! - [`model`]: [`Params`], the [`model::Closure`] trait, the paper's closure and the
//!   closure as data.
//! - [`numeric`]: quadrature, roots, ODE integration, running integrals, grids.
//! - [`report`]: flow profiles for `granshear profile` and the verification report of
//!   `granshear verify`.
//! - [`special`]: polylogarithm, ζ and double-double arithmetic behind the exact forms.
//! - [`eval`]: every quantity by name, as the CLI's `granshear eval` computes it.
//! - [`error`]: the one error type, [`Error`].
//!
//! ```
//! use granshear::{Params, analytic::heap::Heap};
//! let heap = Heap::new(&Params::default(), 25f64.to_radians())?;
//! println!("L = {:.3} D, Q = {:.3} D√(gD)", heap.thickness(), heap.flux());
//! # Ok::<(), granshear::Error>(())
//! ```

pub mod analytic;
pub mod api;
pub mod asymptotics;
pub mod error;
pub mod eval;
pub mod fit;
pub mod flows;
pub mod format;
pub mod model;
pub mod numeric;
pub mod profile;
pub mod report;
#[cfg(feature = "serve")]
pub mod serve;
pub mod special;

pub use error::Error;
pub use model::Params;

/// The names most programs need: the problem types, the parameters, the closures and the
/// error type.
///
/// ```
/// use granshear::prelude::*;
/// let closure = LinearFrictionClosure::new(Params::default(), 0.45, 0.36)?;
/// let flux = HeapFlow::with_closure(&closure, 0.45)?.solve()?.flux;
/// assert!(flux.value > 0.0 && flux.error_estimate.is_some());
/// # Ok::<(), Error>(())
/// ```
pub mod prelude {
    pub use crate::error::{Error, Result};
    pub use crate::flows::chute::{ChuteFlow, ChuteSolution};
    pub use crate::flows::gravity::{GravityFlow, GravitySolution};
    pub use crate::flows::heap::{HeapFlow, HeapSolution};
    pub use crate::flows::plane::{PlaneFlow, PlaneSolution};
    pub use crate::flows::plate::{PlateFlow, PlateSolution};
    pub use crate::flows::{Estimate, FlowProblem};
    pub use crate::model::{
        AnyClosure, Closure, ClosureSpec, Compaction, LinearFrictionClosure, PaperClosure, Params, ShearState,
    };
}

/// The README's Rust examples, compiled and run by `cargo test --doc` as written
/// (`scripts/check-docs.py` runs its other blocks and checks this include).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
