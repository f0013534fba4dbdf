//! The slide drag of a slide reading and the HOT check (MODEL.md Section 16: "with the
//! surface WOB it gives the slide drag against the model with and without the HOT ... is the
//! tool working?").
//!
//! - **Measured slide drag** `Dm = H0(WOB) − H`: the frictionless hook load at the reading's
//!   surface WOB (the same string on bottom with no friction anywhere) less the measured slide
//!   hook load.
//! - **Model without the HOT** `D0 = H0(WOB) − H(μs, WOB)`: the static sliding hook load at the
//!   sliding factor μs (Section 4).
//! - **Model with the HOT** `D1 = (1 − DR)·D0`, DR the drag reduction of a reduced dynamic run
//!   of the scenario's HOT setting with the bit at the reading's depth (Sections 5–8).
//! - **Alarm** when `Dm` is nearer `D0` than `D1`, i.e. above `(D0 + D1)/2`.
//!
//! **Decisions** (MODEL.md is silent):
//! - μs is the smoothed measured slack-off factor when there is one (downhole motion, like
//!   sliding), else the planned factor: a friction factor that drifted must not read as a
//!   tool that stopped working.
//! - The surface WOB is taken as the bit's: the drag it hides (a surface WOB zeroed while the
//!   string hung off bottom) is the driller's reading, and the check compares like with like.
//! - DR is run at most once per stand of bit depth (the first slide reading of a stand), so a
//!   log gives the same list fed at once or in batches; a run that fails gives no check, with
//!   the reason.
//! - Where DR is below `hot_check_min_drag_reduction` (default 0.05) no alarm is raised: the
//!   two models cannot be told apart.

use super::factor::{ModelAt, Reading};
use super::options::MonitorOptions;
use super::readings::{Operation, SlideDrag};
use crate::analysis::evaluate;
use crate::dynamics::{RunSpec, SimulationResult};
use crate::scenario::Scenario;
use std::collections::BTreeMap;

/// The HOT's drag reduction per stand of bit depth, each run once.
#[derive(Debug, Default)]
pub struct DragReductions {
    by_stand: BTreeMap<i64, Result<f64, String>>,
}

impl DragReductions {
    /// The drag reduction of `scenario`'s HOT setting with the bit at `bit_md_m` (run for the
    /// first reading of each `stand_length_m` of depth, then reused).
    pub fn at(
        &mut self,
        scenario: &Scenario,
        bit_md_m: f64,
        stand_length_m: f64,
    ) -> Result<f64, String> {
        let stand = (bit_md_m / stand_length_m).floor() as i64;
        self.by_stand
            .entry(stand)
            .or_insert_with(|| drag_reduction_at(scenario, bit_md_m))
            .clone()
    }
}

/// The scenario with its bit at `bit_md_m` and the reduced dynamic run of its own HOT
/// setting there (the run the HOT check and the plan update both make).
pub(super) fn own_setting_run_at(
    scenario: &Scenario,
    bit_md_m: f64,
) -> Result<(Scenario, SimulationResult), String> {
    let at = scenario
        .at_bit_depth(bit_md_m)
        .ok_or_else(|| format!("the string cannot put the bit at {bit_md_m:.1} m MD"))?;
    let run = evaluate(&at, at.hot.setting, &RunSpec::reduced(&at))
        .map_err(|e| format!("the HOT run at {bit_md_m:.1} m MD failed: {e}"))?;
    Ok((at, run))
}

fn drag_reduction_at(scenario: &Scenario, bit_md_m: f64) -> Result<f64, String> {
    own_setting_run_at(scenario, bit_md_m).map(|(_, run)| run.drag_reduction)
}

/// The slide drag of `reading` (a slide with a surface WOB) against the model at the sliding
/// factor: `measured_slack_off` (the smoothed trend) where there is one, else the planned
/// factor. `None` for other readings, without a WOB, outside the string's time window, or
/// where the string cannot be built.
pub fn slide_drag(
    scenario: &Scenario,
    reading: &Reading,
    measured_slack_off: Option<f64>,
    reductions: &mut DragReductions,
    options: &MonitorOptions,
) -> Option<SlideDrag> {
    let raw = &reading.raw;
    if raw.operation != Operation::Slide
        || scenario
            .operation
            .outside_string_window(raw.time_s)
            .is_some()
    {
        return None;
    }
    let wob_n = raw.wob_n.filter(|w| w.is_finite())?;
    let at = ModelAt::new(scenario, raw.bit_md_m)?;
    let (mu, basis) = match measured_slack_off {
        Some(mu) => (mu, "slack_off"),
        None => (at.planned_factor(Operation::Slide), "planned"),
    };
    let measured_n = at.frictionless_hook_load_n(wob_n) - raw.value;
    let model_without_hot_n = at.slide_drag_n(mu, wob_n);
    let (drag_reduction, note) = if scenario.hot.setting.amplitude_n > 0.0 {
        match reductions.at(scenario, raw.bit_md_m, options.stand_length_m) {
            Ok(dr) => (Some(dr), None),
            Err(why) => (None, Some(why)),
        }
    } else {
        (None, Some("no HOT in the string (amplitude 0)".to_string()))
    };
    Some(SlideDrag {
        measured_n,
        model_without_hot_n,
        model_with_hot_n: drag_reduction.map(|dr| (1.0 - dr) * model_without_hot_n),
        drag_reduction,
        sliding_factor: mu,
        sliding_factor_basis: basis,
        note,
    })
}

impl SlideDrag {
    /// The drag above which the tool reads as not working, `(D0 + D1)/2` (N), where the check
    /// applies: a model with the HOT whose drag reduction is at least `min_drag_reduction`.
    pub fn working_limit_n(&self, min_drag_reduction: f64) -> Option<f64> {
        let d1 = self.model_with_hot_n?;
        (self.drag_reduction? >= min_drag_reduction)
            .then_some(0.5 * (self.model_without_hot_n + d1))
    }
}
