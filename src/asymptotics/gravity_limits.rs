//! The top compaction φ(0) of plane shear with gravity (section "With gravity") for thin
//! and thick layers.
//!
//! Mass conservation ∫₀ʰ (φ − φ0) dz = 0 between the moving logistic (length L) and the
//! static one (length L0 = λL, λ = 1 + μ μN/μT):
//!
//! - h → 0: φ(0) → φ0(0), φ(0)/φ0(0) = 1 − (λ − 1) u0 h/(2 φM L0) + O(h²).
//! - h ≫ L, whole layer moving (φ* beyond φ(h)): each profile's mass deficit below φM h
//!   tends to F0 ln(φ(0)/φM)/λ and F0 ln(φ0/φM), so φ(0)/φM → (φ0/φM)^λ, corrected by
//!   (1 + λ u0 e^{−h/L0}/φ0).
//! - h ≫ L at fixed S: the moving profile must pass φ* at some finite depth, so a thick
//!   layer always localizes (our reading, [`crate::numeric::flows::gravity`]). The moving part's
//!   deficit is then F0 ln(φ(0)/φ*)/λ and the resting part's F0 ln(φ*/φM), so
//!   φ(0)/φ* → (φ0/φ*)^λ, corrected by (1 + λ e^{−h/L0}(u0/φ0 − (u*/φ*) e^{z_loc/L0})).
//!   The paper's limit (φ0/φM)^λ is the S → ∞ end of this one.

use super::Asymptote;
use crate::analytic::gravity::{phi_star, static_length};
use crate::error::{check, Range, Result};
use crate::model::{Compaction, Params};

/// λ = 1 + μ μN/μT.
fn length_ratio(p: &Params) -> f64 {
    1.0 + p.mu * p.dilatancy
}

fn checked(p: &Params, h: f64, phi0: f64) -> Result<Compaction> {
    p.validate()?;
    check("h", h, Range::positive_from(0.0), "")?;
    check("phi0", phi0, Range::closed_open(p.phi_m, p.phi_max), "[phi_m, phi_max)")?;
    Ok(Compaction::from_phi(p.phi_max, phi0))
}

/// φ(0) for h → 0 (mass conservation, section "With gravity"):
///
/// $$ \phi(0) \simeq \phi_0(0)\left(1 - \frac{\mu\\,\mu_N/\mu_T\\;(\phi_M - \phi_0(0))}{2\phi_M}\frac{h}{L_0}\right), $$
///
/// ε = h/L0, q = 1. h > 0, φm ≤ φ0(0) < φM.
///
/// ```
/// use granshear::{Params, analytic::gravity, asymptotics::gravity_limits};
/// let p = Params::default();
/// let law = gravity_limits::phi_top_thin(&p, 1e-3, 0.55)?;
/// let exact = gravity::phi_top_uniform(&p, 1e-3, 0.55)?.phi;
/// assert!((exact / law.corrected() - 1.0).abs() < 1e-8);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn phi_top_thin(p: &Params, h: f64, phi0: f64) -> Result<Asymptote> {
    let rest = checked(p, h, phi0)?;
    Ok(Asymptote {
        leading: phi0,
        correction: -(length_ratio(p) - 1.0) * rest.gap / (2.0 * p.phi_max),
        small: h / static_length(p)?,
        order: 1.0,
    })
}

/// φ(0) for h ≫ L when the whole layer moves (φ(h) < φ*):
///
/// $$ \frac{\phi(0)}{\phi_M} \simeq \left(\frac{\phi_0(0)}{\phi_M}\right)^{1 + \mu\mu_N/\mu_T}
///    \left(1 + \lambda\frac{\phi_M - \phi_0(0)}{\phi_0(0)} e^{-h/L_0}\right), $$
///
/// ε = e^{−h/L0}, q = 1. h > 0, φm ≤ φ0(0) < φM.
///
/// ```
/// use granshear::{Params, analytic::gravity, asymptotics::gravity_limits};
/// let p = Params::default();
/// let law = gravity_limits::phi_top_deep_moving(&p, 40.0, 0.55)?;
/// let exact = gravity::phi_top_uniform(&p, 40.0, 0.55)?.phi;
/// assert!((exact / law.corrected() - 1.0).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn phi_top_deep_moving(p: &Params, h: f64, phi0: f64) -> Result<Asymptote> {
    let rest = checked(p, h, phi0)?;
    let lambda = length_ratio(p);
    Ok(Asymptote {
        leading: p.phi_max * (lambda * (phi0 / p.phi_max).ln()).exp(),
        correction: lambda * rest.gap / phi0,
        small: (-h / static_length(p)?).exp(),
        order: 1.0,
    })
}

/// φ(0) for h ≫ L at fixed shear stress S, where the layer localizes (our reading):
///
/// $$ \frac{\phi(0)}{\phi^{\ast}} \simeq \left(\frac{\phi_0(0)}{\phi^{\ast}}\right)^{\lambda}
///    \left(1 + \lambda\left(\frac{u_0}{\phi_0} - \frac{u^{\ast}}{\phi^{\ast}}e^{z_{loc}/L_0}\right)e^{-h/L_0}\right),
///    \qquad e^{z_{loc}/L_0} = \left(\frac{u(0)\\,\phi^{\ast}}{\phi(0)\\,u^{\ast}}\right)^{1/\lambda}, $$
///
/// with S = μF(φ*) and u = φM − φ; ε = e^{−h/L0}, q = 1. Needs S > μF(φ0(0)) (the layer
/// moves) and μ > 0.
///
/// ```
/// use granshear::{Params, asymptotics::gravity_limits};
/// let p = Params::default();
/// let law = gravity_limits::phi_top_deep_localized(&p, 60.0, 0.55, 0.9)?;
/// let star = granshear::analytic::gravity::phi_star(&p, 0.9)?.phi;
/// assert!((law.leading - star * (0.55 / star).powf(1.0 + 0.36 * 4.7)).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn phi_top_deep_localized(p: &Params, h: f64, phi0: f64, s: f64) -> Result<Asymptote> {
    let rest = checked(p, h, phi0)?;
    let threshold = p.mu * p.contact_stress(rest);
    check("s", s, Range::positive_from(threshold), "(above mu F(phi0): the layer moves)")?;
    let star = phi_star(p, s)?;
    let lambda = length_ratio(p);
    let leading = star.phi * (lambda * (phi0 / star.phi).ln()).exp();
    let top_gap = p.phi_max - leading;
    // (u*/φ*) e^{z_loc/L0} = (u*/φ*)^{1 − 1/λ} (u(0)/φ(0))^{1/λ}, finite as u* → 0.
    let resting_term =
        (star.gap / star.phi).powf(1.0 - 1.0 / lambda) * (top_gap / leading).powf(1.0 / lambda);
    Ok(Asymptote {
        leading,
        correction: lambda * (rest.gap / phi0 - resting_term),
        small: (-h / static_length(p)?).exp(),
        order: 1.0,
    })
}
