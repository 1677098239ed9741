//! Brent's method against exactly known roots, and the measured defects of the `roots`
//! crate (0.0.8). Run with `--nocapture` to see the comparison table.

use granshear::error::Error;
use granshear::numeric::ode::{Dop853, State};
use granshear::numeric::roots::{expand_bracket, try_expand_bracket, Brent, Root};
use roots::{find_root_brent, SimpleConvergency};
use std::cell::Cell;

const EPS: f64 = f64::EPSILON;

fn rel_err(x: f64, root: f64) -> f64 {
    ((x - root) / root).abs()
}

/// Ours with default settings, counting evaluations independently of `Root`.
fn ours(f: fn(f64) -> f64, a: f64, b: f64) -> Root {
    let n = Cell::new(0u32);
    let r = Brent::default()
        .find(
            |x| {
                n.set(n.get() + 1);
                f(x)
            },
            a,
            b,
        )
        .expect("bracket has a sign change");
    assert_eq!(r.evaluations, n.get());
    r
}

/// The `roots` crate with one absolute eps for x and f, as it offers; returns the
/// value (or the error) and the number of evaluations.
fn theirs(f: fn(f64) -> f64, a: f64, b: f64, eps: f64) -> (Result<f64, String>, u32) {
    let n = Cell::new(0u32);
    let mut conv = SimpleConvergency { eps, max_iter: 200 };
    let r = find_root_brent(
        a,
        b,
        |x| {
            n.set(n.get() + 1);
            f(x)
        },
        &mut conv,
    );
    (r.map_err(|e| format!("{e:?}")), n.get())
}

/// A root known exactly as a double, and the exact sign change of the computed f there.
fn e20() -> f64 {
    (-20f64).exp()
}
const TINY: f64 = 1.2345e-300;

#[test]
fn root_near_e_minus_20_to_4_ulps() {
    let r = ours(|x| (x / e20()).ln(), 1e-12, 1e-6);
    println!("ln(x/e^-20): {r:?}, rel err {:.1e}", rel_err(r.value, e20()));
    assert!(rel_err(r.value, e20()) <= 4.0 * EPS && r.converged);
    assert!(r.bracket.0 <= e20() && e20() <= r.bracket.1);
    let r = ours(|x| (x * 20f64.exp()).ln(), 1e-12, 1.0);
    // The root of the computed f is 1/fl(e^20), within an ulp of e^-20.
    assert!(rel_err(r.value, e20()) <= 5.0 * EPS, "{:.2e}", rel_err(r.value, e20()));
}

#[test]
fn root_near_1e_minus_300_to_4_ulps() {
    for (f, a, b) in [
        ((|x| (x / TINY).ln()) as fn(f64) -> f64, 1e-301, 1e-299),
        (|x| x - TINY, 0.0, 1e-299),
        (|x| (x - TINY) * (2.0 + x.sin()), -1e-299, 1e-299),
    ] {
        let r = ours(f, a, b);
        println!("1e-300 root: {r:?}, rel err {:.1e}", rel_err(r.value, TINY));
        assert!(rel_err(r.value, TINY) <= 4.0 * EPS && r.converged);
        assert!(r.error_estimate >= (r.value - TINY).abs());
    }
}

#[test]
fn root_at_1e6() {
    let r = ours(|x| x.powi(3) - 1e18, 1.0, 1e7);
    println!("x^3 - 1e18: {r:?}");
    assert!(rel_err(r.value, 1e6) <= 4.0 * EPS && r.converged);
    let r = ours(|x| (x - 1e6) * (1.0 + x * x), 0.0, 3e6);
    assert!(rel_err(r.value, 1e6) <= 4.0 * EPS);
}

#[test]
fn triple_root() {
    // (x - 1)^3 is exact near 1 (x - 1 is exact there), so its sign changes exactly at 1.
    let r = ours(|x| (x - 1.0).powi(3), 0.0, 3.0);
    println!("(x-1)^3: {r:?}");
    assert!(rel_err(r.value, 1.0) <= 4.0 * EPS && r.converged);
    // Expanded, the cubic is rounding noise within ~1e-5 of 1: any sign change there is
    // a root of the computed f; the bracket must still hold one.
    let g = |x: f64| ((x - 3.0) * x + 3.0) * x - 1.0;
    let r = Brent::default().find(g, 0.0, 3.0).expect("sign change");
    assert!((r.value - 1.0).abs() < 1e-4);
    assert!(g(r.bracket.0) * g(r.bracket.1) <= 0.0 || g(r.value) == 0.0);
}

#[test]
fn flat_function_gives_the_root_not_an_end() {
    let r = ours(|x| 1e-30 * (x - 0.3), 0.0, 1.0);
    assert!(rel_err(r.value, 0.3) <= 4.0 * EPS, "{r:?}");
    let r = ours(|x| 1e-300 * (x - 0.3), 0.0, 1.0);
    assert!(rel_err(r.value, 0.3) <= 4.0 * EPS, "{r:?}");
    // An end is returned only if f vanishes there.
    let r = ours(|x| 1e-30 * x, 0.0, 1.0);
    assert_eq!((r.value, r.evaluations, r.error_estimate), (0.0, 1, 0.0));
    let r = ours(|x| 1e-30 * (x - 1.0), 0.0, 1.0);
    assert_eq!((r.value, r.evaluations), (1.0, 2));
}

#[test]
fn no_sign_change_is_an_error_naming_bracket_and_values() {
    let err = Brent::default().find(|x| x * x + 1.0, -1.0, 2.0).expect_err("no root");
    let msg = err.to_string();
    println!("{msg}");
    assert!(matches!(err, Error::NoSolution(_)));
    assert!(msg.contains("[-1, 2]") && msg.contains("2e0") && msg.contains("5e0"), "{msg}");
    // Tiny values of one sign: f(a) f(b) underflows to 0, the sign test must not.
    let err = Brent::default().find(|x| 1e-200 * (1.0 + x), 0.0, 1.0);
    assert!(matches!(err, Err(Error::NoSolution(_))));
}

#[test]
fn nan_is_an_error() {
    let b = Brent::default();
    assert!(matches!(b.find(|x| (x - 0.5).sqrt() - 0.1, 0.0, 1.0), Err(Error::NonFinite { .. })));
    assert!(matches!(b.find(|_| f64::NAN, 0.0, 1.0), Err(Error::NonFinite { .. })));
    let inside = |x: f64| {
        if (0.4..0.6).contains(&x) {
            f64::NAN
        } else {
            x - 0.5
        }
    };
    let err = b.find(inside, 0.0, 1.0).expect_err("NaN inside");
    assert!(err.to_string().contains("NaN"), "{err}");
}

#[test]
fn invalid_inputs_are_out_of_range() {
    let b = Brent::default();
    assert!(matches!(b.find(|x| x, f64::NAN, 1.0), Err(Error::OutOfRange { name: "a", .. })));
    assert!(matches!(b.find(|x| x, 0.0, f64::INFINITY), Err(Error::OutOfRange { name: "b", .. })));
    let bad = Brent { rel_tol: -1.0, ..Brent::default() };
    assert!(matches!(bad.find(|x| x, -1.0, 1.0), Err(Error::OutOfRange { name: "rel_tol", .. })));
}

#[test]
fn reversed_bracket_and_infinite_end_values() {
    let r = Brent::default().find(|x| x.cos() - x, 1.0, 0.0).expect("root");
    assert!(r.bracket.0 <= r.bracket.1 && (r.value.cos() - r.value).abs() < 1e-15);
    // ln(x) is -inf at 0: a valid sign.
    let r = Brent::default().find(|x| x.ln(), 0.0, 3.0).expect("root");
    assert!(rel_err(r.value, 1.0) <= 4.0 * EPS, "{r:?}");
}

#[test]
fn running_out_of_evaluations_is_flagged() {
    let b = Brent { max_evaluations: 6, ..Brent::default() };
    let r = b.find(|x| (x - 1.0).powi(3), 0.0, 3.0).expect("sign change");
    assert!(!r.converged && r.evaluations == 6);
    assert!(r.bracket.0 <= 1.0 && 1.0 <= r.bracket.1 && r.error_estimate >= (r.value - 1.0).abs());
}

#[test]
fn root_exactly_at_zero() {
    // Simple roots: the interpolation lands on 0 (or f underflows to 0) quickly.
    for f in [(|x: f64| x.sin()) as fn(f64) -> f64, |x| x * (1.0 + x * x), |x| x.exp_m1()] {
        let r = ours(f, -1.0, 2.0);
        assert!(r.converged && r.value.abs() < 1e-100 && r.evaluations < 20, "{r:?}");
    }
    // A triple root at 0 converges only linearly toward 0, where a relative tolerance
    // never stops it; abs_tol does.
    let b = Brent { abs_tol: 1e-12, ..Brent::default() };
    let r = b.find(|x| x.powi(3), -1.0, 2.0).expect("sign change");
    assert!(r.converged && r.value.abs() <= 1e-12 && r.evaluations < 200, "{r:?}");
    let r = Brent::default().find(|x| x.powi(3), -1.0, 2.0).expect("sign change");
    assert!(!r.converged && r.bracket.0 <= 0.0 && 0.0 <= r.bracket.1, "{r:?}");
}

#[test]
fn bracket_expansion() {
    let (lo, hi) = expand_bracket(|x| 10.0 - x.ln(), 1.0, 1.0, 2.0, 60).expect("sign change");
    assert!(lo < 10f64.exp() && 10f64.exp() < hi && hi <= 2.0 * lo + 1.0);
    let (lo, hi) = expand_bracket(|x| x + 50.0, 0.0, -1.0, 3.0, 10).expect("sign change");
    assert!(lo < -50.0 && -50.0 < hi);
    let err = expand_bracket(|x| x * x + 1.0, 0.0, 1.0, 2.0, 20).expect_err("never");
    assert!(matches!(err, Error::NoConvergence { .. }), "{err}");
    let err = expand_bracket(|x| x, 1.0, 1.0, 0.5, 20).expect_err("bad growth");
    assert!(matches!(err, Error::OutOfRange { name: "growth", .. }));
    assert_eq!(expand_bracket(|x| x - 3.0, 1.0, 1.0, 1.0, 5).expect("hits"), (3.0, 3.0));
}

/// Evaluation counts and errors, ours (default: 4 eps relative) against the `roots`
/// crate with eps = 1e-15 (its tolerance is absolute, for x and f alike).
#[test]
fn comparison_with_the_roots_crate() {
    struct Problem {
        name: &'static str,
        f: fn(f64) -> f64,
        a: f64,
        b: f64,
        root: f64,
    }
    let problems = [
        Problem { name: "cos x - x", f: |x| x.cos() - x, a: 0.0, b: 1.0, root: 0.7390851332151607 },
        Problem {
            name: "x^3 - 2x - 5",
            f: |x| (x * x - 2.0) * x - 5.0,
            a: 2.0,
            b: 3.0,
            root: 2.0945514815423265,
        },
        Problem { name: "x^2 - 2", f: |x| x * x - 2.0, a: 0.0, b: 2.0, root: std::f64::consts::SQRT_2 },
        Problem { name: "e^x - 2", f: |x| x.exp() - 2.0, a: -4.0, b: 4.0, root: std::f64::consts::LN_2 },
        Problem {
            name: "x e^x - 1 (omega)",
            f: |x| x * x.exp() - 1.0,
            a: 0.0,
            b: 2.0,
            root: 0.5671432904097838,
        },
        Problem { name: "tan x - x", f: |x| x.tan() - x, a: 4.0, b: 4.6, root: 4.493409457909064 },
        Problem {
            name: "ln(x e^20) near e^-20",
            f: |x| (x * 20f64.exp()).ln(),
            a: 1e-12,
            b: 1.0,
            root: e20(),
        },
        Problem { name: "ln(x/r), r = e^-20", f: |x| (x / e20()).ln(), a: 1e-12, b: 1e-6, root: e20() },
        Problem {
            name: "ln(x/r), r = 1.2345e-300",
            f: |x| (x / TINY).ln(),
            a: 1e-301,
            b: 1e-299,
            root: TINY,
        },
        Problem { name: "x^3 - 1e18", f: |x| x.powi(3) - 1e18, a: 1.0, b: 1e7, root: 1e6 },
        Problem { name: "(x-1)^3", f: |x| (x - 1.0).powi(3), a: 0.0, b: 3.0, root: 1.0 },
        Problem { name: "1e-30 (x - 0.3) (flat)", f: |x| 1e-30 * (x - 0.3), a: 0.0, b: 1.0, root: 0.3 },
        Problem {
            name: "1e-200 (1 + x) (no root)",
            f: |x| 1e-200 * (1.0 + x),
            a: 0.0,
            b: 1.0,
            root: f64::NAN,
        },
    ];
    println!("| problem | ours rel err | ours n | roots crate rel err (eps 1e-15) | roots n |");
    println!("|---|---|---|---|---|");
    let (mut fewer_or_equal, mut compared) = (0, 0);
    for p in &problems {
        let mine = Brent::default().find(p.f, p.a, p.b);
        let n_ours = Cell::new(0u32);
        let _ = Brent::default().find(
            |x| {
                n_ours.set(n_ours.get() + 1);
                (p.f)(x)
            },
            p.a,
            p.b,
        );
        let (their, n_theirs) = theirs(p.f, p.a, p.b, 1e-15);
        let show = |r: &Result<f64, String>| match r {
            Ok(x) if p.root.is_nan() => format!("returned {x:e} (there is no root)"),
            Ok(x) => format!("{:.1e}", rel_err(*x, p.root)),
            Err(e) => format!("error {e}"),
        };
        let ours_txt = match &mine {
            Ok(r) => format!("{:.1e}", rel_err(r.value, p.root)),
            Err(e) => format!("error: {e}"),
        };
        println!("| {} | {} | {} | {} | {} |", p.name, ours_txt, n_ours.get(), show(&their), n_theirs);
        if let Ok(r) = &mine {
            assert!(rel_err(r.value, p.root) <= 5.0 * EPS, "{}: {r:?}", p.name);
            // Counts are compared where the roots crate found the root (to 1e-9).
            if matches!(their, Ok(x) if rel_err(x, p.root) <= 1e-9) {
                compared += 1;
                if n_ours.get() <= n_theirs {
                    fewer_or_equal += 1;
                }
            }
        } else {
            assert!(p.root.is_nan(), "{}", p.name);
        }
    }
    println!(
        "ours used no more evaluations on {fewer_or_equal} of the {compared} problems the roots crate solved"
    );
    assert!(4 * fewer_or_equal >= 3 * compared);
}

/// The defects of `roots` 0.0.8 listed in the module docs, as measured numbers.
#[test]
fn roots_crate_defects_reproduced() {
    // One absolute eps: 4.7e-8 relative error on a root near e^-20.
    let (x, n) = theirs(|x| (x * 20f64.exp()).ln(), 1e-12, 1.0, 1e-15);
    let x = x.expect("converges");
    println!("roots crate, ln(x e^20) on [1e-12, 1]: rel err {:.2e} in {n} evaluations", rel_err(x, e20()));
    let mine = ours(|x| (x * 20f64.exp()).ln(), 1e-12, 1.0);
    println!("ours: rel err {:.2e} in {} evaluations", rel_err(mine.value, e20()), mine.evaluations);
    assert!(rel_err(mine.value, e20()) <= rel_err(x, e20()));
    // |f| tiny everywhere: an end comes back as the root.
    let (x, n) = theirs(|x| 1e-30 * (x - 0.3), 0.0, 1.0, 1e-15);
    println!("roots crate, 1e-30 (x - 0.3) on [0, 1]: returned {:?} after {n} evaluations", x);
    // f(a) f(b) underflows: a root where f never vanishes.
    let (x, _) = theirs(|x| 1e-200 * (1.0 + x), 0.0, 1.0, 1e-15);
    println!("roots crate, 1e-200 (1 + x) on [0, 1] (no root): {x:?}");
    // Full precision at 1e6 cannot be asked for.
    let (x, n) = theirs(|x| x.powi(3) - 1e18, 1.0, 1e7, 1e-15);
    println!("roots crate, x^3 - 1e18 with eps 1e-15: {x:?} after {n} evaluations");
    let (x, n) = theirs(|x| (x - 1.0).powi(3), 0.0, 3.0, 1e-15);
    println!("roots crate, (x-1)^3: {:?} after {n} evaluations", x.map(|x| rel_err(x, 1.0)));
}

/// The root of x ↦ y(1) − c for y′ = y, y(0) = x, by an ODE that cannot finish: the
/// search must report the ODE's failure (too many steps), not "f is NaN".
#[test]
fn a_failing_inner_solve_is_reported_as_itself() {
    let ode = Dop853 { max_steps: 1, ..Dop853::default() };
    let end = |x: f64| {
        let solution = ode.solve(|_t, y: &State<1>| *y, 0.0, State::<1>::new(x), &[1.0])?;
        Ok(solution.y[0][0] - 2.0)
    };
    let err = Brent::default().try_find(end, 0.5, 1.0).expect_err("the ODE fails");
    assert!(matches!(err, Error::NoConvergence { .. }), "{err}");
    let err = try_expand_bracket(end, 0.5, 0.1, 2.0, 10).expect_err("the ODE fails");
    assert!(matches!(err, Error::NoConvergence { .. }), "{err}");
    // The same solve with room to finish: the root is e^{-1}·2.
    let ode = Dop853::default();
    let end = |x: f64| {
        let solution = ode.solve(|_t, y: &State<1>| *y, 0.0, State::<1>::new(x), &[1.0])?;
        Ok(solution.y[0][0] - 2.0)
    };
    let root = Brent::default().try_find(end, 0.5, 1.0).expect("root");
    assert!(rel_err(root.value, 2.0 / 1f64.exp()) < 1e-11, "{root:?}");
}
