//! Special functions for the heap integrals and the angle closure:
//! polylogarithm [`polylog`], Riemann zeta [`zeta`], and double-double
//! arithmetic with `tan` to 32 digits [`double_double`].
pub mod double_double;
pub mod polylog;
pub mod zeta;
