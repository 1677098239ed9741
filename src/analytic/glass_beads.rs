//! Glass-bead data laws on a rough incline: Pouliquen's h_stop(θ) and flow rule
//! (Pouliquen, Phys. Fluids 11, 542 (1999); the fit of Forterre & Pouliquen,
//! J. Fluid Mech. 486, 21 (2003), whose values Jop, Forterre & Pouliquen (2006) took for
//! μ(I)).
//!
//! # Why
//!
//! Measurements to set the paper's model and μ(I) beside. These are the
//! published empirical fits, not a model: lengths in grain diameters D, velocities in √(gD).
//!
//! # What
//!
//! A layer thinner than h_stop(θ) stops on a rough incline at angle θ, with
//!
//! $$ \tan\theta = \tan\theta_1 + \frac{\tan\theta_2 - \tan\theta_1}{1 + h_{\rm stop}/(A D)}
//!    \iff h_{\rm stop}(\theta) = A D\\,\frac{\tan\theta_2 - \tan\theta}{\tan\theta - \tan\theta_1}, $$
//!
//! θ1 = 20.9°, θ2 = 32.76°, A = 1.65, for θ1 < θ < θ2. A thicker layer flows with the
//! depth-averaged velocity ū of the flow rule
//!
//! $$ Fr = \frac{\bar u}{\sqrt{g h \cos\theta}} = \beta\\,\frac{h}{h_{\rm stop}(\theta)}, \qquad \beta = 0.136. $$
//!
//! # How tested
//!
//! `tests/mu_i.rs` reproduces the h_stop table of Forterre & Pouliquen's law (17.8, 8.48, 5.16, 3.46,
//! 2.43, 1.73, 1.23, 0.56 D at 22, 23, 24, 25, 26, 27, 28, 30°) to its printed digits, and
//! checks the stop angle as the inverse of h_stop.

use crate::error::{check, Range, Result};
use crate::model::mu_i::{GLASS_BEADS_THETA_1_DEGREES, GLASS_BEADS_THETA_2_DEGREES};

/// The four fitted constants of the glass-bead laws.
///
/// ```
/// use granshear::analytic::glass_beads::GlassBeads;
/// let beads = GlassBeads::default();
/// assert!((beads.h_stop(26f64.to_radians())? - 2.43).abs() < 0.005);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GlassBeads {
    /// θ1, the angle below which no layer flows (radians).
    pub theta_1: f64,
    /// θ2, the angle above which every layer accelerates (radians).
    pub theta_2: f64,
    /// A, the h_stop length scale in grain diameters.
    pub a: f64,
    /// β, the flow-rule slope.
    pub beta: f64,
}

impl Default for GlassBeads {
    /// θ1 = 20.9°, θ2 = 32.76°, A = 1.65, β = 0.136 (Forterre & Pouliquen 2003).
    fn default() -> Self {
        GlassBeads {
            theta_1: GLASS_BEADS_THETA_1_DEGREES.to_radians(),
            theta_2: GLASS_BEADS_THETA_2_DEGREES.to_radians(),
            a: 1.65,
            beta: 0.136,
        }
    }
}

impl GlassBeads {
    /// Checks 0 ≤ θ1 < θ2 < π/2, A > 0, β > 0.
    ///
    /// ```
    /// use granshear::analytic::glass_beads::GlassBeads;
    /// assert!(GlassBeads { a: 0.0, ..GlassBeads::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        let right = std::f64::consts::FRAC_PI_2;
        check("theta_2", self.theta_2, Range::open(0.0, right).as_angle(), "")?;
        check("theta_1", self.theta_1, Range::closed_open(0.0, self.theta_2).as_angle(), "[0, theta_2)")?;
        check("a", self.a, Range::open(0.0, f64::INFINITY), "")?;
        check("beta", self.beta, Range::open(0.0, f64::INFINITY), "")?;
        Ok(())
    }

    /// h_stop(θ) = A (tanθ2 − tanθ)/(tanθ − tanθ1) in grain diameters, θ1 < θ < θ2.
    ///
    /// ```
    /// use granshear::analytic::glass_beads::GlassBeads;
    /// let beads = GlassBeads::default();
    /// assert!(beads.h_stop(22f64.to_radians())? > beads.h_stop(30f64.to_radians())?);
    /// assert!(beads.h_stop(20f64.to_radians()).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn h_stop(&self, theta: f64) -> Result<f64> {
        self.validate()?;
        let range = Range::open(self.theta_1, self.theta_2).as_angle();
        check("theta", theta, range, "(theta_1, theta_2): no flow below, none stops above")?;
        let tan = theta.tan();
        Ok(self.a * (self.theta_2.tan() - tan) / (tan - self.theta_1.tan()))
    }

    /// θ_stop(h), the angle at which a layer of thickness h > 0 stops:
    /// tanθ = tanθ1 + (tanθ2 − tanθ1)/(1 + h/A), the inverse of [`GlassBeads::h_stop`].
    ///
    /// ```
    /// use granshear::analytic::glass_beads::GlassBeads;
    /// let beads = GlassBeads::default();
    /// let theta = beads.stop_angle(5.0)?;
    /// assert!((beads.h_stop(theta)? - 5.0).abs() < 1e-13);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn stop_angle(&self, h: f64) -> Result<f64> {
        self.validate()?;
        check("h", h, Range::open(0.0, f64::INFINITY), "")?;
        let (low, high) = (self.theta_1.tan(), self.theta_2.tan());
        Ok((low + (high - low) / (1.0 + h / self.a)).atan())
    }

    /// The Froude number of the flow rule, Fr = β h/h_stop(θ), for h ≥ h_stop(θ) (thinner
    /// layers stop: the rule does not apply).
    ///
    /// ```
    /// use granshear::analytic::glass_beads::GlassBeads;
    /// let beads = GlassBeads::default();
    /// let theta = 25f64.to_radians();
    /// let h = 10.0 * beads.h_stop(theta)?;
    /// assert!((beads.froude_number(theta, h)? - 1.36).abs() < 1e-14);
    /// assert!(beads.froude_number(theta, 1.0).is_err()); // below h_stop(25°) ≈ 3.46
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn froude_number(&self, theta: f64, h: f64) -> Result<f64> {
        let h_stop = self.h_stop(theta)?;
        check(
            "h",
            h,
            Range::closed_open(h_stop, f64::INFINITY),
            "[h_stop(theta), inf): thinner layers stop",
        )?;
        Ok(self.beta * h / h_stop)
    }

    /// ū = Fr (h cosθ)^{1/2} = β (h/h_stop(θ)) (h cosθ)^{1/2}, the depth-averaged velocity
    /// of the flow rule (√(gD)), for h ≥ h_stop(θ).
    ///
    /// ```
    /// use granshear::analytic::glass_beads::GlassBeads;
    /// let beads = GlassBeads::default();
    /// let theta = 25f64.to_radians();
    /// let u = beads.mean_velocity(theta, 20.0)?;
    /// assert!((u / (20.0 * theta.cos()).sqrt() - beads.froude_number(theta, 20.0)?).abs() < 1e-15);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn mean_velocity(&self, theta: f64, h: f64) -> Result<f64> {
        Ok(self.froude_number(theta, h)? * (h * theta.cos()).sqrt())
    }
}
