//! The vertical chute for any closure (section "Vertical chute flows").
//!
//! τzz = P and τxz = ∫₀ᶻ φ dξ. The plug, where τxz ≤ μ(φ*)P, has F(φ*) = P and ends at
//! z* = μ(φ*) P/φ*. In the shear layer eqs. (tzzbis) and (txz) give μN V′² = P − F(φ) and
//! τxz = J(φ) = μ(φ)P + (P − F(φ))/(μN/μT)(φ); dτxz/dz = φ then gives eq. (denschute),
//! dz = −J′(φ) dφ/φ, and eq. (velochute) integrates to
//!
//! $$ z_w - z^{\ast} = \int_{\phi_w}^{\phi^{\ast}} \frac{-J^{\prime}}{\phi} d\phi, \qquad
//!    V_{plug} - V_w = \int_{\phi_w}^{\phi^{\ast}} \left(\frac{P - F}{\mu_N}\right)^{1/2} \frac{-J^{\prime}}{\phi} d\phi, $$
//!
//! with −J′ = F′/(μN/μT) + (P − F)(μN/μT)′/(μN/μT)² − μ′P.

use super::profile::Profile;
use crate::error::{check, Error, Range, Result};
use crate::model::{Closure, Compaction};
use crate::numeric::cumulative::Cumulative;
use crate::numeric::ode::{Dop853, State};
use crate::numeric::quad::{Integral, TanhSinh};
use crate::numeric::roots::{expand_bracket, Brent};

/// ln u* below which [`ChuteSolver::new`] refuses P (see there).
const LOG_GAP_FLOOR: f64 = -680.0;

/// A vertical chute under pressure P for a closure, with its plug solved.
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::chute::ChuteSolver};
/// let closure = PaperClosure::new(Params::default())?;
/// let chute = ChuteSolver::new(&closure, 3.0)?;
/// let jump = chute.velocity_jump(0.55)?;
/// assert!(jump.converged && jump.value > 0.0);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct ChuteSolver<'c, C: Closure + ?Sized> {
    closure: &'c C,
    pressure: f64,
    plug: Compaction,
    /// An estimate of the absolute error of u*: the root's bracket and the rounding of
    /// F(u*) = P, δu* ≈ 4εP/F′(u*).
    plug_gap_error: f64,
    /// The quadrature rule of the layer integrals.
    pub quadrature: TanhSinh,
    /// The integrator of eq. (denschute) across the layer.
    pub ode: Dop853,
    /// The running integral of V along a profile.
    pub cumulative: Cumulative,
}

impl<'c, C: Closure + ?Sized> ChuteSolver<'c, C> {
    /// Solves F(φ*) = P for the plug (Brent on ln u, so that u* keeps its digits however
    /// close φ* is to φM). P > 0.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::chute::ChuteSolver};
    /// let p = Params::default();
    /// let closure = PaperClosure::new(p)?;
    /// let chute = ChuteSolver::new(&closure, 30.0)?;
    /// let exact = p.gap_at_contact_stress(30.0);
    /// assert!(((chute.plug().gap - exact) / exact).abs() < 1e-14);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn new(closure: &'c C, pressure: f64) -> Result<Self> {
        check("p", pressure, Range::positive_from(0.0), "")?;
        let delta = closure.phi_max() - closure.phi_m();
        let excess = |log_gap: f64| closure.contact_stress(closure.at_gap(log_gap.exp())) - pressure;
        // F(φm) = 0 < P; F grows without bound as u → 0: step ln u down until F > P.
        let (a, b) = expand_bracket(excess, delta.ln(), -1.0, 2.0, 64)?;
        let root = Brent::default().find(excess, a, b)?;
        // Deeper than u* = e^{-680} the layer integrands (F′ ~ 1/u, μT ~ 1/u²) leave the
        // doubles: refuse P there, naming the reachable range.
        if root.value < LOG_GAP_FLOOR {
            let top = closure.contact_stress_at_log_gap(LOG_GAP_FLOOR);
            return Err(Error::out_of_range(
                "p",
                pressure,
                Range::open(0.0, top),
                "(the general path needs u* = phi_M - phi* above e^-680)",
            ));
        }
        let plug = closure.at_gap(root.value.exp());
        // F evaluated near φm goes through φ − φm, which carries φ's rounding, an ulp of
        // φM: in a narrow dense range (Δ ≪ φM) that, not F's own rounding, limits u*.
        // A closure singular at φM computes F from the gap there (the paper's does below
        // u = Δ/2), so the ulp of φ counts only in proportion to u*/(Δ/2): as an absolute
        // 2εφM it made the estimate of P/F0 = 100 layers 1e28 (F′(u*) times it).
        let via_phi = (2.0 * plug.gap / delta).min(1.0);
        let rounding = 4.0 * f64::EPSILON * pressure.max(1.0) / closure.contact_stress_slope(plug)
            + 2.0 * f64::EPSILON * closure.phi_max() * via_phi;
        let plug_gap_error = plug.gap * root.error_estimate.abs() + rounding;
        let quadrature = TanhSinh { rel_tol: 1e-14, ..TanhSinh::default() };
        let ode = Dop853 { rtol: 1e-13, atol: 1e-15, ..Dop853::default() };
        let cumulative = Cumulative::default();
        Ok(ChuteSolver { closure, pressure, plug, plug_gap_error, quadrature, ode, cumulative })
    }

    /// The closure.
    pub fn closure(&self) -> &C {
        self.closure
    }

    /// The wall pressure P.
    pub fn pressure(&self) -> f64 {
        self.pressure
    }

    /// The plug compaction φ*.
    pub fn plug(&self) -> Compaction {
        self.plug
    }

    /// An estimate of the absolute error of φ* (equal to that of u* = φM − φ*): Brent's
    /// bracket and the rounding of P, plus an ulp of φM for φ = φM − u.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::chute::ChuteSolver};
    /// let p = Params::default();
    /// let closure = PaperClosure::new(p)?;
    /// let chute = ChuteSolver::new(&closure, 3.0)?;
    /// let exact = p.phi_max - p.gap_at_contact_stress(3.0);
    /// assert!((chute.plug().phi - exact).abs() <= chute.plug_error());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn plug_error(&self) -> f64 {
        self.plug_gap_error + 2.0 * f64::EPSILON * self.closure.phi_max()
    }

    /// z* = μ(φ*) P/φ*.
    pub fn plug_half_width(&self) -> f64 {
        self.closure.friction(self.plug) * self.pressure / self.plug.phi
    }

    /// −J′(φ), the depth per unit compaction times φ.
    fn layer_slope(&self, c: Compaction) -> f64 {
        let cl = self.closure;
        let ratio = cl.dilatancy(c);
        let relief = self.pressure - cl.contact_stress(c);
        cl.contact_stress_slope(c) / ratio + relief * cl.dilatancy_slope(c) / (ratio * ratio)
            - cl.friction_slope(c) * self.pressure
    }

    /// |V′| = ((P − F)/μN)^{1/2} (eq. velochute); F ≤ P up to rounding at the plug edge.
    fn shear_rate(&self, c: Compaction) -> f64 {
        let cl = self.closure;
        let normal = cl.normal_coefficient(c);
        if normal.is_finite() {
            ((self.pressure - cl.contact_stress(c)) / normal).max(0.0).sqrt()
        } else {
            // μN = (μN/μT) μT overflows below u ≈ 1e-154 for the paper's closure; μT^{−1/2}
            // does not.
            ((self.pressure - cl.contact_stress(c)) / cl.dilatancy(c)).max(0.0).sqrt() * cl.shear_mobility(c)
        }
    }

    pub(crate) fn check_wall(&self, phi_w: f64) -> Result<Compaction> {
        let wall = Compaction::from_phi(self.closure.phi_max(), phi_w);
        if !(phi_w > self.closure.phi_m() && wall.gap > self.plug.gap) {
            let range = Range::open(self.closure.phi_m(), self.plug.phi);
            return Err(Error::out_of_range("phi_w", phi_w, range, "(phi_m, phi_star)"));
        }
        Ok(wall)
    }

    fn integrate_gap(&self, f: impl Fn(Compaction) -> f64, u_low: f64, u_high: f64) -> Integral {
        super::running::integrate_over_gap(&self.quadrature, self.closure.phi_max(), f, u_low, u_high)
    }

    /// zw − z* = ∫_{φw}^{φ*} −J′ dφ/φ, the shear-layer width. φm < φw < φ*.
    pub fn layer_width(&self, phi_w: f64) -> Result<Integral> {
        self.layer_integral(phi_w, |c| self.layer_slope(c) / c.phi)
    }

    /// Vplug − Vw = ∫_{φw}^{φ*} ((P − F)/μN)^{1/2} (−J′) dφ/φ. φm < φw < φ*.
    ///
    /// The estimate adds the rounding of P − F, which cancels towards the plug: relative
    /// 4εP/(P − F(φw)) of the jump (P − F is smallest, and (P − F)^{1/2} least weighted,
    /// at the plug; for φw within 1e-7 of φ* this was the error, 6–16 times the rule's).
    pub fn velocity_jump(&self, phi_w: f64) -> Result<Integral> {
        let jump = self.layer_integral(phi_w, |c| self.shear_rate(c) * self.layer_slope(c) / c.phi)?;
        let wall = self.check_wall(phi_w)?;
        let margin = self.pressure - self.closure.contact_stress(wall);
        let cancellation = 4.0 * f64::EPSILON * self.pressure / margin * jump.value.abs();
        let cancellation = if cancellation.is_finite() { cancellation } else { 0.0 };
        Ok(Integral { error_estimate: jump.error_estimate + cancellation, ..jump })
    }

    /// ∫ from the plug edge u* to the wall u_w. The estimate adds the integrand at u*
    /// times u*'s own error: for φw close to φ* that sensitivity, not the rule, dominates;
    /// and the integrand at u_w times an ulp of φM (2ε φM), the rounding of the compaction
    /// φ = φM − u through which the integrand is computed near φm (for φw within 1e-8 of
    /// φm the error was 2–8 times the rule's estimate).
    fn layer_integral(&self, phi_w: f64, f: impl Fn(Compaction) -> f64) -> Result<Integral> {
        let wall = self.check_wall(phi_w)?;
        let wall_rounding = f(wall).abs() * 2.0 * f64::EPSILON * self.closure.phi_max();
        let edge = f(self.plug).abs() * self.plug_gap_error
            + if wall_rounding.is_finite() { wall_rounding } else { 0.0 };
        // The integrands grow like 1/u towards the plug edge; over more than e^{40} in u the
        // rule in u loses digits (P/F0 = 300: 1.5e-9; 700: 3.5 %), so integrate in ln u,
        // where u f(u) is smooth.
        let (low, high) = (self.plug.gap.ln(), wall.gap.ln());
        let integral = if high - low > 40.0 {
            let phi_max = self.closure.phi_max();
            let rule = self.quadrature.integrate(
                |t, _, _| {
                    let u = t.exp();
                    u * f(Compaction::from_gap(phi_max, u))
                },
                low,
                high,
            );
            Integral { error_estimate: rule.error_estimate + 8.0 * f64::EPSILON * rule.value.abs(), ..rule }
        } else {
            self.integrate_gap(f, self.plug.gap, wall.gap)
        };
        Ok(Integral { error_estimate: integral.error_estimate + edge, ..integral })
    }

    /// The profile from the mid-plane to the wall at `points` (≥ 2) equally spaced z, with
    /// the relative velocity (V − Vw)/(Vplug − Vw) in `velocity`: φ by DOP853 on
    /// d ln u/dz = φ/(u (−J′)) from z*, V by one running integral from the wall inwards
    /// (tanh-sinh at the wall and at the plug edge, [`Cumulative`] between).
    pub fn profile(&self, phi_w: f64, points: usize) -> Result<Profile> {
        let wall = self.check_wall(phi_w)?;
        check("points", points as f64, Range::at_least(2.0), "")?;
        let z_star = self.plug_half_width();
        let width = self.layer_width(phi_w)?;
        let z_wall = z_star + width.value;
        let z = crate::numeric::grid::uniform_grid(0.0, z_wall, points);
        let in_layer: Vec<f64> = z.iter().copied().filter(|&x| x > z_star).collect();
        let phi_max = self.closure.phi_max();
        let rate = |_z: f64, y: &State<1>| {
            let c = Compaction::from_gap(phi_max, y[0].exp());
            State::<1>::new(c.phi / (c.gap * self.layer_slope(c)))
        };
        let solution = self.ode.solve(rate, z_star, State::<1>::new(self.plug.gap.ln()), &in_layer)?;
        let mut compactions = vec![self.plug; points - in_layer.len()];
        // At zw the ODE's gap may pass u_w by its own error; the velocity pieces stop at the wall.
        compactions
            .extend(solution.y.iter().map(|y| Compaction::from_gap(phi_max, y[0].exp().min(wall.gap))));
        // V − Vw from the wall inwards; at the mid-plane it is the whole jump Vplug − Vw,
        // so no separate quadrature of the jump is needed. It starts at the exact u_w, not
        // at the ODE's u(zw), so that each V − Vw is the jump for a wall at that point.
        let inwards: Vec<f64> =
            std::iter::once(wall.gap).chain(compactions.iter().rev().map(|c| c.gap)).collect();
        let log_wall = wall.gap.ln();
        let mut log_gaps = vec![self.plug.gap.ln(); points - in_layer.len()];
        log_gaps.extend(solution.y.iter().map(|y| y[0].min(log_wall)));
        let log_inwards: Vec<f64> = std::iter::once(log_wall).chain(log_gaps.into_iter().rev()).collect();
        let (mut above_wall, spent, error) = super::running::running_integral_over_gaps(
            &self.quadrature,
            &self.cumulative,
            phi_max,
            |c| self.shear_rate(c) * self.layer_slope(c) / c.phi,
            &inwards,
            &log_inwards,
            0.0,
        );
        above_wall.remove(0);
        above_wall.reverse();
        let evaluations = width.evaluations + solution.evaluations + spent;
        let jump = above_wall[0];
        let velocity: Vec<f64> = above_wall.iter().map(|v| v / jump).collect();
        let cl = self.closure;
        let tau_xz = z
            .iter()
            .zip(&compactions)
            .map(|(&x, &c)| {
                if x <= z_star {
                    self.plug.phi * x
                } else {
                    cl.friction(c) * self.pressure + (self.pressure - cl.contact_stress(c)) / cl.dilatancy(c)
                }
            })
            .collect();
        Ok(Profile {
            phi: compactions.iter().map(|c| c.phi).collect(),
            gap: compactions.iter().map(|c| c.gap).collect(),
            z,
            velocity,
            tau_xz,
            tau_zz: vec![self.pressure; points],
            velocity_error: error / jump,
            evaluations,
            warnings: Vec::new(),
        })
    }

    /// The largest error of the paper's fit (eq. eq:fit) against the exact relative
    /// velocity, max over z of |fit − (V − Vw)/(Vplug − Vw)|, sampled at `points` equally
    /// spaced z across the shear layer; returns (error, z where it occurs). The fit uses the
    /// profile's own φ(z), so only the velocity law is compared.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::chute::ChuteSolver};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let (error, _z) = ChuteSolver::new(&closure, 3.0)?.fit_error(0.55, 401)?;
    /// assert!(error > 0.01 && error < 0.1);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn fit_error(&self, phi_w: f64, points: usize) -> Result<(f64, f64)> {
        let profile = self.profile(phi_w, points)?;
        let span = self.plug.phi - phi_w;
        let mut worst = (0.0, 0.0);
        for i in 0..points {
            let below_plug = (profile.gap[i] - self.plug.gap) / span;
            // The ODE's last gap may pass u_w by its own error; the fit is defined on [0, 1].
            let fit = 1.0 - below_plug.clamp(0.0, 1.0).powf(1.5);
            let error = (fit - profile.velocity[i]).abs();
            if error > worst.0 {
                worst = (error, profile.z[i]);
            }
        }
        Ok(worst)
    }
}
