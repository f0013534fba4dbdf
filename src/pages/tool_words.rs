//! Every tool of a placement in words (issue 30 item 5): the one buckling statement that the
//! optimize and plan first screens, their consoles and the JSON share, the short table cell,
//! one sentence per tool, the per-tool table (buckling, resonance, pressure drop) and its JSON.

use super::quantity::{force, one, pressure, Kind};
use crate::analysis::{ToolCheck, ToolChecks};
use crate::buckling::BucklingInterval;
use crate::report::HtmlReport;
use crate::units::{UnitSystem, FOOT_M};
use serde_json::{json, Value};

/// The tool's name in a sentence: `HOT` when it is the only one, else `tool 2`.
fn tool_name(tool: usize, tools: usize) -> String {
    match tools {
        1 => "HOT".into(),
        _ => format!("tool {tool}"),
    }
}

/// A measured-depth span in the display system, `2084–2628 m MD` or `6837–8622 ft MD`.
fn md_span(top_md_m: f64, bottom_md_m: f64, units: UnitSystem) -> String {
    match units {
        UnitSystem::Si => format!("{top_md_m:.0}–{bottom_md_m:.0} m MD"),
        UnitSystem::Oilfield => {
            format!("{:.0}–{:.0} ft MD", top_md_m / FOOT_M, bottom_md_m / FOOT_M)
        }
    }
}

/// A measured depth in the display system, `3778 m MD` or `12395 ft MD`.
fn md_at(md_m: f64, units: UnitSystem) -> String {
    match units {
        UnitSystem::Si => format!("{md_m:.0} m MD"),
        UnitSystem::Oilfield => format!("{:.0} ft MD", md_m / FOOT_M),
    }
}

/// The intervals of one kind, `2084–2628 m MD and 2883–3253 m MD`.
fn spans(intervals: &[BucklingInterval], units: UnitSystem) -> String {
    let parts: Vec<String> = intervals
        .iter()
        .map(|i| md_span(i.top_md_m, i.bottom_md_m, units))
        .collect();
    parts.join(" and ")
}

/// Where one tool sits, `tool 2 (3069–3073 m MD) sits in sinusoidal buckling 2883–3253 m MD`;
/// with `from_bit` its distance from the bit too, `HOT at 400 m from the bit (3374–3378 m MD)
/// sits in ...`.
fn tool_clause(t: &ToolCheck, tools: usize, units: UnitSystem, from_bit: bool) -> String {
    let b = &t.buckling;
    let at = match from_bit {
        true => format!(
            " at {} from the bit",
            one(b.placement_from_bit_m, Kind::Depth, units)
        ),
        false => String::new(),
    };
    let head = format!(
        "{}{at} ({})",
        tool_name(b.tool, tools),
        md_span(b.top_md_m, b.bottom_md_m, units)
    );
    let verb = if b.interval.is_some() { "sits" } else { "is" };
    format!("{head} {verb} {}", buckling_words(t, units))
}

/// A tool's buckling in words: `in sinusoidal buckling 2883–3253 m MD` or `not in a buckled
/// interval`.
fn buckling_words(t: &ToolCheck, units: UnitSystem) -> String {
    let b = &t.buckling;
    match &b.interval {
        Some(i) => format!(
            "in {} buckling {}",
            b.kind.name(),
            md_span(i.top_md_m, i.bottom_md_m, units)
        ),
        None => "not in a buckled interval".into(),
    }
}

/// The buckling statement of a placement, the one sentence every page and console uses for
/// it: the sliding string's buckled intervals at this bit depth and WOB, then where each tool
/// sits, e.g. "sliding with WOB 80.0 kN (17.98 klbf) at 3778 m MD: sinusoidal buckling
/// 2084–2628 m MD and 2883–3253 m MD, helical 2309–2628 m MD; tool 1 (3219–3223 m MD) sits
/// in sinusoidal buckling 2883–3253 m MD, tool 2 (3069–3073 m MD) sits in ...".
pub fn buckling_statement(checks: &ToolChecks, units: UnitSystem) -> String {
    let string = match (checks.sinusoidal.is_empty(), checks.helical.is_empty()) {
        (true, true) => "the string is not buckled".to_string(),
        (false, true) => format!("sinusoidal buckling {}", spans(&checks.sinusoidal, units)),
        (true, false) => format!("helical buckling {}", spans(&checks.helical, units)),
        (false, false) => format!(
            "sinusoidal buckling {}, helical {}",
            spans(&checks.sinusoidal, units),
            spans(&checks.helical, units)
        ),
    };
    let n = checks.tools.len();
    let tools: Vec<String> = checks
        .tools
        .iter()
        .map(|t| tool_clause(t, n, units, false))
        .collect();
    format!(
        "sliding with WOB {} at {}: {string}; {}",
        force(checks.wob_n, units),
        md_at(checks.bit_md_m, units),
        tools.join(", ")
    )
}

/// The short cell of a recommendation's "HOT in buckled interval" column: `no`, the interval
/// (`sinusoidal 2880–3233 m MD`), with several tools each buckled tool and its kind (`tool 1
/// sinusoidal, tool 2 sinusoidal`: the intervals are in the sentences and the per-tool
/// table); depths in `units`; `–` when the placement could not be assessed.
pub fn buckling_cell(checks: Option<&ToolChecks>, units: UnitSystem) -> String {
    let Some(checks) = checks else {
        return "–".into();
    };
    let n = checks.tools.len();
    let cells: Vec<String> = checks
        .tools
        .iter()
        .filter_map(|t| {
            let i = t.buckling.interval.as_ref()?;
            Some(match n {
                1 => format!(
                    "{} {}",
                    i.kind.name(),
                    md_span(i.top_md_m, i.bottom_md_m, units)
                ),
                _ => format!("tool {} {}", t.buckling.tool, i.kind.name()),
            })
        })
        .collect();
    match cells.is_empty() {
        true => "no".into(),
        false => cells.join(", "),
    }
}

/// One sentence per tool on where it sits against the buckled intervals, depths in `units`,
/// e.g. `HOT at 400 m from the bit (3374–3378 m MD) sits in sinusoidal buckling 3100–3500 m
/// MD` (in SI the sentences the JSON's `buckling` key has always held for one tool).
pub fn tool_sentences(checks: &ToolChecks, units: UnitSystem) -> Vec<String> {
    let n = checks.tools.len();
    checks
        .tools
        .iter()
        .map(|t| tool_clause(t, n, units, true))
        .collect()
}

/// A tool's resonance in words, e.g. `nearest strongly coupled mode 15.96 Hz, 3.7 % away:
/// within the 5 % margin` or `no strongly coupled mode near 15.36 Hz`.
fn resonance_words(t: &ToolCheck, checks: &ToolChecks) -> String {
    let (frequency_hz, required) = (checks.frequency_hz, checks.resonance_margin_required);
    let r = &t.resonance;
    match r.nearest_strong_mode_hz {
        None => format!("no strongly coupled mode near {frequency_hz:.2} Hz"),
        Some(mode_hz) => format!(
            "nearest strongly coupled mode {mode_hz:.2} Hz, {:.1} % away: {} the {:.0} % margin",
            100.0 * r.margin,
            if r.violates { "within" } else { "outside" },
            100.0 * required
        ),
    }
}

/// Headers of [`tool_rows`].
pub const TOOL_HEADERS: [&str; 5] = ["tool", "where", "buckling", "resonance", "pressure drop"];

/// One row per tool: which, where (from the bit and MD), its buckling, resonance and drop.
pub fn tool_rows(checks: &ToolChecks, units: UnitSystem) -> Vec<Vec<String>> {
    let n = checks.tools.len();
    checks
        .tools
        .iter()
        .map(|t| {
            let b = &t.buckling;
            vec![
                tool_name(b.tool, n),
                format!(
                    "{} from the bit, {}",
                    super::quantity::length(b.placement_from_bit_m, units),
                    md_span(b.top_md_m, b.bottom_md_m, units)
                ),
                buckling_words(t, units),
                resonance_words(t, checks),
                t.pressure_drop_pa
                    .map_or("no flow set".into(), |p| pressure(p, units)),
            ]
        })
        .collect()
}

/// The per-tool table of a page under a heading, `what` saying whose tools at which depth
/// (e.g. `Recommendation 1 at TD`), with the buckling statement above it and the buckling
/// warnings (compression against the limit, lock-up risk) below; nothing when the placement
/// could not be assessed.
pub fn tool_section(
    page: &mut HtmlReport,
    what: &str,
    checks: Option<&ToolChecks>,
    units: UnitSystem,
) {
    let Some(checks) = checks else {
        return;
    };
    page.heading(3, &format!("{what}: every tool checked"));
    page.paragraph(&format!("Buckling: {}.", buckling_statement(checks, units)));
    page.table(&TOOL_HEADERS, &tool_rows(checks, units));
    if !checks.warnings.is_empty() {
        page.list(&checks.warnings);
    }
}

/// The JSON of every tool's check, SI: number, placement, MD span, buckling kind and
/// interval, resonance margin and nearest strong mode, pressure drop.
pub fn tool_checks_json(checks: &ToolChecks) -> Value {
    let finite = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
    json!(checks
        .tools
        .iter()
        .map(|t| {
            let b = &t.buckling;
            json!({
                "tool": b.tool,
                "placement_m": b.placement_from_bit_m,
                "md_m": [b.top_md_m, b.bottom_md_m],
                "buckling": b.kind,
                "buckled_interval_md_m": b.interval.as_ref().map(|i| [i.top_md_m, i.bottom_md_m]),
                "resonance_margin": finite(t.resonance.margin),
                "nearest_strong_mode_Hz": t.resonance.nearest_strong_mode_hz,
                "resonance_violates": t.resonance.violates,
                "pressure_drop_Pa": t.pressure_drop_pa,
            })
        })
        .collect::<Vec<_>>())
}

/// The JSON keys a recommendation or case carries for its tools: `buckling` (each tool's
/// sentence, joined), `buckled_interval_md_m` (the first buckled tool's interval),
/// `buckling_statement` (SI) and `tool_checks` (each tool's check); nulls when not assessed.
pub fn json_keys(checks: Option<&ToolChecks>) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    m.insert(
        "buckling".into(),
        json!(checks.map(|c| tool_sentences(c, UnitSystem::Si).join("; "))),
    );
    m.insert(
        "buckled_interval_md_m".into(),
        json!(checks.and_then(|c| c
            .tools
            .iter()
            .find_map(|t| t.buckling.interval.as_ref())
            .map(|i| [i.top_md_m, i.bottom_md_m]))),
    );
    m.insert(
        "buckling_statement".into(),
        json!(checks.map(|c| buckling_statement(c, UnitSystem::Si))),
    );
    m.insert("tool_checks".into(), json!(checks.map(tool_checks_json)));
    m
}
