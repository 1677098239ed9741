/// A volume fraction φ known together with its gap u = φM − φ to random close packing.
///
/// Near φM every quantity of the model depends on u, and u = φM − φ computed by subtraction
/// has lost digits when φ has rounded. Solvers that integrate in u build compactions with
/// [`Compaction::from_gap`] so that closures can use the exact u.
///
/// ```
/// use granshear::model::Compaction;
/// let c = Compaction::from_gap(0.65, 1e-13);
/// assert_eq!(c.gap, 1e-13);        // exact, while
/// assert_ne!(0.65 - c.phi, 1e-13); // φM − φ has rounded
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Compaction {
    /// φ, the solid volume fraction.
    pub phi: f64,
    /// u = φM − φ, carried exactly.
    pub gap: f64,
}

impl Compaction {
    /// The compaction φ, with its gap computed as φM − φ.
    ///
    /// ```
    /// assert_eq!(granshear::model::Compaction::from_phi(0.65, 0.5).gap, 0.65 - 0.5);
    /// ```
    pub fn from_phi(phi_max: f64, phi: f64) -> Self {
        Compaction { phi, gap: phi_max - phi }
    }

    /// The compaction at gap u = φM − φ.
    ///
    /// ```
    /// let c = granshear::model::Compaction::from_gap(0.65, 0.15);
    /// assert!((c.phi - 0.5).abs() < 1e-15);
    /// ```
    pub fn from_gap(phi_max: f64, gap: f64) -> Self {
        Compaction { phi: phi_max - gap, gap }
    }
}
