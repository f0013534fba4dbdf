//! What the extra tools buy (MODEL.md Section 15): the best single tool at the same flow and
//! setting, searched over the placement box, against the recommended tools; and the
//! diagnostic run of the recommended tools with tool 2 running 2 % faster.

use super::candidate::{Candidate, FlowChoice};
use super::phases::{self, PhaseObjective, PhaseOutcome, MUD_COUPLING_LEFT_OUT};
use super::problem::HotProblem;
use crate::analysis::model_with_tools_at;
use crate::dynamics::{simulate, RunSpec};
use crate::scenario::HotSetting;
use crate::scenario::Scenario;
use rayon::prelude::*;
use serde::Serialize;

/// Frequency ratio of tool 2 in the diagnostic run (MODEL.md Section 15).
pub const DIAGNOSTIC_FREQUENCY_RATIO: f64 = 1.02;

/// Most single-tool placements tried over the box.
const SINGLE_PLACEMENTS: usize = 29;

/// The recommended tools against the best single tool at the same flow.
#[derive(Debug, Clone, Serialize)]
pub struct VersusSingle {
    /// The best single tool's placement (m from the bit).
    pub placement_m: f64,
    /// Its drag reduction.
    pub drag_reduction_single: f64,
    /// The tools' drag reduction (the objective over phase).
    pub drag_reduction: f64,
    /// Slide limit depth with the single tool (m MD); `None` beyond TD or, for `optimize`
    /// (one bit depth), not formed: the section plan gives it.
    pub slide_limit_md_single: Option<f64>,
    /// Slide limit depth with the tools (m MD), as above.
    pub slide_limit_md: Option<f64>,
    /// Slide margin at TD with the single tool (N), from a plan; `None` in `optimize`.
    #[serde(rename = "slide_margin_at_td_single_N")]
    pub slide_margin_at_td_single_n: Option<f64>,
    /// Slide margin at TD with the tools (N), from a plan.
    #[serde(rename = "slide_margin_at_td_N")]
    pub slide_margin_at_td_n: Option<f64>,
    /// Pressure drop of the tools beyond the first at the flow (Pa); `None` without a
    /// catalogue tool.
    #[serde(rename = "extra_pressure_drop_Pa")]
    pub extra_pressure_drop_pa: Option<f64>,
}

/// What a result with several tools says beside its recommendations.
#[derive(Debug, Clone, Serialize)]
pub struct SeveralTools {
    /// Tools in the string.
    pub tools: usize,
    /// The objective over phase.
    pub objective: PhaseObjective,
    /// The relative phases each candidate was run at (rad, tools 2.. against tool 1).
    pub phase_set_rad: Vec<Vec<f64>>,
    /// What the model leaves out.
    pub left_out: &'static str,
    /// The best recommendation with tool 2 running 2 % faster (phase drifting through the
    /// run): its DR beside the phase mean; not optimised.
    pub diagnostic: Option<Diagnostic>,
}

/// The diagnostic run of MODEL.md Section 15.
#[derive(Debug, Clone, Serialize)]
pub struct Diagnostic {
    /// Tool 2's frequency over tool 1's.
    pub frequency_ratio: f64,
    /// DR of the run with drifting phase.
    pub drag_reduction: f64,
    /// The phase mean of the same candidate.
    pub drag_reduction_phase_mean: f64,
    /// WOB fluctuation of the run.
    pub wob_fluctuation: f64,
}

/// The best single tool at `setting`'s amplitude and frequency (the flow's) on the one-tool
/// `single` scenario, over the placement box: its candidate.
pub fn best_single(single: &Scenario, spec: &RunSpec, setting: &HotSetting) -> Option<Candidate> {
    let problem = HotProblem::with_windows(single, *spec, None).ok()?;
    let (lo, hi) = single.optimize.placement_m;
    let step = ((hi - lo) / (SINGLE_PLACEMENTS - 1) as f64).max(single.dynamics.element_length_m);
    let count = (((hi - lo) / step).floor() as usize + 1).min(SINGLE_PLACEMENTS);
    let mut placements: Vec<f64> = (0..count)
        .map(|i| problem.snap_placement(lo + step * i as f64))
        .collect();
    placements.dedup();
    let evaluated: Vec<Candidate> = placements
        .par_iter()
        .map(|&d| {
            problem.evaluate_setting(
                HotSetting::single(setting.amplitude_n, setting.frequency_hz, d),
                spec,
            )
        })
        .collect();
    let best = |feasible: bool| {
        evaluated
            .iter()
            .filter(|c| c.feasible == feasible && c.metrics.drag_reduction.is_finite())
            .max_by(|a, b| {
                a.metrics
                    .drag_reduction
                    .total_cmp(&b.metrics.drag_reduction)
            })
            .cloned()
    };
    best(true).or_else(|| best(false))
}

/// Pressure drop of every tool beyond the first of `setting` at `flow` (Pa); `None` without
/// a flow or its catalogue tool.
pub fn extra_pressure_drop_pa(
    scenario: &Scenario,
    setting: &HotSetting,
    flow: Option<&FlowChoice>,
) -> Option<f64> {
    let flow = flow?;
    let tool = scenario.hydraulics.as_ref()?.tools.get(flow.tool_index)?;
    let at = tool
        .at(scenario.fluid.mud_density_kg_per_m3, flow.flow_rate_m3_s)
        .ok()?;
    Some((setting.placements_m().len() - 1) as f64 * at.pressure_drop_pa)
}

/// The diagnostic of MODEL.md Section 15 for the best `setting`, whose runs at the phase set
/// gave `phases` (their mean is reported beside it; they are not run again).
pub fn diagnostic(
    scenario: &Scenario,
    spec: &RunSpec,
    s: &HotSetting,
    phases: &[PhaseOutcome],
) -> Option<Diagnostic> {
    let placements = s.placements_m();
    let (_, model) = model_with_tools_at(scenario, &placements).ok()?;
    let phase_0 = vec![0.0; placements.len() - 1];
    let run_spec = RunSpec {
        extra_sources: phases::extra_sources(s.amplitude_n, &phase_0, DIAGNOSTIC_FREQUENCY_RATIO),
        ..spec.with_hot(s.amplitude_n, s.frequency_hz)
    };
    let run = simulate(&model, &run_spec, s.placement_m, Vec::new()).ok()?;
    let mean: Vec<f64> = phases.iter().map(|p| p.drag_reduction).collect();
    Some(Diagnostic {
        frequency_ratio: DIAGNOSTIC_FREQUENCY_RATIO,
        drag_reduction: run.drag_reduction,
        drag_reduction_phase_mean: PhaseObjective::Mean.of(&mean),
        wob_fluctuation: run.wob_fluctuation_ratio,
    })
}

/// The several-tools summary of a search on `scenario`, the diagnostic of `best` (its setting
/// and its phases' outcomes).
pub fn several_tools(
    scenario: &Scenario,
    spec: &RunSpec,
    best: Option<(&HotSetting, &[PhaseOutcome])>,
) -> SeveralTools {
    let tools = scenario.hot.tool_count();
    SeveralTools {
        tools,
        objective: scenario.optimize.phase_objective,
        phase_set_rad: phases::phase_set(tools),
        left_out: MUD_COUPLING_LEFT_OUT,
        diagnostic: best.and_then(|(s, p)| diagnostic(scenario, spec, s, p)),
    }
}
