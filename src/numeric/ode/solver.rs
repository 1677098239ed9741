//! The public face of the integrator: the settings [`Dop853`], their validation, and
//! the entry points `solve`, `solve_until`, `solve_with_global_estimate` and
//! `fixed_steps`, each a thin wrapper around the driver.

use super::driver::{check_state, integrate, Problem, Record, Run, Settings, METHOD};
use super::event::EventFn;
use super::solution::Solution;
use super::step::{is_finite, stages, Rhs, Tolerance, Trial};
use super::State;
use crate::error::{check, Error, Range};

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
        let run = self.run(&mut f, None, Problem { x0, y0, x_out }, 1.0)?;
        Ok(run.into_solution(Record::total_error))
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
        let run = self.run(&mut f, Some(&mut g), Problem { x0, y0, x_out }, 1.0)?;
        Ok(run.into_solution(Record::total_error))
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
        let problem = Problem { x0, y0, x_out };
        let coarse = self.run(&mut f, None, problem, 1.0)?;
        let mut fine = self.run(&mut f, None, problem, GLOBAL_ESTIMATE_REFINEMENT)?;
        // Both runs see the same x_out and no event, so their records line up.
        for (r, c) in fine.records.iter_mut().zip(&coarse.records) {
            r.local = (r.y - c.y).abs();
        }
        fine.evaluations = fine.evaluations.saturating_add(coarse.evaluations);
        fine.steps = fine.steps.saturating_add(coarse.steps);
        fine.rejected = fine.rejected.saturating_add(coarse.rejected);
        Ok(fine.into_solution(Record::total_error))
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
            let stages = stages(&mut rhs, &Trial { x, x_new, h: hi, y: &y, k1: &k1 });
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

    /// The one setup path of the adaptive entry points: validates these fields, then
    /// runs the driver with both tolerances divided by `refinement` (`1.0` for the
    /// tolerances as given, which leaves them bit-for-bit unchanged).
    fn run<const N: usize, F>(
        &self,
        f: &mut F,
        event: Option<EventFn<'_, N>>,
        problem: Problem<'_, N>,
        refinement: f64,
    ) -> Result<Run<N>, Error>
    where
        F: FnMut(f64, &State<N>) -> State<N>,
    {
        self.validate()?;
        let settings = Settings {
            tol: Tolerance { rtol: self.rtol / refinement, atol: self.atol / refinement },
            max_steps: self.max_steps,
            first_step: self.initial_step,
        };
        integrate(f, event, problem, settings)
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
