//! Fuzzes a scene's `[params]` (issue 22): one of the committed scenes of
//! `reports/scenes/` (byte 0), with `points` lowered to 5 so that a run stays short, and
//! its six parameters from bytes (as in `verify_params`, written into the TOML: `nan`,
//! `inf`, subnormals, 1e±300); then `Scene::parse` and `compute`, which must give a figure
//! or a typed error without a solver's own words, and never panic.
#![no_main]

#[path = "support.rs"]
mod support;

use granshear::report::model_terms::SOLVER_WORDS;
use granshear::report::scene::Scene;
use libfuzzer_sys::fuzz_target;

const SCENES: [&str; 6] = [
    include_str!("../../reports/scenes/fig2-heap-profiles.toml"),
    include_str!("../../reports/scenes/fig3-heap-surface.toml"),
    include_str!("../../reports/scenes/fig4-heap-sweep.toml"),
    include_str!("../../reports/scenes/fig6-gravity-shear.toml"),
    include_str!("../../reports/scenes/beyond-4-chute-profiles.toml"),
    include_str!("../../reports/scenes/beyond-2-incline.toml"),
];

const NAMES: [&str; 6] = ["phi_m", "phi_max", "f0", "mu_t0", "mu", "dilatancy"];

/// A TOML float: `nan`, `inf`, `-inf`, or the shortest round-trip form.
fn toml_float(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        }
    } else {
        format!("{x:e}")
    }
}

fn number(data: &[u8], slot: usize) -> Option<f64> {
    let (selector, raw, u) = support::slot(data, 1 + 9 * slot);
    match selector {
        0..=31 => None, // left at the scene's (or the default) value
        32..=95 => Some(f64::from_bits(raw)),
        _ if slot < 2 => Some(u),
        _ => Some(10f64.powf(-300.0 + 600.0 * u)),
    }
}

fuzz_target!(|data: &[u8]| {
    let template = SCENES[data.first().map_or(0, |&b| b as usize % SCENES.len())];
    // The scene without its own [params] and points, then ours.
    let mut text = String::new();
    let mut skipping = false;
    for line in template.lines() {
        let trimmed = line.trim();
        if trimmed.starts_with('[') {
            skipping = trimmed == "[params]";
        }
        if skipping || trimmed.starts_with("points") {
            continue;
        }
        text.push_str(line);
        text.push('\n');
    }
    let mut params = String::from("[params]\n");
    for (slot, name) in NAMES.iter().enumerate() {
        if let Some(x) = number(data, slot) {
            params.push_str(&format!("{name} = {}\n", toml_float(x)));
        }
    }
    // Top-level keys must come before any table: put points first, [params] last.
    let text = format!("points = 5\n{text}{params}");
    let Ok(scene) = Scene::parse(&text, "fuzz.toml") else { return };
    if let Err(e) = scene.compute() {
        let message = e.to_string();
        assert!(!SOLVER_WORDS.iter().any(|w| message.contains(w)), "{message}\n{text}");
    }
});
