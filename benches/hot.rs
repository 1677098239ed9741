//! Criterion benches of the hot quantities against the project's targets, each with a baseline
//! timed in the same run and its error against the mpmath references of `tests/data/`.
//! Writes `reports/targets.md`, which `granshear reproduce` puts into REPORT.md.
//!
//! Run with `cargo bench --bench hot` (about half a minute). With `GRANSHEAR_BENCH_QUICK=1`
//! it times only the eval path against the direct library calls (a few seconds), prints the
//! ratios, writes nothing, and exits 1 when a ratio is above its limit: CI's guard that the
//! request layer stays as fast as the engine (ratios of one run, not absolute times, which
//! swing ±30 % on a shared machine).

use criterion::black_box;
use granshear::analytic::{
    gravity,
    heap::{self, Heap},
};
use granshear::api::{PreparedEval, Settings};
use granshear::model::PaperClosure;
use granshear::numeric::flows::chute::ChuteSolver;
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::numeric::flows::gravity::GravityShear;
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

/// A call timed for the eval-path check: boxed, so that one table feeds criterion and the
/// quick check (an indirect call costs a nanosecond against the 100 ns and more timed).
type Call = Box<dyn FnMut() -> bool>;

/// The eval path (the request layer's [`PreparedEval::evaluate`], what `granshear eval`,
/// Python and the explorer run) against the library's direct call for the same value, and
/// the largest ratio allowed: a closed form may spend at most half again its own time on the
/// layer's checks (name, inputs, closure, parameters), the cheapest (L(θ)) its own time
/// again, a numeric path 15 %.
struct EvalPath {
    name: &'static str,
    limit: f64,
    eval: Call,
    direct: Call,
}

/// The five quantities of the front-door issue, both ways.
fn eval_paths() -> Vec<EvalPath> {
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let theta = 25f64.to_radians();
    let prepared = |quantity: &str, pairs: &[(&str, f64)], numeric: bool| {
        let mut settings = Settings::new();
        for (name, value) in pairs {
            settings.set(name, (*value).into()).unwrap();
        }
        if numeric {
            settings.set("method", "numeric".into()).unwrap();
        }
        PreparedEval::new(quantity, &settings).unwrap()
    };
    let eval = |request: PreparedEval| -> Call { Box::new(move || black_box(&request).evaluate().is_ok()) };
    let row = |name, limit, eval, direct| EvalPath { name, limit, eval, direct };
    vec![
        row(
            "heap-flux (closed form)",
            1.5,
            eval(prepared("heap-flux", &[("theta", 25.0)], false)),
            Box::new(move || Heap::new(&p, black_box(theta)).map(|h| h.flux()).is_ok()),
        ),
        // L(θ) costs ~50 ns, and the layer's checks a fixed ~25–30 ns beside it: a ratio of 2
        // still catches a quantity that computes more than it returns.
        row(
            "heap-thickness",
            2.0,
            eval(prepared("heap-thickness", &[("theta", 25.0)], false)),
            Box::new(move || Heap::new(&p, black_box(theta)).map(|h| h.thickness()).is_ok()),
        ),
        row(
            "gravity-phi-top (closed form)",
            1.5,
            eval(prepared("gravity-phi-top", &[("h", 60.0), ("phi0", 0.6), ("s", 0.9)], false)),
            Box::new(move || gravity::layer(&p, black_box(60.0), 0.6, 0.9).map(|l| l.phi_top.phi).is_ok()),
        ),
        row(
            "heap-flux, numeric",
            1.15,
            eval(prepared("heap-flux", &[("theta", 25.0)], true)),
            Box::new(move || FreeSurface::new(&closure, black_box(theta)).map(|f| f.flux()).is_ok()),
        ),
        row(
            "chute-velocity-jump (numeric)",
            1.15,
            eval(prepared("chute-velocity-jump", &[("p", 3.0), ("phi_w", 0.55)], false)),
            Box::new(move || {
                ChuteSolver::new(&closure, black_box(3.0)).and_then(|c| c.velocity_jump(0.55)).is_ok()
            }),
        ),
    ]
}

/// The eval-path table: each ratio beside its limit; and whether every limit is met.
fn eval_path_table(rows: &[(&str, f64, f64, f64)], how: &str) -> (String, bool) {
    let mut all_met = true;
    let mut s = format!(
        "| quantity | eval path | direct library call (same run) | ratio ({how}) | limit | met |\n|---|---|---|---|---|---|\n"
    );
    for &(name, limit, eval, direct) in rows {
        let ratio = eval / direct;
        let met = ratio <= limit;
        all_met &= met;
        let _ = writeln!(
            s,
            "| {name} | {} | {} | {ratio:.2} | ≤ {limit} | {} |",
            human(eval),
            human(direct),
            if met { "yes" } else { "**no**" }
        );
    }
    (s, all_met)
}

/// Seconds per call of `f`, timed in a batch of `n` calls.
fn batch_seconds(n: u32, f: &mut Call) -> f64 {
    let start = std::time::Instant::now();
    for _ in 0..n {
        black_box(f());
    }
    start.elapsed().as_secs_f64() / f64::from(n)
}

/// Every eval-path pair timed as 31 rounds of one batch (~5 ms) of each side in turn, so
/// that a drift of the machine's speed hits both sides of a round alike: the median of the
/// rounds' ratios, and the eval time as that ratio of the direct call's median. Criterion's
/// medians of the two sides, timed one after the other, moved a ratio by 1.5× between runs
/// here (heap-flux 1.77 in one run, 1.11 interleaved before and after it).
fn interleaved() -> Vec<(&'static str, f64, f64, f64)> {
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let mut rows = Vec::new();
    for mut pair in eval_paths() {
        let once = batch_seconds(20, &mut pair.direct).max(1e-9);
        let n = ((5e-3 / once) as u32).clamp(1, 100_000);
        let (mut ratios, mut directs) = (Vec::new(), Vec::new());
        for _ in 0..31 {
            let e = batch_seconds(n, &mut pair.eval);
            let d = batch_seconds(n, &mut pair.direct);
            ratios.push(e / d);
            directs.push(d);
        }
        let (ratio, direct) = (median(ratios), median(directs));
        rows.push((pair.name, pair.limit, ratio * direct, direct));
    }
    rows
}

/// How the eval-path table is measured, for its header.
const INTERLEAVED: &str = "median of 31 interleaved rounds";

/// The quick check CI runs: the interleaved ratios against their limits.
fn quick_check() -> bool {
    let (table, met) = eval_path_table(&interleaved(), INTERLEAVED);
    println!("{table}");
    met
}

fn main() {
    if std::env::var_os("GRANSHEAR_BENCH_QUICK").is_some() {
        if !quick_check() {
            eprintln!("the eval path is slower than its limit against the direct call (above)");
            std::process::exit(1);
        }
        return;
    }
    let eval_rows = interleaved();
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

    let commit = std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map_or_else(|| "unknown".to_string(), |s| s.trim().to_string());
    let (eval_table, _) = eval_path_table(&eval_rows, INTERLEAVED);
    let text = format!(
        "{}\nMeasured on commit {commit} (plus any uncommitted change).\n\n#### The eval path against the engine\n\n\
         What `granshear eval`, the Python package and the explorer run ([`granshear::api::PreparedEval::evaluate`]) \
         beside the library's direct call for the same value, in the same run. \
         Measured as CI measures it in its quick mode (`GRANSHEAR_BENCH_QUICK=1 cargo bench --bench hot`, which \
         fails when a ratio is above its limit): both sides in turn, round by round.\n\n{eval_table}",
        table(&targets)
    );
    std::fs::write(reports_dir().join("targets.md"), text).unwrap();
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
