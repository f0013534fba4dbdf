//! The plan update (MODEL.md Section 16): the remaining section's sliding hook load, slide
//! margin and slide limit depth (Section 13) with the friction factor measured so far, at
//! most once per stand.
//!
//! **Decisions**: the measured sliding factor is the smoothed slack-off factor (the string
//! moves downhole, as when sliding), else the pick-up one; it replaces the cased factor while
//! the bit is in casing, else the open-hole one, through `Scenario::with_field_factor` (so the
//! statics and the dynamics both use it). The rows, H_min and the slide limit are the plan's
//! (`plan::roadmap_at`, `scenario::defaults::h_min_default_n`, `plan::slide_limit_md` with
//! helical lock-up ending the slide). Without the HOT the update is static (Section 4). With
//! a HOT in the scenario the tool's setting is checked over the remaining depths: a reduced
//! dynamic run at each (the measured factor in), the sliding hook load with the HOT as the
//! section plan takes it (Section 13), and the slide limit with the tool. Then the placement
//! (and flow) is searched again for the rest of the section with the measured factor
//! ([`super::advice::replan`], issue 33 item 4), with or without a HOT in the string.
//!
//! **The learned tool's effect** (issue 28 item 4): where the monitor's fit of the slides is
//! sound ([`super::HotLearning::sound_fit`]: inside its range, finite standard error), its
//! value replaces the scenario's in both the check and the search (δ0 in `[friction.dahl]`,
//! or the force factor η on the scenario's own setting: the search's candidates carry their
//! own force, so η reaches only the check); the update says which value it used.

use super::advice::{replan, Advice, AdviceMove, HeldAgainst, HOLD_DRAG_REDUCTION};
use super::hot_check::own_setting_run_at;
use super::words::{Quantities, Recorded};
use crate::analysis::RunMetrics;
use crate::calibrate::HotUnknown;
use crate::job::JobContext;
use crate::plan::{
    bit_depths, roadmap_at, slide_limit_md, sliding_hook_load_with_hot_n, DepthRequest, RoadmapRow,
};
use crate::scenario::defaults::h_min_default_n;
use crate::scenario::Scenario;
use rayon::prelude::*;
use serde::Serialize;

/// What a plan update is asked to do: the engine makes one per stand of new depth.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanRequest {
    /// Time of the reading that triggered it (s).
    pub time_s: f64,
    /// Deepest bit depth of the string in the hole so far (m MD).
    pub bit_md_m: f64,
    /// The measured sliding friction factor.
    pub mu: f64,
    /// Where it comes from (`slack_off` or `pick_up` trend).
    pub basis: &'static str,
    /// The tool's effect learned from the slides: the unknown and its value where the fit is
    /// sound, else why the scenario's own value is used.
    pub learned: Result<(HotUnknown, f64), String>,
    /// The advice standing when the update was asked for (the latest update's), which the
    /// re-plan starts from and keeps unless it is beaten by more than
    /// [`super::advice::HOLD_DRAG_REDUCTION`].
    pub standing: Option<Advice>,
}

/// The tool's effect a plan update used: the learned value or the scenario's own.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HotEffectUsed {
    /// `learned` (the monitor's fit of the slides) or `scenario`.
    pub source: &'static str,
    /// `delta0` or `hot_force_factor`.
    pub unknown: &'static str,
    /// Its value (mm for δ0; the factor η).
    pub value: f64,
    /// `mm` or empty.
    pub unit: &'static str,
    /// Why the scenario's value was kept (`None` when the learned one is used).
    pub why_not_learned: Option<String>,
}

impl HotEffectUsed {
    /// In words for the page and the console: `δ0 = 0.150 mm (learned from the slides)`.
    pub fn describe(&self) -> String {
        let symbol = if self.unknown == "delta0" {
            "δ0"
        } else {
            "η"
        };
        let value = format!("{symbol} = {:.3}{}", self.value, unit_suffix(self.unit));
        match &self.why_not_learned {
            None => format!("{value} (learned from the slides)"),
            Some(why) => format!("{value} (the scenario's: {why})"),
        }
    }
}

/// ` mm` for a unit, nothing for a factor.
fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

/// The remaining section with the measured factor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanUpdate {
    /// Time of the reading that triggered it (s).
    pub time_s: f64,
    /// Deepest bit depth logged so far (m MD).
    pub bit_md_m: f64,
    /// The measured sliding friction factor applied.
    pub friction_factor: f64,
    /// `cased` or `open_hole`: which factor it replaces.
    pub applies_to: &'static str,
    /// Where the factor comes from (`slack_off` or `pick_up` trend).
    pub basis: &'static str,
    /// The remaining bit depths (m MD).
    pub depths_m: Vec<f64>,
    /// Static sliding hook load at each (N).
    #[serde(rename = "sliding_hook_load_N")]
    pub sliding_hook_load_n: Vec<f64>,
    /// Slide margin, sliding hook load − H_min (N).
    #[serde(rename = "slide_margin_N")]
    pub slide_margin_n: Vec<f64>,
    /// H_min (N).
    #[serde(rename = "h_min_N")]
    pub h_min_n: f64,
    /// Slide limit without the HOT (m MD); `None` = beyond TD.
    pub slide_limit_md_without_hot: Option<f64>,
    /// With a HOT: the sliding hook load with the tool at its setting at each depth (N; NaN
    /// where the run failed), empty without a tool.
    #[serde(rename = "sliding_hook_load_with_hot_N")]
    pub sliding_hook_load_with_hot_n: Vec<f64>,
    /// With a HOT: the slide margin with it (N).
    #[serde(rename = "slide_margin_with_hot_N")]
    pub slide_margin_with_hot_n: Vec<f64>,
    /// With a HOT: its slide limit (m MD); `None` = beyond TD (or no tool).
    pub slide_limit_md_with_hot: Option<f64>,
    /// What to do about the HOT.
    pub hot_recommendation: String,
    /// Why the remaining section is empty, when it is.
    pub note: Option<String>,
    /// The tool's effect the check and the search used.
    pub hot_effect: HotEffectUsed,
    /// The placement (and flow) searched again for the rest of the section, `None` when no
    /// search was made or nothing was feasible (`advice_note` says why).
    pub advice: Option<Advice>,
    /// Why there is no advice.
    pub advice_note: Option<String>,
    /// The search's best where the standing advice held against it.
    pub held_against: Option<HeldAgainst>,
    /// Dynamic runs of the re-plan.
    pub replan_runs: usize,
    /// Wall time of the re-plan (s; console only: it varies run to run).
    #[serde(skip)]
    pub replan_wall_s: f64,
    /// How far the advice moved against the pre-job plan and the previous stand's advice
    /// (filled in as the update is recorded, [`super::Monitor`]).
    pub moves: Vec<AdviceMove>,
}

/// The update `request` asks for. The remaining depths are the plan's ([`bit_depths`] from
/// the bit's deepest depth), each row the plan's ([`roadmap_at`]), and the slide limit the
/// plan's ([`slide_limit_md`] of the margin, helical lock-up ending the slide as in
/// [`RoadmapRow::limit_indicator_n`]), so `monitor` and `plan` give one limit at one factor;
/// then the re-plan ([`replan`]), whose stop is `ctx`'s.
pub fn plan_update(scenario: &Scenario, request: &PlanRequest, ctx: &JobContext) -> PlanUpdate {
    let PlanRequest {
        time_s,
        bit_md_m,
        mu,
        basis,
        ..
    } = *request;
    let in_casing = scenario.wellbore.is_cased_at(bit_md_m);
    let mut at = scenario.with_field_factor(in_casing, mu);
    let hot_effect = apply_learned(&mut at, &request.learned);
    let applies_to = if in_casing { "cased" } else { "open_hole" };
    let (depths_m, note) = remaining_depths(&at, bit_md_m);
    let rows: Vec<Option<RoadmapRow>> = depths_m
        .par_iter()
        .map(|&d| at.at_bit_depth(d).and_then(|here| roadmap_at(&here, &[])))
        .collect();
    let block = scenario.operation.block_weight_n;
    let h_min_n = scenario.plan.h_min_n.unwrap_or_else(|| {
        let deepest = rows.last().and_then(Option::as_ref);
        h_min_default_n(block, deepest.map_or(0.0, |r| r.buoyed_weight_n.max(0.0)))
    });
    let sliding_hook_load_n: Vec<f64> = rows
        .iter()
        .map(|r| r.as_ref().map_or(f64::NAN, |r| r.loads.sliding_n))
        .collect();
    let slide_margin_n: Vec<f64> = sliding_hook_load_n.iter().map(|h| h - h_min_n).collect();
    let slide_limit = limit_of(&depths_m, &rows, &slide_margin_n);
    let has_hot = scenario.hot.setting.amplitude_n > 0.0;
    let with_hot = if has_hot {
        sliding_with_hot(&at, &depths_m, &sliding_hook_load_n)
    } else {
        Vec::new()
    };
    let slide_margin_with_hot_n: Vec<f64> = with_hot.iter().map(|h| h - h_min_n).collect();
    let slide_limit_with_hot = if has_hot {
        limit_of(&depths_m, &rows, &slide_margin_with_hot_n)
    } else {
        None
    };
    let replanned = match &note {
        Some(note) => Err(note.clone()),
        None => replan(&at, &depths_m, h_min_n, request.standing.as_ref(), ctx),
    };
    let mut update = PlanUpdate {
        time_s,
        bit_md_m,
        friction_factor: mu,
        applies_to,
        basis,
        depths_m,
        sliding_hook_load_n,
        slide_margin_n,
        h_min_n,
        slide_limit_md_without_hot: slide_limit,
        sliding_hook_load_with_hot_n: with_hot,
        slide_margin_with_hot_n,
        slide_limit_md_with_hot: slide_limit_with_hot,
        hot_recommendation: String::new(),
        note,
        hot_effect,
        advice_note: replanned.as_ref().err().cloned(),
        held_against: replanned.as_ref().ok().and_then(|r| r.held_against.clone()),
        replan_runs: replanned.as_ref().map_or(0, |r| r.runs),
        replan_wall_s: replanned.as_ref().map_or(0.0, |r| r.wall_s),
        advice: replanned.ok().map(|r| r.advice),
        moves: Vec::new(),
    };
    update.hot_recommendation = update.hot_recommendation_in(scenario, &Recorded);
    update
}

impl PlanUpdate {
    /// Why the remaining section is empty, with the quantities shown by `q` (the recorded
    /// [`PlanUpdate::note`] when the plan's own error says why).
    pub fn note_in(&self, scenario: &Scenario, q: &dyn Quantities) -> Option<String> {
        let td_m = section_td_m(scenario);
        self.note.as_ref().map(|note| {
            if self.bit_md_m >= td_m {
                td_note(self.bit_md_m, td_m, q)
            } else {
                note.clone()
            }
        })
    }

    /// Why the advice held against the search's best, with the quantities shown by `q`.
    pub fn held_note_in(&self, q: &dyn Quantities) -> Option<String> {
        self.held_against.as_ref().map(|h| {
            format!(
                "the advice holds: the search's best, {}, gains {:.1} pp over it (a move needs more than {:.0} pp)",
                h.searched.describe_in(q),
                100.0 * h.gain,
                100.0 * HOLD_DRAG_REDUCTION
            )
        })
    }

    /// Why there is no advice, with the quantities shown by `q`.
    pub fn advice_note_in(&self, scenario: &Scenario, q: &dyn Quantities) -> Option<String> {
        if self.advice_note.is_some() && self.advice_note == self.note {
            self.note_in(scenario, q)
        } else {
            self.advice_note.clone()
        }
    }

    /// What to do about the HOT, with the quantities shown by `q`: the slide limits, the
    /// tool's setting and the re-planned advice ([`PlanUpdate::hot_recommendation`] is this
    /// as recorded).
    pub fn hot_recommendation_in(&self, scenario: &Scenario, q: &dyn Quantities) -> String {
        if let Some(note) = self.note_in(scenario, q) {
            return note;
        }
        let key = format!("friction_factor_{}", self.applies_to);
        let replanned = match &self.advice {
            Some(a) => format!(
                "re-planned for the rest of the section: {}, worst-case DR {:.1} %",
                a.describe_in(q),
                100.0 * a.worst_drag_reduction
            ),
            None => format!(
                "no re-plan: {}",
                self.advice_note_in(scenario, q).unwrap_or_default()
            ),
        };
        format!(
            "{}; {replanned}",
            recommendation(
                scenario,
                (
                    self.slide_limit_md_without_hot,
                    self.slide_limit_md_with_hot
                ),
                self.sliding_hook_load_with_hot_n
                    .iter()
                    .any(|h| !h.is_finite()),
                &format!("{} = {:.3}", q.key(&key), self.friction_factor),
                q,
            )
        )
    }
}

/// Puts the learned value into `at` where it is sound, and says which value the update uses.
fn apply_learned(at: &mut Scenario, learned: &Result<(HotUnknown, f64), String>) -> HotEffectUsed {
    let unknown = match learned {
        Ok((u, _)) => *u,
        Err(_) if HotUnknown::Delta0.check(at).is_ok() => HotUnknown::Delta0,
        Err(_) => HotUnknown::Force,
    };
    let (value, why_not_learned) = match learned {
        Ok((u, v)) => {
            u.apply(at, *v);
            (*v, None)
        }
        Err(why) => (
            match unknown {
                HotUnknown::Delta0 => at.friction.dahl.presliding_distance_m * 1e3,
                HotUnknown::Force => 1.0,
            },
            Some(why.clone()),
        ),
    };
    HotEffectUsed {
        source: if why_not_learned.is_none() {
            "learned"
        } else {
            "scenario"
        },
        unknown: unknown.name(),
        value,
        unit: unknown.unit(),
        why_not_learned,
    }
}

/// The plan's remaining bit depths from `bit_md_m` to the section's TD, or none with the
/// reason in words about the well.
fn remaining_depths(at: &Scenario, bit_md_m: f64) -> (Vec<f64>, Option<String>) {
    let td_m = section_td_m(at);
    if bit_md_m >= td_m {
        return (Vec::new(), Some(td_note(bit_md_m, td_m, &Recorded)));
    }
    let request = DepthRequest {
        from_md_m: Some(bit_md_m),
        ..DepthRequest::default()
    };
    match bit_depths(at, request) {
        Ok(d) => (d, None),
        Err(e) => (
            Vec::new(),
            Some(format!(
                "the rest of the section from {bit_md_m:.1} m MD cannot be planned: {}",
                e.message
            )),
        ),
    }
}

/// The section's TD (m MD): the plan's end, else the scenario's bit depth.
fn section_td_m(scenario: &Scenario) -> f64 {
    scenario.plan.to_md_m.unwrap_or(scenario.operation.bit_md_m)
}

/// The bit at or below the section's TD, in words.
fn td_note(bit_md_m: f64, td_m: f64, q: &dyn Quantities) -> String {
    format!(
        "the bit ({}) has reached the section's TD ({}): no section is left to slide",
        q.depth(bit_md_m),
        q.depth(td_m)
    )
}

/// The slide limit (m MD) of `margin_n` at `depths_m`, helical lock-up in `rows` ending the
/// slide as in the plan.
fn limit_of(depths_m: &[f64], rows: &[Option<RoadmapRow>], margin_n: &[f64]) -> Option<f64> {
    let indicator: Vec<f64> = rows
        .iter()
        .zip(margin_n)
        .map(|(r, &m)| r.as_ref().map_or(m, |r| r.limit_indicator_n(m)))
        .collect();
    slide_limit_md(depths_m, &indicator)
}

/// What to do about the HOT, given the slide limits `(without, with)` the tool, whether a run
/// with it failed, and the measured factor as a scenario key (`factor`).
fn recommendation(
    scenario: &Scenario,
    (without, with): (Option<f64>, Option<f64>),
    run_failed: bool,
    factor: &str,
    q: &dyn Quantities,
) -> String {
    let limit_text = match without {
        Some(md) => format!("the slide limit without a HOT is {}", q.depth(md)),
        None => "the section slides to TD without a HOT".to_string(),
    };
    let hot = &scenario.hot;
    if hot.setting.amplitude_n > 0.0 {
        let setting = format!(
            "the HOT at {} from the bit ({}, {:.1} Hz)",
            q.length(hot.setting.placement_m),
            q.force(hot.setting.amplitude_n),
            hot.setting.frequency_hz
        );
        let plan = q.command("hotadvisor plan");
        match (with, run_failed) {
            (_, true) => format!("{limit_text}; a run of {setting} failed at a remaining depth: re-run {plan} with {factor}"),
            (None, false) => format!("{limit_text}; with {setting} the section slides to TD at {factor}: keep the tool's setting"),
            (Some(md), false) => format!("{limit_text}; with {setting} the slide limit is {} at {factor}: move the tool as re-planned", q.depth(md)),
        }
    } else if without.is_some() {
        format!("{limit_text} at {factor}: a HOT is needed beyond it")
    } else {
        format!("{limit_text}: no HOT needed at {factor}")
    }
}

/// The sliding hook load with `at`'s HOT at its own setting at each of `depths_m` (N, NaN
/// where the run fails), from a reduced run there and the static sliding hook load
/// `static_sliding_n` (MODEL.md Section 13). The runs are independent: run in parallel, kept
/// in depth order.
fn sliding_with_hot(at: &Scenario, depths_m: &[f64], static_sliding_n: &[f64]) -> Vec<f64> {
    depths_m
        .par_iter()
        .zip(static_sliding_n)
        .map(|(&d, &static_n)| match own_setting_run_at(at, d) {
            Ok((here, run)) => sliding_hook_load_with_hot_n(
                static_n,
                &RunMetrics::of(&run),
                run.wob_gain_n,
                here.dynamics.bit,
            ),
            Err(_) => f64::NAN,
        })
        .collect()
}
