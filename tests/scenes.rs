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

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("granshear-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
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
