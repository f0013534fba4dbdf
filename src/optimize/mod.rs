//! The optimizer (MODEL.md Section 10): maximise drag reduction over HOT amplitude,
//! frequency and placement under the WOB-fluctuation and resonance constraints, then
//! re-evaluate the top recommendations over what the model does not know.

mod band;
mod candidate;
mod constraint;
mod distinct;
mod dr_map;
mod error;
mod evaluation;
mod extras;
pub mod phases;
mod problem;
mod rejection;
mod run;
mod search_mode;
mod slide_margin;
mod unknown;
mod unknown_range;
pub mod versus_single;

pub use band::{AtBase, Band, UncertaintyRange, UnknownSwing};
pub use candidate::{Candidate, FlowChoice, ResonanceSummary};
pub use constraint::{binding, Constraint, RESONANCE_SLOPE, VIOLATION_STEP, WOB_FLUCTUATION_SLOPE};
pub use distinct::{best_distinct, distinct, DISTINCT_FREQUENCY_HZ, DISTINCT_PLACEMENT_ELEMENTS};
pub use dr_map::{DrMap, MapGrid};
pub use error::OptimizeError;
pub use extras::{Sensitivity, SensitivityVariable};
pub use problem::{HotProblem, SearchBox, StartPoint};
pub use rejection::{Rejection, RejectionKind};
pub use run::{optimize, OptimizeOptions, OptimizeResult, Recommendation};
pub use search_mode::SearchMode;
pub use slide_margin::{h_min_at_bit_n, sliding_hook_load_with_hot_n, static_sliding_hook_load_n};
pub use unknown::{Unknown, UnknownAt, UnknownValue, Variant};
pub use unknown_range::{UnknownRange, TORTUOSITY_PHASES_DEG};
