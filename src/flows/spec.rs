//! How a flow registers itself: one [`FlowSpec`] per flow, read by `eval`, `profile`, `fit`,
//! the CLI and the Python package, so that none of them holds a row or a match arm per flow.
//!
//! A flow's file (`src/flows/<flow>.rs`) defines its problem type and one `flow!` block
//! (the macro below) that declares, in one place,
//!
//! - the flow: its name, its model ([`Rheology`]) and its profile over z, if it has one
//!   ([`ProfileSpec`]), as a `static FLOW: FlowSpec`;
//! - each of its quantities, once: name, inputs, unit, summary and the functions computing it,
//!   `closed: f` (closed forms: `fn(&Request) -> Result<Evaluation>`) and/or `general: g`
//!   (a generic `fn<C: Closure>(&C, &Request) -> Result<Evaluation>`, instantiated for the
//!   paper's closure and for [`AnyClosure`](crate::model::AnyClosure) by the macro). Each
//!   becomes the constant `Quantity::Name`.
//!
//! The flow is one entry of [`crate::flows::ALL`]. Evaluation is then one call through the
//! quantity's own function (`granshear::eval::evaluate_with`). Tested through `granshear::eval`
//! and `granshear::profile` (every quantity and profile), and by `tests/registry.rs`.

use super::quantity::Quantity;
use super::request::{Request, Rheology};
use crate::error::{Error, Result};
use crate::model::inputs::Input;
use crate::model::{AnyClosure, PaperClosure};
use crate::numeric::flows::profile::Profile;

/// Declares a flow and its quantities, once each (see the module docs):
///
/// ```text
/// flow! {
///     /// Doc of the flow's static.
///     pub static FLOW = "heap", Rheology::Paper, profile: Some(ProfileSpec { .. });
///     HeapFlux = "heap-flux", [Theta], Flux, "Q_heap, grain volume flux (eq. qheap)",
///         closed: flux_closed, general: flux;
/// }
/// ```
macro_rules! flow {
    (
        $(#[$meta:meta])*
        $vis:vis static $flow:ident = $name:literal, $rheology:expr, profile: $profile:expr;
        $(
            $variant:ident = $qname:literal, [$($input:ident),*], $unit:ident, $summary:literal
            $(, closed: $closed:path)? $(, general: $general:ident)? ;
        )*
    ) => {
        $(#[$meta])*
        $vis static $flow: $crate::flows::FlowSpec = $crate::flows::FlowSpec {
            name: $name,
            rheology: $rheology,
            quantities: &[$($crate::flows::quantity::Quantity::$variant),*],
            profile: $profile,
        };

        #[allow(non_upper_case_globals)]
        impl $crate::flows::quantity::Quantity {
            $(
                #[doc = $summary]
                pub const $variant: $crate::flows::quantity::Quantity =
                    $crate::flows::quantity::Quantity(&$crate::flows::quantity::QuantitySpec {
                        variant: stringify!($variant),
                        name: $qname,
                        inputs: &[$($crate::model::inputs::Input::$input),*],
                        unit: $crate::model::inputs::Unit::$unit,
                        summary: $summary,
                        flow: $name,
                        rheology: $rheology,
                        closed_form: $crate::flows::flow!(@closed $($closed)?),
                        general: $crate::flows::flow!(@general $($general)?),
                    });
            )*
        }
    };
    (@closed) => { None };
    (@closed $closed:path) => { Some($closed) };
    (@general) => { None };
    (@general $general:ident) => {
        Some($crate::flows::quantity::GeneralFn {
            paper: $general::<$crate::model::PaperClosure>,
            any: $general::<$crate::model::AnyClosure>,
        })
    };
}
pub(crate) use flow;

/// The [`ProfileCompute::General`] of a generic profile function `f<C: Closure>(&C, &Request,
/// ProfileGrid)`: its two instantiations, for the paper's closure and for any closure, as
/// `flow!` makes them for a quantity's `general:`.
macro_rules! general_profile {
    ($profile:ident) => {
        $crate::flows::ProfileCompute::General {
            paper: $profile::<$crate::model::PaperClosure>,
            any: $profile::<$crate::model::AnyClosure>,
        }
    };
}
pub(crate) use general_profile;

/// The grid of a profile: its number of points and, for a flow whose extent is a multiple
/// of its own length scale ([`ProfileSpec::depth`]), that multiple.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileGrid {
    /// Grid points (2 to 10⁷).
    pub points: usize,
    /// The extent in units of the flow's length scale (0 where it has none).
    pub depth: f64,
}

/// How a profile is computed.
#[derive(Clone, Copy)]
pub enum ProfileCompute {
    /// By closed forms of the flow's own model (or of the paper's closure): any other
    /// closure is refused with `refusal`, the reason.
    ClosedForm {
        /// The profile.
        compute: fn(&Request, ProfileGrid) -> Result<Profile>,
        /// Why a closure other than the paper's is refused.
        refusal: &'static str,
    },
    /// By the general solvers, for the paper's closure and for any closure.
    General {
        /// For the paper's closure.
        paper: fn(&PaperClosure, &Request, ProfileGrid) -> Result<Profile>,
        /// For any closure.
        any: fn(&AnyClosure, &Request, ProfileGrid) -> Result<Profile>,
    },
}

/// A flow's profile z ↦ (φ, u, V, τxz, τzz).
#[derive(Clone, Copy)]
pub struct ProfileSpec {
    /// The inputs it reads; any other input given is refused.
    pub inputs: &'static [Input],
    /// How it is computed, for the JSON output's `meta.method`.
    pub method: &'static str,
    /// Whether its extent is `--depth` times its own length scale (the heap's L(θ)); the
    /// other profiles span their flow and refuse `--depth`.
    pub depth: bool,
    /// The computation.
    pub compute: ProfileCompute,
}

/// One flow: what the registry knows of it.
#[derive(Clone, Copy)]
pub struct FlowSpec {
    /// Its name (`heap`, `mui-chute`, …), as `granshear profile` takes it.
    pub name: &'static str,
    /// Its model.
    pub rheology: Rheology,
    /// Its quantities, as its `flow!` declares them.
    pub quantities: &'static [Quantity],
    /// Its profile, if it has one.
    pub profile: Option<ProfileSpec>,
}

impl std::fmt::Debug for FlowSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FlowSpec").field("name", &self.name).field("rheology", &self.rheology).finish()
    }
}

/// The error of a quantity asked on a path its flow does not give it on: a closed form or
/// fit of the paper's closure has no general-closure counterpart.
pub(crate) fn no_general_path(quantity: Quantity) -> Error {
    Error::Unavailable {
        quantity: quantity.name().to_string(),
        reason: "it is a closed form or fit of the paper's closure, with no general-closure counterpart; \
                 use the default method and the paper's closure"
            .to_string(),
    }
}
