//! A heap's profile — z, φ, u = φM − φ, V, τxz, τzz — as CSV, to a file or to stdout.
//!
//! The heap at θ (degrees, default 25) for the paper's closure and default parameters,
//! on 201 depths from the surface to 5 L(θ) (eq. ltetha). The profile comes from the
//! general solver in one pass (ODE for φ, cumulative quadrature for V) and
//! `Profile::to_csv` writes it with the `csv` crate, shortest round-trip digits. A file
//! is written beside its final name and renamed, so it is there whole or not at all.
//!
//!     cargo run --release --example heap_profile_csv                  # CSV on stdout
//!     cargo run --release --example heap_profile_csv -- heap.csv 27   # to heap.csv, θ = 27°
#[path = "support/exit.rs"]
mod exit;
use granshear::numeric::grid::uniform_grid;
use granshear::prelude::*;
use std::io::Write;

fn main() -> std::process::ExitCode {
    exit::report(run)
}

fn run() -> std::result::Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let theta_deg: f64 = match args.get(1) {
        Some(text) => text.parse().map_err(|e| format!("θ (degrees) `{text}`: {e}"))?,
        None => 25.0,
    };
    let heap = HeapFlow::new(&Params::default(), ClosureSpec::Paper, theta_deg.to_radians())?;
    let thickness = heap.closed().map_or(1.0, |closed| closed.thickness());
    let profile = heap.solver()?.profile(&uniform_grid(0.0, 5.0 * thickness, 201))?;
    for warning in &profile.warnings {
        eprintln!("warning: {warning}");
    }
    let text = profile.to_csv();
    match args.first() {
        Some(path) => {
            let path = std::path::Path::new(path);
            let partial = path.with_extension("csv.partial");
            std::fs::write(&partial, &text).map_err(|e| format!("{}: {e}", partial.display()))?;
            std::fs::rename(&partial, path).map_err(|e| format!("{}: {e}", path.display()))?;
            eprintln!(
                "θ = {theta_deg}°: {} rows to {} (L = {thickness:.4} D, V error ≤ {:.1e})",
                profile.z.len(),
                path.display(),
                profile.velocity_error
            );
        }
        // A closed pipe (`| head`) ends the output quietly; any other write error is one.
        None => match std::io::stdout().lock().write_all(text.as_bytes()) {
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => return Err(e.into()),
            _ => {}
        },
    }
    Ok(())
}
