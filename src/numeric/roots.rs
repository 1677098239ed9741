//! Bracketed root finding: Brent's method (zeroin) with relative and absolute tolerances.
//!
//! # Why this module exists
//!
//! The `roots` crate (0.0.8) was measured on this project's kind of equations (the test
//! `tests/numeric_roots.rs` reproduces every number). Its `find_root_brent`
//! * uses one absolute tolerance for both $x$ and $f(x)$: with $10^{-15}$, a root near
//!   $e^{-20}$ (of $\ln(x e^{20})$ on $[10^{-12}, 1]$) came out with a relative error of
//!   $4.7\cdot10^{-8}$, one near $1.2\cdot10^{-300}$ with 92 % (the bracket is "converged"
//!   before the first step), and near $10^6$ the $x$ test can never pass (one ulp is
//!   $1.2\cdot10^{-10}$), so it stops only if $|f|$ happens to drop below $10^{-15}$;
//! * accepts a point as a root as soon as $|f|$ is below that tolerance, so for a function
//!   that is tiny everywhere it returns an *end of the bracket* as the root;
//! * tests the bracket by $f(a)\\,f(b) > 0$, which underflows to 0 for tiny values of the
//!   same sign and then "finds" a root where there is none;
//! * evaluates $f$ at the bracket ends again in every iteration, about twice as many
//!   evaluations as netlib's zeroin.
//!
//! [`Brent`] is netlib's `zeroin` (Brent 1973, ch. 4) with its tolerance split into a
//! relative and an absolute part, a sign test that cannot underflow, and a stop only on a
//! small *bracket* (or an exact zero), never on a small $|f|$ alone. On the comparison
//! problems of the tests it finds every root to $\le 2.2\cdot10^{-16}$ relative and uses
//! 8–31 evaluations where the `roots` crate uses 14–66 (a triple root takes 156).
//!
//! ```
//! use granshear::numeric::roots::{expand_bracket, Brent};
//! // A root on [0, inf): grow a bracket, then solve. ln(1 + x) = 3 at x = e^3 - 1.
//! let f = |x: f64| x.ln_1p() - 3.0;
//! let (lo, hi) = expand_bracket(f, 0.0, 1.0, 2.0, 50).unwrap();
//! let r = Brent::default().find(f, lo, hi).unwrap();
//! assert!((r.value - 3f64.exp_m1()).abs() <= r.error_estimate.max(4.0 * f64::EPSILON * r.value));
//! ```

use crate::error::{Error, Range};

/// A root found by [`Brent::find`].
///
/// The computed $f$ changes sign on `bracket` (or vanishes exactly at `value`), and
/// `value` is one of its ends, so $|\text{value} - x^{\ast}| \le$ `error_estimate` for a root
/// $x^{\ast}$ of the computed $f$.
///
/// ```
/// use granshear::numeric::roots::Brent;
/// let r = Brent::default().find(|x| x * x - 2.0, 0.0, 2.0).unwrap();
/// assert!(r.bracket.0 <= r.value && r.value <= r.bracket.1);
/// assert!(r.error_estimate <= 4.0 * f64::EPSILON * r.value);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The end of the final bracket with the smaller $|f|$.
    pub value: f64,
    /// The final bracket $(lo, hi)$, $lo \le hi$, on which $f$ changes sign.
    pub bracket: (f64, f64),
    /// $hi - lo$: a bound on the distance from `value` to a sign change of $f$.
    pub error_estimate: f64,
    /// How many times $f$ was called.
    pub evaluations: u32,
    /// Whether the bracket met the tolerance (false: `max_evaluations` ran out first).
    pub converged: bool,
}

/// Brent's method (netlib zeroin) on a bracket $[a, b]$ with $f(a)\\,f(b) < 0$.
///
/// Each step takes inverse quadratic (or secant) interpolation through the last three
/// points when it lands well inside the bracket and shrinks it fast enough, and a
/// bisection otherwise, so the bracket always contains a sign change and the method
/// is never slower than about three times bisection. With the current best end $b$ and
/// the other end $c$ it stops when
/// $$ |c - b| \le \text{rel\\\_tol}\\,|b| + \text{abs\\\_tol}, $$
/// when $f(b) = 0$ exactly, or when no double lies strictly between $b$ and $c$. Steps are
/// never shorter than $\tfrac12(\text{rel\\\_tol}\\,|b| + \text{abs\\\_tol})$. The defaults
/// reproduce netlib's `zeroin` with `tol` = 0 (its $2\varepsilon|b| + \tfrac12$`tol` is half
/// the bracket above).
///
/// ```
/// use granshear::numeric::roots::Brent;
/// // A root near e^-20, to full relative precision.
/// let r0 = (-20f64).exp();
/// let r = Brent::default().find(|x| (x / r0).ln(), 1e-12, 1e-6).unwrap();
/// assert!((r.value - r0).abs() <= 4.0 * f64::EPSILON * r0 && r.converged);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Brent {
    /// Relative bracket width at which to stop; raised to $2\varepsilon$ if smaller (the
    /// step $\tfrac12\text{rel\\\_tol}|b|$ must move $b$ by at least one ulp).
    pub rel_tol: f64,
    /// Absolute bracket width at which to stop; 0 is fine, since the search also stops
    /// when the bracket holds no double inside. Needed for a root at exactly $x = 0$
    /// that the iteration does not hit: a multiple root there (e.g. $x^3$) converges only
    /// linearly toward 0, which a relative tolerance never stops before
    /// `max_evaluations`.
    pub abs_tol: f64,
    /// Evaluations of $f$ allowed, the two at the ends included (so at least 2 are made).
    pub max_evaluations: u32,
}

impl Default for Brent {
    /// $\text{rel\\\_tol} = 4\varepsilon$ (netlib's zeroin), $\text{abs\\\_tol} = 0$ (a positive
    /// default such as $10^{-300}$ would cost all digits of roots below $10^{-284}$), and
    /// 1000 evaluations (bisection through a thousand binades).
    ///
    /// ```
    /// let b = granshear::numeric::roots::Brent::default();
    /// assert_eq!((b.rel_tol, b.abs_tol, b.max_evaluations), (4.0 * f64::EPSILON, 0.0, 1000));
    /// ```
    fn default() -> Self {
        Brent { rel_tol: 4.0 * f64::EPSILON, abs_tol: 0.0, max_evaluations: 1000 }
    }
}

/// Whether `x` and `y` are both nonzero and have the same sign. Unlike `x * y > 0` this
/// does not underflow for tiny values.
fn same_sign(x: f64, y: f64) -> bool {
    (x > 0.0 && y > 0.0) || (x < 0.0 && y < 0.0)
}

fn finite_end(name: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::out_of_range(
            name,
            value,
            Range::open(f64::NEG_INFINITY, f64::INFINITY),
            "(a bracket end must be finite)",
        ))
    }
}

fn non_negative(name: &'static str, value: f64) -> Result<f64, Error> {
    crate::error::check(name, value, Range::closed_open(0.0, f64::INFINITY), "")
}

impl Brent {
    /// A root of $f$ in $[a, b]$ (either order).
    ///
    /// $f(a)$ and $f(b)$ must have opposite signs; $\pm\infty$ counts as a sign. An exact
    /// zero at an end is returned as the root (the other end is then not evaluated when
    /// it is the first). Infinite values take part only in the sign tests: the next step
    /// is a bisection.
    ///
    /// # Errors
    /// * [`Error::OutOfRange`] for a non-finite $a$ or $b$, or a negative or NaN tolerance;
    /// * [`Error::NoSolution`] when $f$ has the same sign at both ends (the message gives
    ///   the bracket and both values);
    /// * [`Error::NonFinite`] when $f$ returns NaN (at an end or inside).
    ///
    /// Running out of `max_evaluations` is not an error: the result has
    /// `converged == false` and the bracket reached.
    ///
    /// ```
    /// use granshear::numeric::roots::Brent;
    /// let b = Brent::default();
    /// // Tiny everywhere, but the root is found, not an end.
    /// let r = b.find(|x| 1e-30 * (x - 0.3), 0.0, 1.0).unwrap();
    /// assert!((r.value - 0.3).abs() <= 4.0 * f64::EPSILON * 0.3);
    /// assert!(b.find(|x| x * x + 1.0, -1.0, 1.0).is_err());
    /// ```
    pub fn find<F: FnMut(f64) -> f64>(&self, mut f: F, a: f64, b: f64) -> Result<Root, Error> {
        let (a, b) = (finite_end("a", a)?, finite_end("b", b)?);
        let rel_tol = non_negative("rel_tol", self.rel_tol)?.max(2.0 * f64::EPSILON);
        let abs_tol = non_negative("abs_tol", self.abs_tol)?;
        let exact = |x: f64, evaluations: u32| Root {
            value: x,
            bracket: (x, x),
            error_estimate: 0.0,
            evaluations,
            converged: true,
        };
        let nan_at = |x: f64| Error::NonFinite {
            method: "Brent",
            detail: format!("f is NaN at x = {x} while searching a root in [{}, {}]", a.min(b), a.max(b)),
        };

        let mut fa = f(a);
        if fa == 0.0 {
            return Ok(exact(a, 1));
        }
        if fa.is_nan() {
            return Err(nan_at(a));
        }
        let (mut a, mut b) = (a, b);
        let mut fb = f(b);
        let mut evaluations = 2u32;
        if fb == 0.0 {
            return Ok(exact(b, evaluations));
        }
        if fb.is_nan() {
            return Err(nan_at(b));
        }
        if same_sign(fa, fb) {
            return Err(Error::NoSolution(format!(
                "f does not change sign on [{}, {}]: f({a}) = {fa:e}, f({b}) = {fb:e}",
                a.min(b),
                a.max(b)
            )));
        }

        // zeroin's variables: b is the best point, c the other end of the bracket, a the
        // previous b; d the last step, e the one before.
        let (mut c, mut fc) = (a, fa);
        let mut d = b - a;
        let mut e = d;
        loop {
            if fc.abs() < fb.abs() {
                (a, b, c) = (b, c, b);
                (fa, fb, fc) = (fb, fc, fb);
            }
            let tol1 = 0.5 * (rel_tol * b.abs() + abs_tol);
            let xm = 0.5 * (c - b);
            let bracket_done = xm.abs() <= tol1 || b + xm == b || b + xm == c;
            if bracket_done || fb == 0.0 || evaluations >= self.max_evaluations {
                let width = if fb == 0.0 { 0.0 } else { (c - b).abs() };
                let bracket = if fb == 0.0 { (b, b) } else { (b.min(c), b.max(c)) };
                return Ok(Root {
                    value: b,
                    bracket,
                    error_estimate: width,
                    evaluations,
                    converged: bracket_done || fb == 0.0,
                });
            }

            let all_finite = fa.is_finite() && fb.is_finite() && fc.is_finite();
            if e.abs() >= tol1 && fa.abs() > fb.abs() && all_finite {
                let s = fb / fa;
                let (mut p, mut q);
                if a == c {
                    // Only two distinct points so far: secant.
                    p = 2.0 * xm * s;
                    q = 1.0 - s;
                } else {
                    // Inverse quadratic interpolation through a, b, c.
                    let (qa, r) = (fa / fc, fb / fc);
                    p = s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0));
                    q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
                }
                if p > 0.0 {
                    q = -q;
                } else {
                    p = -p;
                }
                // Accept the interpolation only if it stays within 3/4 of the way to c
                // and is less than half the step before last (Brent's convergence
                // guarantee); otherwise bisect.
                if 2.0 * p < 3.0 * xm * q - (tol1 * q).abs() && p < (0.5 * e * q).abs() {
                    e = d;
                    d = p / q;
                } else {
                    d = xm;
                    e = d;
                }
            } else {
                d = xm;
                e = d;
            }
            a = b;
            fa = fb;
            let step = if d.abs() > tol1 { d } else { tol1.copysign(xm) };
            // A step below the resolution of b (tiny tolerances near 0) would stall.
            b = if b + step == b { b + xm } else { b + step };
            fb = f(b);
            evaluations += 1;
            if fb.is_nan() {
                return Err(nan_at(b));
            }
            if same_sign(fb, fc) {
                c = a;
                fc = fa;
                d = b - a;
                e = d;
            }
        }
    }

    /// [`Brent::find`] for a function that can fail: the first error of `f` is returned
    /// as it is (a failed ODE step stays a failed ODE step), not as "f is NaN". Where `f`
    /// succeeds, the search and its result are those of [`Brent::find`].
    ///
    /// ```
    /// use granshear::{Error, numeric::roots::Brent};
    /// let b = Brent::default();
    /// assert!((b.try_find(|x| Ok(x - 0.25), 0.0, 1.0)?.value - 0.25).abs() < 1e-15);
    /// let failing = |x: f64| if x > 0.5 { Err(Error::NoSolution("inner".into())) } else { Ok(x - 0.75) };
    /// assert_eq!(b.try_find(failing, 0.0, 1.0).unwrap_err(), Error::NoSolution("inner".into()));
    /// # Ok::<(), Error>(())
    /// ```
    pub fn try_find<F: FnMut(f64) -> Result<f64, Error>>(&self, f: F, a: f64, b: f64) -> Result<Root, Error> {
        keeping_inner_error(f, |g| self.find(g, a, b))
    }
}

/// Grows a bracket from `start` until $f$ changes sign: tries
/// $x_i = \text{start} + \text{step}\\,(1 + g + \dots + g^{i-1})$ ($g$ = `growth`) for
/// $i = 1, \dots,$ `max_steps` and returns the last two points $(lo, hi)$, ordered, as soon
/// as $f(x_{i-1})$ and $f(x_i)$ differ in sign (or $f(x_i) = 0$, which gives
/// $(x_i, x_i)$; $f(\text{start}) = 0$ gives $(\text{start}, \text{start})$).
///
/// Meant for roots on $[a, \infty)$ (or $(-\infty, b]$ with a negative `step`), before
/// [`Brent::find`].
///
/// # Errors
/// * [`Error::OutOfRange`] for a non-finite `start`, a zero or non-finite `step`, or
///   `growth` not in $[1, \infty)$;
/// * [`Error::NonFinite`] when $f$ returns NaN; [`Error::Overflow`] when the next point
///   overflows;
/// * [`Error::NoConvergence`] when `max_steps` pass without a sign change.
///
/// ```
/// use granshear::numeric::roots::{expand_bracket, Brent};
/// // 10 - ln x has its root at e^10 ≈ 22026.
/// let (lo, hi) = expand_bracket(|x: f64| 10.0 - x.ln(), 1.0, 1.0, 2.0, 60).unwrap();
/// let r = Brent::default().find(|x| 10.0 - x.ln(), lo, hi).unwrap();
/// assert!((r.value - 10f64.exp()).abs() < 1e-10);
/// ```
pub fn expand_bracket<F: FnMut(f64) -> f64>(
    mut f: F,
    start: f64,
    step: f64,
    growth: f64,
    max_steps: u32,
) -> Result<(f64, f64), Error> {
    let start = finite_end("start", start)?;
    if !(step.is_finite() && step != 0.0) {
        return Err(Error::out_of_range(
            "step",
            step,
            Range::open(f64::NEG_INFINITY, f64::INFINITY),
            "(must be finite and nonzero)",
        ));
    }
    crate::error::check("growth", growth, Range::closed_open(1.0, f64::INFINITY), "")?;
    let nan_at = |x: f64| Error::NonFinite {
        method: "bracket expansion",
        detail: format!("f is NaN at x = {x} while expanding a bracket"),
    };
    let (mut x0, mut f0) = (start, f(start));
    if f0 == 0.0 {
        return Ok((start, start));
    }
    if f0.is_nan() {
        return Err(nan_at(start));
    }
    let mut h = step;
    for _ in 0..max_steps {
        let x1 = x0 + h;
        if !x1.is_finite() {
            return Err(Error::Overflow {
                name: "x",
                detail: format!("no sign change of f between {start} and {x0}: the next point overflows"),
            });
        }
        let f1 = f(x1);
        if f1 == 0.0 {
            return Ok((x1, x1));
        }
        if f1.is_nan() {
            return Err(nan_at(x1));
        }
        if !same_sign(f0, f1) {
            return Ok((x0.min(x1), x0.max(x1)));
        }
        (x0, f0) = (x1, f1);
        h *= growth;
    }
    Err(Error::NoConvergence {
        method: "bracket expansion",
        detail: format!(
            "no sign change of f between {start} and {x0} in {max_steps} steps (f = {f0:e} there)"
        ),
    })
}

/// [`expand_bracket`] for a function that can fail: the first error of `f` is returned as
/// it is, not as "f is NaN"; where `f` succeeds, the same bracket.
///
/// ```
/// use granshear::{Error, numeric::roots::try_expand_bracket};
/// let f = |x: f64| if x > 3.0 { Err(Error::NoSolution("inner".into())) } else { Ok(10.0 - x) };
/// assert_eq!(try_expand_bracket(f, 1.0, 1.0, 2.0, 60).unwrap_err(), Error::NoSolution("inner".into()));
/// ```
pub fn try_expand_bracket<F: FnMut(f64) -> Result<f64, Error>>(
    f: F,
    start: f64,
    step: f64,
    growth: f64,
    max_steps: u32,
) -> Result<(f64, f64), Error> {
    keeping_inner_error(f, |g| expand_bracket(g, start, step, growth, max_steps))
}

/// Runs `search` on `f` with each failure of `f` turned into NaN (which every search
/// here stops at), and returns `f`'s first error instead of the search's if there was one.
fn keeping_inner_error<T, F: FnMut(f64) -> Result<f64, Error>>(
    mut f: F,
    search: impl FnOnce(&mut dyn FnMut(f64) -> f64) -> Result<T, Error>,
) -> Result<T, Error> {
    let mut inner = None;
    let result = search(&mut |x| match f(x) {
        Ok(value) => value,
        Err(e) => {
            inner.get_or_insert(e);
            f64::NAN
        }
    });
    match (result, inner) {
        (Err(_), Some(e)) => Err(e),
        (result, _) => result,
    }
}
