//! Baselines, not building blocks: the `quadrature` crate (0.1.2, a dev-dependency) wrapped
//! as our [`Integral`], so the tests (`tests/numeric_quadrature.rs`), the accuracy–work
//! bench and the timing example can set its measured defects beside our tanh-sinh.
//! Included by path (`#[path = …] mod quadrature_crate;`) from each of those crates.
#![allow(dead_code)] // each including crate uses part of it

use granshear::numeric::quad::Integral;

/// The `quadrature` crate's (0.1.2) double-exponential rule, as an [`Integral`].
///
/// A fast path for loose tolerances and the baseline of the tests. Its defects, measured
/// against mpmath (see the module docs and `tests/numeric_quadrature.rs`): the transform
/// is cut at $|t| \le 3$, so no node is closer than $\sim 2\cdot10^{-14}(b-a)$ to an end and
/// end singularities limit the accuracy to $10^{-13}$–$10^{-7}$; its error estimate
/// (squared last difference when the digits seem to double) can be below the true
/// error; at most 385 evaluations; non-finite integrand values are silently replaced
/// by 0. `target_abs_error` is its absolute target; `converged` is its own estimate
/// meeting it, not a guarantee.
pub fn double_exponential<F: Fn(f64) -> f64>(f: F, a: f64, b: f64, target_abs_error: f64) -> Integral {
    from_crate(quadrature::double_exponential::integrate(f, a, b, target_abs_error), target_abs_error)
}

/// The `quadrature` crate's (0.1.2) Clenshaw–Curtis rule, as an [`Integral`].
///
/// Baseline only: it samples the ends themselves (non-finite values become 0) and was
/// measured $3\cdot10^{-5}$ to $3\cdot10^{-3}$ off on this project's singular integrals.
pub fn clenshaw_curtis<F: Fn(f64) -> f64>(f: F, a: f64, b: f64, target_abs_error: f64) -> Integral {
    from_crate(quadrature::clenshaw_curtis::integrate(f, a, b, target_abs_error), target_abs_error)
}

/// The `quadrature` crate's output as an [`Integral`]; `converged` is its own estimate
/// meeting the target.
fn from_crate(o: quadrature::Output, target_abs_error: f64) -> Integral {
    Integral {
        value: o.integral,
        error_estimate: o.error_estimate,
        evaluations: o.num_function_evaluations,
        converged: o.error_estimate <= target_abs_error,
    }
}
