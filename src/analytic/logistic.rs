//! The logistic compaction profile shared by every flow of the paper's closure.
//!
//! With F = F0 ln(Δ/u), F′ = F0/u, and every flow's density equation takes the form
//! dφ/dz = ±φ(φM − φ)/(φM ℓ) for a length ℓ, whose solution through φ(0) = φ0 is
//!
//! $$ \phi(\zeta) = \frac{\phi_M}{1 + \left(\frac{\phi_M}{\phi_0} - 1\right) e^{-\zeta}}, \qquad \zeta = z/\ell: $$
//!
//! eq. plog (heap, ℓ = L(θ), φ0 = φm), the static and moving profiles of plane shear
//! with gravity (ℓ = L0, L) and eq. eq:phic (chute, ζ = −(z − z*)/L*).

use crate::model::Compaction;

/// The logistic profile at ζ = z/ℓ through `start` at ζ = 0, with its gap computed
/// without cancellation:
///
/// $$ u(\zeta) = \frac{\phi_M\\, a e^{-\zeta}}{1 + a e^{-\zeta}}, \qquad a = \frac{u_0}{\phi_0}. $$
///
/// ```
/// use granshear::{analytic::logistic::profile, model::Compaction};
/// let start = Compaction::from_phi(0.65, 0.5);
/// assert_eq!(profile(0.65, start, 0.0).phi, 0.5);
/// assert!(profile(0.65, start, 40.0).gap < 1e-17);
/// ```
pub fn profile(phi_max: f64, start: Compaction, zeta: f64) -> Compaction {
    let ae = start.gap / start.phi * (-zeta).exp();
    Compaction { phi: phi_max / (1.0 + ae), gap: phi_max * ae / (1.0 + ae) }
}

/// The reduced compaction (φ(ζ) − φ0)/(φM − φ0) of the same profile,
///
/// $$ \frac{\phi - \phi_0}{\phi_M - \phi_0} = \frac{1 - e^{-\zeta}}{1 + a e^{-\zeta}}, $$
///
/// with 1 − e^{−ζ} taken by `exp_m1` so that it keeps its digits for small ζ.
///
/// ```
/// use granshear::{analytic::logistic::reduced, model::Compaction};
/// let start = Compaction::from_phi(0.65, 0.5);
/// let exact = -(-1e-10f64).exp_m1() / (1.0 + 0.3 * (-1e-10f64).exp());
/// assert!((reduced(start, 1e-10) / exact - 1.0).abs() < 1e-15);
/// ```
pub fn reduced(start: Compaction, zeta: f64) -> f64 {
    let e = (-zeta).exp();
    -(-zeta).exp_m1() / (1.0 + start.gap / start.phi * e)
}

/// 1 − q^{3/2} for q ∈ [0, 1], the form of both of the paper's velocity fits (eqs. vsimpl,
/// eq:fit), given q and its complement 1 − q each computed without cancellation. Near
/// q = 1 the fit is small and 1 − q^{3/2} = −expm1(3/2 · ln1p(−(1 − q))) keeps its digits.
///
/// ```
/// use granshear::analytic::logistic::one_minus_three_halves_power;
/// assert_eq!(one_minus_three_halves_power(0.25, 0.75), 1.0 - 0.125);
/// let tiny = 1e-20;
/// assert!((one_minus_three_halves_power(1.0, tiny) - 1.5e-20).abs() < 1e-35);
/// ```
pub fn one_minus_three_halves_power(q: f64, complement: f64) -> f64 {
    if q < 0.5 {
        1.0 - q.powf(1.5)
    } else {
        -(1.5 * (-complement).ln_1p()).exp_m1()
    }
}
