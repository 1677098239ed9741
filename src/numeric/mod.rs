//! Numerical building blocks and the general-closure solvers.
//!
//! - [`quad`]: tanh-sinh quadrature whose integrand sees its exact distance to each end,
//!   for the endpoint singularities of every flow integral (log at φM, square-root zeros).
//! - [`roots`]: bracketed Brent (zeroin) with relative and absolute tolerances.
//! - [`ode`]: adaptive DOP853 with dense output and event location.
//! - [`cumulative`]: running integrals at many points from piecewise Chebyshev
//!   antiderivatives, for profiles.
//!
//! All three exist because the crates we measured lose digits exactly where granshear's
//! integrands and equations are delicate (`quadrature` 0.1.2 cuts its transform short of
//! the ends; `roots` 0.0.8 uses one absolute tolerance for x and f; `ode_solvers` 0.6.2
//! extrapolated its last point; `russell_ode` needs BLAS/LAPACK). Each module's docs list
//! what was measured; the tests in `tests/numeric_*.rs` reproduce those numbers.
//!
//! ```
//! use granshear::numeric::{quad::TanhSinh, roots::Brent};
//! let i = TanhSinh::default().integrate_fn(|x| x.cos(), 0.0, 1.0);
//! let r = Brent::default().find(|x| x.cos() - x, 0.0, 1.0).unwrap();
//! assert!((i.value - 1f64.sin()).abs() < 1e-15 && (r.value.cos() - r.value).abs() < 1e-15);
//! ```

pub mod chute;
pub mod cumulative;
pub mod free_surface;
pub mod friction_law;
pub mod gravity;
pub mod ode;
pub mod profile;
pub mod quad;
pub mod roots;

use crate::model::Compaction;
use cumulative::Cumulative;
use quad::{Integral, TanhSinh};

/// ∫ f(φ) dφ over the gaps [u_low, u_high], each node's compaction built from its exact
/// gap, as every flow integral is taken. The error estimate adds to the rule's own a floor
/// of 8 ulps of the value for the rounding inside the integrand (logarithms, square roots,
/// quotients), which no refinement of the rule can see.
pub(crate) fn integrate_over_gap(
    rule: &TanhSinh,
    phi_max: f64,
    f: impl Fn(Compaction) -> f64,
    u_low: f64,
    u_high: f64,
) -> Integral {
    let integral = rule.integrate(|u, _, _| f(Compaction::from_gap(phi_max, u)), u_low, u_high);
    Integral {
        error_estimate: integral.error_estimate + 8.0 * f64::EPSILON * integral.value.abs(),
        ..integral
    }
}

/// A running integral along a profile: I_0 = `start`, I_i = I_{i−1} + ∫ dI/dx dx from
/// x_{i−1} to x_i, for abscissas `xs` that increase (ln u, −ln u or a log-odds, whichever
/// the profile's ODE integrates). `density` is dI/dx; `piece(i)` is the piece ending at
/// point i by a quadrature that sees its exact ends. Returns the values, the closure
/// evaluations and the summed error estimate.
///
/// Profiles end at a singular edge (the free surface, the plug edge, the upper plate of
/// a layer whose shear stops at φ*), so the last interval of non-zero width goes to
/// `piece`, as do the first ones while the running value is still 0 (a relative
/// tolerance needs a non-zero scale) or grows more than eightfold per piece (a
/// [`Cumulative`] panel may add at most 8 times the running value, so it would climb from
/// a tiny start in many small panels), or an abscissa is not finite. Between them, one
/// [`Cumulative`] run, whose calls of `density` do not grow with the points.
pub(crate) fn running_integral(
    cumulative: &Cumulative,
    xs: &[f64],
    density: impl Fn(f64) -> f64,
    piece: impl Fn(usize) -> Integral,
    start: f64,
) -> (Vec<f64>, u32, f64) {
    let n = xs.len();
    let mut values = vec![start; n];
    // (evaluations, error estimate) spent so far.
    let mut tally = (0u32, 0.0);
    let take_piece = |i: usize, values: &mut [f64], tally: &mut (u32, f64)| {
        let integral = piece(i);
        tally.0 += integral.evaluations;
        tally.1 += integral.error_estimate;
        values[i] = values[i - 1] + integral.value;
    };
    // The last interval of non-zero width; the equal abscissas after it add nothing.
    let last = (1..n).rev().find(|&i| xs[i] != xs[i - 1]).unwrap_or(0);
    let tiny = |values: &[f64], i: usize| values[i] == 0.0 || (i > 0 && values[i] > 8.0 * values[i - 1]);
    let mut i = 0;
    while i < last && (tiny(&values, i) || !xs[i].is_finite()) {
        take_piece(i + 1, &mut values, &mut tally);
        i += 1;
    }
    if i + 1 < last {
        // The ODE's abscissas at depths an ulp apart may come out an ulp out of order;
        // the exact ones are monotone, so a running maximum restores them.
        let monotone: Vec<f64> = xs[i..last]
            .iter()
            .scan(f64::NEG_INFINITY, |high, &x| {
                *high = high.max(x);
                Some(*high)
            })
            .collect();
        let running = cumulative.accumulate(&density, &monotone, values[i]);
        values[i..last].copy_from_slice(&running.values);
        tally.0 += running.evaluations;
        tally.1 += running.error_estimate;
    }
    if i < last {
        take_piece(last, &mut values, &mut tally);
    }
    if n > 0 {
        let end = values[last];
        values[last + 1..].fill(end);
    }
    (values, tally.0, tally.1)
}

/// [`running_integral`] of ∫ f du over monotone gaps, in x = ±ln u (the sign that makes x
/// increase; dI/dx = u f(u)), the pieces by tanh-sinh between the exact gaps.
pub(crate) fn running_integral_over_gaps(
    rule: &TanhSinh,
    cumulative: &Cumulative,
    phi_max: f64,
    f: impl Fn(Compaction) -> f64,
    gaps: &[f64],
    log_gaps: &[f64],
    start: f64,
) -> (Vec<f64>, u32, f64) {
    let sign = if gaps.last() >= gaps.first() { 1.0 } else { -1.0 };
    let xs: Vec<f64> = log_gaps.iter().map(|y| sign * y).collect();
    let density = |x: f64| {
        let u = (sign * x).exp();
        u * f(Compaction::from_gap(phi_max, u))
    };
    let piece = |i: usize| {
        let (a, b) = (gaps[i - 1], gaps[i]);
        integrate_over_gap(rule, phi_max, &f, a.min(b), a.max(b))
    };
    running_integral(cumulative, &xs, density, piece, start)
}
