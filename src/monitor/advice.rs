//! The placement re-planned at a stand (MODEL.md Sections 13 and 16, issue 33 item 4): the
//! section plan's search over placement and flow (or the free (Fa, f) box) for the rest of
//! the section with the measured factors, and how far its advice moved against the pre-job
//! plan and the previous stand's advice.
//!
//! **Decisions** (MODEL.md is silent):
//! - The search is `plan::plan_section` with [`monitor_plan_options`]: 8 evaluations (the
//!   search's floor) at 2 search depths, 1 recommendation verified at every remaining depth,
//!   no uncertainty band (a stand leaves no time for the band's runs; `hotadvisor plan`
//!   gives it), over [`REPLAN_DEPTHS`] of the remaining depths (both ends and evenly
//!   between: the verification's runs grow with the depths). One re-plan on F-4 costs about
//!   1 s of CPU (docs/monitor.md has the wall times measured).
//! - The advice "moved" when its placement moved more than [`SAME_PLACEMENT_M`] (15 m) or
//!   its flow more than [`SAME_FLOW_M3_S`] (0.5 L/s): issue 33's tolerance for "the same
//!   advice" between two searches; below it the difference is the search's own scatter.

use super::words::{signed_flow, signed_length, Quantities, Recorded};
use crate::job::JobContext;
use crate::plan::{plan_section, PlanOptions, SectionPlan};
use crate::scenario::Scenario;
use serde::Serialize;

/// How many of the remaining depths the re-plan verifies at (both ends and evenly between).
pub const REPLAN_DEPTHS: usize = 5;

/// Placements within this of each other (m) are the same advice (issue 33's tolerance).
pub const SAME_PLACEMENT_M: f64 = 15.0;
/// Flows within this of each other (m³/s, 0.5 L/s) are the same advice.
pub const SAME_FLOW_M3_S: f64 = 0.5e-3;

/// The search a plan update makes: small enough that one re-plan fits in a stand (see the
/// module's decisions); the rest is `hotadvisor plan`'s default (its search mode included).
pub fn monitor_plan_options(scenario: &Scenario) -> PlanOptions {
    PlanOptions {
        budget: 8,
        search_depths: 2,
        recommendations: 1,
        uncertainty: false,
        ..PlanOptions::standard(scenario.plan.objective)
    }
}

/// One piece of advice: where the tool goes and at which flow (or force and frequency).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Advice {
    /// Distance from the bit to the tool's lower end (m).
    pub placement_from_bit_m: f64,
    /// Force amplitude Fa (N).
    #[serde(rename = "amplitude_N")]
    pub amplitude_n: f64,
    /// Frequency f (Hz).
    #[serde(rename = "frequency_Hz")]
    pub frequency_hz: f64,
    /// Flow rate (m³/s) where the search ran on the flow (a `[[hot_tool]]` catalogue).
    pub flow_m3_s: Option<f64>,
    /// The catalogue tool, with the flow.
    pub tool: Option<String>,
    /// Worst-case DR over the remaining depths (NaN for a pre-job plan read without it).
    pub worst_drag_reduction: f64,
    /// Slide limit with the tool there (m MD), `None` = beyond TD.
    pub slide_limit_md_with_hot: Option<f64>,
}

impl Advice {
    /// The first recommendation of `plan`, `None` when nothing was feasible.
    pub fn of_plan(plan: &SectionPlan) -> Option<Advice> {
        plan.recommendations.first().map(|r| Advice {
            placement_from_bit_m: r.setting.placement_m,
            amplitude_n: r.setting.amplitude_n,
            frequency_hz: r.setting.frequency_hz,
            flow_m3_s: r.flow.as_ref().map(|f| f.flow_rate_m3_s),
            tool: r.flow.as_ref().map(|f| f.tool.clone()),
            worst_drag_reduction: r.worst_drag_reduction,
            slide_limit_md_with_hot: r.slide_limit_md_with_hot,
        })
    }

    /// The first recommendation of a `plan.json` written by `hotadvisor plan` (the pre-job
    /// plan); the error names the key that is missing or not a number.
    pub fn from_plan_json(plan: &serde_json::Value) -> Result<Advice, String> {
        let first = plan
            .get("recommendations")
            .and_then(|r| r.get(0))
            .ok_or("no `recommendations[0]`: expected the plan.json of `hotadvisor plan` with at least one recommendation")?;
        let number = |key: &str| {
            first
                .get(key)
                .and_then(serde_json::Value::as_f64)
                .ok_or(format!(
                "`recommendations[0].{key}`: expected a number (the plan.json of `hotadvisor plan`)"
            ))
        };
        let optional = |key: &str| first.get(key).and_then(serde_json::Value::as_f64);
        Ok(Advice {
            placement_from_bit_m: number("placement_m")?,
            amplitude_n: number("amplitude_N")?,
            frequency_hz: number("frequency_Hz")?,
            flow_m3_s: optional("flow_rate_m3_s"),
            tool: first
                .get("tool")
                .and_then(serde_json::Value::as_str)
                .map(str::to_string),
            worst_drag_reduction: optional("worst_drag_reduction").unwrap_or(f64::NAN),
            slide_limit_md_with_hot: optional("slide_limit_md_with_hot"),
        })
    }

    /// The advice in words, SI and oilfield: `240 m (787 ft) from the bit, 31.0 L/s (491
    /// gpm)` or, on the free box, `..., 40.0 kN (8.99 klbf) at 20.3 Hz`.
    pub fn describe(&self) -> String {
        self.describe_in(&Recorded)
    }

    /// The advice in words with the quantities shown by `q`.
    pub fn describe_in(&self, q: &dyn Quantities) -> String {
        let place = format!("{} from the bit", q.length(self.placement_from_bit_m));
        match self.flow_m3_s {
            Some(flow) => format!("{place}, {}", q.flow(flow)),
            None => format!(
                "{place}, {} at {:.1} Hz",
                q.force(self.amplitude_n),
                self.frequency_hz
            ),
        }
    }
}

/// How far the advice moved against an earlier one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AdviceMove {
    /// `pre_job_plan` or `previous_stand`.
    pub against: &'static str,
    /// The earlier advice.
    pub earlier: Advice,
    /// Placement now less placement then (m; positive = further from the bit).
    pub placement_moved_m: f64,
    /// Flow now less flow then (m³/s), where both have one.
    pub flow_moved_m3_s: Option<f64>,
    /// Whether it moved beyond [`SAME_PLACEMENT_M`] or [`SAME_FLOW_M3_S`].
    pub moved: bool,
    /// The statement, SI and oilfield.
    pub text: String,
}

impl AdviceMove {
    /// `now` against `earlier` (`against` names which).
    pub fn between(against: &'static str, earlier: &Advice, now: &Advice) -> AdviceMove {
        let dp = now.placement_from_bit_m - earlier.placement_from_bit_m;
        let dq = match (now.flow_m3_s, earlier.flow_m3_s) {
            (Some(a), Some(b)) => Some(a - b),
            _ => None,
        };
        let moved = dp.abs() > SAME_PLACEMENT_M || dq.is_some_and(|d| d.abs() > SAME_FLOW_M3_S);
        let mut mv = AdviceMove {
            against,
            earlier: earlier.clone(),
            placement_moved_m: dp,
            flow_moved_m3_s: dq,
            moved,
            text: String::new(),
        };
        mv.text = mv.text_in(now, &Recorded);
        mv
    }

    /// The statement of `now` against the earlier advice, with the quantities shown by `q`.
    pub fn text_in(&self, now: &Advice, q: &dyn Quantities) -> String {
        let whom = match self.against {
            "pre_job_plan" => "pre-job plan",
            _ => "previous stand's advice",
        };
        let earlier = &self.earlier;
        if self.moved {
            let mut t = format!(
                "the advice moved against the {whom}: placement {}, {} → {}",
                signed_length(q, self.placement_moved_m),
                earlier.describe_in(q),
                now.describe_in(q)
            );
            if let Some(d) = self.flow_moved_m3_s {
                t.push_str(&format!("; flow {}", signed_flow(q, d)));
            }
            t
        } else {
            format!(
                "the advice did not move against the {whom}: {} (within {} and {} of {})",
                now.describe_in(q),
                q.length(SAME_PLACEMENT_M),
                q.flow(SAME_FLOW_M3_S),
                earlier.describe_in(q)
            )
        }
    }
}
/// A re-plan's advice and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Replanned {
    /// The first recommendation.
    pub advice: Advice,
    /// Dynamic runs it made.
    pub runs: usize,
    /// Its wall time (s; console only, never in the JSON: it varies run to run).
    pub wall_s: f64,
}

/// The section plan of `at` (the measured factors and the learned tool's effect already in)
/// over [`REPLAN_DEPTHS`] of `depths_m` against `h_min_n`, with the monitor's search; its first recommendation,
/// or why there is none. `ctx`'s stop ends the search early (a newer stand supersedes it):
/// then the result is `Err` and is not used.
pub fn replan(
    at: &Scenario,
    depths_m: &[f64],
    h_min_n: f64,
    ctx: &JobContext,
) -> Result<Replanned, String> {
    if depths_m.len() < 2 {
        return Err("fewer than two bit depths are left: nothing to re-plan".to_string());
    }
    let n = depths_m.len();
    let count = REPLAN_DEPTHS.min(n);
    let mut picked: Vec<f64> = (0..count)
        .map(|i| depths_m[((n - 1) * i + (count - 1) / 2) / (count - 1)])
        .collect();
    picked.dedup();
    let plan = plan_section(
        at,
        &picked,
        &[],
        Some(h_min_n),
        monitor_plan_options(at),
        ctx,
    )
    .map_err(|e| format!("the re-plan failed: {e}"))?;
    if plan.termination.is_interrupted() {
        return Err("superseded by a newer stand".to_string());
    }
    match Advice::of_plan(&plan) {
        Some(advice) => Ok(Replanned {
            advice,
            runs: plan.runs,
            wall_s: plan.wall_s,
        }),
        None => Err(
            "no placement is feasible at every remaining depth with the measured factors"
                .to_string(),
        ),
    }
}
