//! The request layer: what the CLI, the Python package and the HTTP explorer ask of the
//! library, and what they get back, in one place.
//!
//! **Why.** Each client used to parse names, closures and parameters itself, and the
//! clients disagreed (Python refused `mu_s`, named units `dimensionless`, recorded the
//! closure as a string). Here every client fills one [`Settings`] from (name, value) pairs
//! through one resolver ([`Name::resolve`]) and calls one function per request; the
//! outcomes serialise (serde) to the JSON the CLI prints, and Python builds its dicts from
//! that same JSON, so the clients agree by construction.
//!
//! **What.**
//!
//! | request | function | outcome | CLI |
//! |---|---|---|---|
//! | a quantity | [`eval`] ([`PreparedEval`] for repeated calls) | [`EvalOutcome`] | `eval --json` |
//! | a profile | [`profile`] | [`ProfileOutcome`] (streamed CSV / JSON) | `profile --format csv\|json` |
//! | the quantity table | [`quantity_table`] | [`QuantityTable`] | `quantities --json` |
//! | input ranges at parameters | [`ranges`] | [`Ranges`] | (the explorer's sliders) |
//! | the verification table | [`verify`] | [`VerifyOutcome`] | `verify --json` |
//!
//! Every JSON object carries `schema_version` ([`SCHEMA_VERSION`]); docs/api.md documents
//! the fields and CHANGELOG.md their changes. Angles are degrees in every request and
//! outcome here (the library below speaks radians).
//!
//! **How tested.** The doctests, `tests/api.rs` (every quantity and profile through the
//! layer agrees with the library called directly, JSON equal to the CLI's) and the Python
//! suite, which compares the package with `granshear … --json` over the whole table.
//!
//! ```
//! use granshear::api::{eval, Settings};
//! let settings = Settings::new().with("theta", 25.0)?.with("h", 10.0)?.with("mu_s", 0.4)?;
//! let flux = eval("mui-plate-flux", &settings)?;
//! assert!(flux.value.unwrap() > 0.0 && flux.unit == "D√(gD)");
//! # Ok::<(), granshear::Error>(())
//! ```

mod eval;
mod message;
mod meta;
mod names;
mod profile;
mod settings;
mod table;
mod verify;

pub use eval::{eval, EvalOutcome, PreparedEval};
pub use message::{message, one_line, MAX_MESSAGE_CHARS};
pub use meta::{ClosureMeta, ModelParams, SCHEMA_VERSION};
pub use names::Name;
pub use profile::{profile, ProfileMeta, ProfileOutcome, DEFAULT_HEAP_DEPTH, DEFAULT_POINTS};
pub use settings::{Settings, Value};
pub use table::{
    model_name, quantities, quantity_table, ranges, InputRange, QuantityRow, QuantityTable, Ranges,
};
pub use verify::{verify, VerifyOutcome, VerifyRow};
