//! What the extra tools buy over the section (MODEL.md Section 15): the section plan of the
//! best single tool at the recommended tools' flow and setting, its slide limit and margin at
//! TD against the tools'.

use super::section_plan::{PlanOptions, SectionPlan};
use super::section_search::search_section;
use super::PlanError;
use crate::job::JobContext;
use crate::optimize::versus_single::{extra_pressure_drop_pa, VersusSingle};
use crate::scenario::Scenario;

/// Fill the first recommendation's `versus_single` of a plan with several tools: the
/// one-tool plan of `scenario`, its flow (or Fa and f) pinned to the recommendation's, only
/// the placement searched.
pub(super) fn versus_single(
    scenario: &Scenario,
    depths_m: &[f64],
    line_factors: &[f64],
    options: PlanOptions,
    ctx: &JobContext,
    plan: &mut SectionPlan,
) -> Result<(), PlanError> {
    let Some(best) = plan.recommendations.first() else {
        return Ok(());
    };
    let mut single = scenario.with_tool_count(1).map_err(PlanError::SingleTool)?;
    let s = best.setting;
    match (&best.flow, single.hydraulics.as_mut()) {
        (Some(flow), Some(h)) => {
            let mut tool = h.tools[flow.tool_index].clone();
            tool.flow_range_m3_s = (flow.flow_rate_m3_s, flow.flow_rate_m3_s);
            h.tools = vec![tool];
        }
        _ => {
            single.optimize.amplitude_n = (s.amplitude_n, s.amplitude_n);
            single.optimize.frequency_hz = (s.frequency_hz, s.frequency_hz);
        }
    }
    let one = search_section(
        &single,
        depths_m,
        line_factors,
        Some(plan.h_min_n),
        PlanOptions {
            uncertainty: false,
            recommendations: 1,
            ..options
        },
        &ctx.silenced(),
    )?;
    let Some(alone) = one.recommendations.first() else {
        return Ok(());
    };
    let objective = |r: &super::PlanRecommendation| r.objective_value(plan.objective);
    let versus = VersusSingle {
        placement_m: alone.setting.placement_m,
        drag_reduction_single: objective(alone),
        drag_reduction: objective(best),
        slide_limit_md_single: alone.slide_limit_md_with_hot,
        slide_limit_md: best.slide_limit_md_with_hot,
        slide_margin_at_td_single_n: alone.per_depth.last().map(|p| p.slide_margin_with_hot_n),
        slide_margin_at_td_n: best.per_depth.last().map(|p| p.slide_margin_with_hot_n),
        extra_pressure_drop_pa: extra_pressure_drop_pa(scenario, &s, best.flow.as_ref()),
    };
    plan.runs += one.runs;
    plan.stage_wall_s = plan.stage_wall_s.plus(one.stage_wall_s);
    plan.recommendations[0].versus_single = Some(versus);
    Ok(())
}
