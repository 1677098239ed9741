//! A scene built in code: the TOML a scene file would hold, written by the program (here a
//! heap-profile sweep over θ values it chooses), parsed and validated by `Scene::parse`
//! exactly as `granshear scene FILE` does, computed, and its figure written as SVG and CSV.
//!
//! Any field the scene format has (see `granshear::report::scene`) can be set this way:
//! flow, layout, outputs, `[params]`, `[closure]`, `[inputs]`, `[sweep]`. A field the
//! flow does not read is refused with the line it is on.
//!
//!     cargo run --release --example scene_in_code              # into a temporary folder, removed
//!     cargo run --release --example scene_in_code -- out/dir   # into out/dir
#[path = "support/exit.rs"]
mod exit;
use granshear::report::reproduce::{write_all, FileText};
use granshear::report::scene::Scene;

fn main() -> std::process::ExitCode {
    exit::report(run)
}

fn run() -> granshear::error::Result<()> {
    // Without a folder argument the figure goes to a temporary folder that is removed at
    // the end (CI runs the example that way); give a folder to keep it.
    let kept = std::env::args().nth(1).map(std::path::PathBuf::from);
    let out = kept.clone().unwrap_or_else(|| {
        std::env::temp_dir().join(format!("granshear-scene-in-code-{}", std::process::id()))
    });
    let angles = [23.0, 25.0, 27.0, 29.0]; // inside (θmin, θmax) = (21.8°, 31.5°) at μ = 0.40
    let values = angles.map(|a| format!("{a:.1}")).join(", "); // TOML floats: 23.0, not 23
    let degrees = angles.map(|a| a.to_string()).join(", ");
    let toml = format!(
        r#"title = "Heap profiles for θ = {degrees}°, μ = 0.40"
caption = "V/V(0) and (φ − φm)/Δ against z/L(θ): in these units the profiles of all angles collapse (eq. 12). Built in code by examples/scene_in_code.rs."
flow = "heap"
layout = "profiles"
outputs = ["velocity", "compaction"]
extent = 4.0
points = 121
[params]
mu = 0.40
[sweep]
input = "theta"
values = [{values}]
"#
    );
    let scene = Scene::parse(&toml, "scene_in_code.toml")?;
    let computed = scene.compute()?;
    let files: Vec<FileText> = vec![
        (out.join("scene-in-code.svg"), computed.figure.to_svg()?),
        (out.join("scene-in-code.csv"), computed.figure.to_csv()),
    ];
    std::fs::create_dir_all(&out).map_err(|e| granshear::Error::io_write(out.display(), e))?;
    let written = write_all(&files);
    if kept.is_none() {
        let _ = std::fs::remove_dir_all(&out);
    }
    let written = written?;
    match kept {
        Some(_) => println!("{} closure evaluations; wrote {}", computed.evaluations, out.display()),
        None => println!(
            "{} closure evaluations; wrote and removed {} files (give a folder to keep them)",
            computed.evaluations,
            written.files.len()
        ),
    }
    Ok(())
}
