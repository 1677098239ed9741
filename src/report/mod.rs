//! What users run: flow profiles (`granshear profile`), scenes and their figures
//! (`granshear scene`), the verification report (`granshear verify`, [`verify`]), and the
//! reproduction of the paper (`granshear reproduce`).

pub mod calibration;
pub mod figure;
pub mod profile;
pub mod reproduce;
pub mod scene;
pub mod verify;
