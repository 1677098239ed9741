//! A localization map of plane shear with gravity: over the gap h and the shear stress S,
//! the depth where the shear stops, divided by h, as CSV `h,S,depth_over_h` on stdout.
//!
//! The layer rests at φ0(0) = 0.55 at the upper plate; where S ≤ μF(φ0(0)) nothing moves
//! (depth 0), where the whole gap moves there is no localization depth (empty cell).
//! Each point is one [`GravityFlow`]: the paper's closed form (closed-form masses, Brent on
//! ln u(0)); on every fourth point the general solve (DOP853 with error estimates) is run
//! too and the largest difference of depth/h between the two is reported on stderr.
//!
//!     cargo run --release --example localization_map > map.csv
use granshear::format::{csv_text, shortest};
use granshear::numeric::grid::uniform_grid;
use granshear::prelude::*;
use std::io::Write;

fn main() -> Result<()> {
    let (params, phi0) = (Params::default(), 0.55);
    // h geometric from 1 D to 100 D, S linear from 0.05 to 2.5 ρgD.
    let heights: Vec<f64> = uniform_grid(0.0, 2.0, 13).iter().map(|e| 10f64.powf(*e)).collect();
    let stresses = uniform_grid(0.05, 2.5, 15);
    let mut rows = vec![vec!["h".to_string(), "S".to_string(), "depth_over_h".to_string()]];
    let (mut largest_difference, mut compared, mut states) = (0.0f64, 0, [0usize; 3]); // static, moving, localized
    for (i, &h) in heights.iter().enumerate() {
        for (j, &s) in stresses.iter().enumerate() {
            let flow = GravityFlow::new(&params, ClosureSpec::Paper, h, phi0, s)?;
            let solution = match flow.closed_form() {
                Some(closed) => closed?,
                None => flow.solve()?,
            };
            let state = match solution.state {
                ShearState::Static => 0,
                ShearState::Moving => 1,
                _ => 2,
            };
            states[state] += 1;
            let relative = solution.localization_depth.map(|depth| depth.value / h);
            if (i + j) % 4 == 0 {
                let general = flow.solve()?.localization_depth.map(|depth| depth.value / h);
                if let (Some(a), Some(b)) = (relative, general) {
                    largest_difference = largest_difference.max((a - b).abs());
                    compared += 1;
                }
            }
            rows.push(vec![shortest(h), shortest(s), relative.map_or_else(String::new, shortest)]);
        }
    }
    eprintln!(
        "{} points: {} static, {} moving throughout, {} localized; closed form vs general solve on {compared}: |Δ(depth/h)| ≤ {largest_difference:.1e}",
        rows.len() - 1,
        states[0], states[1], states[2]
    );
    match std::io::stdout().lock().write_all(csv_text(&rows).as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::io_write("stdout", e)),
        _ => Ok(()),
    }
}
