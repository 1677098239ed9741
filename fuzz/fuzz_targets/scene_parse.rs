//! Fuzzes the scene parser: any text must parse to a scene or a typed error, never panic.
#![no_main]

use granshear::report::scene::Scene;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(scene) = Scene::parse(text, "fuzz.toml") {
        // A parsed scene has valid parameters.
        assert!(scene.params().is_ok());
    }
});
