//! The heap's scenes (`flow = "heap"`): velocity and compaction profiles, the flux and
//! thickness against θ, and the error of the paper's fit (eq. vsimpl) against the exact profile.
//!
//! Its rows of [`super::layouts`] are [`LAYOUTS`]; how tested: `tests/scenes.rs` and
//! `granshear reproduce` (byte-identical reports in CI).

use super::{panel, paper_only, series, Layout, LayoutSpec, Output, Run, Scene, SceneFlow, THETA};
use crate::asymptotics::heap_surface;
use crate::error::Result;
use crate::model::inputs::Input;
use crate::numeric::flows::free_surface::FreeSurface;
use crate::report::figure::{Panel, Role};
use crate::report::rheology_panels::heap_statement;

/// The (flow, layout) rows drawn here.
pub(super) const LAYOUTS: &[LayoutSpec] = &[
    LayoutSpec {
        flow: SceneFlow::Heap,
        layout: Layout::Profiles,
        outputs: &[
            Output::Velocity,
            Output::VelocityFit,
            Output::Compaction,
            Output::VelocityLoss,
            Output::AbsoluteVelocity,
            Output::MuI,
        ],
        general: &[Output::Velocity, Output::AbsoluteVelocity, Output::MuI],
        reads: &[Input::Theta],
        sweeps: Some(Input::Theta),
        column_per: None,
        draw: Scene::heap_profiles,
    },
    LayoutSpec {
        flow: SceneFlow::Heap,
        layout: Layout::Sweep,
        outputs: &[Output::Flux, Output::Thickness],
        general: &[],
        reads: &[Input::Theta],
        sweeps: Some(Input::Theta),
        column_per: None,
        draw: Scene::heap_sweep,
    },
    LayoutSpec {
        flow: SceneFlow::Heap,
        layout: Layout::FitError,
        outputs: &[Output::VelocityFit],
        general: &[],
        reads: &[Input::Theta],
        sweeps: Some(Input::Theta),
        column_per: None,
        draw: Scene::heap_fit_error,
    },
];

impl Scene {
    /// V/V(0), its fit (eq. vsimpl) and the reduced compaction against z/L(θ), one curve per
    /// θ; the velocity loss near the surface and V/√(gD) against z/D when asked.
    fn heap_profiles(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let mut curves = Vec::new();
        let mut compaction = Vec::new();
        let mut loss = Vec::new();
        let mut absolute = Vec::new();
        for theta in self.cases(Input::Theta)? {
            let heap = run.heap(theta)?;
            let l = match &heap {
                Some(heap) => heap.thickness(),
                None => FreeSurface::new(&run.closure, theta.to_radians())?.depth_scale(),
            };
            let zeta = self.grid(self.extent.unwrap_or(5.0));
            let depths: Vec<f64> = zeta.iter().map(|x| x * l).collect();
            let tag = format!("θ = {theta}°");
            let profile = if [Output::Velocity, Output::VelocityLoss, Output::AbsoluteVelocity]
                .iter()
                .any(|&o| self.wants(o))
            {
                let profile = FreeSurface::new(&run.closure, theta.to_radians())?.profile(&depths)?;
                run.evaluations += u64::from(profile.evaluations);
                Some(profile)
            } else {
                None
            };
            if let (true, Some(profile)) = (self.wants(Output::Velocity), &profile) {
                let v0 = profile.velocity[0];
                let points = zeta.iter().zip(&profile.velocity).map(|(&x, &v)| (x, v / v0)).collect();
                curves.push(
                    series(format!("V/V(0), exact, {tag}"), points, false).with_parameter(THETA, theta),
                );
            }
            if let (true, Some(profile)) = (self.wants(Output::AbsoluteVelocity), &profile) {
                let points = depths.iter().copied().zip(profile.velocity.iter().copied()).collect();
                absolute.push(series(format!("V, {tag}"), points, false).with_parameter(THETA, theta));
            }
            if let (true, Some(profile)) = (self.wants(Output::VelocityLoss), &profile) {
                // z = 0 has no place on the log axis; the law is the leading term of
                // heap_surface::velocity_loss, its coefficient exact (not fitted).
                let heap = paper_only(&heap)?;
                let v0 = profile.velocity[0];
                let below: Vec<_> =
                    zeta.iter().zip(&depths).zip(&profile.velocity).filter(|((&x, _), _)| x > 0.0).collect();
                let exact = below.iter().map(|((&x, _), &v)| (x, (v0 - v) / v0)).collect();
                let law = below
                    .iter()
                    .map(|((&x, &z), _)| Ok((x, heap_surface::velocity_loss(heap, z)?.leading / v0)))
                    .collect::<Result<_>>()?;
                loss.push(
                    series(format!("(V(0) − V)/V(0), exact, {tag}"), exact, false)
                        .with_parameter(THETA, theta),
                );
                loss.push(
                    series(format!("z^{{3/2}} law (Bagnold layer), {tag}"), law, true)
                        .with_parameter(THETA, theta)
                        .with_role(Role::Law),
                );
            }
            if self.wants(Output::VelocityFit) {
                let heap = paper_only(&heap)?;
                let points = zeta
                    .iter()
                    .zip(&depths)
                    .map(|(&x, &z)| Ok((x, heap.velocity_fit(z)?)))
                    .collect::<Result<_>>()?;
                curves.push(
                    series(format!("fit, eq. (12), {tag}"), points, true)
                        .with_parameter(THETA, theta)
                        .with_role(Role::Fit),
                );
            }
            if self.wants(Output::Compaction) {
                let heap = paper_only(&heap)?;
                let points = zeta
                    .iter()
                    .zip(&depths)
                    .map(|(&x, &z)| Ok((x, heap.reduced_compaction(z)?)))
                    .collect::<Result<_>>()?;
                compaction.push(
                    series(format!("(φ − φ_{{m}})/(φ_{{M}} − φ_{{m}}), {tag}"), points, false)
                        .with_parameter(THETA, theta),
                );
            }
        }
        if self.wants(Output::MuI) {
            run.notes.push(heap_statement(&self.mu_i.params()?, &self.cases(Input::Theta)?)?);
        }
        let mut panels = Vec::new();
        // A zoom near the surface (extent below one L) draws velocity and compaction on
        // axes of their own, so that each narrows to its range there.
        let zoom = self.extent.is_some_and(|e| e < 1.0);
        if zoom || curves.is_empty() || compaction.is_empty() {
            if !curves.is_empty() {
                panels.push(panel("z/L(θ)", "V/V(0)", curves));
            }
            if !compaction.is_empty() {
                panels.push(panel("z/L(θ)", "(φ − φ_{m})/(φ_{M} − φ_{m})", compaction));
            }
        } else {
            curves.extend(compaction);
            panels.push(panel("z/L(θ)", "V/V(0), (φ − φ_{m})/(φ_{M} − φ_{m})", curves));
        }
        if !loss.is_empty() {
            panels.push(panel("z/L(θ)", "(V(0) − V)/V(0)", loss).log_x().log_y());
        }
        if !absolute.is_empty() {
            panels.push(panel("z/D (free surface at 0)", "V/√(gD)", absolute));
        }
        Ok(panels)
    }

    /// Q_heap and l(θ) against the swept θ (closed forms).
    fn heap_sweep(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let thetas = self.cases(Input::Theta)?;
        let heaps = thetas.iter().map(|&t| paper_only(&run.heap(t)?).cloned()).collect::<Result<Vec<_>>>()?;
        let mut curves = Vec::new();
        if self.wants(Output::Flux) {
            let points = thetas.iter().zip(&heaps).map(|(&t, h)| (t, h.flux())).collect();
            curves.push(series("Q_{heap}/(D√(gD))".to_string(), points, false));
        }
        if self.wants(Output::Thickness) {
            let points =
                thetas.iter().zip(&heaps).map(|(&t, h)| (t, run.params.phi_max * h.thickness())).collect();
            curves.push(series("ℓ(θ) = φ_{M} L(θ)/D".to_string(), points, false));
        }
        Ok(vec![panel("θ/°", "Q_{heap}/(D√(gD)), ℓ(θ)", curves).log_y()])
    }

    /// The fit of eq. (12) minus the exact V/V(0), one curve per θ.
    fn heap_fit_error(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let mut curves = Vec::new();
        for theta in self.cases(Input::Theta)? {
            let heap = run.heap(theta)?;
            let heap = paper_only(&heap)?;
            let zeta = self.grid(self.extent.unwrap_or(5.0));
            let depths: Vec<f64> = zeta.iter().map(|x| x * heap.thickness()).collect();
            let profile = FreeSurface::new(&run.closure, theta.to_radians())?.profile(&depths)?;
            run.evaluations += u64::from(profile.evaluations);
            let v0 = profile.velocity[0];
            let points = zeta
                .iter()
                .zip(&depths)
                .zip(&profile.velocity)
                .map(|((&x, &z), &v)| Ok((x, heap.velocity_fit(z)? - v / v0)))
                .collect::<Result<_>>()?;
            curves.push(
                series(format!("fit (12) − exact, θ = {theta}°"), points, false)
                    .with_parameter(THETA, theta)
                    .with_role(Role::Fit),
            );
        }
        Ok(vec![panel("z/L(θ)", "V/V(0): fit − exact", curves)])
    }
}
