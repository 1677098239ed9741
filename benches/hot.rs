//! Criterion benches of the hot quantities (issue 6). Run with `cargo bench --bench hot`.
//!
//! Every group pairs a quantity with the baseline it is compared to in the same run.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use granshear::analytic::heap::Heap;
use granshear::model::PaperClosure;
use granshear::numeric::chute::ChuteSolver;
use granshear::numeric::free_surface::FreeSurface;
use granshear::numeric::gravity::GravityShear;
use granshear::Params;
use std::time::Duration;

fn heap_scalars(c: &mut Criterion) {
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let theta = 25f64.to_radians();
    let mut g = c.benchmark_group("heap");
    g.bench_function("surface_velocity/analytic", |b| {
        b.iter(|| Heap::new(&p, black_box(theta)).unwrap().surface_velocity())
    });
    g.bench_function("flux/analytic", |b| b.iter(|| Heap::new(&p, black_box(theta)).unwrap().flux()));
    g.bench_function("surface_velocity/tanh_sinh", |b| {
        b.iter(|| FreeSurface::new(&closure, black_box(theta)).unwrap().surface_velocity())
    });
    g.bench_function("flux/tanh_sinh", |b| {
        b.iter(|| FreeSurface::new(&closure, black_box(theta)).unwrap().flux())
    });
    let depth = 5.0 * Heap::new(&p, theta).unwrap().thickness();
    let depths: Vec<f64> = (0..10_000).map(|i| depth * i as f64 / 9_999.0).collect();
    g.bench_function("profile_10k", |b| {
        b.iter(|| FreeSurface::new(&closure, theta).unwrap().profile(black_box(&depths)).unwrap())
    });
    let (low, high) = (
        granshear::analytic::heap::theta_min(&p).unwrap(),
        granshear::analytic::heap::theta_max(&p).unwrap(),
    );
    let thetas: Vec<f64> = (1..=1000).map(|i| low + (high - low) * i as f64 / 1001.0).collect();
    g.bench_function("fig4_sweep_1000/angle_sweep", |b| {
        b.iter(|| granshear::analytic::heap::angle_sweep(&p, black_box(&thetas)).unwrap())
    });
    g.bench_function("fig4_sweep_1000/one_heap_per_angle", |b| {
        b.iter(|| {
            black_box(&thetas)
                .iter()
                .map(|&t| {
                    let heap = Heap::new(&p, t).unwrap();
                    (heap.thickness(), heap.flux())
                })
                .collect::<Vec<_>>()
        })
    });
    g.bench_function("plate_flux", |b| {
        b.iter(|| FreeSurface::new(&closure, theta).unwrap().plate_flux(black_box(3.0), 0.2).unwrap())
    });
    g.finish();
}

fn gravity(c: &mut Criterion) {
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let mut g = c.benchmark_group("gravity");
    g.bench_function("phi_top_localized/closed_form", |b| {
        b.iter(|| granshear::analytic::gravity::layer(&p, black_box(60.0), 0.55, 0.9).unwrap())
    });
    g.bench_function("phi_top_localized/numeric", |b| {
        b.iter(|| GravityShear::new(&closure, black_box(60.0), 0.55, 0.9).unwrap().solve().unwrap())
    });
    g.finish();
}

fn chute(c: &mut Criterion) {
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let mut g = c.benchmark_group("chute");
    g.bench_function("velocity_jump", |b| {
        b.iter(|| ChuteSolver::new(&closure, black_box(3.0)).unwrap().velocity_jump(0.55).unwrap())
    });
    g.bench_function("profile_1k", |b| {
        b.iter(|| ChuteSolver::new(&closure, black_box(3.0)).unwrap().profile(0.55, 1000).unwrap())
    });
    g.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .sample_size(20)
}

criterion_group! { name = benches; config = config(); targets = heap_scalars, gravity, chute }
criterion_main!(benches);
