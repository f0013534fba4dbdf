//! The optimizer (MODEL.md Section 10): maximise drag reduction over HOT amplitude,
//! frequency and placement under the WOB-fluctuation and resonance constraints, then
//! re-evaluate the top recommendations over what the model does not know.

mod dr_map;
mod error;
pub mod phases;
mod problem;
mod rejection;
mod run;
pub mod versus_single;

pub use dr_map::{DrMap, MapGrid};
pub use error::OptimizeError;
pub use problem::{Candidate, FlowChoice, HotProblem, ResonanceSummary, SearchBox};
pub use rejection::{Rejection, RejectionKind};
pub(crate) use run::unknowns;
pub use run::{
    optimize, OptimizeOptions, OptimizeResult, Recommendation, Sensitivity, UncertaintyRange,
};
