//! One problem type per flow, above the closed forms of [`crate::analytic`] and the
//! general-closure solvers of [`crate::numeric::flows`].

pub mod plate;
