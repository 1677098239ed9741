//! The running Chebyshev integral against antiderivatives known in closed form, on
//! grids that are even, crowded, repeated, and that end next to a singularity.

use granshear::numeric::cumulative::Cumulative;

/// The largest relative error of `start + ∫_{x0}^{x} g` against `start + integral(x0, x)`.
fn worst(g: impl Fn(f64) -> f64, integral: impl Fn(f64, f64) -> f64, x: &[f64], start: f64) -> (f64, u32) {
    let r = Cumulative::default().accumulate(g, x, start);
    assert!(r.converged);
    let e = x
        .iter()
        .zip(&r.values)
        .map(|(&x1, v)| {
            let want = start + integral(x[0], x1);
            ((v - want) / want).abs()
        })
        .fold(0.0, f64::max);
    (e, r.evaluations)
}

#[test]
fn smooth_integrands_to_a_few_ulps_at_every_point() {
    let even: Vec<f64> = (0..=10_000).map(|i| i as f64 / 10_000.0 * 20.0).collect();
    let crowded: Vec<f64> = (0..=10_000).map(|i| 20.0 * (i as f64 / 10_000.0).powi(6)).collect();
    let repeated: Vec<f64> = (0..=200).map(|i| (i / 2) as f64 * 0.1).collect();
    for x in [&even, &crowded, &repeated] {
        for rate in [-3.0, -0.5, 0.5, 1.0] {
            // e^{r a} expm1(r (b − a))/r keeps its digits for b close to a.
            let exact = |a: f64, b: f64| (rate * a).exp() * (rate * (b - a)).exp_m1() / rate;
            let (e, _) = worst(|t| (rate * t).exp(), exact, x, 1e-3);
            assert!(e <= 1e-14, "e^({rate} x): {e:e}");
        }
        let (e, _) = worst(|t| 1.0 / (1.0 + t * t), |a, b| b.atan() - a.atan(), x, 0.5);
        assert!(e <= 1e-14, "1/(1 + x²): {e:e}");
    }
}

#[test]
fn calls_do_not_grow_with_the_grid() {
    let grid = |n: usize| (0..=n).map(|i| 10.0 * i as f64 / n as f64).collect::<Vec<f64>>();
    let exact = |a: f64, b: f64| b.sin() - a.sin() + 2.0 * (b - a);
    let (_, coarse) = worst(|t| t.cos() + 2.0, exact, &grid(10), 1.0);
    let (_, fine) = worst(|t| t.cos() + 2.0, exact, &grid(100_000), 1.0);
    assert_eq!(coarse, fine);
}

#[test]
fn a_square_root_just_past_the_end_is_resolved_by_halving() {
    // √(1 + δ − x) on [0, 1]: a branch point δ beyond the last point.
    for delta in [1e-3, 1e-6, 1e-9] {
        let x: Vec<f64> = (0..=1000).map(|i| i as f64 / 1000.0).collect();
        let exact = |a: f64, b: f64| 2.0 / 3.0 * ((1.0 + delta - a).powf(1.5) - (1.0 + delta - b).powf(1.5));
        let (e, calls) = worst(|t: f64| (1.0 + delta - t).sqrt(), exact, &x, 1.0);
        assert!(e <= 1e-14, "δ = {delta}: {e:e} in {calls} calls");
    }
}

#[test]
fn empty_and_single_point_grids() {
    let r = Cumulative::default().accumulate(|t| t, &[], 1.0);
    assert!(r.values.is_empty() && r.evaluations == 0);
    let r = Cumulative::default().accumulate(|t| t, &[3.0], 1.0);
    assert_eq!((r.values[0], r.evaluations), (1.0, 0));
    let r = Cumulative::default().accumulate(|t| t, &[0.0, f64::NAN], 1.0);
    assert!(!r.converged && r.values.iter().all(|v| v.is_nan()));
}
