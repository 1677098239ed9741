//! The Rust side of `benches/peers/python_peer.py`: seconds per call of the library's heap
//! profile (`granshear profile heap`), timed in-process so that the Python peer can state
//! the bindings' overhead against the same computation in the same run.
//!
//! `cargo run --release --example profile_timing -- THETA_DEGREES POINTS REPEATS`
//! prints one line: the median over 11 batches of REPEATS calls, in seconds per call.

use granshear::eval::{Inputs, Options};
use granshear::report::profile::{flow_profile, Flow};
use granshear::Params;
use std::hint::black_box;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |k: usize, default: f64| args.get(k).map_or(Ok(default), |a| a.parse::<f64>());
    let theta = number(0, 25.0)?.to_radians();
    let points = number(1, 1e4)? as usize;
    let repeats = number(2, 20.0)? as u32;
    let (params, options) = (Params::default(), Options::default());
    let inputs = Inputs { theta: Some(theta), ..Inputs::default() };
    let run = || {
        flow_profile(
            Flow::from_name("heap").expect("heap has a profile"),
            &params,
            &options,
            black_box(&inputs),
            points,
            5.0,
        )
    };
    run()?;
    let mut batches = Vec::new();
    for _ in 0..11 {
        let start = Instant::now();
        for _ in 0..repeats {
            black_box(run()?);
        }
        batches.push(start.elapsed().as_secs_f64() / f64::from(repeats));
    }
    batches.sort_by(f64::total_cmp);
    println!("{:e}", batches[batches.len() / 2]);
    Ok(())
}
