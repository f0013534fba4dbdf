//! The monitor's JSON: one object per reading and per alarm (the lines of `readings.jsonl`
//! and `alarms.jsonl`), and the whole result (`--json`): `states[]`, `readings[]`,
//! `alarms[]`, `trend` per operation, `plan_update` and `advice_by_stand[]`. Times are ISO 8601 UTC text (`time`,
//! `start`, `end`) with the seconds beside them (`time_s`, …).

use super::alarms::Alarm;
use super::engine::Monitor;
use super::factor::Reading;
use super::states::StateInterval;
use super::trend::TREND_OPERATIONS;
use crate::time::format_iso8601;
use serde_json::{json, Value};

/// A finite number, or null.
fn num(v: f64) -> Value {
    if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

fn opt(v: Option<f64>) -> Value {
    v.map_or(Value::Null, num)
}

/// One reading.
pub fn reading_json(r: &Reading) -> Value {
    let raw = &r.raw;
    json!({
        "time": format_iso8601(raw.time_s),
        "time_s": raw.time_s,
        "bit_md_m": num(raw.bit_md_m),
        "operation": raw.operation.name(),
        "value": num(raw.value),
        "unit": raw.operation.unit(),
        "samples": raw.samples,
        "pumps_on": raw.pumps_on,
        "wob_N": opt(raw.wob_n),
        "friction_factor": opt(r.friction_factor),
        "reason": r.reason,
        "model": opt(r.model),
        "expected_low": opt(r.expected_low),
        "expected_high": opt(r.expected_high),
        "slide_drag": r.slide_drag.as_ref().map(|d| json!({
            "measured_N": num(d.measured_n),
            "model_without_hot_N": num(d.model_without_hot_n),
            "model_with_hot_N": opt(d.model_with_hot_n),
            "drag_reduction": opt(d.drag_reduction),
            "sliding_factor": num(d.sliding_factor),
            "sliding_factor_basis": d.sliding_factor_basis,
            "note": d.note,
        })),
        "flow_m3_s": opt(raw.flow_m3_s),
        "pumps_on_correction": r.pumps_on_correction.map(|c| json!({
            "flow_m3_s": num(c.flow_m3_s),
            "jet_impact_N": num(c.jet_impact_n),
            "annulus_pressure_N": num(c.annulus_pressure_n),
            "annulus_shear_N": num(c.annulus_shear_n),
            "total_N": num(c.total_n),
            "pumps_off_value": num(raw.value + c.total_n),
        })),
        "pumps_on_note": r.pumps_on_note,
    })
}

/// One alarm.
pub fn alarm_json(a: &Alarm) -> Value {
    json!({
        "time": format_iso8601(a.time_s),
        "time_s": a.time_s,
        "bit_md_m": num(a.bit_md_m),
        "kind": a.kind.name(),
        "operation": a.operation.name(),
        "value": num(a.value),
        "expected_low": num(a.expected_low),
        "expected_high": num(a.expected_high),
        "reason": a.reason,
    })
}

/// One state interval.
pub fn state_json(s: &StateInterval) -> Value {
    json!({
        "start": format_iso8601(s.start_s),
        "end": format_iso8601(s.end_s),
        "start_s": s.start_s,
        "end_s": s.end_s,
        "state": s.state.name(),
        "bit_md_from_m": num(s.bit_md_from_m),
        "bit_md_to_m": num(s.bit_md_to_m),
        "pumps_on": s.pumps_on,
        "rotating": s.rotating,
        "missing": s.missing,
    })
}

/// The tool's effect learned from the slides (MODEL.md 16.1): `status` `fitted` (with the
/// value, its interval, the drag reduction it implies, the slides and the alarm),
/// `needs_slides` (what it has and still needs) or `failed`; null without a HOT.
fn hot_learning_json(m: &Monitor) -> Value {
    use super::hot_learning::HotLearningState as S;
    let Some(l) = &m.hot_learning else {
        return Value::Null;
    };
    let mut v = match &l.state {
        S::NeedsSlides {
            slides,
            depths,
            more_slides,
            more_depths,
        } => json!({
            "status": "needs_slides",
            "n_slides": slides,
            "n_depths": depths,
            "more_slides": more_slides,
            "more_depths": more_depths,
        }),
        S::Fitted(fit) => json!({
            "status": "fitted",
            "value": num(fit.value),
            "low": num(fit.low),
            "high": num(fit.high),
            "standard_error": num(fit.standard_error),
            "drag_reduction": num(fit.drag_reduction),
            "rms_residual_N": num(fit.rms_residual_n),
            "at_low_end": fit.at_low_end,
            "alarm": fit.alarm,
            "n_slides": fit.n_slides,
            "n_depths": fit.n_depths,
        }),
        S::Failed(why) => json!({"status": "failed", "reason": why}),
    };
    v["unknown"] = json!(l.unknown.name());
    v["unit"] = json!(l.unknown.unit());
    v["summary"] = json!(l.describe());
    v
}

/// The whole result so far.
pub fn monitor_json(m: &Monitor) -> Value {
    let mut states: Vec<Value> = m.intervals.iter().map(state_json).collect();
    if let Some(open) = m.open_interval() {
        states.push(state_json(open));
    }
    let trend: serde_json::Map<String, Value> = TREND_OPERATIONS
        .iter()
        .map(|&op| {
            let points = m.trend.line(op);
            (
                op.name().to_string(),
                json!({
                    "points": points.iter().map(|p| json!({
                        "time": format_iso8601(p.time_s),
                        "bit_md_m": p.bit_md_m,
                        "friction_factor": p.friction_factor,
                        "pumps_on": p.pumps_on,
                        "used": p.used,
                        "smoothed": p.smoothed,
                        "smoothed_pumps_on": p.smoothed_pumps_on,
                        "smoothed_readings": p.smoothed_readings,
                    })).collect::<Vec<_>>(),
                    "smoothed": opt(m.trend.smoothed(op)),
                }),
            )
        })
        .collect();
    json!({
        "source": m.log.source(),
        "rows": m.log.len(),
        "curves": m.log.sources.iter().map(|(c, name)| json!({"curve": c.name(), "from": name})).collect::<Vec<_>>(),
        "dropped_samples": m.dropped,
        "hot_learning": hot_learning_json(m),
        "missing_curves": crate::measured::rig_log::RigCurve::ALL.iter().filter(|c| m.log.curve(**c).is_none()).map(|c| c.name()).collect::<Vec<_>>(),
        "options": m.options,
        "current_state": m.current().map(state_json),
        "states": states,
        "readings": m.readings.iter().map(reading_json).collect::<Vec<_>>(),
        "alarms": m.alarms.iter().map(alarm_json).collect::<Vec<_>>(),
        "trend": trend,
        "plan_update": m.plan_updates.last(),
        "plan_updates": m.plan_updates.len(),
        "advice_by_stand": m.plan_updates.iter().map(|p| json!({
            "time": format_iso8601(p.time_s),
            "bit_md_m": p.bit_md_m,
            "friction_factor": p.friction_factor,
            "hot_effect": p.hot_effect,
            "advice": p.advice,
            "advice_note": p.advice_note,
            "moves": p.moves,
            "held_against": p.held_against,
        })).collect::<Vec<_>>(),
    })
}
