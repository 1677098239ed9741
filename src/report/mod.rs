//! What users run: flow profiles for `granshear profile` (scenes, figures and the
//! verification report build on these).

pub mod profile;
pub mod verify;
