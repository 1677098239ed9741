//! Plane shear with gravity (section "With gravity"): a layer between an upper plate at
//! z = 0 and a lower plate at z = h (at rest), under shear stress S and its own weight.
//!
//! At rest τzz = F(φ0(z)) grows with the weight above, and the static profile is the
//! logistic of length L0 = F0/φM through φ0(0). In motion τzz(1 + μ μN/μT) = (μN/μT) S + F,
//! and the profile is the logistic of length L = L0/(1 + μ μN/μT) through a new top
//! compaction φ(0), fixed by mass conservation ∫₀ʰ (φ − φ0) dz = 0. Motion needs
//! φ < φ*, where S = μF(φ*); when the moving profile would pass φ* above the lower plate
//! the shear localizes, a case solved in `numeric`. Here: the lengths, φ*, the two
//! profiles and the mass-conserving φ(0) of a layer that moves all the way down.

use super::{check_depth, logistic};
use crate::error::{check, Range, Result};
use crate::model::{Compaction, Params};

/// L0 = F0/φM, the length of the static compaction profile.
///
/// ```
/// use granshear::{Params, analytic::gravity};
/// assert!((gravity::static_length(&Params::default())? - 1.0 / 0.65).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn static_length(p: &Params) -> Result<f64> {
    p.validate()?;
    Ok(p.f0 / p.phi_max)
}

/// L = L0/(1 + μ μN/μT), the length of the moving compaction profile (shorter than L0).
///
/// ```
/// use granshear::{Params, analytic::gravity};
/// let p = Params::default();
/// assert!(gravity::moving_length(&p)? < gravity::static_length(&p)?);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn moving_length(p: &Params) -> Result<f64> {
    Ok(static_length(p)? / length_ratio(p))
}

/// λ = L0/L = 1 + μ μN/μT.
fn length_ratio(p: &Params) -> f64 {
    1.0 + p.mu * p.dilatancy
}

/// φ*, the compaction at which the shear stress S (units ρgD) equals the Coulomb threshold,
/// S = μF(φ*): u* = φM − φ* = Δ e^{−S/(μF0)}. The medium moves only where φ < φ*.
/// Needs μ > 0 and S > 0.
///
/// ```
/// use granshear::{Params, analytic::gravity};
/// let p = Params::default();
/// let star = gravity::phi_star(&p, 0.9)?;
/// assert!((p.mu * p.contact_stress_at_gap(star.gap) - 0.9).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn phi_star(p: &Params, s: f64) -> Result<Compaction> {
    p.validate()?;
    check("mu", p.mu, Range::positive_from(0.0), "(phi_star needs friction)")?;
    check("s", s, Range::positive_from(0.0), "")?;
    Ok(Compaction::from_gap(p.phi_max, p.gap_at_contact_stress(s / p.mu)))
}

/// The static compaction profile φ0(z) through φ0(0) = `phi0`:
///
/// $$ \phi_0(z) = \frac{\phi_M}{1 + \left(\frac{\phi_M}{\phi_0(0)} - 1\right) e^{-z/L_0}}. $$
///
/// Needs φm ≤ φ0(0) < φM and z ≥ 0.
///
/// ```
/// use granshear::{Params, analytic::gravity};
/// let p = Params::default();
/// assert_eq!(gravity::static_profile(&p, 0.55, 0.0)?.phi, 0.55);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn static_profile(p: &Params, phi0: f64, z: f64) -> Result<Compaction> {
    let top = check_rest_compaction(p, phi0)?;
    Ok(logistic::profile(p.phi_max, top, check_depth(z)? / static_length(p)?))
}

/// The moving compaction profile φ(z) through φ(0) = `phi_top`:
///
/// $$ \phi(z) = \frac{\phi_M}{1 + \left(\frac{\phi_M}{\phi(0)} - 1\right) e^{-z/L}}. $$
///
/// Needs 0 < φ(0) < φM (mass conservation can put φ(0) below φm, outside the dense range;
/// the formula still holds there as mathematics) and z ≥ 0.
///
/// ```
/// use granshear::{Params, analytic::gravity};
/// let p = Params::default();
/// let deep = gravity::moving_profile(&p, 0.52, 5.0)?;
/// assert!(deep.phi > gravity::static_profile(&p, 0.52, 5.0)?.phi);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn moving_profile(p: &Params, phi_top: f64, z: f64) -> Result<Compaction> {
    p.validate()?;
    check("phi_top", phi_top, Range::open(0.0, p.phi_max), "(0, phi_max)")?;
    let top = Compaction::from_phi(p.phi_max, phi_top);
    Ok(logistic::profile(p.phi_max, top, check_depth(z)? / moving_length(p)?))
}

/// The top compaction φ(0) of a layer of height h that moves all the way down, fixed by
/// mass conservation ∫₀ʰ [φ(z) − φ0(z)] dz = 0 with the static profile through
/// φ0(0) = `phi0`. It does not depend on S.
///
/// Both profiles integrate in closed form, ∫₀ʰ φ dz = φM ℓ ln((e^{h/ℓ} + a)/(1 + a)) with
/// a = φM/φ(0) − 1, so the condition is solved exactly. With H = h/L0, λ = 1 + μ μN/μT,
/// u0 = φM − φ0(0), and M0 = H + ln(1 − u0(1 − e^{−H})/φM) (the static mass over φM L0):
///
/// $$ \frac{\phi(0)}{\phi_M} = \left(1 - \frac{u_0 (1 - e^{-H})}{\phi_M}\right)^{\lambda}
///    \frac{1 - e^{-\lambda M_0}}{1 - e^{-\lambda H}}, $$
///
/// which never overflows and keeps its digits for h → 0 (where φ(0) → φ0(0)).
/// Whether the layer really moves all the way down (φ(h) < φ*) is not checked here.
///
/// ```
/// use granshear::{Params, analytic::gravity};
/// let p = Params::default();
/// let top = gravity::phi_top_uniform(&p, 10.0, 0.55)?;
/// assert!(top.phi < 0.55); // dilatancy loosens the top
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn phi_top_uniform(p: &Params, h: f64, phi0: f64) -> Result<Compaction> {
    let rest_top = check_rest_compaction(p, phi0)?;
    check("h", h, Range::positive_from(0.0), "")?;
    let big_h = h / static_length(p)?;
    let lambda = length_ratio(p);
    // ln((φ0 + u0 e^{−H})/φM), the static mass deficit relative to φM h, per L0.
    let log_mean = (rest_top.gap * (-big_h).exp_m1() / p.phi_max).ln_1p();
    let static_mass = big_h + log_mean;
    let ratio = (lambda * log_mean).exp() * ((-lambda * static_mass).exp_m1() / (-lambda * big_h).exp_m1());
    Ok(Compaction::from_phi(p.phi_max, p.phi_max * ratio))
}

/// The rest compaction at the upper plate must lie in [φm, φM).
fn check_rest_compaction(p: &Params, phi0: f64) -> Result<Compaction> {
    p.validate()?;
    check("phi0", phi0, Range::closed_open(p.phi_m, p.phi_max), "[phi_m, phi_max)")?;
    Ok(Compaction::from_phi(p.phi_max, phi0))
}
