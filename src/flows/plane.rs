//! Plane shear without gravity (section "Without gravity"), as one problem: a layer of
//! uniform compaction φ0 under shear stress S. For any closure the balance is algebraic
//! (eqs. tzzbis, txz at fixed φ0): P = ((μN/μT) S + F)/(1 + μ μN/μT) and
//! γ̇ = μT^{−1/2} (S − μP)^{1/2} where S > μF, else P = F and γ̇ = 0.

use super::estimate::Estimate;
use super::problem::FlowProblem;
use super::quantity::Evaluation;
use super::request::{Request, Rheology};
use super::spec::{flow, ProfileCompute, ProfileGrid, ProfileSpec};
use crate::analytic::plane::PlaneShear;
use crate::error::{check, Range, Result};
use crate::model::inputs::Input;
use crate::model::{AnyClosure, Closure, ClosureSpec, Compaction, Params};
use crate::numeric::flows::friction_law::{max_inertial_number, plane_effective_friction};
use crate::numeric::flows::profile::Profile;
use crate::numeric::grid::uniform_grid;

/// Plane shear of a layer at φ0 under S, for a closure.
///
/// ```
/// use granshear::{Params, flows::{plane::PlaneFlow, FlowProblem}, model::ClosureSpec};
/// let plane = PlaneFlow::new(&Params::default(), ClosureSpec::Paper, 0.6, 1.5)?;
/// let (exact, general) = (plane.closed_form().unwrap()?, plane.solve()?);
/// assert!((general.pressure.value / exact.pressure.value - 1.0).abs() < 1e-14);
/// assert!((general.shear_rate.value / exact.shear_rate.value - 1.0).abs() < 1e-14);
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct PlaneFlow<C: Closure = AnyClosure> {
    closure: C,
    compaction: Compaction,
    s: f64,
    closed: Option<PlaneShear>,
}

/// What plane shear gives.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PlaneSolution {
    /// P(S), the plate pressure.
    pub pressure: Estimate,
    /// dV/dz, the uniform shear rate (0 at rest).
    pub shear_rate: Estimate,
    /// S/P, the effective friction.
    pub friction: Estimate,
}

impl PlaneFlow<AnyClosure> {
    /// φm < φ0 < φM, S ≥ 0.
    ///
    /// ```
    /// use granshear::{Params, flows::plane::PlaneFlow, model::ClosureSpec};
    /// assert!(PlaneFlow::new(&Params::default(), ClosureSpec::Paper, 0.65, 1.0).is_err());
    /// ```
    pub fn new(params: &Params, spec: ClosureSpec, phi0: f64, s: f64) -> Result<Self> {
        let closed = if spec.is_paper() { Some(PlaneShear::new(params, phi0, s)?) } else { None };
        let flow = PlaneFlow::with_closure(spec.build(params)?, phi0, s)?;
        Ok(PlaneFlow { closed, ..flow })
    }
}

impl<C: Closure> PlaneFlow<C> {
    /// Any closure (no closed form).
    pub fn with_closure(closure: C, phi0: f64, s: f64) -> Result<Self> {
        let dense = Range::open(closure.phi_m(), closure.phi_max());
        check("phi0", phi0, dense, "(phi_m, phi_max)")?;
        check("s", s, Range::at_least(0.0), "")?;
        let compaction = Compaction::from_phi(closure.phi_max(), phi0);
        Ok(PlaneFlow { closure, compaction, s, closed: None })
    }
}

impl<C: Closure> FlowProblem for PlaneFlow<C> {
    type Solution = PlaneSolution;

    /// The closed forms of the paper's closure.
    fn closed_form(&self) -> Option<Result<PlaneSolution>> {
        self.closed.map(|plane| {
            Ok(PlaneSolution {
                pressure: Estimate::exact(plane.pressure()),
                shear_rate: Estimate::exact(plane.shear_rate()),
                friction: Estimate::exact(plane.friction()),
            })
        })
    }

    /// The algebraic balance for any closure (see the module docs); it does not fail.
    fn solve(&self) -> Result<PlaneSolution> {
        let (cl, c, s) = (&self.closure, self.compaction, self.s);
        let rest = cl.contact_stress(c);
        let (pressure, rate) = if s <= cl.friction(c) * rest {
            (rest, 0.0)
        } else {
            let ratio = cl.dilatancy(c);
            let pressure = (ratio * s + rest) / (1.0 + cl.friction(c) * ratio);
            (pressure, cl.shear_mobility(c) * (s - cl.friction(c) * pressure).max(0.0).sqrt())
        };
        Ok(PlaneSolution {
            pressure: Estimate::exact(pressure),
            shear_rate: Estimate::exact(rate),
            friction: Estimate::exact(s / pressure),
        })
    }
}

flow! {
    /// The registration of plane shear without gravity: P(S), γ̇, S/P of the paper's closure,
    /// the friction law μ_eff(I) of any closure, and the profile.
    pub static FLOW = "plane", Rheology::Paper, profile: Some(ProfileSpec {
        inputs: &[Input::Phi0, Input::S, Input::H],
        method: "closed form (section Without gravity)",
        depth: false,
        compute: ProfileCompute::ClosedForm {
            compute: profile,
            refusal: "plane shear without gravity uses the paper's closure's closed forms",
        },
    });
    PlanePressure = "plane-pressure", [Phi0, S], Stress, "P(S), plate pressure without gravity",
        closed: pressure_closed;
    PlaneShearRate = "plane-shear-rate", [Phi0, S], ShearRate,
        "dV/dz, uniform shear rate without gravity (0 at rest)",
        closed: shear_rate_closed;
    PlaneFriction = "plane-friction", [Phi0, S], One, "S/P, effective friction without gravity",
        closed: friction_closed;
    PlaneEffectiveFriction = "plane-effective-friction", [InertialNumber, P], One,
        "μ_eff = S/P = μ + μT I², μN I² = 1 − F/P (eqs. tzzbis, txz), any closure",
        general: effective_friction;
    PlaneEffectiveCompaction = "plane-effective-compaction", [InertialNumber, P], One,
        "φ with μN(φ) I² = 1 − F(φ)/P (eq. tzzbis), any closure",
        general: effective_compaction;
    PlaneMaxInertialNumber = "plane-max-inertial-number", [P], One,
        "I_max = ((1 − F(φm)/P)/μN(φm))^½, largest I of a dense state (eq. tzzbis)",
        general: max_inertial;
}

/// The closed forms of the paper's closure at the request's φ0 and S (they validate both;
/// PlaneFlow would also build a closure, only to check the same ranges again).
fn closed_plane(request: &Request) -> Result<PlaneShear> {
    PlaneShear::new(request.params, request.need(Input::Phi0)?, request.need(Input::S)?)
}

fn pressure_closed(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        closed_plane(request)?.pressure(),
        "closed form: P(S) (section Without gravity)",
    ))
}

fn shear_rate_closed(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(closed_plane(request)?.shear_rate(), "closed form (section Without gravity)"))
}

fn friction_closed(request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        closed_plane(request)?.friction(),
        "closed form: S/P (section Without gravity)",
    ))
}

fn effective_friction<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    friction_state(closure, request, false)
}

fn effective_compaction<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    friction_state(closure, request, true)
}

fn max_inertial<C: Closure>(closure: &C, request: &Request) -> Result<Evaluation> {
    Ok(Evaluation::closed_form(
        max_inertial_number(closure, request.need(Input::P)?)?,
        "closed form in the closure: I_max^2 = (1 - F(phi_m)/P)/muN(phi_m)",
    ))
}

/// μ_eff (or φ, with `compaction`) of the plane-shear state at the request's (I, P) by
/// [`plane_effective_friction`]. The root's bracket on u = φM − φ carries over to
/// μ_eff(u) = μ(φ) + μT(φ) I² through the change of μ_eff across that bracket (plus
/// rounding), and to φ directly.
fn friction_state<C: Closure>(closure: &C, request: &Request, compaction: bool) -> Result<Evaluation> {
    let (i, p) = (request.need(Input::InertialNumber)?, request.need(Input::P)?);
    let state = plane_effective_friction(closure, i, p)?;
    let gap_error = state.gap_error_estimate;
    let (value, error) = if compaction {
        (state.compaction.phi, gap_error + 2.0 * f64::EPSILON * closure.phi_max())
    } else {
        let at = |u: f64| {
            let c = closure.at_gap(u);
            let excess = i / closure.shear_mobility(c);
            closure.friction(c) + excess * excess
        };
        let u = state.compaction.gap;
        let spread = [u - gap_error, u + gap_error]
            .into_iter()
            .filter(|&v| v > 0.0)
            .map(|v| (at(v) - state.friction).abs())
            .fold(0.0, f64::max);
        (state.friction, spread + 4.0 * f64::EPSILON * state.friction)
    };
    Ok(Evaluation::solved(value, error, "numeric: Brent on muN(phi) I^2 = 1 - F(phi)/P in u = phi_M - phi"))
}

/// The uniform profile: V from γ̇h at the upper plate to 0, for the paper's closure.
fn profile(request: &Request, grid: ProfileGrid) -> Result<Profile> {
    let (phi0, s) = (request.need(Input::Phi0)?, request.need(Input::S)?);
    let shear = PlaneShear::new(request.params, phi0, s)?;
    // V(0) = (dV/dz) h must be a finite double.
    let thickest = if shear.shear_rate() > 0.0 { f64::MAX / shear.shear_rate() } else { f64::MAX };
    let h = check(
        "h",
        request.need(Input::H)?,
        Range::open(0.0, thickest),
        "(V(0) = h dV/dz must stay below 1.8e308)",
    )?;
    let points = grid.points;
    let z = uniform_grid(0.0, h, points);
    Ok(Profile {
        velocity: z.iter().map(|&x| shear.shear_rate() * (h - x)).collect(),
        phi: vec![phi0; points],
        gap: vec![request.params.phi_max - phi0; points],
        tau_xz: vec![s; points],
        tau_zz: vec![shear.pressure(); points],
        z,
        velocity_error: 0.0,
        evaluations: 0,
        warnings: if shear.is_static() {
            vec!["S <= mu P0: the layer is at rest".to_string()]
        } else {
            vec![]
        },
    })
}
