use crate::error::{check, Range, Result};
use serde::{Deserialize, Serialize};

/// The parameters of the paper's closure (eq. eq:FmuT), dimensionless (D = g = ρ = 1).
///
/// | field | symbol | meaning |
/// |---|---|---|
/// | `phi_m` | φm | loosest compaction with a contact network (F(φm) = 0) |
/// | `phi_max` | φM | random close packing (F, μT → ∞) |
/// | `f0` | F0 | scale of the contact stress F(φ) = F0 ln(Δ/(φM − φ)) |
/// | `mu_t0` | μT0 | scale of the Bagnold shear coefficient μT = μT0 (Δ/(φM − φ))² |
/// | `mu` | μ | Coulomb friction coefficient |
/// | `dilatancy` | μN/μT | Reynolds dilatancy ratio |
///
/// A `Params` obtained from [`Params::new`] is valid: 0 < φm < φM < 1, F0 > 0, μT0 > 0,
/// μ ≥ 0, μN/μT > 0, all finite. The fields are public for reading and for building test
/// cases; every flow re-checks them with [`Params::validate`] (a handful of comparisons),
/// so a hand-built invalid `Params` is caught, never silently used.
///
/// ```
/// use granshear::Params;
/// let p = Params::default();
/// assert_eq!((p.phi_m, p.phi_max), (0.5, 0.65));
/// assert!((p.delta() - 0.15).abs() < 1e-15);
/// assert!(Params::new(0.7, 0.6, 1.0, 1.0, 0.36, 4.7).is_err()); // φm ≥ φM
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// φm, the compaction at the free surface and the lower end of the dense range.
    pub phi_m: f64,
    /// φM, random close packing.
    pub phi_max: f64,
    /// F0, the scale of the contact stress.
    pub f0: f64,
    /// μT0, the scale of the Bagnold shear coefficient.
    pub mu_t0: f64,
    /// μ, the Coulomb friction coefficient.
    pub mu: f64,
    /// μN/μT, the dilatancy ratio.
    pub dilatancy: f64,
}

impl Default for Params {
    /// The three-dimensional set of docs/MODEL.md: φm = 0.5, φM = 0.65, F0 = μT0 = 1, μ = 0.36,
    /// μN/μT = 4.7 (the values of the paper's Fig. 4).
    fn default() -> Self {
        Params { phi_m: 0.5, phi_max: 0.65, f0: 1.0, mu_t0: 1.0, mu: 0.36, dilatancy: 4.7 }
    }
}

impl Params {
    /// Builds and validates a parameter set.
    ///
    /// ```
    /// use granshear::Params;
    /// let p = Params::new(0.7, 0.8, 1.0, 1.0, 0.36, 4.7)?;
    /// assert_eq!(p, Params::two_d());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn new(phi_m: f64, phi_max: f64, f0: f64, mu_t0: f64, mu: f64, dilatancy: f64) -> Result<Self> {
        let p = Params { phi_m, phi_max, f0, mu_t0, mu, dilatancy };
        p.validate()?;
        Ok(p)
    }

    /// The two-dimensional set of docs/MODEL.md: φm = 0.70, φM = 0.80, the rest as the default.
    ///
    /// ```
    /// assert_eq!(granshear::Params::two_d().phi_max, 0.8);
    /// ```
    pub fn two_d() -> Self {
        Params { phi_m: 0.7, phi_max: 0.8, ..Params::default() }
    }

    /// Checks 0 < φm < φM < 1, F0 > 0, μT0 > 0, μ ≥ 0, μN/μT > 0 (all finite), naming the
    /// first offending parameter.
    ///
    /// ```
    /// use granshear::Params;
    /// let bad = Params { mu: -0.1, ..Params::default() };
    /// assert!(bad.validate().unwrap_err().to_string().starts_with("mu = -0.1"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        check("phi_max", self.phi_max, Range::open(0.0, 1.0), "")?;
        check("phi_m", self.phi_m, Range::open(0.0, self.phi_max), "(0, phi_max)")?;
        check("f0", self.f0, Range::open(0.0, f64::INFINITY), "")?;
        check("mu_t0", self.mu_t0, Range::open(0.0, f64::INFINITY), "")?;
        check("mu", self.mu, Range::at_least(0.0), "")?;
        check("dilatancy", self.dilatancy, Range::open(0.0, f64::INFINITY), "")?;
        Ok(())
    }

    /// Δ = φM − φm, the width of the dense range.
    ///
    /// ```
    /// assert!((granshear::Params::two_d().delta() - 0.1).abs() < 1e-15);
    /// ```
    pub fn delta(&self) -> f64 {
        self.phi_max - self.phi_m
    }

    /// The paper's closure's F(φ) = F0 ln(Δ/u) at distance u = φM − φ from close packing
    /// (eq. eq:FmuT), computed from u so that it keeps its digits as φ → φM.
    ///
    /// ```
    /// let p = granshear::Params::default();
    /// assert_eq!(p.contact_stress_at_gap(p.delta()), 0.0); // F(φm) = 0
    /// ```
    pub fn contact_stress_at_gap(&self, gap: f64) -> f64 {
        self.f0 * (self.delta() / gap).ln()
    }

    /// The paper's closure's F(φ) = F0 ln(Δ/u) (eq. eq:FmuT) at a compaction, from the end
    /// of the dense range it is closer to: F0 ln(Δ/u) near φM, and
    /// −F0 ln(1 − (φ − φm)/Δ) near φm, where ln(Δ/u) would sit next to ln 1 and lose digits.
    ///
    /// ```
    /// use granshear::{Params, model::Compaction};
    /// let p = Params::default();
    /// let c = Compaction::from_phi(p.phi_max, 0.5 + 1e-12);
    /// let leading = (c.phi - 0.5) / 0.15; // F ≈ F0 (φ − φm)/Δ just above φm
    /// assert!((p.contact_stress(c) / leading - 1.0).abs() < 1e-11);
    /// ```
    pub fn contact_stress(&self, c: crate::model::Compaction) -> f64 {
        let delta = self.delta();
        if c.gap < 0.5 * delta {
            self.f0 * (delta / c.gap).ln()
        } else {
            -self.f0 * (-(c.phi - self.phi_m) / delta).ln_1p()
        }
    }

    /// The gap u = φM − φ at which the paper's F reaches `stress`: u = Δ e^{−F/F0}.
    /// The inverse of [`Params::contact_stress_at_gap`].
    ///
    /// ```
    /// let p = granshear::Params::default();
    /// let u = p.gap_at_contact_stress(2.0);
    /// assert!((p.contact_stress_at_gap(u) - 2.0).abs() < 1e-14);
    /// ```
    pub fn gap_at_contact_stress(&self, stress: f64) -> f64 {
        self.delta() * (-stress / self.f0).exp()
    }
}
