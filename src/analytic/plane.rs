//! Plane shear without gravity (section "Without gravity"): a layer of uniform
//! compaction φ0 between two plates, under a shear stress S (units ρgD).
//!
//! With τxz = S and τzz = P uniform, eqs. (tzzbis) and (txz) read
//! μT γ̇² = S − μP and μN γ̇² = P − F(φ0). At rest P0 = F(φ0) and the layer holds while
//! S ≤ μP0; beyond, mass conservation keeps φ0 and dilatancy raises the pressure.

use crate::error::{check, Range, Result};
use crate::model::{Compaction, Params};

/// Plane shear of a layer at compaction φ0 under shear stress S.
///
/// ```
/// use granshear::{Params, analytic::plane::PlaneShear};
/// let shear = PlaneShear::new(&Params::default(), 0.6, 1.0)?;
/// assert!(!shear.is_static());
/// assert!(shear.pressure() > shear.rest_pressure()); // dilatancy
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneShear {
    params: Params,
    compaction: Compaction,
    s: f64,
}

impl PlaneShear {
    /// φm < φ0 < φM and S ≥ 0.
    ///
    /// ```
    /// use granshear::{Params, analytic::plane::PlaneShear};
    /// assert!(PlaneShear::new(&Params::default(), 0.65, 1.0).is_err()); // φ0 = φM
    /// ```
    pub fn new(params: &Params, phi0: f64, s: f64) -> Result<Self> {
        params.validate()?;
        check("phi0", phi0, Range::open(params.phi_m, params.phi_max), "(phi_m, phi_max)")?;
        check("s", s, Range::at_least(0.0), "")?;
        Ok(PlaneShear { params: *params, compaction: Compaction::from_phi(params.phi_max, phi0), s })
    }

    /// P0 = F(φ0), the pressure that holds the layer at φ0 at rest.
    ///
    /// ```
    /// use granshear::{Params, analytic::plane::PlaneShear};
    /// let shear = PlaneShear::new(&Params::default(), 0.6, 0.0)?;
    /// assert!((shear.rest_pressure() - (0.15f64 / 0.05).ln()).abs() < 1e-14);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn rest_pressure(&self) -> f64 {
        self.params.contact_stress(self.compaction)
    }

    /// Whether the layer stays at rest: S ≤ μ P0.
    ///
    /// ```
    /// use granshear::{Params, analytic::plane::PlaneShear};
    /// assert!(PlaneShear::new(&Params::default(), 0.6, 0.1)?.is_static());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn is_static(&self) -> bool {
        self.excess_stress() <= 0.0
    }

    /// S − μP0, the shear stress beyond the static threshold.
    fn excess_stress(&self) -> f64 {
        self.s - self.params.mu * self.rest_pressure()
    }

    /// The uniform shear rate dV/dz (units √(g/D)); zero at rest:
    ///
    /// $$ \dot\gamma^2 = \frac{S - \mu P_0}{\mu_T(\phi_0) + \mu\\,\mu_N(\phi_0)}. $$
    ///
    /// ```
    /// use granshear::{Params, analytic::plane::PlaneShear};
    /// assert_eq!(PlaneShear::new(&Params::default(), 0.6, 0.1)?.shear_rate(), 0.0);
    /// assert!(PlaneShear::new(&Params::default(), 0.6, 2.0)?.shear_rate() > 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn shear_rate(&self) -> f64 {
        if self.is_static() {
            return 0.0;
        }
        let p = &self.params;
        // μT + μ μN = μT0 (Δ/u0)² (1 + μ μN/μT); the square root of (u0/Δ)² is exact.
        let ratio = self.compaction.gap / p.delta();
        ratio * (self.excess_stress() / (p.mu_t0 * (1.0 + p.mu * p.dilatancy))).sqrt()
    }

    /// The pressure on the plates, P0 at rest and, when sheared,
    ///
    /// $$ P(S) = P_0 + \frac{S - \mu P_0}{\mu + \mu_T/\mu_N}. $$
    ///
    /// ```
    /// use granshear::{Params, analytic::plane::PlaneShear};
    /// let shear = PlaneShear::new(&Params::default(), 0.6, 0.1)?;
    /// assert_eq!(shear.pressure(), shear.rest_pressure());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn pressure(&self) -> f64 {
        if self.is_static() {
            return self.rest_pressure();
        }
        let p = &self.params;
        self.rest_pressure() + self.excess_stress() / (p.mu + 1.0 / p.dilatancy)
    }

    /// The effective friction S/P; when sheared it equals
    /// μ + (μT/μN)(1 − F(φ0)/P), between μ and μ + μT/μN.
    ///
    /// ```
    /// use granshear::{Params, analytic::plane::PlaneShear};
    /// let f = PlaneShear::new(&Params::default(), 0.6, 50.0)?.friction();
    /// assert!(f > 0.36 && f < 0.36 + 1.0 / 4.7);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn friction(&self) -> f64 {
        self.s / self.pressure()
    }
}
