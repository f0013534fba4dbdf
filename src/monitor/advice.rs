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
//! - **The advice holds** unless the new search beats it by more than
//!   [`HOLD_DRAG_REDUCTION`] (1 pp of the plan's objective, worst-case DR by default): the
//!   search starts from the standing advice (a warm start) and verifies its best two
//!   distinct settings; when the standing advice is one of them and the best gains no more
//!   than 1 pp over it, it is kept and the update says what the search found instead. On a
//!   flat objective the search's own best wanders with its start: on XX-1 the full search's
//!   placement is 270, 495 or 525 m with its seed at 30.9, 30.3 and 29.0 % DR, and on F-4
//!   the per-stand advice swung between 285 and 535 m at 0.1-1 pp apart before this rule.

use super::words::{signed_flow, signed_length, Quantities, Recorded};
use crate::job::JobContext;
use crate::optimize::StartPoint;
use crate::plan::{plan_section, PlanOptions, PlanRecommendation, SectionPlan};
use crate::scenario::{HotSetting, Scenario};
use serde::Serialize;

/// How many of the remaining depths the re-plan verifies at (both ends and evenly between).
pub const REPLAN_DEPTHS: usize = 5;

/// Placements within this of each other (m) are the same advice (issue 33's tolerance).
pub const SAME_PLACEMENT_M: f64 = 15.0;
/// Flows within this of each other (m³/s, 0.5 L/s) are the same advice.
pub const SAME_FLOW_M3_S: f64 = 0.5e-3;
/// On the free (Fa, f) box, amplitudes within this of each other (N) are the same advice.
pub const SAME_AMPLITUDE_N: f64 = 1e3;
/// On the free (Fa, f) box, frequencies within this of each other (Hz) are the same advice.
pub const SAME_FREQUENCY_HZ: f64 = 0.2;
/// The gain in the plan's objective (DR as a fraction: 0.01 = 1 pp) a re-plan's best must
/// make over the standing advice to replace it.
pub const HOLD_DRAG_REDUCTION: f64 = 0.01;

/// The search a plan update makes: small enough that one re-plan fits in a stand (see the
/// module's decisions); the rest is `hotadvisor plan`'s default (its search mode included).
/// With a `standing` advice the search starts from it and verifies two settings, so that
/// the advice can hold ([`HOLD_DRAG_REDUCTION`]).
pub fn monitor_plan_options(scenario: &Scenario, standing: Option<&Advice>) -> PlanOptions {
    PlanOptions {
        budget: 8,
        search_depths: 2,
        recommendations: 1 + usize::from(standing.is_some()),
        uncertainty: false,
        start_from: standing.map(Advice::start_point),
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
    /// The catalogue tool's index, with the flow (`None` read from a plan.json).
    #[serde(skip)]
    pub tool_index: Option<usize>,
}

impl Advice {
    /// The first recommendation of `plan`, `None` when nothing was feasible.
    pub fn of_plan(plan: &SectionPlan) -> Option<Advice> {
        plan.recommendations.first().map(Advice::of_recommendation)
    }

    /// The advice a recommendation gives.
    pub fn of_recommendation(r: &PlanRecommendation) -> Advice {
        Advice {
            placement_from_bit_m: r.setting.placement_m,
            amplitude_n: r.setting.amplitude_n,
            frequency_hz: r.setting.frequency_hz,
            flow_m3_s: r.flow.as_ref().map(|f| f.flow_rate_m3_s),
            tool: r.flow.as_ref().map(|f| f.tool.clone()),
            worst_drag_reduction: r.worst_drag_reduction,
            slide_limit_md_with_hot: r.slide_limit_md_with_hot,
            tool_index: r.flow.as_ref().map(|f| f.tool_index),
        }
    }

    /// Where a search starting from this advice starts: its setting (tool 1's placement;
    /// further tools at the lowest place above it) and flow.
    pub fn start_point(&self) -> StartPoint {
        StartPoint {
            setting: HotSetting {
                amplitude_n: self.amplitude_n,
                frequency_hz: self.frequency_hz,
                placement_m: self.placement_from_bit_m,
                further_placements_m: Default::default(),
            },
            flow: self.flow_m3_s.map(|q| (self.tool_index.unwrap_or(0), q)),
        }
    }

    /// Whether `other` is the same advice (issue 33's tolerance): placements within
    /// [`SAME_PLACEMENT_M`], and flows within [`SAME_FLOW_M3_S`] or, on the free box,
    /// amplitudes within [`SAME_AMPLITUDE_N`] and frequencies within [`SAME_FREQUENCY_HZ`].
    pub fn same_as(&self, other: &Advice) -> bool {
        let near = |a: f64, b: f64, tolerance: f64| (a - b).abs() <= tolerance;
        let setting_near = match (self.flow_m3_s, other.flow_m3_s) {
            (Some(a), Some(b)) => near(a, b, SAME_FLOW_M3_S),
            (None, None) => {
                near(self.amplitude_n, other.amplitude_n, SAME_AMPLITUDE_N)
                    && near(self.frequency_hz, other.frequency_hz, SAME_FREQUENCY_HZ)
            }
            _ => true,
        };
        near(
            self.placement_from_bit_m,
            other.placement_from_bit_m,
            SAME_PLACEMENT_M,
        ) && setting_near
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
            tool_index: None,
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
    /// Whether it is not the same advice ([`Advice::same_as`]).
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
        let moved = !now.same_as(earlier);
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
            let setting = match now.flow_m3_s {
                Some(_) => q.flow(SAME_FLOW_M3_S),
                None => format!("{}, {SAME_FREQUENCY_HZ} Hz", q.force(SAME_AMPLITUDE_N)),
            };
            format!(
                "the advice did not move against the {whom}: {} (within {} and {setting} of {})",
                now.describe_in(q),
                q.length(SAME_PLACEMENT_M),
                earlier.describe_in(q)
            )
        }
    }
}
/// The search's best, kept from replacing the standing advice because it gains too little.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeldAgainst {
    /// The search's best setting.
    pub searched: Advice,
    /// Its objective less the standing advice's, both verified now (DR as a fraction).
    pub gain: f64,
}

/// A re-plan's advice and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct Replanned {
    /// The advice: the search's best, or the standing advice where it holds.
    pub advice: Advice,
    /// The search's best where the standing advice held against it.
    pub held_against: Option<HeldAgainst>,
    /// Dynamic runs it made.
    pub runs: usize,
    /// Its wall time (s; console only, never in the JSON: it varies run to run).
    pub wall_s: f64,
}

/// The section plan of `at` (the measured factors and the learned tool's effect already in)
/// over [`REPLAN_DEPTHS`] of `depths_m` against `h_min_n`, with the monitor's search from the
/// `standing` advice; its first recommendation, or the standing advice where it holds
/// ([`HOLD_DRAG_REDUCTION`]), or why there is none. `ctx`'s stop ends the search early (a
/// newer stand supersedes it): then the result is `Err` and is not used.
pub fn replan(
    at: &Scenario,
    depths_m: &[f64],
    h_min_n: f64,
    standing: Option<&Advice>,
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
        monitor_plan_options(at, standing),
        ctx,
    )
    .map_err(|e| format!("the re-plan failed: {e}"))?;
    if plan.termination.is_interrupted() {
        return Err("superseded by a newer stand".to_string());
    }
    let Some(best) = plan.recommendations.first() else {
        return Err(
            "no placement is feasible at every remaining depth with the measured factors"
                .to_string(),
        );
    };
    let searched = Advice::of_recommendation(best);
    let value = |r: &PlanRecommendation| r.objective_value(plan.objective);
    let held = standing.filter(|s| !s.same_as(&searched)).and_then(|s| {
        (plan.recommendations[1..].iter())
            .find(|r| Advice::of_recommendation(r).same_as(s))
            .filter(|r| value(best) - value(r) <= HOLD_DRAG_REDUCTION)
    });
    let (advice, held_against) = match held {
        Some(kept) => (
            Advice::of_recommendation(kept),
            Some(HeldAgainst {
                gain: value(best) - value(kept),
                searched,
            }),
        ),
        None => (searched, None),
    };
    Ok(Replanned {
        advice,
        held_against,
        runs: plan.runs,
        wall_s: plan.wall_s,
    })
}
