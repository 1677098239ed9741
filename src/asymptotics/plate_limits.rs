//! The rough plate's two limits (section "Chute on rough plates").
//!
//! - h/L → 0: the Bagnold layer fills the core and Q_plate tends to eq. (qsimp). With
//!   τzz = cosθ m(z), m = ∫₀ᶻφ, and Q = m(h) Vs + ∫₀ʰ m |V′| dz (eq. qplate integrated
//!   by parts), the expansions m ≈ φm z (1 + (Δ/2φM) z/L), u/Δ ≈ 1 − (φm/φM) z/L give
//!   the first corrections: (Δ/2φM)(h/L) on the slip term and (5(3Δ − 4φm)/28φM)(h/L) on
//!   the h^{5/2} term.
//! - h → ∞ with Vs = V_heap(h) (the heap's own velocity at the plate): the core is then a
//!   piece of the heap and Q_heap − Q_plate = ∫_h^∞ φ V dz, the flux of the tail below h.
//!   With the tail law of [`super::heap_tail`], ∫_h^∞ φ V dz = (F0/K) ∫₀^{u_h} V du/u
//!   = (F0/K)(s/μT0)^{1/2}(F0/K)^{3/2}(Γ(5/2, ℓ) − ℓ Γ(3/2, ℓ))/φM, whose expansion is
//!   below. A smaller slip, Vs < V_heap(h), only lowers Q_plate.

use super::heap_tail::{log_gap_at_depth, velocity_at_log_gap};
use super::Asymptote;
use crate::analytic::heap::Heap;
use crate::analytic::plate::Plate;
use crate::error::{check, Range, Result};

/// Q_plate for h/L → 0, eq. (qsimp) with its first correction:
///
/// $$ Q_{plate} \simeq \phi_m V_s h \left(1 + \frac{\Delta}{2\phi_M}\frac{h}{L}\right)
///    + \frac25 \phi_m^{3/2}\left(\frac{s}{\mu_{T0}}\right)^{1/2} h^{5/2}
///      \left(1 + \frac{5(3\Delta - 4\phi_m)}{28\\,\phi_M}\frac{h}{L}\right), $$
///
/// ε = h/L, q = 1; `correction` is the two coefficients weighted by their terms at this h.
///
/// ```
/// use granshear::{Params, analytic::plate::Plate, asymptotics::plate_limits};
/// let plate = Plate::new(&Params::default(), 0.45, 0.01, 0.0)?;
/// let law = plate_limits::flux_thin(&plate);
/// assert_eq!(law.leading, plate.flux_small_h());
/// assert!((law.correction - 5.0 * (0.45 - 2.0) / (28.0 * 0.65)).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn flux_thin(plate: &Plate) -> Asymptote {
    let heap = plate.heap();
    let p = heap.params();
    let h = plate.thickness();
    let slip = p.phi_m * plate.slip_velocity() * h;
    let bagnold = 0.4 * p.phi_m.powf(1.5) * (heap.driving_factor() / p.mu_t0).sqrt() * h.powf(2.5);
    let slip_correction = p.delta() / (2.0 * p.phi_max);
    let bagnold_correction = 5.0 * (3.0 * p.delta() - 4.0 * p.phi_m) / (28.0 * p.phi_max);
    Asymptote {
        leading: plate.flux_small_h(),
        correction: (slip * slip_correction + bagnold * bagnold_correction) / (slip + bagnold),
        small: h / heap.thickness(),
        order: 1.0,
    }
}

/// Q_heap − Q_plate(h, Vs = V_heap(h)) for h → ∞, the flux of the heap below h:
///
/// $$ Q_{heap} - Q_{plate} \simeq \frac{F_0}{K}\left(\frac{s}{\mu_{T0}}\right)^{1/2}
///    \left(\frac{F_0}{K}\right)^{3/2}\frac{u_h\\,\ell_h^{1/2}}{\Delta\\,\phi_M}
///    \left(1 + \frac{1}{\ell_h}\right), \qquad \ell_h = \ln\frac{\Delta}{\phi_M - \phi_{heap}(h)}, $$
///
/// ε = 1/ℓ_h ≈ L/h, q = 1; computed from ℓ_h, so it underflows gracefully to 0. h > 0.
///
/// ```
/// use granshear::{Params, analytic::heap::Heap, asymptotics::plate_limits};
/// let heap = Heap::new(&Params::default(), 0.45)?;
/// let deficit = plate_limits::flux_deficit_deep(&heap, 30.0 * heap.thickness())?;
/// assert!(deficit.leading > 0.0 && deficit.leading < 1e-10 * heap.flux());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn flux_deficit_deep(heap: &Heap, h: f64) -> Result<Asymptote> {
    let h = check("h", h, Range::positive_from(0.0), "")?;
    let p = heap.params();
    let log = log_gap_at_depth(heap, h);
    let tail = velocity_at_log_gap(heap, log);
    Ok(Asymptote { leading: p.f0 / heap.dilatancy_factor() * tail.leading, correction: 1.0, ..tail })
}
