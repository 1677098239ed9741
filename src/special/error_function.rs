//! The error function erf, its complement erfc, the scaled complement
//! erfcx(x) = e^{x²} erfc(x) and Dawson's function F(x) = e^{−x²} ∫₀ˣ e^{t²} dt.
//!
//! # Why
//!
//! The nonlocal-fluidity incline ([`crate::analytic::ngf`]) is a sum of erf/erfi terms
//! multiplied by e^{±h/ξ}; written with erfcx and F instead, every term stays of order one
//! for h/ξ up to 10⁶ and beyond, where erfi itself overflows near h/ξ ≈ 700.
//!
//! # What and how
//!
//! - erf and erfc are the `libm` crate's (the port of musl's, rust-lang maintained, within
//!   one ulp): no reason to write them again.
//! - erfcx(x), x ≥ 0: erfc(x)·e^{x²} for x < 26 with x² split exactly into hi + lo (one
//!   fused multiply-add), so that e^{x²} = e^{hi}(1 + lo) carries no error from rounding
//!   x²; above 26 (where erfc nears underflow) the asymptotic series
//!   erfcx(x) = (x√π)⁻¹ Σ (−1)ⁿ (2n−1)!!/(2x²)ⁿ, whose smallest term there is below 10⁻³⁰⁰.
//!   Negative x: erfcx(−x) = 2e^{x²} − erfcx(x) (overflow beyond x ≈ 26.6 is an infinity,
//!   not a NaN).
//! - F(x): for |x| < 0.5 the Kummer series F(x) = x e^{−x²} Σ x^{2n}/(n!(2n+1)) (positive
//!   terms); for 0.5 ≤ |x| < 10 Rybicki's sum F(x) ≈ π^{−1/2} Σ_{n odd} e^{−(x−nh)²}/n with
//!   h = 1/4 (exact in binary), whose error is of order e^{−(π/2h)²} = e^{−4π²} ≈ 7·10⁻¹⁸;
//!   beyond, the asymptotic series F(x) = (2x)⁻¹ Σ (2n−1)!!/(2x²)ⁿ. F is odd.
//!
//! Tested against mpmath at 40 digits (`tools/reference/special_functions.py` writes
//! `tests/data/special_error_function.json`, read by `tests/special_functions.rs`), every
//! branch and both sides of each switch, to 1e-15 relative.

/// erf(x), the `libm` crate's (within one ulp).
///
/// ```
/// use granshear::special::error_function::erf;
/// assert_eq!(erf(0.0), 0.0);
/// assert!((erf(1.0) - 0.842_700_792_949_714_9).abs() < 1e-16);
/// ```
pub fn erf(x: f64) -> f64 {
    libm::erf(x)
}

/// erfc(x) = 1 − erf(x), the `libm` crate's (within one ulp, no cancellation for large x).
///
/// ```
/// use granshear::special::error_function::erfc;
/// assert!((erfc(5.0) / 1.537_459_794_428_034_8e-12 - 1.0).abs() < 1e-15);
/// ```
pub fn erfc(x: f64) -> f64 {
    libm::erfc(x)
}

/// Above this erfcx takes its asymptotic series (erfc(26) ≈ 5.7·10⁻²⁹⁶ is still normal).
const ERFCX_ASYMPTOTIC: f64 = 26.0;

/// erfcx(x) = e^{x²} erfc(x), the scaled complementary error function: 1 at 0, about
/// 1/(x√π) for large x, finite and accurate for every x ≥ 0.
///
/// ```
/// use granshear::special::error_function::erfcx;
/// assert_eq!(erfcx(0.0), 1.0);
/// let x = 1e4;
/// assert!((erfcx(x) * x * std::f64::consts::PI.sqrt() - 1.0).abs() < 1e-8);
/// ```
pub fn erfcx(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    if x < 0.0 {
        // 2e^{x²} − erfcx(|x|): e^{x²} overflows to +∞ first, a true infinity.
        return 2.0 * exp_square(-x) - erfcx(-x);
    }
    if x < ERFCX_ASYMPTOTIC {
        return erfc(x) * exp_square(x);
    }
    if x.is_infinite() {
        return 0.0;
    }
    // (x√π)⁻¹ Σ (−1)ⁿ (2n−1)!!/(2x²)ⁿ: at x ≥ 26 the terms fall by (2n−1)/1352 each.
    let u = 1.0 / (2.0 * x * x);
    let (mut term, mut sum) = (1.0, 1.0);
    for n in 1..40 {
        term *= -((2 * n - 1) as f64) * u;
        sum += term;
        if term.abs() < 1e-18 * sum.abs() {
            break;
        }
    }
    sum / (x * std::f64::consts::PI.sqrt())
}

/// e^{x²} with x² = hi + lo split exactly, so the rounding of x² (which e^{x²} would
/// multiply by x² in relative error) does not enter: e^{hi}·(1 + lo), |lo| ≤ ulp(hi)/2.
fn exp_square(x: f64) -> f64 {
    let hi = x * x;
    let lo = x.mul_add(x, -hi);
    hi.exp() * (1.0 + lo)
}

/// Dawson's function F(x) = e^{−x²} ∫₀ˣ e^{t²} dt = (√π/2) e^{−x²} erfi(x): odd, x near
/// 0, largest (0.5410…) at x ≈ 0.924, and 1/(2x) for large x.
///
/// ```
/// use granshear::special::error_function::dawson;
/// assert_eq!(dawson(0.0), 0.0);
/// assert!((dawson(1.0) - 0.538_079_506_912_768_4).abs() < 3e-16);
/// assert!((dawson(1e6) * 2e6 - 1.0).abs() < 1e-12);
/// assert_eq!(dawson(-2.0), -dawson(2.0));
/// ```
pub fn dawson(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    let y = x.abs();
    let value = if y < 0.5 {
        dawson_kummer(y)
    } else if y < 10.0 {
        dawson_rybicki(y)
    } else {
        dawson_asymptotic(y)
    };
    value.copysign(x)
}

/// x e^{−x²} Σ x^{2n}/(n!(2n+1)), all terms positive (|x| < 0.5: under 20 terms).
fn dawson_kummer(x: f64) -> f64 {
    let x2 = x * x;
    let (mut power, mut sum) = (1.0, 1.0);
    for n in 1..40 {
        power *= x2 / n as f64;
        let term = power / (2 * n + 1) as f64;
        sum += term;
        if term < 1e-18 * sum {
            break;
        }
    }
    x * (-x2).exp() * sum
}

/// Rybicki's sum (Numerical Recipes §6.10) with h = 1/4: π^{−1/2} Σ_{n odd}
/// e^{−(x−nh)²}/n over the odd n with |x − nh| ≤ 7 (the rest is below e^{−49}).
fn dawson_rybicki(x: f64) -> f64 {
    const H: f64 = 0.25;
    const REACH: f64 = 7.0;
    let first = ((x - REACH) / H).floor() as i64;
    let last = ((x + REACH) / H).ceil() as i64;
    let mut sum = 0.0;
    // Small terms first, from both ends inwards, then the large ones near n ≈ x/h.
    let mut terms: Vec<f64> = (first..=last)
        .filter(|n| n.rem_euclid(2) == 1)
        .map(|n| {
            let t = x - n as f64 * H; // n·h exact: h is a power of two
            (-t * t).exp() / n as f64
        })
        .collect();
    terms.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
    for t in terms {
        sum += t;
    }
    sum / std::f64::consts::PI.sqrt()
}

/// (2x)⁻¹ Σ (2n−1)!!/(2x²)ⁿ for x ≥ 10 (terms fall by (2n−1)/200 or faster).
fn dawson_asymptotic(x: f64) -> f64 {
    let u = 1.0 / (2.0 * x * x);
    let (mut term, mut sum) = (1.0, 1.0);
    for n in 1..60 {
        term *= (2 * n - 1) as f64 * u;
        sum += term;
        if term < 1e-18 * sum {
            break;
        }
    }
    sum / (2.0 * x)
}
