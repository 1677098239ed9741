//! Cumulative integration at many points: $I_i = I_0 + \int_{x_0}^{x_i} g\\,dx$ for a sorted
//! grid $x_0 \le x_1 \le \dots$, by piecewise Chebyshev interpolation.
//!
//! A profile of 10⁴ depths integrated interval by interval costs a rule's worth of calls
//! per interval (≈115 for tanh-sinh, ≥ 3 for any Gauss rule), although g is smooth on a
//! scale much wider than the grid. Here g is sampled on panels chosen by g's smoothness
//! alone — 33 Chebyshev–Lobatto points, every other one of which gives a 17-point
//! interpolant to compare with — its antiderivative is built in Chebyshev coefficients,
//! and each grid point costs one Clenshaw recurrence (at most 34 terms, those above an
//! ulp of the panel) and no call of g.
//!
//! A panel [a, b] is accepted when the antiderivatives of the 17- and 33-point
//! interpolants differ by at most `rel_tol` times the running value at a (the bound
//! Σ|ΔC_k| over their coefficients, so it holds at every point of the panel), and when
//! the panel adds at most 8 times that running value: the Clenshaw sum's rounding is a
//! few ulps of the panel's whole contribution, so this keeps every point's *relative*
//! error at the ulp level even where the running value is small (an exponential tail).
//! Otherwise it is halved. The running value must therefore not start at zero.
//!
//! The work is capped: after `max_evaluations` calls of g no panel is halved again, each
//! is accepted as it stands and the result says `converged: false` (a caller turns that
//! into an error or an estimate). Without the cap, an integrand that no panel resolves
//! (parameters near the ends of the floating-point range: a `verify` found by fuzzing took
//! 428 s) halves to the depth limit everywhere, 2⁴⁸ panels in the worst case.
//!
//! Why here and not a crate: `quadrature` 0.1.2 integrates one interval at a time, and
//! `cheby` 0.4 builds a Chebyshev antiderivative on one fixed domain but has no panels
//! adapted to a tolerance relative to a running sum, which is what keeps a tail's digits.

/// Points per panel: n + 1 Chebyshev–Lobatto points cos(πk/n).
const N: usize = 32;

/// Halvings of the first panel before a panel is accepted unconverged.
const MAX_DEPTH: u32 = 48;

/// The cumulative integrator.
///
/// ```
/// use granshear::numeric::cumulative::Cumulative;
/// let x: Vec<f64> = (0..=100).map(|i| i as f64 / 10.0).collect();
/// let r = Cumulative::default().accumulate(|x| (-x).exp(), &x, 1.0);
/// // 1 + ∫₀ˣ e^{−t} dt = 2 − e^{−x}
/// assert!(r.converged && x.iter().zip(&r.values).all(|(x, v)| (v - (2.0 - (-x).exp())).abs() < 1e-15));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cumulative {
    /// Tolerance on each panel's contribution, relative to the running value where it starts.
    pub rel_tol: f64,
    /// Calls of g after which no panel is halved again (the result is then unconverged).
    pub max_evaluations: u32,
}

impl Default for Cumulative {
    /// rel_tol = 1e-14; at most 2¹⁶ panels' worth of calls of g (2 162 688).
    fn default() -> Self {
        Cumulative { rel_tol: 1e-14, max_evaluations: (N as u32 + 1) << 16 }
    }
}

/// The running integral at every grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct CumulativeIntegral {
    /// I_0 + ∫_{x_0}^{x_i} g for each grid point.
    pub values: Vec<f64>,
    /// An estimate of the absolute error of the last value (the sum over panels), meant
    /// to bound the error of every value.
    pub error_estimate: f64,
    /// How many times g was called.
    pub evaluations: u32,
    /// Whether every panel met the tolerance.
    pub converged: bool,
}

/// cos(πj/N) for j = 0..2N, so that cos(πjk/N) = COS[jk mod 2N].
fn cosines() -> [f64; 2 * N] {
    std::array::from_fn(|j| (std::f64::consts::PI * j as f64 / N as f64).cos())
}

/// The antiderivative on [−1, 1], zero at −1, of the interpolant of `values` at the
/// n + 1 points cos(πk/n) (n = N/step, the values taken every `step`-th one): with
/// g ≈ Σ c_j T_j, ∫ T_0 = T_1, ∫ T_1 = T_2/4, ∫ T_j = T_{j+1}/(2(j+1)) − T_{j−1}/(2(j−1)).
fn antiderivative(values: &[f64; N + 1], step: usize, cos: &[f64; 2 * N]) -> [f64; N + 2] {
    let n = N / step;
    let mut c = [0.0; N + 3];
    for (j, cj) in c.iter_mut().enumerate().take(n + 1) {
        // c_j = (2/n) Σ'' g_k cos(πjk/n), halved again at j = 0 and j = n.
        let mut sum = 0.5 * (values[0] + values[N] * if j % 2 == 0 { 1.0 } else { -1.0 });
        for k in 1..n {
            sum += values[k * step] * cos[(j * k * step) % (2 * N)];
        }
        *cj = sum * 2.0 / n as f64 * if j == 0 || j == n { 0.5 } else { 1.0 };
    }
    let mut big = [0.0; N + 2];
    big[1] = c[0] - 0.5 * c[2];
    for k in 2..=n + 1 {
        big[k] = (c[k - 1] - c[k + 1]) / (2 * k) as f64;
    }
    big[0] = -(1..=n + 1).map(|k| if k % 2 == 0 { big[k] } else { -big[k] }).sum::<f64>();
    big
}

/// Σ C_k T_k(t) by Clenshaw's recurrence.
fn clenshaw(coefficients: &[f64], t: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in coefficients[1..].iter().rev() {
        let b0 = ck + 2.0 * t * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    coefficients[0] + t * b1 - b2
}

impl Cumulative {
    /// I_0 + ∫_{x_0}^{x_i} g dx at every x_i of the sorted, finite grid `x`, for a start
    /// value I_0 ≠ 0 (see the module docs). An unsorted or non-finite grid gives NaN values.
    ///
    /// ```
    /// use granshear::numeric::cumulative::Cumulative;
    /// let r = Cumulative::default().accumulate(|x| x.sqrt(), &[1.0, 2.0, 4.0], 2.0 / 3.0);
    /// assert!((r.values[2] - 16.0 / 3.0).abs() < 1e-14);
    /// ```
    pub fn accumulate(&self, g: impl Fn(f64) -> f64, x: &[f64], start: f64) -> CumulativeIntegral {
        let mut values = vec![f64::NAN; x.len()];
        let mut result =
            CumulativeIntegral { values: Vec::new(), error_estimate: 0.0, evaluations: 0, converged: true };
        let (Some(&first), Some(&last)) = (x.first(), x.last()) else {
            result.values = values;
            return result;
        };
        if x.iter().any(|v| !v.is_finite()) || x.windows(2).any(|w| w[1] < w[0]) {
            result.values = values;
            result.converged = false;
            return result;
        }
        let cos = cosines();
        let mut running = start;
        let mut next = 0; // the first grid point not yet given a value
        while next < x.len() && x[next] == first {
            values[next] = start;
            next += 1;
        }
        // Panels still to do, the next one on top: (a, b, depth).
        let mut stack = vec![(first, last, 0u32)];
        while let Some((a, b, depth)) = stack.pop() {
            if b <= a {
                continue;
            }
            let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
            let samples: [f64; N + 1] = std::array::from_fn(|k| g(mid + half * cos[k]));
            result.evaluations += (N + 1) as u32;
            let fine = antiderivative(&samples, 1, &cos);
            let coarse = antiderivative(&samples, 2, &cos);
            let difference: f64 = fine.iter().zip(&coarse).map(|(f, c)| (f - c).abs()).sum::<f64>() * half;
            let added = half * fine.iter().sum::<f64>();
            let scale = running.abs();
            let accurate = difference <= self.rel_tol * scale && added.abs() <= 8.0 * scale;
            let tiny = half <= 4.0 * f64::EPSILON * a.abs().max(b.abs());
            let spent = result.evaluations >= self.max_evaluations;
            if !accurate && depth < MAX_DEPTH && !tiny && !spent && difference.is_finite() {
                stack.push((mid, b, depth + 1));
                stack.push((a, mid, depth + 1));
                continue;
            }
            if !accurate {
                result.converged = false;
            }
            // Trailing coefficients below an ulp of the panel's scale change no value: a
            // smooth panel needs 15–20 of the 34 in each point's recurrence.
            let magnitude: f64 = fine.iter().map(|c| c.abs()).sum();
            let used =
                fine.iter().rposition(|c| c.abs() > 0.25 * f64::EPSILON * magnitude).map_or(1, |k| k + 1);
            while next < x.len() && x[next] <= b {
                let t = ((x[next] - mid) / half).clamp(-1.0, 1.0);
                values[next] = running + half * clenshaw(&fine[..used], t);
                next += 1;
            }
            running += added;
            let rounding = 4.0 * N as f64 * f64::EPSILON * half * magnitude;
            result.error_estimate += difference + rounding;
        }
        result.values = values;
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_work_is_capped_and_then_unconverged() {
        // A jump, which takes some 50 halvings to resolve to 1e-14: capped at 10 panels, the
        // panel across it is accepted as it is.
        let g = |x: f64| if x < 0.3 { 1.0 } else { 2.0 };
        let capped = Cumulative { max_evaluations: 10 * (N as u32 + 1), ..Cumulative::default() };
        let r = capped.accumulate(g, &[0.0, 1.0], 1.0);
        assert!(!r.converged);
        // The cap is checked before each halving: past it, only the panels already on the
        // stack (at most one per level) are evaluated.
        assert!(r.evaluations <= (10 + MAX_DEPTH + 1) * (N as u32 + 1), "{}", r.evaluations);
        assert!((r.values[1] - 2.7).abs() < 0.05, "{}", r.values[1]);
        // The default resolves the same jump: the cap is far above what it needs.
        let r = Cumulative::default().accumulate(g, &[0.0, 1.0], 1.0);
        assert!(r.evaluations < Cumulative::default().max_evaluations);
    }

    #[test]
    fn polynomials_of_degree_16_are_exact_on_one_panel() {
        // Both interpolants (17 and 33 points) are exact, so the first panel is accepted.
        let g = |x: f64| 17.0 * x.powi(16);
        let r = Cumulative::default().accumulate(g, &[0.0, 0.5, 1.0], 1.0);
        assert_eq!(r.evaluations, (N + 1) as u32);
        assert!((r.values[2] - 2.0).abs() < 1e-15 && (r.values[1] - (1.0 + 0.5f64.powi(17))).abs() < 1e-15);
    }

    #[test]
    fn an_exponential_tail_keeps_its_relative_digits() {
        // ∫ from −x to ∞ of e^{−t}: values from e^{−50} to 1, each to a few ulps.
        let x: Vec<f64> = (0..=1000).map(|i| -50.0 + 0.05 * i as f64).collect();
        let r = Cumulative::default().accumulate(|t| t.exp(), &x, (-50f64).exp());
        for (x, v) in x.iter().zip(&r.values) {
            assert!(((v - x.exp()) / x.exp()).abs() < 1e-14, "{x}: {v}");
        }
        assert!(r.converged);
    }

    #[test]
    fn an_unsorted_grid_gives_nan() {
        let r = Cumulative::default().accumulate(|t| t, &[0.0, 2.0, 1.0], 1.0);
        assert!(!r.converged && r.values.iter().all(|v| v.is_nan()));
    }
}
