//! What users run: flow profiles for `granshear profile` (scenes and figures build on
//! these) and the verification report of `granshear verify` ([`verify`]).

pub mod profile;
pub mod verify;
