//! The check of the plan's hook load with the HOT against the other bit model (MODEL.md
//! Section 13: "state which and how it agrees with the force-bit run").

use super::error::PlanError;
use super::section_plan::PlanRecommendation;
use super::verify::Depths;
use crate::dynamics::{BitMode, RunSpec};
use crate::optimize::HotProblem;
use std::sync::atomic::{AtomicUsize, Ordering};

/// With the rock bit, the first recommendation's hook load with the HOT at TD against the
/// force bit's there: (rock-bit equivalent, force-bit) hook load (N); `None` with the force
/// bit or no recommendation.
pub(super) fn force_bit_check_n(
    at: &Depths,
    best: Option<&PlanRecommendation>,
    runs: &AtomicUsize,
) -> Result<Option<(f64, f64)>, PlanError> {
    let (BitMode::Rock, Some(best)) = (at.spec.bit, best) else {
        return Ok(None);
    };
    let n = at.depths_m.len();
    let mut forced = at.cases[n - 1].clone();
    forced.dynamics.bit = BitMode::Force;
    let force_spec = RunSpec::reduced(&forced);
    let problem = HotProblem::new(&forced, force_spec)?;
    let c = problem.evaluate_setting(best.setting, &force_spec);
    runs.fetch_add(1, Ordering::Relaxed);
    Ok(Some((
        best.per_depth[n - 1].hook_load_with_hot_n,
        at.roadmap[n - 1].loads.sliding_n + c.metrics.hook_load_change_n(),
    )))
}
