//! The rough plate's scenes (`flow = "plate"`): profiles across the layer, and
//! Q_plate/Q_heap against h/L(θ) with the small-h law (eq. qsimp).
//!
//! Its rows of [`super::layouts`] are [`LAYOUTS`]; how tested: `tests/scenes.rs` and
//! `granshear reproduce` (byte-identical reports in CI).

use super::{panel, paper_only, series, Layout, LayoutSpec, Output, Run, Scene, SceneFlow};
use crate::analytic::plate::Plate;
use crate::error::Result;
use crate::model::inputs::Input;
use crate::numeric::flows::free_surface::FreeSurface;
use crate::numeric::flows::profile::uniform_grid;
use crate::report::figure::{Panel, Role};

/// The (flow, layout) rows drawn here.
pub(super) const LAYOUTS: &[LayoutSpec] = &[
    LayoutSpec {
        flow: SceneFlow::Plate,
        layout: Layout::Profiles,
        outputs: &[Output::Velocity, Output::Compaction],
        general: &[Output::Velocity, Output::Compaction],
        reads: &[Input::Theta, Input::H, Input::Vs],
        sweeps: None,
        column_per: None,
        draw: Scene::plate_profiles,
    },
    LayoutSpec {
        flow: SceneFlow::Plate,
        layout: Layout::PlateRatio,
        outputs: &[Output::Flux],
        general: &[],
        reads: &[Input::Theta],
        sweeps: None,
        column_per: None,
        draw: Scene::plate_ratio,
    },
];

impl Scene {
    /// Q_plate/Q_heap (V_s = 0) against h/L(θ) from 10^{−3} to 10, exact and the h^{5/2} law
    /// (eq. qsimp).
    fn plate_ratio(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let theta = self.need(Input::Theta)?;
        let heap = run.heap(theta)?;
        let heap = paper_only(&heap)?;
        let flow = FreeSurface::new(&run.closure, theta.to_radians())?;
        let q_heap = heap.flux();
        let l = heap.thickness();
        let ratios: Vec<f64> =
            uniform_grid(-3.0, 1.0, self.points).into_iter().map(|e| 10f64.powf(e)).collect();
        let mut exact = Vec::new();
        let mut small_h = Vec::new();
        for &r in &ratios {
            let q = flow.plate_flux(r * l, 0.0)?;
            run.evaluations += u64::from(q.evaluations);
            exact.push((r, q.value / q_heap));
            small_h
                .push((r, Plate::new(&run.params, theta.to_radians(), r * l, 0.0)?.flux_small_h() / q_heap));
        }
        let curves = vec![
            series("Q_{plate}/Q_{heap}, exact, eq. (13)".to_string(), exact, false),
            series("h^{5/2} law, eq. (14)".to_string(), small_h, true).with_role(Role::Law),
        ];
        Ok(vec![panel("h/L(θ)", "Q_{plate}/Q_{heap} (V_{s} = 0)", curves).log_x().log_y()])
    }

    /// V and φ across a layer of thickness h on a plate moving at V_s.
    fn plate_profiles(&self, run: &mut Run) -> Result<Vec<Panel>> {
        let theta = self.need(Input::Theta)?;
        let h = self.need(Input::H)?;
        let vs = self.need(Input::Vs)?;
        let profile = FreeSurface::new(&run.closure, theta.to_radians())?.plate_profile(&self.grid(h), vs)?;
        run.evaluations += u64::from(profile.evaluations);
        let mut panels = Vec::new();
        if self.wants(Output::Velocity) {
            let points = profile.z.iter().copied().zip(profile.velocity.iter().copied()).collect();
            panels.push(panel(
                "z/D (free surface at 0)",
                "V/√(gD)",
                vec![series("V".to_string(), points, false)],
            ));
        }
        if self.wants(Output::Compaction) {
            let points = profile.z.iter().copied().zip(profile.phi.iter().copied()).collect();
            panels.push(panel(
                "z/D (free surface at 0)",
                "φ (volume fraction)",
                vec![series("φ".to_string(), points, false)],
            ));
        }
        Ok(panels)
    }
}
