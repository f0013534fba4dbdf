//! What the advice rests on (MODEL.md 10.1) in words and tables for the optimize and plan
//! pages and consoles: the unknowns with their ranges and sources, each one's swing of DR and
//! the slide margin at each end, the unknown the advice rests on most and how to narrow it,
//! and the tortuosity phase's move.

use super::tornado::{slide_margin_tornado, tornado_chart};
use super::wording::{unknown_key, unknown_words};
use crate::optimize::{Unknown, UnknownRange, UnknownSwing, UnknownValue};
use crate::report::{text_table, HtmlReport, ReportError};

/// Headers of [`unknown_rows`].
pub const UNKNOWN_HEADERS: [&str; 6] = ["unknown", "base", "low", "high", "source", "set by"];

/// Headers of [`swing_rows`].
pub const SWING_HEADERS: [&str; 8] = [
    "unknown",
    "low",
    "high",
    "DR low",
    "DR high",
    "swing",
    "slide margin low",
    "slide margin high",
];

/// A value with its unit (`0.10 mm`, `2.0e6 N/m`, `external`).
fn shown(unknown: Unknown, value: UnknownValue) -> String {
    let unit = match unknown.unit() {
        "" => String::new(),
        u => format!(" {u}"),
    };
    match value {
        UnknownValue::Number(v) => {
            let v = v / unknown.to_si();
            if v.abs() >= 1e4 {
                format!("{v:.2e}{unit}")
            } else if v.abs() >= 10.0 {
                format!("{v:.0}{unit}")
            } else {
                format!("{v:.3}{unit}")
            }
        }
        _ => crate::optimize::UnknownAt { unknown, value }.to_string(),
    }
}

/// One row per unknown: name, base, low, high, source.
pub fn unknown_rows(ranges: &[UnknownRange]) -> Vec<Vec<String>> {
    ranges
        .iter()
        .map(|r| {
            let u = r.unknown;
            let end = |v: Option<&UnknownValue>| v.map_or(String::new(), |&v| shown(u, v));
            vec![
                unknown_words(u).to_string(),
                shown(u, r.base),
                end(r.points.first()),
                end(r.points.last()),
                r.source.clone(),
                unknown_key(u),
            ]
        })
        .collect()
}

/// A slide margin in kN (`failed` where the run failed).
fn kn(x: f64) -> String {
    match x.is_finite() {
        true => format!("{:.1} kN", x / 1e3),
        false => "failed".to_string(),
    }
}

fn pct(x: f64) -> String {
    match x.is_finite() {
        true => format!("{:.1} %", 100.0 * x),
        false => "failed".to_string(),
    }
}

/// One row per unknown, largest swing first: its ends, DR and the slide margin at each.
pub fn swing_rows(swings: &[UnknownSwing]) -> Vec<Vec<String>> {
    swings
        .iter()
        .map(|s| {
            let u = s.low.unknown;
            vec![
                unknown_words(u).to_string(),
                shown(u, s.low.value),
                shown(u, s.high.value),
                pct(s.dr_low),
                pct(s.dr_high),
                format!("{:.1} pp", 100.0 * s.swing()),
                kn(s.slide_margin_low_n),
                kn(s.slide_margin_high_n),
            ]
        })
        .collect()
}

/// How an engineer narrows an unknown's range (MODEL.md 10.1 and 16.1).
fn how_to_narrow(unknown: Unknown) -> &'static str {
    match unknown {
        Unknown::FrictionFactorOpenHole | Unknown::FrictionFactorCased => {
            "calibrate it on trips (`hotadvisor calibrate friction-factor` on the pick-up and slack-off hook loads)"
        }
        Unknown::PreslidingDistance | Unknown::Damping => {
            "calibrate it on slides with the tool (`hotadvisor calibrate hot` on the slide log)"
        }
        Unknown::HotForceFactor => {
            "calibrate it on more slides with the tool (`hotadvisor calibrate hot --fit force` on the slide log)"
        }
        Unknown::HotSpring | Unknown::Excitation => "take it from the tool sheet",
        Unknown::EmpiricalReading => "take the lab table's velocity column from its source",
        Unknown::TortuosityPhase => {
            "it is known only once the hole is drilled: re-plan on the measured survey"
        }
    }
}

/// The unknown the advice rests on most and how to narrow it (empty without a swing).
pub fn rests_on_sentence(swings: &[UnknownSwing]) -> String {
    match swings.first() {
        Some(s) if s.swing() > 0.0 => format!(
            "The advice rests most on {}: its range moves DR from {} to {} ({:.1} pp); to narrow it, {}.",
            unknown_words(s.low.unknown),
            pct(s.dr_low),
            pct(s.dr_high),
            100.0 * s.swing(),
            how_to_narrow(s.low.unknown)
        ),
        _ => String::new(),
    }
}

/// How much the tortuosity phase moves DR, where it is on (empty otherwise).
pub fn phase_sentence(swings: &[UnknownSwing]) -> String {
    let phase = swings
        .iter()
        .find(|s| s.low.unknown == Unknown::TortuosityPhase);
    match phase {
        Some(s) => format!(
            "The tortuosity phase moves DR by {:.1} pp ({} at {}, {} at {}).",
            100.0 * s.swing(),
            pct(s.dr_low),
            shown(s.low.unknown, s.low.value),
            pct(s.dr_high),
            shown(s.high.unknown, s.high.value)
        ),
        None => String::new(),
    }
}

/// The section "What the advice rests on": the unknowns, then for each sensitivity its
/// tornados (DR, slide margin), its table and its sentences.
pub fn unknowns_section(
    page: &mut HtmlReport,
    ranges: &[UnknownRange],
    sensitivities: &[SensitivityAt],
) -> Result<(), ReportError> {
    page.heading(2, "What the advice rests on (MODEL.md 10.1)");
    page.table(&UNKNOWN_HEADERS, &unknown_rows(ranges));
    for (label, swings, base_dr, base_margin_n) in sensitivities {
        if swings.is_empty() {
            continue;
        }
        let title = format!("Sensitivity of DR to the unknowns, {label}");
        page.svg(&title, &tornado_chart(&title, swings, *base_dr).to_svg()?);
        let title = format!("Sensitivity of the slide margin to the unknowns, {label}");
        let chart = slide_margin_tornado(&title, swings, *base_margin_n);
        page.svg(&title, &chart.to_svg()?);
        page.table(&SWING_HEADERS, &swing_rows(swings));
        page.paragraph(&rests_on_sentence(swings));
        let phase = phase_sentence(swings);
        if !phase.is_empty() {
            page.paragraph(&phase);
        }
    }
    Ok(())
}

/// One recommendation's sensitivity at one depth: a label, the swings (largest first), the
/// base DR (fraction) and the base slide margin (N).
pub type SensitivityAt<'a> = (String, &'a [UnknownSwing], f64, f64);

/// The console's lines: the unknowns, then for each sensitivity its table and sentences.
pub fn console_blocks(ranges: &[UnknownRange], sensitivities: &[SensitivityAt]) -> Vec<String> {
    let mut lines = vec![
        "unknowns (MODEL.md 10.1):".to_string(),
        text_table(&UNKNOWN_HEADERS, &unknown_rows(ranges)),
    ];
    for (label, swings, base_dr, base_margin_n) in sensitivities {
        if swings.is_empty() {
            continue;
        }
        lines.push(format!(
            "sensitivity, {label} (base DR {}, slide margin {}):",
            pct(*base_dr),
            kn(*base_margin_n)
        ));
        lines.push(text_table(&SWING_HEADERS, &swing_rows(swings)));
        lines.push(rests_on_sentence(swings));
        lines.push(phase_sentence(swings));
    }
    lines.retain(|l| !l.is_empty());
    lines
}

/// The best recommendation's sensitivity at its depth (none without a band).
pub fn optimize_sensitivities(r: &crate::optimize::OptimizeResult) -> Vec<SensitivityAt<'_>> {
    let best = r.recommendations.first();
    best.and_then(|b| b.uncertainty.as_ref().map(|u| (b, u)))
        .map(|(b, u)| {
            let label = format!(
                "recommendation 1 at {:.0} m",
                b.candidate.setting.placement_m
            );
            (
                label,
                u.sensitivity.as_slice(),
                b.candidate.metrics.drag_reduction,
                u.slide_margin_at_base_n,
            )
        })
        .into_iter()
        .collect()
}

/// The best recommendation's sensitivity at the depth of its lowest DR and at TD.
pub fn plan_sensitivities(plan: &crate::plan::SectionPlan) -> Vec<SensitivityAt<'_>> {
    let Some(best) = plan.recommendations.first() else {
        return Vec::new();
    };
    best.sensitivity
        .iter()
        .map(|s| {
            let d = plan.depths_m.iter().position(|&md| md == s.bit_md_m);
            let p = d.map(|d| &best.per_depth[d]);
            let dr = p.map_or(f64::NAN, |p| p.drag_reduction);
            let margin_n = p.map_or(f64::NAN, |p| p.slide_margin_with_hot_n);
            let label = format!("recommendation 1, bit at {:.0} m ({})", s.bit_md_m, s.at);
            (label, s.unknowns.as_slice(), dr, margin_n)
        })
        .collect()
}

/// The section on the optimize page: the unknowns and the best recommendation's tornado at
/// its depth.
pub fn optimize_section(
    page: &mut HtmlReport,
    r: &crate::optimize::OptimizeResult,
) -> Result<(), ReportError> {
    unknowns_section(page, &r.unknowns, &optimize_sensitivities(r))
}

/// The section on the plan page: the unknowns and the best recommendation's tornado at the
/// depth of its lowest DR and at TD.
pub fn plan_section(
    page: &mut HtmlReport,
    plan: &crate::plan::SectionPlan,
) -> Result<(), ReportError> {
    unknowns_section(page, &plan.unknowns, &plan_sensitivities(plan))
}
