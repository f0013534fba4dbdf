//! `optimize.json`: every recommendation with its metrics, hydraulics and several-tools keys,
//! the search, the unknowns and the provenance (SI, keys named with units).

use crate::optimize::OptimizeResult;
use crate::pages::provenance;
use crate::scenario::Scenario;
use serde_json::{json, Value};

/// The several-tools keys of a recommendation's JSON (MODEL.md Section 15): `placements_m`,
/// `phases`, `objective`, `versus_single`; nothing for one tool.
pub fn several_tools_json(
    candidate: &crate::optimize::Candidate,
    versus: Option<&crate::optimize::versus_single::VersusSingle>,
) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    if candidate.placements_m.len() > 1 {
        m.insert("placements_m".into(), json!(candidate.placements_m));
        m.insert("phases".into(), json!(candidate.phases));
        m.insert("objective".into(), json!(candidate.objective));
        m.insert("versus_single".into(), json!(versus));
    }
    m
}

/// The JSON export of an optimization.
pub fn optimize_json(scenario: &Scenario, r: &OptimizeResult) -> Value {
    let recs: Vec<Value> = r
        .recommendations
        .iter()
        .map(|rec| {
            let c = &rec.candidate;
            let mut v = json!({
                "rank": rec.rank,
                "amplitude_N": c.setting.amplitude_n,
                "frequency_Hz": c.setting.frequency_hz,
                "placement_m": c.setting.placement_m,
                "drag_reduction": c.metrics.drag_reduction,
                "drag_reduction_min": rec.uncertainty.as_ref().map(|u| u.drag_reduction_min),
                "drag_reduction_max": rec.uncertainty.as_ref().map(|u| u.drag_reduction_max),
                "uncertainty_variants": rec.uncertainty.as_ref().map(|u| &u.variants),
                "unknowns_sensitivity": rec.uncertainty.as_ref().map(|u| &u.sensitivity),
                "propagation_length_m": c.metrics.propagation_m,
                "propagation_above_m": c.metrics.propagation_above_m,
                "propagation_below_m": c.metrics.propagation_below_m,
                "wob_fluctuation_ratio": c.metrics.wob_fluctuation_ratio,
                "resonance_margin": if c.resonance.margin.is_finite() { json!(c.resonance.margin) } else { Value::Null },
                "nearest_strong_mode_Hz": c.resonance.nearest_mode_hz,
                "hook_load_change_N": c.metrics.hook_load_change_n(),
                "wob_gain_N": c.wob_gain_n,
                "feasible": c.feasible,
                "flow_rate_m3_s": c.flow.as_ref().map(|f| f.flow_rate_m3_s),
                "tool": c.flow.as_ref().map(|f| &f.tool),
                "hydraulics": rec.hydraulics.as_ref().map(crate::pages::hydraulics::hydraulics_object),
            });
            if let Value::Object(o) = &mut v {
                o.extend(crate::pages::tool_words::json_keys(rec.tool_checks.as_ref()));
                o.extend(several_tools_json(c, rec.versus_single.as_ref()));
            }
            v
        })
        .collect();
    let mut out = json!({
        "scenario": scenario.name,
        "search_box": r.search_box,
        "scheme": r.spec.friction.scheme.name(),
        "recommendations": recs,
        "rejections": r.rejections,
        "evaluations": r.evaluations,
        "total_evaluations": r.total_evaluations,
        "search": r.search,
        "wall_s": r.wall_s,
        "interrupted": r.termination,
        "reduced_run": { "duration_s": r.spec.duration_s, "averaging_s": r.spec.averaging_s, "bit": r.spec.bit },
        "tool_curve_setting": r.tool_curve_setting.map(|(a, f)| json!({"amplitude_N": a, "frequency_Hz": f})),
        "sensitivity": r.sensitivity,
        "unknowns": r.unknowns,
        "convergence": r.convergence.iter().map(|v| if v.is_finite() { json!(v) } else { Value::Null }).collect::<Vec<_>>(),
        "friction_factors": scenario.field_factors(),
        "provenance": provenance::provenance(scenario),
    });
    if let (Value::Object(o), Some(several)) = (&mut out, &r.several) {
        o.insert("several_tools".into(), json!(several));
    }
    crate::pages::add_notes_json(&mut out, &r.notes);
    out
}
