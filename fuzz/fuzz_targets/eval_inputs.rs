//! Fuzzes the argument-to-evaluation path of `granshear eval`: a quantity, its parameters,
//! inputs and options from bytes, then `evaluate_with`, which must return a value or a
//! typed error and never panic.
//!
//! Layout: byte 0 picks the quantity, byte 1 the options (bit 0: numeric method, bit 1:
//! μ(φm) given), bytes 2–3 which of the twelve inputs are given; then 8 bytes per number
//! (six parameters, ten inputs, μ(φm), then the inertial number and the half-width, added
//! after μ(φm) so that the committed corpus keeps its meaning). A number's first byte chooses its reading: odd, the raw
//! bits of an f64 (NaN, ±∞, subnormals, huge values); even, a value in the plausible
//! range of that slot, so that most runs reach the solvers rather than the range checks.
//! After those, five more slots give μ(I)'s μs, μ2, I0, φ (also the nonlocal fluidity's
//! local law) and NGF's A, and bits 2 and 3 of byte 1 the NGF form (dynamic) and wall
//! (dirichlet); an input too short to reach them keeps the defaults, so that the corpus
//! committed before them keeps its meaning.
#![no_main]

use granshear::eval::{evaluate_with, Inputs, Method, Options, Quantity};
use granshear::model::mu_i::MuIParams;
use granshear::model::ngf::{NgfForm, NgfParams, NgfWall};
use granshear::Params;
use libfuzzer_sys::fuzz_target;

/// (low, high) of the plausible reading of each number slot.
const PLAUSIBLE: [(f64, f64); 24] = [
    (0.0, 1.0),  // phi_m
    (0.0, 1.0),  // phi_max
    (1e-3, 1e3), // f0
    (1e-3, 1e3), // mu_t0
    (0.0, 2.0),  // mu
    (1e-3, 1e3), // dilatancy
    (0.0, 1.6),  // theta
    (0.0, 1e4),  // z
    (0.0, 1e4),  // h
    (0.0, 10.0), // vs
    (0.0, 1.0),  // phi0
    (0.0, 1e3),  // s
    (0.0, 1e3),  // p
    (0.0, 1.0),  // phi_w
    (0.0, 1e30), // q
    (0.0, 1.0),  // phi_top
    (0.0, 2.0),  // mu_loose
    (0.0, 1.0),  // inertial_number
    (0.0, 1e2),  // half_width
    (0.0, 1.5),  // mu_s
    (0.0, 2.0),  // mu_2
    (1e-3, 1e2), // i0
    (0.0, 1.0),  // phi
    (1e-3, 1e2), // ngf_a
];

/// The first byte past the slots of the paper's parameters, the inputs and μ(φm).
const LOCAL_LAW_START: usize = 4 + 8 * 19;

fn number(data: &[u8], slot: usize) -> f64 {
    let mut bytes = [0u8; 8];
    let start = 4 + 8 * slot;
    for (i, b) in bytes.iter_mut().enumerate() {
        *b = data.get(start + i).copied().unwrap_or(0);
    }
    if bytes[0] & 1 == 1 {
        return f64::from_le_bytes(bytes);
    }
    let (low, high) = PLAUSIBLE[slot];
    let fraction = (u64::from_le_bytes(bytes) >> 11) as f64 / (1u64 << 53) as f64;
    if high / low.max(1e-300) > 1e3 && low > 0.0 {
        low * (high / low).powf(fraction) // log-uniform over wide ranges
    } else {
        low + (high - low) * fraction
    }
}

fuzz_target!(|data: &[u8]| {
    let Some(&pick) = data.first() else { return };
    let quantity = Quantity::ALL[usize::from(pick) % Quantity::ALL.len()];
    let flags = data.get(1).copied().unwrap_or(0);
    let given = u16::from_le_bytes([data.get(2).copied().unwrap_or(0), data.get(3).copied().unwrap_or(0)]);
    let params = Params {
        phi_m: number(data, 0),
        phi_max: number(data, 1),
        f0: number(data, 2),
        mu_t0: number(data, 3),
        mu: number(data, 4),
        dilatancy: number(data, 5),
    };
    let input = |k: usize| (given >> k & 1 == 1).then(|| number(data, 6 + k));
    let inputs = Inputs {
        theta: input(0),
        z: input(1),
        h: input(2),
        vs: input(3),
        phi0: input(4),
        s: input(5),
        p: input(6),
        phi_w: input(7),
        q: input(8),
        phi_top: input(9),
        inertial_number: (given >> 10 & 1 == 1).then(|| number(data, 17)),
        half_width: (given >> 11 & 1 == 1).then(|| number(data, 18)),
    };
    let mut options = Options {
        method: if flags & 1 == 1 { Method::Numeric } else { Method::Analytic },
        mu_loose: (flags & 2 == 2).then(|| number(data, 16)),
        ..Options::default()
    };
    if data.len() > LOCAL_LAW_START {
        let local = MuIParams { mu_s: number(data, 19), mu_2: number(data, 20), i0: number(data, 21), phi: number(data, 22) };
        let form = if flags & 4 == 4 { NgfForm::Dynamic } else { NgfForm::Steady };
        let wall = if flags & 8 == 8 { NgfWall::Dirichlet } else { NgfWall::Neumann };
        options.mu_i = local;
        options.ngf = NgfParams { ngf_wall: wall, ..NgfParams::with_local(&local, number(data, 23), form) };
    }
    let _ = evaluate_with(quantity, &params, &inputs, &options);
});
