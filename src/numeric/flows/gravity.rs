//! Plane shear with gravity for any closure, including shear localization
//! (section "With gravity").
//!
//! z = 0 is the upper plate, z = h the lower one (at rest). τxz = S and
//! τzz(z) = P(0) + ∫₀ᶻ φ dξ. Where the layer moves, eqs. (tzzbis) and (txz) give
//! μT V′² = S − μτzz and μN V′² = τzz − F, so
//!
//! $$ \tau_{zz} = H(\phi) = \frac{(\mu_N/\mu_T)\\,S + F(\phi)}{1 + \mu\\,\mu_N/\mu_T}, \qquad
//!    \frac{d\phi}{dz} = \frac{\phi}{H^{\prime}(\phi)}, \qquad
//!    \mu_T V^{\prime}^2 = S - \mu H(\phi). $$
//!
//! Motion needs S > μH, i.e. φ < φ* with S = μ(φ*)F(φ*) (there H(φ*) = F(φ*), so τzz and φ
//! are continuous where the motion stops). Where the layer is at rest, τzz = F(φ) and
//! dφ/dz = φ/F′ (the static law).
//!
//! **Our reading of the localized case** (the paper leaves it loose): given the top
//! compaction φ(0) < φ*, the layer moves from the upper plate down to the depth z_loc where
//! the moving profile reaches φ*, and below z_loc it is at rest and follows the static law
//! from φ* down to the lower plate. Mass conservation sets the mass ∫₀ʰ φ dz of this
//! composite layer equal to the mass of the layer at rest — compared as deficits
//! ∫₀ʰ (φM − φ) dz, integrated with the profile — and φ(0) is the root of that equation. When S ≤ μ(φ0(0))F(φ0(0)) the
//! whole layer stays at rest and nothing is solved.

use super::profile::Profile;
use crate::error::{check, Error, Range, Result};
pub use crate::model::ShearState;
use crate::model::{loose_top_warning, Closure, Compaction};
use crate::numeric::cumulative::Cumulative;
use crate::numeric::ode::{Dop853, State};
use crate::numeric::quad::TanhSinh;
use crate::numeric::roots::{expand_bracket, Brent};

/// φ* with S = μ(φ*)F(φ*) for a closure (Brent on ln u), the compaction below which a
/// layer under shear stress S can move; None when μ(φM) = 0 (the layer always moves).
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::gravity::phi_star};
/// let p = Params::default();
/// let star = phi_star(&PaperClosure::new(p)?, 0.9)?.unwrap();
/// let exact = p.gap_at_contact_stress(0.9 / p.mu);
/// assert!(((star.gap - exact) / exact).abs() < 1e-14);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn phi_star<C: Closure + ?Sized>(closure: &C, s: f64) -> Result<Option<Compaction>> {
    Ok(phi_star_estimated(closure, s)?.map(|(star, _)| star))
}

/// [`phi_star`] with an estimate of the absolute error of φ*: Brent's bracket in ln u
/// carried to u (δu = u δ ln u), plus the rounding of φ = φM − u (an ulp of φM).
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::gravity::phi_star_estimated};
/// let p = Params::default();
/// let (star, error) = phi_star_estimated(&PaperClosure::new(p)?, 0.9)?.unwrap();
/// let exact = p.phi_max - p.gap_at_contact_stress(0.9 / p.mu);
/// assert!((star.phi - exact).abs() <= error && error < 1e-14);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn phi_star_estimated<C: Closure + ?Sized>(closure: &C, s: f64) -> Result<Option<(Compaction, f64)>> {
    check("s", s, Range::positive_from(0.0), "")?;
    let delta = closure.phi_max() - closure.phi_m();
    if closure.friction(closure.at_gap(0.0)) <= 0.0 {
        return Ok(None);
    }
    let threshold = |log_gap: f64| {
        let c = closure.at_gap(log_gap.exp());
        closure.friction(c) * closure.contact_stress(c) - s
    };
    let (a, b) = expand_bracket(threshold, delta.ln(), -1.0, 2.0, 64)?;
    let root = Brent::default().find(threshold, a, b)?;
    let star = closure.at_gap(root.value.exp());
    Ok(Some((star, star.gap * root.error_estimate.abs() + 2.0 * f64::EPSILON * closure.phi_max())))
}

/// ln(u/φ), the log-odds of a compaction: linear in z along a logistic profile.
fn log_odds(c: Compaction) -> f64 {
    c.gap.ln() - c.phi.ln()
}

/// The compaction of log-odds y: u = φM/(1 + e^{−y}) and φ = φM/(1 + e^{y}), each to
/// full relative precision (φM − u would lose φ's digits when φ ≪ φM).
fn from_log_odds(phi_max: f64, y: f64) -> Compaction {
    Compaction { phi: phi_max / (1.0 + y.exp()), gap: phi_max / (1.0 + (-y).exp()) }
}

/// ln u of the compaction of log-odds y = ln(u/φ): ln φM − ln(1 + e^{−y}), finite where u
/// itself underflows (y < −745), as deep in a thick layer.
fn log_gap_of_odds(phi_max: f64, y: f64) -> f64 {
    if y < 0.0 {
        phi_max.ln() + y - y.exp().ln_1p()
    } else {
        phi_max.ln() - (-y).exp().ln_1p()
    }
}

/// A sign change of `excess` (negative at `start`) between `start` and `limit` > `start`,
/// found in growing steps that never pass `limit`; None when `excess` is still negative (or
/// NaN) at `limit`.
fn bounded_bracket(mut excess: impl FnMut(f64) -> f64, start: f64, limit: f64) -> Option<(f64, f64)> {
    let (mut low, mut step) = (start, 0.25);
    while low < limit {
        let high = (low + step).min(limit);
        if excess(high) >= 0.0 {
            return Some((low, high));
        }
        (low, step) = (high, step * 1.5);
    }
    None
}

/// Below this ln u (u ≈ 1e-304), F′ = F0/u is near overflow and u near underflow: the
/// density ODEs and τzz take F and u F′ from ln u ([`Closure::contact_stress_at_log_gap`],
/// [`Closure::contact_stress_log_slope`]), so a thick layer keeps compacting and its
/// pressure keeps growing with depth.
const LOG_GAP_DEEP: f64 = -700.0;

/// The solved layer.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GravityShearSolution {
    /// Static, moving or localized.
    pub state: ShearState,
    /// φ(0), the compaction at the upper plate.
    pub phi_top: Compaction,
    /// φ(h), the compaction at the lower plate.
    pub phi_bottom: Compaction,
    /// The depth where the shear stops, when it localizes.
    pub localization_depth: Option<f64>,
    /// φ* with S = μ(φ*)F(φ*), where motion stops (None without friction or at rest).
    pub phi_star: Option<Compaction>,
    /// V(0) − V(h), with V(h) = 0.
    pub velocity_drop: f64,
    /// An estimate of the absolute error of φ(0) (from the root bracket and the ODE).
    pub phi_top_error: f64,
    /// An estimate of the absolute error of φ(h).
    pub phi_bottom_error: f64,
    /// An estimate of the absolute error of the localization depth (0 without one).
    pub localization_depth_error: f64,
    /// An estimate of the absolute error of the velocity drop.
    pub velocity_drop_error: f64,
    /// Closure evaluations spent.
    pub evaluations: u32,
    /// Validity warnings: φ(0) below φm, where the model's dense range ends.
    pub warnings: Vec<String>,
}

/// Plane shear with gravity of a layer of height h, at rest with φ0(0) at the upper
/// plate, under shear stress S, for a closure.
///
/// ```
/// use granshear::{Params, model::PaperClosure, numeric::flows::gravity::{GravityShear, ShearState}};
/// let closure = PaperClosure::new(Params::default())?;
/// let solution = GravityShear::new(&closure, 60.0, 0.55, 0.9)?.solve()?;
/// assert_eq!(solution.state, ShearState::Localized);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct GravityShear<'c, C: Closure + ?Sized> {
    closure: &'c C,
    h: f64,
    rest_top: Compaction,
    s: f64,
    /// The integrator of the density equations (moving and static).
    pub ode: Dop853,
    /// The quadrature rule of the velocity drop.
    pub quadrature: TanhSinh,
    /// The running integral of V along a profile.
    pub cumulative: Cumulative,
}

impl<'c, C: Closure + ?Sized> GravityShear<'c, C> {
    /// h > 0, φm ≤ φ0(0) < φM, S ≥ 0.
    ///
    /// ```
    /// use granshear::{Params, model::PaperClosure, numeric::flows::gravity::GravityShear};
    /// let closure = PaperClosure::new(Params::default())?;
    /// assert!(GravityShear::new(&closure, 60.0, 0.7, 0.9).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn new(closure: &'c C, h: f64, phi0: f64, s: f64) -> Result<Self> {
        check("h", h, Range::positive_from(0.0), "")?;
        let dense = Range::closed_open(closure.phi_m(), closure.phi_max());
        check("phi0", phi0, dense, "[phi_m, phi_max)")?;
        check("s", s, Range::at_least(0.0), "")?;
        // Measured on 30 000 random moving layers against the closed form (strong
        // dilatancy, thick layers and φM near 1 over-sampled): at rtol 1e-13 the error of
        // φ(0) stays below 1.1e-13 where λ = 1 + μ μN/μT > 10 and below 7.9e-13 overall,
        // and the coarse-vs-fine estimate bounds it every time; at 3e-14 (135ε) rounding
        // takes over, errors reach 1.3e-12 and 20 of 30 000 escape the estimate.
        let ode = Dop853 { rtol: 1e-13, atol: 1e-16, ..Dop853::default() };
        let quadrature = TanhSinh { rel_tol: 1e-14, ..TanhSinh::default() };
        Ok(GravityShear {
            closure,
            h,
            rest_top: Compaction::from_phi(closure.phi_max(), phi0),
            s,
            ode,
            quadrature,
            cumulative: Cumulative::default(),
        })
    }

    fn ratio_terms(&self, c: Compaction) -> (f64, f64) {
        let cl = self.closure;
        (cl.dilatancy(c), 1.0 + cl.friction(c) * cl.dilatancy(c))
    }

    /// H(φ) = ((μN/μT) S + F)/(1 + μ μN/μT), τzz where the layer moves.
    pub fn moving_pressure(&self, c: Compaction) -> f64 {
        let (ratio, lambda) = self.ratio_terms(c);
        (ratio * self.s + self.closure.contact_stress(c)) / lambda
    }

    /// H′(φ).
    fn moving_pressure_slope(&self, c: Compaction) -> f64 {
        let cl = self.closure;
        let (ratio, lambda) = self.ratio_terms(c);
        let numerator = ratio * self.s + cl.contact_stress(c);
        let numerator_slope = cl.dilatancy_slope(c) * self.s + cl.contact_stress_slope(c);
        let lambda_slope = cl.friction_slope(c) * ratio + cl.friction(c) * cl.dilatancy_slope(c);
        (numerator_slope * lambda - numerator * lambda_slope) / (lambda * lambda)
    }

    /// u H′(φ) at the compaction of log-odds y: from ln u deep in the layer (u F′ finite
    /// where F′ overflows), else u times [`GravityShear::moving_pressure_slope`].
    fn moving_gap_slope(&self, c: Compaction, y: f64) -> f64 {
        let log_gap = log_gap_of_odds(self.closure.phi_max(), y);
        if log_gap >= LOG_GAP_DEEP {
            return c.gap * self.moving_pressure_slope(c);
        }
        let cl = self.closure;
        let (ratio, lambda) = self.ratio_terms(c);
        let numerator = ratio * self.s + cl.contact_stress_at_log_gap(log_gap);
        let numerator_slope = c.gap * cl.dilatancy_slope(c) * self.s + cl.contact_stress_log_slope(log_gap);
        let lambda_slope = c.gap * (cl.friction_slope(c) * ratio + cl.friction(c) * cl.dilatancy_slope(c));
        (numerator_slope * lambda - numerator * lambda_slope) / (lambda * lambda)
    }

    /// u F′(φ) at the compaction of log-odds y, from ln u deep in the layer.
    fn static_gap_slope(&self, c: Compaction, y: f64) -> f64 {
        let log_gap = log_gap_of_odds(self.closure.phi_max(), y);
        if log_gap >= LOG_GAP_DEEP {
            c.gap * self.static_slope(c)
        } else {
            self.closure.contact_stress_log_slope(log_gap)
        }
    }

    /// τzz at the compaction of log-odds y: H(φ) where the layer moves, F(φ) at rest, F
    /// from ln u deep in the layer.
    fn pressure_at(&self, c: Compaction, y: f64, moving: bool) -> f64 {
        let log_gap = log_gap_of_odds(self.closure.phi_max(), y);
        if log_gap >= LOG_GAP_DEEP {
            return if moving { self.moving_pressure(c) } else { self.closure.contact_stress(c) };
        }
        let f = self.closure.contact_stress_at_log_gap(log_gap);
        if moving {
            let (ratio, lambda) = self.ratio_terms(c);
            (ratio * self.s + f) / lambda
        } else {
            f
        }
    }

    /// φ* with S = μ(φ*)F(φ*), or None without friction (see [`phi_star`]).
    pub fn phi_star(&self) -> Result<Option<Compaction>> {
        phi_star(self.closure, self.s)
    }

    /// Integrates the log-odds y = ln(u/φ), dy/dz = −φM/(u·slope(φ)), and the mass deficit
    /// dm/dz = u = φM − φ from `start` over `depth`, optionally stopping where u falls to
    /// `stop_gap`. Returns the end, the depth reached, the deficit ∫(φM − φ) dz over it, and
    /// the evaluations. Mass conservation compares deficits: the φM h of two deep layers
    /// cancels exactly, and what is left is of the order of the profile length, integrated
    /// to full precision.
    ///
    /// Why ln(u/φ) and not ln u: every profile here is close to a logistic, whose log-odds
    /// is linear in z (exactly so for the paper's closure, where u·slope is constant). In
    /// ln u the logistic has an inflection at φ = φM/2, where the leading terms of DOP853's
    /// embedded error estimate vanish: the controller then grew the step sixfold and
    /// accepted it with an error 1000 times its tolerance (φ(0) off by 1e-11 at rtol 3e-14).
    ///
    /// The deficit is integrated relative to its bound u(start)·depth (u decreases), so it
    /// is O(1) and the ODE's relative tolerance applies to it. Unscaled, a thin layer's
    /// deficit (~1e-5) sat below `atol`, whose absolute scale then let DOP853 cross the
    /// whole layer in one step, where its estimate fell 1000 times short.
    fn descend(
        &self,
        ode: &Dop853,
        gap_slope: impl Fn(Compaction, f64) -> f64,
        start: Compaction,
        depth: f64,
        stop_gap: Option<f64>,
    ) -> Result<(Compaction, f64, f64, u32)> {
        let phi_max = self.closure.phi_max();
        let bound = start.gap * depth;
        let rate = |_z: f64, y: &State<2>| {
            let c = from_log_odds(phi_max, y[0]);
            State::<2>::new(-phi_max / gap_slope(c, y[0]), c.gap / bound)
        };
        let y0 = State::<2>::new(log_odds(start), 0.0);
        let solution = match stop_gap {
            Some(stop) => {
                let log_stop = log_odds(Compaction::from_gap(phi_max, stop));
                ode.solve_until(rate, |_z, y: &State<2>| y[0] - log_stop, 0.0, y0, &[depth])?
            }
            None => ode.solve(rate, 0.0, y0, &[depth])?,
        };
        if let Some(event) = &solution.event {
            let end = match stop_gap {
                Some(stop) => Compaction::from_gap(phi_max, stop),
                None => from_log_odds(phi_max, event.y[0]),
            };
            return Ok((end, event.x, event.y[1] * bound, solution.evaluations));
        }
        let end = solution.y.last().copied().unwrap_or(y0);
        Ok((from_log_odds(phi_max, end[0]), depth, end[1] * bound, solution.evaluations))
    }

    fn static_slope(&self, c: Compaction) -> f64 {
        self.closure.contact_stress_slope(c)
    }

    /// The composite layer below a top compaction: (bottom, localization depth, mass, evals).
    fn layer_below(
        &self,
        ode: &Dop853,
        top: Compaction,
        star: Option<Compaction>,
    ) -> Result<(Compaction, Option<f64>, f64, u32)> {
        let (end, reached, mass, evals) =
            self.descend(ode, |c, y| self.moving_gap_slope(c, y), top, self.h, star.map(|s| s.gap))?;
        if reached < self.h {
            let (bottom, _, rest, more) =
                self.descend(ode, |c, y| self.static_gap_slope(c, y), end, self.h - reached, None)?;
            return Ok((bottom, Some(reached), mass + rest, evals + more));
        }
        Ok((end, None, mass, evals))
    }

    /// |V′| |dz/dy| = ((S − μH)/μT)^{1/2} u H′/φM, the velocity gained per unit log-odds
    /// y = ln(u/φ) in the moving part (dz/dy = −u H′/φM); S − μH ≥ 0 there up to rounding
    /// at φ*. Bounded as φ → 0, unlike the density per unit φ (H′/φ), whose 1/φ the gap
    /// u = φM − φ cannot resolve for φ(0) ≪ φM.
    fn velocity_density(&self, c: Compaction) -> f64 {
        let cl = self.closure;
        let excess_stress = (self.s - cl.friction(c) * self.moving_pressure(c)).max(0.0);
        (excess_stress / cl.shear_coefficient(c)).sqrt() * c.gap * self.moving_pressure_slope(c)
            / cl.phi_max()
    }

    /// V gained between the log-odds `y_low` and `y_high` of the moving part.
    fn velocity_gain(&self, y_low: f64, y_high: f64) -> crate::numeric::quad::Integral {
        let phi_max = self.closure.phi_max();
        let integral = self.quadrature.integrate(
            |y, _, _| self.velocity_density(from_log_odds(phi_max, y)),
            y_low,
            y_high,
        );
        crate::numeric::quad::Integral {
            error_estimate: integral.error_estimate + 8.0 * f64::EPSILON * integral.value.abs(),
            ..integral
        }
    }

    /// The top compaction that conserves mass, with the root and the evaluations spent,
    /// for one ODE tolerance.
    fn conserving_top(&self, ode: &Dop853, star: Option<Compaction>) -> Result<(Compaction, f64, u32)> {
        let cl = self.closure;
        let (_, _, static_deficit, mut evaluations) =
            self.descend(ode, |c, y| self.static_gap_slope(c, y), self.rest_top, self.h, None)?;
        // Search φ(0) in its log-odds ln(u/φ) (which resolves φ(0) ≪ φM to its own digits)
        // between φ* (or φM) and looser packings; mass conservation may put it below φm,
        // which is returned with a warning, never clamped.
        let phi_max = cl.phi_max();
        let spent = std::cell::Cell::new(0u32);
        // The first failure of the ODE inside the balance: the searches see NaN there and
        // stop, and this, not "f is NaN", is what the caller gets.
        let failure = std::cell::Cell::new(None);
        let excess = |y: f64| {
            let top = from_log_odds(phi_max, y);
            // φ(0) = 0 is the limit of an empty layer, whose deficit is φM h. The bracket
            // may step there when mass conservation wants a very loose top.
            if top.phi <= 0.0 {
                return phi_max * self.h - static_deficit;
            }
            match self.layer_below(ode, top, star) {
                Ok((_, _, deficit, evals)) => {
                    spent.set(spent.get() + evals);
                    deficit - static_deficit
                }
                Err(e) => {
                    failure.set(failure.take().or(Some(e)));
                    f64::NAN
                }
            }
        };
        let root_cause = |e: Error| failure.take().unwrap_or(e);
        let lowest = star.map(log_odds);
        // A moving layer needs H′ > 0 from its top down (dφ/dz = φ/H′): where a closure
        // makes H′ vanish at a looser φ_c (μ falling as the packing loosens, as with the
        // linear-friction closure), no top looser than φ_c exists, and the search stops
        // just short of it (at φ_c itself dφ/dz is infinite).
        let bound = self.loosest_moving_top(lowest.unwrap_or(log_odds(self.rest_top)))?;
        let loosest = bound.map(|(limit, _)| limit);
        let start = loosest.map_or(log_odds(self.rest_top), |c| c.min(log_odds(self.rest_top)));
        let too_loose = || {
            let phi_c = bound.map_or(f64::NAN, |(_, c)| from_log_odds(phi_max, c).phi);
            Error::NoSolution(format!(
                "no moving layer conserves mass: it needs a top looser than phi = {}, where H' = 0 \
                 (tau_zz = H(phi) stops growing); raise mu_loose or lower s",
                crate::format::shortest(phi_c)
            ))
        };
        // The moving profile through φ0(0) compacts faster than the resting one, so its
        // deficit is smaller and the root lies at looser tops. Where the two laws nearly
        // coincide (μ μN/μT → 0) rounding can give the start either sign: then search
        // tighter tops, never past φ*.
        let bracket = if excess(start) > 0.0 {
            match lowest {
                Some(low) if low < start => expand_bracket(excess, start, (low - start) / 64.0, 1.0, 64),
                Some(_) => Ok((start, start)),
                None => expand_bracket(excess, start, -0.25, 1.5, 60),
            }
        } else if let Some(limit) = loosest {
            bounded_bracket(excess, start, limit).ok_or_else(too_loose)
        } else {
            expand_bracket(excess, start, 0.25, 1.5, 60)
        };
        let (a, b) = match bracket {
            // The bound's own error, said once.
            Err(e @ Error::NoSolution(_)) => return Err(e),
            other => other.map_err(|e| {
                root_cause(Error::NoSolution(format!("no top compaction conserves mass: {e}")))
            })?,
        };
        let (a, b) = match lowest {
            Some(low) => (a.max(low), b.max(low)),
            None => (a, b),
        };
        let root = Brent { rel_tol: 1e-15, ..Brent::default() }
            .find(excess, a.min(b), a.max(b))
            .map_err(root_cause)?;
        let top = from_log_odds(phi_max, root.value);
        // What the ODE's tolerance leaves in the deficits, rtol relative (4 times, for both
        // deficits and margin), carried to y through the balance's slope, measured by a
        // secant on the looser side. The 16-times-coarser solve in `solve` captures the
        // truncation error that scales with the tolerance; this is the floor that does not
        // (seen: φ(0) off by 2e-14 relative with fine and coarse agreeing to 1e-14).
        let step = 1e-6 * (1.0 + root.value.abs());
        let slope = ((excess(root.value + step) - excess(root.value)) / step).abs();
        let floor = 4.0 * ode.rtol * static_deficit.abs() / slope;
        let floor = if floor.is_finite() { floor } else { 0.0 };
        evaluations += spent.get();
        // The root is in ln(u/φ): δφ = (φu/φM) δy.
        Ok((top, top.phi * top.gap / phi_max * (root.error_estimate.abs() + floor), evaluations))
    }

    /// The log-odds just short of the loosest compaction φ_c where u H′(φ) = 0, and φ_c's
    /// own log-odds, for a closure whose H′ changes sign above the log-odds `tightest` (φ*
    /// or φ0(0)); None when H′ > 0 at every looser packing (the paper's closure: H′ =
    /// F′/λ). A scan looser in growing steps up to φ ≈ 1e-300, then Brent on the sign change.
    fn loosest_moving_top(&self, tightest: f64) -> Result<Option<(f64, f64)>> {
        let phi_max = self.closure.phi_max();
        let slope = |y: f64| self.moving_gap_slope(from_log_odds(phi_max, y), y);
        if slope(tightest) <= 0.0 {
            return Ok(Some((tightest, tightest)));
        }
        let (mut low, mut step) = (tightest, 0.25);
        while low < 700.0 {
            let high = low + step;
            if slope(high) <= 0.0 {
                let root = Brent::default().find(slope, low, high)?;
                // Short of φ_c by a margin that keeps dy/dz = −φM/(u H′) integrable there.
                return Ok(Some((root.value - 1e-6 * (1.0 + root.value.abs()), root.value)));
            }
            (low, step) = (high, step * 1.5);
        }
        Ok(None)
    }

    /// DOP853 crosses the layer in steps of the profile's length L0 = u F′/φM at the top
    /// and refuses steps below 10ε h: beyond ~1e13 L0 the first step underflowed, and
    /// measured against the closed form (paper closure, φ0 = 0.6, S = 2) the error of φ(0)
    /// grows as ~1e-19 h/L0 and escaped its estimate at 1e11 L0 (1.5e-7 against 6e-8),
    /// while within it up to 1e10 L0. Refused beyond 1e10 L0, naming the reachable range.
    fn check_thickness(&self) -> Result<()> {
        let cl = self.closure;
        let length = self.rest_top.gap * cl.contact_stress_slope(self.rest_top) / cl.phi_max();
        if length.is_finite() && length > 0.0 {
            let note = "(the general path: h/L0 below 1e10, L0 = u F'/phi_M at phi0)";
            check("h", self.h, Range::open(0.0, 1e10 * length), note)?;
        }
        Ok(())
    }

    /// Solves for φ(0) by mass conservation, with localization, and the velocity drop.
    pub fn solve(&self) -> Result<GravityShearSolution> {
        self.check_thickness()?;
        let cl = self.closure;
        if self.s <= cl.friction(self.rest_top) * cl.contact_stress(self.rest_top) {
            let (rest_bottom, _, _, evaluations) =
                self.descend(&self.ode, |c, y| self.static_gap_slope(c, y), self.rest_top, self.h, None)?;
            return Ok(GravityShearSolution {
                state: ShearState::Static,
                phi_top: self.rest_top,
                phi_bottom: rest_bottom,
                localization_depth: Some(0.0),
                phi_star: None,
                velocity_drop: 0.0,
                phi_top_error: 0.0,
                phi_bottom_error: 16.0 * f64::EPSILON * cl.phi_max(),
                localization_depth_error: 0.0,
                velocity_drop_error: 0.0,
                evaluations,
                warnings: Vec::new(),
            });
        }
        let star = self.phi_star()?;
        let (top, bracket_error, mut evaluations) = self.conserving_top(&self.ode, star)?;
        // The ODE's share of the error: the same solve with tolerances 16 times looser,
        // whose difference over-estimates the error of the tighter one.
        let coarse = Dop853 { rtol: 16.0 * self.ode.rtol, atol: 16.0 * self.ode.atol, ..self.ode };
        let (coarse_top, _, coarse_evaluations) = self.conserving_top(&coarse, star)?;
        evaluations += coarse_evaluations;
        let (bottom, localization_depth, _, evals) = self.layer_below(&self.ode, top, star)?;
        if let Some(st) = star.filter(|st| st.gap < f64::MIN_POSITIVE && bottom.gap < f64::MIN_POSITIVE) {
            // u* = φM − φ* below the smallest normal double and a moving profile that gets
            // as deep: the stop of the moving law (and the profiles through φ*) cannot be
            // placed from u*; refuse, naming S. A layer that stays looser than φ* is right.
            let top = cl.friction(st) * cl.contact_stress_at_log_gap(f64::MIN_POSITIVE.ln());
            return Err(Error::out_of_range(
                "s",
                self.s,
                Range::open(0.0, top),
                "(the general path needs u* = phi_M - phi* above 2.2e-308; the closed-form phi(0), phi(h) and z_loc go further)",
            ));
        }
        // The bottom and the depth carry the ODE's error (the coarse solve differs by more)
        // and φ(0)'s: moving the top by δφ shifts the moving profile by δz = H′ δφ/φ.
        let (coarse_bottom, coarse_depth, _, coarse_layer) = self.layer_below(&coarse, coarse_top, star)?;
        evaluations += evals + coarse_layer;
        // φ(0) = φM/(1 + e^y) carries its own digits (16ε relative for the representation).
        let phi_top_error = (top.phi - coarse_top.phi).abs() + bracket_error + 16.0 * f64::EPSILON * top.phi;
        let shift = self.moving_pressure_slope(top) / top.phi * phi_top_error;
        let bottom_slope = if localization_depth.is_some() {
            self.static_slope(bottom)
        } else {
            self.moving_pressure_slope(bottom)
        };
        let phi_bottom_error = (bottom.phi - coarse_bottom.phi).abs()
            + bottom.phi / bottom_slope * shift
            + 16.0 * f64::EPSILON * cl.phi_max();
        let localization_depth_error = match (localization_depth, coarse_depth) {
            (Some(a), Some(b)) => (a - b).abs() + shift + 16.0 * f64::EPSILON * a,
            _ => 0.0,
        };
        let end = if localization_depth.is_some() { star.unwrap_or(bottom) } else { bottom };
        let drop = self.velocity_gain(log_odds(end), log_odds(top));
        evaluations += drop.evaluations;
        let warnings: Vec<String> = loose_top_warning(top.phi, cl.phi_m()).into_iter().collect();
        Ok(GravityShearSolution {
            state: if localization_depth.is_some() { ShearState::Localized } else { ShearState::Moving },
            phi_top: top,
            phi_bottom: bottom,
            localization_depth,
            phi_star: star,
            velocity_drop: drop.value,
            phi_top_error,
            phi_bottom_error,
            localization_depth_error,
            // The drop's upper end is φ(0), known to phi_top_error.
            velocity_drop_error: drop.error_estimate
                + self.velocity_density(top).abs() * cl.phi_max() / (top.phi * top.gap) * phi_top_error,
            evaluations,
            warnings,
        })
    }

    /// The profile at `points` (≥ 2) equally spaced depths from the upper plate to the
    /// lower one: φ by the moving law down to the localization depth and the static law
    /// below; V from the lower plate up (zero in the resting part), one running integral
    /// in the log-odds over the moving part.
    pub fn profile(&self, points: usize) -> Result<Profile> {
        check("points", points as f64, Range::at_least(2.0), "")?;
        let solution = self.solve()?;
        let cl = self.closure;
        let z = crate::numeric::grid::uniform_grid(0.0, self.h, points);
        let moving_end = match solution.state {
            ShearState::Static => 0.0,
            ShearState::Moving => self.h,
            ShearState::Localized => solution.localization_depth.unwrap_or(self.h),
        };
        let phi_max = cl.phi_max();
        // In the log-odds ln(u/φ), as in `descend`.
        let integrate =
            |gap_slope: &dyn Fn(Compaction, f64) -> f64, start: Compaction, z0: f64, out: &[f64]| {
                let rate = |_z: f64, y: &State<1>| {
                    let c = from_log_odds(phi_max, y[0]);
                    State::<1>::new(-phi_max / gap_slope(c, y[0]))
                };
                self.ode.solve(rate, z0, State::<1>::new(log_odds(start)), out)
            };
        let (upper, lower): (Vec<f64>, Vec<f64>) =
            z.iter().partition(|&&x| x <= moving_end && moving_end > 0.0);
        let mut odds = Vec::with_capacity(points);
        let mut evaluations = solution.evaluations;
        if !upper.is_empty() {
            let moving = integrate(&|c, y| self.moving_gap_slope(c, y), solution.phi_top, 0.0, &upper)?;
            evaluations += moving.evaluations;
            odds.extend(moving.y.iter().map(|y| y[0]));
        }
        if !lower.is_empty() {
            let (start, z0) = if moving_end > 0.0 {
                (solution.phi_star.unwrap_or(solution.phi_bottom), moving_end)
            } else {
                (solution.phi_top, 0.0)
            };
            let resting = integrate(&|c, y| self.static_gap_slope(c, y), start, z0, &lower)?;
            evaluations += resting.evaluations;
            odds.extend(resting.y.iter().map(|y| y[0]));
        }
        let compactions: Vec<Compaction> = odds.iter().map(|&y| from_log_odds(phi_max, y)).collect();
        let gaps: Vec<f64> = compactions.iter().map(|c| c.gap).collect();
        let moving_points = upper.len();
        let mut velocity = vec![0.0; points];
        let mut error = 0.0;
        if moving_points > 0 {
            let end = if solution.state == ShearState::Localized {
                solution.phi_star.unwrap_or(solution.phi_bottom)
            } else {
                solution.phi_bottom
            };
            // From where the shear stops (V = 0) up, in the log-odds, which increase upwards;
            // the ODE's may pass the end by their error, and are held at it.
            let bottom = log_odds(end);
            let upwards: Vec<f64> = std::iter::once(bottom)
                .chain(odds[..moving_points].iter().rev().map(|&y| y.max(bottom)))
                .collect();
            let (gained, spent, gain_error) = super::running::running_integral(
                &self.cumulative,
                &upwards,
                |y| self.velocity_density(from_log_odds(phi_max, y)),
                |i| self.velocity_gain(upwards[i - 1], upwards[i]),
                0.0,
            );
            evaluations += spent;
            error += gain_error;
            for (v, g) in velocity[..moving_points].iter_mut().zip(gained[1..].iter().rev()) {
                *v = *g;
            }
        }
        let tau_zz = compactions
            .iter()
            .zip(&odds)
            .enumerate()
            .map(|(i, (&c, &y))| self.pressure_at(c, y, i < moving_points))
            .collect();
        Ok(Profile {
            z,
            phi: compactions.iter().map(|c| c.phi).collect(),
            gap: gaps,
            velocity,
            tau_xz: vec![self.s; points],
            tau_zz,
            velocity_error: error,
            evaluations,
            warnings: solution.warnings,
        })
    }
}
