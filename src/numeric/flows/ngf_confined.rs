//! The nonlocal fluidity between walls: plane shear with gravity and the vertical chute,
//! whose stresses statics fixes, so that each is one linear two-point problem for g.
//!
//! # Why
//!
//! These are the flows where NGF says what the paper's model and μ(I) cannot: below the
//! yield depth of a gravity shear (μ < μs) the local fluidity is 0 and both local models stop
//! dead, while the nonlocal g creeps on, decaying over ξ(μ); in a chute the fluidity spreads
//! from the sheared wall layers into the plug. Neither has a closed form: ξ varies with μ
//! and is infinite at the yield point.
//!
//! # What (grain units D = g = ρp = 1; docs/ngf.md)
//!
//! Along y ∈ [0, L], with μ(y) = |τxy|/τyy and P(y) = τyy from the momentum balance:
//!
//! - gravity shear ([`Confined::gravity`]): y the depth below the upper plate, L = h,
//!   P = p + φy, μ = s/P; the wall condition ([`NgfWall`]) at both plates;
//! - vertical chute ([`Confined::chute`]): y the distance from the mid-plane, L = W, P = p,
//!   μ = φy/p; g′ = 0 at the mid-plane (symmetry), the wall condition at y = W;
//!
//! and g″ = (g − g_loc(μ, P))/ξ(μ)² with 1/ξ² = (μ2 − μs)|μ − μs|/(A²(μ2 − μ)), finite
//! everywhere, 0 at the yield point y_y where μ = μs. The shear rate is γ̇ = μ g and the
//! velocity relative to the far end V(y) − V(L) = ∫_y^L μ g dy.
//!
//! # How
//!
//! [`crate::numeric::bvp`]: finite volumes on a mesh with y_y (and any point a value is asked
//! at) as a node, each piece clustered at its ends over ξ at the walls, so that both
//! 1/ξ² and g_loc are smooth inside every cell half; the cell integrals of 1/ξ² and
//! g_loc/ξ² by 5-point Gauss–Legendre on each half; Richardson extrapolation over nested
//! meshes to 10⁻¹¹ relative, whose last difference is the error estimate. A derivative at a
//! node is the three-point formula of the (possibly unequal) neighbouring intervals,
//! second order. A value between nodes (a profile's grid) is the cubic Hermite interpolant
//! of V and V′ = −μg, fourth order, below the scheme's error.
//!
//! # How tested
//!
//! `tests/ngf.rs` holds every value against `tools/reference/ngf_confined.py` (mpmath: a
//! Chebyshev collocation and a superposition shooting at high precision, which agree to
//! 10⁻²⁵), the error estimates against the true errors, and the deep creep tail against
//! ξ(μ(y)).

use crate::analytic::mu_i::chute::Chute as LocalChute;
use crate::error::{check, Error, Range, Result};
use crate::model::ngf::{NgfParams, NgfWall};
use crate::numeric::bvp::{refine, solve, Boundary, Mesh, Solution, Source};

/// Relative tolerance of the Richardson extrapolants.
const TOLERANCE: f64 = 1e-11;

/// The statically determined stresses of a confined flow.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Stresses {
    /// Plane shear with gravity: P = p + φy, μ = s/P.
    Gravity { s: f64, p: f64, phi: f64 },
    /// Vertical chute: P = p, μ = φy/p.
    Chute { p: f64, phi: f64 },
}

impl Stresses {
    fn pressure(&self, y: f64) -> f64 {
        match *self {
            Stresses::Gravity { p, phi, .. } => p + phi * y,
            Stresses::Chute { p, .. } => p,
        }
    }

    fn friction(&self, y: f64) -> f64 {
        match *self {
            Stresses::Gravity { s, p, phi } => s / (p + phi * y),
            Stresses::Chute { p, phi } => phi * y / p,
        }
    }

    /// dμ/dy.
    fn friction_slope(&self, y: f64) -> f64 {
        match *self {
            Stresses::Gravity { s, p, phi } => -s * phi / ((p + phi * y) * (p + phi * y)),
            Stresses::Chute { p, phi } => phi / p,
        }
    }
}

/// A confined NGF flow: its parameters, stresses, extent and end conditions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Confined {
    params: NgfParams,
    stresses: Stresses,
    length: f64,
    ends: (Boundary, Boundary),
    yield_point: Option<f64>,
}

/// A value of the general path with its error estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solved {
    /// The extrapolated value.
    pub value: f64,
    /// |R_k − R_{k−1}| of the last two extrapolants (0 for a flow at rest, whose value is
    /// exact).
    pub error_estimate: f64,
    /// Nodes of the finest mesh (0 at rest).
    pub nodes: usize,
    /// Whether the extrapolation reached its tolerance, 10⁻¹¹ (else rounding stopped it
    /// short, and the estimate is the scatter beyond: [`refine`]).
    pub reached: bool,
}

impl Solved {
    fn exact(value: f64) -> Self {
        Solved { value, error_estimate: 0.0, nodes: 0, reached: true }
    }
}

fn boundary(wall: NgfWall) -> Boundary {
    match wall {
        NgfWall::Neumann => Boundary::Neumann,
        NgfWall::Dirichlet => Boundary::Dirichlet,
    }
}

/// 5-point Gauss–Legendre nodes and weights on [−1, 1].
const GAUSS: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.906_179_845_938_664, 0.236_926_885_056_189_08),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_08),
];

impl Source for Confined {
    fn cell(&self, a: f64, b: f64, g: f64) -> (f64, f64) {
        // The cell's two halves meet at its node; y_y is a node, so 1/ξ² and g_loc are
        // smooth on each half. The half-cells are split at their midpoint.
        let mid = 0.5 * (a + b);
        let split = match self.yield_point {
            Some(y) if y > a && y < b => y,
            _ => mid,
        };
        let (mut weight, mut forcing) = (0.0, 0.0);
        for (lo, hi) in [(a, split), (split, b)] {
            let (centre, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
            for (x, w) in GAUSS {
                let y = centre + half * x;
                let mu = self.stresses.friction(y);
                let inverse_xi2 = self.params.inverse_xi_squared_unchecked(mu);
                weight += w * half * inverse_xi2;
                forcing += w
                    * half
                    * inverse_xi2
                    * self.params.local_fluidity_unchecked(mu, self.stresses.pressure(y));
            }
        }
        (g * weight - forcing, weight)
    }
}

impl Confined {
    /// Plane shear with gravity between plates a depth `h` apart, under the shear stress `s`
    /// and the upper plate's pressure `p`: P(z) = p + φz, μ(z) = s/P(z), S/P < μ2.
    ///
    /// ```
    /// use granshear::{model::ngf::NgfParams, numeric::flows::ngf_confined::Confined};
    /// let flow = Confined::gravity(&NgfParams::default(), 20.0, 1.0, 2.0)?;
    /// let y = flow.yield_point().unwrap(); // (s/μs − p)/φ
    /// assert!((y - (1.0 / NgfParams::default().mu_s - 2.0) / 0.6).abs() < 1e-12);
    /// assert!(Confined::gravity(&NgfParams::default(), 20.0, 2.0, 2.0).is_err()); // S/P ≥ μ2
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn gravity(params: &NgfParams, h: f64, s: f64, p: f64) -> Result<Self> {
        params.validate()?;
        check("h", h, Range::open(0.0, f64::INFINITY), "")?;
        check("p", p, Range::open(0.0, f64::INFINITY), "the upper plate's pressure")?;
        check("s", s, Range::closed_open(0.0, params.mu_2 * p), "[0, mu_2 p): beyond, no stationary state")?;
        let stresses = Stresses::Gravity { s, p, phi: params.phi };
        let wall = boundary(params.ngf_wall);
        Confined::new(params, stresses, h, (wall, wall))
    }

    /// A vertical chute of half-width `half_width` under the wall-normal pressure `p`:
    /// μ(x) = φx/p, φW/p < μ2, the plug where μ < μs.
    ///
    /// ```
    /// use granshear::{model::ngf::NgfParams, numeric::flows::ngf_confined::Confined};
    /// let p = NgfParams::default();
    /// let chute = Confined::chute(&p, 10.0, 8.0)?;
    /// assert!((chute.yield_point().unwrap() - p.mu_s * 10.0 / p.phi).abs() < 1e-12);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn chute(params: &NgfParams, p: f64, half_width: f64) -> Result<Self> {
        params.validate()?;
        // The statics, hence the valid P and W, are μ(I)'s chute's: one set of checks.
        LocalChute::new(&params.local(), p, half_width)?;
        let stresses = Stresses::Chute { p, phi: params.phi };
        Confined::new(params, stresses, half_width, (Boundary::Neumann, boundary(params.ngf_wall)))
    }

    fn new(params: &NgfParams, stresses: Stresses, length: f64, ends: (Boundary, Boundary)) -> Result<Self> {
        // μ is monotone along y: the yield point is where it crosses μs, if inside.
        let (first, last) = (stresses.friction(0.0), stresses.friction(length));
        if !(first.is_finite() && last.is_finite()) {
            return Err(Error::Overflow { name: "p", detail: "the friction at a wall".to_string() });
        }
        let yield_point = match stresses {
            Stresses::Gravity { s, p, phi } => (s / params.mu_s - p) / phi,
            Stresses::Chute { p, phi } => params.mu_s * p / phi,
        };
        let crosses = (first - params.mu_s) * (last - params.mu_s) < 0.0;
        let yield_point = (crosses && yield_point > 0.0 && yield_point < length).then_some(yield_point);
        Ok(Confined { params: *params, stresses, length, ends, yield_point })
    }

    /// The yield point y_y (μ = μs) where it is inside (0, L).
    pub fn yield_point(&self) -> Option<f64> {
        self.yield_point
    }

    /// The extent L (h or W).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Whether μ ≤ μs everywhere: then g_loc = 0 and the only solution is g = 0 (at rest).
    pub fn at_rest(&self) -> bool {
        let mu_s = self.params.mu_s;
        self.stresses.friction(0.0) <= mu_s && self.stresses.friction(self.length) <= mu_s
    }

    /// ξ(μ(y)), infinite at the yield point.
    ///
    /// ```
    /// use granshear::{model::ngf::NgfParams, numeric::flows::ngf_confined::Confined};
    /// let flow = Confined::gravity(&NgfParams::default(), 20.0, 1.0, 2.0)?;
    /// assert!(flow.xi(flow.yield_point().unwrap()).is_infinite() && flow.xi(0.0).is_finite());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn xi(&self, y: f64) -> f64 {
        1.0 / self.params.inverse_xi_squared_unchecked(self.stresses.friction(y)).sqrt()
    }

    /// The mesh on [0, L] with `points` (sorted, inside) and y_y as nodes; each piece gets
    /// `per_piece` intervals clustered at its ends over the walls' ξ. Returns the nodes and
    /// the index of each of `points`.
    fn mesh(&self, points: &[f64], per_piece: usize) -> (Mesh, Vec<usize>) {
        let mut breaks: Vec<f64> = vec![0.0, self.length];
        breaks.extend(self.yield_point);
        breaks.extend(points.iter().copied().filter(|&y| y > 0.0 && y < self.length));
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        let layer = self.xi(0.0).min(self.xi(self.length)).min(self.length);
        let mut z = vec![0.0];
        for pair in breaks.windows(2) {
            let piece = Mesh::new(pair[0], pair[1], layer, per_piece + 1).z;
            z.extend_from_slice(&piece[1..]);
        }
        let index = points
            .iter()
            .map(|&y| match breaks.iter().position(|&b| b == y) {
                Some(k) => k * per_piece,
                None if y <= 0.0 => 0,
                None => z.len() - 1,
            })
            .collect();
        (Mesh { z }, index)
    }

    /// The fluidity on the mesh with `points` as nodes, for a level of `refine` (whose node
    /// counts 64·2^k + 1 become 16·2^k intervals a piece).
    fn solve(&self, points: &[f64], nodes: usize) -> Result<(Solution, Vec<usize>)> {
        let per_piece = ((nodes - 1) / 4).max(16);
        let (mesh, index) = self.mesh(points, per_piece);
        let guess = vec![0.0; mesh.z.len()];
        Ok((solve(self, &mesh, self.ends, &guess)?, index))
    }

    /// γ̇ = μ g at every node.
    fn rates(&self, solution: &Solution) -> Vec<f64> {
        solution.z.iter().zip(&solution.g).map(|(&y, &g)| self.stresses.friction(y) * g).collect()
    }

    /// g′ at node i: the three-point formula inside, the end condition or a one-sided
    /// three-point formula at an end.
    fn slope(&self, solution: &Solution, i: usize) -> f64 {
        let (z, g, n) = (&solution.z, &solution.g, solution.z.len());
        let one_sided = |i0: usize, i1: usize, i2: usize| {
            // Second-order derivative at z[i0] from z[i0], z[i1], z[i2] (Lagrange).
            let (d1, d2) = (z[i1] - z[i0], z[i2] - z[i0]);
            -g[i0] * (d1 + d2) / (d1 * d2) + g[i1] * d2 / (d1 * (d2 - d1)) - g[i2] * d1 / (d2 * (d2 - d1))
        };
        match i {
            0 if self.ends.0 == Boundary::Neumann => 0.0,
            0 => one_sided(0, 1, 2),
            i if i + 1 == n && self.ends.1 == Boundary::Neumann => 0.0,
            i if i + 1 == n => one_sided(n - 1, n - 2, n - 3),
            i => {
                let (left, right) = (z[i] - z[i - 1], z[i + 1] - z[i]);
                (left * left * g[i + 1] - right * right * g[i - 1] - (left * left - right * right) * g[i])
                    / (left * right * (left + right))
            }
        }
    }

    /// V(0) − V(L) = ∫₀ᴸ μ g dy: the upper plate's velocity over the lower's (gravity
    /// shear), V_plug − V_w (chute).
    ///
    /// ```
    /// use granshear::{model::ngf::NgfParams, numeric::flows::ngf_confined::Confined};
    /// let flow = Confined::gravity(&NgfParams::default(), 20.0, 1.0, 2.0)?;
    /// let drop = flow.velocity_drop()?;
    /// assert!(drop.value > 0.0 && drop.error_estimate <= 1e-9 * drop.value);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn velocity_drop(&self) -> Result<Solved> {
        if self.at_rest() {
            return Ok(Solved::exact(0.0));
        }
        self.refined(&[], |solution, _| Ok(vec![self.integral(solution)]))
    }

    /// ∫ μ g over the whole mesh (trapezoid).
    fn integral(&self, solution: &Solution) -> f64 {
        solution.trapezoid(&solution.g, |y| self.stresses.friction(y))
    }

    /// The local decay length of the shear rate, −γ̇/γ̇′ at y (γ̇′ = μ′g + μg′): ξ(μ(y)) deep
    /// in a creeping zone.
    ///
    /// ```
    /// use granshear::{model::ngf::NgfParams, numeric::flows::ngf_confined::Confined};
    /// let flow = Confined::gravity(&NgfParams::default(), 60.0, 1.0, 2.0)?;
    /// let deep = flow.yield_point().unwrap() + 20.0;
    /// let length = flow.decay_length(deep)?.value;
    /// // γ̇ = μg: 1/ℓ ≈ 1/ξ + φ/P, up to the slow variation of ξ.
    /// let rate = 1.0 / flow.xi(deep) + 0.6 / (2.0 + 0.6 * deep);
    /// assert!((length * rate - 1.0).abs() < 0.01);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn decay_length(&self, y: f64) -> Result<Solved> {
        check("y", y, Range::closed(0.0, self.length), "")?;
        if self.at_rest() {
            return Err(Error::NoSolution(
                "the layer is at rest (μ ≤ μs throughout): no shear rate decays".into(),
            ));
        }
        self.refined(&[y], |solution, index| {
            let i = index[0];
            let (yi, g) = (solution.z[i], solution.g[i]);
            let rate = self.stresses.friction(yi) * g;
            let slope =
                self.stresses.friction_slope(yi) * g + self.stresses.friction(yi) * self.slope(solution, i);
            // g = 0 exactly at a Dirichlet wall, where the length is 0; elsewhere a g below
            // the normal doubles has lost its digits (the tail decays as e^(−y/ξ)).
            let wall = (i == 0 && self.ends.0 == Boundary::Dirichlet)
                || (i + 1 == solution.z.len() && self.ends.1 == Boundary::Dirichlet);
            if wall && slope != 0.0 {
                return Ok(vec![-rate / slope]);
            }
            if g.abs() < f64::MIN_POSITIVE || slope == 0.0 {
                return Err(Error::InvalidInput {
                    name: "z",
                    reason: format!(
                        "the shear rate at y = {y} underflows a double (the creep tail decays as e^(-y/xi)); \
                         its decay length there is not computable"
                    ),
                });
            }
            Ok(vec![-rate / slope])
        })
    }

    /// V(y) − V(L) = ∫_y^L μ g at each of `ys` (a profile), with one absolute error
    /// estimate for all: the largest, and at least 10⁻¹¹ of V(0) − V(L), the floor the
    /// extrapolation stopped at.
    pub fn velocities(&self, ys: &[f64]) -> Result<(Vec<f64>, f64)> {
        if self.at_rest() {
            return Ok((vec![0.0; ys.len()], 0.0));
        }
        // Values near the far end tend to 0: the floor is relative to the largest, V(0) − V(L),
        // which one moderate mesh gives well enough for a floor (a second extrapolation
        // would double the work).
        let scale = self.integral(&self.solve(&[], 1025)?.0);
        let refined = refine(
            |nodes| {
                let (solution, _) = self.solve(&[], nodes)?;
                Ok(self.interpolated(&solution, ys))
            },
            TOLERANCE,
            TOLERANCE * scale,
        )?;
        // Converged to the floor at least: a value near the far end is no better than that.
        let error = refined.error_estimates.iter().fold(TOLERANCE * scale, |m, e| m.max(*e));
        Ok((refined.values, error))
    }

    /// ∫_y^L μ g at each of `ys` by the cubic Hermite interpolant of the nodal values.
    fn interpolated(&self, solution: &Solution, ys: &[f64]) -> Vec<f64> {
        solution.integral_to_end_at(&self.rates(solution), ys)
    }

    /// The width d from the end y = L within which the velocity difference reaches
    /// `fraction` of V(0) − V(L): ∫_{L−d}^L μ g = fraction ∫₀ᴸ μ g (the chute's wall layer).
    ///
    /// ```
    /// use granshear::{model::ngf::NgfParams, numeric::flows::ngf_confined::Confined};
    /// let chute = Confined::chute(&NgfParams::default(), 10.0, 8.0)?;
    /// let d = chute.layer_width(0.99)?.value;
    /// assert!(d > 8.0 - chute.yield_point().unwrap() && d < 8.0); // creeps into the plug
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn layer_width(&self, fraction: f64) -> Result<Solved> {
        check("fraction", fraction, Range::open(0.0, 1.0), "")?;
        if self.at_rest() {
            return Ok(Solved::exact(0.0));
        }
        // A first guess d₀ from one moderate mesh, made a node; then each level corrects it
        // by a second-order Newton step on F(d) = ∫_{L−d}^L μ g, F′ = μg(L − d).
        let (solution, _) = self.solve(&[], 4097)?;
        let rates = self.rates(&solution);
        let to_end = solution.trapezoid_to_end(&rates);
        let target = fraction * to_end[0];
        let i = to_end.iter().rposition(|&v| v >= target).unwrap_or(0);
        let guess = if i + 1 < to_end.len() && to_end[i] > to_end[i + 1] {
            let t = (to_end[i] - target) / (to_end[i] - to_end[i + 1]);
            solution.z[i] + t * (solution.z[i + 1] - solution.z[i])
        } else {
            solution.z[i]
        };
        // Snap to the yield point when next to it, not to make a sliver of a piece.
        let point = match self.yield_point {
            Some(y) if (guess - y).abs() <= 1e-6 * self.length => y,
            _ => guess,
        };
        self.refined(&[point], |solution, index| {
            let rates = self.rates(solution);
            let to_end = solution.trapezoid_to_end(&rates);
            let k = index[0];
            let residual = fraction * to_end[0] - to_end[k];
            // F′(d) = μg(L − d), F″(d) = −(μg)′(L − d).
            let (first, second) = (rates[k], -self.rate_slope(solution, k));
            if first <= 0.0 {
                return Err(Error::NoConvergence {
                    method: "the NGF wall layer's width",
                    detail: "the shear rate vanishes where the layer's edge was guessed".to_string(),
                });
            }
            let step = residual / first;
            let step = residual / (first + 0.5 * second * step);
            Ok(vec![self.length - point + step])
        })
    }

    /// (μg)′ at node k.
    fn rate_slope(&self, solution: &Solution, k: usize) -> f64 {
        let y = solution.z[k];
        self.stresses.friction_slope(y) * solution.g[k] + self.stresses.friction(y) * self.slope(solution, k)
    }

    /// Richardson over nested meshes with `points` as nodes.
    fn refined(
        &self,
        points: &[f64],
        values: impl Fn(&Solution, &[usize]) -> Result<Vec<f64>>,
    ) -> Result<Solved> {
        let refined = refine(
            |nodes| {
                let (solution, index) = self.solve(points, nodes)?;
                values(&solution, &index)
            },
            TOLERANCE,
            0.0,
        )?;
        Ok(Solved {
            value: refined.values[0],
            error_estimate: refined.error_estimates[0],
            nodes: refined.nodes,
            reached: refined.reached,
        })
    }
}
