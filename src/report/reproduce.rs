//! `granshear reproduce`: every scene of `reports/scenes/` to its figure (SVG, and PDF or
//! PNG when asked, [`reproduce_as`]), CSV and JSON sidecar ([`figure_files`]), and
//! `reports/REPORT.md` with each figure, its caption, the parameters and what departs from
//! the paper. Everything is computed before anything is written, and the output is
//! deterministic, so CI can regenerate it and compare with the committed copy (SVG, CSV
//! and JSON; PDF and PNG are checked for validity by `tests/export.rs`, not committed).

use super::figure::{Figure, Format};
use super::scene::{Computed, Scene, Section};
use crate::error::{Error, Result};
use crate::model::mu_i::MuIParams;
use crate::model::Params;

/// The opening of the "Beyond the paper" section, before the computed parameter mapping.
const BEYOND_PREAMBLE: &str = "The paper's model beside Jop, Forterre & Pouliquen's μ(I) \
rheology (Nature 441, 727 (2006); glass beads: μs = tan 20.9°, μ2 = tan 32.76°, I0 = 0.279, \
φ = 0.6) and the glass-bead laws of Pouliquen (1999) and Forterre & Pouliquen (J. Fluid Mech. \
486, 21 (2003)): h_stop(θ) with A = 1.65 and the flow rule Fr = β h/h_stop, β = 0.136. Read in \
plane shear at pressure P, the model is a friction law: μN(φ) I² = 1 − F(φ)/P fixes φ and \
μ_eff = S/P = μ + μT(φ) I². It runs from μ at I = 0 to μ + μT/μN as φ → φm, so μ plays μs \
and μ + μT/μN plays μ2; the scenes below calibrate μ and μN/μT that way (the other \
parameters the paper's) and say so. Every number in the lists under the figures is computed \
from the curves drawn.";
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A parsed scene and the file stem its outputs are named after.
#[derive(Debug, Clone)]
pub struct SceneFile {
    /// The file name without `.toml`.
    pub stem: String,
    /// The scene.
    pub scene: Scene,
}

/// What one run wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct Written {
    /// The files written, in order.
    pub files: Vec<PathBuf>,
}

fn io_error(path: &Path, e: std::io::Error) -> Error {
    Error::io(path.display(), e)
}

fn write_error(path: &Path, e: std::io::Error) -> Error {
    Error::io_write(path.display(), e)
}

/// Reads and validates one scene file.
pub fn load_scene(path: &Path) -> Result<SceneFile> {
    let text = std::fs::read_to_string(path).map_err(|e| io_error(path, e))?;
    let scene = Scene::parse(&text, &path.display().to_string())?;
    let stem = path.file_stem().map_or_else(|| "scene".to_string(), |s| s.to_string_lossy().to_string());
    Ok(SceneFile { stem, scene })
}

/// Every `*.toml` of a folder, sorted by name, all validated before any is computed.
pub fn load_scenes(dir: &Path) -> Result<Vec<SceneFile>> {
    let entries = std::fs::read_dir(dir).map_err(|e| io_error(dir, e))?;
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    paths.iter().map(|p| load_scene(p)).collect()
}

/// A file to write: its path and its whole text.
pub type FileText = (PathBuf, String);

/// Writes every `(path, text)` or none: each to a temporary name beside its target; then
/// the files already there are moved aside and the new ones renamed into place. On any
/// error the new files and temporaries are removed and the old files put back, so the
/// folder is as it was. (A rename is atomic within one folder: a reader sees each file
/// whole.)
pub fn write_all<T: AsRef<[u8]>>(files: &[(PathBuf, T)]) -> Result<Written> {
    let beside = |path: &Path, suffix: &str| {
        let name = path.file_name().map_or_else(|| "out".into(), |n| n.to_string_lossy().to_string());
        path.with_file_name(format!(".{name}.{}.{suffix}", std::process::id()))
    };
    let remove = |paths: &[PathBuf]| {
        for p in paths {
            let _ = std::fs::remove_file(p);
        }
    };
    let mut staged: Vec<PathBuf> = Vec::new();
    for (path, text) in files {
        let t = beside(path, "tmp");
        staged.push(t.clone());
        if let Err(e) = std::fs::write(&t, text.as_ref()) {
            remove(&staged);
            return Err(write_error(path, e));
        }
    }
    // (target, its old file moved aside, if any), for the files renamed so far.
    let mut placed: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
    let undo = |placed: &[(PathBuf, Option<PathBuf>)]| {
        for (target, old) in placed.iter().rev() {
            let _ = std::fs::remove_file(target);
            if let Some(old) = old {
                let _ = std::fs::rename(old, target);
            }
        }
    };
    for ((path, _), t) in files.iter().zip(&staged) {
        let old = if path.is_file() {
            let aside = beside(path, "old");
            if let Err(e) = std::fs::rename(path, &aside) {
                undo(&placed);
                remove(&staged);
                return Err(write_error(path, e));
            }
            Some(aside)
        } else {
            None
        };
        if let Err(e) = std::fs::rename(t, path) {
            if let Some(old) = &old {
                let _ = std::fs::rename(old, path);
            }
            undo(&placed);
            remove(&staged);
            return Err(write_error(path, e));
        }
        placed.push((path.clone(), old));
    }
    for (_, old) in &placed {
        if let Some(old) = old {
            let _ = std::fs::remove_file(old);
        }
    }
    Ok(Written { files: files.iter().map(|(p, _)| p.clone()).collect() })
}

/// A file to write as bytes (a PDF or a PNG as well as text).
pub type FileBytes = (PathBuf, Vec<u8>);

/// The files of one figure: `<stem>.<ext>` in each of `formats`, then `<stem>.csv` (the
/// points) and `<stem>.json` (print size, model, axes' scales, series' roles).
///
/// ```
/// use granshear::report::figure::{Figure, Format, Panel, Series};
/// use granshear::report::reproduce::figure_files;
/// let f = Figure::new("t", vec![Panel::new("x", "y", vec![Series::new("V", vec![(0.0, 1.0), (1.0, 0.0)])])]);
/// let files = figure_files(&f, "fig", std::path::Path::new("out"), &[Format::Svg])?;
/// let names: Vec<_> = files.iter().map(|(p, _)| p.display().to_string()).collect();
/// assert_eq!(names, ["out/fig.svg", "out/fig.csv", "out/fig.json"]);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn figure_files(figure: &Figure, stem: &str, out: &Path, formats: &[Format]) -> Result<Vec<FileBytes>> {
    let mut files = Vec::new();
    for &format in formats {
        files.push((out.join(format!("{stem}.{}", format.extension())), figure.render(format)?));
    }
    files.push((out.join(format!("{stem}.csv")), figure.to_csv().into_bytes()));
    files.push((out.join(format!("{stem}.json")), figure.to_json().into_bytes()));
    Ok(files)
}

/// Computes scenes and renders each one's [`figure_files`], to go into `out`.
fn render_scenes(
    scenes: &[SceneFile],
    out: &Path,
    formats: &[Format],
) -> Result<(Vec<Computed>, Vec<FileBytes>)> {
    let computed = scenes.iter().map(|s| s.scene.compute()).collect::<Result<Vec<_>>>()?;
    let mut files = Vec::new();
    for (file, c) in scenes.iter().zip(&computed) {
        files.extend(figure_files(&c.figure, &file.stem, out, formats)?);
    }
    Ok((computed, files))
}

/// Computes scenes and writes `<stem>.svg`, `<stem>.csv` and `<stem>.json` for each into
/// `out`, all or nothing ([`write_all`]).
pub fn write_scenes(scenes: &[SceneFile], out: &Path) -> Result<(Vec<Computed>, Written)> {
    write_scenes_as(scenes, out, &[Format::Svg])
}

/// [`write_scenes`] with the figures in each of `formats` (SVG, PDF, PNG).
pub fn write_scenes_as(
    scenes: &[SceneFile],
    out: &Path,
    formats: &[Format],
) -> Result<(Vec<Computed>, Written)> {
    let (computed, files) = render_scenes(scenes, out, formats)?;
    std::fs::create_dir_all(out).map_err(|e| write_error(out, e))?;
    Ok((computed, write_all(&files)?))
}

/// The report: figures with captions, parameters, and departures from the paper.
pub fn report_markdown(
    scenes: &[SceneFile],
    computed: &[Computed],
    verification: Option<&str>,
    beyond: Option<&str>,
    performance: Option<&str>,
) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# granshear: reproduction of Josserand, Lagrée & Lhuillier\n");
    let _ = writeln!(
        md,
        "Generated by `cargo run --release -- reproduce` from the scenes in `reports/scenes/`. \
         Units: lengths in D, velocities in √(gD), stresses in ρgD. Every curve is computed by \
         granshear: exact profiles by the general numeric path (tanh-sinh quadrature, DOP853), \
         fits and compaction profiles by the paper's closed forms.\n"
    );
    if let Some(table) = verification {
        let _ = writeln!(md, "## Verification of every equation and printed number\n\n{table}\n");
    }
    let _ = writeln!(md, "## Figures\n");
    let in_section =
        |section: Section| scenes.iter().zip(computed).filter(move |(file, _)| file.scene.section == section);
    for (file, c) in in_section(Section::Figures) {
        write_figure(&mut md, file, c);
    }
    let departures: Vec<_> =
        scenes.iter().filter_map(|s| s.scene.departures.as_ref().map(|d| (&s.scene.title, d))).collect();
    let _ = writeln!(md, "## What we could not reproduce as printed, and why\n");
    if departures.is_empty() {
        let _ = writeln!(md, "Nothing.");
    }
    for (title, d) in departures {
        let _ = writeln!(md, "- {}: {d}", super::figure::markup::plain(title));
    }
    if in_section(Section::Beyond).next().is_some() || beyond.is_some() {
        let _ = writeln!(md, "\n## Beyond the paper\n");
        if let Some(beyond) = beyond {
            let _ = writeln!(md, "{}\n", beyond.trim_end());
        }
        for (file, c) in in_section(Section::Beyond) {
            write_figure(&mut md, file, c);
        }
    }
    if let Some(performance) = performance {
        let _ = writeln!(md, "\n## Performance\n\n{performance}");
    }
    md
}

/// One figure of the report: title, image, caption, the computed notes as a list, the
/// parameters, the data file and any departure from the paper.
fn write_figure(md: &mut String, file: &SceneFile, c: &Computed) {
    let p = &c.params;
    let title = super::figure::markup::plain(&file.scene.title);
    let _ = writeln!(md, "### {title}\n\n![{title}]({}.svg)\n\n{}\n", file.stem, file.scene.caption);
    if !c.notes.is_empty() {
        for note in &c.notes {
            let _ = writeln!(md, "- {note}");
        }
        let _ = writeln!(md);
    }
    let _ = writeln!(
        md,
        "Parameters: φm = {}, φM = {}, F0 = {}, μT0 = {}, μ = {}, μN/μT = {}. Data: [`{}.csv`]({}.csv).\n",
        p.phi_m, p.phi_max, p.f0, p.mu_t0, p.mu, p.dilatancy, file.stem, file.stem
    );
    if let Some(d) = &file.scene.departures {
        let _ = writeln!(md, "*Departure from the paper:* {d}\n");
    }
}

/// The measurements the benches commit next to the scenes, as REPORT.md's performance
/// section: the targets of `cargo bench --bench hot` (`targets.md`), the run-time-against-
/// error plots and table of `cargo bench --bench accuracy_work` (`accuracy-work.{svg,md}`,
/// `accuracy-work-profiles.svg`)
/// and the scipy peer table of `benches/peers/scipy_peer.py` (`peer.md`). Reproduce only
/// reads them: timings belong to a bench run, not to every regeneration of the report.
/// A file not yet written is named with the command that writes it.
pub fn performance_section(reports: &Path) -> Result<String> {
    let read = |name: &str, command: &str| -> Result<String> {
        let path = reports.join(name);
        match std::fs::read_to_string(&path) {
            // The files' own top heading is the section's subheading here.
            Ok(text) => Ok(text
                .lines()
                .filter(|l| !l.starts_with("# "))
                .collect::<Vec<_>>()
                .join("\n")
                .trim()
                .to_string()),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                Ok(format!("Not measured yet: `{command}` writes `{name}`."))
            }
            Err(e) => Err(io_error(&path, e)),
        }
    };
    let mut md = String::new();
    let _ = writeln!(md, "### Targets\n\n{}\n", read("targets.md", "cargo bench --bench hot")?);
    let _ = writeln!(
        md,
        "### Run time against error\n\n![error against time per call, the integrators of c_Q](accuracy-work.svg)\n\n\
         ![error against time per call, flux and profiles](accuracy-work-profiles.svg)\n\n{}\n",
        read("accuracy-work.md", "cargo bench --bench accuracy_work")?
    );
    let _ = writeln!(
        md,
        "### Against a scipy peer\n\n{}",
        read("peer.md", "python3 benches/peers/scipy_peer.py")?
    );
    Ok(md)
}

/// Runs every scene of `scenes_dir` into `out` and writes `out/REPORT.md` with the
/// verification table of [`super::verify`] and the [`performance_section`] from the
/// directory above `scenes_dir`; everything is computed before anything is written, and
/// the files are written all or nothing.
pub fn reproduce(scenes_dir: &Path, out: &Path) -> Result<Written> {
    reproduce_as(scenes_dir, out, &[Format::Svg])
}

/// [`reproduce`] with the figures in each of `formats`; the CSVs, JSON sidecars and
/// REPORT.md are written whatever the formats.
pub fn reproduce_as(scenes_dir: &Path, out: &Path, formats: &[Format]) -> Result<Written> {
    let scenes = load_scenes(scenes_dir)?;
    let table = super::verify::render_table(&super::verify::run()?);
    let performance = performance_section(scenes_dir.parent().unwrap_or(Path::new(".")))?;
    let (computed, mut files) = render_scenes(&scenes, out, formats)?;
    let mapping = super::rheology_panels::parameter_mapping(&Params::default(), &MuIParams::default())?;
    let beyond = format!("{BEYOND_PREAMBLE}\n\n{mapping}");
    let md = report_markdown(&scenes, &computed, Some(&table), Some(&beyond), Some(&performance));
    let md = with_calibration(md, out, formats, &mut files)?;
    files.push((out.join("REPORT.md"), md.into_bytes()));
    std::fs::create_dir_all(out).map_err(|e| write_error(out, e))?;
    write_all(&files)
}

/// The report with its sections on the nonlocal fluidity ([`super::nonlocal::section`]) and
/// "Calibration" ([`super::calibration::section`]) inserted before the performance section
/// (or at the end), and their [`figure_files`] added to `files`.
fn with_calibration(
    md: String,
    out: &Path,
    formats: &[Format],
    files: &mut Vec<FileBytes>,
) -> Result<String> {
    let (calibration, figures) = super::calibration::section()?;
    let (nonlocal, more) = super::nonlocal::section()?;
    for (stem, figure) in figures.into_iter().chain(more) {
        files.extend(figure_files(&figure, stem, out, formats)?);
    }
    let section = format!("{}\n\n{}", nonlocal.trim_end(), calibration.trim_end());
    Ok(match md.find("\n## Performance") {
        Some(at) => format!("{}\n{}{}", &md[..at], section.trim_end(), &md[at..]),
        None => format!("{md}\n{section}"),
    })
}
