//! Special functions for the heap integrals and the angle closure:
//! polylogarithm [`polylog`], Riemann zeta [`zeta`], and double-double
//! arithmetic with `tan` to 32 digits [`double_double`], and erf, erfc, erfcx and Dawson's
//! function [`error_function`] for the nonlocal-fluidity incline.
pub mod double_double;
pub mod error_function;
pub mod polylog;
pub mod zeta;
