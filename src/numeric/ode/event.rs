//! Event location: the sign change of an event function `g(x, y)` inside an
//! accepted step, found on the step's dense output (see [`super::Dop853::solve_until`]).

use super::dense::Dense;
use super::State;
use crate::error::{check, Error, Range};

/// The event function `g(x, y)` of a run.
pub(super) type EventFn<'a, const N: usize> = &'a mut dyn FnMut(f64, &State<N>) -> f64;

/// `g(x, y)` checked finite.
pub(super) fn check_event(value: f64) -> Result<f64, Error> {
    check(
        "g(x, y)",
        value,
        Range::open(f64::NEG_INFINITY, f64::INFINITY),
        "(the event function must be finite)",
    )
}

/// Finds the sign change of `g` inside the step by Illinois regula falsi on the dense
/// output; returns the bracket end on the far side of the crossing.
pub(super) fn locate<const N: usize>(
    event: Option<&mut EventFn<'_, N>>,
    dense: &Dense<N>,
    x: f64,
    x_new: f64,
    g_old: f64,
    g_new: f64,
) -> Result<(f64, State<N>), Error> {
    let Some(g) = event else {
        return Ok((x_new, dense.at_fraction(1.0)));
    };
    // Bracket in the step fraction s ∈ [0, 1]: (sa, ga) on the old side, (sb, gb)
    // on the new side.
    let (mut sa, mut ga, mut sb, mut gb) = (0.0_f64, g_old, 1.0_f64, g_new);
    let mut side = 0;
    let h = x_new - x;
    let x_of = |s: f64| if s >= 1.0 { x_new } else { x + s * h };
    for _ in 0..200 {
        let width = (sb - sa).abs() * h.abs();
        if width <= 4.0 * f64::EPSILON * x.abs().max(x_new.abs()).max(f64::MIN_POSITIVE) {
            break;
        }
        let mut s = (sa * gb - sb * ga) / (gb - ga);
        // Keep the trial strictly inside the bracket; fall back to bisection.
        if !(s > sa.min(sb) && s < sa.max(sb)) {
            s = 0.5 * (sa + sb);
        }
        let xs = x_of(s);
        let gs = check_event(g(xs, &dense.at_fraction(s)))?;
        if gs == 0.0 {
            sb = s;
            break;
        }
        if (gs > 0.0) == (gb > 0.0) {
            // Same side as the new end: move it, and halve the stale old end's value
            // (Illinois) so that the bracket shrinks from both sides.
            sb = s;
            gb = gs;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        } else {
            sa = s;
            ga = gs;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        }
    }
    let y = if sb >= 1.0 { dense.at_fraction(1.0) } else { dense.at_fraction(sb) };
    Ok((x_of(sb), y))
}
