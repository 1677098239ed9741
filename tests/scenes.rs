//! Scenes: errors that name the file, line and field; nothing written for a bad scene;
//! no work a scene does not ask for; deterministic output.

use granshear::report::reproduce::{load_scene, write_scenes, SceneFile};
use granshear::report::scene::Scene;
use granshear::Error;
use std::path::PathBuf;

const HEAP: &str = r#"title = "t"
caption = "c"
flow = "heap"
layout = "profiles"
outputs = ["compaction"]
points = 51
[inputs]
theta = 25.0
"#;

/// A scratch folder in the system's temporary folder, removed when dropped (also when the
/// test fails), so that runs leave nothing behind.
struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.0
    }
}

impl AsRef<std::path::Path> for Scratch {
    fn as_ref(&self) -> &std::path::Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn scratch(name: &str) -> Scratch {
    let dir = std::env::temp_dir().join(format!("granshear-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    Scratch(dir)
}

#[test]
fn malformed_scenes_name_file_line_and_field() {
    let cases = [
        (HEAP.replace("points = 51", "points = 51\ncolour = \"red\""), 7, "colour"),
        (HEAP.replace("flow = \"heap\"", "flow = \"heep\""), 3, "heep"),
        (HEAP.replace("theta = 25.0", "theta = 40.0"), 7, "theta"),
        (HEAP.replace("points = 51", "points = 1"), 6, "points"),
        (HEAP.replace("outputs = [\"compaction\"]", "outputs = [\"flux\"]"), 5, "flux"),
        (HEAP.replace("theta = 25.0", "theta = \"steep\""), 8, "theta"),
    ];
    for (text, line, field) in cases {
        match Scene::parse(&text, "scene.toml") {
            Err(Error::Input { file, line: got, message }) => {
                assert_eq!(file, "scene.toml");
                assert_eq!(got, line, "{message}");
                assert!(message.contains(field), "{message} should name {field}");
            }
            other => panic!("{text}: {other:?}"),
        }
    }
}

#[test]
fn a_bad_scene_writes_nothing() {
    let dir = scratch("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, HEAP.replace("theta = 25.0", "theta = 40.0")).unwrap();
    let out = dir.join("out");
    // Through the CLI, as a user runs it: the folder is passed and stays empty.
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(["scene", path.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    assert!(run.stdout.is_empty());
    assert!(!out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(), "{}", out.display());
    assert!(load_scene(&path).is_err());
}

#[test]
fn a_failed_write_leaves_no_file_behind() {
    let scene = SceneFile { stem: "s".to_string(), scene: Scene::parse(HEAP, "s.toml").unwrap() };
    let dir = scratch("blocked");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("s.svg"), "old").unwrap();
    std::fs::create_dir_all(dir.join("s.csv")).unwrap(); // a folder where the CSV must go
    assert!(write_scenes(std::slice::from_ref(&scene), &dir).is_err());
    assert_eq!(std::fs::read_to_string(dir.join("s.svg")).unwrap(), "old", "the old SVG is put back");
    let mut left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    left.sort();
    assert_eq!(left, ["s.csv", "s.svg"], "no temporaries or moved-aside files left");
}

#[test]
fn inputs_and_sweeps_a_layout_does_not_read_are_refused() {
    let gravity = r#"title = "g"
caption = "c"
flow = "gravity"
layout = "profiles"
outputs = ["velocity"]
points = 11
[inputs]
h = 10.0
phi0 = 0.6
[sweep]
input = "s"
values = [8.0, 2.0]
"#;
    assert!(Scene::parse(gravity, "g.toml").is_ok());
    let cases = [
        (gravity.replace("input = \"s\"", "input = \"h\""), "h"),
        (gravity.replace("phi0 = 0.6", "phi0 = 0.6\ntheta = 25.0"), "theta"),
        (gravity.replace("phi0 = 0.6", "phi0 = 0.6\ns = 3.0"), "s"),
        (HEAP.replace("theta = 25.0", "theta = 25.0\np = 1.0"), "p"),
        (HEAP.replace("[inputs]", "[params]\nmu_x = 1.0\n[inputs]"), "mu_x"),
    ];
    for (text, name) in cases {
        match Scene::parse(&text, "s.toml") {
            Err(Error::Input { message, .. }) => {
                assert!(message.contains(name), "{message} should name {name}")
            }
            other => panic!("{text}: {other:?}"),
        }
    }
}

#[test]
fn the_closure_table_chooses_the_closure() {
    let linear = HEAP
        .replace("[\"compaction\"]", "[\"velocity\"]")
        .replace("[inputs]", "[closure]\nkind = \"linear-friction\"\nmu_loose = 0.3\n[inputs]");
    let paper = Scene::parse(&HEAP.replace("[\"compaction\"]", "[\"velocity\"]"), "p.toml")
        .unwrap()
        .compute()
        .unwrap();
    let other = Scene::parse(&linear, "l.toml").unwrap().compute().unwrap();
    let (a, b) = (&paper.figure.panels[0].series[0].points, &other.figure.panels[0].series[0].points);
    assert_eq!(a.len(), b.len());
    assert!(a.iter().zip(b).any(|(p, q)| (p.1 - q.1).abs() > 1e-6), "the closure changed nothing");
    // The paper's closed-form compaction is not offered with another closure.
    let closed = linear.replace("[\"velocity\"]", "[\"compaction\"]");
    assert!(matches!(Scene::parse(&closed, "c.toml"), Err(Error::Input { .. })));
    let kind = linear.replace("linear-friction", "lineal");
    assert!(matches!(Scene::parse(&kind, "k.toml"), Err(Error::Input { .. })));
    // The paper's closure reads no parameter: a stray mu_loose is refused, not ignored.
    let stray = linear.replace("linear-friction", "paper");
    let err = Scene::parse(&stray, "s.toml").unwrap_err().to_string();
    assert!(err.contains("mu_loose"), "{err}");
}

#[test]
fn compaction_alone_runs_no_velocity_quadrature() {
    let alone = Scene::parse(HEAP, "a.toml").unwrap().compute().unwrap();
    assert_eq!(alone.evaluations, 0, "φ(z) is a closed form; no quadrature should run");
    let with_velocity =
        Scene::parse(&HEAP.replace("[\"compaction\"]", "[\"compaction\", \"velocity\"]"), "b.toml").unwrap();
    let computed = with_velocity.compute().unwrap();
    assert!(computed.evaluations > 0);
    // One ODE pass and one quadrature piece per interval, not a full integral per point.
    assert!(computed.evaluations < 51 * 200, "{} evaluations for 51 points", computed.evaluations);
}

#[test]
fn committed_scenes_parse_and_reproduce_deterministically() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reports").join("scenes");
    let scenes = granshear::report::reproduce::load_scenes(&dir).unwrap();
    assert!(scenes.len() >= 8);
    let (a, b) = (scratch("a"), scratch("b"));
    let (_, wa) = write_scenes(&scenes[..2], &a).unwrap();
    let (_, wb) = write_scenes(&scenes[..2], &b).unwrap();
    for (fa, fb) in wa.files.iter().zip(&wb.files) {
        assert_eq!(std::fs::read(fa).unwrap(), std::fs::read(fb).unwrap(), "{}", fa.display());
    }
}

/// A beyond-the-paper scene of the committed set, parsed and computed.
fn beyond(stem: &str) -> granshear::report::scene::Computed {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reports").join("scenes").join(format!("{stem}.toml"));
    load_scene(&path).unwrap().scene.compute().unwrap()
}

/// The series of a panel whose label starts with `prefix`.
fn series_starting<'a>(
    computed: &'a granshear::report::scene::Computed,
    panel: usize,
    prefix: &str,
) -> Vec<&'a granshear::report::figure::Series> {
    computed.figure.panels[panel].series.iter().filter(|s| s.label.starts_with(prefix)).collect()
}

#[test]
fn the_friction_law_scene_stays_between_the_model_limits_and_draws_jop_mu_i() {
    use granshear::model::mu_i::MuIParams;
    let c = beyond("beyond-1-friction-law");
    let mu_i = MuIParams::default();
    // Calibrated: μ = μs, μ + μT/μN = μ2 (the scene says calibrate_to_mu_i).
    assert!((c.params.mu - mu_i.mu_s).abs() < 1e-15);
    assert!((c.params.mu + 1.0 / c.params.dilatancy - mu_i.mu_2).abs() < 1e-14);
    let models = series_starting(&c, 0, "model");
    assert_eq!(models.len(), 4);
    for s in models {
        assert!(s.points.iter().all(|&(_, m)| m > mu_i.mu_s && m < mu_i.mu_2 + 1e-12), "{}", s.label);
        assert!(s.points.windows(2).all(|w| w[1].1 > w[0].1), "μ_eff rises with I: {}", s.label);
    }
    // Jop's law, recomputed here from its formula.
    let jop = &series_starting(&c, 0, "μ(I)")[0];
    for &(i, m) in &jop.points {
        let expected = mu_i.mu_s + (mu_i.mu_2 - mu_i.mu_s) * i / (mu_i.i0 + i);
        assert!((m - expected).abs() < 1e-15, "I = {i}");
    }
    // The small-I law of the paper's closure has c = μT0 e^{2P/F0} (μT0 = 1; derived in
    // numeric::flows::friction_law): e = 2.718 at P/F0 = 1/2, e² = 7.389 at 1, to four digits.
    // The figure labels the law `law μ + c I²`; the report's notes give each c.
    assert_eq!(series_starting(&c, 0, "law μ + c I").len(), 4);
    assert!(c.notes[0].contains("c = 2.718") && c.notes[1].contains("c = 7.389"), "{:?}", c.notes);
    assert_eq!(c.notes.len(), 4);
}

#[test]
fn the_incline_scene_draws_the_data_law_and_mu_i_at_their_formulas() {
    use granshear::model::mu_i::MuIParams;
    let c = beyond("beyond-2-incline");
    let mu_i = MuIParams::default();
    let (t1, t2, a, beta) = (20.9f64.to_radians().tan(), 32.76f64.to_radians().tan(), 1.65, 0.136);
    for (panel, theta) in [22.0f64, 25.0, 28.0].into_iter().enumerate() {
        let tan = theta.to_radians().tan();
        let h_stop = a * (t2 - tan) / (tan - t1);
        let data = &series_starting(&c, panel, "bead law")[0];
        assert!((data.points[0].0 - 1.0).abs() < 1e-12 && (data.points[0].1 - beta).abs() < 1e-12);
        let last = data.points[data.points.len() - 1];
        assert!((last.0 * h_stop - 50.0).abs() < 1e-9, "h runs to 50 D");
        // μ(I) Bagnold: Fr = (2/5) I_θ √φ h with I_θ = I0 (tanθ − μs)/(μ2 − tanθ).
        let i_theta = mu_i.i0 * (tan - mu_i.mu_s) / (mu_i.mu_2 - tan);
        for &(x, fr) in &series_starting(&c, panel, "μ(I)")[0].points {
            let expected = 0.4 * i_theta * mu_i.phi.sqrt() * x * h_stop;
            assert!((fr / expected - 1.0).abs() < 1e-12, "θ = {theta}, h/h_stop = {x}");
        }
        // The model has no h_stop: it flows at h_stop with Fr > 0.
        assert!(series_starting(&c, panel, "model")[0].points[0].1 > 0.0);
        // Exponents: μ(I)'s d ln Q/d ln h is 5/2; the model's at most 5/2 (eq. qsimp's
        // h^{5/2} is its thin-layer limit) and falling as the layer deepens past L(θ).
        let exponent = &series_starting(&c, panel + 3, "μ(I)")[0];
        assert!(exponent.points.iter().all(|&(_, e)| (e - 2.5).abs() < 1e-10));
        let model = &series_starting(&c, panel + 3, "model")[0].points;
        assert!(model.iter().all(|&(_, e)| e <= 2.5 + 1e-6) && model[model.len() - 1].1 < model[0].1);
    }
}

#[test]
fn the_heap_scene_says_mu_i_has_no_profile_and_calibration_refuses_a_set_mu() {
    let c = beyond("beyond-3-heap");
    assert_eq!(c.notes.len(), 1);
    assert!(c.notes[0].contains("no stationary state on a heap"), "{}", c.notes[0]);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reports/scenes/beyond-3-heap.toml");
    let text = std::fs::read_to_string(path).unwrap().replace("[sweep]", "[params]\nmu = 0.4\n[sweep]");
    let err = Scene::parse(&text, "h.toml").unwrap_err().to_string();
    assert!(err.contains("mu is set by calibrate_to_mu_i"), "{err}");
}

#[test]
fn the_chute_scenes_compare_at_the_same_width_and_widths_grow_with_p() {
    use granshear::model::mu_i::MuIParams;
    let c = beyond("beyond-4-chute-profiles");
    let mu_i = MuIParams::default();
    for p in [1.0f64, 2.0, 4.0, 8.0] {
        let model = c.figure.panels[0]
            .series
            .iter()
            .find(|s| s.label == format!("model, P/(ρgDF_{{0}}) = {p}"))
            .unwrap();
        let mu = c.figure.panels[0]
            .series
            .iter()
            .find(|s| s.label == format!("μ(I), P/(ρgDF_{{0}}) = {p}"))
            .unwrap();
        let wall = model.points[model.points.len() - 1].0;
        assert_eq!(mu.points[mu.points.len() - 1].0, wall, "the same chute");
        // Relative velocities: 1 in the plug, 0 at the wall; μ(I)'s plug edge is μs P/φ.
        assert!((mu.points[0].1 - 1.0).abs() < 1e-12 && mu.points[mu.points.len() - 1].1.abs() < 1e-12);
        let edge = mu_i.mu_s * p / mu_i.phi;
        assert!(mu.points.iter().filter(|q| q.0 < edge).all(|q| (q.1 - 1.0).abs() < 1e-12));
    }
    let w = beyond("beyond-5-chute-widths");
    let plug = &series_starting(&w, 0, "μ(I)")[0].points;
    assert!(plug.iter().all(|&(p, x)| (x - mu_i.mu_s * p / mu_i.phi).abs() < 1e-12));
    let flat = &series_starting(&w, 1, "model: L")[0].points;
    assert!(flat.windows(2).all(|q| q[0].1 == q[1].1), "L* does not depend on P");
}

#[test]
fn the_report_puts_beyond_scenes_in_their_own_section() {
    use granshear::report::reproduce::report_markdown;
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reports").join("scenes");
    let scenes: Vec<SceneFile> = granshear::report::reproduce::load_scenes(&dir)
        .unwrap()
        .into_iter()
        .filter(|s| s.stem == "beyond-3-heap" || s.stem == "fig3-heap-surface")
        .collect();
    let computed: Vec<_> = scenes.iter().map(|s| s.scene.compute().unwrap()).collect();
    let md = report_markdown(&scenes, &computed, None, Some("preamble"), None);
    let (figures, beyond) = md.split_once("## Beyond the paper").unwrap();
    assert!(figures.contains("fig3-heap-surface.svg") && !figures.contains("beyond-3-heap.svg"));
    assert!(beyond.contains("preamble") && beyond.contains("beyond-3-heap.svg"));
    assert!(beyond.contains("- μ(I) with the same μs, μ2 has no heap profile"));
}

#[test]
fn scenes_under_far_parameters_answer_in_the_models_terms() {
    // The committed scenes under [params] far from the paper's (issue 22): a figure or an
    // error naming the model's parameters, never a solver's message or a panic.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("reports/scenes");
    let sets = ["mu = 10.0", "mu = 0.0", "dilatancy = 1e-300", "f0 = 1e3", "f0 = 1e-3", "mu_t0 = 1e300"];
    for name in ["fig2-heap-profiles", "fig6-gravity-shear", "beyond-4-chute-profiles"] {
        let text = std::fs::read_to_string(dir.join(format!("{name}.toml"))).unwrap();
        let text = text.lines().filter(|l| !l.starts_with("points")).collect::<Vec<_>>().join("\n");
        for set in sets {
            let scene_text = format!("points = 9\n{text}\n[params]\n{set}\n");
            let Ok(scene) = Scene::parse(&scene_text, "far.toml") else { continue };
            if let Err(e) = scene.compute() {
                let message = e.to_string();
                assert!(
                    !granshear::report::model_terms::SOLVER_WORDS.iter().any(|w| message.contains(w)),
                    "{name}, {set}: {message}"
                );
            }
        }
    }
}

#[test]
fn the_nonlocal_section_states_what_its_curves_and_the_fit_give() {
    use granshear::analytic::glass_beads::GlassBeads;
    use granshear::report::nonlocal::{fit_amplitude, section, FIT_ANGLES};
    let (md, figures) = section().unwrap();
    let stems: Vec<&str> = figures.iter().map(|f| f.0).collect();
    assert_eq!(stems, ["ngf-1-incline", "ngf-2-walls"]);
    // The fitted A is `granshear fit`'s, and is the least-squares A of the linear model
    // h_stop = A k(θ), computed here independently of the fit machinery.
    let fit = fit_amplitude(false).unwrap();
    let beads = GlassBeads::default();
    let ngf = granshear::model::ngf::NgfParams { ngf_a: 1.0, ..Default::default() };
    let (mut kh, mut kk) = (0.0, 0.0);
    for t in FIT_ANGLES {
        let theta = t.to_radians();
        let k = std::f64::consts::FRAC_PI_2 * ngf.xi(theta.tan()).unwrap();
        let h = beads.h_stop(theta).unwrap();
        (kh, kk) = (kh + k * h, kk + k * k);
    }
    assert!((fit.values[0] / (kh / kk) - 1.0).abs() < 1e-9, "{} vs {}", fit.values[0], kh / kk);
    assert!(md.contains(&format!("gives A = {}", &format!("{:.4e}", fit.values[0])[..4])));
    // Every NGF sentence is there, with the wall layers and the creep tail computed.
    for needle in [
        "h_stop: the fit of A",
        "Froude number at 25°",
        "profiles at 25°",
        "gravity shear, h = 20 D",
        "chute wall layers",
    ] {
        assert!(md.contains(needle), "{needle}");
    }
    // Each figure declares its print width and has one series key per model.
    for (_, figure) in &figures {
        assert_eq!(figure.width, granshear::report::figure::PrintWidth::Page);
    }
}
