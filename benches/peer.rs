//! granshear's side of the scipy peer comparison (`benches/peers/scipy_peer.py` runs this
//! bench and writes `reports/peer.md`). Writes `reports/peer-ours.json`: per scalar and
//! method, the relative error against the mpmath reference and criterion's median time.

use criterion::black_box;
use granshear::analytic::{gravity, heap::Heap};
use granshear::model::PaperClosure;
use granshear::numeric::flows::free_surface::FreeSurface;
use granshear::Params;

mod common;
use common::{criterion, heap_case, localized_case, median_seconds, reports_dir};

/// (scalar, method, our value, the mpmath reference, the timed call).
type Row<'a> = (&'static str, &'static str, f64, f64, Box<dyn Fn() -> f64 + 'a>);

fn main() {
    let mut c = criterion();
    let p = Params::default();
    let closure = PaperClosure::new(p).unwrap();
    let (theta, v0, flux) = heap_case();
    let ((h, phi0, s), phi_top) = localized_case();
    let rows: Vec<Row> = vec![
        (
            "heap V(0)",
            "closed form (series)",
            Heap::new(&p, theta).unwrap().surface_velocity(),
            v0,
            Box::new(|| Heap::new(&p, black_box(theta)).unwrap().surface_velocity()),
        ),
        (
            "heap V(0)",
            "general path, tanh-sinh",
            FreeSurface::new(&closure, theta).unwrap().surface_velocity().value,
            v0,
            Box::new(|| FreeSurface::new(&closure, black_box(theta)).unwrap().surface_velocity().value),
        ),
        (
            "heap Q",
            "closed form (series)",
            Heap::new(&p, theta).unwrap().flux(),
            flux,
            Box::new(|| Heap::new(&p, black_box(theta)).unwrap().flux()),
        ),
        (
            "heap Q",
            "general path, tanh-sinh",
            FreeSurface::new(&closure, theta).unwrap().flux().value,
            flux,
            Box::new(|| FreeSurface::new(&closure, black_box(theta)).unwrap().flux().value),
        ),
        (
            "gravity phi(0), localized",
            "closed-form masses, Brent",
            gravity::layer(&p, h, phi0, s).unwrap().phi_top.phi,
            phi_top,
            Box::new(|| gravity::layer(&p, black_box(h), phi0, s).unwrap().phi_top.phi),
        ),
    ];
    let mut group = c.benchmark_group("peer");
    for (i, (scalar, method, _, _, f)) in rows.iter().enumerate() {
        group.bench_function(format!("{i}"), |b| b.iter(f));
        let _ = (scalar, method);
    }
    group.finish();
    c.final_summary();
    let out: Vec<serde_json::Value> = rows
        .iter()
        .enumerate()
        .map(|(i, (scalar, method, got, want, _))| {
            let seconds = median_seconds(&format!("peer/{i}"));
            serde_json::json!({"scalar": scalar, "method": method,
                "error": ((got - want) / want).abs(), "seconds": seconds})
        })
        .collect();
    let reports = reports_dir();
    std::fs::write(reports.join("peer-ours.json"), serde_json::to_string_pretty(&out).unwrap()).unwrap();
}
