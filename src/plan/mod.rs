//! The section plan (MODEL.md Section 13): one HOT placement for a whole section, the bit
//! moving from `from_md` to `to_md`. At every bit depth the roadmap (every drag-chart
//! operation and torque, Section 4.1), the slide margin without and with the HOT, and the
//! recommended placement's DR, propagation and constraints; the slide limit depths.

mod band;
mod depths;
mod error;
mod force_bit;
mod objective;
mod prepare;
mod roadmap;
mod runs;
mod section_plan;
mod section_search;
mod several;
mod slide_limit;
mod subset_search;
mod verify;

pub use crate::optimize::SearchMode;
pub use depths::{bit_depths, DepthRequest, PlanInput, PlanInputError};
pub use error::PlanError;
pub use roadmap::{roadmap_at, RoadmapRow};
pub use section_plan::{
    DepthResult, DepthSensitivity, HMinBasis, PlanOptions, PlanRecommendation, SectionPlan,
    StageWalls,
};
pub use slide_limit::{slide_limit_md, sliding_hook_load_with_hot_n};

use crate::job::JobContext;
use crate::scenario::Scenario;
use std::time::Instant;

/// Plan the section of `scenario` at `depths_m` (from [`bit_depths`]): roadmap with
/// `line_factors`, slide margins against `h_min_n` (`None` = block weight + 10 % of the
/// string's buoyed weight at the last depth), the placement search and its verification, and
/// with several tools what they buy over the best single tool at the same flow (MODEL.md
/// Section 15). `ctx` reports runs by stage ("searching", "verifying", "uncertainty") and its
/// stop flag ends the search early (the best so far is still verified and reported, without
/// the uncertainty band, `Termination::Interrupted`).
pub fn plan_section(
    scenario: &Scenario,
    depths_m: &[f64],
    line_factors: &[f64],
    h_min_n: Option<f64>,
    options: PlanOptions,
    ctx: &JobContext,
) -> Result<SectionPlan, PlanError> {
    let start = Instant::now();
    let mut plan =
        section_search::search_section(scenario, depths_m, line_factors, h_min_n, options, ctx)?;
    if plan.several.is_some() && !plan.termination.is_interrupted() {
        several::versus_single(scenario, depths_m, line_factors, options, ctx, &mut plan)?;
    }
    plan.wall_s = start.elapsed().as_secs_f64();
    Ok(plan)
}
