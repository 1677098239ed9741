//! # granshear
//!
//! Verify, solve and plot the continuum model of dense granular shear flows of Josserand,
//! Lagrée & Lhuillier, *Stationary shear flows of dense granular materials: a tentative
//! continuum modelling*.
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
//! | flow | closed forms | inputs |
//! |---|---|---|
//! | heap (free surface, V → 0 deep down) | [`analytic::heap`] | θ |
//! | rough inclined plate | [`analytic::plate`] | θ, h, Vs |
//! | plane shear without gravity | [`analytic::plane`] | φ0, S |
//! | plane shear with gravity | [`analytic::gravity`] | h, φ0(0), S |
//! | vertical chute | [`analytic::chute`] | P, φw |
//!
//! - [`asymptotics`]: the limits the paper states or implies, leading law and first correction.
//! - [`model`]: [`Params`], the [`model::Closure`] trait and the paper's closure.
//! - [`numeric`]: quadrature, roots, ODE integration.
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
pub mod asymptotics;
pub mod error;
pub mod eval;
pub mod format;
pub mod model;
pub mod numeric;
pub mod report;
pub mod special;

pub use error::Error;
pub use model::Params;
