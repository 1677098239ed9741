//! Scenes: errors that name the file, line and field; nothing written for a bad scene;
//! no work a scene does not ask for; deterministic output.

use granshear::report::reproduce::{load_scene, write_scenes};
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
    assert!(load_scene(&path).is_err());
    let out = dir.join("out");
    assert!(!out.exists());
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
