//! Rough per-call time of the tanh-sinh rule on the heap integrand
//! int_0^1 sqrt(-ln t)/(0.65 - 0.15 t) dt, at rel_tol 1e-15 and 1e-12.
//!
//! `cargo run --release --example heap_timing`

#[path = "../tests/common/quadrature_crate.rs"]
mod quadrature_crate;
use granshear::numeric::quad::TanhSinh;
use std::hint::black_box;
use std::time::Instant;

fn heap(t: f64, ta: f64, tb: f64) -> f64 {
    // -ln t from whichever distance is accurate: t itself near 0, 1 - t near 1.
    let minus_ln = if ta <= 0.5 { -ta.ln() } else { -(-tb).ln_1p() };
    minus_ln.sqrt() / (0.65 - 0.15 * t)
}

/// Minimum over 7 repetitions of the mean time per call: the machine is shared, and
/// the minimum is the least disturbed estimate.
fn time<R>(label: &str, calls: u32, mut run: impl FnMut() -> R) {
    for _ in 0..calls / 10 {
        black_box(run());
    }
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let start = Instant::now();
        for _ in 0..calls {
            black_box(run());
        }
        best = best.min(start.elapsed().as_secs_f64() / f64::from(calls));
    }
    println!("{label}: {:.0} ns per call", best * 1e9);
}

fn main() {
    let calls = 20_000;
    for rel_tol in [1e-15, 1e-12] {
        let q = TanhSinh { rel_tol, ..TanhSinh::default() };
        let r = q.integrate(heap, 0.0, 1.0);
        time(&format!("tanh-sinh rel_tol {rel_tol:.0e} ({} evaluations)", r.evaluations), calls, || {
            q.integrate(heap, black_box(0.0), black_box(1.0))
        });
    }
    let plain = |t: f64| (-t.ln()).sqrt() / (0.65 - 0.15 * t);
    // The same rule on the plain integrand (ln only, no ln_1p): the rule's own overhead.
    let q = TanhSinh { rel_tol: 1e-12, ..TanhSinh::default() };
    let r = q.integrate_fn(plain, 0.0, 1.0);
    time(&format!("tanh-sinh rel_tol 1e-12, plain f(x) ({} evaluations)", r.evaluations), calls, || {
        q.integrate_fn(plain, black_box(0.0), black_box(1.0))
    });
    for tol in [1e-10, 1e-15] {
        let r = quadrature_crate::double_exponential(plain, 0.0, 1.0, tol);
        time(&format!("quadrature crate tol {tol:.0e} ({} evaluations)", r.evaluations), calls, || {
            quadrature_crate::double_exponential(plain, black_box(0.0), black_box(1.0), tol)
        });
    }
    let evaluations = 1_000_000;
    time("one heap integrand evaluation (ln branch)", evaluations, || {
        heap(black_box(0.3), black_box(0.3), black_box(0.7))
    });
    time("one heap integrand evaluation (ln_1p branch)", evaluations, || {
        heap(black_box(0.7), black_box(0.7), black_box(0.3))
    });
}
