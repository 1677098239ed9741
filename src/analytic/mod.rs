//! Closed forms of the paper, one file per flow, for the paper's closure (eq. eq:FmuT)
//! with constant μ and μN/μT.
//!
//! | flow | module | closed forms |
//! |---|---|---|
//! | heap | [`heap`], [`heap_batch`] (many angles) | θmin, θmax, K(θ), L(θ) (eq. ltetha), φ_heap(z) (eq. plog), the velocity fit (eq. vsimpl), V_heap(0) and Q_heap (eqs. vheap, qheap) in exact series form |
//! | rough plate | [`plate`] | the small-h flux (eq. qsimp) |
//! | plane shear, no gravity | [`plane`] | static test, shear rate, P(S), S/P |
//! | plane shear, gravity | [`gravity`] | L0, L, static and moving φ(z), φ*, the mass-conserving φ(0) |
//! | vertical chute | [`chute`] | φ*(P), z*, L*, φ(z) (eq. eq:phic), the shear-layer width, the fit (eq. eq:fit) |
//!
//! Every compaction profile of the paper's closure is the same logistic curve
//! ([`logistic`]); every formula is evaluated from the gap u = φM − φ where φ approaches φM.

pub mod chute;
pub mod glass_beads;
pub mod gravity;
pub mod heap;
pub mod heap_batch;
pub mod logistic;
pub mod mu_i;
pub mod ngf;
pub mod plane;
pub mod plate;

use crate::error::{check, Range, Result};

/// Checks a coordinate across the flow, z ≥ 0 and finite.
pub(crate) fn check_depth(z: f64) -> Result<f64> {
    check("z", z, Range::closed_open(0.0, f64::INFINITY), "")
}
