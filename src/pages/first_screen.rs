//! The first screen of a plan: the advice a driller reads in thirty seconds (which tool, at
//! what flow, where in the string, what it gives, what limits it and what to watch on the
//! weight indicator), as `(name, value)` lines in words and units. The same lines open
//! `plan.html`, the job sheet and the console summary of `plan`.

use super::quantity::{flow_rate, force, length, pressure};
use crate::optimize::FlowChoice;
use crate::plan::{DepthResult, PlanRecommendation, SectionPlan};
use crate::scenario::HotSetting;
use crate::units::UnitSystem;

/// A line of the first screen: what it is, and its value in words.
pub type AdviceLine = (String, String);

/// `lo–hi %` of a DR band.
fn band_text(band: Option<(f64, f64)>) -> String {
    band.map_or("no band computed".into(), |(lo, hi)| {
        format!("band {:.1}–{:.1} %", 100.0 * lo, 100.0 * hi)
    })
}

/// The depth of `rec` with the lowest DR.
fn worst_depth(rec: &PlanRecommendation) -> Option<&DepthResult> {
    rec.per_depth
        .iter()
        .min_by(|a, b| a.drag_reduction.total_cmp(&b.drag_reduction))
}

/// The highest standpipe pressure over the plan's depths at the recommended flow, and the
/// limit it is held under (the rated pressure times the safety factor, MODEL.md Section 14).
fn spp_line(rec: &PlanRecommendation, units: UnitSystem) -> Option<String> {
    let highest = rec
        .hydraulics
        .iter()
        .map(|h| h.budget.spp_pa)
        .fold(f64::NEG_INFINITY, f64::max);
    let limits = rec.hydraulics.first()?.limits;
    let limit = limits
        .max_pressure_pa
        .map_or("no pressure limit given".into(), |p| {
            format!(
                "the limit {} ({} rated × {:.2} safety factor)",
                pressure(p * limits.pressure_safety_factor, units),
                pressure(p, units),
                limits.pressure_safety_factor
            )
        });
    Some(format!(
        "{} at most, against {limit}",
        pressure(highest, units)
    ))
}

/// The lines every first screen opens with: the tool and its flow rate (or that the setting
/// is a study of the free force and frequency box), the placement(s) from the bit, and the
/// frequency and force that flow gives (for a free-box study, the searched ones).
fn setting_lines(
    add: &mut impl FnMut(&str, String),
    s: &HotSetting,
    flow: Option<&FlowChoice>,
    units: UnitSystem,
) {
    match flow {
        Some(flow) => {
            add("tool", flow.tool.clone());
            add("flow rate", flow_rate(flow.flow_rate_m3_s, units));
        }
        None => add(
            "tool",
            "a study tool of the free force and frequency box (no catalogue tool, no flow)".into(),
        ),
    }
    let placements: Vec<String> = s.placements_m().iter().map(|&d| length(d, units)).collect();
    add(
        "placement from the bit",
        placements.join(", and a second tool at "),
    );
    // A free-box study has no flow: its frequency and force are the searched knobs.
    let gives = match flow {
        Some(_) => "what that flow gives",
        None => "frequency and force",
    };
    add(
        gives,
        format!(
            "{:.2} Hz and a force amplitude of {}",
            s.frequency_hz,
            force(s.amplitude_n, units)
        ),
    );
}

/// The first screen of a plan, from its first recommendation, in `units` first (SI beside
/// or the other way round). Empty when no setting met the constraints.
pub fn plan_advice(plan: &SectionPlan, units: UnitSystem) -> Vec<AdviceLine> {
    let Some(best) = plan.recommendations.first() else {
        return vec![(
            "advice".into(),
            "no setting meets the resonance and WOB-fluctuation constraints at every depth: widen the search box or relax the constraints".into(),
        )];
    };
    let mut lines: Vec<AdviceLine> = Vec::new();
    let mut add = |name: &str, value: String| lines.push((name.to_string(), value));
    setting_lines(&mut add, &best.setting, best.flow.as_ref(), units);
    if let (Some(td), Some(worst)) = (best.per_depth.last(), worst_depth(best)) {
        add(
            "drag reduction",
            format!(
                "{:.1} % at TD {} ({}); worst {:.1} % at {} ({})",
                100.0 * td.drag_reduction,
                length(td.bit_md_m, units),
                band_text(td.drag_reduction_band),
                100.0 * worst.drag_reduction,
                length(worst.bit_md_m, units),
                band_text(worst.drag_reduction_band)
            ),
        );
    }
    if let Some(spp) = spp_line(best, units) {
        add("standpipe pressure", spp);
    }
    add(
        "what limits it",
        format!(
            "{} at {} bit depth",
            super::wording::binding_constraint(best.binding.as_ref()),
            length(best.binding_md_m, units)
        ),
    );
    if let Some(checks) = &best.tool_checks_at_td {
        add(
            "buckling at TD",
            super::tool_words::buckling_statement(checks, units),
        );
    }
    add(
        "slide margin gained at TD",
        format!(
            "{}; slide limit {} without the tool, {} with it",
            force(best.margin_gained_at_td_n, units),
            limit_text(plan.slide_limit_md_without_hot, units),
            limit_text(best.slide_limit_md_with_hot, units)
        ),
    );
    if let (Some(row), Some(td)) = (plan.roadmap.last(), best.per_depth.last()) {
        add(
            "what to watch",
            format!(
                "sliding at TD the weight indicator should read about {} with the tool working, {} without it (lowest hook load to slide with: {})",
                force(td.hook_load_with_hot_n, units),
                force(row.loads.sliding_n, units),
                force(plan.h_min_n, units)
            ),
        );
    }
    lines
}

/// A slide limit depth, or "beyond TD".
fn limit_text(md_m: Option<f64>, units: UnitSystem) -> String {
    md_m.map_or("beyond TD".into(), |m| format!("at {}", length(m, units)))
}

/// The first screen of `optimize` (one bit depth), from its best recommendation, in `units`
/// first: tool, flow, placement(s), what the flow gives, DR with its band, SPP against its
/// limit, what limits the setting, where the string buckles and each tool sits against it,
/// the hook load gained and what to watch, and the best
/// run's WOB against the set point (said in words when it leaves the band the WOB
/// fluctuation limit allows around the set point).
pub fn optimize_advice(
    scenario: &crate::scenario::Scenario,
    r: &crate::optimize::OptimizeResult,
    units: UnitSystem,
) -> Vec<AdviceLine> {
    let Some(best) = r.recommendations.first() else {
        return vec![(
            "advice".into(),
            "no setting in the search box meets the resonance and WOB-fluctuation constraints: widen the search box or relax the constraints".into(),
        )];
    };
    let c = &best.candidate;
    let s = &c.setting;
    let mut lines: Vec<AdviceLine> = Vec::new();
    let mut add = |name: &str, value: String| lines.push((name.to_string(), value));
    setting_lines(&mut add, s, c.flow.as_ref(), units);
    let bit_md = scenario.operation.bit_md_m;
    add(
        "drag reduction",
        format!(
            "{:.1} % with the bit at {} ({})",
            100.0 * c.metrics.drag_reduction,
            length(bit_md, units),
            band_text(
                best.uncertainty
                    .as_ref()
                    .map(|u| (u.drag_reduction_min, u.drag_reduction_max))
            )
        ),
    );
    if let Some(h) = &best.hydraulics {
        let limits = h.limits;
        add(
            "standpipe pressure",
            format!(
                "{} against {}",
                pressure(h.budget.spp_pa, units),
                limits
                    .max_pressure_pa
                    .map_or("no pressure limit given".into(), |p| format!(
                        "the limit {}",
                        pressure(p * limits.pressure_safety_factor, units)
                    ))
            ),
        );
    }
    let o = &scenario.optimize;
    add(
        "what limits it",
        format!(
            "WOB fluctuation {:.3} of the {} allowed; the nearest strongly coupled axial mode {}",
            c.metrics.wob_fluctuation_ratio,
            o.wob_fluctuation_limit,
            if c.resonance.margin.is_finite() {
                format!(
                    "{:.1} % away in frequency ({:.0} % required)",
                    100.0 * c.resonance.margin,
                    100.0 * o.resonance_margin
                )
            } else {
                "outside the searched band".into()
            }
        ),
    );
    if let Some(checks) = &best.tool_checks {
        add(
            "buckling",
            super::tool_words::buckling_statement(checks, units),
        );
    }
    let without = c.metrics.hook_load_static_n;
    let with =
        crate::plan::sliding_hook_load_with_hot_n(without, &c.metrics, c.wob_gain_n, r.spec.bit);
    add("slide margin gained", force(with - without, units));
    add(
        "what to watch",
        format!(
            "sliding at {} the weight indicator should read about {} with the tool working, {} without it",
            length(bit_md, units),
            force(with, units),
            force(without, units)
        ),
    );
    add(
        "WOB in the best run",
        wob_words(scenario, c.metrics.wob_mean_n, units),
    );
    lines
}

/// The best run's mean WOB against the set point, saying so when it leaves the band
/// `set point × (1 ± WOB fluctuation limit)`.
fn wob_words(scenario: &crate::scenario::Scenario, wob_mean_n: f64, units: UnitSystem) -> String {
    let set = scenario.operation.wob_n;
    let limit = scenario.optimize.wob_fluctuation_limit;
    let off = (wob_mean_n - set) / set;
    let text = format!(
        "mean {} against the set point {}",
        force(wob_mean_n, units),
        force(set, units)
    );
    if off.abs() > limit {
        format!(
            "{text}: {:.0} % {}, outside the ±{:.0} % the WOB fluctuation limit allows (the drag the tool saves shows up as WOB; the driller picks up to bring it back)",
            100.0 * off.abs(),
            if off > 0.0 { "above" } else { "below" },
            100.0 * limit
        )
    } else {
        text
    }
}
