//! The heap at the two ends of its angle range (section "Heap flows", Fig. 4).
//!
//! With ε the distance to the end, tanθmin = μ and tanθmax = μ + μT/μN = t_M, r = μN/μT:
//!
//! - θ → θmin: s = sinθ − μ cosθ = (1 + μ²)^{1/2} sin ε vanishes while K → 1, so
//!   V(0) ∝ ε^{1/2} and Q ∝ ε^{1/2} (eqs. vheap, qheap), with first corrections from
//!   K = 1 − r(1 + μ²)ε + O(ε²): c = (3/2) r (1 + μ²) for V(0), (5/2) r (1 + μ²) for Q.
//! - θ → θmax: K = r(t_M − tanθ) = r(1 + t_M²) ε (1 − t_M ε + O(ε²)) vanishes while
//!   s → s_M = cosθmax/r, so L ∝ ε^{−1} (eq. ltetha), V(0) ∝ ε^{−3/2}, Q ∝ ε^{−5/2}; with
//!   s/s_M = 1 − r(1 + μ t_M) ε the corrections are c = t_M for L,
//!   (3/2) t_M − r(1 + μ t_M)/2 for V(0) and (5/2) t_M − r(1 + μ t_M)/2 for Q.
//!
//! ε is recovered from the exact s or K of [`Heap`] (ε = asin(s/(1 + μ²)^{1/2}) and
//! sin ε = (t_M − tanθ) cosθ cosθmax), so it keeps its relative precision for θ within
//! 1e-12 rad of either end, where θ − θmin by subtraction would have lost digits.

use super::Asymptote;
use crate::analytic::heap::{flux_coefficient, velocity_coefficient, Heap};
use crate::error::Result;
use crate::model::Params;

/// ε = θ − θmin from s = (1 + μ²)^{1/2} sin ε.
fn above_min(heap: &Heap) -> f64 {
    let mu = heap.params().mu;
    (heap.driving_factor() / mu.hypot(1.0)).asin()
}

/// t_M = tanθmax = μ + 1/r.
pub(crate) fn tan_max(p: &Params) -> f64 {
    p.mu + 1.0 / p.dilatancy
}

/// ε = θmax − θ from t_M − tanθ = sin ε/(cosθ cosθmax).
pub(crate) fn below_max(heap: &Heap) -> f64 {
    let p = heap.params();
    let cos_max = 1.0 / tan_max(p).hypot(1.0);
    let tan_deficit = heap.dilatancy_factor() / p.dilatancy;
    (tan_deficit * heap.theta().cos() * cos_max).asin()
}

/// V(0) for θ → θmin (eq. vheap):
///
/// $$ V_{heap}(0) \simeq \left(\frac{(1 + \mu^2)^{1/2}(\theta - \theta_{min})}{\mu_{T0}}\right)^{1/2}
///    F_0^{3/2} c_V \left(1 + \tfrac32 r (1 + \mu^2)(\theta - \theta_{min})\right), $$
///
/// ε = θ − θmin, q = 1, c_V the [`velocity_coefficient`]. θ in (θmin, θmax).
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, asymptotics::angle_limits};
/// let p = Params::default();
/// let theta = heap::theta_min(&p)? + 1e-6;
/// let law = angle_limits::surface_velocity_near_min(&p, theta)?;
/// let exact = Heap::new(&p, theta)?.surface_velocity();
/// assert!((exact / law.corrected() - 1.0).abs() < 1e-9);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn surface_velocity_near_min(p: &Params, theta: f64) -> Result<Asymptote> {
    near_min(p, theta, 1.5, velocity_coefficient(p)?)
}

/// Q_heap for θ → θmin (eq. qheap):
///
/// $$ Q_{heap} \simeq \left(\frac{(1 + \mu^2)^{1/2}(\theta - \theta_{min})}{\mu_{T0}}\right)^{1/2}
///    F_0^{5/2} c_Q \left(1 + \tfrac52 r (1 + \mu^2)(\theta - \theta_{min})\right), $$
///
/// ε = θ − θmin, q = 1, c_Q the [`flux_coefficient`]. θ in (θmin, θmax).
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, asymptotics::angle_limits};
/// let p = Params::default();
/// let theta = heap::theta_min(&p)? + 1e-6;
/// let law = angle_limits::flux_near_min(&p, theta)?;
/// assert!((Heap::new(&p, theta)?.flux() / law.leading - 1.0).abs() < 1e-4);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn flux_near_min(p: &Params, theta: f64) -> Result<Asymptote> {
    near_min(p, theta, 2.5, flux_coefficient(p)?)
}

/// (s/μT0)^{1/2} F0^{power} c (1 + power · r(1 + μ²) ε) with s = (1 + μ²)^{1/2} ε.
fn near_min(p: &Params, theta: f64, power: f64, coefficient: f64) -> Result<Asymptote> {
    let heap = Heap::new(p, theta)?;
    let epsilon = above_min(&heap);
    let one_mu2 = 1.0 + p.mu * p.mu;
    Ok(Asymptote {
        leading: (one_mu2.sqrt() * epsilon / p.mu_t0).sqrt() * p.f0.powf(power) * coefficient,
        correction: power * p.dilatancy * one_mu2,
        small: epsilon,
        order: 1.0,
    })
}

/// L(θ) for θ → θmax (eq. ltetha):
///
/// $$ L \simeq \frac{F_0}{\phi_M\\, r (1 + t_M^2)(\theta_{max} - \theta)}
///    \left(1 + t_M (\theta_{max} - \theta)\right), \qquad t_M = \mu + \frac{\mu_T}{\mu_N}, $$
///
/// ε = θmax − θ, q = 1. θ in (θmin, θmax).
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, asymptotics::angle_limits};
/// let p = Params::default();
/// let theta = heap::theta_max(&p)? - 1e-3;
/// let law = angle_limits::thickness_near_max(&p, theta)?;
/// assert!((Heap::new(&p, theta)?.thickness() / law.corrected() - 1.0).abs() < 1e-5);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn thickness_near_max(p: &Params, theta: f64) -> Result<Asymptote> {
    let heap = Heap::new(p, theta)?;
    let epsilon = below_max(&heap);
    let t_max = tan_max(p);
    Ok(Asymptote {
        leading: p.f0 / (p.phi_max * dilatancy_factor_slope(p) * epsilon),
        correction: t_max,
        small: epsilon,
        order: 1.0,
    })
}

/// −dK/dθ at θmax, r(1 + t_M²).
fn dilatancy_factor_slope(p: &Params) -> f64 {
    let t_max = tan_max(p);
    p.dilatancy * (1.0 + t_max * t_max)
}

/// V(0) for θ → θmax (eq. vheap):
///
/// $$ V_{heap}(0) \simeq \left(\frac{s_M}{\mu_{T0}}\right)^{1/2} F_0^{3/2} c_V
///    \big(r(1 + t_M^2)\\,\varepsilon\big)^{-3/2}
///    \left(1 + \big(\tfrac32 t_M - \tfrac12 r(1 + \mu t_M)\big)\varepsilon\right), \quad
///    s_M = \frac{\cos\theta_{max}}{r}, $$
///
/// ε = θmax − θ, q = 1. θ in (θmin, θmax).
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, asymptotics::angle_limits};
/// let p = Params::default();
/// let theta = heap::theta_max(&p)? - 1e-4;
/// let law = angle_limits::surface_velocity_near_max(&p, theta)?;
/// assert!((Heap::new(&p, theta)?.surface_velocity() / law.corrected() - 1.0).abs() < 1e-6);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn surface_velocity_near_max(p: &Params, theta: f64) -> Result<Asymptote> {
    near_max(p, theta, 1.5, velocity_coefficient(p)?)
}

/// Q_heap for θ → θmax (eq. qheap):
///
/// $$ Q_{heap} \simeq \left(\frac{s_M}{\mu_{T0}}\right)^{1/2} F_0^{5/2} c_Q
///    \big(r(1 + t_M^2)\\,\varepsilon\big)^{-5/2}
///    \left(1 + \big(\tfrac52 t_M - \tfrac12 r(1 + \mu t_M)\big)\varepsilon\right), $$
///
/// ε = θmax − θ, q = 1. θ in (θmin, θmax).
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, asymptotics::angle_limits};
/// let p = Params::default();
/// let theta = heap::theta_max(&p)? - 1e-4;
/// let law = angle_limits::flux_near_max(&p, theta)?;
/// assert!((Heap::new(&p, theta)?.flux() / law.corrected() - 1.0).abs() < 1e-6);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn flux_near_max(p: &Params, theta: f64) -> Result<Asymptote> {
    near_max(p, theta, 2.5, flux_coefficient(p)?)
}

fn near_max(p: &Params, theta: f64, power: f64, coefficient: f64) -> Result<Asymptote> {
    let heap = Heap::new(p, theta)?;
    let epsilon = below_max(&heap);
    let t_max = tan_max(p);
    let s_max = 1.0 / (p.dilatancy * t_max.hypot(1.0));
    let k = dilatancy_factor_slope(p) * epsilon;
    Ok(Asymptote {
        leading: (s_max / p.mu_t0).sqrt() * (p.f0 / k).powf(power) * coefficient,
        correction: power * t_max - 0.5 * p.dilatancy * (1.0 + p.mu * t_max),
        small: epsilon,
        order: 1.0,
    })
}
