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
//!
//! # Layout
//! One concept per file, the building blocks first:
//! * `tableau.rs` — the coefficients (method, error estimators, dense output);
//! * `step.rs` — one step: the twelve stages, the update, the error norm;
//! * `dense.rs` — the continuous extension of an accepted step;
//! * `controller.rs` — the step-size controller (first step, after an accepted
//!   step, after a rejected one);
//! * `event.rs` — locating a sign change of an event function inside a step;
//! * `driver.rs` — the integration loop, with one rejection path;
//! * `solution.rs`, `solver.rs` — the public types and entry points.
//!
//! It depends on nothing in the crate but [`crate::error`].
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
//! * Same steps as Hairer's `dop853.f` (compiled with gfortran, default controller
//!   settings, stiffness test off): on the Arenstorf orbit of his `dr_dop853.f` at
//!   `rtol = atol = 1e-7, 1e-10, 1e-13` and with a given first step, on `y' = −y`
//!   forward and backward and on `φ' = φ(1−φ)`, `V' = −√(zφ)`, the numbers of
//!   accepted steps, of all attempted steps and of evaluations are the Fortran's
//!   exactly (e.g. Arenstorf at 1e-7: 83 accepted, 33 rejected, 1361 evaluations;
//!   `tests/data/dop853_counts.json`). Only the bookkeeping differs: `dop853.f`
//!   leaves rejections before the first accepted step out of `NREJCT` (here 32, not
//!   33), and adds one to `NFCN` for the unused `HINIT` call when the first step is
//!   given; [`Solution::rejected`] and [`Solution::evaluations`] count what happened.
//!   The end values agree to 1e-15 relative (2e-10 on the Arenstorf orbit, which
//!   amplifies the rounding differences of a different order of operations).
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

mod controller;
mod dense;
mod driver;
mod event;
#[cfg(test)]
mod order_conditions;
mod solution;
mod solver;
mod step;
mod tableau;

pub use solution::{Event, Solution};
pub use solver::{Dop853, GLOBAL_ESTIMATE_REFINEMENT, MIN_RTOL};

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
