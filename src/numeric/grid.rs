//! Grids across a flow: the abscissas every profile is tabulated on. A building block of
//! its own so that the profiles of every flow, the scenes and the CLI share one grid whose
//! ends are exact (a grid that stepped an ulp past the plug edge or the free surface would
//! ask a solver for a point outside its range). Tested by its doctest and by every
//! profile test, whose first and last depths are compared exactly.

/// `points` (≥ 2) equally spaced values from `start` to `end`, both ends exact, so that a
/// grid never steps past the end of the range it spans.
///
/// ```
/// let g = granshear::numeric::grid::uniform_grid(0.0, 0.3, 4);
/// assert_eq!((g[0], g[3]), (0.0, 0.3));
/// ```
pub fn uniform_grid(start: f64, end: f64, points: usize) -> Vec<f64> {
    let last = points.saturating_sub(1).max(1);
    (0..points)
        .map(|i| if i == last { end } else { start + (end - start) * i as f64 / last as f64 })
        .collect()
}

/// `points` (≥ 2) values from `low` to `high` (both > 0) equally spaced in ln, the
/// [`uniform_grid`] of ln low … ln high mapped back by exp, for laws over decades; both
/// ends exact, as for [`uniform_grid`] (exp ∘ ln may miss them by an ulp).
///
/// ```
/// let g = granshear::numeric::grid::log_grid(1e-3, 50.0, 4);
/// assert_eq!((g[0], g[3]), (1e-3, 50.0));
/// assert!((g[1] / (1e-3 * 50_000f64.cbrt()) - 1.0).abs() < 1e-14);
/// ```
pub fn log_grid(low: f64, high: f64, points: usize) -> Vec<f64> {
    let mut grid: Vec<f64> = uniform_grid(low.ln(), high.ln(), points).into_iter().map(f64::exp).collect();
    if let Some(first) = grid.first_mut() {
        *first = low;
    }
    if let Some(last) = grid.last_mut() {
        *last = high;
    }
    grid
}
