//! Tests of `granshear::numeric::ode` (DOP853) against closed forms and mpmath
//! references (`tests/data/ode_reference.json`, written by `tools/reference/ode.py`),
//! and of its step-size control against E. Hairer's `dop853.f` itself: the same
//! accepted and rejected steps and right-hand-side evaluations on nine runs
//! (`tests/data/dop853_counts.json`, see `tools/reference/README.md`).
//!
//! Error measure: at each output point, `‖y − y_ref‖∞ / max(‖y_ref‖∞, floor)`, i.e.
//! relative to the size of the state there. `floor` is 0 except where the solution
//! passes through zero, where the error is measured relative to the solution's
//! amplitude instead (stated per problem).
//!
//! `cargo test --release -- --ignored --nocapture accuracy_table` prints the table of
//! errors and costs quoted in the module doc.

use std::collections::HashMap;
use std::f64::consts::PI;

use approx::assert_relative_eq;
use granshear::error::Error;
use granshear::numeric::ode::{Dop853, Solution, State, MIN_RTOL};
use serde::Deserialize;

#[derive(Deserialize)]
struct Problem {
    x0: f64,
    y0: Vec<f64>,
    x: Vec<f64>,
    y: Vec<Vec<f64>>,
    #[serde(default)]
    c: f64,
    #[serde(default)]
    lambda: f64,
}

#[derive(Deserialize)]
struct Reference {
    problems: HashMap<String, Problem>,
}

fn reference() -> Reference {
    serde_json::from_str(include_str!("data/ode_reference.json"))
        .expect("tests/data/ode_reference.json must parse; regenerate it with tools/reference/ode.py")
}

fn problem<'a>(r: &'a Reference, name: &str) -> &'a Problem {
    r.problems.get(name).unwrap_or_else(|| panic!("problem {name} missing from the reference file"))
}

/// Tolerances as the default's: relative control down to |y| = 1e-6.
fn tol(rtol: f64) -> Dop853 {
    Dop853 { rtol, atol: rtol * 1e-6, ..Dop853::default() }
}

/// What one run achieved against the reference.
#[derive(Debug, Clone, Copy)]
struct Measured {
    /// Largest error relative to the state's size (see the file doc).
    rel: f64,
    /// Largest absolute error.
    abs: f64,
    /// The solver's own estimate of the largest absolute error.
    estimate: f64,
    /// Whether `y_error` bounds the true error at every point and component.
    pointwise_bound: bool,
    evaluations: u32,
    steps: u32,
    rejected: u32,
}

fn measure<const N: usize>(sol: &Solution<N>, p: &Problem, floor: f64) -> Measured {
    assert_eq!(sol.x, p.x, "the output points are the requested ones, exactly");
    let mut m = Measured {
        rel: 0.0,
        abs: 0.0,
        estimate: sol.error_estimate,
        pointwise_bound: true,
        evaluations: sol.evaluations,
        steps: sol.steps,
        rejected: sol.rejected,
    };
    for k in 0..p.x.len() {
        let want = State::<N>::from_column_slice(&p.y[k]);
        let err = (sol.y[k] - want).abs();
        m.abs = m.abs.max(err.max());
        m.rel = m.rel.max(err.max() / want.amax().max(floor));
        if (0..N).any(|i| err[i] > sol.y_error[k][i]) {
            m.pointwise_bound = false;
        }
    }
    m
}

/// The test problems: name, error floor, and a runner taking a solver and a mode
/// (false: `solve`, true: `solve_with_global_estimate`).
type Runner = Box<dyn Fn(&Dop853, bool, &Problem) -> Measured>;

fn run<const N: usize, F>(d: &Dop853, global: bool, p: &Problem, f: F, floor: f64) -> Measured
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let y0 = State::<N>::from_column_slice(&p.y0);
    let sol =
        if global { d.solve_with_global_estimate(f, p.x0, y0, &p.x) } else { d.solve(f, p.x0, y0, &p.x) };
    let sol = sol.unwrap_or_else(|e| panic!("solve failed: {e}"));
    measure(&sol, p, floor)
}

fn problems() -> Vec<(&'static str, Runner)> {
    vec![
        ("exp_decay", Box::new(|d, g, p| run(d, g, p, |_x, y: &State<1>| -y, 0.0))),
        (
            "logistic_c1",
            Box::new(|d, g, p| {
                let c = p.c;
                run(d, g, p, move |_x, y: &State<1>| y.map(|v| v * (1.0 - v) / c), 0.0)
            }),
        ),
        (
            "logistic_c5",
            Box::new(|d, g, p| {
                let c = p.c;
                run(d, g, p, move |_x, y: &State<1>| y.map(|v| v * (1.0 - v) / c), 0.0)
            }),
        ),
        (
            // ‖(cos, −sin)‖∞ ≥ 1/√2, so the per-point relative error is well defined.
            "oscillator",
            Box::new(|d, g, p| run(d, g, p, |_x, y: &State<2>| State::<2>::new(y[1], -y[0]), 0.0)),
        ),
        (
            "sqrt_start",
            Box::new(|d, g, p| run(d, g, p, |x: f64, _y: &State<1>| State::<1>::new(-x.sqrt()), 0.0)),
        ),
        (
            "coupled_sqrt",
            Box::new(|d, g, p| {
                run(
                    d,
                    g,
                    p,
                    |x: f64, y: &State<2>| State::<2>::new(y[0] * (1.0 - y[0]), -(x * y[0]).sqrt()),
                    0.0,
                )
            }),
        ),
        (
            // y = sin x + e^{λx} crosses zero: error relative to the amplitude 1.
            "prothero_robinson",
            Box::new(|d, g, p| {
                let lam = p.lambda;
                run(d, g, p, move |x: f64, y: &State<1>| y.map(|v| lam * (v - x.sin()) + x.cos()), 1.0)
            }),
        ),
        ("exp_backward", Box::new(|d, g, p| run(d, g, p, |_x, y: &State<1>| -y, 0.0))),
        (
            // Ends at y(0) = 0: error relative to |y(4)| = 16/3 there.
            "sqrt_backward",
            Box::new(|d, g, p| run(d, g, p, |x: f64, _y: &State<1>| State::<1>::new(-x.sqrt()), 16.0 / 3.0)),
        ),
        (
            "logistic_single_end",
            Box::new(|d, g, p| {
                let c = p.c;
                run(d, g, p, move |_x, y: &State<1>| y.map(|v| v * (1.0 - v) / c), 0.0)
            }),
        ),
    ]
}

#[test]
fn every_problem_within_1e_11_at_rtol_1e_12() {
    let r = reference();
    let d = Dop853::default();
    for (name, runner) in problems() {
        let m = runner(&d, false, problem(&r, name));
        assert!(m.rel <= 1e-11, "{name}: relative error {:e} ({m:?})", m.rel);
        assert!(m.estimate >= m.abs, "{name}: estimate below the true error ({m:?})");
    }
}

#[test]
fn error_estimates_bound_the_true_error() {
    let r = reference();
    for rtol in [1e-6, 1e-8, 1e-10, 1e-12] {
        for (name, runner) in problems() {
            let p = problem(&r, name);
            // solve's propagated local-error sum: claimed from rtol = 1e-8 down (at
            // 1e-6 the embedded estimate is no longer pessimistic enough; exp_decay
            // then sees 0.9× its true error at one point).
            if rtol <= 1e-8 {
                let local = runner(&tol(rtol), false, p);
                assert!(
                    local.pointwise_bound && local.estimate >= local.abs,
                    "solve, {name}, rtol {rtol:e}: {local:?}"
                );
            }
            let global = runner(&tol(rtol), true, p);
            assert!(
                global.estimate >= global.abs,
                "solve_with_global_estimate, {name}, rtol {rtol:e}: {global:?}"
            );
        }
    }
}

#[test]
fn error_falls_with_the_tolerance() {
    // Tolerance proportionality, which solve_with_global_estimate relies on: a 100×
    // tighter rtol gives a much smaller error (unless already at rounding level).
    let r = reference();
    for (name, runner) in problems() {
        let p = problem(&r, name);
        let e8 = runner(&tol(1e-8), false, p).rel;
        let e10 = runner(&tol(1e-10), false, p).rel;
        assert!(e10 < e8 / 10.0 || e10 < 1e-14, "{name}: {e8:e} -> {e10:e}");
    }
}

/// Least-squares slope of log(error) against log(1/n).
fn fitted_order(ns: &[u32], errors: &[f64]) -> f64 {
    let pts: Vec<(f64, f64)> = ns.iter().zip(errors).map(|(&n, &e)| (-f64::from(n).ln(), e.ln())).collect();
    let m = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mx, my) = (sx / m, sy / m);
    let num: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let den: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    num / den
}

#[test]
fn observed_order_is_8() {
    // Fixed steps (no error control) on the oscillator over one period: the error
    // falls by 2⁸ = 256 per halving of h (measured 254.8 and 256.9).
    let g = |_x: f64, y: &State<2>| State::<2>::new(y[1], -y[0]);
    let ns = [5u32, 10, 20, 40];
    let errors: Vec<f64> = ns
        .iter()
        .map(|&n| {
            let y = Dop853::fixed_steps(g, 0.0, State::<2>::new(1.0, 0.0), 2.0 * PI, n).expect("fixed steps");
            (y - State::<2>::new(1.0, 0.0)).amax()
        })
        .collect();
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((7.8..=8.2).contains(&order), "observed order {order} from {errors:?}");
    }
    // A non-linear, non-autonomous problem, y' = y cos x (y = e^{sin x}) on [0, 3]:
    // pairwise ratios wobble (8.4, 7.8, 7.7) as the error constant is not yet
    // constant, so fit the slope over h = 0.5 … 0.125, above the rounding floor.
    let f = |x: f64, y: &State<1>| y * x.cos();
    let exact = 3f64.sin().exp();
    let ns = [6u32, 8, 12, 16, 24];
    let errors: Vec<f64> = ns
        .iter()
        .map(|&n| {
            let y = Dop853::fixed_steps(f, 0.0, State::<1>::new(1.0), 3.0, n).expect("fixed steps");
            (y[0] - exact).abs()
        })
        .collect();
    let order = fitted_order(&ns, &errors);
    assert!((7.6..=8.4).contains(&order), "fitted order {order} from {errors:?}");
}

#[test]
fn final_value_is_hit_not_extrapolated() {
    // x_end = 50/3 is not where a step would end by itself. The final value must
    // agree with mpmath's, and f must never be called beyond x_end.
    let r = reference();
    let p = problem(&r, "logistic_single_end");
    let x_end = p.x[0];
    let mut x_max = f64::NEG_INFINITY;
    let f = |x: f64, y: &State<1>| {
        x_max = x_max.max(x);
        y.map(|v| v * (1.0 - v))
    };
    let sol = Dop853::default().solve(f, 0.0, State::<1>::new(1e-4), &p.x).expect("solve");
    assert!(x_max <= x_end, "f called at {x_max} > x_end = {x_end}");
    assert_eq!(sol.x, vec![x_end]);
    assert_relative_eq!(sol.y[0][0], p.y[0][0], max_relative = 1e-12);

    // The same end point as part of a grid gives the same final value as on its own
    // (the last point comes from the step that ends there either way).
    let mut grid: Vec<f64> = (1..50).map(|k| f64::from(k) * x_end / 50.0).collect();
    grid.push(x_end);
    let on_grid = Dop853::default()
        .solve(|_x, y: &State<1>| y.map(|v| v * (1.0 - v)), 0.0, State::<1>::new(1e-4), &grid)
        .expect("solve");
    assert_relative_eq!(on_grid.y[49][0], p.y[0][0], max_relative = 1e-12);
    assert_eq!(*on_grid.x.last().expect("non-empty"), x_end);
}

#[test]
fn short_intervals_whose_span_rounds_are_not_overstepped() {
    // 0.1 + (0.3 − 0.1) = 0.30000000000000004 > 0.3: the first-step heuristic and the
    // last step must evaluate f at 0.3 itself, not at the rounded sum.
    for (x0, x_end) in [(0.1, 0.3), (0.3, 0.1), (1e6, 1e6 + 0.1)] {
        let mut outside = 0;
        let (lo, hi) = if x0 < x_end { (x0, x_end) } else { (x_end, x0) };
        let f = |x: f64, y: &State<1>| {
            if x < lo || x > hi {
                outside += 1;
            }
            -y
        };
        let sol = Dop853::default().solve(f, x0, State::<1>::new(1.0), &[x_end]).expect("solve");
        assert_eq!(outside, 0, "[{x0}, {x_end}]");
        assert_relative_eq!(sol.y[0][0], (x0 - x_end).exp(), max_relative = 1e-11);
    }
}

#[test]
fn backward_to_a_square_root_point_never_steps_past_it() {
    // y' = −√x from 4 down to 0: any call with x < 0 would be a step beyond x_end.
    let r = reference();
    let p = problem(&r, "sqrt_backward");
    let mut x_min = f64::INFINITY;
    let f = |x: f64, _y: &State<1>| {
        x_min = x_min.min(x);
        State::<1>::new(-x.sqrt())
    };
    let sol = Dop853::default().solve(f, p.x0, State::<1>::new(p.y0[0]), &p.x).expect("solve");
    assert!(x_min >= 0.0, "f called at x = {x_min}");
    assert_eq!(sol.x.last().copied(), Some(0.0));
    assert!(sol.y.last().expect("non-empty")[0].abs() < 1e-12);
}

#[test]
fn output_grid_may_start_at_x0_and_repeat_points() {
    let sol = Dop853::default()
        .solve(|_x, y: &State<1>| -y, 0.0, State::<1>::new(1.0), &[0.0, 0.0, 1.0, 1.0, 2.0])
        .expect("solve");
    assert_eq!(sol.x, vec![0.0, 0.0, 1.0, 1.0, 2.0]);
    assert_eq!(sol.y[0][0], 1.0);
    assert_eq!(sol.y_error[0][0], 0.0);
    assert_eq!(sol.y[2], sol.y[3]);
    assert_relative_eq!(sol.y[4][0], (-2f64).exp(), max_relative = 1e-12);
    // Nothing to integrate: no evaluation at all.
    let trivial =
        Dop853::default().solve(|_x, y: &State<1>| -y, 3.0, State::<1>::new(1.0), &[3.0]).expect("solve");
    assert_eq!((trivial.evaluations, trivial.steps), (0, 0));
}

#[test]
fn transient_non_finite_right_hand_side_is_retried() {
    // f fails (NaN) the first three times it is asked about x > 0.5: the steps are
    // rejected and retried shorter, and the result is unaffected.
    let mut failures = 0;
    let f = |x: f64, y: &State<1>| {
        if x > 0.5 && failures < 3 {
            failures += 1;
            return State::<1>::new(f64::NAN);
        }
        -y
    };
    let sol = Dop853::default().solve(f, 0.0, State::<1>::new(1.0), &[1.0, 2.0]).expect("solve recovers");
    assert!(sol.rejected >= 3);
    assert_relative_eq!(sol.y[1][0], (-2f64).exp(), max_relative = 1e-11);
}

#[test]
fn events_stop_at_a_threshold() {
    // Logistic φ' = φ(1−φ)/c from 1e-4: φ reaches ½ at x = c·ln(1/φ0 − 1).
    let c = 5.0;
    let phi0 = 1e-4;
    let x_half = c * (1.0 / phi0 - 1.0_f64).ln();
    let grid: Vec<f64> = (0..=50).map(f64::from).collect();
    let sol = Dop853::default()
        .solve_until(
            move |_x, y: &State<1>| y.map(|v| v * (1.0 - v) / c),
            |_x, y| y[0] - 0.5,
            0.0,
            State::<1>::new(phi0),
            &grid,
        )
        .expect("solve_until");
    let event = sol.event.expect("the threshold is crossed");
    assert_relative_eq!(event.x, x_half, max_relative = 1e-12);
    assert_relative_eq!(event.y[0], 0.5, max_relative = 1e-11);
    assert!(event.y[0] >= 0.5, "the event point lies on the far side of the crossing");
    assert_eq!(sol.x.last().copied(), Some(x_half.floor()));
    // Integrating backwards from beyond the threshold finds the same crossing.
    let back = Dop853::default()
        .solve_until(
            move |_x, y: &State<1>| y.map(|v| v * (1.0 - v) / c),
            |_x, y| y[0] - 0.5,
            50.0,
            State::<1>::new(1.0 / (1.0 + (1.0 / phi0 - 1.0) * (-50.0 / c).exp())),
            &[0.0],
        )
        .expect("solve_until backwards");
    let event = back.event.expect("crossed backwards");
    assert_relative_eq!(event.x, x_half, max_relative = 1e-11);
    assert!(back.x.is_empty());
}

#[test]
fn events_at_the_start_and_never() {
    let f = |_x: f64, y: &State<1>| -y;
    let at_start = Dop853::default()
        .solve_until(f, |_x, y| y[0] - 1.0, 0.0, State::<1>::new(1.0), &[0.0, 1.0])
        .expect("solve_until");
    assert_eq!(at_start.event.map(|e| e.x), Some(0.0));
    assert_eq!(at_start.x, vec![0.0]);
    let never = Dop853::default()
        .solve_until(f, |_x, y| y[0] + 1.0, 0.0, State::<1>::new(1.0), &[1.0])
        .expect("solve_until");
    assert!(never.event.is_none());
    assert_relative_eq!(never.y[0][0], (-1f64).exp(), max_relative = 1e-12);
}

fn is_out_of_range<T: std::fmt::Debug>(r: Result<T, Error>, name: &str) {
    match r {
        Err(Error::OutOfRange { name: n, .. }) => assert_eq!(n, name),
        other => panic!("expected OutOfRange for {name}, got {other:?}"),
    }
}

fn is_no_convergence<T: std::fmt::Debug>(r: Result<T, Error>) -> String {
    match r {
        Err(e @ Error::NoConvergence { .. }) => e.to_string(),
        other => panic!("expected NoConvergence, got {other:?}"),
    }
}

#[test]
fn bad_arguments_are_errors_not_panics() {
    let f = |_x: f64, y: &State<1>| -y;
    let y0 = State::<1>::new(1.0);
    let ok = Dop853::default();
    for rtol in [0.0, -1e-8, f64::NAN, f64::INFINITY, 1.0, MIN_RTOL / 2.0] {
        is_out_of_range(Dop853 { rtol, ..ok }.solve(f, 0.0, y0, &[1.0]), "rtol");
    }
    for atol in [0.0, -1.0, f64::NAN] {
        is_out_of_range(Dop853 { atol, ..ok }.solve(f, 0.0, y0, &[1.0]), "atol");
    }
    is_out_of_range(Dop853 { max_steps: 0, ..ok }.solve(f, 0.0, y0, &[1.0]), "max_steps");
    for h in [0.0, -0.1, f64::NAN] {
        is_out_of_range(Dop853 { initial_step: Some(h), ..ok }.solve(f, 0.0, y0, &[1.0]), "initial_step");
    }
    is_out_of_range(ok.solve(f, 0.0, State::<1>::new(f64::NAN), &[1.0]), "y0");
    is_out_of_range(ok.solve(f, 0.0, State::<1>::new(f64::INFINITY), &[1.0]), "y0");
    is_out_of_range(ok.solve(f, f64::NAN, y0, &[1.0]), "x0");
    is_out_of_range(ok.solve(f, 0.0, y0, &[]), "x_out.len()");
    is_out_of_range(ok.solve(f, 0.0, y0, &[1.0, f64::NAN]), "x_out");
    // Unsorted, and sorted but starting on the wrong side of x0.
    is_out_of_range(ok.solve(f, 0.0, y0, &[1.0, 0.5, 2.0]), "x_out");
    is_out_of_range(ok.solve(f, 0.0, y0, &[-1.0, 1.0]), "x_out");
    is_out_of_range(ok.solve(f, 0.0, y0, &[-1.0, -0.5]), "x_out");
    is_out_of_range(ok.solve(f, 0.0, y0, &[1.0, 0.0]), "x_out");
    // A right-hand side undefined at the start.
    is_out_of_range(ok.solve(|_x, _y: &State<1>| State::<1>::new(f64::NAN), 0.0, y0, &[1.0]), "f(x0, y0)");
    // Event function returning NaN.
    is_out_of_range(ok.solve_until(f, |_x, _y| f64::NAN, 0.0, y0, &[1.0]), "g(x, y)");
    // fixed_steps checks too.
    is_out_of_range(Dop853::fixed_steps(f, 0.0, y0, 1.0, 0), "steps");
    is_out_of_range(Dop853::fixed_steps(f, 0.0, State::<1>::new(f64::NAN), 1.0, 4), "y0");
    // The global-estimate variant validates the same way.
    is_out_of_range(Dop853 { rtol: 0.0, ..ok }.solve_with_global_estimate(f, 0.0, y0, &[1.0]), "rtol");
}

#[test]
fn failures_to_converge_are_errors() {
    // Blow-up: y' = y², y(0) = 1 has y = 1/(1 − x), singular at x = 1.
    let msg = is_no_convergence(Dop853::default().solve(
        |_x, y: &State<1>| y.map(|v| v * v),
        0.0,
        State::<1>::new(1.0),
        &[2.0],
    ));
    assert!(msg.contains("DOP853"), "{msg}");
    // Too few steps allowed.
    let msg = is_no_convergence(Dop853 { max_steps: 5, ..Dop853::default() }.solve(
        |_x, y: &State<2>| State::<2>::new(y[1], -y[0]),
        0.0,
        State::<2>::new(1.0, 0.0),
        &[100.0],
    ));
    assert!(msg.contains("max_steps"), "{msg}");
    // A right-hand side that becomes and stays NaN beyond x = 0.5.
    let nan_beyond_half = |x: f64, y: &State<1>| if x > 0.5 { State::<1>::new(f64::NAN) } else { -y };
    let msg = is_no_convergence(Dop853::default().solve(nan_beyond_half, 0.0, State::<1>::new(1.0), &[1.0]));
    assert!(msg.contains("not finite"), "{msg}");
    // fixed_steps has no way to retry.
    is_no_convergence(Dop853::fixed_steps(nan_beyond_half, 0.0, State::<1>::new(1.0), 1.0, 10));
}

#[test]
#[ignore = "prints the accuracy table; run with --ignored --nocapture"]
fn accuracy_table() {
    let r = reference();
    println!(
        "{:<20} {:>7} | {:>9} {:>9} {:>6} {:>5} {:>4} | {:>9} {:>9} {:>6}",
        "problem", "rtol", "rel.err", "estimate", "evals", "steps", "rej", "rel.err(G)", "estim.(G)", "evals"
    );
    for (name, runner) in problems() {
        let p = problem(&r, name);
        for rtol in [1e-8, 1e-10, 1e-12] {
            let m = runner(&tol(rtol), false, p);
            let g = runner(&tol(rtol), true, p);
            println!(
                "{:<20} {:>7.0e} | {:>9.1e} {:>9.1e} {:>6} {:>5} {:>4} | {:>9.1e} {:>9.1e} {:>6}",
                name,
                rtol,
                m.rel,
                m.estimate / m.abs.max(1e-300),
                m.evaluations,
                m.steps,
                m.rejected,
                g.rel,
                g.estimate / g.abs.max(1e-300),
                g.evaluations
            );
        }
    }
    println!("(estimate columns: estimate / true absolute error; ≥ 1 means it bounds)");
    let d = Dop853::default();
    for (name, runner) in problems() {
        let m = runner(&d, false, problem(&r, name));
        println!("default (rtol 1e-12, atol 1e-18) {name:<20} rel {:.1e} evals {}", m.rel, m.evaluations);
    }
}

#[test]
fn an_interval_of_one_ulp_is_crossed_in_one_step() {
    // y' = y from x0 = 21.468288217738 to the next double: before the fix this was a
    // "step size underflow" (the gravity-shear profile met it at a localization depth).
    let x0 = 21.468288217738f64;
    let x1 = f64::from_bits(x0.to_bits() + 1);
    let d = Dop853 { rtol: 1e-13, atol: 1e-15, ..Dop853::default() };
    let sol = d.solve(|_x, y: &State<1>| State::<1>::new(y[0]), x0, State::<1>::new(1.0), &[x1]).unwrap();
    let want = (x1 - x0).exp();
    assert!((sol.y[0][0] - want).abs() <= 2.0 * f64::EPSILON, "{} vs {want}", sol.y[0][0]);
}

/// One run of Hairer's `dop853.f` (`tests/data/dop853_counts.json`; how it was made is
/// in the file and in `tools/reference/README.md`).
#[derive(Deserialize)]
struct HairerCase {
    name: String,
    problem: String,
    x0: f64,
    x_end: f64,
    y0: Vec<f64>,
    rtol: f64,
    atol: f64,
    initial_step: Option<f64>,
    nfcn: u32,
    nstep: u32,
    naccpt: u32,
    nrejct: u32,
    rejected_before_first_accept: u32,
    y_end: Vec<f64>,
}

#[derive(Deserialize)]
struct HairerRuns {
    cases: Vec<HairerCase>,
}

/// The Arenstorf orbit of Hairer's `dr_dop853.f`, written as its `FAREN`.
fn arenstorf(_x: f64, y: &State<4>) -> State<4> {
    let mu = 0.012277471;
    let mu1 = 1.0 - mu;
    let r1 = (y[0] + mu) * (y[0] + mu) + y[1] * y[1];
    let r1 = r1 * r1.sqrt();
    let r2 = (y[0] - mu1) * (y[0] - mu1) + y[1] * y[1];
    let r2 = r2 * r2.sqrt();
    State::<4>::new(
        y[2],
        y[3],
        y[0] + 2.0 * y[3] - mu1 * (y[0] + mu) / r1 - mu * (y[0] - mu1) / r2,
        y[1] - 2.0 * y[2] - mu1 * y[1] / r1 - mu * y[1] / r2,
    )
}

/// Runs one case with only `x_end` as output point, so that, like the Fortran with
/// `IOUT = 0`, no step computes the dense output's extra stages.
fn run_hairer_case<const N: usize, F>(case: &HairerCase, f: F) -> (Solution<N>, Vec<f64>)
where
    F: FnMut(f64, &State<N>) -> State<N>,
{
    let d = Dop853 { rtol: case.rtol, atol: case.atol, initial_step: case.initial_step, ..Dop853::default() };
    let y0 = State::<N>::from_column_slice(&case.y0);
    let sol = d.solve(f, case.x0, y0, &[case.x_end]).unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let y_end = sol.y[0].iter().copied().collect();
    (sol, y_end)
}

#[test]
fn step_and_evaluation_counts_equal_hairers_dop853() {
    let runs: HairerRuns = serde_json::from_str(include_str!("data/dop853_counts.json"))
        .expect("tests/data/dop853_counts.json must parse");
    assert!(runs.cases.len() >= 9);
    for case in &runs.cases {
        // The end values agree to what rounding differences can do: the arithmetic
        // is the Fortran's up to the order of operations (e.g. `(Σ aⱼkⱼ)·h` against
        // `h·(Σ aⱼkⱼ)`), so each step differs by ulps, which the flow then carries to
        // the end. Measured: ≤ 1.1e-15 relative on y' = −y and the logistic pair;
        // ≤ 2.3e-10 on the Arenstorf orbit, whose close approach to the moon amplifies
        // perturbations ~10⁴-fold (a local error of rtol = 1e-7 ends as a global error
        // of 7e-4 in y₃), so its bound is 1e-9.
        let (((evaluations, steps, rejected), y_end), tolerance) = match case.problem.as_str() {
            "arenstorf" => (counts(run_hairer_case::<4, _>(case, arenstorf)), 1e-9),
            "exp_decay" => (counts(run_hairer_case::<1, _>(case, |_x, y: &State<1>| -y)), 1e-14),
            "logistic_sqrt" => (
                counts(run_hairer_case::<2, _>(case, |z: f64, y: &State<2>| {
                    State::<2>::new(y[0] * (1.0 - y[0]), -(z * y[0]).sqrt())
                })),
                1e-14,
            ),
            other => panic!("{}: unknown problem {other}", case.name),
        };
        let name = &case.name;
        // Same controller, same step sequence: every attempt is accepted or rejected
        // alike. dop853.f leaves rejections before the first accepted step out of
        // NREJCT; `rejected` counts them.
        assert_eq!(steps, case.naccpt, "{name}: accepted steps");
        assert_eq!(steps + rejected, case.nstep, "{name}: attempted steps");
        assert_eq!(rejected, case.nrejct + case.rejected_before_first_accept, "{name}: rejected steps");
        // dop853.f adds 2 to NFCN for f(x0) and HINIT's Euler step even when WORK(7)
        // supplies the first step and HINIT is skipped.
        let calls = case.nfcn - u32::from(case.initial_step.is_some());
        assert_eq!(evaluations, calls, "{name}: right-hand-side evaluations");
        let scale = case.y_end.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        assert_eq!(y_end.len(), case.y_end.len(), "{name}: dimension");
        for (i, (&got, &want)) in y_end.iter().zip(&case.y_end).enumerate() {
            assert!((got - want).abs() <= tolerance * scale, "{name}: y[{i}] = {got} vs Fortran {want}");
        }
    }
}

fn counts<const N: usize>((sol, y_end): (Solution<N>, Vec<f64>)) -> ((u32, u32, u32), Vec<f64>) {
    ((sol.evaluations, sol.steps, sol.rejected), y_end)
}
