//! Readings taken from closed state intervals (MODEL.md Section 16): pick-up and slack-off
//! weights (moving up or down off bottom, not rotating; the first
//! `max(min_breakover_m, ΔHL·ΣL/(EA))` of the move dropped, then the median), free-rotating
//! weight and off-bottom torque (rotating off bottom, not moving, steady), and slide hook load
//! with the surface WOB (slide drilling). Each with its bit depth, time, sample count and
//! whether the pumps were on.
//!
//! **Decision**: ΔHL is the change of hook load across the start of the move (the median of
//! its second half less its first sample): from a slack-off this is the pick-up − slack-off
//! difference MODEL.md names; from the slips it is the whole string's weight, whose stretch
//! the block travels before the bit moves.

use super::options::MonitorOptions;
use super::states::{RigState, StateInterval};
use crate::measured::bins::median;
use crate::measured::rig_log::{RigCurve, RigLog};
use serde::Serialize;

/// What a reading measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Operation {
    /// Hook load moving up off bottom, not rotating (N).
    PickUp,
    /// Hook load moving down off bottom, not rotating (N).
    SlackOff,
    /// Hook load rotating off bottom, not moving (N).
    FreeRotating,
    /// Surface torque rotating off bottom, not moving (N·m).
    OffBottomTorque,
    /// Hook load while slide drilling (N).
    Slide,
}

impl Operation {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Operation::PickUp => "pick_up",
            Operation::SlackOff => "slack_off",
            Operation::FreeRotating => "free_rotating",
            Operation::OffBottomTorque => "off_bottom_torque",
            Operation::Slide => "slide",
        }
    }

    /// Every operation, in legend order.
    pub const ALL: [Operation; 5] = [
        Operation::PickUp,
        Operation::SlackOff,
        Operation::FreeRotating,
        Operation::OffBottomTorque,
        Operation::Slide,
    ];

    /// The unit of the value.
    pub fn unit(self) -> &'static str {
        match self {
            Operation::OffBottomTorque => "N.m",
            _ => "N",
        }
    }
}

/// A reading before the model is applied.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RawReading {
    /// Time of the last sample used (s).
    pub time_s: f64,
    /// Median bit depth of the samples used (m MD).
    pub bit_md_m: f64,
    /// What it measures.
    pub operation: Operation,
    /// Median hook load (N) or torque (N·m).
    pub value: f64,
    /// Samples used.
    pub samples: usize,
    /// Whether the pumps were on.
    pub pumps_on: bool,
    /// Median surface WOB (N) of a slide reading, where logged.
    pub wob_n: Option<f64>,
    /// Median flow rate in (m³/s) of the samples used, where logged (the pumps-on
    /// correction's flow, [`super::pumps_on`]).
    pub flow_m3_s: Option<f64>,
}

/// The 10–90 % spread of `values` (sorted in place).
fn spread(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let at = |q: f64| values[((values.len() - 1) as f64 * q).round() as usize];
    at(0.9) - at(0.1)
}

/// The readings of a closed interval. `compliance_m_per_n(md)` is the string's ΣL/(EA) with
/// the bit at `md` (m/N), `None` where the string cannot be built.
pub fn readings_of(
    log: &RigLog,
    interval: &StateInterval,
    options: &MonitorOptions,
    compliance_m_per_n: &dyn Fn(f64) -> Option<f64>,
) -> Vec<RawReading> {
    let samples = Samples::new(log, interval);
    match interval.state {
        RigState::TrippingOut | RigState::TrippingIn if !interval.rotating => {
            trip_reading(&samples, options, compliance_m_per_n)
                .into_iter()
                .collect()
        }
        RigState::RotatingOffBottom => rotating_readings(&samples, options),
        RigState::SlideDrilling if samples.with_hook.len() >= options.min_samples => {
            vec![slide_reading(&samples)]
        }
        _ => Vec::new(),
    }
}

/// The rows of one closed interval, and how a reading is taken from them.
struct Samples<'a> {
    /// The log.
    log: &'a RigLog,
    /// The interval.
    interval: &'a StateInterval,
    /// The interval's rows with a finite hook load and bit depth.
    with_hook: Vec<usize>,
}

impl<'a> Samples<'a> {
    /// The rows of `interval` in `log`, those with a hook load and bit depth picked out.
    fn new(log: &'a RigLog, interval: &'a StateInterval) -> Samples<'a> {
        let mut samples = Samples {
            log,
            interval,
            with_hook: Vec::new(),
        };
        samples.with_hook = samples
            .rows()
            .filter(|&i| samples.hook(i).is_finite() && samples.depth(i).is_finite())
            .collect();
        samples
    }

    /// Every row of the interval.
    fn rows(&self) -> std::ops::RangeInclusive<usize> {
        self.interval.first_row..=self.interval.last_row
    }

    /// Hook load of row `i` (N).
    fn hook(&self, i: usize) -> f64 {
        self.log.value(RigCurve::HookLoad, i)
    }

    /// Bit depth of row `i` (m MD).
    fn depth(&self, i: usize) -> f64 {
        self.log.value(RigCurve::BitDepth, i)
    }

    /// Median hook load of rows `used` (N).
    fn median_hook_n(&self, used: &[usize]) -> f64 {
        median(&mut used.iter().map(|&i| self.hook(i)).collect::<Vec<_>>())
    }

    /// Median flow rate in of rows `used` (m³/s), where logged.
    fn flow_m3_s(&self, used: &[usize]) -> Option<f64> {
        let mut q: Vec<f64> = used
            .iter()
            .map(|&i| self.log.value(RigCurve::Flow, i))
            .filter(|q| q.is_finite())
            .collect();
        (!q.is_empty()).then(|| median(&mut q))
    }

    /// The reading of `operation` from rows `used` (not empty) with its `value`.
    fn reading(
        &self,
        operation: Operation,
        used: &[usize],
        value: f64,
        wob_n: Option<f64>,
    ) -> RawReading {
        RawReading {
            time_s: self.log.time_s[*used.last().expect("used rows")],
            flow_m3_s: self.flow_m3_s(used),
            bit_md_m: median(&mut used.iter().map(|&i| self.depth(i)).collect::<Vec<_>>()),
            operation,
            value,
            samples: used.len(),
            pumps_on: self.interval.pumps_on,
            wob_n,
        }
    }
}

/// The pick-up or slack-off weight of a trip not rotating: the median hook load once the bit
/// has moved `max(min_breakover_m, ΔHL·ΣL/(EA))` (see the module documentation).
fn trip_reading(
    s: &Samples,
    options: &MonitorOptions,
    compliance_m_per_n: &dyn Fn(f64) -> Option<f64>,
) -> Option<RawReading> {
    let with_hook = &s.with_hook;
    if with_hook.len() < 2 {
        return None;
    }
    let operation = if s.interval.state == RigState::TrippingOut {
        Operation::PickUp
    } else {
        Operation::SlackOff
    };
    let first = with_hook[0];
    let second_half: Vec<f64> = with_hook[with_hook.len() / 2..]
        .iter()
        .map(|&i| s.hook(i))
        .collect();
    let steady = median(&mut second_half.clone());
    let delta_hook_n = (steady - s.hook(first)).abs();
    let mid_md = s.depth(with_hook[with_hook.len() / 2]);
    let stretch_m = compliance_m_per_n(mid_md).map_or(0.0, |c| delta_hook_n * c);
    let drop_m = options.min_breakover_m.max(stretch_m);
    let used: Vec<usize> = with_hook
        .iter()
        .copied()
        .filter(|&i| (s.depth(i) - s.depth(first)).abs() >= drop_m)
        .collect();
    (used.len() >= options.min_samples)
        .then(|| s.reading(operation, &used, s.median_hook_n(&used), None))
}

/// The free-rotating weight and the off-bottom torque of an interval rotating off bottom,
/// each where there are enough samples and they are steady.
fn rotating_readings(s: &Samples, options: &MonitorOptions) -> Vec<RawReading> {
    let mut out = Vec::new();
    if s.with_hook.len() >= options.min_samples {
        let mut h: Vec<f64> = s.with_hook.iter().map(|&i| s.hook(i)).collect();
        if spread(&mut h) <= options.steady_hook_load_n {
            let value = median(&mut h);
            out.push(s.reading(Operation::FreeRotating, &s.with_hook, value, None));
        }
    }
    let torque = |i: usize| s.log.value(RigCurve::Torque, i);
    let with_torque: Vec<usize> = s
        .rows()
        .filter(|&i| torque(i).is_finite() && s.depth(i).is_finite())
        .collect();
    if with_torque.len() >= options.min_samples {
        let mut m: Vec<f64> = with_torque.iter().map(|&i| torque(i)).collect();
        let value = median(&mut m.clone());
        if spread(&mut m) <= options.steady_torque_fraction * value.abs() {
            out.push(s.reading(Operation::OffBottomTorque, &with_torque, value, None));
        }
    }
    out
}

/// The slide hook load (median) with the median surface WOB, where logged.
fn slide_reading(s: &Samples) -> RawReading {
    let value = s.median_hook_n(&s.with_hook);
    let mut wob: Vec<f64> = s
        .with_hook
        .iter()
        .map(|&i| s.log.value(RigCurve::Wob, i))
        .filter(|w| w.is_finite())
        .collect();
    let wob_n = (!wob.is_empty()).then(|| median(&mut wob));
    s.reading(Operation::Slide, &s.with_hook, value, wob_n)
}

/// A slide reading's drag against the model (N), worked out by [`super::hot_check`].
#[derive(Debug, Clone, PartialEq)]
pub struct SlideDrag {
    /// Measured drag `Dm`: the frictionless hook load at the surface WOB less the reading (N).
    pub measured_n: f64,
    /// The model's drag without the HOT `D0` at the sliding factor (N).
    pub model_without_hot_n: f64,
    /// The model's drag with the HOT `D1 = (1 − DR)·D0` (N), where the string has a tool and
    /// its run succeeded.
    pub model_with_hot_n: Option<f64>,
    /// The tool's drag reduction DR at this bit depth.
    pub drag_reduction: Option<f64>,
    /// The sliding factor μs the model drags use.
    pub sliding_factor: f64,
    /// Where μs came from: `slack_off` (the measured trend) or `planned`.
    pub sliding_factor_basis: &'static str,
    /// Why there is no model with the HOT (no tool in the string, or its run failed).
    pub note: Option<String>,
}
