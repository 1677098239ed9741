//! Criterion benches of the hot quantities against the project's targets, each with a baseline
//! timed in the same run and its error against the mpmath references of `tests/data/`.
//! Writes `reports/targets.md`, which `granshear reproduce` puts into REPORT.md.
//!
//! Run with `cargo bench --bench hot` (about half a minute).

use criterion::black_box;
use granshear::analytic::{
    gravity,
    heap::{self, Heap},
};
use granshear::model::PaperClosure;
use granshear::numeric::chute::ChuteSolver;
use granshear::numeric::free_surface::FreeSurface;
use granshear::numeric::gravity::GravityShear;
use granshear::Params;
use std::fmt::Write as _;
use std::path::Path;

mod common;
use common::{
    cases, criterion, heap_case, human, localized_case, median_seconds, reports_dir, ProfileReference,
};

/// One line of the targets table.
struct Target {
    name: &'static str,
    goal: &'static str,
    /// The limit in seconds (None: timed for the record, no target).
    limit: Option<f64>,
    /// Criterion id (`group/function`, a '/' inside the function written '_' as criterion
    /// stores it) of the timed method and, if any, of its baseline with its name.
    id: &'static str,
    baseline: Option<(&'static str, &'static str)>,
    /// Largest relative error against mpmath, with what it was measured on.
    error: Option<(f64, String)>,
}

fn rel(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

fn main() {
    let mut c = criterion();
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let mut targets = Vec::new();

    // Heap V(0) and Q at f = 0.5 of (θmin, θmax), 3D set.
    let (theta, v0, flux) = heap_case();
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
    let heap_at = Heap::new(&p, theta).unwrap();
    let flow = FreeSurface::new(&closure, theta).unwrap();
    let at = "3D set, θ at f = 0.5".to_string();
    targets.extend([
        Target {
            name: "heap V(0), closed form",
            goal: "≤ 1 µs at ≤ 1e-14",
            limit: Some(1e-6),
            id: "heap/surface_velocity_analytic",
            baseline: Some(("general path, tanh-sinh", "heap/surface_velocity_tanh_sinh")),
            error: Some((rel(heap_at.surface_velocity(), v0), at.clone())),
        },
        Target {
            name: "heap Q, closed form",
            goal: "≤ 1 µs at ≤ 1e-14",
            limit: Some(1e-6),
            id: "heap/flux_analytic",
            baseline: Some(("general path, tanh-sinh", "heap/flux_tanh_sinh")),
            error: Some((rel(heap_at.flux(), flux), at.clone())),
        },
        Target {
            name: "heap V(0), general path (tanh-sinh)",
            goal: "≤ 5 µs at ≤ 1e-14",
            limit: Some(5e-6),
            id: "heap/surface_velocity_tanh_sinh",
            baseline: None,
            error: Some((rel(flow.surface_velocity().value, v0), at.clone())),
        },
        Target {
            name: "heap Q, general path (tanh-sinh)",
            goal: "≤ 5 µs at ≤ 1e-14",
            limit: Some(5e-6),
            id: "heap/flux_tanh_sinh",
            baseline: None,
            error: Some((rel(flow.flux().value, flux), at)),
        },
    ]);

    // A 10⁴-point V(z) profile over the depths of one mpmath profile.
    let reference_profile = ProfileReference::load();
    let (profile_theta, depths) = (reference_profile.theta, &reference_profile.depths);
    let profile = FreeSurface::new(&closure, profile_theta).unwrap().profile(depths).unwrap();
    let profile_error = reference_profile.worst_error(&profile.velocity);
    g.bench_function("profile_10k/cumulative", |b| {
        b.iter(|| FreeSurface::new(&closure, profile_theta).unwrap().profile(black_box(depths)).unwrap())
    });
    g.bench_function("profile_10k/pointwise_tanh_sinh", |b| {
        b.iter(|| {
            let flow = FreeSurface::new(&closure, profile_theta).unwrap();
            let found = flow.compactions(black_box(depths)).unwrap();
            found.points.iter().map(|c| flow.velocity_at_gap(c.gap).value).collect::<Vec<_>>()
        })
    });
    targets.push(Target {
        name: "heap V(z) profile, 10⁴ depths",
        goal: "≤ 2 ms at ≤ 1e-12 everywhere",
        limit: Some(2e-3),
        id: "heap/profile_10k_cumulative",
        baseline: Some(("ODE + one tanh-sinh per depth", "heap/profile_10k_pointwise_tanh_sinh")),
        error: Some((
            profile_error,
            format!(
                "the {} mpmath depths in the grid, 0 to {:.1}",
                reference_profile.cases.len(),
                reference_profile.deepest()
            ),
        )),
    });

    // Fig. 4: 1000 angles across (θmin, θmax).
    let (low, high) = (heap::theta_min(&p).unwrap(), heap::theta_max(&p).unwrap());
    let thetas: Vec<f64> = (1..=1000).map(|i| low + (high - low) * i as f64 / 1001.0).collect();
    g.bench_function("fig4_sweep_1000/angle_sweep", |b| {
        b.iter(|| heap::angle_sweep(&p, black_box(&thetas)).unwrap())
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
    let sweep_refs: Vec<serde_json::Value> =
        cases("heap-flux").into_iter().filter(|c| c["set"] == "3d").collect();
    let sweep_thetas: Vec<f64> = sweep_refs.iter().map(|c| c["inputs"]["theta"].as_f64().unwrap()).collect();
    let sweep = heap::angle_sweep(&p, &sweep_thetas).unwrap();
    let sweep_error = sweep
        .iter()
        .zip(&sweep_refs)
        .map(|(s, c)| rel(s.flux, c["value"].as_f64().unwrap()))
        .fold(0.0, f64::max);
    targets.push(Target {
        name: "Fig. 4 sweep, 1000 angles (L and Q)",
        goal: "≤ 1 ms",
        limit: Some(1e-3),
        id: "heap/fig4_sweep_1000_angle_sweep",
        baseline: Some(("one `Heap` per angle", "heap/fig4_sweep_1000_one_heap_per_angle")),
        error: Some((sweep_error, format!("Q at the {} 3D angles, edges to 1e-9", sweep_refs.len()))),
    });
    g.bench_function("plate_flux", |b| {
        b.iter(|| FreeSurface::new(&closure, theta).unwrap().plate_flux(black_box(3.0), 0.2).unwrap())
    });
    targets.push(Target {
        name: "Q_plate (h = 3, Vs = 0.2), general path",
        goal: "—",
        limit: None,
        id: "heap/plate_flux",
        baseline: None,
        error: None,
    });
    g.finish();

    // The localized gravity φ(0), h = 60.
    let ((h, phi0, s), phi_top) = localized_case();
    let mut g = c.benchmark_group("gravity");
    g.bench_function("phi_top_localized/closed_form", |b| {
        b.iter(|| gravity::layer(&p, black_box(h), phi0, s).unwrap())
    });
    g.bench_function("phi_top_localized/numeric", |b| {
        b.iter(|| GravityShear::new(&closure, black_box(h), phi0, s).unwrap().solve().unwrap())
    });
    g.finish();
    targets.push(Target {
        name: "localized gravity φ(0)",
        goal: "≤ 20 µs at ≤ 1e-12",
        limit: Some(20e-6),
        id: "gravity/phi_top_localized_closed_form",
        baseline: Some(("general path (DOP853 + Brent)", "gravity/phi_top_localized_numeric")),
        error: Some((
            rel(gravity::layer(&p, h, phi0, s).unwrap().phi_top.phi, phi_top),
            "h = 60, 3D set".to_string(),
        )),
    });

    let mut g = c.benchmark_group("chute");
    g.bench_function("velocity_jump", |b| {
        b.iter(|| ChuteSolver::new(&closure, black_box(3.0)).unwrap().velocity_jump(0.55).unwrap())
    });
    g.bench_function("profile_1k", |b| {
        b.iter(|| ChuteSolver::new(&closure, black_box(3.0)).unwrap().profile(0.55, 1000).unwrap())
    });
    g.finish();
    for (name, id) in [
        ("chute velocity jump (P = 3, φw = 0.55)", "chute/velocity_jump"),
        ("chute profile, 1000 points", "chute/profile_1k"),
    ] {
        targets.push(Target { name, goal: "—", limit: None, id, baseline: None, error: None });
    }

    // `granshear reproduce` as a whole, in process, into a scratch directory.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scratch = std::env::temp_dir().join(format!("granshear-bench-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let mut g = c.benchmark_group("reproduce");
    g.sample_size(10);
    g.bench_function("all", |b| {
        b.iter(|| granshear::report::reproduce::reproduce(&root.join("reports/scenes"), &scratch).unwrap())
    });
    g.finish();
    std::fs::remove_dir_all(&scratch).unwrap();
    targets.push(Target {
        name: "`granshear reproduce` (all figures, REPORT.md)",
        goal: "≤ 2 s",
        limit: Some(2.0),
        id: "reproduce/all",
        baseline: None,
        error: None,
    });
    c.final_summary();

    std::fs::write(reports_dir().join("targets.md"), table(&targets)).unwrap();
    println!("wrote reports/targets.md");
}

fn table(targets: &[Target]) -> String {
    let load = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|l| l.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "unknown".to_string());
    let mut s = format!(
        "Written by `cargo bench --bench hot`: criterion medians, release build, this machine \
         ({} cores, 1-minute load average {load} when the run ended); each baseline was timed in the \
         same run. Errors are relative, against the mpmath references of `tests/data/`.\n\n\
         | target | goal | measured | met | baseline (same run) | speed-up | error vs mpmath |\n\
         |---|---|---|---|---|---|---|\n",
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
    for t in targets {
        let seconds = median_seconds(t.id);
        let met = t.limit.map_or("—", |l| if seconds <= l { "yes" } else { "**no**" });
        let (baseline, ratio) = match t.baseline {
            Some((name, id)) => {
                let b = median_seconds(id);
                let r = b / seconds;
                (
                    format!("{name}: {}", human(b)),
                    if r < 10.0 { format!("{r:.1}×") } else { format!("{r:.0}×") },
                )
            }
            None => ("—".to_string(), "—".to_string()),
        };
        let error = t.error.as_ref().map_or("—".to_string(), |(e, on)| format!("{e:.1e} ({on})"));
        let _ = writeln!(
            s,
            "| {} | {} | {} | {met} | {baseline} | {ratio} | {error} |",
            t.name,
            t.goal,
            human(seconds)
        );
    }
    s
}
