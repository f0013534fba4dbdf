//! Modal analysis of the axial drillstring and the resonance rule (MODEL.md Section 9).
//!
//! The undamped axial modes of the lumped chain (hook fixed, element springs including the HOT's
//! κ, an optional bit ground spring kb) solve `K·φ = ω²·M·φ` with `K` tridiagonal and `M`
//! diagonal. They are computed from the symmetric tridiagonal `A = M^(-1/2) K M^(-1/2)`:
//! natural frequencies in a band by Sturm-sequence bisection, shapes by inverse iteration, both
//! O(n) per mode, so a long string's few dozen modes in the HOT's frequency range cost
//! milliseconds. [`ResonanceRule`] then decides whether a HOT frequency is too close to a mode
//! that couples the tool to the bit.
//!
//! Files: `chain.rs` (the chain and the public solvers), `tridiag.rs` (assembling `A`),
//! `sturm.rs` (counting and bisection), `inverse.rs` (eigenvectors), `mode.rs` (a mode and its
//! participation), `resonance.rs` (the rule), `error.rs`.

mod chain;
mod error;
mod inverse;
mod mode;
mod resonance;
mod sturm;
mod tridiag;

pub use chain::AxialChain;
pub use error::ModalError;
pub use mode::Mode;
pub use resonance::{ResonanceCheck, ResonanceRule};
