//! Rows of plane shear with gravity (section 4): the lengths L0 and L of the static and
//! moving profiles, and the consequences of mass conservation for φ(0) and φ(h).

use super::support::{pick, relative, row, verdict, Check, Status};
use crate::analytic::gravity;
use crate::error::{Error, Result};
use crate::model::{PaperClosure, Params};
use crate::numeric::flows::gravity::{GravityShear, ShearState};
use crate::numeric::quad::TanhSinh;
use crate::numeric::roots::{expand_bracket, Brent};

/// The rows' rest compaction φ0(0): `preferred` inside (φm, φM), else φm + `fraction` Δ.
fn rest_compaction(p: &Params, preferred: f64, fraction: f64) -> (f64, String) {
    let inside = p.phi_m < preferred && preferred < p.phi_max;
    pick("φ0(0)", preferred, inside, p.phi_m + fraction * p.delta(), "(φm, φM)")
}

/// The shear stress of a layer that moves all the way down: `preferred` when it does, else the
/// first doubling of it that does, with a note saying so.
fn moving_stress(closure: &PaperClosure, h: f64, phi0: f64, preferred: f64) -> Result<(f64, String)> {
    let mut s = preferred;
    for _ in 0..30 {
        if GravityShear::new(closure, h, phi0, s)?.solve()?.state == ShearState::Moving {
            let note = if s == preferred {
                String::new()
            } else {
                format!("S = {s} (at S = {preferred} the layer does not move all the way down); ")
            };
            return Ok((s, note));
        }
        s *= 2.0;
    }
    Err(Error::NoSolution(format!(
        "gravity shear h = {h}, φ0(0) = {phi0}: no S up to {s} moves the whole layer"
    )))
}

/// L0 and L: e-folding of the static and moving profiles of the gravity solver.
pub(super) fn gravity_lengths(p: &Params) -> Result<Check> {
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
    let ((rest_phi0, rest_note), (moving_phi0, moving_note)) =
        (rest_compaction(p, 0.55, 1.0 / 3.0), rest_compaction(p, 0.6, 2.0 / 3.0));
    let (s, s_note) = moving_stress(&closure, 30.0 * l, moving_phi0, 20.0)?;
    let rest = folding(30.0 * l0, rest_phi0, 0.0, ShearState::Static)?;
    let moving = folding(30.0 * l, moving_phi0, s, ShearState::Moving)?;
    let error = relative(rest, l0).max(relative(moving, l));
    Ok(row(
        "L0 and L",
        "static profile of length L0 = F0 D/φM; moving profile of length L = L0/(1 + μ μN/μT)",
        &format!(
            "e-folding of u between the last two points of the gravity solver's profiles (static: \
             h = 30 L0, φ0(0) = {rest_phi0}, S = 0; moving: h = 30 L, φ0(0) = {moving_phi0}, S = {s})"
        ),
        format!("{rest_note}{moving_note}{s_note}static {rest:.12} vs L0 = {l0:.12}; moving {moving:.12} vs L = {l:.12}"),
        verdict(error, 1e-9, "L0, L", &format!("{error:.1e}")),
        true,
    ))
}

/// Mass conservation with gravity: φ(0) < φ0(0), φ(h) > φ0(h), and where φ(0) < φm.
pub(super) fn mass_conservation(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    if 1.0 + p.mu * p.dilatancy == 1.0 {
        // L = L0/(1 + μ μN/μT) = L0 in f64: the statement's premise L < L0 fails.
        return Err(Error::InvalidInput {
            name: "mu",
            reason: format!(
                "μ μN/μT = {} leaves L = L0/(1 + μ μN/μT) = L0, so the premise L < L0 fails \
                 (it needs μ > 0 and μN/μT > 0 with μ μN/μT above 1e-16)",
                crate::format::shortest(p.mu * p.dilatancy)
            ),
        });
    }
    let h = 10.0;
    let (phi0, phi0_note) = rest_compaction(p, 0.55, 1.0 / 3.0);
    let (s, s_note) = moving_stress(&closure, h, phi0, 10.0)?;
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
    let h_m = match expand_bracket(below, 1.0, 1.0, 1.5, 60) {
        Ok((a, b)) => Some(Brent::default().find(below, a, b)?.value),
        Err(_) => None, // φ(0) stays above φm for every h the bracket reached
    };
    let lambda = 1.0 + p.mu * p.dilatancy;
    let phi0_min = p.phi_max * (p.phi_m / p.phi_max).powf(1.0 / lambda);
    // φ0(0) = φm: φ(0) at a few depths of layer.
    let loosest: Vec<f64> = [0.1, 1.0, 10.0, 100.0]
        .iter()
        .map(|&height| gravity::phi_top_uniform(p, height, p.phi_m).map_or(f64::NAN, |c| c.phi))
        .collect();
    let loosest_below = loosest.iter().all(|&phi| phi < p.phi_m);
    let computed = format!(
        "{phi0_note}{s_note}h = {h}, φ0(0) = {phi0}, S = {s} ({:?}): φ(0) = {top:.12} {} φ0(0) = {phi0} \
         [{looser_top}], φ(h) = {:.12} {} φ0(h) = {:.12} [{denser_bottom}]; ∫φ − ∫φ0 relative \
         {mass_error:.1e} (tanh-sinh of the closed-form profiles through the solver's φ(0)); closed-form \
         φ(0) {uniform:.12}. Not in the paper: {}, and for every deep enough layer when φ0(0) < \
         φM (φm/φM)^{{1/(1 + μ μN/μT)}} = {phi0_min:.4}; with φ0(0) = φm it is {} φm at h = 0.1, 1, 10, 100",
        solution.state,
        if looser_top { "<" } else { "≥" },
        solution.phi_bottom.phi,
        if denser_bottom { ">" } else { "≤" },
        rest_bottom.phi,
        match h_m {
            Some(h_m) => format!("φ(0) < φm = {} once h > {h_m:.4} (φ0(0) = {phi0})", p.phi_m),
            None => format!("φ(0) stays ≥ φm = {} for every h (φ0(0) = {phi0})", p.phi_m),
        },
        if loosest_below { "below" } else { "not everywhere below" }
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
