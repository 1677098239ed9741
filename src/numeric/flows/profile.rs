//! A flow profile across the gap or depth: z ↦ (φ, V, τxz, τzz), as the solvers return it
//! and as `granshear profile` prints it.

use serde::Serialize;

/// The grid of every profile, kept here under its old path.
pub use crate::numeric::grid::uniform_grid;

/// Values on a grid of z, one row per point, with what it cost.
///
/// ```
/// use granshear::numeric::flows::profile::Profile;
/// let p = Profile { z: vec![0.0, 1.0], phi: vec![0.5, 0.6], gap: vec![0.15, 0.05],
///                   velocity: vec![1.0, 0.5], tau_xz: vec![0.0, 0.2], tau_zz: vec![0.0, 0.5],
///                   velocity_error: 1e-15, evaluations: 10, warnings: vec![] };
/// assert!(p.to_csv().starts_with("z,phi,gap,velocity,tau_xz,tau_zz\n0,0.5,"));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Profile {
    /// The coordinate across the flow (its meaning depends on the flow).
    pub z: Vec<f64>,
    /// φ(z).
    pub phi: Vec<f64>,
    /// u(z) = φM − φ(z), exact where φ has rounded to φM.
    pub gap: Vec<f64>,
    /// V(z).
    pub velocity: Vec<f64>,
    /// τxz(z), the shear stress (ρgD).
    pub tau_xz: Vec<f64>,
    /// τzz(z), the normal stress (ρgD).
    pub tau_zz: Vec<f64>,
    /// An estimate of the largest absolute error of V over the grid.
    pub velocity_error: f64,
    /// Closure evaluations spent.
    pub evaluations: u32,
    /// Validity warnings (e.g. compactions outside the dense range).
    pub warnings: Vec<String>,
}

impl Profile {
    /// The columns the profile fills, named as in its CSV header, in order: z, phi, gap,
    /// velocity, tau_xz, tau_zz, less any column a flow leaves empty (μ(I)'s gap: it is
    /// incompressible at a uniform φ).
    ///
    /// ```
    /// use granshear::numeric::flows::profile::Profile;
    /// let p = Profile { z: vec![0.0], phi: vec![0.6], gap: vec![], velocity: vec![1.0],
    ///                   tau_xz: vec![0.0], tau_zz: vec![0.0], velocity_error: 0.0,
    ///                   evaluations: 0, warnings: vec![] };
    /// let names: Vec<&str> = p.columns().iter().map(|c| c.0).collect();
    /// assert_eq!(names, ["z", "phi", "velocity", "tau_xz", "tau_zz"]);
    /// ```
    pub fn columns(&self) -> Vec<(&'static str, &[f64])> {
        [
            ("z", &self.z),
            ("phi", &self.phi),
            ("gap", &self.gap),
            ("velocity", &self.velocity),
            ("tau_xz", &self.tau_xz),
            ("tau_zz", &self.tau_zz),
        ]
        .into_iter()
        .filter(|(_, values)| values.len() == self.z.len())
        .map(|(name, values)| (name, values.as_slice()))
        .collect()
    }

    /// The profile as CSV with a header row, shortest round-trip digits.
    pub fn to_csv(&self) -> String {
        // The shorter of `{}` and `{:e}` per cell: 4.918500705361256e-19, not 36 digits.
        let columns = self.columns();
        let header = columns.iter().map(|(name, _)| name.to_string()).collect();
        let rows = (0..self.z.len()).map(|i| {
            columns.iter().map(|(_, values)| crate::format::shortest(values[i])).collect::<Vec<_>>()
        });
        crate::format::csv_text(&std::iter::once(header).chain(rows).collect::<Vec<_>>())
    }
}
