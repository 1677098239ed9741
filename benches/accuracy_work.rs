//! Run time against error: every integrator and tolerance on the same scalars,
//! timed by criterion, its error measured against the mpmath references of `tests/data/`.
//! Writes `reports/accuracy-work.md` (the table) and two figures of error against time per
//! call (log–log, one marked curve per method), each with its CSV and JSON sidecar:
//! `reports/accuracy-work.{svg,csv,json}` for the c_Q integrators and
//! `reports/accuracy-work-profiles.{svg,csv,json}` for the flux and the profiles (two
//! figures, so that each has few enough series for colours a colour-blind reader tells
//! apart).
//!
//! Run with `cargo bench --bench accuracy_work` (about one minute). With `-- --replot` it
//! times nothing: it recomputes the errors (deterministic) and takes each time per call
//! from the committed `reports/accuracy-work.md`, to redraw the figure without re-timing.

#[path = "../tests/common/quadrature_crate.rs"]
mod quadrature_crate;
use criterion::{black_box, BenchmarkId, Criterion};
use granshear::model::PaperClosure;
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::numeric::flows::gravity::GravityShear;
use granshear::numeric::ode::Dop853;
use granshear::numeric::quad::TanhSinh;
use granshear::report::figure::{Figure, Panel, Role, Series};
use granshear::special::polylog::log_power_integral;
use granshear::Params;
use std::fmt::Write as _;
use std::time::Duration;

mod common;
use common::{heap_case, human, localized_case, median_seconds, reference, reports_dir, ProfileReference};

/// One point of the plot: a method at one setting.
struct Point {
    method: &'static str,
    setting: String,
    error: f64,
    seconds: f64,
}

fn rel(got: f64, want: f64) -> f64 {
    // An exact result stays 0: the figure marks it at the axis floor.
    ((got - want) / want).abs()
}

fn main() {
    let replot = std::env::args().any(|a| a == "--replot");
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_millis(600))
        .sample_size(10);
    if !replot {
        c = c.configure_from_args();
    }
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let x = p.delta() / p.phi_max;
    let c_q = reference("heap-flux-coefficient", |c| c["set"] == "3d")["value"].as_f64().unwrap();
    let (theta, _, flux) = heap_case();
    let phi_case = reference("heap-phi", |c| {
        c["set"] == "3d" && c["inputs"]["theta"].as_f64() == Some(theta) && c["inputs"]["z"] == 2.0
    });
    let phi_z2 = phi_case["value"].as_f64().unwrap();
    let ((h, phi0, s), phi_top) = localized_case();

    // The flux coefficient c_Q = ∫₀¹ (−ln t)^{3/2}/(φM − Δt) dt (eq. qheap), every rule on it.
    let (phi_max, delta) = (p.phi_max, p.delta());
    let integrand = move |t: f64, ta: f64, tb: f64| {
        let minus_ln = if ta <= 0.5 { -ta.ln() } else { -(-tb).ln_1p() };
        minus_ln * minus_ln.sqrt() / (phi_max - delta * t)
    };
    let plain = move |t: f64| integrand(t, t, 1.0 - t);
    let mut points = Vec::new();
    let mut group = c.benchmark_group("accuracy_work");
    let mut record = |group: &mut criterion::BenchmarkGroup<_>,
                      method: &'static str,
                      setting: String,
                      error: f64,
                      f: &mut dyn FnMut() -> f64| {
        if !replot {
            group.bench_with_input(BenchmarkId::new(method, &setting), &(), |b, _| b.iter(&mut *f));
        }
        points.push(Point { method, setting, error, seconds: 0.0 });
    };
    for tol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14, 1e-15] {
        let rule = TanhSinh { rel_tol: tol, ..TanhSinh::default() };
        let e = rel(rule.integrate(integrand, 0.0, 1.0).value, c_q);
        record(&mut group, "c_Q tanh-sinh", format!("{tol:e}"), e, &mut || {
            rule.integrate(integrand, black_box(0.0), 1.0).value
        });
    }
    for tol in [1e-6, 1e-8, 1e-10, 1e-12, 1e-14] {
        let e = rel(quadrature_crate::double_exponential(plain, 0.0, 1.0, tol).value, c_q);
        record(&mut group, "c_Q quadrature-crate DE", format!("{tol:e}"), e, &mut || {
            quadrature_crate::double_exponential(plain, black_box(0.0), 1.0, tol).value
        });
        let e = rel(quadrature_crate::clenshaw_curtis(plain, 0.0, 1.0, tol).value, c_q);
        record(&mut group, "c_Q quadrature-crate CC", format!("{tol:e}"), e, &mut || {
            quadrature_crate::clenshaw_curtis(plain, black_box(0.0), 1.0, tol).value
        });
    }
    // The exact series Γ(5/2) Σ xⁿ/(n+1)^{5/2} / φM truncated after N terms, and the
    // library's (accelerated) evaluation of the same series.
    let gamma = log_power_integral(1.5, 0.0);
    for terms in [5usize, 10, 20, 40, 80, 160] {
        let series = move |x: f64| {
            let (mut sum, mut power) = (0.0, 1.0);
            for n in 0..terms {
                sum += power / ((n + 1) as f64).powf(2.5);
                power *= x;
            }
            gamma * sum / phi_max
        };
        let e = rel(series(x), c_q);
        record(&mut group, "c_Q series, N terms", terms.to_string(), e, &mut || series(black_box(x)));
    }
    let e = rel(log_power_integral(1.5, x) / phi_max, c_q);
    record(&mut group, "c_Q library series", "default".to_string(), e, &mut || {
        log_power_integral(1.5, black_box(x)) / phi_max
    });
    // The general free-surface flux Q (eq. qheap) by tanh-sinh at each tolerance.
    for tol in [1e-6, 1e-8, 1e-10, 1e-12, 1e-14] {
        let mut flow = FreeSurface::new(&closure, theta).unwrap();
        flow.quadrature.rel_tol = tol;
        let e = rel(flow.flux().value, flux);
        record(&mut group, "Q general path, tanh-sinh", format!("{tol:e}"), e, &mut || {
            let mut fresh = FreeSurface::new(&closure, black_box(theta)).unwrap();
            fresh.quadrature = flow.quadrature;
            fresh.flux().value
        });
    }
    // The heap compaction φ(z = 2) by DOP853 on eq. (dens) at each tolerance.
    for rtol in [1e-6, 1e-8, 1e-10, 1e-12, 1e-13, 3e-14] {
        let mut flow = FreeSurface::new(&closure, theta).unwrap();
        flow.ode = Dop853 { rtol, atol: rtol * 1e-2, ..Dop853::default() };
        let e = rel(flow.compactions(&[2.0]).unwrap().points[0].phi, phi_z2);
        record(&mut group, "heap phi(z) DOP853", format!("{rtol:e}"), e, &mut || {
            flow.compactions(black_box(&[2.0])).unwrap().points[0].phi
        });
    }
    // A V(z) profile at 10⁴ depths (3D set, f = 0.7, its seven mpmath depths merged into
    // an even grid) by the running Chebyshev integral at each panel tolerance; the error is
    // the largest over the seven depths, the time that of the whole profile.
    let reference_profile = ProfileReference::load();
    let (profile_theta, depths) = (reference_profile.theta, &reference_profile.depths);
    for tol in [1e-6, 1e-8, 1e-10, 1e-12, 1e-14] {
        let mut flow = FreeSurface::new(&closure, profile_theta).unwrap();
        flow.cumulative.rel_tol = tol;
        let e = reference_profile.worst_error(&flow.profile(depths).unwrap().velocity);
        record(&mut group, "V(z), 1e4 depths, cumulative Chebyshev", format!("{tol:e}"), e, &mut || {
            flow.profile(black_box(depths)).unwrap().velocity[0]
        });
    }
    // The localized gravity φ(0): numeric path at each ODE tolerance, and the closed form.
    for rtol in [1e-8, 1e-10, 1e-12, 1e-13] {
        let mut solver = GravityShear::new(&closure, h, phi0, s).unwrap();
        solver.ode = Dop853 { rtol, atol: rtol * 1e-2, ..Dop853::default() };
        let e = rel(solver.solve().unwrap().phi_top.phi, phi_top);
        record(&mut group, "gravity phi(0) DOP853+Brent", format!("{rtol:e}"), e, &mut || {
            solver.solve().unwrap().phi_top.phi
        });
    }
    let e = rel(granshear::analytic::gravity::layer(&p, h, phi0, s).unwrap().phi_top.phi, phi_top);
    record(&mut group, "gravity phi(0) closed form", "default".to_string(), e, &mut || {
        granshear::analytic::gravity::layer(&p, black_box(h), phi0, s).unwrap().phi_top.phi
    });
    group.finish();
    c.final_summary();

    let reports = reports_dir();
    let committed = if replot {
        std::fs::read_to_string(reports.join("accuracy-work.md")).unwrap()
    } else {
        String::new()
    };
    for point in &mut points {
        point.seconds = if replot {
            committed_seconds(&committed, point.method, &point.setting)
        } else {
            median_seconds(&format!("accuracy_work/{}/{}", point.method, point.setting))
        };
    }
    std::fs::write(reports.join("accuracy-work.md"), table(&points)).unwrap();
    let (integrators, profiles): (Vec<&Point>, Vec<&Point>) =
        points.iter().partition(|p| p.method.starts_with("c_Q"));
    for (stem, title, points) in [
        (
            "accuracy-work",
            "Run time against error: the integrators of c_Q on the mpmath references",
            integrators,
        ),
        (
            "accuracy-work-profiles",
            "Run time against error: flux and profiles on the mpmath references",
            profiles,
        ),
    ] {
        let figure = figure(title, &points);
        for (ext, text) in
            [("svg", figure.to_svg().unwrap()), ("csv", figure.to_csv()), ("json", figure.to_json())]
        {
            std::fs::write(reports.join(format!("{stem}.{ext}")), text).unwrap();
        }
        println!("wrote reports/{stem}.svg, .csv and .json");
    }
    println!("wrote reports/accuracy-work.md");
}

/// The time per call of `method` at `setting` in a table written by [`table`].
fn committed_seconds(table: &str, method: &str, setting: &str) -> f64 {
    let row = table
        .lines()
        .map(|l| l.split('|').map(str::trim).collect::<Vec<_>>())
        .find(|cells| cells.len() > 4 && cells[1] == method && cells[2] == setting)
        .unwrap_or_else(|| panic!("accuracy-work.md has no row for {method} at {setting}"));
    let (value, unit) = row[4].split_once(' ').unwrap();
    let scale = match unit {
        "ns" => 1e-9,
        "µs" => 1e-6,
        "ms" => 1e-3,
        _ => 1.0,
    };
    value.parse::<f64>().unwrap() * scale
}

fn table(points: &[Point]) -> String {
    let mut s = String::from(
        "# Run time against error\n\nWritten by `cargo bench --bench accuracy_work`: criterion median time per \
         call (release build, this machine, one run) and relative error against the mpmath references of \
         `tests/data/` (c_Q: heap-flux-coefficient; Q: heap-flux at f = 0.5, 3D set; φ(z = 2): heap-phi; \
         gravity φ(0): gravity-layer-localized, h = 60; V(z): numeric-heap-velocity, 3D set, f = 0.7, the \
         largest error over its seven depths inside a 10⁴-depth profile, timed per profile). An exact result (error 0) is drawn at the figure's axis floor as an open triangle.\n\n\
         | method | setting | relative error | time per call |\n|---|---|---|---|\n",
    );
    for m in methods_in_order_of(&points.iter().collect::<Vec<_>>()) {
        for p in points.iter().filter(|p| p.method == m) {
            let error = if p.error == 0.0 { "0 (exact)".to_string() } else { format!("{:.1e}", p.error) };
            let _ = writeln!(s, "| {} | {} | {error} | {} |", p.method, p.setting, human(p.seconds));
        }
    }
    s
}

/// Error against time per call on log–log axes, one marked curve per method, drawn by the
/// library's figure writer; an exact result (error 0) sits at the axis floor as an open
/// triangle with a legend note. The points are measurements: data, drawn as markers only.
fn figure(title: &str, points: &[&Point]) -> Figure {
    let owned: Vec<&Point> = points.to_vec();
    let series = methods_in_order_of(&owned)
        .into_iter()
        .map(|m| {
            let curve = owned.iter().filter(|p| p.method == m).map(|p| (p.seconds, p.error)).collect();
            Series::new(m.replace("c_Q", "c_{Q}").replace("1e4", "10^{4}").replace("phi", "φ"), curve)
                .marked()
                .with_role(Role::Data)
        })
        .collect();
    let panel = Panel::new("time per call, t/s", "relative error against mpmath", series).log_x().log_y();
    Figure::new(title, vec![panel])
}

/// Each method once, in order of first appearance (the crate's two rules alternate).
fn methods_in_order_of(points: &[&Point]) -> Vec<&'static str> {
    let mut methods = Vec::new();
    for p in points {
        if !methods.contains(&p.method) {
            methods.push(p.method);
        }
    }
    methods
}
