//! Quadrature against 40-digit mpmath references (`tests/data/quad_reference.json`, made
//! by `tools/reference/quadrature.py`), and the measured defects of the `quadrature`
//! crate. Run with `--nocapture` to see the tables.

#[path = "common/quadrature_crate.rs"]
mod quadrature_crate;
use granshear::numeric::quad::{Integral, TanhSinh};
use serde::Deserialize;

#[derive(Deserialize)]
struct Reference {
    cases: Vec<RefCase>,
}

#[derive(Deserialize)]
struct RefCase {
    name: String,
    a: String,
    b: String,
    hi: String,
    lo: String,
}

/// ln u for u in (0, 1), given u and 1 - u both to full relative precision.
fn ln_unit(u: f64, one_minus_u: f64) -> f64 {
    if u <= 0.5 {
        u.ln()
    } else {
        (-one_minus_u).ln_1p()
    }
}

type Dist = fn(f64, f64, f64) -> f64;
type Plain = fn(f64) -> f64;

const U0: f64 = 2.5;
const PHI_M: f64 = 0.636;

/// The integrand of each reference case: written with the exact distances, and as a
/// plain f(x) for the `quadrature` crate (None for infinite ranges, which it lacks).
fn integrand(name: &str) -> (Dist, Option<Plain>) {
    match name {
        "heap_sqrt_log" => (
            |t, ta, tb| (-ln_unit(ta, tb)).sqrt() / (0.65 - 0.15 * t),
            Some(|t| (-t.ln()).sqrt() / (0.65 - 0.15 * t)),
        ),
        "heap_log_pow_1_5" => (
            |t, ta, tb| (-ln_unit(ta, tb)).powf(1.5) / (0.65 - 0.15 * t),
            Some(|t| (-t.ln()).powf(1.5) / (0.65 - 0.15 * t)),
        ),
        "cos_over_sqrt" => (|x, xa, _| x.cos() / xa.sqrt(), Some(|x| x.cos() / x.sqrt())),
        "quarter_circle" => (|x, _, xb| (xb * (1.0 + x)).sqrt(), Some(|x| (1.0 - x * x).sqrt())),
        "log_log" => (|_, xa, xb| ln_unit(xa, xb) * ln_unit(xb, xa), Some(|x| x.ln() * (1.0 - x).ln())),
        "power_m0_9" => (|_, xa, _| xa.powf(-0.9), Some(|x| x.powf(-0.9))),
        "log_over_sqrt" => (|_, xa, xb| ln_unit(xa, xb) / xa.sqrt(), Some(|x| x.ln() / x.sqrt())),
        "inv_sqrt_both_ends" => (|_, xa, xb| 1.0 / (xa * xb).sqrt(), Some(|x| 1.0 / (x * (1.0 - x)).sqrt())),
        "exp_0_3" => (|x, _, _| x.exp(), Some(|x| x.exp())),
        "runge" => (|x, _, _| 1.0 / (1.0 + 25.0 * x * x), Some(|x| 1.0 / (1.0 + 25.0 * x * x))),
        "one_over_one_plus_x" => (|x, _, _| 1.0 / (1.0 + x), Some(|x| 1.0 / (1.0 + x))),
        "gauss_3" => (|x, _, _| (-x * x).exp(), Some(|x| (-x * x).exp())),
        "log_cos_10x" => {
            (|x, xa, xb| ln_unit(xa, xb) * (10.0 * x).cos(), Some(|x| x.ln() * (10.0 * x).cos()))
        }
        "sqrt_log_ratio" => (
            |u, _, ub| {
                let log = if ub < 0.5 * U0 { -(-ub / U0).ln_1p() } else { (U0 / u).ln() };
                log.sqrt()
            },
            Some(|u| (U0 / u).ln().sqrt()),
        ),
        "phi_log" => (
            |phi, _, d| -(d / PHI_M).ln() / (1.0 - phi),
            Some(|phi| -((PHI_M - phi) / PHI_M).ln() / (1.0 - phi)),
        ),
        "sqrt_zero_exp" => (|x, _, xb| (-x).exp() * xb.sqrt(), Some(|x| (-x).exp() * (2.0 - x).sqrt())),
        "offset_inv_sqrt" => (|_, xa, _| 1.0 / xa.sqrt(), Some(|x| 1.0 / (x - 1000.0).sqrt())),
        "semi_exp_over_sqrt" => (|x, xa, _| (-x).exp() / xa.sqrt(), None),
        "semi_lorentz" => (|x, _, _| 1.0 / (1.0 + x * x), None),
        "semi_log_over_square" => (|x, xa, _| xa.ln_1p() / (x * x), None),
        "semi_depth_profile" => (|x, xa, _| (-x / 0.3).exp() * xa.ln_1p() / xa.sqrt(), None),
        other => panic!("no integrand for reference case {other}"),
    }
}

struct Case {
    name: String,
    a: f64,
    b: f64,
    hi: f64,
    lo: f64,
    f: Dist,
    plain: Option<Plain>,
}

impl Case {
    /// |value - reference| / |reference|, measured against hi + lo (well below one ulp).
    fn rel_err(&self, value: f64) -> f64 {
        ((value - self.hi) - self.lo).abs() / self.hi.abs()
    }
    fn abs_err(&self, value: f64) -> f64 {
        ((value - self.hi) - self.lo).abs()
    }
}

fn cases() -> Vec<Case> {
    let text = include_str!("data/quad_reference.json");
    let reference: Reference = serde_json::from_str(text).expect("quad_reference.json parses");
    let num = |s: &str| s.parse::<f64>().expect("reference number parses");
    reference
        .cases
        .iter()
        .map(|c| {
            let (f, plain) = integrand(&c.name);
            Case {
                name: c.name.clone(),
                a: num(&c.a),
                b: num(&c.b),
                hi: num(&c.hi),
                lo: num(&c.lo),
                f,
                plain,
            }
        })
        .collect()
}

/// Cases whose requested 1e-15 cannot be certified: the integrand changes sign and the
/// rounding floor 4 eps * int |f| exceeds 1e-15 |I|. The value is still checked.
const CANCELLING: &[&str] = &["log_cos_10x"];

fn strict() -> TanhSinh {
    TanhSinh { rel_tol: 1e-15, ..TanhSinh::default() }
}

fn check_honest(c: &Case, r: &Integral, what: &str) {
    assert!(
        r.error_estimate >= c.abs_err(r.value),
        "{} {what}: estimate {:.3e} below the true error {:.3e}",
        c.name,
        r.error_estimate,
        c.abs_err(r.value)
    );
}

#[test]
fn tanh_sinh_reaches_1e_15_with_honest_estimates() {
    println!("| case | rel. error | rel. estimate | evaluations | converged |");
    println!("|---|---|---|---|---|");
    for c in cases() {
        let r = strict().integrate(c.f, c.a, c.b);
        println!(
            "| {} | {:.1e} | {:.1e} | {} | {} |",
            c.name,
            c.rel_err(r.value),
            r.error_estimate / c.hi.abs(),
            r.evaluations,
            r.converged
        );
        assert!(c.rel_err(r.value) <= 1e-15, "{}: error {:.3e}", c.name, c.rel_err(r.value));
        check_honest(&c, &r, "rel_tol 1e-15");
        assert_eq!(r.converged, !CANCELLING.contains(&c.name.as_str()), "{}", c.name);
    }
}

#[test]
fn default_tolerance_converges_on_every_case() {
    for c in cases() {
        let r = TanhSinh::default().integrate(c.f, c.a, c.b);
        assert!(r.converged, "{}: {r:?}", c.name);
        assert!(c.rel_err(r.value) <= 1e-15, "{}: error {:.3e}", c.name, c.rel_err(r.value));
        check_honest(&c, &r, "default");
    }
}

#[test]
fn estimate_bounds_the_error_at_every_level() {
    for c in cases() {
        let (_, levels) = strict().trace(c.f, c.a, c.b);
        for l in levels.iter().skip(1) {
            assert!(
                l.error_estimate >= c.abs_err(l.value),
                "{} level {}: estimate {:.3e} < error {:.3e}",
                c.name,
                l.level,
                l.error_estimate,
                c.abs_err(l.value)
            );
        }
    }
}

/// The difference sequences of these two cases look alike through level 2 (digits
/// doubling), yet at level 3 one is exact to 4e-19 and the other is off by 2e-15: no
/// rule that reads only the differences may extrapolate, so the estimate is the last
/// difference and certifying 1e-15 costs one more level.
#[test]
fn why_the_estimate_does_not_extrapolate() {
    let all = cases();
    let find = |n: &str| all.iter().find(|c| c.name == n).expect("case exists");
    let run = |c: &Case| strict().trace(c.f, c.a, c.b).1;
    let (heap, ratio) = (find("heap_sqrt_log"), find("sqrt_log_ratio"));
    let (lh, lr) = (run(heap), run(ratio));
    for k in 1..=3 {
        println!(
            "level {k}: heap err {:.1e} (diff {:.1e}) | sqrt_log_ratio err {:.1e} (diff {:.1e})",
            heap.rel_err(lh[k].value),
            (lh[k].value - lh[k - 1].value).abs() / heap.hi,
            ratio.rel_err(lr[k].value),
            (lr[k].value - lr[k - 1].value).abs() / ratio.hi,
        );
    }
    assert!(heap.rel_err(lh[3].value) < 1e-17);
    assert!(ratio.rel_err(lr[3].value) > 1e-15);
}

#[test]
fn heap_integrand_cost() {
    let all = cases();
    let heap = all.iter().find(|c| c.name == "heap_sqrt_log").expect("heap case");
    for rel_tol in [1e-6, 1e-10, 1e-12, 1e-14, 1e-15] {
        let r = TanhSinh { rel_tol, ..TanhSinh::default() }.integrate(heap.f, heap.a, heap.b);
        println!(
            "heap rel_tol {rel_tol:.0e}: error {:.1e}, estimate {:.1e}, {} evaluations",
            heap.rel_err(r.value),
            r.error_estimate / heap.hi,
            r.evaluations
        );
        check_honest(heap, &r, "heap");
        assert!(r.converged);
        assert!(r.evaluations <= 110, "{} evaluations", r.evaluations);
    }
    let r = TanhSinh { rel_tol: 1e-12, ..TanhSinh::default() }.integrate(heap.f, heap.a, heap.b);
    assert!(r.evaluations <= 60 && heap.rel_err(r.value) < 1e-17);
}

/// The `quadrature` crate on the same cases (plain integrands f(x), as it takes them),
/// at absolute targets 1e-10 and 1e-15. Asserted only in the direction that ours is at
/// least as accurate; the crate's numbers are printed.
#[test]
fn quadrature_crate_baseline() {
    println!(
        "| case | ours err | ours est | ours n | ours(plain f) err | est | DE 1e-10 err | est | n | DE 1e-15 err | est | n | CC 1e-15 err |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut underestimates = Vec::new();
    for c in cases() {
        let ours = strict().integrate(c.f, c.a, c.b);
        let Some(plain) = c.plain else {
            println!(
                "| {} | {:.1e} | {:.1e} | {} | n/a | | n/a (infinite range) | | | | | | |",
                c.name,
                c.rel_err(ours.value),
                ours.error_estimate / c.hi.abs(),
                ours.evaluations
            );
            continue;
        };
        let ours_plain = strict().integrate_fn(plain, c.a, c.b);
        // Plain integrands lose digits to rounded abscissas; the estimate must say so.
        check_honest(&c, &ours_plain, "plain f(x)");
        let de10 = quadrature_crate::double_exponential(plain, c.a, c.b, 1e-10);
        let de15 = quadrature_crate::double_exponential(plain, c.a, c.b, 1e-15);
        let cc15 = quadrature_crate::clenshaw_curtis(plain, c.a, c.b, 1e-15);
        let rel = |r: &Integral| r.error_estimate / c.hi.abs();
        println!(
            "| {} | {:.1e} | {:.1e} | {} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {} | {:.1e} | {:.1e} | {} | {:.1e} |",
            c.name,
            c.rel_err(ours.value),
            rel(&ours),
            ours.evaluations,
            c.rel_err(ours_plain.value),
            rel(&ours_plain),
            c.rel_err(de10.value),
            rel(&de10),
            de10.evaluations,
            c.rel_err(de15.value),
            rel(&de15),
            de15.evaluations,
            c.rel_err(cc15.value),
        );
        for (tol, de) in [(1e-10, &de10), (1e-15, &de15)] {
            if de.error_estimate < c.abs_err(de.value) {
                underestimates.push(format!("{} at {tol:.0e}", c.name));
            }
            assert!(
                c.abs_err(ours.value) <= c.abs_err(de.value) + f64::EPSILON * c.hi.abs(),
                "{}: ours {:.3e} vs quadrature crate {:.3e}",
                c.name,
                c.rel_err(ours.value),
                c.rel_err(de.value)
            );
        }
    }
    println!("quadrature crate estimate below its true error: {}", underestimates.join(", "));
}

#[test]
fn empty_interval_is_zero_without_evaluations() {
    let r = TanhSinh::default().integrate(|_, _, _| panic!("must not be called"), 2.0, 2.0);
    assert_eq!(r, Integral { value: 0.0, error_estimate: 0.0, evaluations: 0, converged: true });
}

#[test]
fn reversed_limits_change_the_sign() {
    let q = TanhSinh::default();
    let up = q.integrate(|_, xa, xb| 1.0 / (xa * xb).sqrt(), 0.0, 1.0);
    let down = q.integrate(|_, xa, xb| 1.0 / (xa * xb).sqrt(), 1.0, 0.0);
    assert_eq!(down.value, -up.value);
    assert_eq!(down.error_estimate, up.error_estimate);
    let inf = f64::INFINITY;
    let down = q.integrate(|x, _, _| (-x).exp(), inf, 0.0);
    assert!((down.value + 1.0).abs() <= 1e-15 && down.converged);
}

#[test]
fn other_infinite_ranges() {
    let q = TanhSinh::default();
    let inf = f64::INFINITY;
    // (-inf, b]: the distance to b is the third argument.
    let r = q.integrate(
        |x, xa, xb| {
            assert!(xa.is_infinite() && xb > 0.0);
            (x - 1.0).exp()
        },
        -inf,
        1.0,
    );
    assert!((r.value - 1.0).abs() <= 1e-15 && r.converged, "{r:?}");
    let r = q.integrate(|x, _, _| (-x * x).exp(), -inf, inf);
    let sqrt_pi = std::f64::consts::PI.sqrt();
    assert!((r.value - sqrt_pi).abs() <= 2e-15 && r.converged, "{r:?}");
    assert!(r.error_estimate >= (r.value - sqrt_pi).abs());
}

#[test]
fn nan_limit_gives_nan() {
    let r = TanhSinh::default().integrate(|x, _, _| x, f64::NAN, 1.0);
    assert!(r.value.is_nan() && !r.converged && r.evaluations == 0);
}

/// Plain ln(x) ln(1 - x): near 1 the abscissa rounds onto 1 and the integrand is
/// -inf * 0 = NaN. Those nodes are dropped; the result stays finite and the estimate
/// covers what the rounded abscissas cost.
#[test]
fn non_finite_values_near_an_end_are_dropped() {
    let exact = 2.0 - std::f64::consts::PI.powi(2) / 6.0;
    let r = TanhSinh::default().integrate_fn(|x| x.ln() * (1.0 - x).ln(), 0.0, 1.0);
    println!("plain ln x ln(1-x): {r:?}, error {:.1e}", (r.value - exact).abs());
    assert!(r.value.is_finite());
    assert!(r.error_estimate >= (r.value - exact).abs());
    assert!((r.value - exact).abs() < 1e-12);
    // An integrand that overflows within 1e-200 of the lower end: truncated, still right.
    let r = TanhSinh::default().integrate(
        |_, xa, _| {
            if xa < 1e-200 {
                f64::INFINITY
            } else {
                xa.powf(-0.5)
            }
        },
        0.0,
        1.0,
    );
    assert!(r.converged && (r.value - 2.0).abs() <= 1e-15 && r.error_estimate >= (r.value - 2.0).abs());
}

#[test]
fn nan_in_the_middle_is_reported() {
    let r = TanhSinh::default().integrate(|x, _, _| (x - 0.5).ln(), 0.0, 1.0);
    assert!(r.value.is_nan() && !r.converged && r.error_estimate.is_infinite());
}

#[test]
fn max_levels_reached_is_flagged_and_honest() {
    let exact = 0.4 * 5f64.atan();
    let q = TanhSinh { max_levels: 4, ..TanhSinh::default() };
    let r = q.integrate_fn(|x| 1.0 / (1.0 + 25.0 * x * x), -1.0, 1.0);
    assert!(!r.converged && r.value.is_finite());
    assert!(r.error_estimate >= (r.value - exact).abs(), "{r:?}");
}

/// x^-0.99: the mass within 1e-304 of 0 (about 0.05 of the total 100) lies beyond the
/// last node; the tail term of the estimate reports it.
#[test]
fn mass_beyond_the_last_node_shows_in_the_estimate() {
    let r = TanhSinh::default().integrate(|_, xa, _| xa.powf(-0.99), 0.0, 1.0);
    let exact = 1.0 / (1.0 - 0.99);
    println!("x^-0.99: {r:?}, error {:.2e}", (r.value - exact).abs());
    assert!(!r.converged);
    assert!(r.error_estimate >= (r.value - exact).abs());
}

#[test]
fn vanishing_integral_needs_abs_tol() {
    let f = |x: f64| x.powi(3) * x.cos();
    let r = TanhSinh::default().integrate_fn(f, -1.0, 1.0);
    assert!(!r.converged && r.error_estimate >= r.value.abs() && r.evaluations < 200, "{r:?}");
    let r = TanhSinh { abs_tol: 1e-14, ..TanhSinh::default() }.integrate_fn(f, -1.0, 1.0);
    assert!(r.converged && r.value.abs() <= r.error_estimate, "{r:?}");
}
