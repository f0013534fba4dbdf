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
//! section plan takes it (Section 13), and the slide limit with the tool. The update does not
//! search a new placement (the section plan's search takes minutes, a stand takes less):
//! where the tool no longer slides the section to TD it says to re-run `hotadvisor plan` with
//! the measured factor.

use super::hot_check::own_setting_run_at;
use crate::analysis::RunMetrics;
use crate::plan::{
    bit_depths, roadmap_at, slide_limit_md, sliding_hook_load_with_hot_n, DepthRequest, RoadmapRow,
};
use crate::scenario::defaults::h_min_default_n;
use crate::scenario::Scenario;
use rayon::prelude::*;
use serde::Serialize;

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
}

/// The update after the reading at `time_s`, with the bit's deepest depth `bit_md_m` so far
/// and the measured factor `mu` (from `basis`). The remaining depths are the plan's
/// ([`bit_depths`] from `bit_md_m`), each row the plan's ([`roadmap_at`]), and the slide
/// limit the plan's ([`slide_limit_md`] of the margin, helical lock-up ending the slide as in
/// [`RoadmapRow::limit_indicator_n`]), so `monitor` and `plan` give one limit at one factor.
pub fn plan_update(
    scenario: &Scenario,
    time_s: f64,
    bit_md_m: f64,
    mu: f64,
    basis: &'static str,
) -> PlanUpdate {
    let in_casing = scenario.wellbore.is_cased_at(bit_md_m);
    let at = scenario.with_field_factor(in_casing, mu);
    let (applies_to, which) = if in_casing {
        ("cased", "friction_factor_cased")
    } else {
        ("open_hole", "friction_factor_open_hole")
    };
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
    let hot_recommendation = match &note {
        Some(note) => note.clone(),
        None => recommendation(
            scenario,
            (slide_limit, slide_limit_with_hot),
            with_hot.iter().any(|h| !h.is_finite()),
            &format!("{which} = {mu:.3}"),
        ),
    };
    PlanUpdate {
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
        hot_recommendation,
        note,
    }
}

/// The plan's remaining bit depths from `bit_md_m` to the section's TD, or none with the
/// reason in words about the well.
fn remaining_depths(at: &Scenario, bit_md_m: f64) -> (Vec<f64>, Option<String>) {
    let td_m = at.plan.to_md_m.unwrap_or(at.operation.bit_md_m);
    if bit_md_m >= td_m {
        return (
            Vec::new(),
            Some(format!(
                "the bit ({bit_md_m:.1} m MD) has reached the section's TD ({td_m:.1} m MD): no section is left to slide"
            )),
        );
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
) -> String {
    let limit_text = match without {
        Some(md) => format!("the slide limit without a HOT is {md:.1} m MD"),
        None => "the section slides to TD without a HOT".to_string(),
    };
    let hot = &scenario.hot;
    if hot.setting.amplitude_n > 0.0 {
        let setting = format!(
            "the HOT at {:.0} m from the bit ({:.1} kN, {:.1} Hz)",
            hot.setting.placement_m,
            hot.setting.amplitude_n / 1e3,
            hot.setting.frequency_hz
        );
        match (with, run_failed) {
            (_, true) => format!("{limit_text}; a run of {setting} failed at a remaining depth: re-run `hotadvisor plan` with {factor}"),
            (None, false) => format!("{limit_text}; with {setting} the section slides to TD at {factor}: keep the tool's setting"),
            (Some(md), false) => format!("{limit_text}; with {setting} the slide limit is {md:.1} m MD at {factor}: re-run `hotadvisor plan` with it to re-place the tool"),
        }
    } else if without.is_some() {
        format!("{limit_text}: a HOT is needed beyond it; run `hotadvisor plan` with {factor} to place one")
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
