//! The closure as data: which constitutive closure a computation uses, and its own
//! parameters beyond [`Params`], as a value that serialises (TOML scenes, JSON outputs)
//! and builds the closure on demand.
//!
//! It exists so that the CLI, scenes and JSON outputs name a closure instead of threading
//! a flag through every layer; the solvers stay generic over [`Closure`] and receive the
//! built [`AnyClosure`] (or any `&dyn Closure`). Tested by the doctests here and by
//! `tests/errors.rs` (the refusal of unknown kinds and fields).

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
    /// use granshear::numeric::free_surface::FreeSurface;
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

/// Forwards each listed method of [`Closure`] to the wrapped closure, so that the
/// overrides of each (the exact μT^{−1/2}, the constant factors, the exact tan θ range)
/// are kept and not replaced by the trait's defaults.
macro_rules! delegate {
    ($( fn $name:ident(&self $(, $arg:ident: $ty:ty)*) -> $out:ty; )*) => {
        impl Closure for AnyClosure {
            $( fn $name(&self $(, $arg: $ty)*) -> $out {
                match self {
                    AnyClosure::Paper(c) => c.$name($($arg),*),
                    AnyClosure::LinearFriction(c) => c.$name($($arg),*),
                }
            } )*
        }
    };
}

delegate! {
    fn phi_m(&self) -> f64;
    fn phi_max(&self) -> f64;
    fn contact_stress(&self, c: Compaction) -> f64;
    fn contact_stress_slope(&self, c: Compaction) -> f64;
    fn contact_stress_at_log_gap(&self, log_gap: f64) -> f64;
    fn contact_stress_log_slope(&self, log_gap: f64) -> f64;
    fn friction(&self, c: Compaction) -> f64;
    fn friction_slope(&self, c: Compaction) -> f64;
    fn shear_coefficient(&self, c: Compaction) -> f64;
    fn shear_mobility(&self, c: Compaction) -> f64;
    fn dilatancy(&self, c: Compaction) -> f64;
    fn dilatancy_slope(&self, c: Compaction) -> f64;
    fn constant_friction_and_dilatancy(&self) -> Option<(f64, f64)>;
    fn normal_coefficient(&self, c: Compaction) -> f64;
    fn at_gap(&self, gap: f64) -> Compaction;
    fn free_surface_tan_range(&self) -> (f64, f64);
}
