//! The verification report: every numbered equation and printed number of the paper,
//! each checked by a route independent of the formula it checks.
//!
//! A row states what the paper says, how we checked it (the general-closure numeric path,
//! an ODE residual on a computed profile, or a limit), what we computed, and a status:
//!
//! - [`Status::Holds`]: the measured largest error, rounded up to a power of ten;
//! - [`Status::Approximation`]: a fit or scaling the paper presents as approximate, with its
//!   largest error and where it occurs;
//! - [`Status::Disagrees`]: the paper's statement and what we compute instead.
//!
//! Unless a row says otherwise it uses the default 3D parameters (φm = 0.5, φM = 0.65,
//! F0 = μT0 = 1, μ = 0.36, μN/μT = 4.7) and θ = 25°. Derivatives of computed profiles are
//! central fourth-order differences with one Richardson step (sixth order), on the profile
//! the general solvers return, so a residual measures the solver against the equation,
//! never the formula against itself.
//!
//! ```
//! use granshear::report::verify;
//! let checks = verify::run()?;
//! assert!(verify::failures(&checks).is_empty());
//! println!("{}", verify::render_table(&checks));
//! # Ok::<(), granshear::Error>(())
//! ```

use crate::analytic::chute::{self, VerticalChute};
use crate::analytic::gravity;
use crate::analytic::heap::{self, Heap};
use crate::analytic::plane::PlaneShear;
use crate::error::{Error, Result};
use crate::flows::plate::small_h_error;
use crate::model::{Closure, Compaction, PaperClosure, Params};
use crate::numeric::chute::ChuteSolver;
use crate::numeric::free_surface::FreeSurface;
use crate::numeric::gravity::{GravityShear, ShearState};
use crate::numeric::ode::{Dop853, State};
use crate::numeric::quad::{Integral, TanhSinh};
use crate::numeric::roots::{expand_bracket, Brent};

/// The outcome of one check.
///
/// ```
/// use granshear::report::verify::Status;
/// let s = Status::Holds { tolerance: 1e-14 };
/// assert!(matches!(s, Status::Holds { .. }));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    /// The statement holds: the measured largest error, rounded up to a power of ten.
    Holds {
        /// 10^⌈log10(measured error)⌉.
        tolerance: f64,
    },
    /// A fit or scaling the paper offers as approximate: its largest error and where.
    Approximation {
        /// The largest error measured.
        max_error: f64,
        /// Where it occurs (e.g. `"z/L = 0.86"`).
        at: String,
    },
    /// The paper's statement and what we compute instead.
    Disagrees {
        /// What the paper says.
        paper: String,
        /// What we compute.
        computed: String,
    },
}

impl Status {
    /// The status as the table prints it: "holds to 1e-N", "approximation: max error E at
    /// x" or "disagrees: paper says A, we compute B".
    ///
    /// ```
    /// use granshear::report::verify::Status;
    /// assert_eq!(Status::Holds { tolerance: 1e-14 }.text(), "holds to 1e-14");
    /// ```
    pub fn text(&self) -> String {
        match self {
            Status::Holds { tolerance } => format!("holds to 1e{}", tolerance.log10().round() as i32),
            Status::Approximation { max_error, at } => {
                format!("approximation: max error {max_error:.2e} at {at}")
            }
            Status::Disagrees { paper, computed } => {
                format!("disagrees: paper says {paper}, we compute {computed}")
            }
        }
    }
}

/// One row of the report.
///
/// ```
/// use granshear::report::verify::{Check, Status};
/// let row = Check {
///     label: "eq. ltetha",
///     statement: "L = F0/(φM K)".to_string(),
///     route: "e-folding length of the ODE profile".to_string(),
///     computed: "3.07".to_string(),
///     status: Status::Holds { tolerance: 1e-12 },
///     expected_to_hold: true,
/// };
/// assert!(row.statement.contains("L"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// The paper's label, e.g. `"eq. qheap"`, or a short name for an unnumbered claim.
    pub label: &'static str,
    /// What the paper says.
    pub statement: String,
    /// The independent route we used.
    pub route: String,
    /// What we computed, with numbers.
    pub computed: String,
    /// The outcome.
    pub status: Status,
    /// False for the fits, scalings and printed numbers known to be approximate or wrong.
    pub expected_to_hold: bool,
}

/// Every check of the report, in the paper's order; deterministic.
///
/// ```
/// let checks = granshear::report::verify::run()?;
/// assert!(checks.iter().any(|c| c.label == "eq. qheap"));
/// # Ok::<(), granshear::Error>(())
/// ```
pub fn run() -> Result<Vec<Check>> {
    let p = Params::default();
    let mut checks = Vec::new();
    checks.extend(heap_balance(&p)?);
    checks.push(heap_density(&p)?);
    checks.push(closure_limits(&p)?);
    checks.push(closure_expectation(&p)?);
    checks.push(logistic_residual(&p)?);
    checks.push(heap_thickness(&p)?);
    checks.extend(heap_velocity_and_flux(&p)?);
    checks.push(velocity_fit(&p)?);
    checks.push(printed_flux_coefficient(&p)?);
    checks.push(plate_flux(&p)?);
    checks.push(plate_small_h(&p)?);
    checks.extend(plane_without_gravity(&p)?);
    checks.push(gravity_lengths(&p)?);
    checks.push(mass_conservation(&p)?);
    checks.extend(chute_layer(&p)?);
    checks.push(chute_fit(&p)?);
    checks.push(plug_edge(&p)?);
    checks.push(figure_8_wall(&p)?);
    checks.push(angle_range(&p)?);
    checks.push(thickness_flux_scaling(&p)?);
    checks.push(bagnold_region(&p)?);
    checks.push(exponential_tail(&p)?);
    Ok(checks)
}

/// The report as a Markdown table: statement | we computed | status.
///
/// ```
/// use granshear::report::verify::{render_table, Check, Status};
/// let row = Check { label: "eq. plog", statement: "φ(0) = φm".into(), route: "ODE".into(),
///                   computed: "0.5".into(), status: Status::Holds { tolerance: 1e-16 },
///                   expected_to_hold: true };
/// let table = render_table(&[row]);
/// assert!(table.contains("| **eq. plog**: φ(0) = φm | ODE: 0.5 | holds to 1e-16 |"));
/// ```
pub fn render_table(checks: &[Check]) -> String {
    let cell = |s: &str| s.replace('|', "\\|").replace('\n', " ");
    let mut out = String::from("| statement | we computed | status |\n|---|---|---|\n");
    for c in checks {
        out.push_str(&format!(
            "| **{}**: {} | {}: {} | {} |\n",
            cell(c.label),
            cell(&c.statement),
            cell(&c.route),
            cell(&c.computed),
            cell(&c.status.text())
        ));
    }
    out
}

/// The checks expected to hold whose status is not [`Status::Holds`].
///
/// ```
/// use granshear::report::verify::{failures, Check, Status};
/// let row = Check { label: "x", statement: String::new(), route: String::new(),
///                   computed: String::new(),
///                   status: Status::Approximation { max_error: 0.1, at: "z = 0".into() },
///                   expected_to_hold: true };
/// assert_eq!(failures(&[row]).len(), 1);
/// ```
pub fn failures(checks: &[Check]) -> Vec<&Check> {
    checks.iter().filter(|c| c.expected_to_hold && !matches!(c.status, Status::Holds { .. })).collect()
}

// ---------------------------------------------------------------------------------------
// Helpers.

/// The default angle of the free-surface rows, 25°.
fn default_theta() -> f64 {
    25f64.to_radians()
}

/// 10^⌈log10 e⌉, with a floor of 1e-16 (a measured zero).
fn round_up_to_power_of_ten(error: f64) -> f64 {
    let e = error.abs().max(1e-16);
    let n = e.log10().ceil() as i32;
    // log10 may round 1e-14 to −13.999…; take the smallest power not below e.
    10f64.powi(if 10f64.powi(n - 1) >= e { n - 1 } else { n })
}

/// Holds when the measured error is finite and at most `accept`; otherwise disagrees.
fn verdict(error: f64, accept: f64, paper: &str, computed: &str) -> Status {
    if error.is_finite() && error <= accept {
        Status::Holds { tolerance: round_up_to_power_of_ten(error) }
    } else {
        Status::Disagrees { paper: paper.to_string(), computed: computed.to_string() }
    }
}

fn row(
    label: &'static str,
    statement: &str,
    route: &str,
    computed: String,
    status: Status,
    expected_to_hold: bool,
) -> Check {
    Check {
        label,
        statement: statement.to_string(),
        route: route.to_string(),
        computed,
        status,
        expected_to_hold,
    }
}

/// |a − b|/|b|.
fn relative(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Nine points z0 + k h/2, k = −4..4, the stencil of [`richardson`].
fn stencil(z0: f64, h: f64) -> Vec<f64> {
    (-4..=4).map(|k| z0 + f64::from(k) * 0.5 * h).collect()
}

/// f′ at the middle of nine values at spacing h/2: central fourth-order differences D(h) and
/// D(h/2), and one Richardson step (16 D(h/2) − D(h))/15, sixth order.
fn richardson(v: &[f64], h: f64) -> f64 {
    let coarse = (v[0] - 8.0 * v[2] + 8.0 * v[6] - v[8]) / (12.0 * h);
    let fine = (v[2] - 8.0 * v[3] + 8.0 * v[5] - v[6]) / (6.0 * h);
    (16.0 * fine - coarse) / 15.0
}

/// f′(x) by [`richardson`] on a function.
fn derivative(f: impl Fn(f64) -> Result<f64>, x: f64, h: f64) -> Result<f64> {
    let values = stencil(x, h).into_iter().map(f).collect::<Result<Vec<f64>>>()?;
    Ok(richardson(&values, h))
}

/// The largest of a set of errors and where it occurs.
fn worst(errors: impl IntoIterator<Item = (f64, f64)>) -> (f64, f64) {
    errors.into_iter().fold((0.0, f64::NAN), |w, (e, x)| if e > w.0 || w.1.is_nan() { (e, x) } else { w })
}

/// The heap integrals written out from eqs. (qheap), (vheap), (vprof) with the paper's
/// closure (eq. eq:FmuT) and nothing of the library's closed forms:
///
/// $$ \int (F^n/\mu_T)^{1/2} F' \frac{d\phi}{\phi}, \quad F = F_0\ln\frac{\Delta}{u},\;
///    \mu_T^{1/2} = \mu_{T0}^{1/2}\frac{\Delta}{u},\; F' = \frac{F_0}{u},\; \phi = \phi_M - u, $$
///
/// over the gaps u ∈ [u_low, u_high] ⊂ [0, Δ] (dφ = −du), by tanh-sinh from the exact
/// distances to the ends.
fn paper_heap_integral(p: &Params, n: i32, u_low: f64, u_high: f64) -> Integral {
    let delta = p.delta();
    let beyond_high = delta - u_high; // Δ − u_high ≥ 0
    let rule = TanhSinh { rel_tol: 1e-15, ..TanhSinh::default() };
    rule.integrate(
        |x, from_low, to_high| {
            let u = if u_low == 0.0 { from_low } else { x };
            let below_delta = beyond_high + to_high; // Δ − u, exact near φm
            let f = if u < 0.5 * delta {
                p.f0 * (delta / u).ln()
            } else {
                -p.f0 * (-below_delta / delta).ln_1p()
            };
            let sqrt_mu_t = p.mu_t0.sqrt() * delta / u;
            f.powi(n).sqrt() / sqrt_mu_t * (p.f0 / u) / (p.phi_max - u)
        },
        u_low,
        u_high,
    )
}

/// A free-surface layer integrated in depth by DOP853 from eqs. (dens) and (velo) as the
/// general solver states them (G′ and |V′| of [`FreeSurface`]), with Q = ∫φV dz taken from
/// its definition: a forward pass for u(z) and V(0) − V(z), then a backward pass from the
/// bottom (V = `base` there) accumulating V and ∫φV.
struct DepthIntegration {
    /// V(0) − V(bottom) of the forward pass.
    forward_drop: f64,
    /// V at the requested depths (backward pass).
    velocity: Vec<f64>,
    /// ∫₀^bottom φ V dz.
    flux: f64,
    /// |ln u(0) − ln Δ| after the round trip down and up.
    round_trip: f64,
}

fn integrate_in_depth(
    flow: &FreeSurface<'_, PaperClosure>,
    bottom: f64,
    base: f64,
    depths: &[f64],
) -> Result<DepthIntegration> {
    let closure = flow.closure();
    let (phi_max, delta) = (closure.phi_max(), closure.phi_max() - closure.phi_m());
    let ode = Dop853 { rtol: 1e-13, atol: 1e-16, ..Dop853::default() };
    let descent = |c: Compaction| -c.phi / (c.gap * flow.weight_slope(c));
    let forward = ode.solve(
        |_z, y: &State<2>| {
            let c = Compaction::from_gap(phi_max, y[0].exp());
            State::<2>::new(descent(c), flow.shear_rate(c))
        },
        0.0,
        State::<2>::new(delta.ln(), 0.0),
        &[bottom],
    )?;
    let end = forward.y[0];
    let mut grid: Vec<f64> = depths.iter().rev().copied().collect();
    grid.push(0.0);
    let backward = ode.solve(
        |_z, y: &State<3>| {
            let c = Compaction::from_gap(phi_max, y[0].exp());
            State::<3>::new(descent(c), -flow.shear_rate(c), c.phi * y[1])
        },
        bottom,
        State::<3>::new(end[0], base, 0.0),
        &grid,
    )?;
    let surface = backward.y[grid.len() - 1];
    let mut velocity: Vec<f64> = backward.y[..depths.len()].iter().map(|y| y[1]).collect();
    velocity.reverse();
    Ok(DepthIntegration {
        forward_drop: end[1],
        velocity,
        flux: -surface[2],
        round_trip: (surface[0] - delta.ln()).abs(),
    })
}

fn paper_closure_flow(closure: &PaperClosure, theta: f64) -> Result<FreeSurface<'_, PaperClosure>> {
    FreeSurface::new(closure, theta)
}

// ---------------------------------------------------------------------------------------
// Free-surface flows.

/// eqs. (stress), (tzz), (txz): residuals on the heap profile of the general solver.
fn heap_balance(p: &Params) -> Result<Vec<Check>> {
    let closure = PaperClosure::new(*p)?;
    let theta = default_theta();
    let flow = paper_closure_flow(&closure, theta)?;
    let l = Heap::new(p, theta)?.thickness();
    let (cos, sin) = (theta.cos(), theta.sin());
    let (mut stress, mut tzz, mut txz) = ((0.0, 0.0), (0.0, 0.0), (0.0, 0.0));
    for depth in [0.25, 0.5, 1.0, 2.0, 4.0] {
        // V′ ∝ z^{1/2} near the surface: the step shrinks with the depth there.
        let h = 0.025 * f64::min(depth, 1.0) * l;
        let profile = flow.profile(&stencil(depth * l, h))?;
        let c = Compaction { phi: profile.phi[4], gap: profile.gap[4] };
        let (tau_zz, tau_xz) = (profile.tau_zz[4], profile.tau_xz[4]);
        let shear = richardson(&profile.velocity, h);
        let momentum = relative(richardson(&profile.tau_zz, h), c.phi * cos)
            .max(relative(richardson(&profile.tau_xz, h), c.phi * sin));
        let normal = closure.normal_coefficient(c) * shear * shear + closure.contact_stress(c) * cos;
        let tangential = closure.shear_coefficient(c) * shear * shear + closure.friction(c) * tau_zz;
        stress = worst([stress, (momentum, depth)]);
        tzz = worst([tzz, (relative(normal, tau_zz), depth)]);
        txz = worst([txz, (relative(tangential, tau_xz), depth)]);
    }
    let route = "the general solver's heap profile (DOP853 φ, quadrature V, τzz = cosθ F/K, τxz = tanθ τzz) \
                 at z/L = 0.25…4, derivatives by Richardson differences";
    let residual_row = |label: &'static str, statement: &str, (error, depth): (f64, f64)| {
        let computed = format!("largest relative residual {error:.1e} (at z/L = {depth})");
        let status = verdict(error, 1e-7, statement, &format!("residual {error:.1e}"));
        row(label, statement, route, computed, status, true)
    };
    Ok(vec![
        residual_row(
            "eq. stress",
            "dτxz/dz = φ sinθ and dτzz/dz = φ cosθ (with τ = 0 at the free surface, τxz = tanθ τzz)",
            stress,
        ),
        residual_row("eq. tzz", "τzz = μN V′² + F cosθ", tzz),
        residual_row("eq. txz", "τxz = μT V′² + μ τzz", txz),
    ])
}

/// eq. (dens) integrated by the general solver against eq. (plog).
fn heap_density(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let theta = default_theta();
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    let depths: Vec<f64> = (0..=40).map(|k| 0.5 * f64::from(k) * l).collect();
    let ode = flow.compactions(&depths)?.points;
    let errors = depths.iter().zip(&ode).map(|(&z, c)| Ok((relative(c.gap, heap.compaction(z)?.gap), z / l)));
    let (error, at) = worst(errors.collect::<Result<Vec<_>>>()?);
    Ok(row(
        "eq. dens",
        "D dφ/dz = φ/∂φ[F/(1 − (μN/μT)(tanθ − μ))], φ(0) = φm",
        "DOP853 on eq. dens (general closure, in ln u) against the closed form eq. plog, z/L = 0…20",
        format!("largest relative error of u = φM − φ: {error:.1e} (at z/L = {at})"),
        verdict(error, 1e-10, "eq. plog solves eq. dens", &format!("error {error:.1e}")),
        true,
    ))
}

/// eq. (eq:FmuT): F(φm) = 0 and the divergence of F and μT at φM.
fn closure_limits(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let at_phi_m = closure.contact_stress(Compaction::from_phi(p.phi_max, p.phi_m)).abs();
    // The rates of divergence: dF/d ln(1/u) → F0 and d ln μT/d ln(1/u) → 2, by differences
    // in ln u far into the approach to φM.
    let (mut slope_error, mut report) = (0f64, Vec::new());
    for log_gap in [-20.0, -100.0, -600.0] {
        let f = |t: f64| Ok(closure.contact_stress(closure.at_gap(t.exp())));
        let m = |t: f64| Ok(closure.shear_coefficient(closure.at_gap(t.exp())).ln());
        let f_rate = -derivative(f, log_gap, 0.5)?;
        let m_rate = -derivative(m, log_gap, 0.5)?;
        slope_error = slope_error.max(relative(f_rate, p.f0)).max(relative(m_rate, 2.0));
        report.push(format!(
            "u = e^{log_gap}: F = {:.4}, μT = {:.3e}",
            f(log_gap)?,
            closure.shear_coefficient(closure.at_gap(log_gap.exp()))
        ));
    }
    let error = at_phi_m.max(slope_error);
    Ok(row(
        "eq. eq:FmuT",
        "F = F0 ln(Δ/(φM − φ)), μT = μT0 (Δ/(φM − φ))²: F(φm) = 0, F and μT infinite at φM",
        "PaperClosure evaluated at φm and towards φM; divergence rates dF/d ln(1/u) = F0, \
         d ln μT/d ln(1/u) = 2 by differences",
        format!("F(φm) = {at_phi_m:e}; {}; rates off by {slope_error:.1e}", report.join("; ")),
        verdict(error, 1e-10, "F(φm) = 0, log and 1/u² divergence", &format!("error {error:.1e}")),
        true,
    ))
}

/// The general expectation "F and μN vanish at φm" against the closure (eq. eq:FmuT).
fn closure_expectation(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let loose = Compaction::from_phi(p.phi_max, p.phi_m);
    let normal = closure.normal_coefficient(loose);
    Ok(row(
        "μN(φm) = 0 expectation",
        "\"We also expect F and μN to vanish for φ = φm\" (section 2)",
        "the closure of eq. eq:FmuT with constant μN/μT, evaluated at φm",
        format!(
            "F(φm) = {}, but μN(φm) = (μN/μT) μT0 = {normal}: constant μN/μT with μT(φm) = μT0 \
             cannot give μN(φm) = 0",
            closure.contact_stress(loose)
        ),
        Status::Disagrees { paper: "μN(φm) = 0".to_string(), computed: format!("μN(φm) = {normal}") },
        false,
    ))
}

/// eq. (plog) as a solution of eq. (dens): residual of the closed form.
fn logistic_residual(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let theta = default_theta();
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    let mut residual = (0.0, 0.0);
    for depth in [0.2, 0.5, 1.0, 2.0, 5.0, 10.0] {
        let z = depth * l;
        // dφ/dz = −du/dz of the closed form, against the right side φ/G′ of eq. dens.
        let slope = -derivative(|x| Ok(heap.compaction(x)?.gap), z, 0.05 * l)?;
        let c = heap.compaction(z)?;
        residual = worst([residual, (relative(slope, c.phi / flow.weight_slope(c)), depth)]);
    }
    let surface = (heap.compaction(0.0)?.phi - p.phi_m).abs();
    let error = residual.0.max(surface);
    Ok(row(
        "eq. plog",
        "φ_heap(z) = φM/(1 + (φM/φm − 1) e^{−z/L(θ)})",
        "residual of the closed form in eq. dens (dφ/dz by Richardson differences against φ/G′ of \
         the general solver), z/L = 0.2…10, and φ(0) = φm",
        format!(
            "largest relative residual {:.1e} (at z/L = {}); |φ(0) − φm| = {surface:e}",
            residual.0, residual.1
        ),
        verdict(error, 1e-8, "eq. plog", &format!("residual {error:.1e}")),
        true,
    ))
}

/// eq. (ltetha): the e-folding length of the ODE profile deep down.
fn heap_thickness(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (low, high) = (heap::theta_min(p)?, heap::theta_max(p)?);
    let mut error = (0.0, 0.0);
    let mut report = Vec::new();
    for fraction in [0.05, 0.25, 0.5, 0.75, 0.95] {
        let theta = low + fraction * (high - low);
        let l = Heap::new(p, theta)?.thickness();
        let flow = paper_closure_flow(&closure, theta)?;
        let c = flow.compactions(&[30.0 * l, 31.0 * l])?.points;
        let folding = l / (c[0].gap / c[1].gap).ln();
        error = worst([error, (relative(folding, l), theta.to_degrees())]);
        report.push(format!("{:.2}°: {folding:.6}", theta.to_degrees()));
    }
    // The limit θ → θmin: L → F0/φM.
    let near_min = low + 1e-9 * (high - low);
    let flow = paper_closure_flow(&closure, near_min)?;
    let l_min = Heap::new(p, near_min)?.thickness();
    let c = flow.compactions(&[30.0 * l_min, 31.0 * l_min])?.points;
    let folding_min = l_min / (c[0].gap / c[1].gap).ln();
    Ok(row(
        "eq. ltetha",
        "L(θ) = F0 D/(φM (1 − (μN/μT)(tanθ − μ))), from F0 D/φM at θmin to ∞ at θmax",
        "e-folding length of u = φM − φ between z = 30 L and 31 L on the DOP853 profile, five angles",
        format!(
            "{}; largest relative error {:.1e}; at θmin + 1e-9 (θmax − θmin): {folding_min:.9} vs F0/φM = {:.9}",
            report.join(", "),
            error.0,
            p.f0 / p.phi_max
        ),
        if relative(folding_min, p.f0 / p.phi_max) < 1e-8 {
            verdict(error.0, 1e-9, "L(θ)", &format!("{:.1e}", error.0))
        } else {
            Status::Disagrees { paper: "L(θmin) = F0 D/φM".into(), computed: format!("{folding_min}") }
        },
        true,
    ))
}

/// eqs. (velo), (vheap), (qheap), (vprof): the depth integration against the φ-quadrature
/// and the exact series.
fn heap_velocity_and_flux(p: &Params) -> Result<Vec<Check>> {
    let closure = PaperClosure::new(*p)?;
    let theta = default_theta();
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    let ratios = [0.0, 0.1, 0.5, 1.0, 2.0, 5.0];
    let depths: Vec<f64> = ratios.iter().map(|r| r * l).collect();
    let ode = integrate_in_depth(&flow, 45.0 * l, 0.0, &depths)?;
    let quadrature = flow.profile(&depths)?;
    let (k, s) = (heap.dilatancy_factor(), heap.driving_factor());

    // eq. velo: the depth ODE against the change of variables z → φ.
    let velo = worst(
        ode.velocity.iter().zip(&quadrature.velocity).zip(&ratios).map(|((a, b), &r)| (relative(*a, *b), r)),
    );
    let velo_error = velo.0.max(relative(ode.forward_drop, ode.velocity[0]));
    let velo_row = row(
        "eq. velo",
        "(D/g)^{1/2} dV/dz = −(F(sinθ − μ cosθ)/(μT (1 − (μN/μT)(tanθ − μ))))^{1/2}",
        "DOP853 in depth on eqs. dens and velo (down to 45 L and back up from V = 0) against \
         the quadrature of |V′| dz/dφ over φ, z/L = 0…5",
        format!(
            "V(0) = {:.15} (ODE up), {:.15} (ODE down), {:.15} (quadrature); largest relative \
             difference {velo_error:.1e} (at z/L = {}); round trip |Δ ln u(0)| = {:.1e}",
            ode.velocity[0], ode.forward_drop, quadrature.velocity[0], velo.1, ode.round_trip
        ),
        verdict(velo_error, 1e-10, "eq. velo", &format!("{velo_error:.1e}")),
        true,
    );

    // eq. vheap.
    let c_v = paper_heap_integral(p, 1, 0.0, p.delta());
    let series_v = heap.surface_velocity();
    let printed_v = s.sqrt() / k.powf(1.5) * c_v.value;
    let general_v = flow.surface_velocity().value;
    let vheap_error = relative(printed_v, series_v)
        .max(relative(general_v, series_v))
        .max(relative(ode.velocity[0], series_v));
    let vheap_row = row(
        "eq. vheap",
        "V_heap(0)/√(gD) = s^{1/2}/K^{3/2} ∫ (F/μT)^{1/2} F′ dφ/φ",
        "eq. vheap as printed with its integral by tanh-sinh, the general solver's quadrature and \
         the depth ODE, against the exact series Γ(3/2) Li_{3/2}(Δ/φM)/Δ",
        format!(
            "integral {:.15} (quadrature) vs {:.15} (series); V(0) = {series_v:.15} (series), \
             {printed_v:.15} (printed form), {general_v:.15} (general), {:.15} (ODE)",
            c_v.value,
            heap::velocity_coefficient(p)?,
            ode.velocity[0]
        ),
        verdict(vheap_error, 1e-11, "eq. vheap", &format!("{vheap_error:.1e}")),
        true,
    );

    // eq. qheap.
    let c_q = paper_heap_integral(p, 3, 0.0, p.delta());
    let series_q = heap.flux();
    let printed_q = s.sqrt() / k.powf(2.5) * c_q.value;
    let general_q = flow.flux().value;
    let qheap_error =
        relative(printed_q, series_q).max(relative(general_q, series_q)).max(relative(ode.flux, series_q));
    let qheap_row = row(
        "eq. qheap",
        "Q_heap/(D√(gD)) = s^{1/2}/K^{5/2} ∫ (F³/μT)^{1/2} F′ dφ/φ",
        "Q = ∫φV dz from its definition on the depth ODE, eq. qheap as printed by tanh-sinh, and \
         the general solver, against the exact series Γ(5/2) Li_{5/2}(Δ/φM)/Δ",
        format!(
            "integral {:.15} (quadrature) vs {:.15} (series); Q = {series_q:.15} (series), \
             {printed_q:.15} (printed form), {general_q:.15} (general), {:.15} (∫φV dz, ODE)",
            c_q.value,
            heap::flux_coefficient(p)?,
            ode.flux
        ),
        verdict(qheap_error, 1e-10, "eq. qheap", &format!("{qheap_error:.1e}")),
        true,
    );

    // eq. vprof: the printed ratio of integrals, with φ(z) from eq. plog.
    let mut vprof = (0.0, 0.0);
    for (i, &r) in ratios.iter().enumerate().skip(1) {
        let gap = heap.compaction(r * l)?.gap;
        let printed = paper_heap_integral(p, 1, 0.0, gap).value / c_v.value;
        vprof = worst([vprof, (relative(ode.velocity[i] / ode.velocity[0], printed), r)]);
    }
    let vprof_row = row(
        "eq. vprof",
        "V_heap(z)/V_heap(0) = ∫_{φ(z)}^{φM} (F/μT)^{1/2} F′ dφ/φ / ∫_{φm}^{φM} (…)",
        "the ratio as printed (tanh-sinh, φ(z) from eq. plog) against V(z)/V(0) of the depth ODE",
        format!("largest relative difference {:.1e} (at z/L = {})", vprof.0, vprof.1),
        verdict(vprof.0, 1e-10, "eq. vprof", &format!("{:.1e}", vprof.0)),
        true,
    );
    Ok(vec![velo_row, vheap_row, qheap_row, vprof_row])
}

/// eq. (vsimpl): the fit of the relative velocity against the exact profile.
fn velocity_fit(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let theta = default_theta();
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    let ratios: Vec<f64> = (0..=1000).map(|k| 0.01 * f64::from(k)).collect();
    let depths: Vec<f64> = ratios.iter().map(|r| r * l).collect();
    let profile = flow.profile(&depths)?;
    let v0 = profile.velocity[0];
    let errors = depths.iter().zip(&profile.velocity).zip(&ratios);
    let errors = errors.map(|((&z, &v), &r)| Ok(((heap.velocity_fit(z)? - v / v0).abs(), r)));
    let (error, at) = worst(errors.collect::<Result<Vec<_>>>()?);
    Ok(row(
        "eq. vsimpl",
        "1 − V_heap(z)/V_heap(0) ≈ ((φ_heap(z) − φm)/(φM − φm))^{3/2} (\"can be fitted by\")",
        "the fit against V/V(0) of the general solver on z/L = 0, 0.01, …, 10",
        format!("max |fit − exact| = {error:.4} at z/L = {at:.2}"),
        Status::Approximation { max_error: error, at: format!("z/L = {at:.2}") },
        false,
    ))
}

/// The printed heap-flux coefficient "1.4".
fn printed_flux_coefficient(p: &Params) -> Result<Check> {
    let unit = Params { f0: 1.0, mu_t0: 1.0, ..*p };
    let quadrature = paper_heap_integral(&unit, 3, 0.0, unit.delta()).value;
    let series = heap::flux_coefficient(&unit)?;
    let gamma = 0.75 * std::f64::consts::PI.sqrt(); // Γ(5/2), the integral without 1/φ
    Ok(row(
        "printed 1.4",
        "with φm = 0.5, φM = 0.65: Q_heap/(D√(gD)) = 1.4 F0^{5/2}/μT0^{1/2} · s^{1/2}/K^{5/2}",
        "∫_{φm}^{φM} (F³/μT)^{1/2} F′ dφ/φ with F0 = μT0 = 1 by tanh-sinh and by its exact series",
        format!(
            "{quadrature:.5} (quadrature), {series:.5} (series); φM × {series:.5} = {:.4} ≈ 1.4, so the \
             printed value likely carries a stray factor φM (without the 1/φ the integral is \
             Γ(5/2) = {gamma:.4}, which would print as 1.3)",
            p.phi_max * series
        ),
        Status::Disagrees { paper: "1.4".to_string(), computed: format!("{series:.5}") },
        false,
    ))
}

/// eq. (qplate): ∫φV dz of the plate's core layer against the printed flux.
fn plate_flux(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let theta = default_theta();
    let flow = paper_closure_flow(&closure, theta)?;
    let heap = Heap::new(p, theta)?;
    let (h, vs) = (5.0, 0.3);
    let ode = integrate_in_depth(&flow, h, vs, &[])?;
    let (k, s) = (heap.dilatancy_factor(), heap.driving_factor());
    let bottom = heap.compaction(h)?;
    let f_bottom = closure.contact_stress(bottom);
    let printed =
        f_bottom / k * vs + s.sqrt() / k.powf(2.5) * paper_heap_integral(p, 3, bottom.gap, p.delta()).value;
    let general = flow.plate_flux(h, vs)?.value;
    let error = relative(printed, ode.flux).max(relative(general, ode.flux));
    Ok(row(
        "eq. qplate",
        "Q_plate = F(φ_heap(h))/K · Vs + s^{1/2}/K^{5/2} ∫_{φm}^{φ_heap(h)} (F³/μT)^{1/2} F′ dφ/φ",
        "∫₀ʰ φV dz on the depth ODE (V(h) = Vs) against eq. qplate as printed (tanh-sinh) and the \
         general solver; h = 5, Vs = 0.3",
        format!("∫φV dz = {:.15}, printed form {printed:.15}, general {general:.15}", ode.flux),
        verdict(error, 1e-10, "eq. qplate", &format!("{error:.1e}")),
        true,
    ))
}

/// eq. (qsimp): the small-h flux against the exact plate flux.
fn plate_small_h(p: &Params) -> Result<Check> {
    let theta = default_theta();
    let l = Heap::new(p, theta)?.thickness();
    let mut report = Vec::new();
    let mut largest = (0.0, String::new());
    for ratio in [0.2, 0.02] {
        for vs in [0.0, 0.3] {
            let error = small_h_error(p, theta, ratio * l, vs)?;
            report.push(format!("h/L = {ratio}, Vs = {vs}: {error:+.2e}"));
            if error.abs() > largest.0 {
                largest = (error.abs(), format!("h/L = {ratio}, Vs = {vs}"));
            }
        }
    }
    Ok(row(
        "eq. qsimp",
        "for h/L ≲ 0.2: Q_plate ≈ φm Vs h + (2/5) φm^{3/2} (s/μT0)^{1/2} h^{5/2}",
        "relative error (Q_qsimp − Q_plate)/Q_plate against the exact flux of eq. qplate (general solver)",
        format!("{}; the error falls about tenfold with h: first order in h/L", report.join("; ")),
        Status::Approximation { max_error: largest.0, at: largest.1 },
        false,
    ))
}

// ---------------------------------------------------------------------------------------
// Confined flows.

/// Plane shear without gravity: the two constitutive equations solved by Brent.
fn plane_without_gravity(p: &Params) -> Result<Vec<Check>> {
    let closure = PaperClosure::new(*p)?;
    let (phi0, s) = (0.6, 2.0);
    let c = Compaction::from_phi(p.phi_max, phi0);
    let (f, mu, mu_t, mu_n) = (
        closure.contact_stress(c),
        closure.friction(c),
        closure.shear_coefficient(c),
        closure.normal_coefficient(c),
    );
    // μT γ̇² = S − μP and μN γ̇² = P − F(φ0): eliminate γ̇², solve for P.
    let residual = |pressure: f64| mu_t * (pressure - f) / mu_n - (s - mu * pressure);
    let root = Brent::default().find(residual, f, s / mu)?;
    let pressure = root.value;
    let rate = ((pressure - f) / mu_n).sqrt();
    let rate_check = ((s - mu * pressure) / mu_t).sqrt();
    let shear = PlaneShear::new(p, phi0, s)?;
    let at_rest = PlaneShear::new(p, phi0, 0.3)?;
    let rate_error = relative(shear.shear_rate(), rate).max(relative(rate_check, rate));
    let static_ok =
        at_rest.is_static() && at_rest.shear_rate() == 0.0 && at_rest.pressure() == at_rest.rest_pressure();
    let pressure_error = relative(shear.pressure(), pressure);
    let printed_friction = mu + mu_t / mu_n * (1.0 - f / pressure);
    let friction_error =
        relative(shear.friction(), s / pressure).max(relative(printed_friction, s / pressure));
    let route = "Brent on the two constitutive equations μT γ̇² = S − μP, μN γ̇² = P − F(φ0), φ0 = 0.6, S = 2";
    Ok(vec![
        row(
            "no-gravity shear rate",
            "ρD² γ̇² = (S − μP0)/(μT + μ μN) when S > μP0; at rest for S ≤ μP0",
            route,
            format!(
                "γ̇ = {rate:.15} (Brent), {:.15} (formula); S = 0.3 ≤ μP0 = {:.4}: at rest {}",
                shear.shear_rate(),
                mu * f,
                if static_ok { "with γ̇ = 0, P = P0" } else { "NOT reported" }
            ),
            if static_ok {
                verdict(rate_error, 1e-12, "γ̇", &format!("{rate_error:.1e}"))
            } else {
                Status::Disagrees { paper: "at rest for S ≤ μP0".into(), computed: "motion".into() }
            },
            true,
        ),
        row(
            "P(S)",
            "P(S) = P0 + (S − μP0)/(μ + μT/μN)",
            route,
            format!("P = {pressure:.15} (Brent), {:.15} (formula)", shear.pressure()),
            verdict(pressure_error, 1e-12, "P(S)", &format!("{pressure_error:.1e}")),
            true,
        ),
        row(
            "S/P",
            "S/P = μ + (μT/μN)(1 − ρgD F(φ0)/P)",
            route,
            format!("S/P = {:.15} (Brent), {printed_friction:.15} (printed form)", s / pressure),
            verdict(friction_error, 1e-12, "S/P", &format!("{friction_error:.1e}")),
            true,
        ),
    ])
}

/// L0 and L: e-folding of the static and moving profiles of the gravity solver.
fn gravity_lengths(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (l0, l) = (gravity::static_length(p)?, gravity::moving_length(p)?);
    let folding = |h: f64, phi0: f64, s: f64, expect: ShearState| -> Result<f64> {
        let solver = GravityShear::new(&closure, h, phi0, s)?;
        if solver.solve()?.state != expect {
            return Err(Error::NoSolution(format!("gravity shear h = {h}, S = {s} is not {expect:?}")));
        }
        let profile = solver.profile(301)?;
        let n = profile.gap.len();
        Ok((profile.z[n - 1] - profile.z[n - 2]) / (profile.gap[n - 2] / profile.gap[n - 1]).ln())
    };
    let rest = folding(30.0 * l0, 0.55, 0.0, ShearState::Static)?;
    let moving = folding(30.0 * l, 0.6, 20.0, ShearState::Moving)?;
    let error = relative(rest, l0).max(relative(moving, l));
    Ok(row(
        "L0 and L",
        "static profile of length L0 = F0 D/φM; moving profile of length L = L0/(1 + μ μN/μT)",
        "e-folding of u between the last two points of the gravity solver's profiles (static: \
         h = 30 L0, S = 0; moving: h = 30 L, φ0(0) = 0.6, S = 20)",
        format!("static {rest:.12} vs L0 = {l0:.12}; moving {moving:.12} vs L = {l:.12}"),
        verdict(error, 1e-9, "L0, L", &format!("{error:.1e}")),
        true,
    ))
}

/// Mass conservation with gravity: φ(0) < φ0(0), φ(h) > φ0(h), and where φ(0) < φm.
fn mass_conservation(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (h, phi0, s) = (10.0, 0.55, 10.0);
    let solution = GravityShear::new(&closure, h, phi0, s)?.solve()?;
    let rule = TanhSinh { rel_tol: 1e-15, ..TanhSinh::default() };
    let top = solution.phi_top.phi;
    let moving =
        rule.integrate_fn(|z| gravity::moving_profile(p, top, z).map_or(f64::NAN, |c| c.phi), 0.0, h);
    let rest = rule.integrate_fn(|z| gravity::static_profile(p, phi0, z).map_or(f64::NAN, |c| c.phi), 0.0, h);
    let mass_error = relative(moving.value, rest.value);
    let uniform = gravity::phi_top_uniform(p, h, phi0)?.phi;
    let rest_bottom = gravity::static_profile(p, phi0, h)?;
    let looser_top = top < phi0;
    let denser_bottom = solution.phi_bottom.gap < rest_bottom.gap;
    // Where φ(0) leaves the dense range: the h at which φ(0) = φm, and the deep-layer limit
    // φ(0)/φM → (φ0(0)/φM)^λ, λ = 1 + μ μN/μT, so φ(0) ≥ φm needs φ0(0) ≥ φM (φm/φM)^{1/λ}.
    let below = |height: f64| gravity::phi_top_uniform(p, height, phi0).map_or(f64::NAN, |c| c.phi - p.phi_m);
    let (a, b) = expand_bracket(below, 1.0, 1.0, 1.5, 60)?;
    let h_m = Brent::default().find(below, a, b)?.value;
    let lambda = 1.0 + p.mu * p.dilatancy;
    let phi0_min = p.phi_max * (p.phi_m / p.phi_max).powf(1.0 / lambda);
    let computed = format!(
        "h = 10, φ0(0) = 0.55, S = 10 ({:?}): φ(0) = {top:.12} < φ0(0) = {phi0} [{looser_top}], \
         φ(h) = {:.12} > φ0(h) = {:.12} [{denser_bottom}]; ∫φ − ∫φ0 relative {mass_error:.1e} \
         (tanh-sinh of the closed-form profiles through the solver's φ(0)); closed-form φ(0) {uniform:.12}. \
         Not in the paper: φ(0) < φm = {} once h > {h_m:.4} (φ0(0) = 0.55), and for every deep enough \
         layer when φ0(0) < φM (φm/φM)^{{1/(1 + μ μN/μT)}} = {phi0_min:.4}; with φ0(0) = φm it is below φm for every h",
        solution.state,
        solution.phi_bottom.phi,
        rest_bottom.phi,
        p.phi_m
    );
    let error = mass_error.max(relative(top, uniform));
    let status = if looser_top && denser_bottom && solution.state == ShearState::Moving {
        verdict(error, 1e-12, "mass conserved", &format!("{error:.1e}"))
    } else {
        Status::Disagrees {
            paper: "φ(0) < φ0(0) and φ(h) > φ0(h)".into(),
            computed: format!("{top} vs {phi0}; {} vs {}", solution.phi_bottom.phi, rest_bottom.phi),
        }
    };
    Ok(row(
        "mass conservation",
        "∫₀ʰ [φ − φ0] dz = 0 with L < L0 gives φ(0) < φ0(0) and φ(h) > φ0(h)",
        "the gravity solver's mass-conserving φ(0) (DOP853 + Brent), its closed-form profile integrated \
         by tanh-sinh",
        computed,
        status,
        true,
    ))
}

/// eqs. (velochute), (denschute), (eq:phic) and the shear-layer width.
fn chute_layer(p: &Params) -> Result<Vec<Check>> {
    let closure = PaperClosure::new(*p)?;
    let (pressure, phi_w) = (3.0, 0.55);
    let solver = ChuteSolver::new(&closure, pressure)?;
    let chute = VerticalChute::new(p, pressure, phi_w)?;
    let (z_star, width) = (chute.plug_half_width(), chute.layer_width());
    let l_star = chute::layer_length(p)?;
    let points = 801;
    let profile = solver.profile(phi_w, points)?;
    let jump = solver.velocity_jump(phi_w)?.value;
    let dz = profile.z[1] - profile.z[0];
    let h = 2.0 * dz;
    // Residuals of eqs. (tzzbis), (txz) and the momentum balance inside the layer.
    let (mut tzz, mut txz, mut momentum) = (0f64, 0f64, 0f64);
    for fraction in [0.2, 0.35, 0.5, 0.65, 0.8] {
        let i = ((z_star + fraction * width) / dz).round() as usize;
        let window = |v: &[f64]| v[i - 4..=i + 4].to_vec();
        let velocity: Vec<f64> = window(&profile.velocity).iter().map(|v| v * jump).collect();
        let shear = richardson(&velocity, h);
        let c = Compaction { phi: profile.phi[i], gap: profile.gap[i] };
        let normal = closure.normal_coefficient(c) * shear * shear + closure.contact_stress(c);
        let tangential = closure.shear_coefficient(c) * shear * shear + closure.friction(c) * pressure;
        tzz = tzz.max(relative(normal, pressure));
        txz = txz.max(relative(tangential, profile.tau_xz[i]));
        momentum = momentum.max(relative(richardson(&window(&profile.tau_xz), h), c.phi));
    }
    // eq. velochute integrated in z on the closed-form profile eq. eq:phic.
    let ode = Dop853 { rtol: 1e-13, atol: 1e-16, ..Dop853::default() };
    let descent = ode.solve(
        |z, _y: &State<1>| {
            chute::compaction(p, pressure, z).map_or(State::<1>::new(f64::NAN), |c| {
                State::<1>::new(
                    -((pressure - closure.contact_stress(c)) / closure.normal_coefficient(c)).max(0.0).sqrt(),
                )
            })
        },
        z_star,
        State::<1>::new(0.0),
        &[z_star + width],
    )?;
    let jump_ode = -descent.y[0][0];
    let velochute_error = relative(jump, jump_ode).max(tzz);
    let numeric_width = solver.layer_width(phi_w)?.value;
    let denschute_error = relative(numeric_width, width).max(txz).max(momentum);
    // eq. eq:phic against the solver's ODE.
    let phic = profile
        .z
        .iter()
        .zip(&profile.gap)
        .map(|(&z, &gap)| Ok((relative(gap, chute::compaction(p, pressure, z)?.gap), z)));
    let (phic_error, phic_at) = worst(phic.collect::<Result<Vec<_>>>()?);
    // The width as the root of the closed-form profile, against the printed logarithm.
    let plug = chute::plug_compaction(p, pressure)?;
    let wall_gap = p.phi_max - phi_w;
    let reach = |z: f64| chute::compaction(p, pressure, z).map_or(f64::NAN, |c| c.gap - wall_gap);
    // Bracket by stepping out from the plug edge in steps of L*/100.
    let mut far = z_star;
    while reach(far) < 0.0 {
        far += 0.01 * l_star;
    }
    let z_wall = Brent::default().find(reach, z_star, far)?.value;
    let printed_width = l_star * ((p.phi_max / phi_w - 1.0) / (p.phi_max / plug.phi - 1.0)).ln();
    let width_error = relative(printed_width, z_wall - z_star).max(relative(width, z_wall - z_star));
    let setting = "P = 3, φw = 0.55";
    Ok(vec![
        row(
            "eq. velochute",
            "(D/g)^{1/2} ∂V/∂z = −((F(φ*) − F(φ))/μN(φ))^{1/2} in the shear layer",
            "DOP853 in z of eq. velochute on the eq. eq:phic profile against the chute solver's \
             quadrature of Vplug − Vw; residual of eq. tzzbis (P = μN V′² + F) on the solver's profile",
            format!(
                "{setting}: Vplug − Vw = {jump_ode:.14} (ODE in z), {jump:.14} (solver); tzzbis residual {tzz:.1e}"
            ),
            verdict(velochute_error, 1e-8, "eq. velochute", &format!("{velochute_error:.1e}")),
            true,
        ),
        row(
            "eq. denschute",
            "D ∂φ/∂z = φ/∂φ[(μ + μT/μN) F(φ*) − (μT/μN) F(φ)]",
            "the solver's width ∫ −J′ dφ/φ (tanh-sinh) against the closed form; residuals of eq. txz and \
             of dτxz/dz = φ on the solver's profile (Richardson differences)",
            format!(
                "{setting}: zw − z* = {numeric_width:.14} (solver), {width:.14} (closed form); txz residual \
                 {txz:.1e}, momentum residual {momentum:.1e}"
            ),
            verdict(denschute_error, 1e-8, "eq. denschute", &format!("{denschute_error:.1e}")),
            true,
        ),
        row(
            "eq. eq:phic",
            "φ(z) = φM/(1 + (φM/φ* − 1) e^{(z − z*)/L*}) for z* < z < zw",
            "DOP853 on eq. denschute (the chute solver, 801 points) against the closed form",
            format!("{setting}: largest relative error of u {phic_error:.1e} (at z = {phic_at:.3})"),
            verdict(phic_error, 1e-10, "eq. eq:phic", &format!("{phic_error:.1e}")),
            true,
        ),
        row(
            "shear-layer width",
            "(zw − z*)/L* = ln((φM/φw − 1)/(φM/φ* − 1)), L* = μT F0/(μN φM)",
            "Brent root of φ(z) = φw on the eq. eq:phic profile",
            format!("{setting}: root gives {:.15}, printed formula {printed_width:.15}", z_wall - z_star),
            verdict(width_error, 1e-12, "width", &format!("{width_error:.1e}")),
            true,
        ),
    ])
}

/// eq. (eq:fit): the chute fit against the solver's relative velocity.
fn chute_fit(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (pressure, phi_w) = (3.0, 0.55);
    let solver = ChuteSolver::new(&closure, pressure)?;
    let (error, z) = solver.fit_error(phi_w, 801)?;
    let z_star = solver.plug_half_width();
    let l_star = chute::layer_length(p)?;
    let at = format!("z = {z:.3} ((z − z*)/L* = {:.2})", (z - z_star) / l_star);
    Ok(row(
        "eq. eq:fit",
        "(V − Vw)/(Vplug − Vw) ≈ 1 − ((φ* − φ)/(φ* − φw))^{3/2}",
        "ChuteSolver::fit_error: the fit against the solver's relative velocity on 801 points, P = 3, φw = 0.55",
        format!("max |fit − exact| = {error:.4} at {at}"),
        Status::Approximation { max_error: error, at },
        false,
    ))
}

/// z*: the numeric plug edge where τxz = μP.
fn plug_edge(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let pressure = 3.0;
    let plug = chute::plug_compaction(p, pressure)?;
    let friction = closure.friction(plug);
    // τxz = ∫₀ᶻ φ dξ with φ = φ* in the plug, stopped where it reaches μ(φ*) P.
    let rise = Dop853::default().solve_until(
        |_z, _y: &State<1>| State::<1>::new(plug.phi),
        |_z, y: &State<1>| y[0] - friction * pressure,
        0.0,
        State::<1>::new(0.0),
        &[100.0],
    )?;
    let edge = rise.event.map(|e| e.x).ok_or_else(|| Error::NoSolution("τxz never reaches μP".into()))?;
    let printed = friction * closure.contact_stress(plug) / plug.phi;
    let solver = ChuteSolver::new(&closure, pressure)?.plug_half_width();
    let error = relative(printed, edge).max(relative(solver, edge));
    Ok(row(
        "z*",
        "z*/D = μ(φ*) F(φ*)/φ*, with P = ρgD F(φ*)",
        "DOP853 on dτxz/dz = φ* from the mid-plane with an event at τxz = μP; the chute solver's Brent φ*",
        format!("P = 3: event at z = {edge:.15}, printed {printed:.15}, solver {solver:.15}"),
        verdict(error, 1e-12, "z*", &format!("{error:.1e}")),
        true,
    ))
}

/// The wall compaction of Fig. 8, φw/φM = 0.7, against the dense range φw > φm.
fn figure_8_wall(p: &Params) -> Result<Check> {
    let two_d = Params::two_d();
    let (wall_3d, wall_2d) = (0.7 * p.phi_max, 0.7 * two_d.phi_max);
    let rejected =
        VerticalChute::new(p, 3.0, wall_3d).is_err() && VerticalChute::new(&two_d, 3.0, wall_2d).is_err();
    Ok(row(
        "Fig. 8 φw/φM = 0.7",
        "Fig. 8 uses φw/φM = 0.7, while the text needs φw > φm for the flow to be dense up to the plates",
        "φw = 0.7 φM with the 3D and 2D parameter sets, against φm; VerticalChute::new",
        format!(
            "φw = {wall_3d:.3} < φm = {} (3D), φw = {wall_2d:.2} < φm = {} (2D); rejected by the solver: {rejected}",
            p.phi_m, two_d.phi_m
        ),
        Status::Disagrees {
            paper: "φw/φM = 0.7 with φw > φm".into(),
            computed: format!("φw = {wall_3d:.3} < φm = {} (3D)", p.phi_m),
        },
        false,
    ))
}

// ---------------------------------------------------------------------------------------
// The angle range and the scalings of section 4.

/// θmin < θ < θmax: flow just inside, an error just outside, K and s change sign.
fn angle_range(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (low, high) = (heap::theta_min(p)?, heap::theta_max(p)?);
    let s = |t: f64| t.sin() - p.mu * t.cos();
    let k = |t: f64| 1.0 - p.dilatancy * (t.tan() - p.mu);
    let s_root = Brent::default().find(s, 0.0, 1.0)?.value;
    let k_root = Brent::default().find(k, low, 1.5)?.value;
    let d = 1e-9;
    let flows = |t: f64| Heap::new(p, t).is_ok() && FreeSurface::new(&closure, t).is_ok();
    let inside = flows(low + d) && flows(high - d);
    let outside = !flows(low - d) && !flows(high + d);
    let signs = s(low - d) < 0.0 && s(low + d) > 0.0 && k(high - d) > 0.0 && k(high + d) < 0.0;
    let error = (s_root - low).abs().max((k_root - high).abs());
    let computed = format!(
        "θmin = {:.10}°, θmax = {:.10}° (μ = 0.36, μN/μT = 4.7); roots of s and K by Brent off by \
         {error:.1e} rad; flows at ±1e-9 rad inside: {inside}, errors outside: {outside}; sign changes: {signs}",
        low.to_degrees(),
        high.to_degrees()
    );
    let status = if inside && outside && signs {
        verdict(error, 1e-14, "θ range", &format!("{error:.1e}"))
    } else {
        Status::Disagrees { paper: "flow exactly on (θmin, θmax)".into(), computed: computed.clone() }
    };
    Ok(row(
        "angle range",
        "a stationary flow exists for θmin < θ < θmax, tanθmin = μ, tanθmax = μ + μT/μN",
        "Brent roots of s(θ) = sinθ − μ cosθ and K(θ) = 1 − (μN/μT)(tanθ − μ); Heap and FreeSurface \
         built 1e-9 rad inside and outside the bounds",
        computed,
        status,
        true,
    ))
}

/// L ~ Q^{2/5}: the local exponent d ln L/d ln Q across the angle range.
fn thickness_flux_scaling(p: &Params) -> Result<Check> {
    let (low, high) = (heap::theta_min(p)?, heap::theta_max(p)?);
    let mut report = Vec::new();
    let mut largest = (0.0, 0.0);
    for fraction in [0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999] {
        let theta = low + fraction * (high - low);
        let step = 0.01 * f64::min(fraction, 1.0 - fraction) * (high - low);
        let ln_l = |t: f64| Ok(Heap::new(p, t)?.thickness().ln());
        let ln_q = |t: f64| Ok(Heap::new(p, t)?.flux().ln());
        let exponent = derivative(ln_l, theta, step)? / derivative(ln_q, theta, step)?;
        report.push(format!("{:.1}%: {exponent:.3}", 100.0 * fraction));
        if fraction >= 0.25 && (exponent - 0.4).abs() > largest.0 {
            largest = ((exponent - 0.4).abs(), theta);
        }
    }
    Ok(row(
        "L ~ Q^(2/5)",
        "\"our model predicts L ~ (Q_heap)^{2/5} when θ is not close to θmin\"",
        "local exponent d ln L/d ln Q by Richardson differences in θ (eqs. ltetha, qheap), at fractions of \
         (θmin, θmax); the deviation from 2/5 is taken over fractions ≥ 25%",
        format!("{}: 0 as θ → θmin, 2/5 only as θ → θmax (K → 0 dominates s)", report.join(", ")),
        Status::Approximation { max_error: largest.0, at: format!("θ = {:.2}°", largest.1.to_degrees()) },
        false,
    ))
}

/// The Bagnold-like region near the surface: V(0) − V(z) ∝ z^{3/2}.
fn bagnold_region(p: &Params) -> Result<Check> {
    let theta = default_theta();
    let heap = Heap::new(p, theta)?;
    let l = heap.thickness();
    // V(0) − V(z) ∝ ∫ from φm to φ(z), positive pieces from the surface side (eq. vprof).
    let drop = |t: f64| -> Result<f64> {
        let gap = heap.compaction(t.exp() * l)?.gap;
        Ok(paper_heap_integral(p, 1, gap, p.delta()).value.ln())
    };
    let mut report = Vec::new();
    let mut at_edge = 0.0;
    for ratio in [1e-3, 1e-2, 0.05, 0.1, 0.2, 0.5, 1.0] {
        let exponent = derivative(drop, f64::ln(ratio), 0.05)?;
        report.push(format!("z/L = {ratio}: {exponent:.4}"));
        if ratio == 0.2 {
            at_edge = exponent;
        }
    }
    Ok(row(
        "Bagnold region z/L ≲ 0.2",
        "a Bagnold-like region of inverse concavity for z/L ≲ 0.2 (V(0) − V ∝ z^{3/2})",
        "local exponent d ln(V(0) − V(z))/d ln z, V(0) − V by tanh-sinh of eq. vprof's integrand from φm to φ(z)",
        format!("{}: → 3/2 at the surface", report.join(", ")),
        Status::Approximation { max_error: (at_edge - 1.5).abs(), at: "z/L = 0.2".into() },
        false,
    ))
}

/// The exponential tail: V ∝ z^{1/2} e^{−z/L} deep down.
fn exponential_tail(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let theta = default_theta();
    let flow = paper_closure_flow(&closure, theta)?;
    let l = Heap::new(p, theta)?.thickness();
    let mut report = Vec::new();
    let mut at_two = 0.0;
    for ratio in [2.0, 5.0, 10.0, 20.0] {
        let h = 0.05 * ratio * l;
        let profile = flow.profile(&stencil(ratio * l, h))?;
        let ln_v: Vec<f64> = profile.velocity.iter().map(|v| v.ln()).collect();
        let rate = -l * richardson(&ln_v, h);
        // The algebraic prefactor: d ln(V e^{z/L})/d ln z.
        let prefactor = (1.0 - rate) * ratio;
        report.push(format!("z/L = {ratio}: −L d ln V/dz = {rate:.4}, prefactor exponent {prefactor:.3}"));
        if ratio == 2.0 {
            at_two = rate;
        }
    }
    Ok(row(
        "exponential tail z/L ≳ 2",
        "the relative velocity profile is exponential-like for z/L ≳ 2",
        "local decay rate −L d ln V/dz on the general solver's profile (Richardson differences)",
        format!("{}: V ∝ z^{{1/2}} e^{{−z/L}}, exponential with an algebraic prefactor", report.join("; ")),
        Status::Approximation { max_error: (at_two - 1.0).abs(), at: "z/L = 2 (rate vs 1)".into() },
        false,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powers_of_ten_round_up() {
        assert_eq!(round_up_to_power_of_ten(3e-15), 1e-14);
        assert_eq!(round_up_to_power_of_ten(1e-14), 1e-14);
        assert_eq!(round_up_to_power_of_ten(0.0), 1e-16);
    }

    #[test]
    fn richardson_is_sixth_order() {
        let error = |h: f64| {
            (richardson(&stencil(1.0, h).iter().map(|x| x.exp()).collect::<Vec<_>>(), h) - 1f64.exp()).abs()
        };
        let ratio = error(0.2) / error(0.1);
        assert!(ratio > 50.0 && ratio < 80.0, "{ratio}"); // 2⁶ = 64
    }
}
