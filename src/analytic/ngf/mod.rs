//! Closed forms of the nonlocal granular fluidity ([`crate::model::ngf`], Kamrin & Koval
//! 2012) in grain units (D = g = ρp = 1).
//!
//! | flow | module | closed forms |
//! |---|---|---|
//! | rough incline, layer of thickness h | [`incline`] | V(z), V(0), Q of the steady form; h_stop of the dynamic form |
//!
//! Why: the incline is the one NGF flow with a constant ξ, so its linear two-point problem
//! is solved by variation of parameters; it checks the general solver
//! ([`crate::numeric::bvp`]) and gives the h/ξ → ∞ limit (μ(I)'s Bagnold profile). How
//! tested: `tests/ngf.rs` against `tools/reference/ngf.py` (mpmath, two routes: the
//! erf/erfi closed form and a Green's-function quadrature).

pub mod incline;
