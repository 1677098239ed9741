//! The nonlocal granular fluidity (NGF) in its Kamrin–Koval form (PRL 108, 178301
//! (2012); Henann & Kamrin, PNAS 110, 6730 (2013)), as a third model beside the paper's
//! and local μ(I).
//!
//! # Why
//!
//! Neither the paper's model nor μ(I) has a size effect: no h_stop, no creep below a shear
//! band. NGF adds one length, the cooperativity length ξ(μ), over which the fluidity
//! g = γ̇/μ relaxes to its local value; its local limit is exactly the crate's μ(I).
//!
//! # What (grain units D = g = ρp = 1; docs/ngf.md derives the flows)
//!
//! - local fluidity: g_loc(μ, P) = I(μ) √P / μ, I(μ) = I0 (μ − μs)/(μ2 − μ) for
//!   μs < μ < μ2, and 0 for μ ≤ μs;
//! - cooperativity length: ξ(μ) = A √((μ2 − μ)/((μ2 − μs)|μ − μs|));
//! - steady form: ξ² g″ = g − g_loc; dynamic form (Henann & Kamrin's, written with this ξ,
//!   our extension, docs/MODEL.md): ξ² g″ + g − g²/g_loc = 0 at its steady state.
//!
//! [`NgfParams`] holds μs, μ2, I0, φ (as [`MuIParams`]) and A; [`NgfForm`] the form.
//!
//! # How tested
//!
//! The doctests below; `tests/ngf.rs` holds the flows against `tools/reference/ngf.py`.

use super::mu_i::MuIParams;
use crate::error::{check, Error, Range, Result};

/// A = 0.48, the nonlocal amplitude of glass beads (Henann & Kamrin 2013, calibrated with
/// their ξ; a starting value for the Kamrin–Koval ξ used here).
pub const DEFAULT_NGF_A: f64 = 0.48;

/// Which NGF equation a flow solves.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum NgfForm {
    /// ξ² g″ = g − g_loc (Kamrin & Koval 2012): flows for every μ > μs.
    #[default]
    Steady,
    /// The steady state of t0 ∂g/∂t = ξ² g″ + g − g²/g_loc (Henann & Kamrin's dynamic
    /// form with the Kamrin–Koval ξ): flows only above h_stop.
    Dynamic,
}

impl NgfForm {
    /// The form of a name, `steady` or `dynamic`.
    ///
    /// ```
    /// use granshear::model::ngf::NgfForm;
    /// assert_eq!(NgfForm::from_name("dynamic")?, NgfForm::Dynamic);
    /// assert!(NgfForm::from_name("fast").is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "steady" => Ok(NgfForm::Steady),
            "dynamic" => Ok(NgfForm::Dynamic),
            _ => Err(Error::InvalidInput {
                name: "ngf_form",
                reason: format!("`{name}` is not a form of NGF: steady or dynamic"),
            }),
        }
    }

    /// Its name.
    ///
    /// ```
    /// assert_eq!(granshear::model::ngf::NgfForm::Steady.name(), "steady");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            NgfForm::Steady => "steady",
            NgfForm::Dynamic => "dynamic",
        }
    }
}

/// The condition on the fluidity at a confining wall (plane shear's plates, the chute's
/// walls; the incline's rough base is always g = 0).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum NgfWall {
    /// ∂g/∂n = 0, no flux of fluidity through the wall: the natural condition of Henann &
    /// Kamrin's finite-element solutions (mpm-2d's weak form imposes no Dirichlet row).
    #[default]
    Neumann,
    /// g = 0 at the wall (Basilisk's `granular_bottom_NGF.c`).
    Dirichlet,
}

impl NgfWall {
    /// The condition of a name, `neumann` or `dirichlet`.
    ///
    /// ```
    /// use granshear::model::ngf::NgfWall;
    /// assert_eq!(NgfWall::from_name("dirichlet")?, NgfWall::Dirichlet);
    /// assert!(NgfWall::from_name("sticky").is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "neumann" => Ok(NgfWall::Neumann),
            "dirichlet" => Ok(NgfWall::Dirichlet),
            _ => Err(Error::InvalidInput {
                name: "ngf_wall",
                reason: format!(
                    "`{name}` is not a wall condition of NGF: neumann (dg/dn = 0) or dirichlet (g = 0)"
                ),
            }),
        }
    }

    /// Its name.
    ///
    /// ```
    /// assert_eq!(granshear::model::ngf::NgfWall::Neumann.name(), "neumann");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            NgfWall::Neumann => "neumann",
            NgfWall::Dirichlet => "dirichlet",
        }
    }
}

/// The parameters of NGF: the local law's μs, μ2, I0, φ and the nonlocal amplitude A.
///
/// | field | symbol | default | valid |
/// |---|---|---|---|
/// | `mu_s`, `mu_2`, `i0`, `phi` | μs, μ2, I0, φ | as [`MuIParams::default`] | as [`MuIParams::validate`] |
/// | `ngf_a` | A | 0.48 | (0, ∞) |
/// | `ngf_form` | — | steady | steady, dynamic |
/// | `ngf_wall` | — | neumann | neumann, dirichlet |
///
/// ```
/// use granshear::model::ngf::NgfParams;
/// let p = NgfParams::default();
/// assert_eq!(p.ngf_a, 0.48);
/// assert!(NgfParams { ngf_a: 0.0, ..p }.validate().unwrap_err().to_string().starts_with("ngf_a = 0"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NgfParams {
    /// μs, the static friction of the local law.
    pub mu_s: f64,
    /// μ2, the limiting friction of the local law.
    pub mu_2: f64,
    /// I0 of the local law.
    pub i0: f64,
    /// φ, the bulk solid fraction.
    pub phi: f64,
    /// A, the nonlocal amplitude.
    pub ngf_a: f64,
    /// The form solved.
    pub ngf_form: NgfForm,
    /// The condition at a confining wall (absent from older JSON: the default).
    #[serde(default)]
    pub ngf_wall: NgfWall,
}

impl Default for NgfParams {
    /// Jop et al.'s glass beads for the local law, A = 0.48, the steady form.
    fn default() -> Self {
        NgfParams::with_local(&MuIParams::default(), DEFAULT_NGF_A, NgfForm::Steady)
    }
}

impl NgfParams {
    /// NGF over the local law `local`, unvalidated (see [`NgfParams::validate`]).
    ///
    /// ```
    /// use granshear::model::{mu_i::MuIParams, ngf::{NgfForm, NgfParams}};
    /// let p = NgfParams::with_local(&MuIParams::default(), 1.0, NgfForm::Dynamic);
    /// assert_eq!(p.local(), MuIParams::default());
    /// ```
    pub fn with_local(local: &MuIParams, ngf_a: f64, ngf_form: NgfForm) -> Self {
        NgfParams {
            mu_s: local.mu_s,
            mu_2: local.mu_2,
            i0: local.i0,
            phi: local.phi,
            ngf_a,
            ngf_form,
            ngf_wall: NgfWall::default(),
        }
    }

    /// The same A, form and wall condition over the local law `local`.
    ///
    /// ```
    /// use granshear::model::{mu_i::MuIParams, ngf::{NgfParams, NgfWall}};
    /// let p = NgfParams { ngf_wall: NgfWall::Dirichlet, ..NgfParams::default() };
    /// let local = MuIParams { mu_s: 0.4, ..MuIParams::default() };
    /// assert_eq!(p.over(&local).local(), local);
    /// assert_eq!(p.over(&local).ngf_wall, NgfWall::Dirichlet);
    /// ```
    pub fn over(&self, local: &MuIParams) -> Self {
        NgfParams { ngf_wall: self.ngf_wall, ..NgfParams::with_local(local, self.ngf_a, self.ngf_form) }
    }

    /// The local law, μ(I) with the same μs, μ2, I0, φ.
    pub fn local(&self) -> MuIParams {
        MuIParams { mu_s: self.mu_s, mu_2: self.mu_2, i0: self.i0, phi: self.phi }
    }

    /// Checks the local law ([`MuIParams::validate`]) and 0 < A < ∞, naming the first
    /// offending parameter.
    ///
    /// ```
    /// use granshear::model::ngf::NgfParams;
    /// let e = NgfParams { ngf_a: -1.0, ..NgfParams::default() }.validate().unwrap_err();
    /// assert_eq!(e.to_string(), "ngf_a = -1 is outside (0, ∞)");
    /// ```
    pub fn validate(&self) -> Result<()> {
        self.local().validate()?;
        check("ngf_a", self.ngf_a, Range::open(0.0, f64::INFINITY), "")?;
        Ok(())
    }

    /// ξ(μ) = A √((μ2 − μ)/((μ2 − μs)|μ − μs|)) for μ < μ2, μ ≠ μs (∞ at μs: written so
    /// that callers use 1/ξ², [`NgfParams::inverse_xi_squared`], across μs).
    ///
    /// ```
    /// use granshear::model::ngf::NgfParams;
    /// let p = NgfParams::default();
    /// let mid = 0.5 * (p.mu_s + p.mu_2);
    /// assert!((p.xi(mid)? - p.ngf_a / (p.mu_2 - p.mu_s).sqrt()).abs() < 1e-15); // A/√(μ2 − μs)
    /// assert!(p.xi(p.mu_2).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn xi(&self, mu: f64) -> Result<f64> {
        Ok(1.0 / self.inverse_xi_squared(mu)?.sqrt())
    }

    /// 1/ξ² = (μ2 − μs)|μ − μs| / (A²(μ2 − μ)), 0 at μ = μs, for 0 ≤ μ < μ2.
    ///
    /// ```
    /// use granshear::model::ngf::NgfParams;
    /// let p = NgfParams::default();
    /// assert_eq!(p.inverse_xi_squared(p.mu_s)?, 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn inverse_xi_squared(&self, mu: f64) -> Result<f64> {
        self.validate()?;
        check("mu", mu, Range::closed_open(0.0, self.mu_2), "[0, mu_2): xi is defined below mu_2")?;
        Ok(self.inverse_xi_squared_unchecked(mu))
    }

    /// 1/ξ² without the checks, for solvers that checked μ once.
    pub(crate) fn inverse_xi_squared_unchecked(&self, mu: f64) -> f64 {
        (self.mu_2 - self.mu_s) * (mu - self.mu_s).abs() / (self.ngf_a * self.ngf_a * (self.mu_2 - mu))
    }

    /// g_loc(μ, P) = I(μ) √P/μ for μs < μ < μ2, 0 for μ ≤ μs (units √(g/D)).
    ///
    /// ```
    /// use granshear::model::ngf::NgfParams;
    /// let p = NgfParams::default();
    /// assert_eq!(p.local_fluidity(0.3, 4.0)?, 0.0);
    /// let mid = 0.5 * (p.mu_s + p.mu_2); // I = I0
    /// assert!((p.local_fluidity(mid, 4.0)? / (p.i0 * 2.0 / mid) - 1.0).abs() < 1e-14);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn local_fluidity(&self, mu: f64, pressure: f64) -> Result<f64> {
        self.validate()?;
        check("mu", mu, Range::closed_open(0.0, self.mu_2), "[0, mu_2)")?;
        check("p", pressure, Range::closed(0.0, f64::INFINITY), "")?;
        Ok(self.local_fluidity_unchecked(mu, pressure))
    }

    /// g_loc without the checks.
    pub(crate) fn local_fluidity_unchecked(&self, mu: f64, pressure: f64) -> f64 {
        if mu <= self.mu_s {
            return 0.0;
        }
        self.i0 * (mu - self.mu_s) / (self.mu_2 - mu) * pressure.sqrt() / mu
    }
}
