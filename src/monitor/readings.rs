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
    let rows: Vec<usize> = (interval.first_row..=interval.last_row).collect();
    let hook = |i: usize| log.value(RigCurve::HookLoad, i);
    let depth = |i: usize| log.value(RigCurve::BitDepth, i);
    let with_hook: Vec<usize> = rows
        .iter()
        .copied()
        .filter(|&i| hook(i).is_finite() && depth(i).is_finite())
        .collect();
    let flow_m3_s = |used: &[usize]| {
        let mut q: Vec<f64> = used
            .iter()
            .map(|&i| log.value(RigCurve::Flow, i))
            .filter(|q| q.is_finite())
            .collect();
        (!q.is_empty()).then(|| median(&mut q))
    };
    let reading = |operation, used: &[usize], value: f64, wob_n| RawReading {
        time_s: log.time_s[*used.last().expect("used rows")],
        flow_m3_s: flow_m3_s(used),
        bit_md_m: median(&mut used.iter().map(|&i| depth(i)).collect::<Vec<_>>()),
        operation,
        value,
        samples: used.len(),
        pumps_on: interval.pumps_on,
        wob_n,
    };
    let mut out = Vec::new();
    match interval.state {
        RigState::TrippingOut | RigState::TrippingIn if !interval.rotating => {
            if with_hook.len() < 2 {
                return out;
            }
            let operation = if interval.state == RigState::TrippingOut {
                Operation::PickUp
            } else {
                Operation::SlackOff
            };
            let first = with_hook[0];
            let second_half: Vec<f64> = with_hook[with_hook.len() / 2..]
                .iter()
                .map(|&i| hook(i))
                .collect();
            let steady = median(&mut second_half.clone());
            let delta_hook_n = (steady - hook(first)).abs();
            let mid_md = depth(with_hook[with_hook.len() / 2]);
            let stretch_m = compliance_m_per_n(mid_md).map_or(0.0, |c| delta_hook_n * c);
            let drop_m = options.min_breakover_m.max(stretch_m);
            let used: Vec<usize> = with_hook
                .iter()
                .copied()
                .filter(|&i| (depth(i) - depth(first)).abs() >= drop_m)
                .collect();
            if used.len() >= options.min_samples {
                let value = median(&mut used.iter().map(|&i| hook(i)).collect::<Vec<_>>());
                out.push(reading(operation, &used, value, None));
            }
        }
        RigState::RotatingOffBottom => {
            if with_hook.len() >= options.min_samples {
                let mut h: Vec<f64> = with_hook.iter().map(|&i| hook(i)).collect();
                if spread(&mut h) <= options.steady_hook_load_n {
                    let value = median(&mut h);
                    out.push(reading(Operation::FreeRotating, &with_hook, value, None));
                }
            }
            let torque = |i: usize| log.value(RigCurve::Torque, i);
            let with_torque: Vec<usize> = rows
                .iter()
                .copied()
                .filter(|&i| torque(i).is_finite() && depth(i).is_finite())
                .collect();
            if with_torque.len() >= options.min_samples {
                let mut m: Vec<f64> = with_torque.iter().map(|&i| torque(i)).collect();
                let value = median(&mut m.clone());
                if spread(&mut m) <= options.steady_torque_fraction * value.abs() {
                    out.push(reading(
                        Operation::OffBottomTorque,
                        &with_torque,
                        value,
                        None,
                    ));
                }
            }
        }
        RigState::SlideDrilling if with_hook.len() >= options.min_samples => {
            let value = median(&mut with_hook.iter().map(|&i| hook(i)).collect::<Vec<_>>());
            let mut wob: Vec<f64> = with_hook
                .iter()
                .map(|&i| log.value(RigCurve::Wob, i))
                .filter(|w| w.is_finite())
                .collect();
            let wob_n = (!wob.is_empty()).then(|| median(&mut wob));
            out.push(reading(Operation::Slide, &with_hook, value, wob_n));
        }
        _ => {}
    }
    out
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
