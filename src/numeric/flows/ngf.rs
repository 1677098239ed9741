//! The nonlocal fluidity's boundary-value problems solved on the general path
//! ([`crate::numeric::bvp`]): the rough incline in the steady form (beside its closed form,
//! [`crate::analytic::ngf::incline`]) and in the dynamic form, which has no closed form.
//!
//! # What
//!
//! On the incline (μ = tanθ, P = φ cosθ z, g_loc = c√z, ξ constant; docs/ngf.md):
//!
//! - steady: g″ = (g − c√z)/ξ², cell integral [g(b − a) − ⅔c(b^{3/2} − a^{3/2})]/ξ²;
//! - dynamic (steady state of Henann & Kamrin's form with the Kamrin–Koval ξ):
//!   g″ = (g²/(c√z) − g)/ξ², cell integral [2g²(√b − √a)/c − g(b − a)]/ξ², exact in the
//!   1/√z weight at the surface;
//!
//! with g′(0) = 0 and g(h) = 0, then V(z) = μ ∫_z^h g and Q = φ μ ∫₀ʰ z g dz (by parts).
//! Each value comes from [`refine`] with its error estimate. The dynamic form flows only for
//! h > h_stop = (π/2) ξ: below, its only steady state is g = 0 (V = 0 exactly).
//!
//! # How tested
//!
//! `tests/ngf.rs`: the steady solve against the closed form and mpmath (error within its
//! estimate), the dynamic one against an mpmath BVP and its onset at h_stop.

use crate::analytic::ngf::incline::Incline;
use crate::error::{Error, Result};
use crate::numeric::bvp::{refine, solve, Boundary, Mesh, Refined, Solution, Source};

/// Relative tolerance of the Richardson extrapolants.
const TOLERANCE: f64 = 1e-11;
/// The dynamic form's: its Newton solves stop at a rounding floor that grows with the mesh.
const DYNAMIC_TOLERANCE: f64 = 1e-9;

/// The steady incline source (g − c√z)/ξ².
struct Steady {
    c: f64,
    inverse_xi2: f64,
}

impl Source for Steady {
    fn cell(&self, a: f64, b: f64, g: f64) -> (f64, f64) {
        let root_integral = 2.0 / 3.0 * (b * b.sqrt() - a * a.sqrt());
        ((g * (b - a) - self.c * root_integral) * self.inverse_xi2, (b - a) * self.inverse_xi2)
    }
}

/// The dynamic form's steady source (g²/(c√z) − g)/ξ².
struct Dynamic {
    c: f64,
    inverse_xi2: f64,
}

impl Source for Dynamic {
    fn cell(&self, a: f64, b: f64, g: f64) -> (f64, f64) {
        let weight = 2.0 * (b.sqrt() - a.sqrt()) / self.c; // ∫ dz/(c√z)
        ((g * g * weight - g * (b - a)) * self.inverse_xi2, (2.0 * g * weight - (b - a)) * self.inverse_xi2)
    }
}

/// What the general path gives on the incline: V(0), Q and V(z) if asked, each with its
/// error estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct InclineSolution {
    /// V(0) (√(gD)).
    pub surface_velocity: f64,
    /// Q (D√(gD)).
    pub flux: f64,
    /// V(z) where asked.
    pub velocity: Option<f64>,
    /// Error estimates of the three, in order (V(z)'s last, if asked).
    pub error_estimates: Vec<f64>,
    /// Nodes of the finest mesh.
    pub nodes: usize,
    /// Whether the layer is at rest (the dynamic form at h ≤ h_stop).
    pub at_rest: bool,
}

/// The mesh on [0, h], with z as a node where it is inside (each part clustered at its ends,
/// so that meshes stay nested as N doubles).
fn mesh(h: f64, xi: f64, depth: Option<f64>, nodes: usize) -> Mesh {
    match depth {
        Some(z) if z > 0.0 && z < h => {
            let half = (nodes - 1) / 2 + 1;
            let mut upper = Mesh::new(0.0, z, xi, half).z;
            upper.pop();
            upper.extend(Mesh::new(z, h, xi, half).z);
            Mesh { z: upper }
        }
        _ => Mesh::new(0.0, h, xi, nodes),
    }
}

/// V(0), Q and V(z) of one solution.
fn values(flow: &Incline, solution: &Solution, depth: Option<f64>) -> Vec<f64> {
    let mu = flow.theta().tan();
    let to_end = solution.integral_to_end();
    let flux = flow.params().phi * mu * solution.trapezoid(&solution.g, |z| z);
    let mut out = vec![mu * to_end[0], flux];
    if let Some(z) = depth {
        let at = solution.z.iter().position(|&node| node == z).unwrap_or(solution.z.len() - 1);
        out.push(if z >= flow.h() { 0.0 } else { mu * to_end[at] });
    }
    out
}

/// The steady form on the incline by the general solver.
///
/// ```
/// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams, numeric::flows::ngf};
/// let flow = Incline::new(&NgfParams::default(), 25f64.to_radians(), 20.0)?;
/// let solved = ngf::steady_incline(&flow, None)?;
/// let err = (solved.surface_velocity - flow.surface_velocity()).abs();
/// assert!(err <= solved.error_estimates[0].max(1e-12 * flow.surface_velocity()));
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn steady_incline(flow: &Incline, depth: Option<f64>) -> Result<InclineSolution> {
    let source = Steady { c: flow.local_coefficient(), inverse_xi2: 1.0 / (flow.xi() * flow.xi()) };
    let refined = refine(
        |nodes| {
            let mesh = mesh(flow.h(), flow.xi(), depth, nodes);
            let guess = vec![0.0; mesh.z.len()];
            let solution = solve(&source, &mesh, (Boundary::Neumann, Boundary::Dirichlet), &guess)?;
            Ok(values(flow, &solution, depth))
        },
        TOLERANCE,
        0.0,
    )?;
    Ok(finish(refined, depth.is_some(), false))
}

fn finish(refined: Refined, with_depth: bool, at_rest: bool) -> InclineSolution {
    InclineSolution {
        surface_velocity: refined.values[0],
        flux: refined.values[1],
        velocity: if with_depth { Some(refined.values[2]) } else { None },
        error_estimates: refined.error_estimates,
        nodes: refined.nodes,
        at_rest,
    }
}

/// h_stop = (π/2) ξ(tanθ): the thickness below which the dynamic form's static state g = 0
/// is stable on the incline (docs/MODEL.md, "NGF: h_stop").
///
/// ```
/// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams, numeric::flows::ngf};
/// let flow = Incline::new(&NgfParams::default(), 25f64.to_radians(), 1.0)?;
/// assert_eq!(ngf::h_stop(&flow), std::f64::consts::FRAC_PI_2 * flow.xi());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn h_stop(flow: &Incline) -> f64 {
    std::f64::consts::FRAC_PI_2 * flow.xi()
}

/// V(z) of the dynamic form's flowing state at every depth of `depths` from one solve per
/// mesh (not one per depth), with one absolute error estimate for all (at least 10⁻⁹ of
/// V(0), the floor the extrapolation stops at); zeros and `true` at rest (h ≤ h_stop).
///
/// ```
/// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams, numeric::flows::ngf};
/// let flow = Incline::new(&NgfParams::default(), 25f64.to_radians(), 30.0)?;
/// let (v, error, at_rest) = ngf::dynamic_incline_profile(&flow, &[0.0, 10.0, 30.0])?;
/// let one = ngf::dynamic_incline(&flow, Some(10.0))?.velocity.unwrap();
/// assert!(!at_rest && (v[1] - one).abs() <= 2.0 * error && v[2] == 0.0);
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn dynamic_incline_profile(flow: &Incline, depths: &[f64]) -> Result<(Vec<f64>, f64, bool)> {
    let surface = dynamic_incline(flow, None)?;
    if surface.at_rest {
        return Ok((vec![0.0; depths.len()], 0.0, true));
    }
    let c = flow.local_coefficient();
    let source = Dynamic { c, inverse_xi2: 1.0 / (flow.xi() * flow.xi()) };
    let steady = Steady { c, inverse_xi2: source.inverse_xi2 };
    let (h, mu) = (flow.h(), flow.theta().tan());
    let ends = (Boundary::Neumann, Boundary::Dirichlet);
    let floor = DYNAMIC_TOLERANCE * surface.surface_velocity;
    let refined = refine(
        |nodes| {
            let mesh = mesh(h, flow.xi(), None, nodes);
            let guess = solve(&steady, &mesh, ends, &vec![0.0; mesh.z.len()])?.g;
            let solution = solve(&source, &mesh, ends, &guess)?;
            let rates: Vec<f64> = solution.g.iter().map(|g| mu * g).collect();
            Ok(solution.integral_to_end_at(&rates, depths))
        },
        DYNAMIC_TOLERANCE,
        floor,
    )?;
    let error = refined.error_estimates.iter().fold(floor, |m, e| m.max(*e));
    Ok((refined.values, error, false))
}

/// The dynamic form's steady state on the incline: at rest (V = 0 exactly, `at_rest`) for
/// h ≤ h_stop, else the flowing branch by Newton from g = g_loc(1 − z/h).
///
/// ```
/// use granshear::{analytic::ngf::incline::Incline, model::ngf::NgfParams, numeric::flows::ngf};
/// let p = NgfParams::default();
/// let thin = Incline::new(&p, 25f64.to_radians(), 1.0)?;
/// assert!(ngf::h_stop(&thin) > 1.0);
/// let rest = ngf::dynamic_incline(&thin, None)?;
/// assert!(rest.at_rest && rest.surface_velocity == 0.0);
/// let thick = Incline::new(&p, 25f64.to_radians(), 30.0)?;
/// let flowing = ngf::dynamic_incline(&thick, None)?;
/// assert!(flowing.surface_velocity > 0.0 && flowing.surface_velocity < thick.bagnold_surface_velocity());
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn dynamic_incline(flow: &Incline, depth: Option<f64>) -> Result<InclineSolution> {
    if flow.h() <= h_stop(flow) {
        let n = if depth.is_some() { 3 } else { 2 };
        return Ok(InclineSolution {
            surface_velocity: 0.0,
            flux: 0.0,
            velocity: depth.map(|_| 0.0),
            error_estimates: vec![0.0; n],
            nodes: 0,
            at_rest: true,
        });
    }
    let c = flow.local_coefficient();
    let source = Dynamic { c, inverse_xi2: 1.0 / (flow.xi() * flow.xi()) };
    let steady = Steady { c, inverse_xi2: source.inverse_xi2 };
    let h = flow.h();
    let ends = (Boundary::Neumann, Boundary::Dirichlet);
    let refined = refine(
        |nodes| {
            let mesh = mesh(h, flow.xi(), depth, nodes);
            // From the steady form's fluidity, which both forms approach as h/ξ grows.
            let guess = solve(&steady, &mesh, ends, &vec![0.0; mesh.z.len()])?.g;
            let solution = solve(&source, &mesh, ends, &guess)?;
            let largest = solution.g.iter().fold(0.0f64, |m, g| m.max(g.abs()));
            if largest <= 1e-12 * c * h.sqrt() {
                return Err(Error::NoConvergence {
                    method: "the dynamic NGF form on the incline",
                    detail: format!(
                        "the flowing state was not found (h = {h} is within rounding of h_stop = {})",
                        h_stop(flow)
                    ),
                });
            }
            Ok(values(flow, &solution, depth))
        },
        DYNAMIC_TOLERANCE,
        0.0,
    )?;
    Ok(finish(refined, depth.is_some(), false))
}
