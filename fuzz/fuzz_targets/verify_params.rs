//! Fuzzes `granshear verify` over its parameters (issue 22): six numbers from bytes, then
//! `verify::run_with`, which must refuse an invalid set with a typed error and, for any set
//! `Params` accepts, return every row of the default report in order, each row that does
//! not apply saying why without a solver's own words, and never panic.
//!
//! Layout: 9 bytes per parameter (φm, φM, F0, μT0, μ, μN/μT). Byte 0 chooses the reading:
//! 0–63 the raw bits of the next 8 bytes (NaN, ±∞, subnormals, 1e±308), 64–127 one of the
//! special values below (the ends of every range), otherwise a value log-uniform over
//! 1e-300..1e300 (φm, φM: uniform in (0, 1)).
#![no_main]

#[path = "support.rs"]
mod support;

use granshear::report::model_terms::SOLVER_WORDS;
use granshear::report::verify::{self, Status};
use granshear::Params;
use libfuzzer_sys::fuzz_target;

const SPECIAL: [f64; 16] = [
    0.0,
    -0.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    5e-324,
    f64::MIN_POSITIVE,
    f64::EPSILON,
    1e-300,
    1.0,
    1.0 - f64::EPSILON,
    0.65,
    0.5,
    1e300,
    f64::MAX,
    -1.0,
];

/// The rows of the report at the default parameters, computed once.
fn default_labels() -> &'static [&'static str] {
    static LABELS: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
    LABELS.get_or_init(|| verify::run().expect("the default report").iter().map(|c| c.label).collect())
}

fn number(data: &[u8], slot: usize, fraction_only: bool) -> f64 {
    let (selector, raw, u) = support::slot(data, 9 * slot);
    match selector {
        0..=63 => f64::from_bits(raw),
        64..=127 => SPECIAL[(raw % SPECIAL.len() as u64) as usize],
        _ if fraction_only => u,
        _ => 10f64.powf(-300.0 + 600.0 * u),
    }
}

fuzz_target!(|data: &[u8]| {
    let p = Params {
        phi_m: number(data, 0, true),
        phi_max: number(data, 1, true),
        f0: number(data, 2, false),
        mu_t0: number(data, 3, false),
        mu: number(data, 4, false),
        dilatancy: number(data, 5, false),
    };
    match verify::run_with(&p) {
        Err(e) => assert!(p.validate().is_err(), "{p:?}: a valid set refused: {e}"),
        Ok(checks) => {
            assert!(p.validate().is_ok(), "{p:?}: an invalid set reported");
            let labels: Vec<&str> = checks.iter().map(|c| c.label).collect();
            assert_eq!(labels, default_labels(), "{p:?}: rows missing or out of order");
            for c in &checks {
                let text = c.status.text();
                assert!(!SOLVER_WORDS.iter().any(|w| text.contains(w)), "{p:?}: {}: {text}", c.label);
                if let Status::NotApplicable { reason } = &c.status {
                    assert!(!reason.trim().is_empty(), "{p:?}: {}", c.label);
                }
            }
        }
    }
});
