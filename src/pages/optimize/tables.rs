//! The tables of the placement report, shared by `index.html` and the console: the
//! recommendations, what the extra tools buy, each relative phase, and their cells.

use crate::optimize::Recommendation;
use crate::pages::quantity::{self, Kind};
use crate::pages::tool_words;
use crate::units::UnitSystem;

/// A fraction as a percentage, `–` when not finite.
pub(super) fn pct(x: f64) -> String {
    if x.is_finite() {
        format!("{:.1} %", 100.0 * x)
    } else {
        "–".into()
    }
}

/// A resonance margin as a percentage, or `no strong mode`.
fn margin(x: f64) -> String {
    if x.is_infinite() {
        "no strong mode".into()
    } else {
        pct(x)
    }
}

/// A signed change (`si_value` of `kind`) in `units` alone, e.g. `+2.31 klbf`.
fn signed(si_value: f64, kind: Kind, units: UnitSystem) -> String {
    let s = quantity::shown(kind, units);
    format!("{:+.*} {}", s.digits, si_value * s.per_si, s.unit)
}

/// One sentence per recommendation on where its tools sit against the buckled intervals,
/// depths in `units`.
pub fn buckling_details(recommendations: &[Recommendation], units: UnitSystem) -> Vec<String> {
    recommendations
        .iter()
        .map(|r| match &r.tool_checks {
            Some(c) => format!("Rank {}: {}.", r.rank, tool_words::tool_sentences(c, units).join("; ")),
            None => format!(
                "Rank {}: the string with the HOT at this placement could not be assessed for buckling.",
                r.rank
            ),
        })
        .collect()
}

/// Table rows of the recommendations in `units` (shared by the terminal and the HTML page):
/// the amplitude and placement with the other system beside, the propagation and the
/// hook-load change in `units` alone (the table stays inside a 1280-px page).
pub fn recommendation_rows(
    recommendations: &[Recommendation],
    units: UnitSystem,
) -> Vec<Vec<String>> {
    recommendations
        .iter()
        .map(|r| {
            let c = &r.candidate;
            vec![
                r.rank.to_string(),
                quantity::force(c.setting.amplitude_n, units),
                format!("{:.2} Hz", c.setting.frequency_hz),
                placements_in(&c.setting, units),
                pct(c.metrics.drag_reduction),
                r.uncertainty.as_ref().map_or("–".into(), |u| {
                    format!(
                        "{:.1}–{:.1} %",
                        100.0 * u.drag_reduction_min,
                        100.0 * u.drag_reduction_max
                    )
                }),
                quantity::one(c.metrics.propagation_m, Kind::Depth, units),
                format!("{:.3}", c.metrics.wob_fluctuation_ratio),
                margin(c.resonance.margin),
                signed(c.metrics.hook_load_change_n(), Kind::Force, units),
                tool_words::buckling_cell(r.tool_checks.as_ref(), units),
            ]
        })
        .collect()
}

/// Column headers of [`recommendation_rows`].
pub const RECOMMENDATION_HEADERS: [&str; 11] = [
    "rank",
    "amplitude",
    "frequency",
    "HOT from bit",
    "DR",
    "DR range (unknowns)",
    "propagation",
    "WOB fluct.",
    "resonance margin",
    "hook-load change",
    "HOT in buckled interval",
];

/// Each tool's distance from the bit in `units`, the other system in brackets:
/// `330 m (1083 ft)`, `110 + 560 m (361 + 1837 ft)` or `1083 ft (330 m)`.
pub fn placements_in(setting: &crate::scenario::HotSetting, units: UnitSystem) -> String {
    let d = setting.placements_m();
    let join = |system| {
        let s = quantity::shown(Kind::Depth, system);
        let numbers: Vec<String> = d.iter().map(|&x| format!("{:.0}", x * s.per_si)).collect();
        format!("{} {}", numbers.join(" + "), s.unit)
    };
    let other = match units {
        UnitSystem::Si => UnitSystem::Oilfield,
        UnitSystem::Oilfield => UnitSystem::Si,
    };
    format!("{} ({})", join(units), join(other))
}

/// Each tool's distance from the bit, metres first: `330 m (1083 ft)`.
pub fn placements_cell(setting: &crate::scenario::HotSetting) -> String {
    placements_in(setting, UnitSystem::Si)
}

/// Rows of what the extra tools buy, per recommendation (MODEL.md Section 15), in `units`.
pub fn versus_single_rows(
    recommendations: &[Recommendation],
    units: UnitSystem,
) -> Vec<Vec<String>> {
    recommendations
        .iter()
        .filter_map(|r| r.versus_single.as_ref().map(|v| (r, v)))
        .map(|(r, v)| {
            vec![
                r.rank.to_string(),
                placements_in(&r.candidate.setting, units),
                pct(v.drag_reduction),
                quantity::one(v.placement_m, Kind::Depth, units),
                pct(v.drag_reduction_single),
                format!(
                    "{:+.1} pp",
                    100.0 * (v.drag_reduction - v.drag_reduction_single)
                ),
                v.extra_pressure_drop_pa
                    .map_or("–".into(), |p| quantity::pressure(p, units)),
            ]
        })
        .collect()
}

/// Headers of [`versus_single_rows`].
pub const VERSUS_SINGLE_HEADERS: [&str; 7] = [
    "rank",
    "tools from bit",
    "DR (tools)",
    "best single tool at the same flow",
    "DR (single)",
    "gain",
    "extra pressure drop",
];

/// Rows of each relative phase of a candidate: phase, DR, WOB fluctuation, zones, merges
/// (depths in `units`).
pub fn phase_rows(
    phases: &[crate::optimize::phases::PhaseOutcome],
    units: UnitSystem,
) -> Vec<Vec<String>> {
    let depth = quantity::shown(Kind::Depth, units);
    let md = |m: f64| format!("{:.0} {} MD", m * depth.per_si, depth.unit);
    let range = |a: f64, b: f64| {
        format!(
            "{:.0}–{:.0} {} MD",
            a * depth.per_si,
            b * depth.per_si,
            depth.unit
        )
    };
    phases
        .iter()
        .map(|p| {
            vec![
                p.relative_phase_rad.degrees(),
                pct(p.drag_reduction),
                format!("{:.3}", p.wob_fluctuation),
                p.zones
                    .iter()
                    .map(|z| format!("tool {}: {}", z.tool, range(z.top_md_m, z.bottom_md_m)))
                    .collect::<Vec<_>>()
                    .join("; "),
                match p.zones_merge.as_slice() {
                    [] => "separate".into(),
                    m => m
                        .iter()
                        .map(|z| {
                            format!(
                                "tools {}–{} at {}",
                                z.lower_tool,
                                z.lower_tool + 1,
                                md(z.md_m)
                            )
                        })
                        .collect::<Vec<_>>()
                        .join("; "),
                },
            ]
        })
        .collect()
}

/// Headers of [`phase_rows`].
pub const PHASE_HEADERS: [&str; 5] = ["relative phase", "DR", "WOB fluct.", "zones", "zones merge"];
