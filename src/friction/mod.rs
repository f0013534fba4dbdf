//! Friction laws (MODEL.md Section 6), one small pure type per law.
//!
//! The laws here are plain functions of velocity and state; the solver in
//! [`crate::dynamics`] composes them into the friction *schemes* (`coulomb`, `dr`,
//! `dahl`, `dr+dahl`, `dr+empirical`), chosen once per run.

mod coulomb;
mod dahl;
mod dieterich_ruina;
mod empirical;

pub use coulomb::{coulomb_mean_friction_ratio, Coulomb};
pub use dahl::Dahl;
pub use dieterich_ruina::DieterichRuina;
pub use empirical::{Empirical, EmpiricalReading};
