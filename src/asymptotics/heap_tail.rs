//! The heap's deep tail, z ≫ L: what the paper calls the "exponential tail" of V.
//!
//! Deep down u = φM − φ → Δ(φM/φm) e^{−z/L} (eq. plog), and the velocity left to lose is
//! V(u) = ∫₀ᵘ |V′| dz/du′ du′ with |V′| dz/du = (s/μT0)^{1/2} (F0/K)^{3/2} ℓ^{1/2}/(Δ φ),
//! ℓ = ln(Δ/u). With φ → φM this is an incomplete gamma function,
//! V = (s/μT0)^{1/2} (F0/K)^{3/2} Γ(3/2, ℓ)/φM, whose expansion gives
//!
//! $$ V \simeq \left(\frac{s}{\mu_{T0}}\right)^{1/2}\left(\frac{F_0}{K}\right)^{3/2}
//!    \frac{u\\,\ell^{1/2}}{\Delta\\,\phi_M}\left(1 + \frac{1}{2\ell}\right), \qquad
//!    V \simeq \left(\frac{s}{\mu_{T0}}\right)^{1/2}\left(\frac{F_0}{K}\right)^{3/2}
//!    \frac{\zeta^{1/2} e^{-\zeta}}{\phi_m}\left(1 + \frac{1 - \ln(\phi_M/\phi_m)}{2\zeta}\right), $$
//!
//! ζ = z/L. The tail is not a pure exponential: it carries the algebraic factor
//! (z/L)^{1/2} from F^{1/2} = (F0 ℓ)^{1/2}, and its relative corrections are powers of
//! L/z, not of e^{−z/L}.

use super::Asymptote;
use crate::analytic::heap::Heap;
use crate::error::{check, Range, Result};

/// (s/μT0)^{1/2} (F0/K)^{3/2}, the velocity scale of the whole heap.
fn velocity_scale(heap: &Heap) -> f64 {
    let p = heap.params();
    (heap.driving_factor() / p.mu_t0).sqrt() * (p.f0 / heap.dilatancy_factor()).powf(1.5)
}

/// The velocity where the gap is u, for u → 0 (eqs. velo, dens):
///
/// $$ V \simeq \left(\frac{s}{\mu_{T0}}\right)^{1/2}\left(\frac{F_0}{K}\right)^{3/2}
///    \frac{u\\,\ell^{1/2}}{\Delta\\,\phi_M}\left(1 + \frac{1}{2\ell}\right), \qquad \ell = \ln\frac{\Delta}{u}, $$
///
/// with ε = 1/ℓ, q = 1, up to a relative O(u) from 1/φ ≈ 1/φM. Needs 0 < u < Δ.
///
/// ```
/// use granshear::{Params, analytic::heap::Heap, asymptotics::heap_tail};
/// let heap = Heap::new(&Params::default(), 0.45)?;
/// let law = heap_tail::velocity_at_gap(&heap, 1e-8)?;
/// assert_eq!(law.correction, 0.5);
/// assert!((1.0 / law.small - (0.15f64 / 1e-8).ln()).abs() < 1e-12);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn velocity_at_gap(heap: &Heap, gap: f64) -> Result<Asymptote> {
    let p = heap.params();
    let gap = check("gap", gap, Range::open(0.0, p.delta()), "(0, phi_max - phi_m)")?;
    Ok(velocity_at_log_gap(heap, (p.delta() / gap).ln()))
}

/// The same law from ℓ = ln(Δ/u), which stays finite where u itself underflows:
/// u ℓ^{1/2}/Δ = e^{−ℓ} ℓ^{1/2}.
pub(crate) fn velocity_at_log_gap(heap: &Heap, log: f64) -> Asymptote {
    Asymptote {
        leading: velocity_scale(heap) * (-log).exp() * log.sqrt() / heap.params().phi_max,
        correction: 0.5,
        small: 1.0 / log,
        order: 1.0,
    }
}

/// ℓ(z) = ln(Δ/u(z)) = z/L + ln(1 + (Δ/φm) e^{−z/L}) − ln(φM/φm) along eq. (plog),
/// without forming u.
pub(crate) fn log_gap_at_depth(heap: &Heap, z: f64) -> f64 {
    let p = heap.params();
    let zeta = z / heap.thickness();
    zeta + (p.delta() / p.phi_m * (-zeta).exp()).ln_1p() - (p.phi_max / p.phi_m).ln()
}

/// The velocity at depth z, for z ≫ L (eqs. velo, plog):
///
/// $$ V(z) \simeq \left(\frac{s}{\mu_{T0}}\right)^{1/2}\left(\frac{F_0}{K}\right)^{3/2}
///    \frac{\zeta^{1/2} e^{-\zeta}}{\phi_m}\left(1 + \frac{1 - \ln(\phi_M/\phi_m)}{2\zeta}\right),
///    \qquad \zeta = \frac{z}{L(\theta)}, $$
///
/// with ε = L/z, q = 1. z > 0.
///
/// ```
/// use granshear::{Params, analytic::heap::Heap, asymptotics::heap_tail};
/// let heap = Heap::new(&Params::default(), 0.45)?;
/// let (near, far) = (heap_tail::velocity(&heap, 10.0)?, heap_tail::velocity(&heap, 20.0)?);
/// assert!(far.leading < near.leading);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn velocity(heap: &Heap, z: f64) -> Result<Asymptote> {
    let z = check("z", z, Range::positive_from(0.0), "")?;
    let p = heap.params();
    let zeta = z / heap.thickness();
    Ok(Asymptote {
        leading: velocity_scale(heap) * zeta.sqrt() * (-zeta).exp() / p.phi_m,
        correction: 0.5 * (1.0 - (p.phi_max / p.phi_m).ln()),
        small: 1.0 / zeta,
        order: 1.0,
    })
}

/// The gap φM − φ at depth z, for z ≫ L (eq. plog):
///
/// $$ \phi_M - \phi \simeq \Delta\\,\frac{\phi_M}{\phi_m}\\,e^{-z/L}
///    \left(1 - \frac{\Delta}{\phi_m} e^{-z/L}\right), $$
///
/// with ε = e^{−z/L}, q = 1: the compaction's tail is a pure exponential. z ≥ 0.
///
/// ```
/// use granshear::{Params, analytic::heap::Heap, asymptotics::heap_tail};
/// let heap = Heap::new(&Params::default(), 0.45)?;
/// let law = heap_tail::gap(&heap, 40.0 * heap.thickness())?;
/// let exact = heap.compaction(40.0 * heap.thickness())?.gap;
/// assert!((exact / law.leading - 1.0).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn gap(heap: &Heap, z: f64) -> Result<Asymptote> {
    let z = check("z", z, Range::closed_open(0.0, f64::INFINITY), "")?;
    let p = heap.params();
    let decay = (-z / heap.thickness()).exp();
    Ok(Asymptote {
        leading: p.delta() * p.phi_max / p.phi_m * decay,
        correction: -p.delta() / p.phi_m,
        small: decay,
        order: 1.0,
    })
}
