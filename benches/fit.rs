//! Criterion benches of `granshear fit` against the project's targets: a 3-parameter fit to
//! 200 points of a closed-form quantity (≤ 50 ms) and of a profile solved by the general
//! path (≤ 1 s). Each group also times one residual evaluation, the same-run baseline that
//! says how many model evaluations a fit costs.
//!
//! Run with `cargo bench --bench fit -- --warm-up-time 1 --measurement-time 3`.

use criterion::{black_box, Criterion};
use granshear::eval::Inputs;
use granshear::fit::data::Dataset;
use granshear::fit::problem::FitProblem;
use granshear::fit::quantity::{ModelChoice, ProfileColumn, ProfileFit, QuantityFit};
use granshear::fit::solver::fit;
use granshear::Params;
use std::time::Duration;

/// Deterministic noise: splitmix64 mapped to (−1, 1) (uniform; the timing does not care).
fn noise(n: usize, seed: u64) -> Vec<f64> {
    let mut state = seed;
    (0..n)
        .map(|_| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            2.0 * ((z >> 11) as f64 / (1u64 << 53) as f64) - 1.0
        })
        .collect()
}

fn depths(n: usize, end: f64) -> Vec<Vec<f64>> {
    (0..n).map(|i| vec![end * i as f64 / (n - 1) as f64]).collect()
}

/// chute-phi(z) at P = 3, 200 points, free F0, μ, μN/μT (closed form, eq. eq:phic).
fn chute_problem() -> QuantityFit {
    let free = ["f0", "mu", "dilatancy"];
    let inputs = Inputs { p: Some(3.0), ..Inputs::default() };
    let rows = depths(200, 2.0);
    let shape = Dataset::new(vec!["z".into()], rows.clone(), vec![0.0; 200], None, "bench").unwrap();
    let truth =
        QuantityFit::new("chute-phi", shape, &free, Params::default(), inputs, ModelChoice::default())
            .unwrap()
            .model_values(&[1.2, 0.4, 5.0])
            .unwrap();
    let values = truth.iter().zip(noise(200, 1)).map(|(v, e)| v + 1e-3 * e).collect();
    let data = Dataset::new(vec!["z".into()], rows, values, None, "bench").unwrap();
    QuantityFit::new("chute-phi", data, &free, Params::default(), inputs, ModelChoice::default()).unwrap()
}

/// The heap's V(z) at θ = 25°, 200 points down to z = 8, free μ, μT0, φm (DOP853 on
/// eq. dens and the running velocity integral: the general path).
fn heap_profile_problem() -> ProfileFit {
    let free = ["mu", "mu_t0", "phi_m"];
    let inputs = Inputs { theta: Some(25f64.to_radians()), ..Inputs::default() };
    let rows = depths(200, 8.0);
    let new = |values: Vec<f64>| {
        let data = Dataset::new(vec!["z".into()], rows.clone(), values, None, "bench").unwrap();
        ProfileFit::new(
            "heap",
            ProfileColumn::Velocity,
            data,
            &free,
            Params::default(),
            inputs,
            ModelChoice::default(),
        )
        .unwrap()
    };
    let truth = new(vec![0.0; 200]).model_values(&[0.37, 1.3, 0.52]).unwrap();
    let scale = truth[0];
    new(truth.iter().zip(noise(200, 2)).map(|(v, e)| v + 1e-3 * scale * e).collect())
}

fn main() {
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(10)
        .configure_from_args();
    let chute = chute_problem();
    let start = chute.start(&[]).unwrap();
    let result = fit(&chute, &start).unwrap();
    eprintln!("chute-phi fit: {} iterations, {} evaluations", result.iterations, result.evaluations);
    let mut group = c.benchmark_group("fit closed form (chute-phi, 3 free, 200 points)");
    group.bench_function("fit", |b| b.iter(|| fit(black_box(&chute), black_box(&start)).unwrap()));
    group.bench_function("one residual evaluation", |b| {
        b.iter(|| chute.residuals(black_box(&start)).unwrap())
    });
    group.finish();

    let heap = heap_profile_problem();
    let start = heap.start(&[]).unwrap();
    let result = fit(&heap, &start).unwrap();
    eprintln!("heap profile fit: {} iterations, {} evaluations", result.iterations, result.evaluations);
    let mut group = c.benchmark_group("fit profile (heap velocity, 3 free, 200 points)");
    group.bench_function("fit", |b| b.iter(|| fit(black_box(&heap), black_box(&start)).unwrap()));
    group
        .bench_function("one residual evaluation", |b| b.iter(|| heap.residuals(black_box(&start)).unwrap()));
    group.finish();
    c.final_summary();
}
