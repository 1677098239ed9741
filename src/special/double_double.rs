//! Double-double arithmetic, and `sin`, `cos`, `tan` of an `f64` argument to
//! about 32 significant digits.
//!
//! # Why this module exists
//!
//! The closure needs `tan θ − c` to full relative precision when `tan θ ≈ c`.
//! In plain `f64` the subtraction cancels: if `tan θ` carries a relative error
//! of 1e-16, the difference inherits an absolute error of `1e-16·c`, which is
//! an arbitrarily large *relative* error of `tan θ − c`. Computing `tan θ` as an
//! unevaluated sum `hi + lo` of two doubles (≈ 106 significand bits) and then
//! subtracting `c` keeps ≈ 16 correct digits in the difference down to
//! `|tan θ − c| ≈ 1e-16·c`, i.e. whenever `θ` is an `f64` other than the one
//! closest to `atan c`.
//!
//! No small, well-kept crate offers `tan` to double-double accuracy (`twofloat`
//! 0.8.4, checked against the reference data of this module's tests, has `tan`
//! errors up to 1.7e-16: double, not double-double, accuracy), so this module
//! carries its own: the error-free transformations `two_sum` (Knuth) and
//! `two_prod` (one fused multiply-add), the usual double-double operations
//! (DWPlusFP, AccurateDWPlusDW, DWTimesFP, DWTimesDW, DWDivFP of Joldes,
//! Muller & Popescu, *ACM TOMS* 44 (2017) 15.1, and a long division by three
//! partial quotients), and a Taylor series for `sin`/`cos`.
//!
//! # Accuracy
//!
//! With `u = 2⁻⁵³`, each operation below has a relative error of a few `u²`
//! (`u² ≈ 1.2e-32`); [`sin_cos`] and [`tan`] are accurate to better than
//! `1e-30` relatively on `|x| ≤ π/2` (measured against 50-digit `mpmath` in
//! `tests/special_functions.rs`).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A double-double number: the unevaluated sum `hi + lo` of two `f64`,
/// normalised so that `|lo| ≤ ulp(hi)/2` (hence `hi = fl(hi + lo)`).
///
/// It represents real numbers with ≈ 106 significand bits (≈ 32 decimal
/// digits) and the exponent range of `f64`. Precision is lost only when
/// `lo` would be subnormal, i.e. for `|hi| ≲ 1e-292`.
///
/// ```
/// use granshear::special::double_double::DoubleDouble;
/// // 0.1 + 0.2 in double-double keeps the rounding error of the f64 sum.
/// let s = DoubleDouble::from(0.1) + 0.2;
/// assert_eq!(s.hi, 0.1 + 0.2);
/// assert_eq!(s.lo, -2.7755575615628914e-17);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DoubleDouble {
    /// Leading part, `fl(hi + lo)`.
    pub hi: f64,
    /// Trailing part, `|lo| ≤ ulp(hi)/2`.
    pub lo: f64,
}

/// `a + b` as `(s, e)` with `s = fl(a + b)`, `e = a + b − s` exactly, given
/// `|a| ≥ |b|` (or `a = 0`). Three flops instead of six.
#[inline]
fn fast_two_sum(a: f64, b: f64) -> DoubleDouble {
    let s = a + b;
    let e = b - (s - a);
    DoubleDouble { hi: s, lo: e }
}

impl DoubleDouble {
    /// Exact sum of two doubles (Knuth's TwoSum):
    /// `a + b = hi + lo` exactly, with `hi = fl(a + b)`.
    ///
    /// Valid for all finite `a`, `b` whose sum does not overflow.
    ///
    /// ```
    /// use granshear::special::double_double::DoubleDouble;
    /// let s = DoubleDouble::two_sum(1.0, 1e-20);
    /// assert_eq!((s.hi, s.lo), (1.0, 1e-20));
    /// ```
    #[inline]
    pub fn two_sum(a: f64, b: f64) -> Self {
        let s = a + b;
        let bb = s - a;
        let e = (a - (s - bb)) + (b - bb);
        DoubleDouble { hi: s, lo: e }
    }

    /// Exact product of two doubles: `a·b = hi + lo` exactly, with
    /// `hi = fl(a·b)` and `lo = fma(a, b, −hi)`.
    ///
    /// Exact unless `a·b` overflows or `lo` underflows (`|a·b| ≲ 1e-292`).
    ///
    /// ```
    /// use granshear::special::double_double::DoubleDouble;
    /// let x = 1.0 + f64::EPSILON; // 1 + 2⁻⁵²
    /// let p = DoubleDouble::two_prod(x, x); // 1 + 2⁻⁵¹ + 2⁻¹⁰⁴
    /// assert_eq!((p.hi, p.lo), (1.0 + 2.0 * f64::EPSILON, f64::EPSILON * f64::EPSILON));
    /// ```
    #[inline]
    pub fn two_prod(a: f64, b: f64) -> Self {
        let p = a * b;
        let e = a.mul_add(b, -p);
        DoubleDouble { hi: p, lo: e }
    }

    /// The nearest `f64`, `hi + lo` rounded (equal to `hi` for a normalised value).
    ///
    /// ```
    /// use granshear::special::double_double::DoubleDouble;
    /// assert_eq!((DoubleDouble::from(2.0) / 3.0).to_f64(), 2.0 / 3.0);
    /// ```
    #[inline]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// The reciprocal `1/self`, to a relative error of a few `u²`.
    ///
    /// ```
    /// use granshear::special::double_double::DoubleDouble;
    /// let r = DoubleDouble::from(3.0).recip() * 3.0 - 1.0;
    /// assert!(r.to_f64().abs() < 1e-31);
    /// ```
    #[inline]
    pub fn recip(self) -> Self {
        DoubleDouble::from(1.0) / self
    }
}

impl From<f64> for DoubleDouble {
    /// The double `x` exactly, as `x + 0`.
    #[inline]
    fn from(x: f64) -> Self {
        DoubleDouble { hi: x, lo: 0.0 }
    }
}

impl Neg for DoubleDouble {
    type Output = DoubleDouble;
    /// `−(hi + lo)`, exact.
    #[inline]
    fn neg(self) -> Self {
        DoubleDouble { hi: -self.hi, lo: -self.lo }
    }
}

impl Add<f64> for DoubleDouble {
    type Output = DoubleDouble;
    /// Double-double plus double, relative error ≤ 2u² (DWPlusFP).
    #[inline]
    fn add(self, b: f64) -> Self {
        let s = DoubleDouble::two_sum(self.hi, b);
        fast_two_sum(s.hi, s.lo + self.lo)
    }
}

impl Add for DoubleDouble {
    type Output = DoubleDouble;
    /// Double-double plus double-double, relative error ≤ 3u² + 13u³ even under
    /// cancellation (AccurateDWPlusDW).
    #[inline]
    fn add(self, b: DoubleDouble) -> Self {
        let s = DoubleDouble::two_sum(self.hi, b.hi);
        let t = DoubleDouble::two_sum(self.lo, b.lo);
        let v = fast_two_sum(s.hi, s.lo + t.hi);
        fast_two_sum(v.hi, v.lo + t.lo)
    }
}

impl Sub<f64> for DoubleDouble {
    type Output = DoubleDouble;
    /// `self + (−b)`.
    #[inline]
    fn sub(self, b: f64) -> Self {
        self + (-b)
    }
}

impl Sub for DoubleDouble {
    type Output = DoubleDouble;
    /// `self + (−b)`.
    #[inline]
    fn sub(self, b: DoubleDouble) -> Self {
        self + (-b)
    }
}

impl Mul<f64> for DoubleDouble {
    type Output = DoubleDouble;
    /// Double-double times double, relative error ≤ 2u² (DWTimesFP with an FMA).
    #[inline]
    fn mul(self, b: f64) -> Self {
        let p = DoubleDouble::two_prod(self.hi, b);
        fast_two_sum(p.hi, self.lo.mul_add(b, p.lo))
    }
}

impl Mul for DoubleDouble {
    type Output = DoubleDouble;
    /// Double-double times double-double, relative error ≤ 5u² (DWTimesDW with FMAs).
    #[inline]
    fn mul(self, b: DoubleDouble) -> Self {
        let p = DoubleDouble::two_prod(self.hi, b.hi);
        let t = self.hi.mul_add(b.lo, self.lo * b.hi);
        fast_two_sum(p.hi, p.lo + t)
    }
}

impl Div<f64> for DoubleDouble {
    type Output = DoubleDouble;
    /// Double-double over double, relative error ≤ 3u² (DWDivFP).
    #[inline]
    fn div(self, b: f64) -> Self {
        let q = self.hi / b;
        // Remainder self − q·b, computed exactly up to the final additions.
        let p = DoubleDouble::two_prod(q, b);
        let r = (self.hi - p.hi) - p.lo + self.lo;
        fast_two_sum(q, r / b)
    }
}

impl Div for DoubleDouble {
    type Output = DoubleDouble;
    /// Double-double over double-double by long division with three partial
    /// quotients `q₁ + q₂ + q₃`; relative error of a few `u²`.
    #[inline]
    fn div(self, b: DoubleDouble) -> Self {
        let q1 = self.hi / b.hi;
        let r = self - b * q1;
        let q2 = r.hi / b.hi;
        let r = r - b * q2;
        let q3 = r.hi / b.hi;
        fast_two_sum(q1, q2) + q3
    }
}

/// `π/2` as a triple-double `PIO2[0] + PIO2[1] + PIO2[2]`, accurate to ≈ 2⁻¹⁶¹:
/// enough for `π/2 − x` to keep 32 digits even at the `f64` closest to `π/2`,
/// where `π/2 − x ≈ 6.1e-17`.
const PIO2: [f64; 3] = [std::f64::consts::FRAC_PI_2, 6.123_233_995_736_766e-17, -1.497_384_904_859_169_8e-33];

/// `sin y` and `cos y` for `|y| ≤ π/4` by their Taylor series, summed in
/// double-double until the next term is below `2⁻¹¹²` of the sum.
///
/// The terms `yⁿ/n!` are built by the recurrence `tₙ = tₙ₋₁·y/n`; at
/// `|y| = π/4` the series needs `n ≤ 30`, and since both sums are dominated by
/// their first term (`sin y ≥ 0.9 y`, `cos y ≥ 0.7`) the rounding errors of the
/// alternating terms stay at a few `u²` of the result.
fn sin_cos_taylor(y: DoubleDouble) -> (DoubleDouble, DoubleDouble) {
    const TINY: f64 = 1.925_929_944_387_236e-34; // 2⁻¹¹²
    let mut sin = y;
    let mut cos = DoubleDouble::from(1.0);
    let mut term = y; // yⁿ/n!, starting at n = 1
    let mut n = 1.0_f64;
    // 40 terms reach |y|⁴⁰/40! < 1e-50 for |y| ≤ π/4; the bound only guards
    // against a NaN slipping through.
    for k in 2..40 {
        n += 1.0;
        term = term * y / n;
        match k % 4 {
            0 => cos = cos + term,
            1 => sin = sin + term,
            2 => cos = cos - term,
            _ => sin = sin - term,
        }
        if term.hi.abs() <= TINY * sin.hi.abs().min(cos.hi) {
            break;
        }
    }
    (sin, cos)
}

/// `(sin x, cos x)` in double-double for a double `x` with `|x| ≤ π/2`.
///
/// `x` is taken as exact. For `|x| ≤ π/4` the Taylor series of `sin`, `cos`
/// is summed directly; for `π/4 < |x| ≤ π/2` it is summed at `d = π/2 − |x|`
/// (with `π/2` to 160 bits), using `sin x = cos d`, `cos x = sin d`, so that
/// `cos x` keeps full *relative* accuracy up to the last `f64` below `π/2`
/// (`x = 1.5707963267948966`, `cos x ≈ 6.12e-17`). No argument reduction is
/// needed on this interval.
///
/// Relative accuracy of each component: better than 1e-30.
/// For `|x| > π/2`, `x` infinite or NaN, returns `(NaN, NaN)` (as double-doubles).
///
/// ```
/// use granshear::special::double_double::sin_cos;
/// let (s, c) = sin_cos(std::f64::consts::FRAC_PI_6);
/// // The f64 nearest π/6 is slightly below π/6, so sin is slightly below 1/2.
/// assert!((s - 0.5).to_f64().abs() < 1e-16);
/// assert!((s * s + c * c - 1.0).to_f64().abs() < 1e-31);
/// ```
pub fn sin_cos(x: f64) -> (DoubleDouble, DoubleDouble) {
    let nan = DoubleDouble::from(f64::NAN);
    let a = x.abs();
    if a.is_nan() || a > std::f64::consts::FRAC_PI_2 {
        return (nan, nan);
    }
    let (sin_a, cos_a) = if a <= std::f64::consts::FRAC_PI_4 {
        sin_cos_taylor(DoubleDouble::from(a))
    } else {
        // PIO2[0] − a is exact (Sterbenz: a ∈ [π/4, π/2]).
        let d = DoubleDouble::from(PIO2[0] - a) + DoubleDouble { hi: PIO2[1], lo: PIO2[2] };
        let (sin_d, cos_d) = sin_cos_taylor(d);
        (cos_d, sin_d)
    };
    if x.is_sign_negative() {
        (-sin_a, cos_a)
    } else {
        (sin_a, cos_a)
    }
}

/// `tan x = sin x / cos x` in double-double for a double `x` with `|x| ≤ π/2`.
///
/// `x` is taken as exact; relative accuracy better than 1e-30 on the whole
/// interval, including `x = 1.5707963267948966` (the last `f64` below `π/2`,
/// `tan x ≈ 1.633e16`). Use it to form `tan θ − c` without cancellation error.
/// For `|x| > π/2`, `x` infinite or NaN, returns NaN (as a double-double).
///
/// ```
/// use granshear::special::double_double::tan;
/// let c = 0.36_f64 + 1.0 / 4.7;
/// let theta = c.atan(); // 0.5201537167268169
/// // True tan θ − c for this double θ: −7.018506797970471e-17 (mpmath).
/// let d = (tan(theta) - c).to_f64();
/// assert!((d + 7.018506797970471e-17).abs() < 1e-31);
/// // Plain f64 gets −1.1102230246251565e-16: 58 % off.
/// assert!((theta.tan() - c + 7.018506797970471e-17).abs() > 4e-17);
/// ```
pub fn tan(x: f64) -> DoubleDouble {
    let (s, c) = sin_cos(x);
    s / c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pio2_triple_is_normalised_and_gives_cos_near_pi_over_2() {
        // cos(fl(π/2)) = sin(π/2 − fl(π/2)) = d − d³/6 with d = PIO2[1] + PIO2[2].
        let (_, c) = sin_cos(PIO2[0]);
        let d = DoubleDouble { hi: PIO2[1], lo: PIO2[2] };
        assert!((c - d).to_f64().abs() < 1e-49);
        // Normalised: each part below half an ulp of the previous one.
        assert!(PIO2[1].abs() <= 0.5 * f64::EPSILON * PIO2[0]);
        assert!(PIO2[2].abs() <= 0.5 * f64::EPSILON * PIO2[1].abs());
    }

    #[test]
    fn division_inverts_multiplication() {
        let a = DoubleDouble::two_sum(std::f64::consts::PI, 1.2246467991473532e-16);
        let b = DoubleDouble::two_sum(std::f64::consts::E, 1.4456468917292502e-16);
        let r = (a * b) / b - a;
        assert!(r.to_f64().abs() < 1e-31 * a.hi);
        let r = (a * 7.0) / 7.0 - a;
        assert!(r.to_f64().abs() < 1e-31 * a.hi);
    }

    #[test]
    fn out_of_domain_is_nan() {
        for x in [1.5707963267948968, -2.0, f64::INFINITY, f64::NAN] {
            let (s, c) = sin_cos(x);
            assert!(s.hi.is_nan() && c.hi.is_nan(), "x = {x}");
            assert!(tan(x).hi.is_nan());
        }
    }

    #[test]
    fn odd_and_even_symmetry() {
        for x in [1e-300, 0.3, 1.2, std::f64::consts::FRAC_PI_2] {
            let (sp, cp) = sin_cos(x);
            let (sm, cm) = sin_cos(-x);
            assert_eq!((sm, cm), (-sp, cp));
            assert_eq!(tan(-x), -tan(x));
        }
        let (s, c) = sin_cos(-0.0);
        assert!(s.hi == 0.0 && s.hi.is_sign_negative() && c.hi == 1.0);
    }
}
