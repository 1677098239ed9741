//! What a run returns: the solution at the output points, its error estimates and
//! cost counters, and the event that stopped it (if any).

use super::State;

/// Where an event function changed sign (see [`Dop853::solve_until`](super::Dop853::solve_until)).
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
    /// From [`Dop853::solve`](super::Dop853::solve) and [`Dop853::solve_until`](super::Dop853::solve_until), a propagated sum of local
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
    /// From [`Dop853::solve_with_global_estimate`](super::Dop853::solve_with_global_estimate): the difference from a run at
    /// tighter tolerances (see there), a sharper estimate that includes propagation
    /// whatever its form.
    pub error_estimate: f64,
    /// The event that stopped the integration, from [`Dop853::solve_until`](super::Dop853::solve_until); `None`
    /// if no event function was given or it never changed sign.
    pub event: Option<Event<N>>,
}
