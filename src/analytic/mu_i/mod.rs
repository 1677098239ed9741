//! Closed forms of the μ(I) rheology ([`crate::model::mu_i`], Jop, Forterre & Pouliquen,
//! Nature 441, 727 (2006)) on the flows of the paper, one file per flow, in grain units
//! (D = g = ρp = 1; stresses in ρp g D, velocities in √(gD)).
//!
//! | flow | module | closed forms |
//! |---|---|---|
//! | rough incline, layer of thickness h | [`incline`] | I_θ, V(z), V(0), Q, ū, profile (Bagnold) |
//! | plane shear, no gravity | [`plane`] | static test, I from S/P, shear rate |
//! | vertical chute between rough walls | [`chute`] | plug half-width x*, shear-layer width, V(x) − Vw |
//! | heap | [`heap`] | none: no localized stationary state (a typed error says why) |
//!
//! Why: these are the flows on which granshear compares the paper's model with μ(I)
//!. How tested: `tests/mu_i.rs` compares every closed form with
//! `tools/reference/mu_i.py`, which computes the velocities by mpmath quadrature of the
//! shear rate I(μ)√P rather than from the closed forms, and checks the incline against the
//! analytic surface velocity of Basilisk's `bagnold_periodic.c`; `tests/properties/mu_i.rs`
//! measures the Bagnold exponents and the growth of the chute's plug with P.

pub mod chute;
pub mod heap;
pub mod incline;
pub mod plane;

/// A velocity profile: V at each coordinate of a grid (coordinate meaning per flow).
///
/// ```
/// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
/// let profile = Incline::new(&MuIParams::default(), 25f64.to_radians(), 10.0)?.profile(3)?;
/// assert_eq!(profile.z, vec![0.0, 5.0, 10.0]);
/// assert_eq!(profile.velocity[2], 0.0); // no slip at the base
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct VelocityProfile {
    /// The coordinate (depth below the free surface, or distance from the mid-plane).
    pub z: Vec<f64>,
    /// V at each coordinate (√(gD)).
    pub velocity: Vec<f64>,
}

/// `points` (≥ 2) equally spaced values from 0 to `end`, both ends exact.
pub(crate) fn grid(end: f64, points: usize) -> crate::error::Result<Vec<f64>> {
    use crate::error::{check, Range};
    check("points", points as f64, Range::at_least(2.0), "")?;
    let last = (points - 1) as f64;
    Ok((0..points).map(|i| if i + 1 == points { end } else { end * i as f64 / last }).collect())
}
