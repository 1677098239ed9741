//! Plane shear with gravity (section "With gravity"): a layer between an upper plate at
//! z = 0 and a lower plate at z = h (at rest), under shear stress S and its own weight.
//!
//! At rest τzz = F(φ0(z)) grows with the weight above, and the static profile is the
//! logistic of length L0 = F0/φM through φ0(0). In motion τzz(1 + μ μN/μT) = (μN/μT) S + F,
//! and the profile is the logistic of length L = L0/(1 + μ μN/μT) through a new top
//! compaction φ(0), fixed by mass conservation ∫₀ʰ (φ − φ0) dz = 0. Motion needs
//! φ < φ*, where S = μF(φ*); when the moving profile would pass φ* above the lower plate
//! the shear localizes. Here: the lengths, φ*, the two profiles, the mass-conserving φ(0)
//! of a layer that moves all the way down ([`phi_top_uniform`]) and of a localized layer
//! ([`layer`], the reading of `numeric::flows::gravity` in closed-form pieces).

use super::{check_depth, logistic};
use crate::error::{check, Error, Range, Result};
use crate::model::{Compaction, Params, ShearState};
use crate::numeric::roots::Brent;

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

/// The layer under shear with gravity, as [`layer`] solves it for the paper's closure.
///
/// ```
/// use granshear::{Params, analytic::gravity, model::ShearState};
/// let layer = gravity::layer(&Params::default(), 60.0, 0.55, 0.9)?;
/// assert_eq!(layer.state, ShearState::Localized);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct GravityLayer {
    /// Static, moving all the way down, or localized.
    pub state: ShearState,
    /// φ(0), the compaction at the upper plate.
    pub phi_top: Compaction,
    /// φ(h), the compaction at the lower plate.
    pub phi_bottom: Compaction,
    /// The depth where the shear stops (0 at rest, None when the whole layer moves).
    pub localization_depth: Option<f64>,
    /// Evaluations of the mass balance spent by the root search (0 for closed forms).
    pub evaluations: u32,
    /// Estimates of the absolute errors of φ(0), φ(h) and the localization depth where
    /// they come from the root search (localized layers); None for the closed forms.
    pub errors: Option<LayerErrors>,
}

/// The absolute error estimates of a localized [`GravityLayer`]: Brent's bracket on
/// d = ln(u(0)/u*) widened by the rounding of the mass balance over its slope (the
/// conditioning of the root), carried to φ(0) by δφ(0) = u(0) δd, to the localization
/// depth by dz_loc/dd = L φM/φ(0), and to φ(h) along the static law dφ/dz = φu/(φM L0).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LayerErrors {
    /// Of φ(0).
    pub phi_top: f64,
    /// Of φ(h).
    pub phi_bottom: f64,
    /// Of the localization depth.
    pub localization_depth: f64,
}

/// φ(0), φ(h) and the localization depth of a layer of height h at rest with φ0(0) =
/// `phi0`, under shear stress S, for the paper's closure: the reading of
/// [`crate::numeric::flows::gravity`] (the layer moves down to where its profile reaches φ*,
/// rests below and follows the static law from φ*; the mass of the composite layer equals
/// the mass at rest), with every piece in closed form.
///
/// At rest if S ≤ μF(φ0(0)). Otherwise [`phi_top_uniform`], if its moving profile is still
/// looser than φ* at z = h (or if μ = 0). Otherwise the shear localizes: with a = u/φ,
/// the moving profile from φ(0) reaches φ* at z_loc = L ln(a(0)/a*); over it the mass is
/// φM L ln((e^{z_loc/L} + a(0))/(1 + a(0))) = φM (z_loc + L ln(φ(0)/φ*)), and the static
/// part below, of height D = h − z_loc, has φM (D + L0 ln(1 − u*(1 − e^{−D/L0})/φM)). Mass
/// conservation against the layer at rest, after the terms in h cancel exactly,
///
/// $$ L \ln\frac{\phi(0)}{\phi^{\ast}}
///    + L_0 \ln\\!\left(1 - \frac{u^{\ast}(1 - e^{-D/L_0})}{\phi_M}\right)
///    - L_0 \ln\\!\left(1 - \frac{u_0(1 - e^{-h/L_0})}{\phi_M}\right) = 0, $$
///
/// is solved for ln u(0) by Brent between u* (z_loc = 0, the mass too large) and the top
/// whose profile reaches φ* at h (too small): 10–15 evaluations of closed forms.
///
/// ```
/// use granshear::{Params, analytic::gravity, model::ShearState};
/// let p = Params::default();
/// let layer = gravity::layer(&p, 60.0, 0.55, 0.9)?;
/// let z = layer.localization_depth.unwrap();
/// assert!(z > 0.0 && z < 60.0);
/// // The moving profile from φ(0) reaches φ* at the localization depth.
/// let at_loc = gravity::moving_profile(&p, layer.phi_top.phi, z)?;
/// assert!((at_loc.phi / gravity::phi_star(&p, 0.9)?.phi - 1.0).abs() < 1e-14);
/// assert_eq!(gravity::layer(&p, 60.0, 0.55, 0.1)?.state, ShearState::Static);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn layer(p: &Params, h: f64, phi0: f64, s: f64) -> Result<GravityLayer> {
    let rest_top = check_rest_compaction(p, phi0)?;
    check("h", h, Range::positive_from(0.0), "")?;
    check("s", s, Range::at_least(0.0), "")?;
    let (l0, l) = (static_length(p)?, moving_length(p)?);
    if s <= p.mu * p.contact_stress(rest_top) {
        let bottom = logistic::profile(p.phi_max, rest_top, h / l0);
        let state = ShearState::Static;
        return Ok(GravityLayer {
            state,
            phi_top: rest_top,
            phi_bottom: bottom,
            localization_depth: Some(0.0),
            evaluations: 0,
            errors: None,
        });
    }
    let uniform = phi_top_uniform(p, h, phi0)?;
    let uniform_bottom = logistic::profile(p.phi_max, uniform, h / l);
    // Compared in logs: both gaps underflow in thick layers under a large S. Along the
    // logistic, ln u(h) = ln φM + ln(a e^{−h/L}) − ln(1 + a e^{−h/L}), a = u(0)/φ(0).
    let log_ae = uniform.gap.ln() - uniform.phi.ln() - h / l;
    let log_bottom_gap = p.phi_max.ln() + log_ae - log_one_plus_exp(log_ae);
    let log_star_gap = p.delta().ln() - s / (p.mu * p.f0);
    if p.mu == 0.0 || log_bottom_gap > log_star_gap {
        let state = ShearState::Moving;
        return Ok(GravityLayer {
            state,
            phi_top: uniform,
            phi_bottom: uniform_bottom,
            localization_depth: None,
            evaluations: 0,
            errors: None,
        });
    }
    let star = phi_star(p, s)?;
    // ln u* = ln Δ − S/(μF0), from the logarithm (above): u* itself underflows for
    // S/(μF0) > 745 while the layer still localizes (its top within e^{-745} of φM).
    // ln(φM/φ*) = −ln(1 − u*/φM), and ln a* = ln(u*/φ*).
    let log_tight = -(-star.gap / p.phi_max).ln_1p();
    let log_a_star = log_star_gap - p.phi_max.ln() + log_tight;
    // ln(1 − u0(1 − e^{−H})/φM), the rest mass deficit per φM L0.
    let rest_deficit = (rest_top.gap * (-h / l0).exp_m1() / p.phi_max).ln_1p();
    // The unknown is d = ln(u(0)/u*) ≥ 0, not ln u(0): the localization depth
    // z_loc = L ln(a(0)/a*) = L (d − ln(φ(0)/φ*)) is then a difference of nothing but
    // small terms, and Brent's relative tolerance on d is one on z_loc. Written in
    // ln u(0) − ln u* and φ(0)/φ*, thin layers near φM lost up to 3.6e-4 of z_loc.
    // ln(φ(0)/φ*) = ln(1 − (u(0) − u*)/φ*) = ln1p(−u* expm1(d)/φ*).
    // u(0) − u* = u* expm1(d), or u(0) = e^{ln u* + d} itself where u* has underflowed.
    let gap_excess = |d: f64| {
        if star.gap > 1e-290 {
            star.gap * exp_minus_one(d)
        } else {
            (log_star_gap + d).exp() - star.gap
        }
    };
    let log_phi_ratio = |d: f64| (-gap_excess(d) / star.phi).ln_1p();
    // At d: ln(φ(0)/φ*), computed once for both the moving term and the depth
    // z_loc = L (d − ln(φ(0)/φ*)), and the static part's ln(1 − u*(1 − e^{−D/L0})/φM).
    let parts = |d: f64| {
        let ratio = log_phi_ratio(d);
        let rest = (h - l * (d - ratio)).max(0.0);
        (ratio, (star.gap * exp_minus_one(-rest / l0) / p.phi_max).ln_1p())
    };
    let balance = |(ratio, static_deficit): (f64, f64)| l * ratio + l0 * (static_deficit - rest_deficit);
    let excess = |d: f64| balance(parts(d));
    // The top whose moving profile reaches φ* exactly at h: a(0) = a* e^{h/L}, so
    // d = ln(u(0)/u*) = h/L + ln(φM/φ*) − ln(1 + a(0)).
    let log_a_deep = log_a_star + h / l;
    // Held where u(0) < φM (φ(0) > 0): for h ≫ L the top of that profile is φ(0) → 0, and
    // rounding must not carry u(0) = e^{ln u* + d} past φM (ln u* + d rounds by ~|ln u*| ε).
    let margin = 4.0 * f64::EPSILON * (2.0 + log_star_gap.abs());
    let loosest = (p.phi_max * (1.0 - margin)).ln() - log_star_gap;
    // h/L − ln(1 + a* e^{h/L}) with the h/L cancelled by hand where a* e^{h/L} > 1: summed,
    // the two cancel to nothing once h/L exceeds 2^53 times the rest (h ≳ 1e17 L: the
    // bracket was [0, 0]).
    let deep_odds = if log_a_deep > 0.0 {
        -log_a_star - (-log_a_deep).exp().ln_1p()
    } else {
        h / l - log_a_deep.exp().ln_1p()
    };
    let deepest = (deep_odds + log_tight).min(loosest);
    let root = Brent::default()
        .find(excess, 0.0, deepest)
        .map_err(|e| Error::NoSolution(format!("no top compaction conserves mass: {e}")))?;
    let log_top_gap = log_star_gap + root.value;
    let top = Compaction::from_gap(p.phi_max, log_top_gap.exp());
    let d = root.value;
    let (ratio, static_deficit) = parts(d);
    let depth = (l * (d - ratio)).clamp(0.0, h);
    let bottom = logistic::profile(p.phi_max, star, (h - depth) / l0);
    // The balance is a sum of terms each rounded to a few ε of its size: that noise over
    // the balance's slope (a forward secant) bounds how far rounding moves the root, beyond
    // Brent's bracket. 16ε covers the ln1p/expm1 chains of each term.
    let noise =
        16.0 * f64::EPSILON * (l * ratio.abs() + l0 * rest_deficit.abs() + (l0 * static_deficit).abs());
    let step = 1e-7 * d.abs().max(1e-3);
    let slope = ((excess(d + step) - balance((ratio, static_deficit))) / step).abs();
    let conditioned = if slope > 0.0 && (noise / slope).is_finite() { noise / slope } else { 0.0 };
    let d_error = root.error_estimate.abs() + conditioned;
    let depth_error = l * p.phi_max / top.phi * d_error + 8.0 * f64::EPSILON * (l * (d.abs() + 1.0) + depth);
    let phi_top_error = top.gap * d_error + 4.0 * f64::EPSILON * top.phi;
    let phi_bottom_error =
        bottom.phi * bottom.gap / (p.phi_max * l0) * depth_error + 8.0 * f64::EPSILON * bottom.phi;
    Ok(GravityLayer {
        state: ShearState::Localized,
        phi_top: top,
        phi_bottom: bottom,
        localization_depth: Some(depth),
        evaluations: root.evaluations,
        errors: Some(LayerErrors {
            phi_top: phi_top_error,
            phi_bottom: phi_bottom_error,
            localization_depth: depth_error,
        }),
    })
}

/// e^x − 1 to 3ε relative: `exp_m1` where it matters (|x| < 1/2, where e^x − 1 cancels),
/// else e^x − 1 itself, whose relative error there is ≤ ε e^x/|e^x − 1| + ε/2 ≤ 2.6ε.
/// The mass balance calls it twice per evaluation: taking `exp` for libm's `expm1` where
/// it may took the localized layer from 2.0 to 1.3 µs here.
fn exp_minus_one(x: f64) -> f64 {
    if x.abs() < 0.5 {
        x.exp_m1()
    } else {
        x.exp() - 1.0
    }
}

/// ln(1 + e^x) without overflow or loss of digits for either sign of x.
fn log_one_plus_exp(x: f64) -> f64 {
    if x < 0.0 {
        x.exp().ln_1p()
    } else {
        x + (-x).exp().ln_1p()
    }
}

/// The rest compaction at the upper plate must lie in [φm, φM).
fn check_rest_compaction(p: &Params, phi0: f64) -> Result<Compaction> {
    p.validate()?;
    check("phi0", phi0, Range::closed_open(p.phi_m, p.phi_max), "[phi_m, phi_max)")?;
    Ok(Compaction::from_phi(p.phi_max, phi0))
}
