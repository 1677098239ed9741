//! μ(I) in plane shear without gravity: a layer between two plates under a normal stress
//! P and a shear stress S, both uniform (grain units, D = g = ρp = 1).
//!
//! The stress ratio S/P is the same everywhere, so μ(I) = S/P fixes a uniform I and the
//! shear rate γ̇ = I √P (from I = γ̇D/√(P/ρp)):
//!
//! $$ I = I_0\\,\frac{S - \mu_s P}{\mu_2 P - S}, \qquad \dot\gamma = I\sqrt{P}. $$
//!
//! The layer is static for S ≤ μs P; for S ≥ μ2 P no inertial number carries the stress
//! (μ(I) < μ2 for every finite I), so there is no stationary state.

use crate::error::{check, Range, Result};
use crate::model::mu_i::MuIParams;

/// Plane shear of a μ(I) layer at normal stress P and shear stress S.
///
/// ```
/// use granshear::{analytic::mu_i::plane::PlaneShear, model::mu_i::MuIParams};
/// let p = MuIParams::default();
/// let shear = PlaneShear::new(&p, 0.5, 1.0)?; // S/P = 0.5, between μs and μ2
/// assert!((p.friction(shear.inertial_number())? - 0.5).abs() < 1e-15);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneShear {
    params: MuIParams,
    s: f64,
    p: f64,
}

impl PlaneShear {
    /// P > 0 and 0 ≤ S < μ2 P (beyond, the layer accelerates: no stationary state).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::plane::PlaneShear, model::mu_i::MuIParams};
    /// let e = PlaneShear::new(&MuIParams::default(), 0.7, 1.0).unwrap_err().to_string();
    /// assert!(e.contains("no stationary state"), "{e}");
    /// ```
    pub fn new(params: &MuIParams, s: f64, p: f64) -> Result<Self> {
        params.validate()?;
        check("p", p, Range::open(0.0, f64::INFINITY), "")?;
        let limit = params.mu_2 * p;
        check("s", s, Range::closed_open(0.0, limit), "[0, mu_2 P): no stationary state for S/P >= mu_2")?;
        Ok(PlaneShear { params: *params, s, p })
    }

    /// The stress ratio S/P, which μ(I) equals in a sheared layer.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::plane::PlaneShear, model::mu_i::MuIParams};
    /// assert_eq!(PlaneShear::new(&MuIParams::default(), 0.5, 2.0)?.friction(), 0.25);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn friction(&self) -> f64 {
        self.s / self.p
    }

    /// Whether the layer stays at rest: S ≤ μs P.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::plane::PlaneShear, model::mu_i::MuIParams};
    /// assert!(PlaneShear::new(&MuIParams::default(), 0.3, 1.0)?.is_static());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn is_static(&self) -> bool {
        self.s <= self.params.mu_s * self.p
    }

    /// I = I0 (S − μs P)/(μ2 P − S), 0 at rest.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::plane::PlaneShear, model::mu_i::MuIParams};
    /// let p = MuIParams::default();
    /// let midway = PlaneShear::new(&p, 0.5 * (p.mu_s + p.mu_2), 1.0)?;
    /// assert!((midway.inertial_number() - p.i0).abs() < 1e-15);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn inertial_number(&self) -> f64 {
        if self.is_static() {
            return 0.0;
        }
        let p = &self.params;
        p.inertial_number_from_distances(self.s - p.mu_s * self.p, p.mu_2 * self.p - self.s)
    }

    /// The uniform shear rate γ̇ = I √P (units √(g/D)), 0 at rest.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::plane::PlaneShear, model::mu_i::MuIParams};
    /// let p = MuIParams::default();
    /// let (a, b) = (PlaneShear::new(&p, 0.5, 1.0)?, PlaneShear::new(&p, 2.0, 4.0)?);
    /// assert!((b.shear_rate() / a.shear_rate() - 2.0).abs() < 1e-14); // same I, √P doubles
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn shear_rate(&self) -> f64 {
        self.inertial_number() * self.p.sqrt()
    }
}
