//! Adaptive explicit Runge–Kutta integration: Dormand–Prince 8(5,3), "DOP853".
//!
//! # Why this module exists
//! granshear integrates the flow equations of the model (e.g. `dφ/dz = φKu/F₀`, a
//! logistic, and `dV/dz = −√(sF/(μT K))`, whose right-hand side behaves like `z^{1/2}`
//! at `z = 0`) for small systems (N = 2..4), to ~1e-12 relative, on a requested grid
//! of output points. Of the crates measured before, `russell_ode`'s DoPri8 gave
//! correct results but pulls in OpenBLAS/LAPACK, and `ode_solvers` 0.6.2 extrapolated
//! a wrong value at `x_end`. This is a self-contained DOP853 on `nalgebra` vectors.
//!
//! # What it is
//! The method, error norm, step-size controller (safety 0.9, `0.333 ≤ h_new/h ≤ 6`,
//! no growth right after a rejection), first-step heuristic (`HINIT`) and 7th-order
//! dense output are those of E. Hairer's `dop853.f` (Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, 2nd ed., Sec. II.10), with the published coefficients. The three
//! extra stages of the dense output are only computed for steps that contain an
//! output point or an event. Unlike `dop853.f`:
//! * the last step is shortened to end exactly at `x_end`, and its 12th stage is
//!   evaluated at `x_end` itself, so `f` is never called outside `[x0, x_end]` and the
//!   final value is a step end, never an extrapolation (tested);
//! * a non-finite right-hand side rejects the step and retries it 4× shorter;
//! * there is no stiffness test (the two stages it uses serve the error estimate);
//! * each solution carries a global error estimate ([`Solution::error_estimate`]);
//! * an optional event function stops the integration at a sign change
//!   ([`Dop853::solve_until`]).
//!
//! # How it was tested
//! * The coefficient tables satisfy all 200 order conditions of order ≤ 8 (and fail
//!   some of order 9); the embedded error formulas vanish on trees of order ≤ 5 and
//!   ≤ 3; the dense output satisfies every condition of order ≤ 7 at several `s`, and
//!   dropping its last one or two terms leaves exactly orders 6 and 5 (unit tests).
//! * Fixed-step runs show order 8: on the oscillator over one period the error falls
//!   by 254.8 and 256.9 per halving of h (2⁸ = 256).
//! * Ten problems against mpmath references (`tools/reference/ode.py`, 50 digits):
//!   `y' = −y` on [0, 10] forward and backward; logistic `y' = y(1−y)/c`, `y(0)=1e-4`,
//!   on [0, 50] for c = 1 and c = 5, and to the odd end point 50/3; the harmonic
//!   oscillator over 10 periods; `y' = −√x` from 0 to 4 and back from 4 to 0; the
//!   coupled `φ' = φ(1−φ)`, `V' = −√(zφ)` shaped like the model; and the stiff-ish
//!   Prothero–Robinson `y' = −200(y − sin x) + cos x`.
//!
//! Measured (`cargo test --release -- --ignored --nocapture accuracy_table`), with
//! `atol = rtol·1e-6` as the default: largest error at the output points relative to
//! `‖y‖∞` there (relative to 1 for Prothero–Robinson, to |y(4)| for `√x` backward,
//! whose solutions pass through 0), and right-hand-side evaluations:
//!
//! | problem | 1e-8 | evals | 1e-10 | evals | 1e-12 | evals |
//! |---|---|---|---|---|---|---|
//! | `y' = −y`, [0, 10]        | 1.2e-8 | 293 | 1.0e-10 | 467 | 1.2e-12 | 767 |
//! | `y' = −y`, 10 → 0         | 2.6e-8 | 263 | 1.8e-10 | 443 | 2.0e-12 | 731 |
//! | logistic c = 1, [0, 50]   | 1.4e-8 | 520 | 1.7e-10 | 864 | 4.6e-12 | 1386 |
//! | logistic c = 5, [0, 50]   | 2.3e-8 | 299 | 6.0e-10 | 502 | 1.5e-12 | 844 |
//! | logistic c = 1, to 50/3   | 1.1e-10 | 346 | 2.2e-12 | 606 | 2.4e-14 | 1023 |
//! | oscillator, 10 periods    | 5.7e-8 | 1745 | 5.3e-10 | 2927 | 5.5e-12 | 4787 |
//! | `y' = −√x`, [0, 4]        | 3.3e-10 | 708 | 1.0e-11 | 1077 | 2.0e-13 | 1674 |
//! | `y' = −√x`, 4 → 0         | 1.0e-9 | 904 | 1.2e-11 | 1456 | 1.9e-13 | 2457 |
//! | `φ' = φ(1−φ)`, `V' = −√(zφ)`, [0, 8] | 9.7e-9 | 797 | 3.6e-10 | 1212 | 7.2e-13 | 1823 |
//! | Prothero–Robinson λ = −200, [0, 10] | 1.5e-9 | 14528 | 2.0e-12 | 31930 | 3.8e-15 | 68875 |
//!
//! So the global error is at most ~6×`rtol` on these problems: the default
//! `rtol = 1e-12` meets 1e-11 everywhere (asserted), for 800–5000 evaluations. A
//! square-root start costs no special handling: the controller shrinks the first
//! steps (to ~1e-11) and regrows them, at the price of some rejected steps (20 of 119
//! forward; backward into the root point nearly one rejection per step). The
//! Prothero–Robinson problem shows what stiffness costs an explicit method
//! (~5700 steps where accuracy alone would need a few hundred): for really stiff
//! flows use an implicit method.
//!
//! Error estimates, as ratio estimate / true largest absolute error (≥ 1: it bounds):
//! [`Dop853::solve`]'s propagated estimate 28–4500 (4.0e5 Prothero–Robinson) for
//! rtol 1e-8 … 1e-12, and it bounded the error at *every* output point and component;
//! [`Dop853::solve_with_global_estimate`]'s 3.3–51 (830 at rounding level), including
//! at rtol 1e-6, for ~2.3× the evaluations of `solve`.
//!
//! # Example
//! ```
//! use granshear::numeric::ode::{Dop853, State};
//! // φ' = φ(1−φ), V' = −√(zφ): a logistic driving a square-root start.
//! let f = |z: f64, y: &State<2>| State::<2>::new(y[0] * (1.0 - y[0]), -(z * y[0]).sqrt());
//! let grid = [0.5, 1.0, 2.0, 4.0, 8.0];
//! let sol = Dop853::default().solve(f, 0.0, State::<2>::new(0.01, 0.0), &grid)?;
//! // V(8) from mpmath (tools/reference/ode.py):
//! assert!((sol.y[4][1] - (-10.295615951593714)).abs() < 1e-11 * 10.3);
//! // The estimate is a deliberately pessimistic bound (here 1.7e-9 for a true 5.4e-13).
//! assert!(sol.error_estimate < 1e-8);
//! # Ok::<(), granshear::error::Error>(())
//! ```

use crate::error::{check, Error, Range};
use nalgebra::SVector;

/// The state vector of an `N`-dimensional system, `y ∈ ℝᴺ` (a stack-allocated
/// `nalgebra` column vector, so small systems cost no heap allocation per stage).
///
/// ```
/// use granshear::numeric::ode::State;
/// let y = State::<2>::new(1.0, 0.0);
/// assert_eq!(y[0], 1.0);
/// ```
pub type State<const N: usize> = SVector<f64, N>;

/// Smallest accepted relative tolerance, `100 ε ≈ 2.2e-14`.
///
/// Below it the embedded error estimate is dominated by rounding, the step-size
/// controller chases noise and the run ends in [`Error::NoConvergence`] after
/// `max_steps`; refusing such a tolerance up front says why (this is also the
/// floor `scipy.integrate.solve_ivp` uses).
///
/// ```
/// use granshear::numeric::ode::{Dop853, MIN_RTOL, State};
/// let bad = Dop853 { rtol: MIN_RTOL / 2.0, ..Dop853::default() };
/// assert!(bad.solve(|_x, y: &State<1>| -y, 0.0, State::<1>::new(1.0), &[1.0]).is_err());
/// ```
pub const MIN_RTOL: f64 = 100.0 * f64::EPSILON;

/// Factor by which [`Dop853::solve_with_global_estimate`] tightens both tolerances
/// for its second, reference run.
///
/// DOP853's global error falls roughly in proportion to the tolerance, so the
/// reference run is more accurate than the first one (measured: 5–20×) and costs only
/// about `16^(1/8) ≈ 1.4` times as many steps.
///
/// ```
/// assert_eq!(granshear::numeric::ode::GLOBAL_ESTIMATE_REFINEMENT, 16.0);
/// ```
pub const GLOBAL_ESTIMATE_REFINEMENT: f64 = 16.0;

/// Settings of the DOP853 integrator; the integration itself is [`Dop853::solve`].
///
/// The local error of each step is kept, in the root-mean-square norm over the
/// components, below `atol + rtol·max(|yᵢ(x)|, |yᵢ(x+h)|)` — exactly the rule of
/// Hairer's `dop853.f`. The resulting *global* error was at most ~6×`rtol` on the
/// test problems (see the module doc for measured numbers).
///
/// ```
/// use granshear::numeric::ode::Dop853;
/// let solver = Dop853 { rtol: 1e-10, ..Dop853::default() };
/// assert_eq!(solver.atol, 1e-18);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dop853 {
    /// Relative tolerance, in `[MIN_RTOL, 1)`; default `1e-12`.
    pub rtol: f64,
    /// Absolute tolerance, `> 0`; default `1e-18`. It takes over from `rtol` where a
    /// component is smaller than `atol/rtol` in magnitude (default: `1e-6`), e.g. near
    /// a zero crossing or at a start from `y = 0`; below that magnitude the error is
    /// controlled in absolute, not relative, terms. Set it to `rtol` times the smallest
    /// magnitude whose relative accuracy matters. It must be positive: with a pure
    /// relative test a component that is exactly zero would demand a zero local error.
    pub atol: f64,
    /// Maximal number of attempted steps (accepted plus rejected), `≥ 1`; default
    /// `100_000`. Exceeding it gives [`Error::NoConvergence`].
    pub max_steps: u32,
    /// Size of the first step tried (a positive magnitude; its sign follows the
    /// direction of integration), or `None` to let the code choose it by Hairer's
    /// `HINIT` heuristic. Too large a value only costs rejected steps.
    pub initial_step: Option<f64>,
}

impl Default for Dop853 {
    /// `rtol = 1e-12`, `atol = 1e-18`, `max_steps = 100_000`, automatic first step.
    ///
    /// `atol/rtol = 1e-6`: relative accuracy for components down to `1e-6` in size.
    /// (`atol = 1e-14` would give up relative control below `1e-2`; measured, it made
    /// the relative error at `y = e⁻¹⁰` 30× worse for 15% fewer evaluations.)
    ///
    /// ```
    /// use granshear::numeric::ode::Dop853;
    /// let d = Dop853::default();
    /// assert_eq!((d.rtol, d.max_steps, d.initial_step), (1e-12, 100_000, None));
    /// ```
    fn default() -> Self {
        Dop853 { rtol: 1e-12, atol: 1e-18, max_steps: 100_000, initial_step: None }
    }
}

/// Where an event function changed sign (see [`Dop853::solve_until`]).
///
/// ```
/// use granshear::numeric::ode::{Dop853, State};
/// // y = e^{-x} falls to 1/2 at x = ln 2.
/// let sol = Dop853::default()
///     .solve_until(|_x, y: &State<1>| -y, |_x, y| y[0] - 0.5, 0.0, State::<1>::new(1.0), &[5.0])
///     .unwrap();
/// let event = sol.event.unwrap();
/// assert!((event.x - 2f64.ln()).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event<const N: usize> {
    /// The abscissa of the sign change, to within a few ulps, taken on the far side
    /// of the crossing (so that `g(x, y)` already has its new sign, or is zero).
    pub x: f64,
    /// The solution there (from the dense output of the step holding the root).
    pub y: State<N>,
    /// Estimated absolute error of each component of `y`, as for [`Solution::y_error`].
    pub y_error: State<N>,
}

/// The solution on the requested output points, with cost counters and error estimates.
///
/// ```
/// use granshear::numeric::ode::{Dop853, State};
/// let sol = Dop853::default()
///     .solve(|_x, y: &State<1>| -y, 0.0, State::<1>::new(1.0), &[0.0, 1.0, 2.0])
///     .unwrap();
/// assert_eq!(sol.x, vec![0.0, 1.0, 2.0]);
/// assert!((sol.y[2][0] - (-2f64).exp()).abs() < 1e-13);
/// assert!(sol.error_estimate >= (sol.y[2][0] - (-2f64).exp()).abs());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Solution<const N: usize> {
    /// The output abscissae reached, in the order requested (all of `x_out`, unless
    /// an event stopped the integration first).
    pub x: Vec<f64>,
    /// The solution at each of `x`: a step end where a step ends exactly there
    /// (always so at the last point), otherwise the 7th-order dense output of the
    /// step that contains the point. Never extrapolated.
    pub y: Vec<State<N>>,
    /// Estimated absolute error of each component at each of `x` (see
    /// [`Solution::error_estimate`] for how it is obtained; zero at a point equal to
    /// `x0`).
    pub y_error: Vec<State<N>>,
    /// Number of calls of the right-hand side.
    pub evaluations: u32,
    /// Number of accepted steps.
    pub steps: u32,
    /// Number of rejected steps (failed error test, or a non-finite right-hand side).
    pub rejected: u32,
    /// Estimate of the largest absolute global error, `max over k, i of y_error[k][i]`
    /// (and of the event point's, if any).
    ///
    /// From [`Dop853::solve`] and [`Dop853::solve_until`], a propagated sum of local
    /// error estimates, meant as a bound:
    /// * each accepted step adds its componentwise local error estimate
    ///   `|h|·err5ᵢ²/√(err5ᵢ² + 0.01·err3ᵢ²)` (the blend `dop853.f` uses in its norm:
    ///   the distance to an embedded lower-order solution, so pessimistic), and a
    ///   bound `ε·(|y_new| + |h|Σ|bⱼkⱼ|)` on the rounding of its update;
    /// * before that, what was accumulated is multiplied by `exp(max(ρh, 0))`, with ρ
    ///   the growth rate of perturbations measured from stages 12 and 13 (exact for a
    ///   scalar equation, zero for a rotation; contraction is never relied on);
    /// * at a point inside a step, the dense output's own error is added, estimated
    ///   as its distance to the embedded 5th-order interpolant.
    ///
    /// It bounded the true error at every output point of every test problem for
    /// `rtol ≤ 1e-8`, by factors of 28 to 4500 (4.0e5 on a stiff-ish one; see the
    /// module doc). Not claimed for `rtol ≳ 1e-6`, where the embedded estimates stop being
    /// reliably pessimistic, nor for strongly non-normal flows, whose growth a one-
    /// direction rate can miss.
    ///
    /// From [`Dop853::solve_with_global_estimate`]: the difference from a run at
    /// tighter tolerances (see there), a sharper estimate that includes propagation
    /// whatever its form.
    pub error_estimate: f64,
    /// The event that stopped the integration, from [`Dop853::solve_until`]; `None`
    /// if no event function was given or it never changed sign.
    pub event: Option<Event<N>>,
}

impl Dop853 {
    /// Integrates `y' = f(x, y)`, `y(x0) = y0`, reporting the solution at `x_out`.
    ///
    /// `x_out` must be sorted in the direction of integration, which is that from `x0`
    /// to its last element `x_end` (so backward integration is a decreasing `x_out`);
    /// points may repeat and may equal `x0` (where `y0` is returned as is). The
    /// integration stops exactly at `x_end` — the last step is shortened to end there —
    /// and `f` is never called outside the closed interval between `x0` and `x_end`.
    ///
    /// A right-hand side that returns a non-finite value during a step makes that step
    /// count as rejected and be retried four times shorter; so `f` may return NaN to
    /// say "outside my domain" (e.g. `sqrt` of a trial state gone negative).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a tolerance, `max_steps` or `initial_step` out of its
    /// range, a non-finite `x0` or `y0`, an empty, non-finite or unsorted `x_out`, or a
    /// non-finite `f(x0, y0)`; [`Error::NoConvergence`] when the step size underflows
    /// (`|h| < 10 ε·max(|x0|, |x_end|)`, e.g. a singularity, or a right-hand side that
    /// stays non-finite) or `max_steps` is exceeded.
    ///
    /// ```
    /// use granshear::numeric::ode::{Dop853, State};
    /// // Harmonic oscillator y'' = -y: (y, y') = (cos x, -sin x).
    /// let f = |_x: f64, y: &State<2>| State::<2>::new(y[1], -y[0]);
    /// let sol = Dop853::default().solve(f, 0.0, State::<2>::new(1.0, 0.0), &[1.0]).unwrap();
    /// assert!((sol.y[0][0] - 1f64.cos()).abs() < 1e-12);
    /// assert!((sol.y[0][1] + 1f64.sin()).abs() < 1e-12);
    /// ```
    pub fn solve<const N: usize, F>(
        &self,
        mut f: F,
        x0: f64,
        y0: State<N>,
        x_out: &[f64],
    ) -> Result<Solution<N>, Error>
    where
        F: FnMut(f64, &State<N>) -> State<N>,
    {
        self.validate()?;
        let run =
            integrate(&mut f, None, x0, y0, x_out, Tolerance::of(self), self.max_steps, self.initial_step)?;
        Ok(run.into_solution(|r| r.local + r.rounding))
    }

    /// As [`Dop853::solve`], but stops at the first sign change of the event function
    /// `g(x, y)` and reports it in [`Solution::event`].
    ///
    /// After every accepted step `g` is evaluated at the step end; a sign change (or a
    /// zero) there is located by root finding (Illinois regula falsi) on the step's
    /// dense output, to a few ulps in `x`. The returned solution holds the points of
    /// `x_out` up to the event. If `g(x0, y0) = 0` the event is at `x0`. Two sign
    /// changes within one step cancel and are not seen, so `g` should not oscillate on
    /// the scale of a step. Without a sign change, the result is that of `solve`.
    ///
    /// # Errors
    /// As [`Dop853::solve`], plus [`Error::OutOfRange`] if `g` returns a non-finite value.
    ///
    /// ```
    /// use granshear::numeric::ode::{Dop853, State};
    /// // Logistic φ' = φ(1−φ), φ(0) = 0.1: stop when φ reaches 0.9, at x = 2 ln 9.
    /// let sol = Dop853::default()
    ///     .solve_until(
    ///         |_x, y: &State<1>| State::<1>::new(y[0] * (1.0 - y[0])),
    ///         |_x, y| y[0] - 0.9,
    ///         0.0,
    ///         State::<1>::new(0.1),
    ///         &[1.0, 2.0, 10.0],
    ///     )
    ///     .unwrap();
    /// let event = sol.event.unwrap();
    /// assert!((event.x - 2.0 * 9f64.ln()).abs() < 1e-11);
    /// assert_eq!(sol.x, vec![1.0, 2.0]); // 10.0 lies beyond the event
    /// ```
    pub fn solve_until<const N: usize, F, G>(
        &self,
        mut f: F,
        mut g: G,
        x0: f64,
        y0: State<N>,
        x_out: &[f64],
    ) -> Result<Solution<N>, Error>
    where
        F: FnMut(f64, &State<N>) -> State<N>,
        G: FnMut(f64, &State<N>) -> f64,
    {
        self.validate()?;
        let run = integrate(
            &mut f,
            Some(&mut g),
            x0,
            y0,
            x_out,
            Tolerance::of(self),
            self.max_steps,
            self.initial_step,
        )?;
        Ok(run.into_solution(|r| r.local + r.rounding))
    }

    /// As [`Dop853::solve`], with an error estimate that includes error propagation.
    ///
    /// Integrates twice: with the given tolerances and with both divided by
    /// [`GLOBAL_ESTIMATE_REFINEMENT`]. It returns the second, more accurate solution,
    /// and as its error estimate the difference of the two runs at each output point
    /// plus the second run's rounding bound. Because the first run's error is 5–20×
    /// the second's (measured), the difference over-estimates the returned solution's
    /// error by about that factor, whatever the flow does to errors, provided the
    /// tolerances are in the asymptotic regime (it bounded the error on every test
    /// problem from rtol = 1e-6 down, by factors 3.3–51). The counters add up both
    /// runs; it costs about 2.4× a plain `solve`.
    ///
    /// # Errors
    /// As [`Dop853::solve`], from either run.
    ///
    /// ```
    /// use granshear::numeric::ode::{Dop853, State};
    /// let f = |_x: f64, y: &State<1>| State::<1>::new(y[0] * (1.0 - y[0]));
    /// let sol = Dop853 { rtol: 1e-8, ..Dop853::default() }
    ///     .solve_with_global_estimate(f, 0.0, State::<1>::new(0.01), &[10.0])
    ///     .unwrap();
    /// let exact = 1.0 / (1.0 + 99.0 * (-10f64).exp());
    /// assert!((sol.y[0][0] - exact).abs() <= sol.error_estimate);
    /// ```
    pub fn solve_with_global_estimate<const N: usize, F>(
        &self,
        mut f: F,
        x0: f64,
        y0: State<N>,
        x_out: &[f64],
    ) -> Result<Solution<N>, Error>
    where
        F: FnMut(f64, &State<N>) -> State<N>,
    {
        self.validate()?;
        let tol = Tolerance::of(self);
        let coarse = integrate(&mut f, None, x0, y0, x_out, tol, self.max_steps, self.initial_step)?;
        let fine_tol = Tolerance {
            rtol: tol.rtol / GLOBAL_ESTIMATE_REFINEMENT,
            atol: tol.atol / GLOBAL_ESTIMATE_REFINEMENT,
        };
        let mut fine = integrate(&mut f, None, x0, y0, x_out, fine_tol, self.max_steps, self.initial_step)?;
        // Both runs see the same x_out and no event, so their records line up.
        for (r, c) in fine.records.iter_mut().zip(&coarse.records) {
            r.local = (r.y - c.y).abs();
        }
        fine.evaluations = fine.evaluations.saturating_add(coarse.evaluations);
        fine.steps = fine.steps.saturating_add(coarse.steps);
        fine.rejected = fine.rejected.saturating_add(coarse.rejected);
        Ok(fine.into_solution(|r| r.local + r.rounding))
    }

    /// Integrates with `steps` equal steps of the 8th-order formula, without error
    /// control, and returns `y(x_end)`.
    ///
    /// Meant for verifying the method (its error falls as `steps⁻⁸`) and for
    /// convergence studies; use [`Dop853::solve`] for real work. The tolerances of
    /// `self` are not used.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `steps = 0` or non-finite `x0`, `x_end`, `y0`;
    /// [`Error::NoConvergence`] if `f` returns a non-finite value.
    ///
    /// ```
    /// use granshear::numeric::ode::{Dop853, State};
    /// let f = |_x: f64, y: &State<1>| -y;
    /// let e10 = (Dop853::fixed_steps(f, 0.0, State::<1>::new(1.0), 5.0, 10).unwrap()[0]
    ///     - (-5f64).exp()).abs();
    /// let e20 = (Dop853::fixed_steps(f, 0.0, State::<1>::new(1.0), 5.0, 20).unwrap()[0]
    ///     - (-5f64).exp()).abs();
    /// assert!(e10 / e20 > 200.0); // 2^8 = 256
    /// ```
    pub fn fixed_steps<const N: usize, F>(
        mut f: F,
        x0: f64,
        y0: State<N>,
        x_end: f64,
        steps: u32,
    ) -> Result<State<N>, Error>
    where
        F: FnMut(f64, &State<N>) -> State<N>,
    {
        let finite = Range::open(f64::NEG_INFINITY, f64::INFINITY);
        check("x0", x0, finite, "")?;
        check("x_end", x_end, finite, "")?;
        check("steps", f64::from(steps), Range::at_least(1.0), "")?;
        check_state("y0", &y0)?;
        let mut rhs = Rhs { f: &mut f, count: 0 };
        let h = (x_end - x0) / f64::from(steps);
        let mut y = y0;
        let mut k1 = rhs.eval(x0, &y);
        for i in 0..steps {
            let x = x0 + f64::from(i) * h;
            // Land on x_end itself at the last step rather than on a rounded sum.
            let x_new = if i + 1 == steps { x_end } else { x0 + f64::from(i + 1) * h };
            // The step actually represented between the two rounded abscissae.
            let hi = x_new - x;
            let stages = stages(&mut rhs, x, x_new, &y, &k1, hi);
            let Some(stages) = stages else {
                return Err(Error::NoConvergence {
                    method: METHOD,
                    detail: format!("right-hand side not finite in the step from x = {x}"),
                });
            };
            y = stages.y_new;
            k1 = rhs.eval(x_new, &y);
        }
        if !is_finite(&k1) {
            return Err(Error::NoConvergence {
                method: METHOD,
                detail: format!("right-hand side not finite at x = {x_end}"),
            });
        }
        Ok(y)
    }

    fn validate(&self) -> Result<(), Error> {
        check(
            "rtol",
            self.rtol,
            Range::closed_open(MIN_RTOL, 1.0),
            "(below 100 ε rounding swamps the error estimate)",
        )?;
        check("atol", self.atol, Range::positive_from(0.0), "")?;
        check("max_steps", f64::from(self.max_steps), Range::at_least(1.0), "")?;
        if let Some(h) = self.initial_step {
            check(
                "initial_step",
                h,
                Range::positive_from(0.0),
                "(a magnitude; the sign follows the direction of integration)",
            )?;
        }
        Ok(())
    }
}

const METHOD: &str = "DOP853 integration";

// Step-size control constants of dop853.f: safety factor, and the bounds
// 0.333 ≤ h_new/h ≤ 6 (stored as the bounds of h/h_new).
const SAFE: f64 = 0.9;
const FACC1: f64 = 1.0 / 0.333;
const FACC2: f64 = 1.0 / 6.0;
/// Shrink factor after a step in which `f` returned a non-finite value: there is no
/// error estimate to size the retry, so back off firmly.
const NON_FINITE_SHRINK: f64 = 0.25;

#[derive(Debug, Clone, Copy)]
struct Tolerance {
    rtol: f64,
    atol: f64,
}

impl Tolerance {
    fn of(d: &Dop853) -> Self {
        Tolerance { rtol: d.rtol, atol: d.atol }
    }
}

/// Counts calls of the right-hand side.
struct Rhs<'a, F> {
    f: &'a mut F,
    count: u32,
}

impl<F> Rhs<'_, F> {
    fn eval<const N: usize>(&mut self, x: f64, y: &State<N>) -> State<N>
    where
        F: FnMut(f64, &State<N>) -> State<N>,
    {
        self.count = self.count.saturating_add(1);
        (self.f)(x, y)
    }
}

fn is_finite<const N: usize>(y: &State<N>) -> bool {
    y.iter().all(|v| v.is_finite())
}

fn check_state<const N: usize>(name: &'static str, y: &State<N>) -> Result<(), Error> {
    for v in y.iter() {
        check(name, *v, Range::open(f64::NEG_INFINITY, f64::INFINITY), "(every component must be finite)")?;
    }
    Ok(())
}

/// The twelve stages of one step from `(x, y)` with `k[0] = f(x, y)`, and what is
/// derived from them. `None` if `f` returned a non-finite value.
struct Stages<const N: usize> {
    k: [State<N>; 16],
    y_new: State<N>,
    /// The 5th-order (`err5`) and 3rd-order (`err3`) error vectors of dop853.f, per
    /// unit step (multiply by `h`).
    err5: State<N>,
    err3: State<N>,
    /// `|h|·Σ|bⱼ||kⱼ|`, the magnitude of the terms summed into the update (for the
    /// rounding bound).
    update_magnitude: State<N>,
    /// The state at which stage 12 was evaluated (at `x + h`, like `y_new`).
    y12: State<N>,
}

fn stages<const N: usize, F>(
    rhs: &mut Rhs<'_, F>,
    x: f64,
    x_new: f64,
    y: &State<N>,
    k1: &State<N>,
    h: f64,
) -> Option<Stages<N>>
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let mut k = [State::<N>::zeros(); 16];
    k[0] = *k1;
    let mut y12 = *y;
    for i in 1..12 {
        let yi = stage_state(y, &k, &A[i], i, h);
        if i == 11 {
            y12 = yi;
        }
        // c₁₂ = 1: evaluate at the step end itself, which for the last step is x_end
        // exactly, so f is never called beyond it because of rounding in x + h.
        let xi = if i == 11 { x_new } else { x + C[i] * h };
        k[i] = rhs.eval(xi, &yi);
        if !is_finite(&k[i]) {
            return None;
        }
    }
    let b = &A[12];
    let mut incr = State::<N>::zeros();
    let mut mag = State::<N>::zeros();
    let mut err5 = State::<N>::zeros();
    for j in 0..12 {
        incr += k[j] * b[j];
        mag += k[j].abs() * b[j].abs();
        err5 += k[j] * E5[j];
    }
    // err3 = b − b̂₃ applied to k, where b̂₃ has weights only on stages 1, 9 and 12.
    let err3 = incr - k[0] * BHH[0] - k[8] * BHH[1] - k[11] * BHH[2];
    let y_new = y + incr * h;
    if !is_finite(&y_new) {
        return None;
    }
    Some(Stages { k, y_new, err5, err3, update_magnitude: mag * h.abs(), y12 })
}

/// `y + h Σ_{j<i} a_j k_j`.
fn stage_state<const N: usize>(
    y: &State<N>,
    k: &[State<N>; 16],
    a: &[f64; 16],
    i: usize,
    h: f64,
) -> State<N> {
    let mut s = State::<N>::zeros();
    for j in 0..i {
        if a[j] != 0.0 {
            s += k[j] * a[j];
        }
    }
    y + s * h
}

impl<const N: usize> Stages<N> {
    /// Growth rate of small perturbations near the step end, in the direction of x:
    /// the Rayleigh quotient `⟨f(x+h, y_new) − f(x+h, y₁₂), y_new − y₁₂⟩ / ‖y_new − y₁₂‖²`.
    ///
    /// Both states sit at `x + h` and differ by roughly a local error, so this is the
    /// Jacobian's action on a perturbation shaped like the method's own local errors,
    /// at no extra evaluation (dop853.f uses the same two stages, as a norm, for its
    /// stiffness test). Exact for scalar problems; zero for rotations. `None` when the
    /// two states are too close for the quotient to rise above rounding.
    fn growth_rate(&self, k13: &State<N>) -> Option<f64> {
        let dy = self.y_new - self.y12;
        let dy2 = dy.norm_squared();
        if dy2.is_nan() || dy2.sqrt() <= 1e3 * f64::EPSILON * self.y_new.amax() {
            return None;
        }
        let rate = (k13 - self.k[11]).dot(&dy) / dy2;
        rate.is_finite().then_some(rate)
    }

    /// The scaled error of dop853.f (accept the step if ≤ 1) and the componentwise
    /// absolute local error estimate.
    fn error(&self, y: &State<N>, h: f64, tol: Tolerance) -> (f64, State<N>) {
        let mut err_sq = 0.0;
        let mut err2_sq = 0.0;
        let mut local = State::<N>::zeros();
        for i in 0..N {
            let sk = tol.atol + tol.rtol * y[i].abs().max(self.y_new[i].abs());
            err_sq += (self.err5[i] / sk).powi(2);
            err2_sq += (self.err3[i] / sk).powi(2);
            // dop853.f blends the 5th- and 3rd-order estimates in the norm; the same
            // blend per component gives an absolute error we can accumulate.
            let d = (self.err5[i].powi(2) + 0.01 * self.err3[i].powi(2)).sqrt();
            local[i] = if d > 0.0 { h.abs() * self.err5[i].powi(2) / d } else { 0.0 };
        }
        let mut deno = err_sq + 0.01 * err2_sq;
        if deno <= 0.0 {
            deno = 1.0;
        }
        let n = N.max(1) as f64;
        (h.abs() * err_sq / (n * deno).sqrt(), local)
    }

    /// Computes the three extra stages and the coefficients of the 7th-order dense
    /// output of dop853.f. `k13 = f(x + h, y_new)`. `None` if `f` is not finite.
    fn dense<F>(
        mut self,
        rhs: &mut Rhs<'_, F>,
        x: f64,
        y: &State<N>,
        k13: &State<N>,
        h: f64,
    ) -> Option<Dense<N>>
    where
        F: FnMut(f64, &State<N>) -> State<N>,
    {
        self.k[12] = *k13;
        for i in 13..16 {
            let yi = stage_state(y, &self.k, &A[i], i, h);
            self.k[i] = rhs.eval(x + C[i] * h, &yi);
            if !is_finite(&self.k[i]) {
                return None;
            }
        }
        let ydiff = self.y_new - y;
        let bspl = self.k[0] * h - ydiff;
        let mut r = [State::<N>::zeros(); 8];
        r[0] = *y;
        r[1] = ydiff;
        r[2] = bspl;
        r[3] = ydiff - k13 * h - bspl;
        for m in 0..4 {
            let mut s = State::<N>::zeros();
            for (kj, &d) in self.k.iter().zip(&D[m]) {
                if d != 0.0 {
                    s += kj * d;
                }
            }
            r[4 + m] = s * h;
        }
        Some(Dense { x, h, r })
    }
}

/// The continuous extension of one step (CONTD8 of dop853.f).
struct Dense<const N: usize> {
    x: f64,
    h: f64,
    r: [State<N>; 8],
}

impl<const N: usize> Dense<N> {
    fn at(&self, x: f64) -> State<N> {
        self.at_fraction((x - self.x) / self.h)
    }

    fn at_fraction(&self, s: f64) -> State<N> {
        let s1 = 1.0 - s;
        let r = &self.r;
        let conpar = r[4] + (r[5] + (r[6] + r[7] * s) * s1) * s;
        r[0] + (r[1] + (r[2] + (r[3] + conpar * s1) * s) * s1) * s
    }

    /// Estimated error of the interpolant at `x` (zero at both step ends).
    ///
    /// The form is hierarchical: dropping its last term `s⁴(1−s)³·r₇` leaves order 6,
    /// dropping also `s³(1−s)³·r₆` leaves order 5 (both checked in the unit tests).
    /// The two dropped terms are thus the distance from the 7th-order interpolant to
    /// an embedded 5th-order one, pessimistic in the way err5 is for the steps. (The
    /// 6th-order distance alone was measured to fall 2× short of the true
    /// interpolation error on long steps at rtol = 1e-8.)
    fn error_at(&self, x: f64) -> State<N> {
        let s = (x - self.x) / self.h;
        let s1 = 1.0 - s;
        ((self.r[6] + self.r[7] * s) * (s.powi(3) * s1.powi(3))).abs()
    }
}

/// One output point as recorded by a run.
struct Record<const N: usize> {
    x: f64,
    y: State<N>,
    /// Accumulated local error estimates up to the point (or, after
    /// `solve_with_global_estimate`, the difference of the two runs).
    local: State<N>,
    /// Accumulated rounding bound up to the point.
    rounding: State<N>,
}

struct Run<const N: usize> {
    records: Vec<Record<N>>,
    event: Option<Record<N>>,
    evaluations: u32,
    steps: u32,
    rejected: u32,
}

impl<const N: usize> Run<N> {
    fn into_solution(self, err: impl Fn(&Record<N>) -> State<N>) -> Solution<N> {
        let y_error: Vec<State<N>> = self.records.iter().map(&err).collect();
        let event = self.event.map(|r| Event { x: r.x, y: r.y, y_error: err(&r) });
        let mut error_estimate = y_error.iter().map(|e| e.max()).fold(0.0, f64::max);
        if let Some(e) = &event {
            error_estimate = error_estimate.max(e.y_error.max());
        }
        Solution {
            x: self.records.iter().map(|r| r.x).collect(),
            y: self.records.iter().map(|r| r.y).collect(),
            y_error,
            evaluations: self.evaluations,
            steps: self.steps,
            rejected: self.rejected,
            error_estimate,
            event,
        }
    }
}

type EventFn<'a, const N: usize> = &'a mut dyn FnMut(f64, &State<N>) -> f64;

fn check_event(value: f64) -> Result<f64, Error> {
    check(
        "g(x, y)",
        value,
        Range::open(f64::NEG_INFINITY, f64::INFINITY),
        "(the event function must be finite)",
    )
}

/// Checks `x0` and `x_out`; returns `x_end` and the direction (+1, −1, or 0 when
/// every point equals `x0`).
fn check_grid(x0: f64, x_out: &[f64]) -> Result<(f64, f64), Error> {
    let finite = Range::open(f64::NEG_INFINITY, f64::INFINITY);
    check("x0", x0, finite, "")?;
    let Some(&x_end) = x_out.last() else {
        return Err(Error::out_of_range(
            "x_out.len()",
            0.0,
            Range::at_least(1.0),
            "(at least one output point is needed)",
        ));
    };
    for &v in x_out {
        check("x_out", v, finite, "(every output point must be finite)")?;
    }
    let dir = if x_end > x0 {
        1.0
    } else if x_end < x0 {
        -1.0
    } else {
        0.0
    };
    let mut prev = x0;
    for &v in x_out {
        let range = if dir >= 0.0 { Range::closed(prev, x_end) } else { Range::closed(x_end, prev) };
        check(
            "x_out",
            v,
            range,
            "(x_out must be sorted in the direction of integration, from x0 to its last point)",
        )?;
        prev = v;
    }
    Ok((x_end, dir))
}

/// Hairer's HINIT: a first step such that `h⁸·max(‖f‖, ‖f'‖) ≈ 0.01` in the scaled
/// norm, never more than the whole interval.
#[allow(clippy::too_many_arguments)]
fn initial_step<const N: usize, F>(
    rhs: &mut Rhs<'_, F>,
    x0: f64,
    x_end: f64,
    y0: &State<N>,
    f0: &State<N>,
    dir: f64,
    h_max: f64,
    tol: Tolerance,
) -> f64
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let sk = y0.map(|v| tol.atol + tol.rtol * v.abs());
    let dnf = f0.component_div(&sk).norm_squared();
    let dny = y0.component_div(&sk).norm_squared();
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 { 1e-6 } else { (dny / dnf).sqrt() * 0.01 };
    h = h.min(h_max);
    // An explicit Euler step to estimate the second derivative.
    let y1 = y0 + f0 * (dir * h);
    // x0 + span may round past x_end: evaluate at x_end itself then.
    let x1 = if h >= h_max { x_end } else { x0 + dir * h };
    let f1 = rhs.eval(x1, &y1);
    if !is_finite(&f1) {
        // No curvature information: keep the cautious first guess; a failing first
        // step will shrink it further.
        return h;
    }
    let der2 = (f1 - f0).component_div(&sk).norm() / h;
    let der12 = der2.max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 { (h * 1e-3).max(1e-6) } else { (0.01 / der12).powf(1.0 / 8.0) };
    (100.0 * h).min(h1).min(h_max)
}

/// The integration loop shared by every public entry point.
#[allow(clippy::too_many_arguments)]
fn integrate<const N: usize, F>(
    f: &mut F,
    mut event: Option<EventFn<'_, N>>,
    x0: f64,
    y0: State<N>,
    x_out: &[f64],
    tol: Tolerance,
    max_steps: u32,
    first_step: Option<f64>,
) -> Result<Run<N>, Error>
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let (x_end, dir) = check_grid(x0, x_out)?;
    check_state("y0", &y0)?;
    let mut rhs = Rhs { f, count: 0 };
    let zero = State::<N>::zeros();
    let mut run =
        Run { records: Vec::with_capacity(x_out.len()), event: None, evaluations: 0, steps: 0, rejected: 0 };
    let mut next = 0;
    // Output points at x0 get the initial value itself.
    while next < x_out.len() && x_out[next] == x0 {
        run.records.push(Record { x: x0, y: y0, local: zero, rounding: zero });
        next += 1;
    }
    let mut g_old = 0.0;
    if let Some(g) = event.as_mut() {
        g_old = check_event(g(x0, &y0))?;
        if g_old == 0.0 {
            run.event = Some(Record { x: x0, y: y0, local: zero, rounding: zero });
            // The condition already holds at the start: nothing beyond x0 is reached.
            run.records.truncate(next);
            return Ok(run);
        }
    }
    if next == x_out.len() {
        return Ok(run);
    }

    let mut k1 = rhs.eval(x0, &y0);
    for v in k1.iter() {
        check(
            "f(x0, y0)",
            *v,
            Range::open(f64::NEG_INFINITY, f64::INFINITY),
            "(the right-hand side must be finite at the initial point)",
        )?;
    }
    let span = (x_end - x0).abs();
    let mut h = match first_step {
        Some(h) => h.min(span),
        None => initial_step(&mut rhs, x0, x_end, &y0, &k1, dir, span, tol),
    } * dir;
    // Below this the step no longer changes x meaningfully.
    let h_min = 10.0 * f64::EPSILON * x0.abs().max(x_end.abs());

    let mut x = x0;
    let mut y = y0;
    let mut local_acc = zero;
    let mut rounding_acc = zero;
    // Last measured growth rate of perturbations (see Stages::growth_rate); kept when
    // a step cannot measure it.
    let mut rate = 0.0;
    let mut attempts: u32 = 0;
    let mut reject = false;
    let mut last_non_finite: Option<f64> = None;

    loop {
        if attempts >= max_steps {
            run.evaluations = rhs.count;
            return Err(Error::NoConvergence {
                method: METHOD,
                detail: format!(
                    "more than max_steps = {max_steps} steps needed; stopped at x = {x} \
                     on the way to {x_end}"
                ),
            });
        }
        // An interval shorter than h_min (x_end a few ulps from x, as when an output
        // point sits next to a localization depth) is crossed in one step.
        let remaining = (x_end - x).abs();
        if h.is_nan() || (h.abs() <= h_min && remaining > h_min) {
            let why = match last_non_finite {
                Some(xn) if reject => {
                    format!(" (the right-hand side was not finite in the step from x = {xn})")
                }
                _ => String::new(),
            };
            return Err(Error::NoConvergence {
                method: METHOD,
                detail: format!("step size underflow, |h| = {:e} at x = {x}{why}", h.abs()),
            });
        }
        let mut last = false;
        if remaining <= h_min || (x + 1.01 * h - x_end) * dir > 0.0 {
            h = x_end - x;
            last = true;
        }
        let x_new = if last { x_end } else { x + h };
        // Step by what x really advances: x + h is rounded to the grid of doubles near
        // x (an ulp is 1.2e-10 at x = 1e6), and integrating over h while moving x by
        // fl(x + h) − x would add that mismatch to the error at every step.
        h = x_new - x;
        attempts += 1;

        let Some(st) = stages(&mut rhs, x, x_new, &y, &k1, h) else {
            run.rejected += 1;
            last_non_finite = Some(x);
            reject = true;
            h *= NON_FINITE_SHRINK;
            continue;
        };
        let (err, local) = st.error(&y, h, tol);
        if err.is_nan() {
            run.rejected += 1;
            reject = true;
            h *= NON_FINITE_SHRINK;
            continue;
        }
        let fac11 = err.powf(1.0 / 8.0);
        if err > 1.0 {
            // Rejected: shrink by the error, but by at most a factor 3.
            run.rejected += 1;
            reject = true;
            h /= FACC1.min(fac11 / SAFE);
            continue;
        }

        // Accepted by the error test; the FSAL evaluation (and, if needed, the dense
        // output stages) must also be finite before the step is committed.
        let k13 = rhs.eval(x_new, &st.y_new);
        if !is_finite(&k13) {
            run.rejected += 1;
            last_non_finite = Some(x);
            reject = true;
            h *= NON_FINITE_SHRINK;
            continue;
        }
        let y_new = st.y_new;
        let mut g_new = 0.0;
        let mut crossed = false;
        if let Some(g) = event.as_mut() {
            g_new = check_event(g(x_new, &y_new))?;
            crossed = g_new == 0.0 || (g_new > 0.0) != (g_old > 0.0);
        }
        let inside = next < x_out.len() && (x_out[next] - x_new) * dir < 0.0;
        let update_magnitude = st.update_magnitude;
        if let Some(r) = st.growth_rate(&k13) {
            rate = r;
        }
        let dense = if inside || crossed {
            match st.dense(&mut rhs, x, &y, &k13, h) {
                Some(d) => Some(d),
                None => {
                    run.rejected += 1;
                    last_non_finite = Some(x);
                    reject = true;
                    h *= NON_FINITE_SHRINK;
                    continue;
                }
            }
        } else {
            None
        };

        run.steps += 1;
        // Propagate the errors made so far through this step, then add its own.
        // Only growth is applied (factor ≥ 1): contraction is not relied upon, since
        // the rate is measured in one direction only and can be non-representative.
        let growth = (rate * h).max(0.0).exp();
        local_acc = local_acc * growth + local;
        rounding_acc *= growth;
        // Rounding of the update y + h·Σbⱼkⱼ: half an ulp of the sum plus the sum of
        // the magnitudes of its terms times ε.
        rounding_acc += (y_new.abs() + update_magnitude) * f64::EPSILON;

        // Where this step's output ends: at the event if there is one in it.
        let mut stop_at = x_new;
        if crossed {
            let (x_ev, y_ev, interpolation) = match dense.as_ref() {
                Some(d) if g_new != 0.0 => {
                    let (x_ev, y_ev) = locate(event.as_mut(), d, x, x_new, g_old, g_new)?;
                    (x_ev, y_ev, d.error_at(x_ev))
                }
                _ => (x_new, y_new, zero),
            };
            stop_at = x_ev;
            run.event =
                Some(Record { x: x_ev, y: y_ev, local: local_acc + interpolation, rounding: rounding_acc });
        }
        while next < x_out.len() && (x_out[next] - stop_at) * dir <= 0.0 {
            let xk = x_out[next];
            let (yk, interpolation) = match dense.as_ref() {
                Some(d) if xk != x_new => (d.at(xk), d.error_at(xk)),
                _ => (y_new, zero),
            };
            run.records.push(Record {
                x: xk,
                y: yk,
                local: local_acc + interpolation,
                rounding: rounding_acc,
            });
            next += 1;
        }
        if crossed || last || next == x_out.len() {
            run.evaluations = rhs.count;
            return Ok(run);
        }

        let mut h_new = h / (fac11 / SAFE).clamp(FACC2, FACC1);
        if reject {
            // Right after a rejection, do not grow the step again at once.
            h_new = h_new.abs().min(h.abs()) * dir;
        }
        // dop853.f's HMAX: never more than the whole interval.
        if h_new.abs() > span {
            h_new = span * dir;
        }
        reject = false;
        x = x_new;
        y = y_new;
        k1 = k13;
        g_old = g_new;
        h = h_new;
    }
}

/// Finds the sign change of `g` inside the step by Illinois regula falsi on the dense
/// output; returns the bracket end on the far side of the crossing.
fn locate<const N: usize>(
    event: Option<&mut EventFn<'_, N>>,
    dense: &Dense<N>,
    x: f64,
    x_new: f64,
    g_old: f64,
    g_new: f64,
) -> Result<(f64, State<N>), Error> {
    let Some(g) = event else {
        return Ok((x_new, dense.at_fraction(1.0)));
    };
    // Bracket in the step fraction s ∈ [0, 1]: (sa, ga) on the old side, (sb, gb)
    // on the new side.
    let (mut sa, mut ga, mut sb, mut gb) = (0.0_f64, g_old, 1.0_f64, g_new);
    let mut side = 0;
    let h = x_new - x;
    let x_of = |s: f64| if s >= 1.0 { x_new } else { x + s * h };
    for _ in 0..200 {
        let width = (sb - sa).abs() * h.abs();
        if width <= 4.0 * f64::EPSILON * x.abs().max(x_new.abs()).max(f64::MIN_POSITIVE) {
            break;
        }
        let mut s = (sa * gb - sb * ga) / (gb - ga);
        // Keep the trial strictly inside the bracket; fall back to bisection.
        if !(s > sa.min(sb) && s < sa.max(sb)) {
            s = 0.5 * (sa + sb);
        }
        let xs = x_of(s);
        let gs = check_event(g(xs, &dense.at_fraction(s)))?;
        if gs == 0.0 {
            sb = s;
            break;
        }
        if (gs > 0.0) == (gb > 0.0) {
            // Same side as the new end: move it, and halve the stale old end's value
            // (Illinois) so that the bracket shrinks from both sides.
            sb = s;
            gb = gs;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        } else {
            sa = s;
            ga = gs;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        }
    }
    let y = if sb >= 1.0 { dense.at_fraction(1.0) } else { dense.at_fraction(sb) };
    Ok((x_of(sb), y))
}

// ---------------------------------------------------------------------------
// Coefficients of DOP853, from E. Hairer's dop853.f (version of 25 April 1996,
// small corrections 4 March 2002), as tabulated in Hairer, Nørsett & Wanner,
// "Solving Ordinary Differential Equations I", 2nd ed., Sec. II.10. The digits are
// those published; f64 keeps ~17 of them. The extended tableau has 16 stages:
// stages 1–12 are the method, stage 13 is f(x+h, y_new) (its row is b), and stages
// 14–16 exist only for the dense output. Verified in the unit tests below against
// all 200 order conditions up to order 8 (and those of the embedded and
// continuous formulas).
// ---------------------------------------------------------------------------

/// The weights of the 3rd-order formula b̂₃ on stages 1, 9 and 12 (bhh1..3).
#[allow(clippy::excessive_precision)]
const BHH: [f64; 3] =
    [0.244094488188976377952755905512, 0.733846688281611857341361741547, 0.220588235294117647058823529412e-1];

/// Nodes cᵢ of the 16 stages.
#[allow(clippy::excessive_precision)]
const C: [f64; 16] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
];
/// Runge–Kutta matrix of the 16 stages; row 12 (0-based) holds the weights b.
#[allow(clippy::excessive_precision)]
const A: [[f64; 16]; 16] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [
        5.26001519587677318785587544488e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        1.97250569845378994544595329183e-2,
        5.91751709536136983633785987549e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.95875854768068491816892993775e-2,
        0.0,
        8.87627564304205475450678981324e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.41365134159266685502369798665e-1,
        0.0,
        -8.84549479328286085344864962717e-1,
        9.24834003261792003115737966543e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.7037037037037037037037037037e-2,
        0.0,
        0.0,
        1.70828608729473871279604482173e-1,
        1.25467687566822425016691814123e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.7109375e-2,
        0.0,
        0.0,
        1.70252211019544039314978060272e-1,
        6.02165389804559606850219397283e-2,
        -1.7578125e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.70920001185047927108779319836e-2,
        0.0,
        0.0,
        1.70383925712239993810214054705e-1,
        1.07262030446373284651809199168e-1,
        -1.53194377486244017527936158236e-2,
        8.27378916381402288758473766002e-3,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        6.24110958716075717114429577812e-1,
        0.0,
        0.0,
        -3.36089262944694129406857109825,
        -8.68219346841726006818189891453e-1,
        2.75920996994467083049415600797e1,
        2.01540675504778934086186788979e1,
        -4.34898841810699588477366255144e1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        4.77662536438264365890433908527e-1,
        0.0,
        0.0,
        -2.48811461997166764192642586468,
        -5.90290826836842996371446475743e-1,
        2.12300514481811942347288949897e1,
        1.52792336328824235832596922938e1,
        -3.32882109689848629194453265587e1,
        -2.03312017085086261358222928593e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -9.3714243008598732571704021658e-1,
        0.0,
        0.0,
        5.18637242884406370830023853209,
        1.09143734899672957818500254654,
        -8.14978701074692612513997267357,
        -1.85200656599969598641566180701e1,
        2.27394870993505042818970056734e1,
        2.49360555267965238987089396762,
        -3.0467644718982195003823669022,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.27331014751653820792359768449,
        0.0,
        0.0,
        -1.05344954667372501984066689879e1,
        -2.00087205822486249909675718444,
        -1.79589318631187989172765950534e1,
        2.79488845294199600508499808837e1,
        -2.85899827713502369474065508674,
        -8.87285693353062954433549289258,
        1.23605671757943030647266201528e1,
        6.43392746015763530355970484046e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        5.42937341165687622380535766363e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        4.45031289275240888144113950566,
        1.89151789931450038304281599044,
        -5.8012039600105847814672114227,
        3.1116436695781989440891606237e-1,
        -1.52160949662516078556178806805e-1,
        2.01365400804030348374776537501e-1,
        4.47106157277725905176885569043e-2,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        5.61675022830479523392909219681e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        2.53500210216624811088794765333e-1,
        -2.46239037470802489917441475441e-1,
        -1.24191423263816360469010140626e-1,
        1.5329179827876569731206322685e-1,
        8.20105229563468988491666602057e-3,
        7.56789766054569976138603589584e-3,
        -8.298e-3,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.18346481635021405060768473261e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        2.83009096723667755288322961402e-2,
        5.35419883074385676223797384372e-2,
        -5.49237485713909884646569340306e-2,
        0.0,
        0.0,
        -1.08347328697249322858509316994e-4,
        3.82571090835658412954920192323e-4,
        -3.40465008687404560802977114492e-4,
        1.41312443674632500278074618366e-1,
        0.0,
        0.0,
    ],
    [
        -4.28896301583791923408573538692e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        -4.69762141536116384314449447206,
        7.68342119606259904184240953878,
        4.06898981839711007970213554331,
        3.56727187455281109270669543021e-1,
        0.0,
        0.0,
        0.0,
        -1.39902416515901462129418009734e-3,
        2.9475147891527723389556272149,
        -9.15095847217987001081870187138,
        0.0,
    ],
];
/// Weights of the 5th-order error estimate err5 (er1..er12).
#[allow(clippy::excessive_precision)]
const E5: [f64; 12] = [
    0.1312004499419488073250102996e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e+1,
    -0.4957589496572501915214079952,
    0.1664377182454986536961530415e+1,
    -0.3503288487499736816886487290,
    0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1,
    -0.2235530786388629525884427845e-1,
];
/// Dense-output coefficients d4j..d7j over the 16 stages.
#[allow(clippy::excessive_precision)]
const D: [[f64; 16]; 4] = [
    [
        -0.84289382761090128651353491142e+1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.56671495351937776962531783590,
        -0.30689499459498916912797304727e+1,
        0.23846676565120698287728149680e+1,
        0.21170345824450282767155149946e+1,
        -0.87139158377797299206789907490,
        0.22404374302607882758541771650e+1,
        0.63157877876946881815570249290,
        -0.88990336451333310820698117400e-1,
        0.18148505520854727256656404962e+2,
        -0.91946323924783554000451984436e+1,
        -0.44360363875948939664310572000e+1,
    ],
    [
        0.10427508642579134603413151009e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.24228349177525818288430175319e+3,
        0.16520045171727028198505394887e+3,
        -0.37454675472269020279518312152e+3,
        -0.22113666853125306036270938578e+2,
        0.77334326684722638389603898808e+1,
        -0.30674084731089398182061213626e+2,
        -0.93321305264302278729567221706e+1,
        0.15697238121770843886131091075e+2,
        -0.31139403219565177677282850411e+2,
        -0.93529243588444783865713862664e+1,
        0.35816841486394083752465898540e+2,
    ],
    [
        0.19985053242002433820987653617e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.38703730874935176555105901742e+3,
        -0.18917813819516756882830838328e+3,
        0.52780815920542364900561016686e+3,
        -0.11573902539959630126141871134e+2,
        0.68812326946963000169666922661e+1,
        -0.10006050966910838403183860980e+1,
        0.77771377980534432092869265740,
        -0.27782057523535084065932004339e+1,
        -0.60196695231264120758267380846e+2,
        0.84320405506677161018159903784e+2,
        0.11992291136182789328035130030e+2,
    ],
    [
        -0.25693933462703749003312586129e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.15418974869023643374053993627e+3,
        -0.23152937917604549567536039109e+3,
        0.35763911791061412378285349910e+3,
        0.93405324183624310003907691704e+2,
        -0.37458323136451633156875139351e+2,
        0.10409964950896230045147246184e+3,
        0.29840293426660503123344363579e+2,
        -0.43533456590011143754432175058e+2,
        0.96324553959188282948394950600e+2,
        -0.39177261675615439165231486172e+2,
        -0.14972683625798562581422125276e+3,
    ],
];

#[cfg(test)]
mod tests {
    //! Checks of the coefficient tables against the Runge–Kutta order conditions
    //! (Butcher's rooted trees), so that a mistyped digit cannot hide: a wrong
    //! coefficient breaks some condition far above rounding level.
    use super::*;

    /// A rooted tree, represented by what the order conditions need: its order |t|,
    /// its density γ(t), and its elementary weight at every stage, gᵢ(t).
    struct Tree {
        order: usize,
        gamma: f64,
        g: [f64; 16],
    }

    fn a_times(g: &[f64; 16]) -> [f64; 16] {
        let mut out = [0.0; 16];
        for (i, o) in out.iter_mut().enumerate() {
            *o = (0..16).map(|j| A[i][j] * g[j]).sum();
        }
        out
    }

    /// All rooted trees up to `max_order`: a tree of order n is a root with a multiset
    /// of subtrees whose orders add up to n − 1 (enumerated as non-increasing lists of
    /// (order, index) so that each multiset appears once).
    fn trees(max_order: usize) -> Vec<Vec<Tree>> {
        let mut by_order: Vec<Vec<Tree>> = vec![Vec::new(), vec![]];
        by_order[1].push(Tree { order: 1, gamma: 1.0, g: [1.0; 16] });
        for n in 2..=max_order {
            let mut lists = Vec::new();
            children(&by_order, n - 1, (n - 1, usize::MAX), &mut Vec::new(), &mut lists);
            let mut new = Vec::new();
            for list in lists {
                let mut g = [1.0; 16];
                let mut gamma = n as f64;
                for &(o, idx) in &list {
                    let child: &Tree = &by_order[o][idx];
                    let ag = a_times(&child.g);
                    for i in 0..16 {
                        g[i] *= ag[i];
                    }
                    gamma *= child.gamma;
                }
                new.push(Tree { order: n, gamma, g });
            }
            by_order.push(new);
        }
        by_order
    }

    fn children(
        by_order: &[Vec<Tree>],
        remaining: usize,
        max_key: (usize, usize),
        current: &mut Vec<(usize, usize)>,
        out: &mut Vec<Vec<(usize, usize)>>,
    ) {
        if remaining == 0 {
            out.push(current.clone());
            return;
        }
        for o in (1..=remaining.min(max_key.0)).rev() {
            for idx in 0..by_order[o].len() {
                if (o, idx) > max_key {
                    continue;
                }
                current.push((o, idx));
                children(by_order, remaining - o, (o, idx), current, out);
                current.pop();
            }
        }
    }

    fn weighted(w: &[f64; 16], t: &Tree) -> f64 {
        (0..16).map(|j| w[j] * t.g[j]).sum()
    }

    fn b() -> [f64; 16] {
        let mut b = [0.0; 16];
        b[..12].copy_from_slice(&A[12][..12]);
        b
    }

    #[test]
    fn tree_count_is_right() {
        let t = trees(8);
        let counts: Vec<usize> = t.iter().skip(1).map(Vec::len).collect();
        assert_eq!(counts, vec![1, 1, 2, 4, 9, 20, 48, 115]);
    }

    #[test]
    fn row_sums_equal_nodes() {
        for i in 0..16 {
            let s: f64 = A[i].iter().sum();
            assert!((s - C[i]).abs() < 1e-14, "row {i}: {s} vs {}", C[i]);
        }
    }

    #[test]
    fn all_order_conditions_up_to_8_hold() {
        let b = b();
        let mut worst: f64 = 0.0;
        for t in trees(8).iter().flatten() {
            let defect = (weighted(&b, t) - 1.0 / t.gamma).abs() * t.gamma;
            worst = worst.max(defect);
            assert!(defect < 1e-12, "order {} tree: defect {defect:e}", t.order);
        }
        assert!(worst < 1e-12);
    }

    #[test]
    fn method_is_not_of_order_9() {
        // Guard against a vacuous check: some 9th-order condition must fail.
        let b = b();
        let failed = trees(9)[9].iter().any(|t| (weighted(&b, t) * t.gamma - 1.0).abs() > 1e-6);
        assert!(failed);
    }

    #[test]
    fn error_estimators_vanish_on_low_order_trees() {
        let b = b();
        let mut e5 = [0.0; 16];
        e5[..12].copy_from_slice(&E5);
        let mut e3 = b;
        e3[0] -= BHH[0];
        e3[8] -= BHH[1];
        e3[11] -= BHH[2];
        let all = trees(8);
        for t in all.iter().flatten() {
            if t.order <= 5 {
                assert!(weighted(&e5, t).abs() < 1e-12, "err5 order {}", t.order);
            }
            if t.order <= 3 {
                assert!(weighted(&e3, t).abs() < 1e-12, "err3 order {}", t.order);
            }
        }
        // And they do not vanish identically (an estimator of zero would be useless).
        assert!(all[6].iter().any(|t| weighted(&e5, t).abs() > 1e-6));
        assert!(all[4].iter().any(|t| weighted(&e3, t).abs() > 1e-6));
    }

    /// Weights w(s) of the continuous extension, y(x + s h) = y + h Σ wⱼ(s) kⱼ, read
    /// off CONTD8 with r₁ = b, r₂ = e₁ − b, r₃ = 2b − e₁ − e₁₃, r₄₊ₘ = Dₘ.
    fn dense_weights(s: f64) -> [f64; 16] {
        let b = b();
        let s1 = 1.0 - s;
        let mut w = [0.0; 16];
        for j in 0..16 {
            let e1 = if j == 0 { 1.0 } else { 0.0 };
            let e13 = if j == 12 { 1.0 } else { 0.0 };
            let conpar = D[0][j] + s * (D[1][j] + s1 * (D[2][j] + s * D[3][j]));
            let r3 = 2.0 * b[j] - e1 - e13;
            w[j] = s * (b[j] + s1 * ((e1 - b[j]) + s * (r3 + s1 * conpar)));
        }
        w
    }

    #[test]
    fn dense_output_has_order_7() {
        let all = trees(8);
        for &s in &[0.1, 0.3, 0.5, 0.77, 1.0] {
            let w = dense_weights(s);
            for t in all.iter().flatten().filter(|t| t.order <= 7) {
                let want = s.powi(t.order as i32) / t.gamma;
                let defect = (weighted(&w, t) - want).abs() * t.gamma;
                assert!(defect < 1e-11, "s = {s}, order {}: {defect:e}", t.order);
            }
        }
        // Not order 8 in the interior (that is the published design: 7th order).
        let w = dense_weights(0.5);
        assert!(all[8].iter().any(|t| (weighted(&w, t) - 0.5f64.powi(8) / t.gamma).abs() * t.gamma > 1e-8));
    }

    #[test]
    fn truncated_dense_outputs_have_orders_6_and_5() {
        // Basis of Dense::error_at: removing s⁴(1−s)³·r₇ leaves exactly order 6, and
        // removing s³(1−s)³·r₆ as well leaves exactly order 5.
        let all = trees(8);
        for &s in &[0.3, 0.5, 0.8] {
            let s1 = 1.0 - s;
            for (dropped, order) in [(1, 6), (2, 5)] {
                let mut w = dense_weights(s);
                for (j, wj) in w.iter_mut().enumerate() {
                    *wj -= s.powi(4) * s1.powi(3) * D[3][j];
                    if dropped == 2 {
                        *wj -= s.powi(3) * s1.powi(3) * D[2][j];
                    }
                }
                let holds = |q: usize| {
                    all[q]
                        .iter()
                        .all(|t| ((weighted(&w, t) - s.powi(q as i32) / t.gamma) * t.gamma).abs() < 1e-11)
                };
                assert!((1..=order).all(holds), "s = {s}: order below {order}");
                assert!(!holds(order + 1), "s = {s}: order above {order}");
            }
        }
    }

    #[test]
    fn dense_output_error_falls_as_h_to_the_8() {
        // One step of y' = y cos x (y = exp(sin x)) from x = 0.3; the interpolant's
        // error at mid-step is O(h⁸).
        let mut f = |x: f64, y: &State<1>| y * x.cos();
        let exact = |x: f64| x.sin().exp();
        let x = 0.3;
        let y = State::<1>::new(exact(x));
        let mut errs = Vec::new();
        for &h in &[0.4, 0.2, 0.1] {
            let mut rhs = Rhs { f: &mut f, count: 0 };
            let k1 = rhs.eval(x, &y);
            let st = stages(&mut rhs, x, x + h, &y, &k1, h).unwrap();
            let k13 = rhs.eval(x + h, &st.y_new);
            let d = st.dense(&mut rhs, x, &y, &k13, h).unwrap();
            assert_eq!(rhs.count, 16);
            errs.push((d.at(x + 0.5 * h)[0] - exact(x + 0.5 * h)).abs());
        }
        for w in errs.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(order > 7.3 && order < 9.5, "observed {order} from {errs:?}");
        }
    }
}
