//! NGF (steady Kamrin–Koval form) on a rough incline: a layer of thickness h at angle θ,
//! z the depth below the free surface, no slip at the base z = h.
//!
//! # Derivation (docs/ngf.md has it in full)
//!
//! The stresses are those of μ(I) ([`crate::analytic::mu_i::incline`]): μ = tanθ and
//! P = φ cosθ z, so ξ = ξ(tanθ) is constant and g_loc = c √z with
//! c = I_θ (φ cosθ)^{1/2}/tanθ. The fluidity solves
//!
//! $$ \xi^2 g^{\prime\prime} = g - c\sqrt z, \qquad g^{\prime}(0) = 0, \quad g(h) = 0, $$
//!
//! and γ̇ = μ g, V(z) = μ ∫_z^h g. With x = z/ξ, X = h/ξ and
//! S_s(x) = ∫_0^x sinh(x − u)√u du, variation of parameters gives
//! g = c√ξ [S_s(X) cosh x / cosh X − S_s(x)], and, with V_B(0) = ⅔ I_θ (φ cosθ)^{1/2} h^{3/2}
//! the Bagnold surface velocity,
//!
//! $$ \frac{V(0)}{I_\theta\sqrt{\phi\cos\theta}\\,\xi^{3/2}} = B_0(X)
//!    = \tfrac23 X^{3/2} - \frac{M(X) + e^{-X}E(X)}{1 + e^{-2X}}, $$
//!
//! M(X) = √X − F(√X) (F Dawson's function), E(X) = γ(3/2, X) = (√π/2) erf √X − √X e^{−X}.
//! Every term is of order one for any X: erfi and e^{X} never appear, so h/ξ = 10⁶ is as
//! easy as 1. As X → ∞, V(0)/V_B(0) = 1 − (3/2)/X + O(X^{−2}). For X ≤ 3/2 the same
//! functions are summed as power series with positive terms (the closed form would cancel
//! to O(X²) there).

use crate::analytic::mu_i::{incline::inertial_number, VelocityProfile};
use crate::error::{check, Range, Result};
use crate::model::ngf::NgfParams;
use crate::special::error_function::{dawson, erf, erfcx};
use std::f64::consts::PI;

/// Below this h/ξ the power series, above it the erfcx/Dawson form.
const SERIES_BELOW: f64 = 1.5;

/// The steady NGF layer of thickness h at angle θ on a rough incline.
///
/// ```
/// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams};
/// let flow = Incline::new(&NgfParams::default(), 25f64.to_radians(), 1e4)?;
/// let ratio = flow.surface_velocity() / flow.bagnold_surface_velocity();
/// assert!((ratio - (1.0 - 1.5 * flow.xi() / 1e4)).abs() < 1e-6);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Incline {
    params: NgfParams,
    theta: f64,
    h: f64,
    xi: f64,
    /// I_θ (φ cosθ)^{1/2} = μ c, so that V = scale ξ^{3/2} v(x, X).
    scale: f64,
}

impl Incline {
    /// atan μs < θ < atan μ2 (radians), 0 < h < ∞; the parameters validated.
    ///
    /// ```
    /// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams};
    /// let p = NgfParams::default();
    /// let err = Incline::new(&p, 20f64.to_radians(), 10.0).unwrap_err();
    /// assert!(matches!(err, granshear::Error::OutOfRange { name: "theta", .. }));
    /// assert!(Incline::new(&p, 25f64.to_radians(), 0.0).is_err());
    /// ```
    pub fn new(params: &NgfParams, theta: f64, h: f64) -> Result<Self> {
        params.validate()?;
        let inertial = inertial_number(&params.local(), theta)?;
        check("h", h, Range::open(0.0, f64::INFINITY), "")?;
        let xi = params.xi(theta.tan())?;
        let scale = inertial * (params.phi * theta.cos()).sqrt();
        Ok(Incline { params: *params, theta, h, xi, scale })
    }

    /// ξ(tanθ), the cooperativity length (D).
    pub fn xi(&self) -> f64 {
        self.xi
    }

    /// The parameters.
    pub fn params(&self) -> &NgfParams {
        &self.params
    }

    /// θ (radians).
    pub fn theta(&self) -> f64 {
        self.theta
    }

    /// h (D).
    pub fn h(&self) -> f64 {
        self.h
    }

    /// c in g_loc = c √z: I_θ (φ cosθ)^{1/2}/tanθ.
    pub fn local_coefficient(&self) -> f64 {
        self.scale / self.theta.tan()
    }

    /// V(0), the surface velocity (√(gD)): I_θ (φ cosθ)^{1/2} ξ^{3/2} B₀(h/ξ).
    ///
    /// ```
    /// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams};
    /// let p = NgfParams::default();
    /// let thin = Incline::new(&p, 25f64.to_radians(), 1e-3 * 1.0)?;
    /// assert!(thin.surface_velocity() < 1e-6 * thin.bagnold_surface_velocity()); // h ≪ ξ: nearly at rest
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn surface_velocity(&self) -> f64 {
        self.scale * self.xi.powf(1.5) * surface_bracket(self.h / self.xi)
    }

    /// μ(I)'s Bagnold surface velocity at the same θ, h: ⅔ I_θ (φ cosθ)^{1/2} h^{3/2}.
    pub fn bagnold_surface_velocity(&self) -> f64 {
        2.0 / 3.0 * self.scale * self.h.powf(1.5)
    }

    /// Q = ∫₀ʰ φ V dz = φ I_θ (φ cosθ)^{1/2} ξ^{5/2} B_Q(h/ξ) (D√(gD)).
    ///
    /// ```
    /// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams};
    /// let flow = Incline::new(&NgfParams::default(), 25f64.to_radians(), 30.0)?;
    /// assert!(flow.flux() < flow.params().phi * flow.surface_velocity() * 30.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn flux(&self) -> f64 {
        self.params.phi * self.scale * self.xi.powf(2.5) * flux_bracket(self.h / self.xi)
    }

    /// V(z), 0 ≤ z ≤ h.
    ///
    /// ```
    /// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams};
    /// let flow = Incline::new(&NgfParams::default(), 25f64.to_radians(), 30.0)?;
    /// assert_eq!(flow.velocity(30.0)?, 0.0);
    /// assert!((flow.velocity(0.0)? / flow.surface_velocity() - 1.0).abs() < 1e-14);
    /// assert!(flow.velocity(31.0).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn velocity(&self, z: f64) -> Result<f64> {
        let z = check("z", z, Range::closed(0.0, self.h), "(0 <= z <= h)")?;
        Ok(self.velocity_at(z))
    }

    fn velocity_at(&self, z: f64) -> f64 {
        if z >= self.h {
            return 0.0;
        }
        self.scale * self.xi.powf(1.5) * velocity_bracket(z / self.xi, self.h / self.xi)
    }

    /// V on `points` (≥ 2) equally spaced depths from the surface to the base.
    ///
    /// ```
    /// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams};
    /// let flow = Incline::new(&NgfParams::default(), 25f64.to_radians(), 30.0)?;
    /// assert_eq!(flow.profile(5)?.velocity.len(), 5);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn profile(&self, points: usize) -> Result<VelocityProfile> {
        check("points", points as f64, Range::at_least(2.0), "")?;
        let last = (points - 1) as f64;
        let z: Vec<f64> =
            (0..points).map(|i| if i + 1 == points { self.h } else { self.h * i as f64 / last }).collect();
        let velocity = z.iter().map(|&z| self.velocity_at(z)).collect();
        Ok(VelocityProfile { z, velocity })
    }
}

/// ⅔(X^{3/2} − x^{3/2}) as (X − x)(X + √(Xx) + x)/(√X + √x), which keeps its digits at x → X.
fn power_gap(x: f64, big: f64) -> f64 {
    let (a, b) = (big.sqrt(), x.sqrt());
    if x == 0.0 {
        return 2.0 / 3.0 * big * a;
    }
    2.0 / 3.0 * (big - x) * (big + a * b + x) / (a + b)
}

/// E(X) = γ(3/2, X) = (√π/2) erf √X − √X e^{−X}.
fn lower_gamma(x: f64) -> f64 {
    0.5 * PI.sqrt() * erf(x.sqrt()) - x.sqrt() * (-x).exp()
}

/// M(x) = e^{−x} ∫₀ˣ eᵘ √u du = √x − F(√x).
fn dawson_part(x: f64) -> f64 {
    x.sqrt() - dawson(x.sqrt())
}

/// G(x) = eˣ Γ(3/2, x) = √x + (√π/2) erfcx(√x).
fn upper_gamma_scaled(x: f64) -> f64 {
    x.sqrt() + 0.5 * PI.sqrt() * erfcx(x.sqrt())
}

/// Γ(3/2)/Γ(k + 5/2) for k ≥ 0 as 1/Π_{j=1}^{k+1}(j + 1/2).
fn gamma_ratio(k: usize) -> f64 {
    (1..=k + 1).fold(1.0, |acc, j| acc / (j as f64 + 0.5))
}

/// Σ_{m ∈ terms} y^{m+3/2} Γ(3/2)/Γ(m+5/2): S_s with m odd, T_c = S_c − ⅔y^{3/2} with m
/// even ≥ 2. All terms positive; stops below 10⁻¹⁸ of the sum.
fn kernel_series(y: f64, first: usize) -> f64 {
    let mut sum = 0.0;
    let mut m = first;
    loop {
        let term = y.powf(m as f64 + 1.5) * gamma_ratio(m);
        sum += term;
        if term <= 1e-18 * sum || m > 400 {
            return sum;
        }
        m += 2;
    }
}

/// B₀(X) = V(0)/(I_θ (φ cosθ)^{1/2} ξ^{3/2}).
pub(crate) fn surface_bracket(big: f64) -> f64 {
    if big <= SERIES_BELOW {
        // cosh X · B₀ = Σ_{n≥1} X^{2n+3/2}/(2n)! · 8n/(3(4n+3)).
        let (mut sum, mut factorial) = (0.0, 1.0);
        for n in 1..200 {
            factorial *= (2 * n - 1) as f64 * (2 * n) as f64;
            let term = big.powf(2.0 * n as f64 + 1.5) / factorial * (8 * n) as f64 / (3 * (4 * n + 3)) as f64;
            sum += term;
            if term <= 1e-18 * sum {
                break;
            }
        }
        return sum / big.cosh();
    }
    let q = 1.0 / (1.0 + (-2.0 * big).exp());
    power_gap(0.0, big) - q * (dawson_part(big) + (-big).exp() * lower_gamma(big))
}

/// B_Q(X) = Q/(φ I_θ (φ cosθ)^{1/2} ξ^{5/2}).
pub(crate) fn flux_bracket(big: f64) -> f64 {
    if big <= SERIES_BELOW {
        // cosh X · B_Q = Σ_{n≥1} X^{2n+5/2} [(8n−4)/(5(4n+3)(2n)!) + Γ(3/2)/Γ(2n+7/2)].
        let (mut sum, mut factorial) = (0.0, 1.0);
        for n in 1..200 {
            factorial *= (2 * n - 1) as f64 * (2 * n) as f64;
            let coefficient =
                (8 * n - 4) as f64 / (5 * (4 * n + 3)) as f64 / factorial + gamma_ratio(2 * n + 1);
            let term = big.powf(2.0 * n as f64 + 2.5) * coefficient;
            sum += term;
            if term <= 1e-18 * sum {
                break;
            }
        }
        return sum / big.cosh();
    }
    let q = 1.0 / (1.0 + (-2.0 * big).exp());
    let (m, e, decay) = (dawson_part(big), lower_gamma(big), (-big).exp());
    0.4 * big * big * big.sqrt() - big * q * (m + decay * e) + q * (e - decay * m)
}

/// v(x, X) = V(z)/(I_θ (φ cosθ)^{1/2} ξ^{3/2}), x = z/ξ ≤ X = h/ξ.
pub(crate) fn velocity_bracket(x: f64, big: f64) -> f64 {
    if big <= SERIES_BELOW {
        // S_s(X)(sinh X − sinh x)/cosh X − (T_c(X) − T_c(x)).
        let ss = kernel_series(big, 1);
        return ss * (big.sinh() - x.sinh()) / big.cosh() - (kernel_series(big, 2) - kernel_series(x, 2));
    }
    let q = 1.0 / (1.0 + (-2.0 * big).exp());
    let (m_big, e_big, g_big) = (dawson_part(big), lower_gamma(big), upper_gamma_scaled(big));
    let (up, down) = ((x - big).exp(), (-x - big).exp()); // e^{x−X}, e^{−x−X}
                                                          // 2v = 2P − G(x) + M(x) + G(X)e^{x−X} − 2q M(X)(1 − e^{−X} sinh x)
                                                          //      + 2q E(X) e^{−X}(cosh(X − x) − 1), with P = ⅔(X^{3/2} − x^{3/2}).
    let sinh_part = 0.5 * (up - down); // e^{−X} sinh x
    let cosh_part = 0.5 * ((-x).exp() + (x - 2.0 * big).exp()) - (-big).exp(); // e^{−X}(cosh(X−x) − 1)
    let twice = 2.0 * power_gap(x, big) - upper_gamma_scaled(x) + dawson_part(x) + g_big * up
        - 2.0 * q * m_big * (1.0 - sinh_part)
        + 2.0 * q * e_big * cosh_part;
    0.5 * twice
}
