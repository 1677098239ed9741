//! The Riemann zeta function `ζ(s)` of a real argument, and the pieces of it
//! (and of `Γ`) that [`super::polylog`] needs.
//!
//! * `1/2 ≤ s ≤ 3/2`: `1/(s−1)` plus the Stieltjes series of the finite part;
//! * `s > 3/2`: Euler–Maclaurin summation with `N = 9` terms and up to ten
//!   Bernoulli corrections (truncation error below 1e-18 relative);
//! * `s < 1/2`: the functional equation
//!   `ζ(s) = 2 sin(πs/2) (2π)^{s−1} Γ(1−s) ζ(1−s)`, which maps onto the two
//!   cases above and puts the real zeros `s = −2, −4, …` into the exact zeros
//!   of the sine.
//!
//! Near the pole the finite part `ζ(1+δ) − 1/δ` is computed directly, so that
//! neither `ζ(s)` nor [`super::polylog`] lose digits to `1/(s−1)` cancelling
//! against something else; Euler–Maclaurin is only used at `s > 3/2`, where
//! all its terms are positive.
//!
//! The module also holds the `Γ` that both need: `ln Γ(1+z)` on
//! `[−3/4, 1/2]` by its Taylor series and `Γ(1+w)` by exact recurrence onto it.

use super::double_double::DoubleDouble;

/// `π/2 − fl(π/2)`, the low part of `π/2`.
const FRAC_PI_2_LO: f64 = 6.123_233_995_736_766e-17;

/// `√π = Γ(1/2)`.
const SQRT_PI: f64 = 1.772_453_850_905_516;

/// Euler's constant `γ = 0.5772…`.
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// `ln 2π` as a double-double, for [`two_pi_power_shifted`].
const LN_2PI: DoubleDouble = DoubleDouble { hi: 1.837_877_066_409_345_6, lo: -7.756_588_316_134_483e-17 };

/// Number of terms summed explicitly in Euler–Maclaurin: `Σ_{n<N} n^{−s}`.
const EM_N: usize = 9;

/// `B_{2k}/(2k)!` for `k = 1, …, 10` (Bernoulli numbers over factorials).
const BERNOULLI_OVER_FACTORIAL: [f64; 10] = [
    8.333_333_333_333_333e-2,
    -1.388_888_888_888_889e-3,
    3.306_878_306_878_307e-5,
    -8.267_195_767_195_768e-7,
    2.087_675_698_786_81e-8,
    -5.284_190_138_687_493e-10,
    1.338_253_653_068_467_9e-11,
    -3.389_680_296_322_582_7e-13,
    8.586_062_056_277_845e-15,
    -2.174_868_698_558_062e-16,
];

/// `(−1)^k (ζ(k) − 1)/k` for `k = 2, …, 29`: the Taylor coefficients of
/// `ln Γ(1+z) + γz − (z − ln(1+z))`.
const LN_GAMMA_TAYLOR: [f64; 28] = [
    0.3224670334241132,
    -0.0673523010531981,
    0.020580808427784546,
    -0.007385551028673986,
    0.0028905103307415234,
    -0.001192753911703261,
    0.0005096695247430425,
    -0.00022315475845357939,
    9.945751278180853e-05,
    -4.492623673813314e-05,
    2.050721277567069e-05,
    -9.439488275268397e-06,
    4.374866789907488e-06,
    -2.039215753801366e-06,
    9.55141213040742e-07,
    -4.492469198764566e-07,
    2.1207184805554665e-07,
    -1.0043224823968099e-07,
    4.7698101693639804e-08,
    -2.2711094608943164e-08,
    1.0838659214896955e-08,
    -5.183475041970047e-09,
    2.4836745438024785e-09,
    -1.1921401405860912e-09,
    5.731367241678862e-10,
    -2.7595228851242334e-10,
    1.330476437424449e-10,
    -6.4229645638381e-11,
];

/// `ln Γ(1+z)` for `−3/4 ≤ z ≤ 1/2`, from
/// `ln Γ(1+z) = −γz + Σ_{k≥2} (−1)^k ζ(k) z^k/k`
/// `          = −γz + (z − ln(1+z)) + Σ_{k≥2} (−1)^k (ζ(k)−1) z^k/k`.
///
/// Splitting off `ζ(k) − 1 ≈ 2^{−k}` makes the remaining series converge like
/// `4^{−k}`, so 28 terms reach 1e-19 on `|z| ≤ 1/2`; below `−1/2`,
/// `ln Γ(1+z) = ln Γ(2+z) − ln(1+z)` (with `1+z` exact). For small `z` the result is
/// `≈ −γz` with a relative error of about 2 ulp, which is what
/// [`super::polylog`] needs (it divides by `z`).
pub(super) fn ln_gamma_1p(z: f64) -> f64 {
    if z < -0.5 {
        return ln_gamma_1p(1.0 + z) - z.ln_1p();
    }
    let poly = LN_GAMMA_TAYLOR.iter().rev().fold(0.0, |acc: f64, &c| acc.mul_add(z, c));
    (z - z.ln_1p()) + z * z.mul_add(poly, -EULER_GAMMA)
}

/// Reduction `Γ(1+w) = Γ(1+z)·P` for `w ≥ −1/2`, returned as `(z, P)`.
///
/// With `m = ⌊w + 1/2⌋ ≥ 0` and `z = w − m ∈ [−1/2, 1/2]` (both exact),
/// `P = Π_{j=1}^{m} (z+j)`, formed in double-double (each factor `z+j` is
/// exact), so the recurrence adds no rounding error however long it is.
fn gamma_reduce(w: f64) -> (f64, DoubleDouble) {
    let m = (w + 0.5).floor();
    let z = w - m;
    let mut product = DoubleDouble::from(1.0);
    let mut factor = z;
    // m ≤ 171 in the range where Γ is finite; the bound keeps the loop finite
    // for huge w, where the product has long overflowed anyway.
    for _ in 0..(m as usize).min(180) {
        factor += 1.0;
        product = product * factor;
    }
    (z, product)
}

/// `Γ(1+w)` for `−1/2 ≤ w ≤ 170`, relative error ≈ 1–2 ulp.
///
/// `Γ(1+w) = Γ(1+z)·Π_{j=1}^{m}(z+j)`, `m = ⌊w + 1/2⌋`, `z = w − m`, with
/// `Γ(1+z) = exp(ln Γ(1+z))` from [`ln_gamma_1p`], except at integer and
/// half-integer `w` (`z = 0`, `z = −1/2`), where it is `1` or `√π` (faster,
/// and correctly rounded). Takes `w` rather than `1+w` so that callers with
/// `Γ(a+1)` pass `a` exactly. Overflows to `+∞` above `w ≈ 170.6`; NaN for
/// `w < −1/2` or NaN.
pub(super) fn gamma_1p(w: f64) -> f64 {
    if w.is_nan() || w < -0.5 {
        return f64::NAN;
    }
    let (z, product) = gamma_reduce(w);
    let gamma_1pz = if z == 0.0 {
        1.0
    } else if z == -0.5 {
        SQRT_PI
    } else {
        ln_gamma_1p(z).exp()
    };
    gamma_1pz * product.to_f64()
}

/// `(2π)^{a−1} e^ℓ`, with the exponent `(a−1) ln 2π + ℓ` formed in
/// double-double (`a − 1` exactly, by `two_sum`): it reaches 75 in magnitude
/// for `a = −40`, where rounding it to `f64` would cost 1e-14 after `exp`.
/// `ℓ` is a small logarithm (of `Γ(1+z)`, `|z| ≤ 1/2`) folded into the same `exp`.
pub(super) fn two_pi_power_shifted(a: f64, ell: f64) -> f64 {
    let e = DoubleDouble::two_sum(a, -1.0) * LN_2PI + ell;
    e.hi.exp() * (1.0 + e.lo)
}

/// `sin(πs/2)`, exactly zero at even integers `s`.
///
/// `s` is reduced modulo 4 exactly (`u = s − 4·round(s/4)`), then folded into
/// `[−1, 1]` by `sin(π(2−u)/2) = sin(πu/2)`. The argument `(π/2)·u = h + l`
/// is formed in double-double and `sin(h + l) = sin h + l cos h`, so the only
/// rounding left is that of `sin` and `cos` themselves.
fn sin_half_pi(s: f64) -> f64 {
    let u = s - 4.0 * (0.25 * s).round();
    let u = if u > 1.0 {
        2.0 - u
    } else if u < -1.0 {
        -2.0 - u
    } else {
        u
    };
    let arg = DoubleDouble::two_prod(std::f64::consts::FRAC_PI_2, u);
    let lo = FRAC_PI_2_LO.mul_add(u, arg.lo);
    let (sin, cos) = arg.hi.sin_cos();
    cos.mul_add(lo, sin)
}

/// `1 + Σ_{n=2}^{N−1} n^{−s} + ½N^{−s} + Σ_{k=1}^{10} B_{2k}/(2k)! (s)_{2k−1} N^{−s−2k+1}`:
/// the Euler–Maclaurin sum for `ζ(s)` without its `N^{1−s}/(s−1)` term.
///
/// `powers[i] = (i+2)^{−s}` for `i = 0..N−2` and `pow_n = N^{−s}`; they are
/// passed in because [`ZetaLadder`] updates them instead of calling `powf`.
/// The sum is accumulated in double-double, so that only the rounding of the
/// powers themselves remains. The Bernoulli corrections stop once below
/// 1e-20 (absolute; the sum is ≥ 1).
fn em_body(s: f64, powers: &[f64; EM_N - 2], pow_n: f64) -> DoubleDouble {
    let n = EM_N as f64;
    let mut corr = 0.0;
    let mut rising = s; // (s)_{2k−1} = s(s+1)…(s+2k−2)
    let mut npow = pow_n / n; // N^{−s−2k+1}
    let mut kk = 0.0;
    for b in BERNOULLI_OVER_FACTORIAL {
        let term = b * rising * npow;
        corr += term;
        if term.is_nan() || term.abs() <= 1e-20 {
            break;
        }
        rising *= (s + 2.0 * kk + 1.0) * (s + 2.0 * kk + 2.0);
        npow /= n * n;
        kk += 1.0;
    }
    let mut acc = DoubleDouble::from(corr) + 0.5 * pow_n;
    for &p in powers.iter().rev() {
        acc = acc + p;
    }
    acc + 1.0
}

/// `n^{−(1+δ)}` for integer `n`, with `δ` exact: one `powf` at `s = 1+δ` if
/// that sum is exact, otherwise `n^{−δ}/n` so the rounding of `1+δ` is not
/// amplified by `ln n`.
fn pow_neg_one_plus(n: f64, s: f64, delta: f64, s_exact: bool) -> f64 {
    if s_exact {
        n.powf(-s)
    } else {
        n.powf(-delta) / n
    }
}

/// Euler–Maclaurin for `ζ(1+δ)`, `δ > 1/2`, with `δ` exact (callers pass
/// `s − 1` or `−s`, both exact). The pole term is `N^{1−s}/(s−1) = N^{−δ}/δ`.
/// All terms are positive but the small Bernoulli corrections, so the sum
/// is accurate to about an ulp.
fn euler_maclaurin(delta: f64) -> f64 {
    let s = 1.0 + delta;
    let s_exact = s - 1.0 == delta;
    let mut powers = [0.0; EM_N - 2];
    for (i, p) in powers.iter_mut().enumerate() {
        *p = pow_neg_one_plus((i + 2) as f64, s, delta, s_exact);
    }
    let n = EM_N as f64;
    let n_pow_minus_delta = n.powf(-delta);
    (em_body(s, &powers, n_pow_minus_delta / n) + n_pow_minus_delta / delta).to_f64()
}

/// `(−1)^k γ_k/k!` for `k = 0, …, 17` (`γ_k` the Stieltjes constants): the
/// Taylor coefficients of the entire function `ζ(1+δ) − 1/δ`.
const FINITE_PART_TAYLOR: [f64; 18] = [
    0.577_215_664_901_532_9,
    7.281_584_548_367_673e-2,
    -4.845_181_596_436_16e-3,
    -3.423_057_367_172_243_3e-4,
    9.689_041_939_447_084e-5,
    -6.611_031_810_842_189_5e-6,
    -3.316_240_908_752_772e-7,
    1.046_209_458_447_918_8e-7,
    -8.733_218_100_273_798e-9,
    9.478_277_782_762_36e-11,
    5.658_421_927_608_708e-11,
    -6.768_689_863_513_697e-12,
    3.492_115_936_672_031_7e-13,
    4.410_424_741_757_753_6e-15,
    -2.399_786_221_770_999_2e-15,
    2.167_731_220_072_682_8e-16,
    -9.544_466_076_366_965e-18,
    -7.387_676_660_538_637e-20,
];

/// `ζ(1+δ) − 1/δ`, the finite part of zeta at `s = 1+δ`, for `|δ| ≤ 3/4`.
///
/// `= Σ_k (−1)^k γ_k δ^k/k!` (Stieltjes constants `γ_k`, `γ_0 = γ`); the
/// 18 tabulated terms reach 1e-22 at `|δ| = 1/2` and 1e-19 at `|δ| = 3/4`. Being dominated by
/// `γ ≈ 0.577`, the Horner sum is accurate to about an ulp. Used by
/// [`super::polylog`], where the pole of `ζ(s−k)` cancels the pole of
/// `Γ(1−s)`, and by [`zeta`] on `[1/2, 3/2]`, where it avoids the
/// cancellation inside Euler–Maclaurin for `s < 1`.
pub(super) fn zeta_finite_part(delta: f64) -> f64 {
    FINITE_PART_TAYLOR.iter().rev().fold(0.0, |acc, &c| acc.mul_add(delta, c))
}

/// `ζ(1+δ)` for exact `δ ≥ −1/2`, `δ ≠ 0`: pole plus finite part for
/// `|δ| ≤ 1/2`, Euler–Maclaurin beyond.
fn zeta_one_plus(delta: f64) -> f64 {
    if delta <= 0.5 {
        1.0 / delta + zeta_finite_part(delta)
    } else {
        euler_maclaurin(delta)
    }
}

/// The Riemann zeta function `ζ(s) = Σ_{n≥1} n^{−s}` (analytically continued)
/// for real `s ≠ 1`.
///
/// * `1/2 ≤ s ≤ 3/2`: `ζ(s) = 1/(s−1) + Σ_k (−1)^k γ_k (s−1)^k/k!`
///   (Stieltjes constants `γ_k`).
/// * `s > 3/2`: Euler–Maclaurin,
///   `ζ(s) = Σ_{n<N} n^{−s} + N^{1−s}/(s−1) + ½N^{−s} + Σ_k B_{2k}/(2k)! (s)_{2k−1} N^{−s−2k+1}`
///   with `N = 9`.
/// * `s < 1/2`: `ζ(s) = 2 sin(πs/2) (2π)^{s−1} Γ(1−s) ζ(1−s)`. Exactly `0`
///   at `s = −2, −4, …`; `ζ(0) = −1/2`.
/// * `s ≥ 64`: `1` (the correctly rounded value: `ζ(s) − 1 < 2⁻⁶³`).
///
/// Relative error ≤ 1e-15 on `[−40, 60]`, measured ≤ 3.0e-16 on the
/// reference grid of `tests/special_functions.rs` (≤ 5e-16 at scattered
/// points of the functional-equation branch). That holds near the zeros
/// `−2k` too: their factor `sin(πs/2)` comes from an exact reduction of `s`.
/// Returns NaN at the pole `s = 1` and for NaN or `−∞`; for `s < −170`
/// the intermediate `Γ(1−s)` overflows and the result is `±∞` or NaN.
///
/// ```
/// use granshear::special::zeta::zeta;
/// let pi = std::f64::consts::PI;
/// assert!((zeta(2.0) - pi * pi / 6.0).abs() < 1e-15);
/// assert!((zeta(-1.0) + 1.0 / 12.0).abs() < 1e-16);
/// assert_eq!(zeta(-2.0), 0.0);
/// assert_eq!(zeta(0.0), -0.5);
/// assert!(zeta(1.0).is_nan());
/// ```
pub fn zeta(s: f64) -> f64 {
    if s.is_nan() || s == 1.0 || s == f64::NEG_INFINITY {
        f64::NAN
    } else if s >= 64.0 {
        1.0
    } else if s >= 0.5 {
        zeta_one_plus(s - 1.0)
    } else if s == 0.0 {
        -0.5
    } else {
        // Functional equation. w = −s ≥ −1/2 is exact, and so is ζ(1−s) = ζ(1+w)
        // taken through δ = w.
        let w = -s;
        let (z, product) = gamma_reduce(w);
        let scale = two_pi_power_shifted(s, ln_gamma_1p(z));
        // Multiply onto the double-double product: no rounding until the end.
        (product * (2.0 * sin_half_pi(s)) * scale * zeta_one_plus(w)).to_f64()
    }
}

/// The values `ζ(τ₀), ζ(τ₀+1), ζ(τ₀+2), …` for `τ₀ > 1`, as an iterator.
///
/// Euler–Maclaurin as in [`zeta`], but the powers `n^{−τ}` are computed with
/// `powf` once and then divided by `n` at each step: the tail of the
/// expansion of `Li_s` near `x = 1` needs ζ at twenty or so consecutive
/// arguments, and this makes each one cost a few dozen flops instead of
/// nine `powf`. Each step adds an ulp to the powers for `n ≥ 2`, which enter
/// `ζ(τ)` with weight `ζ(τ) − 1`, so the values stay within a few ulp.
/// `τ₀` is taken as exact; later arguments are `τ₀ + j` rounded.
pub(super) struct ZetaLadder {
    tau: f64,
    powers: [f64; EM_N - 2],
    pow_n: f64,
}

impl ZetaLadder {
    /// Start at `ζ(τ₀)`; `τ₀ > 1` (else the values are meaningless).
    pub(super) fn new(tau0: f64) -> Self {
        let mut powers = [0.0; EM_N - 2];
        for (i, p) in powers.iter_mut().enumerate() {
            *p = ((i + 2) as f64).powf(-tau0);
        }
        ZetaLadder { tau: tau0, powers, pow_n: (EM_N as f64).powf(-tau0) }
    }
}

impl Iterator for ZetaLadder {
    type Item = f64;

    fn next(&mut self) -> Option<f64> {
        let n = EM_N as f64;
        let pole_term = self.pow_n * n / (self.tau - 1.0);
        let value = (em_body(self.tau, &self.powers, self.pow_n) + pole_term).to_f64();
        for (i, p) in self.powers.iter_mut().enumerate() {
            *p /= (i + 2) as f64;
        }
        self.pow_n /= n;
        self.tau += 1.0;
        Some(value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ln_gamma_table_matches_zeta() {
        for (i, c) in LN_GAMMA_TAYLOR.iter().enumerate() {
            let k = (i + 2) as f64;
            let zm1 = if i % 2 == 0 { c * k } else { -c * k };
            // ζ(k) − 1 itself is not resolved by f64 near 1; compare ζ(k).
            let diff = zeta(k) - (1.0 + zm1);
            assert!(diff.abs() <= 2.0 * f64::EPSILON, "k = {k}: {diff:e}");
        }
    }

    #[test]
    fn gamma_at_known_points() {
        let sqrt_pi = std::f64::consts::PI.sqrt();
        let cases = [
            (-0.5, sqrt_pi),
            (0.0, 1.0),
            (0.5, 0.5 * sqrt_pi),
            (4.0, 24.0),
            (10.0, 3_628_800.0),
            (1.5, 0.75 * sqrt_pi),
            (40.0, 8.159_152_832_478_977e47),
        ];
        for (w, expected) in cases {
            let rel = (gamma_1p(w) - expected) / expected;
            assert!(rel.abs() < 5e-16, "Γ(1+{w}): {rel:e}");
        }
        assert!(gamma_1p(-0.6).is_nan());
    }

    #[test]
    fn ladder_matches_zeta() {
        let tau0 = 1.5;
        for (j, z) in ZetaLadder::new(tau0).take(30).enumerate() {
            let exact = zeta(tau0 + j as f64);
            assert!(((z - exact) / exact).abs() < 1e-15, "j = {j}");
        }
    }

    #[test]
    fn finite_part_at_pole_is_euler_gamma() {
        assert_eq!(zeta_finite_part(0.0), EULER_GAMMA);
        // ζ(1+δ) − 1/δ = γ − γ₁ δ + …, γ₁ = −0.0728158454836767.
        let d = 1e-8;
        let expected = EULER_GAMMA + 0.072_815_845_483_676_7 * d;
        assert!((zeta_finite_part(d) - expected).abs() < 2e-16);
    }
}
