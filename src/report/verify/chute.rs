//! Rows of the vertical chute (section 5): eqs. (velochute), (denschute), (eq:phic), the
//! shear-layer width, the fit eq. (eq:fit) and the plug edge z*.

use super::support::{
    approximation, pick, relative, richardson, row, verdict, within, worst, Check, APPROXIMATE,
};
use crate::analytic::chute::{self, VerticalChute};
use crate::error::{Error, Result};
use crate::model::{Closure, Compaction, PaperClosure, Params};
use crate::numeric::flows::chute::ChuteSolver;
use crate::numeric::ode::{Dop853, State};
use crate::numeric::roots::Brent;

/// The chute rows' pressure load P = 3 and wall compaction: φw = 0.55 when φm < 0.55 < φ*,
/// else the middle of (φm, φ*), with the note saying so.
fn wall(p: &Params) -> Result<(f64, f64, String)> {
    let (pressure, preferred) = (3.0, 0.55);
    let plug = chute::plug_compaction(p, pressure)?;
    let valid = VerticalChute::new(p, pressure, preferred).is_ok();
    let (phi_w, note) = pick("φw", preferred, valid, 0.5 * (p.phi_m + plug.phi), "(φm, φ*)");
    Ok((pressure, phi_w, note))
}

/// eqs. (velochute), (denschute), (eq:phic) and the shear-layer width.
pub(super) fn chute_layer(p: &Params) -> Result<Vec<Check>> {
    let closure = PaperClosure::new(*p)?;
    let (pressure, phi_w, note) = wall(p)?;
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
        if i < 4 || i + 4 >= profile.z.len() {
            // The layer is too thin against the plug for the nine-point stencil there.
            return Err(Error::InvalidInput {
                name: "φw",
                reason: format!(
                    "the shear layer at φw = {} (zw − z* = {} against z* = {}) spans fewer than the \
                     nine points of the derivative stencil on the {points}-point profile",
                    crate::format::rounded(phi_w, 6),
                    crate::format::rounded(width, 4),
                    crate::format::rounded(z_star, 4)
                ),
            });
        }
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
    let setting = format!("{note}P = {pressure}, φw = {phi_w}");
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
pub(super) fn chute_fit(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (pressure, phi_w, note) = wall(p)?;
    let solver = ChuteSolver::new(&closure, pressure)?;
    let (error, z) = solver.fit_error(phi_w, 801)?;
    let z_star = solver.plug_half_width();
    let l_star = chute::layer_length(p)?;
    let at = format!("z = {z:.3} ((z − z*)/L* = {:.2})", (z - z_star) / l_star);
    Ok(row(
        "eq. eq:fit",
        "(V − Vw)/(Vplug − Vw) ≈ 1 − ((φ* − φ)/(φ* − φw))^{3/2}",
        &format!(
            "ChuteSolver::fit_error: the fit against the solver's relative velocity on 801 points, \
             P = {pressure}, φw = {phi_w}"
        ),
        format!(
            "{note}max |fit − exact| = {error:.4} at {at}, {} the {:.0} % of Vplug − Vw of an approximation",
            within(error),
            100.0 * APPROXIMATE
        ),
        approximation(error, at, "eq. eq:fit fits (V − Vw)/(Vplug − Vw)"),
        false,
    ))
}

/// z*: the numeric plug edge where τxz = μP.
pub(super) fn plug_edge(p: &Params) -> Result<Check> {
    let closure = PaperClosure::new(*p)?;
    let (pressure, _, _) = wall(p)?;
    let plug = chute::plug_compaction(p, pressure)?;
    let friction = closure.friction(plug);
    if friction * pressure == 0.0 {
        return Err(Error::InvalidInput {
            name: "mu",
            reason: "μ = 0 gives no plug (z* = 0): there is no edge to locate".to_string(),
        });
    }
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
        format!("P = {pressure}: event at z = {edge:.15}, printed {printed:.15}, solver {solver:.15}"),
        verdict(error, 1e-12, "z*", &format!("{error:.1e}")),
        true,
    ))
}
