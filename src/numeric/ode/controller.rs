//! Step-size control of DOP853: the first step (Hairer's `HINIT`), the next step
//! after an accepted one, and the retry after a rejected one.
//!
//! One controller, that of `dop853.f` with its default settings: safety factor
//! `SAFE = 0.9`, `0.333 ≤ h_new/h ≤ 6`, exponent `1/8` (`BETA = 0`, no Lund
//! stabilisation), no growth right after a rejection, `|h| ≤ HMAX = |x_end − x0|`.
//! The one addition is the retry after a non-finite right-hand side, which has no
//! error estimate to size it. `tests/numeric_ode.rs` pins the resulting numbers of
//! accepted and rejected steps and of evaluations against the Fortran's.

use super::step::{is_finite, Rhs, Tolerance};
use super::State;

// Step-size control constants of dop853.f: safety factor, and the bounds
// 0.333 ≤ h_new/h ≤ 6 (stored as the bounds of h/h_new).
const SAFE: f64 = 0.9;
const FACC1: f64 = 1.0 / 0.333;
const FACC2: f64 = 1.0 / 6.0;
/// Shrink factor after a step in which `f` returned a non-finite value: there is no
/// error estimate to size the retry, so back off firmly.
const NON_FINITE_SHRINK: f64 = 0.25;

/// The interval of integration: from `x0` to `x_end`, in direction `dir` (+1, −1, or
/// 0 when it is empty), of length `span = |x_end − x0|` (dop853.f's `HMAX`).
#[derive(Debug, Clone, Copy)]
pub(super) struct Interval {
    pub(super) x0: f64,
    pub(super) x_end: f64,
    pub(super) dir: f64,
    pub(super) span: f64,
}

/// Why a step was rejected; each cause sizes the retry its own way.
#[derive(Debug, Clone, Copy)]
pub(super) enum Rejection {
    /// `f` returned a non-finite value in a stage, the FSAL evaluation or the dense
    /// output's extra stages (or the update overflowed).
    NonFiniteRhs,
    /// Every evaluation was finite but the error norm is NaN.
    NonFiniteError,
    /// The error test failed: `err > 1`, with `fac11 = err^(1/8)`.
    ErrorTooLarge { fac11: f64 },
}

impl Rejection {
    /// The step to retry with after a rejected step of size `h`: shrunk by the error
    /// (`h / min(1/0.333, err^(1/8)/0.9)`, at most 3× shorter), or 4× shorter when
    /// there is no usable error.
    pub(super) fn retry(self, h: f64) -> f64 {
        match self {
            Rejection::NonFiniteRhs | Rejection::NonFiniteError => h * NON_FINITE_SHRINK,
            Rejection::ErrorTooLarge { fac11 } => h / FACC1.min(fac11 / SAFE),
        }
    }
}

/// `err^(1/8)`, the factor by which the error says the step is too long
/// (dop853.f's `FAC11`).
pub(super) fn error_factor(err: f64) -> f64 {
    err.powf(1.0 / 8.0)
}

/// The step after an accepted step of size `h` with error factor `fac11`:
/// `h / clamp(fac11/0.9, 1/6, 1/0.333)`, no longer than `|h|` if the previous attempt
/// was rejected, and never longer than the whole interval.
pub(super) fn next_step(h: f64, fac11: f64, after_rejection: bool, interval: &Interval) -> f64 {
    let dir = interval.dir;
    let mut h_new = h / (fac11 / SAFE).clamp(FACC2, FACC1);
    if after_rejection {
        // Right after a rejection, do not grow the step again at once.
        h_new = h_new.abs().min(h.abs()) * dir;
    }
    // dop853.f's HMAX: never more than the whole interval.
    if h_new.abs() > interval.span {
        h_new = interval.span * dir;
    }
    h_new
}

/// Hairer's HINIT: a first step such that `h⁸·max(‖f‖, ‖f'‖) ≈ 0.01` in the scaled
/// norm, never more than the whole interval. Returns a magnitude; `f0 = f(x0, y0)`.
pub(super) fn initial_step<const N: usize, F>(
    rhs: &mut Rhs<'_, F>,
    interval: &Interval,
    y0: &State<N>,
    f0: &State<N>,
    tol: Tolerance,
) -> f64
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let Interval { x0, x_end, dir, span: h_max } = *interval;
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
