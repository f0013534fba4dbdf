//! Alarms (MODEL.md Section 16), each with time, bit depth, reading, expected band and
//! reason: a reading outside the band of the planned friction factors, a friction-factor
//! trend rising by more than a set amount over the last readings (hole cleaning), a
//! free-rotating weight off the model (block weight, mud density or a string mistake), a
//! slide hook load below `H_min` (Section 13), and, with a HOT, a slide drag nearer the model
//! without the tool than with it ([`super::hot_check`]).

use super::factor::Reading;
use super::readings::Operation;
use crate::units::format_force;
use serde::Serialize;

/// What an alarm is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AlarmKind {
    /// A pick-up, slack-off or off-bottom torque outside the planned band.
    OutsideBand,
    /// The smoothed friction factor rose by more than the set amount.
    RisingTrend,
    /// The free-rotating weight is off the model.
    FreeRotatingOffModel,
    /// The slide hook load is below `H_min`.
    SlideBelowHMin,
    /// The slide drag is nearer the model without the HOT than with it.
    HotNotReducingDrag,
}

impl AlarmKind {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            AlarmKind::OutsideBand => "outside_band",
            AlarmKind::RisingTrend => "rising_trend",
            AlarmKind::FreeRotatingOffModel => "free_rotating_off_model",
            AlarmKind::SlideBelowHMin => "slide_below_h_min",
            AlarmKind::HotNotReducingDrag => "hot_not_reducing_drag",
        }
    }
}

/// One alarm.
#[derive(Debug, Clone, PartialEq)]
pub struct Alarm {
    /// Time (s).
    pub time_s: f64,
    /// Bit depth (m MD).
    pub bit_md_m: f64,
    /// Kind.
    pub kind: AlarmKind,
    /// The operation of the reading it is about.
    pub operation: Operation,
    /// The reading (N, N·m, or a friction factor for a trend).
    pub value: f64,
    /// Expected band, low end.
    pub expected_low: f64,
    /// Expected band, high end.
    pub expected_high: f64,
    /// Why.
    pub reason: String,
}

fn value_text(operation: Operation, v: f64) -> String {
    match operation {
        Operation::OffBottomTorque => format!("{:.2} kN.m", v / 1e3),
        _ => format_force(v),
    }
}

/// The alarms a reading raises by itself; `h_min_n` is the slide limit's minimum hook load,
/// `min_drag_reduction` the least drag reduction the HOT check needs.
pub fn reading_alarms(r: &Reading, h_min_n: Option<f64>, min_drag_reduction: f64) -> Vec<Alarm> {
    let op = r.raw.operation;
    let alarm = |kind, low: f64, high: f64, reason: String| Alarm {
        time_s: r.raw.time_s,
        bit_md_m: r.raw.bit_md_m,
        kind,
        operation: op,
        value: r.raw.value,
        expected_low: low,
        expected_high: high,
        reason,
    };
    let mut out = Vec::new();
    match (op, r.expected_low, r.expected_high) {
        (Operation::Slide, _, _) => {
            if let Some(h_min) = h_min_n.filter(|&h| r.raw.value < h) {
                out.push(alarm(
                    AlarmKind::SlideBelowHMin,
                    h_min,
                    f64::INFINITY,
                    format!(
                        "slide hook load {} below H_min {}: the slide cannot be continued with more set-down weight",
                        format_force(r.raw.value),
                        format_force(h_min)
                    ),
                ));
            }
            if let Some(drag) = &r.slide_drag {
                if let Some(limit) = drag
                    .working_limit_n(min_drag_reduction)
                    .filter(|&limit| drag.measured_n > limit)
                {
                    out.push(Alarm {
                        value: drag.measured_n,
                        ..alarm(
                            AlarmKind::HotNotReducingDrag,
                            0.0,
                            limit,
                            format!(
                                "slide drag {} is nearer the model without the HOT ({}) than with it ({}, drag reduction {:.0} %, sliding factor {:.2} {}): is the tool working (flow through it, tool failure)?",
                                format_force(drag.measured_n),
                                format_force(drag.model_without_hot_n),
                                format_force(drag.model_with_hot_n.unwrap_or(f64::NAN)),
                                100.0 * drag.drag_reduction.unwrap_or(f64::NAN),
                                drag.sliding_factor,
                                drag.sliding_factor_basis.replace('_', "-"),
                            ),
                        )
                    });
                }
            }
        }
        (Operation::FreeRotating, Some(lo), Some(hi)) if r.raw.value < lo || r.raw.value > hi => {
            out.push(alarm(
                AlarmKind::FreeRotatingOffModel,
                lo,
                hi,
                format!(
                    "free-rotating weight {} is {} off the model {}: check the block weight, the mud density and the string",
                    format_force(r.raw.value),
                    format_force((r.raw.value - r.model.unwrap_or(f64::NAN)).abs()),
                    format_force(r.model.unwrap_or(f64::NAN))
                ),
            ));
        }
        (_, Some(lo), Some(hi)) if r.raw.value < lo || r.raw.value > hi => {
            out.push(alarm(
                AlarmKind::OutsideBand,
                lo,
                hi,
                format!(
                    "{} {} outside the band of the planned friction factor ({} to {})",
                    op.name().replace('_', "-"),
                    value_text(op, r.raw.value),
                    value_text(op, lo),
                    value_text(op, hi)
                ),
            ));
        }
        _ => {}
    }
    out
}
