//! Two-point boundary-value problems g″ = S(z, g) on [z₀, z₁] by finite volumes on a mesh
//! clustered at both ends, Newton's method on the tridiagonal system, and Richardson
//! extrapolation over nested meshes with an error estimate.
//!
//! # Why
//!
//! The fluidity of the nonlocal rheology (`crate::model::ngf`) solves
//! ξ² g″ = g − g_loc with boundary layers of width ξ at both ends. Shooting grows like
//! e^{(z₁−z₀)/ξ} and fails for a layer thousands of ξ deep; a three-point scheme is stable
//! for any ratio, costs O(N), and its mesh can resolve the layers.
//!
//! # What
//!
//! - [`Mesh`]: z = z₀ + L m(s), s uniform in [0, 1], with
//!   m(s) = (εs + s/2 − sin(2πs)/(4π))/(ε + 1/2), ε = ℓ/L for a layer width ℓ: spacing
//!   about ℓ/N·4 at the ends, 2L/N in the middle; ε ≥ 1 is nearly uniform.
//! - [`solve`]: node-centred finite volumes. Node i owns the cell between the midpoints of
//!   its two intervals; the flux differences (g_{i+1} − g_i)/Δ_{i+½} − (g_i − g_{i−1})/Δ_{i−½}
//!   equal the cell integral of S, which the problem gives ([`Source::cell`]) with g held at
//!   its nodal value, so that a source with an integrable singularity at an end (√z, 1/√z)
//!   is integrated exactly in z. The error is O(N⁻²). g′ = 0 (a zero-flux half cell) or
//!   g = 0 at each end ([`Boundary`]).
//! - [`refine`]: a list of values computed from the solution on N = 2^k·n₀ + 1 nodes,
//!   extrapolated R_k = (4q_k − q_{k−1})/3, until successive extrapolants agree to the
//!   tolerance; the error estimate is |R_k − R_{k−1}| (an overestimate once R converges
//!   faster than q).
//!
//! # How tested
//!
//! The doctests below (a problem with a polynomial solution) and `tests/ngf.rs`, which holds
//! the solver against the closed form of the NGF incline, h/ξ from 10⁻³ to 10⁶, and checks
//! that each error estimate bounds the true error.

use crate::error::{Error, Result};

/// The condition at one end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Boundary {
    /// g′ = 0 (zero flux).
    Neumann,
    /// g = 0.
    Dirichlet,
}

/// The right-hand side S(z, g) of g″ = S, integrated over a cell.
pub trait Source {
    /// (∫_a^b S(z, g) dz, ∂/∂g of it) with g held at the node's value; a < b.
    fn cell(&self, a: f64, b: f64, g: f64) -> (f64, f64);
}

/// A mesh on [z₀, z₁] clustered at both ends.
///
/// ```
/// use granshear::numeric::bvp::Mesh;
/// let mesh = Mesh::new(0.0, 100.0, 0.01, 65);
/// assert_eq!((mesh.z[0], mesh.z[64]), (0.0, 100.0));
/// assert!(mesh.z[1] < 0.01 && mesh.z[33] - mesh.z[32] > 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// The nodes, increasing, both ends exact.
    pub z: Vec<f64>,
}

impl Mesh {
    /// `nodes` (≥ 3) nodes on [z0, z1] resolving end layers of width `layer`.
    pub fn new(z0: f64, z1: f64, layer: f64, nodes: usize) -> Self {
        let length = z1 - z0;
        let eps = (layer / length).min(1e3);
        let last = (nodes - 1) as f64;
        let map = |s: f64| {
            (eps * s + 0.5 * s - (2.0 * std::f64::consts::PI * s).sin() / (4.0 * std::f64::consts::PI))
                / (eps + 0.5)
        };
        let z = (0..nodes)
            .map(|i| match i {
                0 => z0,
                i if i + 1 == nodes => z1,
                i => z0 + length * map(i as f64 / last),
            })
            .collect();
        Mesh { z }
    }
}

/// The solution on one mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The nodes.
    pub z: Vec<f64>,
    /// g at each node.
    pub g: Vec<f64>,
    /// Newton iterations taken (1 for a linear source).
    pub iterations: usize,
}

impl Solution {
    /// ∫_{z_i}^{z_last} g dz at every node, by the trapezoid rule from the last node.
    ///
    /// ```
    /// use granshear::numeric::bvp::Solution;
    /// let s = Solution { z: vec![0.0, 1.0, 2.0], g: vec![1.0, 1.0, 1.0], iterations: 1 };
    /// assert_eq!(s.integral_to_end(), vec![2.0, 1.0, 0.0]);
    /// ```
    pub fn integral_to_end(&self) -> Vec<f64> {
        self.trapezoid_to_end(&self.g)
    }

    /// ∫_{z_i}^{z_last} w dz at every node for values w at the nodes, by the trapezoid rule.
    ///
    /// ```
    /// use granshear::numeric::bvp::Solution;
    /// let s = Solution { z: vec![0.0, 1.0, 2.0], g: vec![0.0; 3], iterations: 1 };
    /// assert_eq!(s.trapezoid_to_end(&[2.0, 2.0, 0.0]), vec![3.0, 1.0, 0.0]);
    /// ```
    pub fn trapezoid_to_end(&self, w: &[f64]) -> Vec<f64> {
        let n = self.z.len();
        let mut out = vec![0.0; n];
        for i in (0..n - 1).rev() {
            out[i] = out[i + 1] + 0.5 * (w[i] + w[i + 1]) * (self.z[i + 1] - self.z[i]);
        }
        out
    }

    /// ∫_y^{z_last} w dz at each of `ys`, for values w at the nodes: the cubic Hermite
    /// interpolant of the nodal trapezoid integrals and their slopes −w (fourth order between
    /// nodes, below the trapezoid's second).
    ///
    /// ```
    /// use granshear::numeric::bvp::Solution;
    /// let s = Solution { z: vec![0.0, 1.0, 2.0], g: vec![0.0; 3], iterations: 1 };
    /// let v = s.integral_to_end_at(&[1.0, 1.0, 1.0], &[0.0, 0.5, 2.0]);
    /// assert_eq!(v, vec![2.0, 1.5, 0.0]);
    /// ```
    pub fn integral_to_end_at(&self, w: &[f64], ys: &[f64]) -> Vec<f64> {
        let to_end = self.trapezoid_to_end(w);
        let z = &self.z;
        ys.iter()
            .map(|&y| {
                let i = z.partition_point(|&node| node <= y).clamp(1, z.len() - 1) - 1;
                let (a, b) = (z[i], z[i + 1]);
                let (h, t) = (b - a, ((y - a) / (b - a)).clamp(0.0, 1.0));
                let (v0, v1, d0, d1) = (to_end[i], to_end[i + 1], -w[i] * h, -w[i + 1] * h);
                let (t2, t3) = (t * t, t * t * t);
                v0 * (2.0 * t3 - 3.0 * t2 + 1.0)
                    + d0 * (t3 - 2.0 * t2 + t)
                    + v1 * (3.0 * t2 - 2.0 * t3)
                    + d1 * (t3 - t2)
            })
            .collect()
    }

    /// ∫ f(z_i) w_i over the nodes by the trapezoid rule, for values w at the nodes.
    pub fn trapezoid(&self, w: &[f64], f: impl Fn(f64) -> f64) -> f64 {
        (0..self.z.len() - 1)
            .map(|i| 0.5 * (f(self.z[i]) * w[i] + f(self.z[i + 1]) * w[i + 1]) * (self.z[i + 1] - self.z[i]))
            .sum()
    }
}

/// Newton iterations allowed before [`solve`] gives up.
const MAX_NEWTON: usize = 60;

/// Solves g″ = S(z, g) on `mesh` with the end conditions `ends`, by Newton's method from
/// `guess` (the nodal values), each step one tridiagonal solve.
///
/// ```
/// use granshear::numeric::bvp::{solve, Boundary, Mesh, Source};
/// // g″ = −2 on [0, 1], g′(0) = 0, g(1) = 0: g = 1 − z².
/// struct Constant;
/// impl Source for Constant {
///     fn cell(&self, a: f64, b: f64, _g: f64) -> (f64, f64) { (-2.0 * (b - a), 0.0) }
/// }
/// let mesh = Mesh::new(0.0, 1.0, 1.0, 33);
/// let s = solve(&Constant, &mesh, (Boundary::Neumann, Boundary::Dirichlet), &vec![0.0; 33])?;
/// assert!((s.g[0] - 1.0).abs() < 1e-3);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn solve(
    source: &impl Source,
    mesh: &Mesh,
    ends: (Boundary, Boundary),
    guess: &[f64],
) -> Result<Solution> {
    let mut g = guess.to_vec();
    let mut system = assemble(source, &mesh.z, ends, &g);
    let mut previous_size = f64::INFINITY;
    for iteration in 1..=MAX_NEWTON {
        let step = thomas(&system.lower, &system.diag, &system.upper, &system.rhs)?;
        let scale = g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let size = step.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // Damped Newton: halve the step until the residual falls (a nonlinear source far
        // from its solution can overshoot into g < 0).
        let norm = system.residual_norm();
        let mut fraction = 1.0;
        loop {
            let trial: Vec<f64> = g.iter().zip(&step).map(|(gi, si)| gi + fraction * si).collect();
            let next = assemble(source, &mesh.z, ends, &trial);
            if next.residual_norm() < norm || fraction < 1e-3 || size <= 1e-8 * scale {
                g = trial;
                system = next;
                break;
            }
            fraction *= 0.5;
        }
        // Converged: a step at the rounding level, or a small step that no longer shrinks
        // (the rounding floor of the residual, which grows with the mesh's conditioning).
        let plateau = size <= 1e-9 * scale && size >= 0.5 * previous_size;
        if size <= 1e-14 * scale.max(size) || plateau || (scale == 0.0 && size == 0.0) {
            return Ok(Solution { z: mesh.z.clone(), g, iterations: iteration });
        }
        previous_size = size;
    }
    Err(Error::NoConvergence {
        method: "the fluidity's boundary-value problem (Newton)",
        detail: format!("no converged fluidity after {MAX_NEWTON} Newton steps"),
    })
}

/// The residual F(g) (as `rhs` = −F) and its tridiagonal Jacobian.
struct System {
    lower: Vec<f64>,
    diag: Vec<f64>,
    upper: Vec<f64>,
    rhs: Vec<f64>,
}

impl System {
    fn residual_norm(&self) -> f64 {
        self.rhs.iter().map(|r| r * r).sum::<f64>().sqrt()
    }
}

fn assemble(source: &impl Source, z: &[f64], ends: (Boundary, Boundary), g: &[f64]) -> System {
    let n = z.len();
    let (mut lower, mut diag, mut upper, mut rhs) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        let a = if i == 0 { z[0] } else { 0.5 * (z[i - 1] + z[i]) };
        let b = if i + 1 == n { z[n - 1] } else { 0.5 * (z[i] + z[i + 1]) };
        let (integral, slope) = source.cell(a, b, g[i]);
        // F_i = flux_right − flux_left − ∫S; Jacobian row (lower, diag, upper).
        let (mut f, mut d) = (-integral, -slope);
        if i + 1 < n {
            let w = 1.0 / (z[i + 1] - z[i]);
            f += w * (g[i + 1] - g[i]);
            d -= w;
            upper[i] = w;
        }
        if i > 0 {
            let w = 1.0 / (z[i] - z[i - 1]);
            f -= w * (g[i] - g[i - 1]);
            d -= w;
            lower[i] = w;
        }
        let dirichlet =
            (i == 0 && ends.0 == Boundary::Dirichlet) || (i + 1 == n && ends.1 == Boundary::Dirichlet);
        if dirichlet {
            (f, d, lower[i], upper[i]) = (g[i], 1.0, 0.0, 0.0);
        }
        diag[i] = d;
        rhs[i] = -f;
    }
    System { lower, diag, upper, rhs }
}

/// Thomas' algorithm for a tridiagonal system (diagonally dominant here: no pivoting).
fn thomas(lower: &[f64], diag: &[f64], upper: &[f64], rhs: &[f64]) -> Result<Vec<f64>> {
    let n = diag.len();
    let (mut c, mut d) = (vec![0.0; n], vec![0.0; n]);
    let singular = || Error::NoConvergence {
        method: "the fluidity's boundary-value problem",
        detail: "its linear system is singular".to_string(),
    };
    let mut denominator = diag[0];
    if denominator == 0.0 || !denominator.is_finite() {
        return Err(singular());
    }
    c[0] = upper[0] / denominator;
    d[0] = rhs[0] / denominator;
    for i in 1..n {
        denominator = diag[i] - lower[i] * c[i - 1];
        if denominator == 0.0 || !denominator.is_finite() {
            return Err(singular());
        }
        c[i] = upper[i] / denominator;
        d[i] = (rhs[i] - lower[i] * d[i - 1]) / denominator;
    }
    for i in (0..n - 1).rev() {
        d[i] -= c[i] * d[i + 1];
    }
    Ok(d)
}

/// Values extrapolated over nested meshes, with what they cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Refined {
    /// The extrapolated values.
    pub values: Vec<f64>,
    /// The error estimate of each value (see [`refine`]).
    pub error_estimates: Vec<f64>,
    /// Nodes of the finest mesh the values come from.
    pub nodes: usize,
    /// Whether every value reached the tolerance; if not, rounding stopped the extrapolants
    /// short of it, and the estimates are the scatter of those that followed.
    pub reached: bool,
}

/// Coarsest mesh: 2⁶ intervals.
const FIRST_INTERVALS: usize = 64;
/// Finest mesh: 2²¹ intervals.
const LAST_INTERVALS: usize = 1 << 21;
/// Levels without a better extrapolant after which the rounding floor is taken as reached.
const STALLED_LEVELS: usize = 3;
/// The largest relative estimate a stalled extrapolation may still return.
const STALLED_ACCEPTABLE: f64 = 1e-8;

/// Computes `values(nodes)` on N = 64·2^k + 1 nodes, k = 0, 1, …, extrapolates
/// R_k = (4q_k − q_{k−1})/3, and stops when every |R_k − R_{k−1}| ≤ `tolerance`·|R_k|
/// (or ≤ `floor`). Each error estimate is |R_k − R_{k−1}| plus N·ε|R_k|, the rounding of the
/// finest mesh's solve.
///
/// Where rounding stops the extrapolants short of the tolerance (a derivative from tiny
/// intervals, say), the differences stop shrinking: after three levels without a better one
/// the best level's values are returned with `reached = false` and, as each estimate, the
/// largest of its own difference and its distance to every later extrapolant, if that is
/// within 10⁻⁸ relative. Otherwise, and if 2²¹ intervals do not reach the tolerance,
/// [`Error::NoConvergence`].
///
/// ```
/// use granshear::numeric::bvp::refine;
/// // q(N) = 1 + 1/N² + 1/N⁴: extrapolation removes the N⁻² term.
/// let r = refine(|n| Ok(vec![1.0 + 1.0 / (n * n) as f64 + 1.0 / (n as f64).powi(4)]), 1e-12, 0.0)?;
/// assert!((r.values[0] - 1.0).abs() <= r.error_estimates[0].max(1e-15) && r.reached);
/// // Noise of 1e-10 a level: the tolerance 1e-12 is out of reach, the estimate says so.
/// let noisy = |n: usize| Ok(vec![1.0 + 1.0 / (n * n) as f64 + 1e-10 * ((n as f64).sqrt().sin())]);
/// let r = refine(noisy, 1e-12, 0.0)?;
/// assert!(!r.reached && (r.values[0] - 1.0).abs() <= r.error_estimates[0] && r.error_estimates[0] < 1e-8);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn refine(values: impl Fn(usize) -> Result<Vec<f64>>, tolerance: f64, floor: f64) -> Result<Refined> {
    let mut intervals = FIRST_INTERVALS;
    let mut coarse = values(intervals + 1)?;
    let mut previous: Option<Vec<f64>> = None;
    // The level whose worst relative difference was smallest, and the levels after it.
    let mut best: Option<(f64, Refined)> = None;
    let mut since_best: Vec<Vec<f64>> = Vec::new();
    while intervals < LAST_INTERVALS {
        intervals *= 2;
        let fine = values(intervals + 1)?;
        let extrapolated: Vec<f64> = fine.iter().zip(&coarse).map(|(f, c)| (4.0 * f - c) / 3.0).collect();
        if let Some(prev) = &previous {
            let estimates: Vec<f64> = extrapolated.iter().zip(prev).map(|(r, p)| (r - p).abs()).collect();
            let done =
                extrapolated.iter().zip(&estimates).all(|(r, e)| *e <= tolerance * r.abs() || *e <= floor);
            // Reported with the rounding of the finest solve (about N·ε relative), which
            // the difference alone can undercut by chance.
            let rounding = (intervals + 1) as f64 * f64::EPSILON;
            let reported: Vec<f64> =
                estimates.iter().zip(&extrapolated).map(|(e, r)| e + rounding * r.abs()).collect();
            let level = Refined {
                values: extrapolated.clone(),
                error_estimates: reported,
                nodes: intervals + 1,
                reached: done,
            };
            if done {
                return Ok(level);
            }
            let worst = extrapolated
                .iter()
                .zip(&estimates)
                .map(|(r, e)| if *e <= floor { 0.0 } else { e / r.abs() })
                .fold(0.0f64, f64::max);
            match best.take() {
                Some((least, kept)) if worst >= least => {
                    since_best.push(extrapolated.clone());
                    if since_best.len() >= STALLED_LEVELS {
                        return stalled(kept, &since_best);
                    }
                    best = Some((least, kept));
                }
                _ => {
                    best = Some((worst, level));
                    since_best.clear();
                }
            }
        }
        previous = Some(extrapolated);
        coarse = fine;
    }
    Err(not_converged(tolerance))
}

/// The best level of a stalled extrapolation, its estimates widened to the later scatter.
fn stalled(mut best: Refined, later: &[Vec<f64>]) -> Result<Refined> {
    for (k, estimate) in best.error_estimates.iter_mut().enumerate() {
        let value = best.values[k];
        *estimate = later.iter().fold(*estimate, |m, values| m.max((values[k] - value).abs()));
        if *estimate > STALLED_ACCEPTABLE * value.abs() {
            return Err(not_converged(STALLED_ACCEPTABLE));
        }
    }
    Ok(best)
}

fn not_converged(tolerance: f64) -> Error {
    Error::NoConvergence {
        method: "the nonlocal fluidity's profile",
        detail: format!(
            "it did not settle to {tolerance:e} relative on meshes up to {} nodes",
            LAST_INTERVALS + 1
        ),
    }
}
