//! Alarms (MODEL.md Section 16), each with time, bit depth, reading, expected band and
//! reason: a reading outside the band of the planned friction factors, a friction-factor
//! trend rising by more than a set amount over the last readings (hole cleaning), a
//! free-rotating weight off the model (block weight, mud density or a string mistake), a
//! slide hook load below `H_min` (Section 13), and, with a HOT, a slide drag nearer the model
//! without the tool than with it ([`super::hot_check`]).

use super::factor::Reading;
use super::readings::{Operation, SlideDrag};
use super::words::{reading_value, Quantities, Recorded};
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
    /// The free-rotating weight's model (N), for a free-rotating alarm.
    pub model_n: Option<f64>,
    /// The slide's drag against the model, for a HOT alarm.
    pub slide_drag: Option<SlideDrag>,
    /// Why, as recorded ([`Recorded`]: SI first); [`Alarm::reason_in`] in other units.
    pub reason: String,
}

impl Alarm {
    /// Why, with the quantities shown by `q`.
    pub fn reason_in(&self, q: &dyn Quantities) -> String {
        let op = self.operation;
        match (self.kind, &self.slide_drag, self.model_n) {
            (AlarmKind::SlideBelowHMin, _, _) => format!(
                "slide hook load {} below {} {}: the slide cannot be continued with more set-down weight",
                q.force(self.value),
                q.key("H_min"),
                q.force(self.expected_low)
            ),
            (AlarmKind::HotNotReducingDrag, Some(drag), _) => format!(
                "slide drag {} is nearer the model without the HOT ({}) than with it ({}, drag reduction {:.0} %, sliding factor {:.2} {}): is the tool working (flow through it, tool failure)?",
                q.force(drag.measured_n),
                q.force(drag.model_without_hot_n),
                drag.model_with_hot_n.map_or("no model".into(), |n| q.force(n)),
                100.0 * drag.drag_reduction.unwrap_or(0.0),
                drag.sliding_factor,
                drag.sliding_factor_basis.replace('_', "-"),
            ),
            (AlarmKind::FreeRotatingOffModel, _, Some(model)) => format!(
                "free-rotating weight {} is {} off the model {}: check the block weight, the mud density and the string",
                q.force(self.value),
                q.force((self.value - model).abs()),
                q.force(model)
            ),
            (AlarmKind::OutsideBand, _, _) => format!(
                "{} {} outside the band of the planned friction factor ({} to {})",
                op.name().replace('_', "-"),
                reading_value(q, op, self.value),
                reading_value(q, op, self.expected_low),
                reading_value(q, op, self.expected_high)
            ),
            // The rising trend's reason holds friction factors only.
            _ => self.reason.clone(),
        }
    }

    /// `self` with its recorded reason.
    fn worded(self) -> Alarm {
        Alarm {
            reason: self.reason_in(&Recorded),
            ..self
        }
    }
}

/// The alarms a reading raises by itself; `h_min_n` is the slide limit's minimum hook load,
/// `min_drag_reduction` the least drag reduction the HOT check needs.
pub fn reading_alarms(r: &Reading, h_min_n: Option<f64>, min_drag_reduction: f64) -> Vec<Alarm> {
    let op = r.raw.operation;
    let alarm = |kind, low: f64, high: f64| Alarm {
        time_s: r.raw.time_s,
        bit_md_m: r.raw.bit_md_m,
        kind,
        operation: op,
        value: r.raw.value,
        expected_low: low,
        expected_high: high,
        model_n: None,
        slide_drag: None,
        reason: String::new(),
    };
    let mut out = Vec::new();
    match (op, r.expected_low, r.expected_high) {
        (Operation::Slide, _, _) => {
            if let Some(h_min) = h_min_n.filter(|&h| r.raw.value < h) {
                out.push(alarm(AlarmKind::SlideBelowHMin, h_min, f64::INFINITY));
            }
            if let Some(drag) = &r.slide_drag {
                if let Some(limit) = drag
                    .working_limit_n(min_drag_reduction)
                    .filter(|&limit| drag.measured_n > limit)
                {
                    out.push(Alarm {
                        value: drag.measured_n,
                        slide_drag: Some(drag.clone()),
                        ..alarm(AlarmKind::HotNotReducingDrag, 0.0, limit)
                    });
                }
            }
        }
        (Operation::FreeRotating, Some(lo), Some(hi)) if r.raw.value < lo || r.raw.value > hi => {
            out.push(Alarm {
                model_n: Some(r.model.unwrap_or(0.5 * (lo + hi))),
                ..alarm(AlarmKind::FreeRotatingOffModel, lo, hi)
            });
        }
        (_, Some(lo), Some(hi)) if r.raw.value < lo || r.raw.value > hi => {
            out.push(alarm(AlarmKind::OutsideBand, lo, hi));
        }
        _ => {}
    }
    out.into_iter().map(Alarm::worded).collect()
}
