//! Free-surface flows (heap, rough plate) for any closure, by quadrature in the gap
//! u = φM − φ and ODE integration in depth.
//!
//! With τxz = tanθ τzz, eqs. (stress), (tzz), (txz) give, for any closure,
//!
//! $$ \tau_{zz} = \cos\theta\\,G(\phi), \quad G = \frac{F}{K}, \quad
//!    K(\phi) = 1 - \frac{\mu_N}{\mu_T}(\phi)\big(\tan\theta - \mu(\phi)\big), $$
//! $$ \frac{d\phi}{dz} = \frac{\phi}{G^{\prime}(\phi)} \\;\text{(eq. dens)}, \qquad
//!    \left|\frac{dV}{dz}\right| = \left(\frac{s(\phi) F}{\mu_T K}\right)^{1/2}, \quad
//!    s = \sin\theta - \mu(\phi)\cos\theta \\;\text{(eq. velo)}. $$
//!
//! Changing variable from z to φ (dz = G′ dφ/φ) turns every heap quantity into an
//! integral over the dense range: V(z) = ∫_{φ(z)}^{φM} |V′| G′ dφ/φ (eq. vprof without
//! the normalisation), V(0) (eq. vheap), and, integrating Q = ∫φV dz by parts with
//! ∫₀ᶻφ = G, Q = ∫ G |V′| G′ dφ/φ (eq. qheap). For the paper's closure these reduce to the
//! closed forms of [`crate::analytic::heap`]; here they hold for any μ(φ), μN/μT(φ).
//! The integrands have a logarithmic singularity at φM and a square-root zero at φm,
//! which [`TanhSinh`] integrates to full precision from the exact gap.

use super::profile::Profile;
use crate::error::{check, Error, Range, Result};
use crate::model::{Closure, Compaction};
use crate::numeric::cumulative::Cumulative;
use crate::numeric::ode::{Dop853, State};

/// The factor on DOP853's summed local error estimate of ln u taken as its global error
/// (see `compactions_with_log_errors`).
const ODE_ERROR_SAFETY: f64 = 4.0;
use crate::numeric::quad::{Integral, TanhSinh};
use crate::numeric::roots::Brent;
use crate::special::double_double::{tan as tan_dd, DoubleDouble};

/// Below this ln u (u ≈ 9.9e-305) the gap is too small for u·F′ and F′/u to be formed
/// from u itself (F′ = F0/u overflows once u < F0/f64::MAX, and u underflows to 0 at
/// ln u ≈ −745), so the depth ODE, the weight G = F/K and the slip term take F and u F′ from
/// ln u ([`Closure::contact_stress_at_log_gap`], [`Closure::contact_stress_log_slope`]),
/// and a heap velocity, V(u) ≤ V(e^{−700}) ≈ 1e-304, is given as 0 with that bound.
const LOG_GAP_DEEP: f64 = -700.0;

/// Below this ln u the depth ODE's rate is constant to the last bit (see
/// [`FreeSurface::compactions`]), so ln u is continued as a line in z.
const LOG_GAP_LINEAR: f64 = -800.0;

/// Compactions found at requested depths, with the ODE's error estimate of each gap.
#[derive(Debug, Clone, PartialEq)]
pub struct Compactions {
    /// φ and u at each depth.
    pub points: Vec<Compaction>,
    /// An estimate of the absolute error of each u.
    pub gap_errors: Vec<f64>,
    /// ln u at each depth, the ODE's own state.
    pub log_gaps: Vec<f64>,
    /// Closure evaluations spent.
    pub evaluations: u32,
}

/// A free-surface flow at angle θ for a closure.
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::free_surface::FreeSurface};
/// let closure = PaperClosure::new(Params::default())?;
/// let flow = FreeSurface::new(&closure, 0.45)?;
/// let v0 = flow.surface_velocity();
/// assert!(v0.converged && v0.value > 0.0);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct FreeSurface<'c, C: Closure + ?Sized> {
    closure: &'c C,
    theta: f64,
    tan_theta: DoubleDouble,
    cos_theta: f64,
    /// The quadrature rule for every integral over the dense range.
    pub quadrature: TanhSinh,
    /// The integrator of eq. (dens) in depth.
    pub ode: Dop853,
    /// The running integral of V along a profile.
    pub cumulative: Cumulative,
    /// (tanθ − μ, 1/K) once for all nodes when the closure's μ and μN/μT are constant.
    constant_factors: Option<(f64, f64)>,
}

impl<'c, C: Closure + ?Sized> FreeSurface<'c, C> {
    /// The flow at θ (radians), which must lie where every compaction flows:
    /// sup μ < tanθ < inf(μ + μT/μN) ([`Closure::free_surface_tan_range`]).
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::free_surface::FreeSurface};
    /// let closure = PaperClosure::new(Params::default())?;
    /// assert!(FreeSurface::new(&closure, 0.6).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn new(closure: &'c C, theta: f64) -> Result<Self> {
        let (tan_low, tan_high) = closure.free_surface_tan_range();
        crate::analytic::heap::check_friction_below_vertical(tan_low)?;
        if tan_low.partial_cmp(&tan_high) != Some(std::cmp::Ordering::Less) {
            return Err(Error::NoSolution(format!(
                "no angle flows: sup mu(phi) = {tan_low} is not below inf(mu + muT/muN)(phi) = {tan_high} \
                 (mu_loose and mu_dense must differ by less than muT/muN)"
            )));
        }
        let range = Range::open(tan_low.atan(), tan_high.atan()).as_angle();
        let out = || Error::out_of_range("theta", theta, range, "(theta_min, theta_max)");
        check("theta", theta, Range::open(0.0, std::f64::consts::FRAC_PI_2), "").map_err(|_| out())?;
        let tan_theta = tan_dd(theta);
        let above = (tan_theta - DoubleDouble::from(tan_low)).to_f64();
        let below = (DoubleDouble::from(tan_high) - tan_theta).to_f64();
        if !(above > 0.0 && below > 0.0) {
            return Err(out());
        }
        let quadrature = TanhSinh { rel_tol: 1e-14, ..TanhSinh::default() };
        // ln u is integrated over many thicknesses; its absolute error is u's relative one,
        // and V's relative error follows it: at rtol 1e-13 V(z) misses the mpmath profiles
        // by up to 9.8e-13, at 3e-14 by 4.3e-13 for 1.2× the steps.
        let ode = Dop853 { rtol: 3e-14, atol: 1e-15, ..Dop853::default() };
        let mut flow = FreeSurface {
            closure,
            theta,
            tan_theta,
            cos_theta: theta.cos(),
            quadrature,
            ode,
            cumulative: Cumulative::default(),
            constant_factors: None,
        };
        flow.constant_factors = closure.constant_friction_and_dilatancy().map(|(mu, ratio)| {
            ((tan_theta - DoubleDouble::from(mu)).to_f64(), 1.0 / flow.dilatancy_factor_of(mu, ratio))
        });
        Ok(flow)
    }

    /// The closure.
    pub fn closure(&self) -> &C {
        self.closure
    }

    /// tanθ − μ(φ), exact to full relative precision for constant μ.
    #[inline]
    fn tan_excess(&self, c: Compaction) -> f64 {
        (self.tan_theta - DoubleDouble::from(self.closure.friction(c))).to_f64()
    }

    /// K(φ) = 1 − (μN/μT)(tanθ − μ) = (μN/μT)(μ + μT/μN − tanθ), the bracket in
    /// double-double so that K keeps its digits as θ → θmax.
    pub fn dilatancy_factor(&self, c: Compaction) -> f64 {
        self.dilatancy_factor_of(self.closure.friction(c), self.closure.dilatancy(c))
    }

    /// K from μ and μN/μT: 1/ratio to double-double, q + (1 − q ratio)/ratio with the
    /// remainder exact by fma, so that μ + μT/μN − tanθ keeps its digits.
    fn dilatancy_factor_of(&self, mu: f64, ratio: f64) -> f64 {
        let q = 1.0 / ratio;
        let tan_max = DoubleDouble::two_sum(mu, q) + (-q).mul_add(ratio, 1.0) / ratio;
        ratio * (tan_max - self.tan_theta).to_f64()
    }

    /// s(φ) = sinθ − μ cosθ = cosθ (tanθ − μ).
    pub fn driving_factor(&self, c: Compaction) -> f64 {
        self.cos_theta * self.tan_excess(c)
    }

    /// G = F/K = τzz/cosθ, the weight of grains above the depth where φ is reached.
    pub fn weight_above(&self, c: Compaction) -> f64 {
        self.closure.contact_stress(c) * self.factors(c).1
    }

    /// G′(φ) = F′/K − F K′/K², with K′ = −(μN/μT)′(tanθ − μ) + (μN/μT) μ′.
    pub fn weight_slope(&self, c: Compaction) -> f64 {
        self.node(c).weight_slope()
    }

    /// G = F/K at a compaction whose gap is e^{ln u}: from ln u where u is too small to
    /// carry F ([`LOG_GAP_DEEP`]), so that τzz = cosθ G keeps its growth at any depth.
    fn weight_at(&self, c: Compaction, log_gap: f64) -> f64 {
        if log_gap < LOG_GAP_DEEP {
            self.closure.contact_stress_at_log_gap(log_gap) * self.factors(c).1
        } else {
            self.weight_above(c)
        }
    }

    /// u G′ = (u F′ − u F K′/K)/K from ln u, finite as u → 0 while G′ itself overflows: the
    /// denominator of eq. (dens) written for ln u deep in a layer.
    fn scaled_weight_slope(&self, c: Compaction, log_gap: f64) -> f64 {
        let (_, inv_k, k_slope) = self.factors(c);
        let gap_weight = c.gap * self.closure.contact_stress_at_log_gap(log_gap);
        (self.closure.contact_stress_log_slope(log_gap) - gap_weight * k_slope * inv_k) * inv_k
    }

    /// |dV/dz| = (s F/(μT K))^{1/2} (eq. velo).
    pub fn shear_rate(&self, c: Compaction) -> f64 {
        self.node(c).shear_rate(self.cos_theta)
    }

    /// (tanθ − μ, 1/K, K′) at a compaction: once per flow when μ and μN/μT are constant,
    /// which is half of a node's cost for the paper's closure (two divisions and the
    /// double-double work of K and tanθ − μ).
    fn factors(&self, c: Compaction) -> (f64, f64, f64) {
        match self.constant_factors {
            Some((excess, inv_k)) => (excess, inv_k, 0.0),
            None => {
                let cl = self.closure;
                let (mu, ratio) = (cl.friction(c), cl.dilatancy(c));
                let excess = (self.tan_theta - DoubleDouble::from(mu)).to_f64();
                let k_slope = -cl.dilatancy_slope(c) * excess + ratio * cl.friction_slope(c);
                (excess, 1.0 / self.dilatancy_factor_of(mu, ratio), k_slope)
            }
        }
    }

    /// Every closure factor at one compaction, each evaluated once: the integrands call
    /// them at every quadrature node.
    fn node(&self, c: Compaction) -> Node {
        let cl = self.closure;
        let (excess, inv_k, k_slope) = self.factors(c);
        Node {
            phi: c.phi,
            f: cl.contact_stress(c),
            f_slope: cl.contact_stress_slope(c),
            mobility: cl.shear_mobility(c),
            excess,
            inv_k,
            k_slope,
        }
    }

    /// |V′| dz/dφ = |V′| G′/φ, the velocity gained per unit compaction.
    fn velocity_density(&self, c: Compaction) -> f64 {
        self.node(c).velocity_density(self.cos_theta)
    }

    /// ∫ f(φ) dφ over the gaps [u_low, u_high], each node's compaction built from its gap.
    fn integrate_gap(&self, f: impl Fn(Compaction) -> f64, u_low: f64, u_high: f64) -> Integral {
        super::running::integrate_over_gap(&self.quadrature, self.closure.phi_max(), f, u_low, u_high)
    }

    fn delta(&self) -> f64 {
        self.closure.phi_max() - self.closure.phi_m()
    }

    /// V_heap(0) = ∫_{φm}^{φM} |V′| G′ dφ/φ (eq. vheap for any closure).
    pub fn surface_velocity(&self) -> Integral {
        let integral = self.integrate_gap(|c| self.velocity_density(c), 0.0, self.delta());
        self.with_friction_rounding(
            integral,
            1.5,
            |node| node.velocity_density(self.cos_theta),
            0.0,
            self.delta(),
        )
    }

    /// Q_heap = ∫_{φm}^{φM} G |V′| G′ dφ/φ (eq. qheap for any closure).
    pub fn flux(&self) -> Integral {
        let integral = self.integrate_gap(|c| self.node(c).flux_density(self.cos_theta), 0.0, self.delta());
        self.with_friction_rounding(
            integral,
            2.5,
            |node| node.flux_density(self.cos_theta),
            0.0,
            self.delta(),
        )
    }

    /// Where μ(φ) is computed at each node (a closure whose μ varies), its rounding (a few
    /// ε μ) enters tanθ − μ and K = 1 − (μN/μT)(tanθ − μ), to which the integrand is
    /// ∝ (tanθ − μ)^{1/2} K^{−k}: near θmin (tanθ − μ → 0 at one end) that, not the
    /// quadrature, is the error (seen 33 times the quadrature's estimate). Added as the
    /// integral of |density| · 4ε μ (1/(2|tanθ − μ|) + k (μN/μT)/|K|) (one more
    /// quadrature, only for such closures) over the integral's own gaps [u_low, u_high].
    /// The paper's μ is an input, exact.
    fn with_friction_rounding(
        &self,
        integral: Integral,
        k_power: f64,
        density: impl Fn(&Node) -> f64,
        u_low: f64,
        u_high: f64,
    ) -> Integral {
        if self.constant_factors.is_some() {
            return integral;
        }
        let cl = self.closure;
        let sensitivity = self.integrate_gap(
            |c| {
                let node = self.node(c);
                let relative = cl.friction(c).abs()
                    * (0.5 / node.excess.abs() + k_power * cl.dilatancy(c).abs() * node.inv_k.abs());
                let term = density(&node).abs() * 4.0 * f64::EPSILON * relative;
                if term.is_finite() {
                    term
                } else {
                    0.0
                }
            },
            u_low,
            u_high,
        );
        Integral {
            error_estimate: integral.error_estimate + sensitivity.value.abs() + sensitivity.error_estimate,
            evaluations: integral.evaluations + sensitivity.evaluations,
            ..integral
        }
    }

    /// V_heap where the gap is u: ∫₀ᵘ |V′| G′ du/φ, the velocity left to lose below.
    pub fn velocity_at_gap(&self, gap: f64) -> Integral {
        let integral = self.integrate_gap(|c| self.velocity_density(c), 0.0, gap);
        self.with_friction_rounding(integral, 1.5, |node| node.velocity_density(self.cos_theta), 0.0, gap)
    }

    /// The compaction at each depth of `depths` (sorted, ≥ 0), by DOP853 on eq. (dens)
    /// written for ln u, d ln u/dz = −φ/(u G′), which stays smooth as u → 0.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::free_surface::FreeSurface};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let found = FreeSurface::new(&closure, 0.45)?.compactions(&[0.0, 3.0])?;
    /// assert_eq!(found.points[0].phi, 0.5);
    /// assert!(found.gap_errors[1] < 1e-12 * found.points[1].gap);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn compactions(&self, depths: &[f64]) -> Result<Compactions> {
        Ok(self.compactions_with_log_errors(depths)?.0)
    }

    /// [`FreeSurface::compactions`] and the estimated absolute error of each ln u (the
    /// relative error of u), which stays finite where u underflows.
    fn compactions_with_log_errors(&self, depths: &[f64]) -> Result<(Compactions, Vec<f64>)> {
        for &z in depths {
            check("z", z, Range::closed_open(0.0, f64::INFINITY), "")?;
        }
        if depths.windows(2).any(|w| w[1] < w[0]) {
            return Err(Error::InvalidInput {
                name: "depths",
                reason: "must be sorted increasingly".to_string(),
            });
        }
        let phi_max = self.closure.phi_max();
        let rate = |_z: f64, y: &State<1>| {
            let c = Compaction::from_gap(phi_max, y[0].exp());
            let gap_slope = if y[0] < LOG_GAP_DEEP {
                self.scaled_weight_slope(c, y[0])
            } else {
                c.gap * self.weight_slope(c)
            };
            State::<1>::new(-c.phi / gap_slope)
        };
        let surface = State::<1>::new(self.delta().ln());
        // Below u = e^{-800} every closure factor is that of φM to the last bit (u is far
        // below an ulp of φ) and u F → 0, so d ln u/dz is a constant and ln u is linear in z:
        // the ODE runs to the depth where ln u < −800 at the latest (|d ln u/dz| is least at
        // the surface for a closure whose u G′ decreases with depth, as the paper's does),
        // and deeper points follow the line, which the ODE's steps could not reach.
        let reach = (surface[0] - LOG_GAP_LINEAR) / rate(0.0, &surface)[0].abs();
        let linear_from = depths.iter().position(|&z| z > reach).unwrap_or(depths.len());
        let mut solved = depths[..linear_from].to_vec();
        if linear_from < depths.len() {
            solved.push(reach);
        }
        let mut solution = self.ode.solve(rate, 0.0, surface, &solved)?;
        if linear_from < depths.len() {
            let (y_reach, e_reach) = match (solution.y.pop(), solution.y_error.pop()) {
                (Some(y), Some(e)) => (y[0], e[0]),
                _ => return Err(Error::NoSolution("the depth ODE returned no point".to_string())),
            };
            let slope = rate(reach, &State::<1>::new(y_reach))[0];
            // The line holds only where the ODE has gone deep enough; beyond f64::MAX/|slope|
            // ln u itself overflows.
            let deepest = reach + 0.5 * f64::MAX / slope.abs();
            if y_reach > LOG_GAP_LINEAR || !slope.is_finite() || slope >= 0.0 {
                return Err(Error::out_of_range(
                    "z",
                    depths[depths.len() - 1],
                    Range::closed(0.0, reach),
                    "(depths the ODE for u = phiM - phi reaches)",
                ));
            }
            for &z in &depths[linear_from..] {
                check("z", z, Range::closed(0.0, deepest), "(ln u = ln(phiM - phi) stays finite)")?;
                solution.y.push(State::<1>::new(y_reach + slope * (z - reach)));
                solution.y_error.push(State::<1>::new(e_reach));
            }
        }
        let points: Vec<Compaction> =
            solution.y.iter().map(|y| Compaction::from_gap(phi_max, y[0].exp())).collect();
        // The ODE's error in ln u is the relative error of u; to it add the rounding of the
        // state ln u itself, which dominates near the surface where F = F0 (ln Δ − ln u) is small.
        // DOP853's estimate sums the local error estimates of its steps, which is not a bound
        // on the global error: for the linear-friction closure the measured error of ln u
        // reached 1.5 times it (against mpmath, random parameter sets), hence the factor 4.
        let log_errors: Vec<f64> = solution
            .y
            .iter()
            .zip(&solution.y_error)
            .map(|(y, e)| ODE_ERROR_SAFETY * e[0].abs() + f64::EPSILON * y[0].abs())
            .collect();
        let gap_errors = points.iter().zip(&log_errors).map(|(c, e)| c.gap * e).collect();
        let log_gaps = solution.y.iter().map(|y| y[0]).collect();
        Ok((Compactions { points, gap_errors, log_gaps, evaluations: solution.evaluations }, log_errors))
    }

    /// A bound on the velocity gained below u = e^{−700}, which is given as 0 (heap) or Vs
    /// (plate): twice V_heap there plus its error estimate (the tanh-sinh rule need not
    /// meet a relative tolerance on a value of 1e-302; the bound only needs its size).
    ///
    /// V(u) increases with u, so V at any larger gap bounds it too: where the rule's value
    /// or estimate at e^{−700} is not finite (θ near θmax, where the integrand's scale
    /// 1/K is large), the gaps e^{−650}, e^{−600}, … up to Δ are tried in turn, and the
    /// first finite bound is the estimate: looser, never NaN.
    fn deep_velocity_bound(&self) -> f64 {
        let top = self.delta().ln();
        let mut log_gap = LOG_GAP_DEEP;
        while log_gap < top {
            let v = self.velocity_at_gap(log_gap.exp());
            let bound = 2.0 * v.value + v.error_estimate;
            if bound.is_finite() {
                return bound;
            }
            log_gap += 50.0;
        }
        let v = self.surface_velocity();
        2.0 * v.value + v.error_estimate
    }

    /// V_heap at depth z: the compaction by [`FreeSurface::compactions`], then the tail
    /// integral; the estimate adds the integrand at u(z) times u(z)'s error.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::free_surface::FreeSurface};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let flow = FreeSurface::new(&closure, 0.45)?;
    /// let v = flow.velocity_at_depth(0.0)?;
    /// assert!((v.value - flow.surface_velocity().value).abs() < 1e-14);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn velocity_at_depth(&self, z: f64) -> Result<Integral> {
        let found = self.compactions(&[z])?;
        if found.log_gaps[0] < LOG_GAP_DEEP {
            // V(u) increases with u: the velocity at u = e^{-700} bounds the one below.
            let bound = self.deep_velocity_bound();
            return Ok(Integral {
                value: 0.0,
                error_estimate: bound,
                evaluations: found.evaluations,
                converged: true,
            });
        }
        let (c, gap_error) = (found.points[0], found.gap_errors[0]);
        let tail = self.velocity_at_gap(c.gap);
        let edge = self.velocity_density(c).abs() * gap_error;
        Ok(Integral {
            error_estimate: tail.error_estimate + edge,
            evaluations: tail.evaluations + found.evaluations,
            ..tail
        })
    }

    /// The heap profile at the given depths: φ by ODE, V by cumulative quadrature from the
    /// deepest point up (each V is a sum of positive pieces, so it keeps its relative
    /// precision in the exponential tail), τzz = cosθ G, τxz = tanθ τzz.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::free_surface::FreeSurface};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let flow = FreeSurface::new(&closure, 0.45)?;
    /// let profile = flow.profile(&[0.0, 1.0, 10.0])?;
    /// assert!(profile.velocity[0] > profile.velocity[1] && profile.velocity[1] > profile.velocity[2]);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn profile(&self, depths: &[f64]) -> Result<Profile> {
        self.profile_above(depths, None)
    }

    /// The core layer of a plate: the heap's law above the deepest depth h, where the
    /// velocity is the slip velocity Vs, V(z) = Vs + ∫ from z to h of |V′|.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::free_surface::FreeSurface};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let flow = FreeSurface::new(&closure, 0.45)?;
    /// let core = flow.plate_profile(&[0.0, 1.0, 2.0], 0.3)?;
    /// assert_eq!(core.velocity[2], 0.3);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn plate_profile(&self, depths: &[f64], vs: f64) -> Result<Profile> {
        check("vs", vs, Range::at_least(0.0), "")?;
        self.profile_above(depths, Some(vs))
    }

    /// V from the deepest point up: from the heap's tail (base `None`, by tanh-sinh from
    /// u = 0, the logarithmic singularity at φM) or from a slip velocity at the deepest
    /// depth, then one running integral up to the surface ([`super::running::running_integral_over_gaps`]).
    fn profile_above(&self, depths: &[f64], base: Option<f64>) -> Result<Profile> {
        let found = self.compactions(depths)?;
        let compactions = found.points;
        let mut evaluations = found.evaluations;
        // Depths from `deep` on have u < e^{-700}: their V is the base (0 for a heap, Vs for a
        // plate) to within the velocity gained below u = e^{-700}, which the estimate adds.
        let deep = found.log_gaps.iter().position(|&l| l < LOG_GAP_DEEP).unwrap_or(depths.len());
        let mut warnings = Vec::new();
        let mut error = 0.0;
        if deep < depths.len() {
            let bound = self.deep_velocity_bound();
            error += bound;
            warnings.push(format!(
                "underflow: below z = {} (u = phiM - phi < e^-700) V - V(bottom) < {bound:e}, given as 0",
                crate::format::shortest(depths[deep])
            ));
        }
        let deepest = compactions[..deep].last().map_or(0.0, |c| c.gap);
        let start = match base {
            // With deep points, V at the deepest shallow one is the base plus V_heap there
            // (less V_heap at the bottom, within the bound above).
            _ if deep < depths.len() && deep > 0 => {
                let tail = self.velocity_at_gap(deepest);
                evaluations += tail.evaluations;
                error += tail.error_estimate;
                base.unwrap_or(0.0) + tail.value
            }
            Some(vs) => vs,
            None if deep < depths.len() => 0.0,
            None => {
                let tail = self.velocity_at_gap(deepest);
                evaluations += tail.evaluations;
                error += tail.error_estimate;
                tail.value
            }
        };
        let upwards: Vec<f64> = compactions[..deep].iter().rev().map(|c| c.gap).collect();
        let log_upwards: Vec<f64> = found.log_gaps[..deep].iter().rev().copied().collect();
        let (mut shallow, spent, running_error) = super::running::running_integral_over_gaps(
            &self.quadrature,
            &self.cumulative,
            self.closure.phi_max(),
            |c| self.velocity_density(c),
            &upwards,
            &log_upwards,
            start,
        );
        shallow.reverse();
        let mut velocity = shallow;
        velocity.resize(depths.len(), base.unwrap_or(0.0));
        evaluations += spent;
        error += running_error;
        let (cos, tan) = (self.cos_theta, self.theta.tan());
        let tau_zz: Vec<f64> =
            compactions.iter().zip(&found.log_gaps).map(|(&c, &l)| cos * self.weight_at(c, l)).collect();
        Ok(Profile {
            z: depths.to_vec(),
            phi: compactions.iter().map(|c| c.phi).collect(),
            gap: compactions.iter().map(|c| c.gap).collect(),
            velocity,
            tau_xz: tau_zz.iter().map(|t| t * tan).collect(),
            tau_zz,
            velocity_error: error,
            evaluations,
            warnings,
        })
    }

    /// The natural depth scale ℓ = F′(φm) Δ/(φM K(φm)), L(θ) of eq. (ltetha) for the
    /// paper's closure, over which φ approaches φM.
    pub fn depth_scale(&self) -> f64 {
        let surface = self.closure.at_gap(self.delta());
        self.closure.contact_stress_slope(surface) * self.delta()
            / (self.closure.phi_max() * self.dilatancy_factor(surface))
    }

    /// The flux through a core layer of thickness h above a slip velocity Vs (eq. qplate
    /// for any closure): Q = G(φ(h)) Vs + ∫_{φm}^{φ(h)} G |V′| G′ dφ/φ.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::free_surface::FreeSurface};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let flow = FreeSurface::new(&closure, 0.45)?;
    /// assert!(flow.plate_flux(3.0, 0.0)?.value < flow.flux().value);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn plate_flux(&self, h: f64, vs: f64) -> Result<Integral> {
        Ok(self.plate_layer(h, vs)?.0)
    }

    /// The depth-averaged velocity of a plate layer with no slip, ū = Q_plate(h, Vs = 0)/G(φ(h))
    /// (the mass-weighted mean: ∫₀ʰ φ dz = G(φ(h)) by eq. dens), with the flux it divides.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::free_surface::FreeSurface};
    /// let closure = PaperClosure::new(Params::default())?;
    /// let flow = FreeSurface::new(&closure, 0.45)?;
    /// let (mean, flux) = flow.plate_mean_velocity(3.0)?;
    /// assert_eq!(flux.value, flow.plate_flux(3.0, 0.0)?.value);
    /// assert!(mean > 0.0 && mean < flow.surface_velocity().value);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn plate_mean_velocity(&self, h: f64) -> Result<(f64, Integral)> {
        let (flux, weight) = self.plate_layer(h, 0.0)?;
        Ok((flux.value / weight, flux))
    }

    /// Q_plate(h, Vs) ([`Self::plate_flux`]) and the weight G(φ(h)) of the layer, from one
    /// solve of the depth ODE.
    fn plate_layer(&self, h: f64, vs: f64) -> Result<(Integral, f64)> {
        check("h", h, Range::positive_from(0.0), "")?;
        check("vs", vs, Range::at_least(0.0), "")?;
        let (found, log_errors) = self.compactions_with_log_errors(&[h])?;
        let (bottom, gap_error, log_gap) = (found.points[0], found.gap_errors[0], found.log_gaps[0]);
        let deep = log_gap < LOG_GAP_DEEP;
        // Deep, the core from u = 0 misses ∫₀^{u(h)} G|V′|G′/φ du < e^{-700} ln(Δ/u)^{3/2}, far
        // below the rounding floor of the estimate.
        let lower = if deep { 0.0 } else { bottom.gap };
        let core = self.integrate_gap(|c| self.node(c).flux_density(self.cos_theta), lower, self.delta());
        let core = self.with_friction_rounding(
            core,
            2.5,
            |node| node.flux_density(self.cos_theta),
            lower,
            self.delta(),
        );
        // u(h)'s error moves the core's lower end and the slip term G(φ(h)) Vs, dG/du = −G′;
        // deep, G from ln u and dG/d ln u = −u G′ (the core's end moves by nothing).
        let weight = self.weight_at(bottom, log_gap);
        let slip = weight * vs;
        let edge = if deep {
            (self.scaled_weight_slope(bottom, log_gap) * vs).abs() * log_errors[0]
        } else {
            (self.weight_above(bottom) * self.velocity_density(bottom) + self.weight_slope(bottom) * vs).abs()
                * gap_error
        };
        let flux = Integral {
            value: slip + core.value,
            error_estimate: core.error_estimate + edge + 8.0 * f64::EPSILON * (slip + core.value),
            evaluations: core.evaluations + found.evaluations,
            ..core
        };
        Ok((flux, weight))
    }
}

/// The closure factors at one node of a free-surface integral.
#[derive(Debug, Clone, Copy)]
struct Node {
    phi: f64,
    f: f64,
    f_slope: f64,
    /// μT^{−1/2}.
    mobility: f64,
    /// tanθ − μ(φ).
    excess: f64,
    /// 1/K(φ): one division per node, not three.
    inv_k: f64,
    /// K′(φ).
    k_slope: f64,
}

impl Node {
    /// G′ = F′/K − F K′/K².
    fn weight_slope(&self) -> f64 {
        (self.f_slope - self.f * self.k_slope * self.inv_k) * self.inv_k
    }

    /// |V′| = (s F/K)^{1/2} μT^{−1/2}; at φm, F = 0 up to rounding, which may leave the
    /// root's argument a few ulps negative.
    fn shear_rate(&self, cos_theta: f64) -> f64 {
        (cos_theta * self.excess * self.f * self.inv_k).max(0.0).sqrt() * self.mobility
    }

    /// |V′| G′/φ (eq. vheap's integrand).
    fn velocity_density(&self, cos_theta: f64) -> f64 {
        self.shear_rate(cos_theta) * self.weight_slope() / self.phi
    }

    /// G |V′| G′/φ (eq. qheap's integrand).
    fn flux_density(&self, cos_theta: f64) -> f64 {
        self.f * self.inv_k * self.velocity_density(cos_theta)
    }
}

/// The "immature sliding" angle α of section 2.2: for a flux Q imposed on a plate at θ
/// that exceeds Q_heap(θ), the grains build a heap at θ + α with Q_heap(θ + α) = Q.
/// `heap_flux` gives Q_heap at an angle (analytic or numeric), increasing up to θmax.
///
/// ```
/// use granshear::{Params, analytic::heap::{self, Heap}, numeric::flows::free_surface::sliding_angle};
/// let p = Params::default();
/// let flux = |t: f64| Ok(Heap::new(&p, t)?.flux());
/// let theta = 0.4;
/// let q = Heap::new(&p, 0.45)?.flux();
/// let alpha = sliding_angle(flux, theta, heap::theta_max(&p)?, q)?;
/// assert!((alpha.value - 0.05).abs() < 1e-12);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn sliding_angle(
    heap_flux: impl Fn(f64) -> Result<f64>,
    theta: f64,
    theta_max: f64,
    q: f64,
) -> Result<crate::numeric::roots::Root> {
    check("q", q, Range::positive_from(0.0), "")?;
    let at_theta = heap_flux(theta)?;
    if q <= at_theta {
        return Err(Error::out_of_range(
            "q",
            q,
            Range::positive_from(at_theta),
            "(no immature sliding: the plate carries Q <= Q_heap(theta))",
        ));
    }
    // Q_heap → ∞ at θmax: walk towards it until the heap carries Q.
    let mut high = theta + 0.5 * (theta_max - theta);
    let mut gap = theta_max - high;
    while heap_flux(high)? < q {
        gap *= 0.5;
        high = theta_max - gap;
        if gap < 4.0 * f64::EPSILON * theta_max {
            return Err(Error::NoSolution(format!("no angle below theta_max carries Q = {q}")));
        }
    }
    let log_q = q.ln();
    let f = |t: f64| heap_flux(t).map(|v| v.ln() - log_q);
    let root = Brent { rel_tol: 4.0 * f64::EPSILON, ..Brent::default() }.try_find(f, theta, high)?;
    Ok(crate::numeric::roots::Root { value: root.value - theta, ..root })
}
