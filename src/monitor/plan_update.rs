//! The plan update (MODEL.md Section 16): the remaining section's sliding hook load, slide
//! margin and slide limit depth (Section 13) with the friction factor measured so far, at
//! most once per stand.
//!
//! **Decisions**: the measured sliding factor is the smoothed slack-off factor (the string
//! moves downhole, as when sliding), else the pick-up one; it replaces the cased factor while
//! the bit is in casing, else the open-hole one. Without the HOT the update is static
//! (Section 4). With a HOT in the scenario the tool's setting is checked over the remaining
//! depths: a reduced dynamic run at each (the measured factor in), the sliding hook load with
//! the HOT as the section plan takes it (Section 13), and the slide limit with the tool. The
//! update does not search a new placement (the section plan's search takes minutes, a stand
//! takes less): where the tool no longer slides the section to TD it says to re-run
//! `hotadvisor plan` with the measured factor.

use super::hot_check::own_setting_run_at;
use crate::analysis::RunMetrics;
use crate::plan::{bit_depths, slide_limit_md, sliding_hook_load_with_hot_n, DepthRequest};
use crate::scenario::Scenario;
use crate::statics::{solve, TripMode};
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
/// and the measured factor `mu` (from `basis`).
pub fn plan_update(
    scenario: &Scenario,
    time_s: f64,
    bit_md_m: f64,
    mu: f64,
    basis: &'static str,
) -> PlanUpdate {
    let mut at = scenario.clone();
    let in_casing = scenario.wellbore.is_cased_at(bit_md_m);
    let applies_to = if in_casing {
        at.wellbore.friction_factor_cased = mu;
        "cased"
    } else {
        at.wellbore.friction_factor_open_hole = mu;
        "open_hole"
    };
    let which = if in_casing {
        "friction_factor_cased"
    } else {
        "friction_factor_open_hole"
    };
    let request = DepthRequest {
        from_md_m: Some(bit_md_m),
        ..DepthRequest::default()
    };
    let (depths_m, note) = match bit_depths(&at, request) {
        Ok(d) => (d, None),
        Err(e) => (
            Vec::new(),
            Some(format!(
                "no remaining section from {bit_md_m:.1} m: {}",
                e.message
            )),
        ),
    };
    let wob = scenario.operation.wob_n;
    let block = scenario.operation.block_weight_n;
    let loads: Vec<(f64, f64)> = depths_m
        .iter()
        .map(|&d| match at.mesh_at_bit_depth(d) {
            Some(mesh) => {
                let mus = at.line_mu(&mesh, at.wellbore.friction_factor_open_hole);
                let hook =
                    solve(&mesh, &mus, TripMode::Sliding { wob_n: wob }, None).hook_load_n(block);
                (hook, mesh.buoyed_weight_n())
            }
            None => (f64::NAN, f64::NAN),
        })
        .collect();
    let h_min_n = scenario
        .plan
        .h_min_n
        .unwrap_or_else(|| block + 0.1 * loads.last().map_or(0.0, |l| l.1).max(0.0));
    let sliding_hook_load_n: Vec<f64> = loads.iter().map(|l| l.0).collect();
    let slide_margin_n: Vec<f64> = sliding_hook_load_n.iter().map(|h| h - h_min_n).collect();
    let slide_limit = slide_limit_md(&depths_m, &slide_margin_n);
    let limit_text = match slide_limit {
        Some(md) => format!("the slide limit without a HOT is {md:.1} m MD"),
        None => "the section slides to TD without a HOT".to_string(),
    };
    let with_hot = if scenario.hot.setting.amplitude_n > 0.0 {
        sliding_with_hot(&at, &depths_m, &sliding_hook_load_n)
    } else {
        Vec::new()
    };
    let slide_margin_with_hot_n: Vec<f64> = with_hot.iter().map(|h| h - h_min_n).collect();
    let slide_limit_with_hot = slide_limit_md(&depths_m, &slide_margin_with_hot_n);
    let hot = &scenario.hot;
    let hot_recommendation = if hot.setting.amplitude_n > 0.0 {
        let setting = format!(
            "the HOT at {:.0} m from the bit ({:.1} kN, {:.1} Hz)",
            hot.setting.placement_m,
            hot.setting.amplitude_n / 1e3,
            hot.setting.frequency_hz
        );
        match (slide_limit_with_hot, with_hot.iter().any(|h| !h.is_finite())) {
            (_, true) => format!("{limit_text}; a run of {setting} failed at a remaining depth: re-run `hotadvisor plan` with {which} = {mu:.3}"),
            (None, false) => format!("{limit_text}; with {setting} the section slides to TD at {which} = {mu:.3}: keep the tool's setting"),
            (Some(md), false) => format!("{limit_text}; with {setting} the slide limit is {md:.1} m MD at {which} = {mu:.3}: re-run `hotadvisor plan` with it to re-place the tool"),
        }
    } else if slide_limit.is_some() {
        format!("{limit_text}: a HOT is needed beyond it; run `hotadvisor plan` with {which} = {mu:.3} to place one")
    } else {
        format!("{limit_text}: no HOT needed at {which} = {mu:.3}")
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
