//! What users run: flow profiles (`granshear profile`), scenes and their figures
//! (`granshear scene`), the verification report (`granshear verify`, [`verify`]), and the
//! reproduction of the paper (`granshear reproduce`). Figures need the `plots` feature,
//! scenes and `reproduce` the `scenes` feature (both default).

#[cfg(feature = "scenes")]
pub mod calibration;
#[cfg(feature = "plots")]
pub mod figure;
pub mod model_terms;
#[cfg(feature = "scenes")]
pub mod nonlocal;
/// Flow profiles by name live one layer down, in [`crate::profile`] (the fit module reads
/// them too); this path stays for callers of `report::profile`.
pub use crate::profile;
#[cfg(feature = "scenes")]
pub mod reproduce;
#[cfg(feature = "plots")]
pub mod rheology_panels;
#[cfg(feature = "scenes")]
pub mod scene;
pub mod verify;
