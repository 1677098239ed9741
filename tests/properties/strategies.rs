//! Strategies for valid parameters and inputs, shared by every property suite.
#![allow(dead_code)] // each suite uses part of this module

use granshear::analytic::heap;
use granshear::Params;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

/// Cases per property: `PROPTEST_CASES` (default 64), times 100 with `GRANSHEAR_LONG=1`.
pub fn cases() -> u32 {
    let base = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(64);
    let long = std::env::var("GRANSHEAR_LONG").is_ok_and(|v| v == "1");
    if long {
        100 * base
    } else {
        base
    }
}

/// The proptest configuration of every suite. The default run uses a fixed seed, so that
/// CI tests the same cases every time; `GRANSHEAR_LONG=1` draws fresh ones, and
/// `PROPTEST_RNG_SEED` chooses any other.
pub fn config() -> Config {
    let long = std::env::var("GRANSHEAR_LONG").is_ok_and(|v| v == "1");
    let seeded = std::env::var("PROPTEST_RNG_SEED").is_ok();
    let defaults = Config::default();
    let rng_seed = if long || seeded { defaults.rng_seed } else { RngSeed::Fixed(0x6772_616e_7368_6561) };
    Config { cases: cases(), failure_persistence: None, rng_seed, ..defaults }
}

/// A number log-uniform between 10^low and 10^high.
pub fn decades(low: f64, high: f64) -> impl Strategy<Value = f64> {
    (low..high).prop_map(|e: f64| 10f64.powf(e))
}

/// A valid parameter set across the whole space: φM in (0.1, 0.99), Δ/φM from 1e-3 to
/// 0.95 (log-uniform), F0 and μT0 over four decades, μ in [0, 1.5], μN/μT over three.
pub fn params() -> impl Strategy<Value = Params> {
    (
        0.1..0.99f64,
        decades(-3.0, -0.0223),
        decades(-2.0, 2.0),
        decades(-2.0, 2.0),
        0.0..1.5f64,
        decades(-1.5, 1.5),
    )
        .prop_map(|(phi_max, ratio, f0, mu_t0, mu, dilatancy)| Params {
            phi_m: phi_max * (1.0 - ratio),
            phi_max,
            f0,
            mu_t0,
            mu,
            dilatancy,
        })
}

/// Parameters with friction, μ in [0.05, 1.5] (plane shear and chute need μ > 0).
pub fn frictional_params() -> impl Strategy<Value = Params> {
    (params(), 0.05..1.5f64).prop_map(|(p, mu)| Params { mu, ..p })
}

/// Parameters with μ μN/μT ≥ `low` (> 0), drawn directly: μ μN/μT log-uniform from `low` to
/// the largest product the space holds (1.5 · 10^1.5), then μ uniform over the values that
/// keep μN/μT within its three decades. No case is rejected.
pub fn params_with_dilatant_friction(low: f64) -> impl Strategy<Value = Params> {
    let (mu_max, ratio_max) = (1.5, 10f64.powf(1.5));
    (params(), decades(low.log10(), (mu_max * ratio_max).log10()), 0.0..=1.0f64).prop_map(
        move |(p, product, t)| {
            let mu_low = product / ratio_max;
            let mu = mu_low + t * (mu_max - mu_low);
            Params { mu, dilatancy: product / mu, ..p }
        },
    )
}

/// θ at a fraction of the way from θmin to θmax.
pub fn angle_at(p: &Params, fraction: f64) -> f64 {
    let (low, high) = (heap::theta_min(p).unwrap(), heap::theta_max(p).unwrap());
    low + fraction * (high - low)
}

/// θmax − θmin.
pub fn angle_width(p: &Params) -> f64 {
    heap::theta_max(p).unwrap() - heap::theta_min(p).unwrap()
}

/// A fraction of an interval, away from its ends.
pub fn fraction() -> impl Strategy<Value = f64> {
    0.02..0.98f64
}

/// A compaction at a reduced position (φ − φm)/Δ in (0, 1).
pub fn compaction_at(p: &Params, reduced: f64) -> f64 {
    p.phi_m + reduced * p.delta()
}

/// The observed power q from errors e1 at ε1 and e2 at ε2: ln(e1/e2)/ln(ε1/ε2).
pub fn observed_order(e1: f64, eps1: f64, e2: f64, eps2: f64) -> f64 {
    (e1.abs() / e2.abs()).ln() / (eps1 / eps2).ln()
}
