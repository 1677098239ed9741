//! How the heap's thickness grows with its flux (section "Comparison… Heap flow"): the
//! paper's L ∝ Q^{2/5} "when θ is not close to θmin", against L ∝ Q^{1/2} of GDR MiDi.
//!
//! Eliminating K between eq. (ltetha), L = F0/(φM K), and eq. (qheap),
//! Q = (s/μT0)^{1/2} (F0/K)^{5/2} c_Q, gives exactly
//!
//! $$ L = \frac{1}{\phi_M\\,c_Q^{2/5}} \left(\frac{\mu_{T0}}{s(\theta)}\right)^{1/5} Q^{2/5}, $$
//!
//! F0-free. L ∝ Q^{2/5} holds only as far as s = sinθ − μ cosθ is constant, that is as
//! θ → θmax where K → 0 drives both L and Q while s → s_M = cosθmax/r. The local exponent
//!
//! $$ n(\theta) = \frac{d\ln L}{d\ln Q} = \frac{r/\cos^2\theta}{K\\,s^{\prime}/(2s) + \tfrac52\\,r/\cos^2\theta},
//!    \qquad s^{\prime} = \cos\theta + \mu\sin\theta, $$
//!
//! runs from 0 at θmin (where s → 0 and Q varies while L does not) to 2/5 at θmax:
//! n = (2/5)(1 − r(1 + μ t_M)(θmax − θ)/5 + …).

use super::angle_limits::{below_max, tan_max};
use super::Asymptote;
use crate::analytic::heap::{flux_coefficient, Heap};
use crate::error::Result;

/// L from Q_heap near θmax (eqs. ltetha, qheap):
///
/// $$ L \simeq \frac{1}{\phi_M\\,c_Q^{2/5}}\left(\frac{\mu_{T0}}{s_M}\right)^{1/5} Q_{heap}^{2/5}
///    \left(1 + \frac{r(1 + \mu t_M)}{5}(\theta_{max} - \theta)\right), \qquad s_M = \frac{\cos\theta_{max}}{r}, $$
///
/// with Q_heap of the heap's angle; ε = θmax − θ, q = 1.
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, asymptotics::flux_thickness};
/// let p = Params::default();
/// let heap = Heap::new(&p, heap::theta_max(&p)? - 1e-4)?;
/// let law = flux_thickness::thickness_from_flux(&heap)?;
/// assert!((heap.thickness() / law.corrected() - 1.0).abs() < 1e-7);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn thickness_from_flux(heap: &Heap) -> Result<Asymptote> {
    let p = heap.params();
    let t_max = tan_max(p);
    let s_max = 1.0 / (p.dilatancy * t_max.hypot(1.0));
    let leading =
        (p.mu_t0 / s_max).powf(0.2) * heap.flux().powf(0.4) / (p.phi_max * flux_coefficient(p)?.powf(0.4));
    Ok(Asymptote {
        leading,
        correction: p.dilatancy * (1.0 + p.mu * t_max) / 5.0,
        small: below_max(heap),
        order: 1.0,
    })
}

/// The local exponent n(θ) = d ln L/d ln Q along the heap's angle range (eqs. ltetha,
/// qheap), exact:
///
/// $$ n = \frac{r/\cos^2\theta}{K\\,s^{\prime}/(2s) + \tfrac52\\,r/\cos^2\theta}, $$
///
/// 0 at θmin, 2/5 at θmax.
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, asymptotics::flux_thickness};
/// let p = Params::default();
/// let near_max = Heap::new(&p, heap::theta_max(&p)? - 1e-6)?;
/// assert!((flux_thickness::local_exponent(&near_max) - 0.4).abs() < 1e-6);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn local_exponent(heap: &Heap) -> f64 {
    let p = heap.params();
    let theta = heap.theta();
    let slope = p.dilatancy / (theta.cos() * theta.cos());
    let driving_slope = theta.cos() + p.mu * theta.sin();
    slope / (heap.dilatancy_factor() * driving_slope / (2.0 * heap.driving_factor()) + 2.5 * slope)
}

/// n(θ) near θmax:
///
/// $$ n \simeq \frac25\left(1 - \frac{r(1 + \mu t_M)}{5}(\theta_{max} - \theta)\right), $$
///
/// ε = θmax − θ, q = 1.
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, asymptotics::flux_thickness};
/// let p = Params::default();
/// let heap = Heap::new(&p, heap::theta_max(&p)? - 1e-3)?;
/// let law = flux_thickness::local_exponent_near_max(&heap);
/// assert_eq!(law.leading, 0.4);
/// assert!((flux_thickness::local_exponent(&heap) / law.corrected() - 1.0).abs() < 1e-5);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn local_exponent_near_max(heap: &Heap) -> Asymptote {
    let p = heap.params();
    Asymptote {
        leading: 0.4,
        correction: -p.dilatancy * (1.0 + p.mu * tan_max(p)) / 5.0,
        small: below_max(heap),
        order: 1.0,
    }
}
