//! The polylogarithm `Li_s(x) = Σ_{k≥1} x^k/k^s` of real order `s ≥ 1/2` and
//! real argument `−1/2 ≤ x < 1`, and the log-power integral of the heap
//! closure, `I_a(x) = ∫₀¹ (−ln t)^a/(1 − x t) dt = Γ(a+1) Li_{a+1}(x)/x`.
//!
//! # Method
//!
//! Two branches, chosen by cost:
//!
//! * **Direct series** `Li_s(x)/x = Σ_{k=1}^{K} x^{k−1} k^{−s}`, summed by
//!   Horner's rule with fused multiply-adds from the smallest term up, `K`
//!   chosen so that the neglected tail is below `2⁻⁵⁶` of the sum. For integer
//!   and half-integer `s` (the closure's `s = 3/2, 5/2`) the powers are
//!   `1/(k^m √k)`, ≈ 4 ns a term; otherwise `powf`, ≈ 12 ns. Used while
//!   `K ≤ 180` (integer and half-integer `s`: `x ≤ 0.799`) or `K ≤ 80`
//!   (other `s`: `x ≤ 0.603`), where the branches cost the same; at large `s`
//!   further (`k^{−s}` alone bounds the tail: all `x` once `s ≳ 8.1` or
//!   `s ≳ 9.4`), and always for `x ≤ 0`.
//! * **Expansion about `x = 1`** in `μ = ln x` (convergent for `|μ| < 2π`),
//!   `Li_s(e^μ) = Γ(1−s)(−μ)^{s−1} + Σ_{k≥0} ζ(s−k) μ^k/k!`.
//!   With `n = max(1, ⌈s − 3/4⌉)` and `ε = s − n ∈ [−1/2, 3/4]`, the pole of
//!   `ζ(s−k)` at `k = n−1` cancels the pole of `Γ(1−s)`; the two are combined
//!   analytically into
//!   `μ^{n−1}/(n−1)! · [ (ζ(1+ε) − 1/ε) − expm1(g)/ε ]`,
//!   `g = ln Γ(1−ε) − Σ_{j=1}^{n−1} ln(1+ε/j) + ε ln(−μ)`,
//!   which is smooth in `ε` and equals the harmonic-number form
//!   `μ^{n−1}/(n−1)! · (H_{n−1} − ln(−μ))` at integer `s` (ε = 0). So integer
//!   and near-integer orders are as accurate as any other. The terms `k > n`
//!   use the functional equation, `ζ(ε−j) = 2 sin(π(ε−j)/2) (2π)^{ε−j−1}
//!   Γ(1−ε+j) ζ(1−ε+j)`, with `Γ` and the powers of `μ/2π` by recurrence.
//!
//! `s = 1` is `−ln(1 − x)` exactly, by `ln_1p`.
//!
//! The typical closure arguments `x ≈ 0.1–0.3` take 15–35 direct terms,
//! ≈ 150 ns at `s = 3/2, 5/2`; the expansion about 1 costs 0.3–1.1 µs.
//!
//! # Accuracy
//!
//! Measured against 50-digit `mpmath` (`tests/special_functions.rs` asserts
//! 1e-15 and prints the maxima, over ≈ 3000 grid and random cases): relative
//! error ≤ 2.3e-16 on the direct series and ≤ 3.9e-16 on the expansion about 1
//! (worst near integer `s`, e.g. `s = 1.0000001`, `x = 0.99`, and at
//! `s = 1/2`, `x → 1`), for `polylog` and `polylog_over_x`; ≤ 3.9e-16 for
//! `log_power_integral`.
//!
//! # Domain
//!
//! Outside `s ≥ 1/2` (finite) and `−1/2 ≤ x < 1` every function here returns
//! NaN; callers validate their parameters first. Negative `x` below `−1/2` is
//! not supported: there the duplication formula
//! `Li_s(x) = 2^{1−s} Li_s(x²) − Li_s(−x)` cancels badly for `s ≤ 1`, and the
//! closure never needs it.

use super::double_double::DoubleDouble;
use super::zeta::{gamma_1p, ln_gamma_1p, two_pi_power_shifted, zeta_finite_part, ZetaLadder};

/// Relative truncation tolerance of both series, `2⁻⁵⁶ ≈ 1.4e-17`.
const TOL: f64 = 1.387_778_780_781_445_7e-17;
/// Direct-series term budget for integer and half-integer `s` (`k^{−s}` by a
/// square root and a division, ≈ 4 ns a term), reached at `x = 0.799`:
/// there both branches take ≈ 0.8 µs. Nearer 0 the expansion about 1 would
/// also be less accurate for large `s`, whose terms alternate and cancel by a
/// factor `≈ e^{2|μ|}`.
const MAX_TERMS_FAST: f64 = 180.0;
/// Direct-series term budget for other `s` (`powf`, ≈ 12 ns a term), reached
/// at `x = 0.603`, where both branches take ≈ 1 µs.
const MAX_TERMS_GENERAL: f64 = 80.0;
/// `ln(TOL·(1 − 0.8))`: the tail bound `|x|^K/(1−|x|)` only decides `K`
/// within the budgets, i.e. for `|x| < 0.8` (beyond, `K` exceeds them or the
/// bound from `s` is smaller), so `1/(1−|x|) ≤ 5` saves a logarithm.
const LN_TOL_TAIL: f64 = -40.425_680_023_791_04;
/// Largest order sent to the expansion about 1 (its coefficient array holds
/// `n ≤ 16` terms). The term budgets already keep every `s ≳ 9.4` on the
/// direct series, where `k^{−s}` alone bounds the tail; this makes it explicit.
const S_NEAR_ONE_MAX: f64 = 16.0;
/// `2π`.
const TWO_PI: f64 = std::f64::consts::TAU;
/// `ζ(5/4)`, the largest `ζ(τ)` the functional-equation tail meets (`τ ≥ 5/4`).
const ZETA_FIVE_QUARTERS: f64 = 4.595_111_825_842_944;

/// How `k^{−s}` is computed in the direct series.
#[derive(Clone, Copy)]
enum InversePower {
    /// `s = m`: `1/k^m` (exact power while `k^m < 2⁵³`).
    Integer(i32),
    /// `s = m + 1/2`: `1/(k^m √k)`.
    HalfInteger(i32),
    /// Any other `s`: `k.powf(−s)`.
    General(f64),
}

impl InversePower {
    fn new(s: f64) -> Self {
        let two_s = 2.0 * s;
        // For huge s the cast saturates and k^m overflows: k^{−s} = 0 for
        // k ≥ 2, which is the correctly rounded value.
        if two_s == two_s.floor() {
            let m = s.floor() as i32;
            if s == s.floor() {
                InversePower::Integer(m)
            } else {
                InversePower::HalfInteger(m)
            }
        } else {
            InversePower::General(s)
        }
    }

    #[inline]
    fn at(self, k: f64) -> f64 {
        match self {
            InversePower::Integer(m) => 1.0 / k.powi(m),
            InversePower::HalfInteger(m) => 1.0 / (k.powi(m) * k.sqrt()),
            InversePower::General(s) => k.powf(-s),
        }
    }

    /// Term budget of the direct series for this way of computing `k^{−s}`.
    fn max_terms(self) -> f64 {
        match self {
            InversePower::General(_) => MAX_TERMS_GENERAL,
            _ => MAX_TERMS_FAST,
        }
    }
}

/// Number `K` of direct-series terms for which the neglected tail
/// `Σ_{k>K} |x|^{k−1} k^{−s}` is below `TOL` (the sum itself is ≥ 1 − |x|/√2).
///
/// Two bounds, the smaller wins: from `|x|`, tail `≤ |x|^K/(1−|x|)`; from `s`
/// (for `s > 1`), tail `≤ ∫_K^∞ t^{−s} dt = K^{1−s}/(s−1)`.
fn direct_terms(s: f64, ax: f64) -> f64 {
    let by_x = LN_TOL_TAIL / ax.ln();
    let by_s = if s > 1.0 { (TOL * (s - 1.0)).powf(-1.0 / (s - 1.0)) } else { f64::INFINITY };
    by_x.min(by_s).ceil().max(1.0)
}

/// `Σ_{k=1}^{K} x^{k−1} k^{−s}` by Horner's rule, smallest term first.
fn series_over_x(power: InversePower, x: f64, terms: f64) -> f64 {
    let mut k = terms;
    let mut acc = power.at(k);
    while k > 1.0 {
        k -= 1.0;
        acc = acc.mul_add(x, power.at(k));
    }
    acc
}

/// `Li_s(x)` from the expansion about `x = 1` (see the module docs), for
/// `0 < x < 1` and `s = n + ε` as split by [`split_order`], `s < 16`.
fn near_one(n: f64, eps: f64, x: f64) -> f64 {
    let mu = x.ln();
    let ln_minus_mu = (-mu).ln();
    let nu = n as usize;

    // coef[k] = μ^k/k! for k ≤ n (n ≤ 16 here).
    let mut coef = [0.0; S_NEAR_ONE_MAX as usize + 2];
    let mut c = 1.0;
    for (k, slot) in coef.iter_mut().enumerate().take(nu + 1) {
        if k > 0 {
            c *= mu / k as f64;
        }
        *slot = c;
    }

    // Head: k = n−2, …, 0, i.e. ζ(s−k) = ζ(ε+2), ζ(ε+3), …, ζ(s) (all > 7/4).
    let mut acc = DoubleDouble::from(0.0);
    if nu >= 2 {
        for (k, z) in (0..nu - 1).rev().zip(ZetaLadder::new(eps + 2.0)) {
            acc = acc + z * coef[k];
        }
    }

    // Pole pair k = n−1: Γ(1−s)(−μ)^{s−1} + ζ(1+ε) μ^{n−1}/(n−1)!
    //   = μ^{n−1}/(n−1)! · [(ζ(1+ε) − 1/ε) − (B − 1)/ε],
    // B = e^g = Γ(1−ε) (−μ)^ε / Π_{j<n} (1 + ε/j).
    let ln_gamma_1me = ln_gamma_1p(-eps);
    let bracket = if eps == 0.0 {
        let harmonic: f64 = (1..nu).map(|j| 1.0 / j as f64).sum();
        harmonic - ln_minus_mu
    } else {
        let mut g = eps.mul_add(ln_minus_mu, ln_gamma_1me);
        for j in 1..nu {
            g -= (eps / j as f64).ln_1p();
        }
        let b_minus_one = if g.abs() < 0.5 {
            g.exp_m1()
        } else {
            // exp(g) would turn the absolute rounding of g (≈ |ε ln(−μ)| ulp,
            // large as x → 1) into a relative error; the product is exact to
            // a few ulp, and B − 1 does not cancel here.
            let mut b = ln_gamma_1me.exp() * (-mu).powf(eps);
            for j in 1..nu {
                b /= 1.0 + eps / j as f64;
            }
            b - 1.0
        };
        zeta_finite_part(eps) - b_minus_one / eps
    };
    acc = acc + bracket * coef[nu - 1];

    // k = n + j, j ≥ 0: ζ(ε−j) μ^{n+j}/(n+j)! = w_j sin(π(ε−j)/2) ζ(1−ε+j) by the
    // functional equation, w_j = 2 (2π)^{ε−j−1} Γ(1−ε+j) μ^{n+j}/(n+j)!.
    let mut w = 2.0 * two_pi_power_shifted(eps, ln_gamma_1me) * coef[nu];
    let (sin_e, cos_e) = (std::f64::consts::FRAC_PI_2 * eps).sin_cos();
    // j = 0 is ζ(ε) μ^n/n!, with ζ(1−ε) = −1/ε + finite part; ζ(0) = −1/2.
    acc = acc + if eps == 0.0 { -0.5 * coef[nu] } else { w * sin_e * (zeta_finite_part(-eps) - 1.0 / eps) };
    let phases = [sin_e, -cos_e, -sin_e, cos_e];
    let mut ladder = ZetaLadder::new(2.0 - eps);
    // |w_{j+1}/w_j| < |μ|/2π < 1/2 on this branch, so 64 terms are far more
    // than enough; the bound only guards against NaN.
    for j in 1..64 {
        w *= (j as f64 - eps) * mu / (TWO_PI * (n + j as f64));
        if w.is_nan() || ZETA_FIVE_QUARTERS * w.abs() <= TOL * acc.hi.abs() {
            break;
        }
        let Some(z) = ladder.next() else { break };
        acc = acc + w * phases[j % 4] * z;
    }
    acc.to_f64()
}

/// Result of the branch that was used: the direct series gives `Li_s(x)/x`,
/// the expansion about 1 gives `Li_s(x)`; each public function converts.
enum Evaluation {
    OverX(f64),
    Value(f64),
}

/// Dispatch for `s ≠ 1` in the domain; `None` outside it.
///
/// The order is passed as `a = s − 1`, exact: [`log_power_integral`] has
/// `a` and not `s`, and `a + 1` need not be a double. The direct series only
/// needs `s` rounded (its sensitivity to `s` is mild), but near `x = 1`,
/// `∂ ln Li_s/∂s ≈ ln(1−x)` for `s < 1` and `≈ −1/(s−1)` for `s → 1⁺`, so the
/// expansion takes the exact `ε`.
fn evaluate(a: f64, x: f64) -> Option<Evaluation> {
    let s = 1.0 + a;
    if !(s >= 0.5 && s.is_finite() && (-0.5..1.0).contains(&x)) {
        return None;
    }
    let power = InversePower::new(s);
    let terms = direct_terms(s, x.abs());
    if x <= 0.0 || terms <= power.max_terms() || s >= S_NEAR_ONE_MAX {
        Some(Evaluation::OverX(series_over_x(power, x, terms)))
    } else {
        let (n, eps) = split_order(s, a);
        Some(Evaluation::Value(near_one(n, eps, x)))
    }
}

/// `s = n + ε` with integer `n = max(1, ⌈s − 3/4⌉)`, so `ε ∈ (−1/4, 3/4]`
/// (`[−1/2, 0)` for `s < 1`), `ε = a − (n−1)` computed exactly from `a = s − 1`.
///
/// The pole of `Γ(1−s)` is paired with that of `ζ(s−k)` at `k = n−1`,
/// argument `1 + ε`. Near an integer `s` this has to be the nearer pole. In
/// between, either neighbour would do, and the one with argument above 1
/// (`ε > 0`) is the better partner: the other choice leaves a large `ζ(1+ε)`
/// outside the pair to cancel against it. At `s = 1.500001`, `x = 0.71`, the
/// split `⌈s − 1/2⌉` (pairing with `ζ(0.500001)`) measured 6.4e-16, this one
/// 2.3e-16.
fn split_order(s: f64, a: f64) -> (f64, f64) {
    let n = (s - 0.75).ceil().max(1.0);
    (n, a - (n - 1.0))
}

/// The polylogarithm `Li_s(x) = Σ_{k≥1} x^k / k^s` for real `s ≥ 1/2` and
/// `−1/2 ≤ x < 1`.
///
/// `s = 1` gives `−ln(1−x)`. Direct series for small `|x|`, expansion in
/// `μ = ln x` about `x = 1` otherwise,
/// `Li_s(e^μ) = Γ(1−s)(−μ)^{s−1} + Σ_{k≥0} ζ(s−k) μ^k/k!` (limit form at
/// integer `s`); see the [module docs](self) for the switch and the accuracy.
/// Diverges like `Γ(1−s)(1−x)^{s−1}` as `x → 1` for `s < 1`, tends to `ζ(s)`
/// for `s > 1`.
///
/// Returns NaN for `s < 1/2`, non-finite `s`, `x < −1/2`, `x ≥ 1` or NaN.
///
/// ```
/// use granshear::special::polylog::polylog;
/// let pi = std::f64::consts::PI;
/// // Li₂(1/2) = π²/12 − (ln 2)²/2
/// let exact = pi * pi / 12.0 - 0.5 * std::f64::consts::LN_2.powi(2);
/// assert!((polylog(2.0, 0.5) - exact).abs() < 1e-16);
/// assert_eq!(polylog(1.0, 0.5), std::f64::consts::LN_2);
/// assert!(polylog(1.5, 1.0).is_nan());
/// ```
pub fn polylog(s: f64, x: f64) -> f64 {
    if s == 1.0 {
        return if (-0.5..1.0).contains(&x) { -(-x).ln_1p() } else { f64::NAN };
    }
    match evaluate(s - 1.0, x) {
        Some(Evaluation::OverX(v)) => x * v,
        Some(Evaluation::Value(v)) => v,
        None => f64::NAN,
    }
}

/// `Li_{1+a}(x)/x` from the exact `a = s − 1`, shared by [`polylog_over_x`] and
/// [`log_power_integral`].
fn over_x(a: f64, x: f64) -> f64 {
    if a == 0.0 {
        return if x == 0.0 {
            1.0
        } else if (-0.5..1.0).contains(&x) {
            -(-x).ln_1p() / x
        } else {
            f64::NAN
        };
    }
    match evaluate(a, x) {
        Some(Evaluation::OverX(v)) => v,
        Some(Evaluation::Value(v)) => v / x,
        None => f64::NAN,
    }
}

/// `Li_s(x)/x = Σ_{k≥1} x^{k−1} / k^s`, with its limit `1` at `x = 0`.
///
/// Same domain and method as [`polylog`]; on the direct-series branch this is
/// what is computed (no division), so it is accurate for tiny and zero `x`.
/// Returns NaN outside the domain.
///
/// ```
/// use granshear::special::polylog::polylog_over_x;
/// assert_eq!(polylog_over_x(1.5, 0.0), 1.0);
/// // Li_s(x)/x = 1 + x/2^s + …
/// let x = 1e-12;
/// assert_eq!(polylog_over_x(2.5, x), 1.0 + x / 2f64.powf(2.5));
/// ```
pub fn polylog_over_x(s: f64, x: f64) -> f64 {
    over_x(s - 1.0, x)
}

/// The log-power integral of the heap closure,
/// `I_a(x) = ∫₀¹ (−ln t)^a / (1 − x t) dt = Γ(a+1) Li_{a+1}(x) / x`,
/// for `−1/2 ≤ a ≤ 170` and `−1/2 ≤ x < 1` (`I_a(0) = Γ(a+1)`).
///
/// Derivation: expand `1/(1−xt) = Σ_{n≥0} (xt)^n` and use
/// `∫₀¹ t^n (−ln t)^a dt = Γ(a+1)/(n+1)^{a+1}`, so
/// `I_a(x) = Γ(a+1) Σ_{n≥0} x^n/(n+1)^{a+1} = Γ(a+1) Li_{a+1}(x)/x`.
///
/// `Γ(a+1)` to 1–2 ulp by exact recurrence onto `Γ(1+z)`, `|z| ≤ 1/2` (and
/// `√π`, `1` exactly at half-integer and integer `a`), times `Li_{a+1}(x)/x`
/// as in [`polylog_over_x`] but taking `a` exactly. Returns NaN outside the
/// domain (`Γ` overflows above `a ≈ 170.6`).
///
/// ```
/// use granshear::special::polylog::log_power_integral;
/// let sqrt_pi = std::f64::consts::PI.sqrt();
/// // I_{1/2}(0) = Γ(3/2) = √π/2
/// assert!((log_power_integral(0.5, 0.0) - 0.5 * sqrt_pi).abs() < 2e-16);
/// // I_0(x) = −ln(1−x)/x
/// let x = 0.3_f64;
/// assert!((log_power_integral(0.0, x) + (-x).ln_1p() / x).abs() < 1e-15);
/// ```
pub fn log_power_integral(a: f64, x: f64) -> f64 {
    if !(-0.5..=170.0).contains(&a) {
        return f64::NAN;
    }
    // a itself, not s = a + 1, goes down: see `evaluate`.
    gamma_1p(a) * over_x(a, x)
}
