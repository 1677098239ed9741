//! The heap near its free surface: the Bagnold-like layer z/L ≲ 0.2 of section
//! "Comparison… Heap flow", where V(0) − V(z) grows as z^{3/2}.
//!
//! Exactly, τzz = cosθ ∫₀ᶻ φ, so eq. (velo) reads V′² = (s/μT0)(u/Δ)² m(z) with
//! m = ∫₀ᶻ φ dz′ and u = φM − φ. Near the surface φ ≈ φm, m ≈ φm z (1 + (Δ/2φM) z/L)
//! and u/Δ ≈ 1 − (φm/φM) z/L (eq. plog), so
//!
//! $$ V(0) - V(z) = \frac23 \left(\frac{s\\,\phi_m}{\mu_{T0}}\right)^{1/2} z^{3/2}
//!    \left(1 + \frac{3(\Delta - 4\phi_m)}{20\\,\phi_M}\frac{z}{L} + O(z^2/L^2)\right). $$
//!
//! F0 and K drop out of the leading term: the layer is pure Bagnold (φ ≈ φm, μT ≈ μT0).

use super::Asymptote;
use crate::analytic::heap::Heap;
use crate::error::{check, Range, Result};

/// The velocity lost from the free surface to depth z, V(0) − V(z), near the surface
/// (eqs. velo, plog):
///
/// $$ V(0) - V(z) \simeq \frac23 \left(\frac{s\\,\phi_m}{\mu_{T0}}\right)^{1/2} z^{3/2}
///    \left(1 + \frac{3(\Delta - 4\phi_m)}{20\\,\phi_M}\\,\frac{z}{L}\right), $$
///
/// with ε = z/L(θ), q = 1. z ≥ 0.
///
/// ```
/// use granshear::{Params, analytic::heap::Heap, asymptotics::heap_surface};
/// let heap = Heap::new(&Params::default(), 0.45)?;
/// let law = heap_surface::velocity_loss(&heap, 1e-3)?;
/// let s = heap.driving_factor();
/// assert!((law.leading - 2.0 / 3.0 * (0.5 * s).sqrt() * 1e-3f64.powf(1.5)).abs() < 1e-18);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn velocity_loss(heap: &Heap, z: f64) -> Result<Asymptote> {
    let z = check("z", z, Range::closed_open(0.0, f64::INFINITY), "")?;
    let p = heap.params();
    let leading = 2.0 / 3.0 * (heap.driving_factor() * p.phi_m / p.mu_t0).sqrt() * z.powf(1.5);
    Ok(Asymptote {
        leading,
        correction: 3.0 * (p.delta() - 4.0 * p.phi_m) / (20.0 * p.phi_max),
        small: z / heap.thickness(),
        order: 1.0,
    })
}
