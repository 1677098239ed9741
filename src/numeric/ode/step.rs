//! One step of DOP853: the twelve stages from `(x, y)`, the 8th-order update and the
//! embedded 5th- and 3rd-order error estimates, with the error norm of `dop853.f`.
//!
//! Nothing here decides whether a step is accepted or how long the next one is
//! (that is `controller.rs`), nor computes the dense output (`dense.rs`). The
//! arithmetic follows the Fortran's order of operations closely enough that the
//! counts of steps and evaluations agree with it (`tests/numeric_ode.rs`), and is
//! kept bit-for-bit: every number in `reports/` depends on it.

use super::tableau::{A, BHH, C, E5};
use super::State;

/// The tolerances a run works to (those of [`super::Dop853`], or tightened by
/// [`super::GLOBAL_ESTIMATE_REFINEMENT`] for the reference run).
#[derive(Debug, Clone, Copy)]
pub(super) struct Tolerance {
    pub(super) rtol: f64,
    pub(super) atol: f64,
}

/// Counts calls of the right-hand side.
pub(super) struct Rhs<'a, F> {
    pub(super) f: &'a mut F,
    pub(super) count: u32,
}

impl<F> Rhs<'_, F> {
    pub(super) fn eval<const N: usize>(&mut self, x: f64, y: &State<N>) -> State<N>
    where
        F: FnMut(f64, &State<N>) -> State<N>,
    {
        self.count = self.count.saturating_add(1);
        (self.f)(x, y)
    }
}

pub(super) fn is_finite<const N: usize>(y: &State<N>) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// The twelve stages of one step from `(x, y)` with `k[0] = f(x, y)`, and what is
/// derived from them (see [`stages`]).
pub(super) struct Stages<const N: usize> {
    /// The stages `kⱼ`; slots 12–15 are filled only by the dense output.
    pub(super) k: [State<N>; 16],
    pub(super) y_new: State<N>,
    /// The 5th-order (`err5`) and 3rd-order (`err3`) error vectors of dop853.f, per
    /// unit step (multiply by `h`).
    pub(super) err5: State<N>,
    pub(super) err3: State<N>,
    /// `|h|·Σ|bⱼ||kⱼ|`, the magnitude of the terms summed into the update (for the
    /// rounding bound).
    pub(super) update_magnitude: State<N>,
    /// The state at which stage 12 was evaluated (at `x + h`, like `y_new`).
    pub(super) y12: State<N>,
}

/// One step to attempt: from `(x, y)` with `k1 = f(x, y)` to `x_new`, with `h` the
/// step as the formulas use it (`x_new − x` up to rounding; exactly the difference of
/// the two abscissae for [`super::Dop853::fixed_steps`]).
#[derive(Clone, Copy)]
pub(super) struct Trial<'a, const N: usize> {
    pub(super) x: f64,
    pub(super) x_new: f64,
    pub(super) h: f64,
    pub(super) y: &'a State<N>,
    pub(super) k1: &'a State<N>,
}

/// Computes the stages of the step `trial`. `None` if `f` returned a non-finite value
/// or the update is not finite.
pub(super) fn stages<const N: usize, F>(rhs: &mut Rhs<'_, F>, trial: &Trial<'_, N>) -> Option<Stages<N>>
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let Trial { x, x_new, h, y, k1 } = *trial;
    let mut k = [State::<N>::zeros(); 16];
    k[0] = *k1;
    let mut y12 = *y;
    // Stages 2–12 (slots 1–11).
    for (i, c) in C.iter().enumerate().take(12).skip(1) {
        // c₁₂ = 1: evaluate at the step end itself, which for the last step is x_end
        // exactly, so f is never called beyond it because of rounding in x + h.
        let xi = if i == 11 { x_new } else { x + c * h };
        let yi = eval_stage(rhs, &mut k, i, xi, y, h)?;
        if i == 11 {
            y12 = yi;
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

/// Evaluates stage `i` at abscissa `xi`: `k[i] = f(xi, yᵢ)` with `yᵢ` the
/// [`stage_state`]; returns `yᵢ`, or `None` if `k[i]` is not finite. The one stage
/// evaluation of the step and of the dense output's extra stages.
pub(super) fn eval_stage<const N: usize, F>(
    rhs: &mut Rhs<'_, F>,
    k: &mut [State<N>; 16],
    i: usize,
    xi: f64,
    y: &State<N>,
    h: f64,
) -> Option<State<N>>
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let yi = stage_state(y, k, &A[i], i, h);
    k[i] = rhs.eval(xi, &yi);
    is_finite(&k[i]).then_some(yi)
}

/// `y + h Σ_{j<i} a_j k_j`.
pub(super) fn stage_state<const N: usize>(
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
    pub(super) fn growth_rate(&self, k13: &State<N>) -> Option<f64> {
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
    ///
    /// With `skᵢ = atol + rtol·max(|yᵢ|, |y_newᵢ|)`, `‖e‖² = Σ(eᵢ/skᵢ)²`:
    /// `err = |h|·‖err5‖² / √(N·(‖err5‖² + 0.01·‖err3‖²))`.
    pub(super) fn error(&self, y: &State<N>, h: f64, tol: Tolerance) -> (f64, State<N>) {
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
}
