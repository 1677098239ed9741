//! μ(I) on a rough incline: a layer of thickness h flowing down a plane at angle θ, no
//! slip at the base, z the depth below the free surface (0 ≤ z ≤ h). The Bagnold profile.
//!
//! # Derivation (grain units, D = g = ρp = 1)
//!
//! The medium has bulk density φ (ρp = 1). A steady uniform layer balances its weight:
//!
//! $$ \tau_{xz} = \phi \sin\theta\\, z, \qquad P = \tau_{zz} = \phi\cos\theta\\, z, $$
//!
//! so μ(I) = τxz/P = tanθ at every depth fixes I at
//!
//! $$ I_\theta = I_0\\,\frac{\tan\theta - \mu_s}{\mu_2 - \tan\theta}, \qquad \mu_s < \tan\theta < \mu_2. $$
//!
//! With I = γ̇ D/√(P/ρp) the shear rate is γ̇ = I_θ √P = I_θ (φ cosθ)^{1/2} z^{1/2}, and
//! integrating from the base (V(h) = 0),
//!
//! $$ V(z) = \tfrac23 I_\theta \sqrt{\phi\cos\theta}\\,\big(h^{3/2} - z^{3/2}\big), \qquad
//!    Q = \int_0^h \phi V\\,dz = \tfrac25\\,\phi\\, I_\theta \sqrt{\phi\cos\theta}\\,h^{5/2}, \qquad
//!    \bar u = \frac{Q}{\phi h} = \tfrac35 V(0). $$
//!
//! V(0) ∝ h^{3/2} and Q ∝ h^{5/2}: Bagnold's scalings. With the bulk density in the
//! definition of I instead (I = γ̇D/√(P/(φρp)), as in Basilisk, whose `bagnold_periodic.c`
//! has bulk fraction 1) every velocity would be divided by √φ; at φ = 1 they agree, so
//! Basilisk's analytic surface velocity 2.06631 √(gh) (μs = 0.38, Δμ = 0.26, I0 = 0.3,
//! α = 0.43 rad, h = 25 D) checks this module: 2.06631·5 = 10.33155 √(gD) (`tests/mu_i.rs`).

use super::{grid, VelocityProfile};
use crate::error::{check, Range, Result};
use crate::model::mu_i::MuIParams;

/// A steady μ(I) layer of thickness h on a rough incline at angle θ.
///
/// ```
/// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
/// let flow = Incline::new(&MuIParams::default(), 25f64.to_radians(), 20.0)?;
/// assert!((flow.mean_velocity() - 0.6 * flow.surface_velocity()).abs() < 1e-14);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Incline {
    params: MuIParams,
    theta: f64,
    h: f64,
    /// I_θ.
    inertial_number: f64,
    /// (2/3) I_θ (φ cosθ)^{1/2}, so that V(z) = scale (h^{3/2} − z^{3/2}).
    scale: f64,
}

/// I_θ = I0 (tanθ − μs)/(μ2 − tanθ), the uniform inertial number of a steady layer at θ;
/// needs atan μs < θ < atan μ2 (static below, accelerating above).
///
/// ```
/// use granshear::{analytic::mu_i::incline, model::mu_i::MuIParams};
/// let p = MuIParams::default();
/// let midway = (0.5 * (p.mu_s + p.mu_2)).atan(); // tanθ halfway: I_θ = I0
/// assert!((incline::inertial_number(&p, midway)? - p.i0).abs() < 1e-15);
/// assert!(incline::inertial_number(&p, 20f64.to_radians()).is_err());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn inertial_number(params: &MuIParams, theta: f64) -> Result<f64> {
    params.validate()?;
    let range = Range::open(params.mu_s.atan(), params.mu_2.atan()).as_angle();
    check("theta", theta, range, "(atan mu_s, atan mu_2): static below, accelerating above")?;
    let tan = theta.tan();
    Ok(params.inertial_number_from_distances(tan - params.mu_s, params.mu_2 - tan))
}

impl Incline {
    /// atan μs < θ < atan μ2 (radians), 0 < h < ∞.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
    /// let p = MuIParams::default();
    /// assert!(Incline::new(&p, 25f64.to_radians(), -1.0).is_err());
    /// assert!(Incline::new(&p, 35f64.to_radians(), 10.0).is_err());
    /// ```
    pub fn new(params: &MuIParams, theta: f64, h: f64) -> Result<Self> {
        let inertial_number = inertial_number(params, theta)?;
        check("h", h, Range::open(0.0, f64::INFINITY), "")?;
        let scale = 2.0 / 3.0 * inertial_number * (params.phi * theta.cos()).sqrt();
        Ok(Incline { params: *params, theta, h, inertial_number, scale })
    }

    /// I_θ, the inertial number, the same at every depth.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
    /// let flow = Incline::new(&MuIParams::default(), 25f64.to_radians(), 10.0)?;
    /// assert!(flow.inertial_number() > 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn inertial_number(&self) -> f64 {
        self.inertial_number
    }

    /// The shear rate at depth z, γ̇ = I_θ (φ cosθ z)^{1/2} (units √(g/D)).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
    /// let flow = Incline::new(&MuIParams::default(), 25f64.to_radians(), 10.0)?;
    /// assert_eq!(flow.shear_rate(0.0)?, 0.0);
    /// assert!((flow.shear_rate(4.0)? / flow.shear_rate(1.0)? - 2.0).abs() < 1e-15);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn shear_rate(&self, z: f64) -> Result<f64> {
        let z = self.check_depth(z)?;
        Ok(self.inertial_number * (self.params.phi * self.theta.cos() * z).sqrt())
    }

    /// V(z) = (2/3) I_θ (φ cosθ)^{1/2} (h^{3/2} − z^{3/2}), 0 ≤ z ≤ h. The difference of
    /// powers is taken as (h − z)(h + √(hz) + z)/(√h + √z), which keeps its digits at the
    /// base.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
    /// let flow = Incline::new(&MuIParams::default(), 25f64.to_radians(), 10.0)?;
    /// assert_eq!(flow.velocity(10.0)?, 0.0);
    /// assert_eq!(flow.velocity(0.0)?, flow.surface_velocity());
    /// assert!(flow.velocity(10.5).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn velocity(&self, z: f64) -> Result<f64> {
        let z = self.check_depth(z)?;
        Ok(self.velocity_at(z))
    }

    fn velocity_at(&self, z: f64) -> f64 {
        let (a, b) = (self.h.sqrt(), z.sqrt());
        let power_gap = if z == 0.0 { self.h * a } else { (self.h - z) * (self.h + a * b + z) / (a + b) };
        self.scale * power_gap
    }

    fn check_depth(&self, z: f64) -> Result<f64> {
        check("z", z, Range::closed(0.0, self.h), "(0 <= z <= h)")
    }

    /// V(0) = (2/3) I_θ (φ cosθ)^{1/2} h^{3/2}, the surface velocity.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
    /// let p = MuIParams::default();
    /// let (thin, thick) = (Incline::new(&p, 0.45, 4.0)?, Incline::new(&p, 0.45, 16.0)?);
    /// assert!((thick.surface_velocity() / thin.surface_velocity() - 8.0).abs() < 1e-14);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn surface_velocity(&self) -> f64 {
        self.scale * self.h * self.h.sqrt()
    }

    /// Q = ∫₀ʰ φ V dz = (2/5) φ I_θ (φ cosθ)^{1/2} h^{5/2}, the grain volume flux per unit
    /// width (D√(gD)).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
    /// let flow = Incline::new(&MuIParams::default(), 0.45, 9.0)?;
    /// assert!((flow.flux() - 0.6 * 0.6 * flow.surface_velocity() * 9.0).abs() < 1e-13);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn flux(&self) -> f64 {
        0.6 * self.params.phi * self.surface_velocity() * self.h
    }

    /// ū = Q/(φ h) = (3/5) V(0), the depth-averaged velocity.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
    /// let flow = Incline::new(&MuIParams::default(), 0.45, 9.0)?;
    /// assert!(flow.mean_velocity() < flow.surface_velocity());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn mean_velocity(&self) -> f64 {
        0.6 * self.surface_velocity()
    }

    /// V on `points` (≥ 2) equally spaced depths from the surface (z = 0) to the base (z = h).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::incline::Incline, model::mu_i::MuIParams};
    /// let flow = Incline::new(&MuIParams::default(), 0.45, 9.0)?;
    /// assert!(flow.profile(1).is_err());
    /// assert_eq!(flow.profile(5)?.velocity.len(), 5);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn profile(&self, points: usize) -> Result<VelocityProfile> {
        let z = grid(self.h, points)?;
        let velocity = z.iter().map(|&z| self.velocity_at(z)).collect();
        Ok(VelocityProfile { z, velocity })
    }
}
