//! The closure as data: which constitutive closure a computation uses, and its own
//! parameters beyond [`Params`], as a value that serialises (TOML scenes, JSON outputs)
//! and builds the closure on demand.
//!
//! It exists so that the CLI, scenes and JSON outputs name a closure instead of threading
//! a flag through every layer; the solvers stay generic over [`Closure`] and receive the
//! built [`AnyClosure`] (or any `&dyn Closure`). Tested by the doctests here and by
//! `tests/errors.rs` (the refusal of unknown kinds and fields).

use super::closure::forward_closure;
use super::{Closure, Compaction, LinearFrictionClosure, PaperClosure, Params};
use crate::error::Result;
use serde::{Deserialize, Serialize};

/// A closure by name, with the parameters it has beyond [`Params`].
///
/// - `Paper`: the paper's closure (eq. eq:FmuT), [`PaperClosure`], with constant μ.
/// - `LinearFriction { mu_loose }`: [`LinearFrictionClosure`], μ linear in φ from
///   μ(φm) = `mu_loose` to μ(φM) = `params.mu`.
///
/// Serialised with a `kind` tag, as in a scene's `[closure]` table:
///
/// ```
/// use granshear::{Params, model::{Closure, ClosureSpec}};
/// let spec: ClosureSpec = toml::from_str("kind = \"linear-friction\"\nmu_loose = 0.45")?;
/// assert_eq!(spec, ClosureSpec::LinearFriction { mu_loose: 0.45 });
/// assert_eq!(spec.name(), "linear-friction");
/// let closure = spec.build(&Params::default())?;
/// assert!((closure.friction(closure.at_gap(0.15)) - 0.45).abs() < 1e-15); // μ(φm)
/// assert!(toml::from_str::<ClosureSpec>("kind = \"paper\"\nmu_loose = 0.45").is_err());
/// assert!(toml::from_str::<ClosureSpec>("kind = \"linear-friction\"\nmu_loose = 0.4\nmu = 1").is_err());
/// assert!(toml::from_str::<ClosureSpec>("kind = \"linear\"").is_err());
/// assert_eq!(toml::to_string(&spec)?, "kind = \"linear-friction\"\nmu_loose = 0.45\n");
/// assert_eq!(ClosureSpec::default(), ClosureSpec::Paper);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields, from = "ClosureWire")]
#[non_exhaustive]
pub enum ClosureSpec {
    /// The paper's closure (eq. eq:FmuT).
    #[default]
    Paper,
    /// μ linear in φ from μ(φm) = `mu_loose` to μ(φM) = `params.mu`.
    LinearFriction {
        /// μ(φm), the friction of the loosest packing (≥ 0).
        mu_loose: f64,
    },
}

/// What a [`ClosureSpec`] is read from: the same kinds, with the paper's as an empty
/// struct variant, because serde lets an internally tagged *unit* variant pass unknown
/// fields (`kind = "paper"` with a stray `mu_loose` would be read as the paper's closure,
/// the parameter silently ignored).
#[derive(Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
enum ClosureWire {
    Paper {},
    LinearFriction { mu_loose: f64 },
}

impl From<ClosureWire> for ClosureSpec {
    fn from(wire: ClosureWire) -> Self {
        match wire {
            ClosureWire::Paper {} => ClosureSpec::Paper,
            ClosureWire::LinearFriction { mu_loose } => ClosureSpec::LinearFriction { mu_loose },
        }
    }
}

impl ClosureSpec {
    /// The kind's name, as the CLI's `--closure` and a scene's `kind` spell it.
    ///
    /// ```
    /// assert_eq!(granshear::model::ClosureSpec::Paper.name(), "paper");
    /// ```
    pub fn name(&self) -> &'static str {
        match self {
            ClosureSpec::Paper => "paper",
            ClosureSpec::LinearFriction { .. } => "linear-friction",
        }
    }

    /// Whether it is the paper's closure, for which the closed forms hold.
    ///
    /// ```
    /// use granshear::model::ClosureSpec;
    /// assert!(ClosureSpec::Paper.is_paper());
    /// assert!(!ClosureSpec::LinearFriction { mu_loose: 0.4 }.is_paper());
    /// ```
    pub fn is_paper(&self) -> bool {
        matches!(self, ClosureSpec::Paper)
    }

    /// The closure for validated `params`; its own parameters are checked here
    /// (`mu_loose` ≥ 0).
    ///
    /// ```
    /// use granshear::{Params, model::{Closure, ClosureSpec}};
    /// let paper = ClosureSpec::Paper.build(&Params::default())?;
    /// assert_eq!(paper.phi_max(), Params::default().phi_max);
    /// assert!(ClosureSpec::LinearFriction { mu_loose: -1.0 }.build(&Params::default()).is_err());
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn build(&self, params: &Params) -> Result<AnyClosure> {
        Ok(match *self {
            ClosureSpec::Paper => AnyClosure::Paper(PaperClosure::new(*params)?),
            ClosureSpec::LinearFriction { mu_loose } => {
                AnyClosure::LinearFriction(LinearFrictionClosure::new(*params, mu_loose, params.mu)?)
            }
        })
    }
}

/// A closure built from a [`ClosureSpec`]: one of the crate's closures, implementing
/// [`Closure`] by delegation to it.
///
/// ```
/// use granshear::{Params, model::{AnyClosure, Closure, PaperClosure}};
/// let paper = PaperClosure::new(Params::default())?;
/// let any = AnyClosure::Paper(paper);
/// let c = any.at_gap(0.01);
/// assert_eq!(any.contact_stress(c), paper.contact_stress(c));
/// # Ok::<(), granshear::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum AnyClosure {
    /// The paper's closure.
    Paper(PaperClosure),
    /// The linear-friction closure.
    LinearFriction(LinearFrictionClosure),
}

impl AnyClosure {
    /// The closure as a trait object, for code that takes `&dyn Closure`.
    ///
    /// ```
    /// use granshear::{Params, model::{Closure, ClosureSpec}};
    /// use granshear::numeric::flows::free_surface::FreeSurface;
    /// let any = ClosureSpec::Paper.build(&Params::default())?;
    /// let closure: &dyn Closure = any.as_dyn();
    /// let flux = FreeSurface::new(closure, 0.45)?.flux().value;
    /// assert!((flux / FreeSurface::new(&any, 0.45)?.flux().value - 1.0).abs() < 1e-15);
    /// # Ok::<(), granshear::Error>(())
    /// ```
    pub fn as_dyn(&self) -> &dyn Closure {
        match self {
            AnyClosure::Paper(c) => c,
            AnyClosure::LinearFriction(c) => c,
        }
    }
}

forward_closure! {
    /// Every method forwards to the wrapped closure (through [`AnyClosure::as_dyn`]), so
    /// the overrides of each (the exact μT^{−1/2}, the constant factors, the exact tan θ
    /// range, F deep in the layer from ln u) are kept and not replaced by the trait's
    /// defaults.
    [] AnyClosure, |self| self.as_dyn()
}

#[cfg(test)]
mod tests {
    use super::{forward_closure, AnyClosure, Closure, ClosureSpec, Compaction, Params};

    /// A closure that overrides every default of [`Closure`] with a value the default
    /// would not give, so that a missing forward shows as a wrong value.
    struct Marked;

    // One line a method: the values are the point, and each differs from its default's.
    #[rustfmt::skip]
    impl Closure for Marked {
        fn phi_m(&self) -> f64 { 0.5 }
        fn phi_max(&self) -> f64 { 0.6 }
        fn contact_stress(&self, c: Compaction) -> f64 { 1.0 + c.gap }
        fn contact_stress_slope(&self, c: Compaction) -> f64 { 2.0 + c.gap }
        fn contact_stress_at_log_gap(&self, log_gap: f64) -> f64 { 3.0 + log_gap }
        fn contact_stress_log_slope(&self, log_gap: f64) -> f64 { 4.0 + log_gap }
        fn friction(&self, c: Compaction) -> f64 { 5.0 + c.gap }
        fn friction_slope(&self, c: Compaction) -> f64 { 6.0 + c.gap }
        fn shear_coefficient(&self, c: Compaction) -> f64 { 7.0 + c.gap }
        fn shear_mobility(&self, c: Compaction) -> f64 { 8.0 + c.gap }
        fn dilatancy(&self, c: Compaction) -> f64 { 9.0 + c.gap }
        fn dilatancy_slope(&self, c: Compaction) -> f64 { 10.0 + c.gap }
        fn constant_friction_and_dilatancy(&self) -> Option<(f64, f64)> { Some((11.0, 12.0)) }
        fn normal_coefficient(&self, c: Compaction) -> f64 { 13.0 + c.gap }
        fn at_gap(&self, gap: f64) -> Compaction { Compaction::from_gap(0.7, gap) }
        fn free_surface_tan_range(&self) -> (f64, f64) { (14.0, 15.0) }
    }

    /// A type forwarded by the macro that also makes [`AnyClosure`]'s impl.
    struct Wrapped(Marked);

    forward_closure! { [] Wrapped, |self| self.0 }

    /// Every method's value (as bits, so NaN compares), the defaults' values last.
    fn values<C: Closure + ?Sized>(closure: &C, gap: f64, log_gap: f64) -> Vec<u64> {
        let c = Compaction::from_gap(closure.phi_max(), gap);
        let constant = closure.constant_friction_and_dilatancy().unwrap_or((f64::NAN, -1.0));
        let at_gap = closure.at_gap(gap);
        let range = closure.free_surface_tan_range();
        let required = [
            closure.phi_m(),
            closure.phi_max(),
            closure.contact_stress(c),
            closure.contact_stress_slope(c),
            closure.friction(c),
            closure.friction_slope(c),
            closure.shear_coefficient(c),
            closure.dilatancy(c),
            closure.dilatancy_slope(c),
        ];
        let defaults = [
            closure.contact_stress_at_log_gap(log_gap),
            closure.contact_stress_log_slope(log_gap),
            closure.shear_mobility(c),
            constant.0,
            constant.1,
            closure.normal_coefficient(c),
            at_gap.phi,
            at_gap.gap,
            range.0,
            range.1,
        ];
        required.iter().chain(&defaults).map(|v| v.to_bits()).collect()
    }

    #[test]
    fn every_method_is_forwarded_by_ref_by_dyn_and_by_the_macro() {
        let marked = values(&Marked, 0.01, -3.0);
        // Each override gives another value than its default would for Marked (F at
        // ln u = -3 is 0, not 1 + e^-3; the range is (14, 15), not μ's extremes; ...),
        // so a method the forwarding missed shows as a difference below.
        let (gap, log_gap) = (0.01, -3.0);
        let defaults = [3.0 + log_gap, 4.0 + log_gap, 8.0 + gap, 11.0, 12.0, 13.0 + gap];
        let at_gap_and_range = [Compaction::from_gap(0.7, gap).phi, gap, 14.0, 15.0];
        let expected: Vec<u64> = defaults.iter().chain(&at_gap_and_range).map(|v| v.to_bits()).collect();
        assert_eq!(marked[9..], expected);
        assert_eq!(values(&&Marked, 0.01, -3.0), marked);
        let by_dyn: &dyn Closure = &Marked;
        assert_eq!(values(&by_dyn, 0.01, -3.0), marked);
        assert_eq!(values(by_dyn, 0.01, -3.0), marked);
        assert_eq!(values(&Wrapped(Marked), 0.01, -3.0), marked);
    }

    #[test]
    fn any_closure_keeps_the_overrides_of_each_variant() {
        let params = Params::default();
        for spec in [ClosureSpec::Paper, ClosureSpec::LinearFriction { mu_loose: 0.45 }] {
            let any = spec.build(&params).unwrap();
            // Deep in a layer, where the defaults (F at e^{ln u} = 0, 1/√μT with μT
            // overflowing) differ from the closures' overrides.
            let inner = match any {
                AnyClosure::Paper(c) => values(&c, 1e-200, -2000.0),
                AnyClosure::LinearFriction(c) => values(&c, 1e-200, -2000.0),
            };
            assert_eq!(values(&any, 1e-200, -2000.0), inner, "{}", spec.name());
            assert!(f64::from_bits(inner[9]).is_finite(), "F at ln u = -2000 is finite");
        }
    }
}
