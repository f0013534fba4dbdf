//! The monitor as a machine fed with rows (MODEL.md Section 16): rows are appended as they
//! arrive; a row's state is final once the log reaches half a window past it (or the log is
//! finished); a state interval closes when the next final state differs, and then gives its
//! readings, their factors, alarms, the trend and (at most once per stand) the plan update.
//!
//! Everything a closed interval gives depends only on the rows up to the end of its window,
//! so the readings and alarms of a log fed in any batches, or replayed after a restart, are
//! the same list in the same order: a prefix while the log grows, the whole list when it is
//! finished. That is what lets a restarted monitor skip the lines it already wrote.
//!
//! The two slow steps, the refit of the tool's effect to the slides and the plan update with
//! its re-plan, are made in place (a finished log, a replay: in order, so the same inputs give
//! the same outputs whatever the timing) or, once [`Monitor::defer_jobs`] is set (`--follow`),
//! handed out as [`MonitorJob`]s for a worker beside the reader ([`super::worker`]); their
//! results come back through [`Monitor::record_update`] and [`Monitor::record_fit`]. Neither
//! step changes a reading or an alarm, so the journals are the same either way.

use super::advice::{Advice, AdviceMove};
use super::alarms::{reading_alarms, Alarm};
use super::factor::{evaluate, ModelAt, Reading};
use super::hot_check::{slide_drag, DragReductions};
use super::hot_learning::{HotLearning, HotLearningState};
use super::options::MonitorOptions;
use super::plan_update::{plan_update, PlanRequest, PlanUpdate};
use super::plausibility::{count, implausible, DroppedSamples};
use super::readings::{readings_of, Operation};
use super::states::{sample_state, SampleState, StateInterval};
use super::trend::Trend;
use crate::calibrate::{HotUnknown, SlideReading};
use crate::job::JobContext;
use crate::measured::rig_log::{RigCurve, RigLog};
use crate::scenario::defaults::h_min_default_n;
use crate::scenario::Scenario;

/// The monitor's state and everything it found so far.
pub struct Monitor<'a> {
    scenario: &'a Scenario,
    /// The thresholds.
    pub options: MonitorOptions,
    /// The rows received.
    pub log: RigLog,
    final_rows: usize,
    open: Option<StateInterval>,
    /// Closed state intervals, in time order.
    pub intervals: Vec<StateInterval>,
    /// Readings, in the order their intervals closed.
    pub readings: Vec<Reading>,
    /// Alarms, in order.
    pub alarms: Vec<Alarm>,
    /// The trend per operation.
    pub trend: Trend,
    /// Plan updates, in order (the last is current).
    pub plan_updates: Vec<PlanUpdate>,
    /// Samples dropped by the plausibility rules (MODEL.md 16.1), per rule.
    pub dropped: Vec<DroppedSamples>,
    survey_end_m: f64,
    /// Time of the last row received, kept or dropped (s).
    last_row_time_s: f64,
    deepest_bit_md_m: f64,
    drag_reductions: DragReductions,
    /// The tool's effect learned from the slides so far (MODEL.md 16.1), `None` without a
    /// HOT in the string.
    pub hot_learning: Option<HotLearning>,
    /// The pre-job plan's advice the updates are compared with, when given.
    pub pre_job: Option<Advice>,
    /// Bit depth of the latest plan update asked for (m MD).
    last_request_md_m: Option<f64>,
    /// Slides of the latest fit recorded.
    fitted_slides: usize,
    /// Whether the slow steps are handed out as jobs (`--follow`) instead of made in place.
    deferred: bool,
    jobs: Vec<MonitorJob>,
}

/// A slow step handed to the worker beside the reader ([`Monitor::defer_jobs`]).
#[derive(Debug, Clone, PartialEq)]
pub enum MonitorJob {
    /// Fit `unknown` to the slides so far.
    Fit(HotUnknown, Vec<SlideReading>),
    /// The plan update of a stand.
    Plan(PlanRequest),
}

impl<'a> Monitor<'a> {
    /// A monitor of `scenario` with `options`, no rows yet.
    pub fn new(scenario: &'a Scenario, options: MonitorOptions) -> Self {
        Monitor {
            scenario,
            options,
            log: RigLog::default(),
            final_rows: 0,
            open: None,
            intervals: Vec::new(),
            readings: Vec::new(),
            alarms: Vec::new(),
            trend: Trend::default(),
            plan_updates: Vec::new(),
            dropped: Vec::new(),
            survey_end_m: scenario.survey.final_md_m(),
            last_row_time_s: f64::NEG_INFINITY,
            deepest_bit_md_m: f64::NEG_INFINITY,
            drag_reductions: DragReductions::default(),
            hot_learning: HotLearning::new(scenario),
            pre_job: None,
            last_request_md_m: None,
            fitted_slides: 0,
            deferred: false,
            jobs: Vec::new(),
        }
    }

    /// From now on the refit and the plan update are handed out by [`Monitor::take_jobs`]
    /// instead of made in place.
    pub fn defer_jobs(&mut self) {
        self.deferred = true;
    }

    /// The jobs handed out since the last call, in order.
    pub fn take_jobs(&mut self) -> Vec<MonitorJob> {
        std::mem::take(&mut self.jobs)
    }

    /// Records a plan update, with how far its advice moved against the pre-job plan and the
    /// previous update's advice.
    pub fn record_update(&mut self, mut update: PlanUpdate) {
        if let Some(now) = &update.advice {
            if let Some(pre) = &self.pre_job {
                update
                    .moves
                    .push(AdviceMove::between("pre_job_plan", pre, now));
            }
            let previous = self
                .plan_updates
                .iter()
                .rev()
                .find_map(|p| p.advice.as_ref());
            if let Some(previous) = previous {
                update
                    .moves
                    .push(AdviceMove::between("previous_stand", previous, now));
            }
        }
        self.plan_updates.push(update);
    }

    /// Records the fit of the first `n_slides` slides, unless a fit of more was recorded.
    pub fn record_fit(&mut self, n_slides: usize, state: HotLearningState) {
        if let Some(learning) = self.hot_learning.as_mut() {
            if n_slides > self.fitted_slides && n_slides <= learning.slides.len() {
                learning.state = state;
                self.fitted_slides = n_slides;
            }
        }
    }

    /// Appends the rows `rows` of `source`: rows not later than the last received are
    /// skipped, implausible ones dropped and counted ([`super::plausibility`]).
    pub fn push(&mut self, source: &RigLog, rows: std::ops::Range<usize>) {
        self.log.adopt(source);
        for row in rows {
            let t = source.time_s[row];
            if t <= self.last_row_time_s {
                continue;
            }
            self.last_row_time_s = t;
            match implausible(source, row, self.survey_end_m, &self.options) {
                Some(rule) => count(&mut self.dropped, rule, source, row),
                None => self.log.append_row(source, row),
            }
        }
    }

    /// The state of the latest row with a final state, if any.
    pub fn current(&self) -> Option<&StateInterval> {
        self.open.as_ref().or(self.intervals.last())
    }

    /// The scenario monitored.
    pub fn scenario(&self) -> &'a Scenario {
        self.scenario
    }

    /// The interval still open (its state continues until another is final).
    pub fn open_interval(&self) -> Option<&StateInterval> {
        self.open.as_ref()
    }

    /// Finalises the states the rows allow (all of them when `finished`) and processes the
    /// intervals that close; `stop` is polled between intervals.
    pub fn advance(&mut self, finished: bool, stop: &std::sync::atomic::AtomicBool) {
        let n = self.log.len();
        let last_time = self.log.time_s.last().copied().unwrap_or(f64::NEG_INFINITY);
        let half = 0.5 * self.options.window_s;
        while self.final_rows < n {
            let i = self.final_rows;
            if !finished && self.log.time_s[i] + half >= last_time {
                break;
            }
            let s = sample_state(
                &self.log,
                i,
                &self.options,
                self.scenario.operation.block_weight_n,
            );
            self.final_row(i, s);
            self.final_rows += 1;
            if stop.load(std::sync::atomic::Ordering::Relaxed) {
                return;
            }
        }
        if finished && self.final_rows == n {
            if let Some(open) = self.open.take() {
                self.close(open);
            }
        }
    }

    fn final_row(&mut self, i: usize, s: SampleState) {
        let d = self.log.value(RigCurve::BitDepth, i);
        let this_string = self
            .scenario
            .operation
            .outside_string_window(self.log.time_s[i])
            .is_none();
        if d.is_finite() && this_string {
            self.deepest_bit_md_m = self.deepest_bit_md_m.max(d);
        }
        match self.open.as_mut() {
            Some(open) if open.continues(s) => open.extend(&self.log, i),
            _ => {
                let next = StateInterval::start(&self.log, i, s);
                if let Some(done) = self.open.replace(next) {
                    self.close(done);
                }
            }
        }
    }

    fn close(&mut self, interval: StateInterval) {
        let scenario = self.scenario;
        let compliance = |md: f64| ModelAt::new(scenario, md).map(|m| m.compliance_m_per_n());
        let raws = readings_of(&self.log, &interval, &self.options, &compliance);
        for raw in raws {
            let mut reading = evaluate(scenario, raw, &self.options);
            reading.slide_drag = slide_drag(
                scenario,
                &reading,
                self.trend.smoothed(Operation::SlackOff),
                &mut self.drag_reductions,
                &self.options,
            );
            let h_min = scenario.plan.h_min_n.or_else(|| {
                reading
                    .buoyed_weight_n
                    .map(|w| h_min_default_n(scenario.operation.block_weight_n, w))
            });
            self.alarms.extend(reading_alarms(
                &reading,
                h_min,
                self.options.hot_check_min_drag_reduction,
            ));
            if let Some(learning) = self.hot_learning.as_mut() {
                let row = self
                    .log
                    .time_s
                    .partition_point(|&t| t < raw.time_s)
                    .min(self.log.len().saturating_sub(1));
                let place = self.log.place(row);
                if !self.deferred {
                    learning.add(scenario, &reading, place);
                    self.fitted_slides = learning.slides.len();
                } else if learning.push_slide(scenario, &reading, place) {
                    let slides = learning.slides.clone();
                    self.jobs.push(MonitorJob::Fit(learning.unknown, slides));
                }
            }
            if let Some(alarm) = self.trend.add(&reading, &self.options) {
                self.alarms.push(alarm);
            }
            let has_factor = reading.friction_factor.is_some();
            self.readings.push(reading);
            if has_factor {
                self.maybe_update_plan(raw.time_s);
            }
        }
        self.intervals.push(interval);
    }

    /// A plan update when none was asked for yet or the string's bit went a stand deeper
    /// since the last.
    fn maybe_update_plan(&mut self, time_s: f64) {
        let due = self
            .last_request_md_m
            .is_none_or(|md| self.deepest_bit_md_m >= md + self.options.stand_length_m);
        if !due || !self.deepest_bit_md_m.is_finite() {
            return;
        }
        let (mu, basis) = match (
            self.trend.smoothed(Operation::SlackOff),
            self.trend.smoothed(Operation::PickUp),
        ) {
            (Some(mu), _) => (mu, "slack_off"),
            (None, Some(mu)) => (mu, "pick_up"),
            (None, None) => return,
        };
        let learned = match &self.hot_learning {
            None => Err("no HOT in the string: nothing is learned".to_string()),
            Some(l) => l.sound_fit().map(|fit| (l.unknown, fit.value)),
        };
        let standing = self
            .plan_updates
            .iter()
            .rev()
            .find_map(|p| p.advice.clone());
        let request = PlanRequest {
            time_s,
            bit_md_m: self.deepest_bit_md_m,
            mu,
            basis,
            learned,
            standing,
        };
        self.last_request_md_m = Some(self.deepest_bit_md_m);
        if self.deferred {
            self.jobs.push(MonitorJob::Plan(request));
        } else {
            let never = std::sync::atomic::AtomicBool::new(false);
            let update = plan_update(self.scenario, &request, &JobContext::quiet(&never));
            self.record_update(update);
        }
    }
}
