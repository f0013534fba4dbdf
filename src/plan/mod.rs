//! The section plan (MODEL.md Section 13): one HOT placement for a whole section, the bit
//! moving from `from_md` to `to_md`. At every bit depth the roadmap (every drag-chart
//! operation and torque, Section 4.1), the slide margin without and with the HOT, and the
//! recommended placement's DR, propagation and constraints; the slide limit depths.

mod depths;
mod error;
mod roadmap;
mod section_search;
mod several;
mod slide_limit;

pub use depths::{bit_depths, DepthRequest, PlanInput, PlanInputError};
pub use error::PlanError;
pub use roadmap::{roadmap_at, RoadmapRow};
pub use section_search::{plan_section, DepthResult, PlanOptions, PlanRecommendation, SectionPlan};
pub use slide_limit::{slide_limit_md, sliding_hook_load_with_hot_n};
