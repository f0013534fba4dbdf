//! Watching a well while it is drilled (MODEL.md Section 16): rig states per sample, readings
//! at each stand (pick-up, slack-off, free-rotating weight, off-bottom torque, slide), the
//! friction factor of each by the model at its bit depth, the trend with its smoothed line,
//! alarms, and the plan update at most once per stand.
//!
//! - `options`: every threshold, with its default.
//! - `states`: the rig state of a sample from windowed flags, and state intervals.
//! - `readings`: the readings of a closed interval.
//! - `factor`: the friction factor of a reading (a bracketed root on the model), its band;
//!   `no_factor`: why a reading has none.
//! - `hot_check`: a slide reading's drag against the model with and without the HOT.
//! - `pumps_on`: the hydraulic forces a pumps-on hook load is corrected for (16.1).
//! - `hot_learning`: the tool's effect fitted to the slides as they come in (16.1).
//! - `plausibility`: the samples dropped before anything is found from them (16.1).
//! - `alarms`, `trend`, `plan_update`: what the readings raise and change.
//! - `advice`: the placement re-planned at a stand and how far it moved (issue 33 item 4).
//! - `engine`: [`Monitor`], fed with rows as they arrive (follow, replay, resume).
//! - `worker`: the refit and the plan update on a thread beside the reader (`--follow`).
//! - `json`: the JSON of readings, alarms and the whole result.
//! - `words`: how the sentences show their quantities (recorded SI, or the page's units).

mod advice;
mod alarms;
mod engine;
mod factor;
mod hot_check;
mod hot_learning;
pub mod json;
mod no_factor;
mod options;
mod plan_update;
mod plausibility;
mod pumps_on;
mod readings;
mod states;
mod trend;
mod words;
mod worker;

pub use advice::{
    monitor_plan_options, replan, Advice, AdviceMove, HeldAgainst, Replanned, HOLD_DRAG_REDUCTION,
};
pub use alarms::{Alarm, AlarmKind};
pub use engine::{Monitor, MonitorJob};
pub use factor::{bracketed_root, ModelAt, Reading};
pub use hot_check::DragReductions;
pub use hot_learning::{fit_state, HotLearning, HotLearningState};
pub use no_factor::NoFactor;
pub use options::MonitorOptions;
pub use plan_update::{plan_update, HotEffectUsed, PlanRequest, PlanUpdate};
pub use plausibility::{describe as describe_dropped, implausible, DroppedSamples, Implausible};
pub use pumps_on::{pumps_on_correction, PumpsOnCorrection};
pub use readings::{Operation, RawReading, SlideDrag};
pub use states::{
    missing_curve_notes, sample_state, window_of, RigState, SampleState, StateInterval,
};
pub use trend::{Trend, TrendPoint, TREND_OPERATIONS};
pub use words::{reading_value, signed_flow, signed_length, Quantities, Recorded};
pub use worker::{with_worker, Done, WorkerHandle};

use crate::job::JobContext;
use crate::measured::rig_log::RigLog;
use crate::scenario::Scenario;

/// Monitors a finished log in one go: every row, then every interval closed. The context's
/// observer hears of the rows read in batches (stage "monitor"); its stop ends the job early
/// (what was found so far is returned).
pub fn monitor_log<'a>(
    scenario: &'a Scenario,
    log: &RigLog,
    options: MonitorOptions,
    ctx: &JobContext,
) -> Monitor<'a> {
    let mut m = Monitor::new(scenario, options);
    const BATCH: usize = 4096;
    let mut from = 0;
    while from < log.len() && !ctx.stopped() {
        let to = (from + BATCH).min(log.len());
        m.push(log, from..to);
        m.advance(false, ctx.stop_flag());
        from = to;
        ctx.report("monitor", from, log.len());
    }
    m.advance(true, ctx.stop_flag());
    m
}
