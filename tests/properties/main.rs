//! The property suite: closed forms against the general numeric path, asymptotic laws
//! against exact results with their measured rates, physical invariants, and stress tests
//! at the edges of the parameter space.
//!
//! Runs `cases()` random cases per property (64 by default, `PROPTEST_CASES` to change,
//! `GRANSHEAR_LONG=1` for 100 times more). proptest shrinks a failure and reports the
//! inputs of the smallest counterexample.

mod asymptotic_rates;
mod closed_vs_numeric;
mod invariants;
mod mu_i;
mod ngf;
mod strategies;
mod stress;
