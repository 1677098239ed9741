//! μ(I) in a vertical chute between two rough walls at x = ±W under a normal load P: the
//! plane version of Lagrée's Basilisk `bagnoldtube.c`, beside the paper's chute
//! (section "Vertical chute flows"); grain units (D = g = ρp = 1).
//!
//! # Derivation
//!
//! In a steady flow fully developed along the chute, the normal stress is the imposed load
//! P at every x (as in the paper's chute), and the walls carry the weight: with bulk
//! density φ the shear stress grows from the mid-plane as τ(x) = φ x (x ≥ 0 the distance
//! from the mid-plane; the flow is symmetric). The stress ratio μ = τ/P = φx/P is below μs
//! in the plug,
//!
//! $$ x < x^{\ast} = \frac{\mu_s P}{\phi}, $$
//!
//! and a stationary state needs φW/P < μ2, i.e. W < x_M = μ2 P/φ. In the sheared layers
//! x* < x < W, I(μ) = I0 (μ − μs)/(μ2 − μ) = I0 (x − x*)/(x_M − x) and the shear rate is
//! γ̇ = I √P. Integrating from the wall, with L = x_M − x* = (μ2 − μs) P/φ and
//! s = (x − x*)/L,
//!
//! $$ V(x) - V_w = I_0\sqrt{P}\int_x^W \frac{x^{\prime} - x^{\ast}}{x_M - x^{\prime}}\\,dx^{\prime}
//!    = I_0 \sqrt{P}\\, L\\, J(s, s_w), \qquad
//!    J(a, b) = \int_a^b \frac{\sigma}{1-\sigma} d\sigma = \ln\frac{1-a}{1-b} - (b - a), $$
//!
//! a closed form with a logarithm (I(μ) is rational in μ). The plug moves as a block at
//! V_plug − Vw = I0 √P L J(0, s_w). The plug half-width x* ∝ P: at a fixed wall state
//! (a fixed wall friction φW/P, hence a fixed wall inertial number) the sheared layer
//! W − x* = (φW/P − μs) P/φ grows in proportion to P, whereas the paper's shear layer has
//! the length L* = (μT/μN) F0/φM whatever P (eq. eq:phic). At a fixed W, x* grows with P
//! and the sheared layer W − x* shrinks, down to 0 at P = φW/μs.
//!
//! J is evaluated without cancellation: with y = (b − a)/(1 − b), J = b y − (y − ln(1+y))
//! for y ≤ 1 (y − ln(1 + y) by its series below 1/2) and J = ln(1 + y) − (b − a) above;
//! either form loses at most two bits.

use super::{grid, VelocityProfile};
use crate::error::{check, Range, Result};
use crate::model::mu_i::MuIParams;

/// A μ(I) chute of half-width W under the normal load P.
///
/// ```
/// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
/// let p = MuIParams::default();
/// let chute = Chute::new(&p, 10.0, 8.0)?; // x* = μs·10/0.6 ≈ 6.36
/// assert!((chute.plug_half_width() - p.mu_s * 10.0 / 0.6).abs() < 1e-14);
/// assert!(chute.plug_velocity() > 0.0 && chute.velocity(8.0)? == 0.0);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chute {
    params: MuIParams,
    pressure: f64,
    half_width: f64,
    /// x* = μs P/φ.
    plug_edge: f64,
    /// L = (μ2 − μs) P/φ, the distance from x* to where μ would reach μ2.
    span: f64,
}

impl Chute {
    /// P > 0 and 0 < W < μ2 P/φ (beyond, the wall friction φW/P would exceed μ2: no
    /// stationary state).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let e = Chute::new(&MuIParams::default(), 1.0, 2.0).unwrap_err().to_string();
    /// assert!(e.starts_with("half_width = 2 is outside (0, 1.07"), "{e}");
    /// ```
    pub fn new(params: &MuIParams, pressure: f64, half_width: f64) -> Result<Self> {
        params.validate()?;
        check("p", pressure, Range::open(0.0, f64::INFINITY), "")?;
        let limit = params.mu_2 * pressure / params.phi;
        check(
            "half_width",
            half_width,
            Range::open(0.0, limit),
            "(0, mu_2 P/phi): beyond, no stationary state",
        )?;
        let plug_edge = params.mu_s * pressure / params.phi;
        let span = params.friction_span() * pressure / params.phi;
        Ok(Chute { params: *params, pressure, half_width, plug_edge, span })
    }

    /// Whether the whole chute is held by the walls: W ≤ x* = μs P/φ.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// assert!(Chute::new(&MuIParams::default(), 10.0, 5.0)?.is_static());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn is_static(&self) -> bool {
        self.half_width <= self.plug_edge
    }

    /// The half-width of the plug, x* = μs P/φ (W when the whole chute is at rest).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let p = MuIParams::default();
    /// let (a, b) = (Chute::new(&p, 10.0, 8.0)?, Chute::new(&p, 11.0, 8.0)?);
    /// assert!(b.plug_half_width() > a.plug_half_width()); // the plug grows with P
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn plug_half_width(&self) -> f64 {
        self.plug_edge.min(self.half_width)
    }

    /// The width of each sheared layer, W − x* (0 when static).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let c = Chute::new(&MuIParams::default(), 10.0, 8.0)?;
    /// assert_eq!(c.shear_layer_width(), 8.0 - c.plug_half_width());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn shear_layer_width(&self) -> f64 {
        self.half_width - self.plug_half_width()
    }

    /// The inertial number at the wall, I0 (W − x*)/(x_M − W) (0 when static).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let p = MuIParams::default();
    /// let c = Chute::new(&p, 10.0, 8.0)?;
    /// assert!((p.friction(c.wall_inertial_number())? - 0.6 * 8.0 / 10.0).abs() < 1e-15);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn wall_inertial_number(&self) -> f64 {
        self.inertial_number_at(self.half_width)
    }

    fn inertial_number_at(&self, x: f64) -> f64 {
        if x <= self.plug_edge {
            return 0.0;
        }
        let above = (x - self.plug_edge) / self.span;
        self.params.inertial_number_from_distances(above, self.below_limit(x))
    }

    /// (x_M − x)/L = 1 − s, from μ2 − φx/P, which keeps its digits near x_M.
    fn below_limit(&self, x: f64) -> f64 {
        (self.params.mu_2 - self.params.phi * x / self.pressure) / self.params.friction_span()
    }

    /// The shear rate |dV/dx| = I(φ|x|/P) √P at distance |x| ≤ W from the mid-plane.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let c = Chute::new(&MuIParams::default(), 10.0, 8.0)?;
    /// assert_eq!(c.shear_rate(1.0)?, 0.0); // in the plug
    /// assert!(c.shear_rate(-7.5)? > 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn shear_rate(&self, x: f64) -> Result<f64> {
        let x = self.check_position(x)?;
        Ok(self.inertial_number_at(x) * self.pressure.sqrt())
    }

    fn check_position(&self, x: f64) -> Result<f64> {
        check("x", x, Range::closed(-self.half_width, self.half_width), "(-W <= x <= W)").map(f64::abs)
    }

    /// V(x) − Vw = I0 √P L J(s, s_w) for x* < |x| ≤ W, and the plug velocity inside.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let c = Chute::new(&MuIParams::default(), 10.0, 8.0)?;
    /// assert_eq!(c.velocity(0.0)?, c.plug_velocity());
    /// assert!(c.velocity(7.0)? < c.plug_velocity() && c.velocity(7.0)? == c.velocity(-7.0)?);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn velocity(&self, x: f64) -> Result<f64> {
        let x = self.check_position(x)?;
        Ok(self.velocity_at(x))
    }

    fn velocity_at(&self, x: f64) -> f64 {
        if self.is_static() {
            return 0.0;
        }
        let from = (x.max(self.plug_edge) - self.plug_edge) / self.span;
        let to = (self.half_width - self.plug_edge) / self.span;
        let scale = self.params.i0 * self.pressure.sqrt() * self.span;
        scale * ratio_integral(from, to, self.below_limit(self.half_width))
    }

    /// V_plug − Vw = I0 √P L J(0, s_w), the velocity of the plug relative to the walls.
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let p = MuIParams::default();
    /// assert_eq!(Chute::new(&p, 10.0, 5.0)?.plug_velocity(), 0.0); // static
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn plug_velocity(&self) -> f64 {
        self.velocity_at(0.0)
    }

    /// Q = 2 ∫₀ᵂ φ (V − Vw) dx, the grain volume flux relative to the walls (D√(gD) per
    /// unit depth of the chute). Integrating by parts, ∫₀ᵂ (V − Vw) dx = ∫ x γ̇ dx, so
    ///
    /// $$ Q = 2\phi I_0 \sqrt{P}\\,\big(L x^{\ast} J(0, s_w) + L^2 K(s_w)\big), \qquad
    ///    K(s) = \int_0^s \frac{\sigma^2}{1-\sigma} d\sigma = -\ln(1-s) - s - \frac{s^2}{2}. $$
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let c = Chute::new(&MuIParams::default(), 10.0, 8.0)?;
    /// // Between the plug moving everywhere and a plug only inside x*:
    /// let (q, v) = (c.flux(), c.plug_velocity());
    /// assert!(q < 2.0 * 0.6 * 8.0 * v && q > 2.0 * 0.6 * c.plug_half_width() * v);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn flux(&self) -> f64 {
        if self.is_static() {
            return 0.0;
        }
        let to = (self.half_width - self.plug_edge) / self.span;
        let rest = self.below_limit(self.half_width);
        let moments =
            self.plug_edge * ratio_integral(0.0, to, rest) + self.span * square_ratio_integral(to, rest);
        2.0 * self.params.phi * self.params.i0 * self.pressure.sqrt() * self.span * moments
    }

    /// V − Vw on `points` (≥ 2) equally spaced distances from the mid-plane (0) to the wall (W).
    ///
    /// ```
    /// use granshear::{analytic::mu_i::chute::Chute, model::mu_i::MuIParams};
    /// let profile = Chute::new(&MuIParams::default(), 10.0, 8.0)?.profile(9)?;
    /// assert_eq!(profile.velocity[8], 0.0);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn profile(&self, points: usize) -> Result<VelocityProfile> {
        let z = grid(self.half_width, points)?;
        let velocity = z.iter().map(|&x| self.velocity_at(x)).collect();
        Ok(VelocityProfile { z, velocity })
    }
}

/// J(a, b) = ∫ₐᵇ σ/(1 − σ) dσ for 0 ≤ a ≤ b < 1, given 1 − b exactly as `one_minus_b`.
fn ratio_integral(a: f64, b: f64, one_minus_b: f64) -> f64 {
    let width = b - a;
    let y = width / one_minus_b;
    if y <= 1.0 {
        b * y - log1p_defect(y)
    } else {
        y.ln_1p() - width
    }
}

/// y − ln(1 + y) ≥ 0 for 0 ≤ y ≤ 1, by its alternating series below 1/2, where the
/// difference would cancel.
fn log1p_defect(y: f64) -> f64 {
    if y >= 0.5 {
        return y - y.ln_1p();
    }
    // Σ_{k≥2} (−1)^k y^k / k; at y < 1/2 the 60th term is below 2^-60/60.
    let mut term = y;
    let mut sum = 0.0;
    for k in 2..=60 {
        term *= -y;
        sum -= term / f64::from(k);
        if term.abs() < 1e-18 * sum.abs() {
            break;
        }
    }
    sum
}

/// K(s) = ∫₀ˢ σ²/(1 − σ) dσ = −ln(1 − s) − s − s²/2 = Σ_{k≥3} s^k/k for 0 ≤ s < 1, given
/// 1 − s exactly as `one_minus_s`; by the series below 1/2, where the closed form cancels.
fn square_ratio_integral(s: f64, one_minus_s: f64) -> f64 {
    if s >= 0.5 {
        return -one_minus_s.ln() - s - 0.5 * s * s;
    }
    // At s < 1/2 the 60th term is below 2^-60/60.
    let mut power = s * s;
    let mut sum = 0.0;
    for k in 3..=60 {
        power *= s;
        let term = power / f64::from(k);
        sum += term;
        if term < 1e-18 * sum {
            break;
        }
    }
    sum
}
