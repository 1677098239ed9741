//! The μ(I) rheology of Jop, Forterre & Pouliquen (Nature 441, 727 (2006)), as a second
//! model beside the paper's.
//!
//! # Why
//!
//! The paper proposes its closure (eqs. tzz, txz) as a candidate continuum description of
//! dense granular flows; the rheology most of the field now uses is the local friction
//! law μ(I). granshear solves both on the same flows so that they can be compared
//!.
//!
//! # What
//!
//! An incompressible medium at bulk fraction φ whose shear-to-normal stress ratio is a
//! function of the inertial number alone,
//!
//! $$ \mu(I) = \mu_s + \frac{\mu_2 - \mu_s}{I_0/I + 1}, \qquad
//!    I = \frac{\dot\gamma D}{\sqrt{P/\rho_p}}, $$
//!
//! with ρp the grain density. In granshear's units (D = g = ρp = 1, docs/MODEL.md) I = γ̇/√P,
//! the same I for which the paper's eq. (tzz) reads μN I² = 1 − F/P (see
//! `numeric::flows::friction_law`). The bulk fraction φ enters only through the weight of the
//! medium (bulk density φ ρp). Jop et al.'s glass-bead values are the defaults:
//! μs = tan 20.9°, μ2 = tan 32.76°, I0 = 0.279 (their Fig. 2, fitted to Pouliquen's h_stop
//! data), φ = 0.6.
//!
//! # How tested
//!
//! The doctests below; `tests/mu_i.rs` checks μ(I(μ)) = μ and I(μ(I)) = I to a few ulps
//! across the range, the edges included, and the flows built on it against
//! `tools/reference/mu_i.py` (mpmath).

use crate::error::{check, Range, Result};

/// The four numbers of the μ(I) rheology.
///
/// | field | symbol | meaning |
/// |---|---|---|
/// | `mu_s` | μs | friction at vanishing I (the static threshold) |
/// | `mu_2` | μ2 | friction as I → ∞ |
/// | `i0` | I0 | the inertial number halfway from μs to μ2 |
/// | `phi` | φ | bulk solid fraction (uniform: the rheology is incompressible) |
///
/// ```
/// use granshear::model::mu_i::MuIParams;
/// let p = MuIParams::default();
/// assert!((p.mu_s - 20.9f64.to_radians().tan()).abs() < 1e-16);
/// assert!((p.mu_2 - 32.76f64.to_radians().tan()).abs() < 1e-16);
/// assert_eq!((p.i0, p.phi), (0.279, 0.6));
/// p.validate()?;
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MuIParams {
    /// μs, the friction coefficient as I → 0.
    pub mu_s: f64,
    /// μ2, the friction coefficient as I → ∞.
    pub mu_2: f64,
    /// I0, the inertial number at which μ = (μs + μ2)/2.
    pub i0: f64,
    /// φ, the bulk solid fraction.
    pub phi: f64,
}

/// θ1 = 20.9°, the angle whose tangent is the glass beads' μs (Jop et al. 2006, from
/// Pouliquen 1999's h_stop fit).
pub const GLASS_BEADS_THETA_1_DEGREES: f64 = 20.9;
/// θ2 = 32.76°, the angle whose tangent is the glass beads' μ2.
pub const GLASS_BEADS_THETA_2_DEGREES: f64 = 32.76;

impl Default for MuIParams {
    /// Jop et al.'s glass beads: μs = tan 20.9°, μ2 = tan 32.76°, I0 = 0.279, and φ = 0.6.
    fn default() -> Self {
        MuIParams {
            mu_s: GLASS_BEADS_THETA_1_DEGREES.to_radians().tan(),
            mu_2: GLASS_BEADS_THETA_2_DEGREES.to_radians().tan(),
            i0: 0.279,
            phi: 0.6,
        }
    }
}

impl MuIParams {
    /// Builds and validates a parameter set.
    ///
    /// ```
    /// use granshear::model::mu_i::MuIParams;
    /// assert!(MuIParams::new(0.38, 0.64, 0.3, 1.0).is_ok());
    /// let e = MuIParams::new(0.7, 0.64, 0.3, 1.0).unwrap_err().to_string();
    /// assert!(e.starts_with("mu_s = 0.7 is outside [0, 0.64)"), "{e}");
    /// ```
    pub fn new(mu_s: f64, mu_2: f64, i0: f64, phi: f64) -> Result<Self> {
        let p = MuIParams { mu_s, mu_2, i0, phi };
        p.validate()?;
        Ok(p)
    }

    /// Checks 0 ≤ μs < μ2 (finite), I0 > 0, 0 < φ ≤ 1, naming the first offending one.
    ///
    /// ```
    /// use granshear::model::mu_i::MuIParams;
    /// let bad = MuIParams { phi: 1.2, ..MuIParams::default() };
    /// assert!(bad.validate().unwrap_err().to_string().starts_with("phi = 1.2 is outside (0, 1]"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        check("mu_2", self.mu_2, Range::open(0.0, f64::INFINITY), "")?;
        check("mu_s", self.mu_s, Range::closed_open(0.0, self.mu_2), "(0 <= mu_s < mu_2)")?;
        check("i0", self.i0, Range::open(0.0, f64::INFINITY), "")?;
        check("phi", self.phi, Range { low_open: true, ..Range::closed(0.0, 1.0) }, "")?;
        Ok(())
    }

    /// Δμ = μ2 − μs.
    ///
    /// ```
    /// let p = granshear::model::mu_i::MuIParams::new(0.38, 0.64, 0.3, 1.0)?;
    /// assert!((p.friction_span() - 0.26).abs() < 1e-15);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn friction_span(&self) -> f64 {
        self.mu_2 - self.mu_s
    }

    /// μ(I) = μs + (μ2 − μs) I/(I0 + I) for I ≥ 0 (μs at I = 0, μ2 at I = ∞).
    ///
    /// ```
    /// let p = granshear::model::mu_i::MuIParams::default();
    /// assert_eq!(p.friction(0.0)?, p.mu_s);
    /// assert!((p.friction(p.i0)? - 0.5 * (p.mu_s + p.mu_2)).abs() < 1e-16);
    /// assert_eq!(p.friction(f64::INFINITY)?, p.mu_2);
    /// assert!(p.friction(-1.0).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn friction(&self, inertial_number: f64) -> Result<f64> {
        self.validate()?;
        let i = check("inertial_number", inertial_number, Range::closed(0.0, f64::INFINITY), "")?;
        if i.is_infinite() {
            return Ok(self.mu_2);
        }
        // I/(I0 + I) from the end it is closer to keeps both limits exact.
        Ok(if i <= self.i0 {
            self.mu_s + self.friction_span() * i / (self.i0 + i)
        } else {
            self.mu_2 - self.friction_span() * self.i0 / (self.i0 + i)
        })
    }

    /// The inverse I(μ) = I0 (μ − μs)/(μ2 − μ) for μs ≤ μ < μ2, written with the two
    /// distances (μ − μs) and (μ2 − μ) so that both ends keep their digits.
    ///
    /// ```
    /// let p = granshear::model::mu_i::MuIParams::default();
    /// let i = p.inertial_number(0.5 * (p.mu_s + p.mu_2))?;
    /// assert!((i - p.i0).abs() < 1e-15);
    /// assert_eq!(p.inertial_number(p.mu_s)?, 0.0);
    /// assert!(p.inertial_number(p.mu_2).is_err()); // no finite I reaches μ2
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn inertial_number(&self, mu: f64) -> Result<f64> {
        self.validate()?;
        check("mu", mu, Range::closed_open(self.mu_s, self.mu_2), "[mu_s, mu_2)")?;
        Ok(self.inertial_number_from_distances(mu - self.mu_s, self.mu_2 - mu))
    }

    /// I = I0 (μ − μs)/(μ2 − μ) from the two distances, as the flows compute them.
    pub(crate) fn inertial_number_from_distances(&self, above_static: f64, below_limit: f64) -> f64 {
        self.i0 * above_static / below_limit
    }
}
