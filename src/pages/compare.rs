//! The comparison report: `compare.html` (self-contained: table and bar charts inline) and
//! `compare.json`, plus the table rows the terminal shows.
//!
//! Every case is shown in the base case's display units (its `units`, or `--units`): the
//! table, the buckling sentences, the per-tool tables and the chart axes (issue 30 item 2);
//! the JSON stays SI.

use super::bha_strip::{bha_strip_svg, string_as_run};
use super::tool_words;
use super::Page;
use crate::compare::diff::differences;
use crate::compare::{CompareMode, Comparison, ComparisonRow};
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::pages::quantity::{self, Kind};
use crate::report::{BarChart, HtmlReport, Marker, ReportError};
use crate::scenario::Scenario;
use crate::string::SectionKind;
use crate::units::UnitSystem;
use serde_json::{json, Value};

/// Column headers of [`table_rows`].
pub const HEADERS: [&str; 12] = [
    "case",
    "amplitude",
    "frequency",
    "HOT from bit",
    "DR",
    "WOB fluct.",
    "hook load static",
    "hook load mean",
    "propagation",
    "feasible",
    "HOT in buckled interval",
    "note",
];

fn fixed(x: f64, decimals: usize, unit: &str) -> String {
    if x.is_finite() {
        format!("{x:.decimals$}{unit}")
    } else {
        "–".into()
    }
}

/// `si_value` shown by `show`, or `–` where the case could not be run (NaN).
fn finite_or_dash(si_value: f64, show: impl Fn(f64) -> String) -> String {
    if si_value.is_finite() {
        show(si_value)
    } else {
        "–".into()
    }
}

/// One table row per case (shared by the terminal and the HTML page), in `units` (the base
/// case's `units`, or `--units`): the amplitude and placement with the other system beside,
/// the hook loads and the propagation in `units` alone (the table stays inside the page).
pub fn table_rows(c: &Comparison, units: UnitSystem) -> Vec<Vec<String>> {
    let force = |n| finite_or_dash(n, |n| quantity::one(n, Kind::Force, units));
    c.rows
        .iter()
        .map(|r| {
            vec![
                r.name.clone(),
                finite_or_dash(r.setting.amplitude_n, |n| quantity::force(n, units)),
                fixed(r.setting.frequency_hz, 2, " Hz"),
                match r.setting.further_placements_m.is_empty() {
                    true => finite_or_dash(r.setting.placement_m, |m| quantity::length(m, units)),
                    false => super::optimize::placements_cell(&r.setting),
                },
                fixed(100.0 * r.metrics.drag_reduction, 1, " %"),
                fixed(r.metrics.wob_fluctuation_ratio, 3, ""),
                force(r.metrics.hook_load_static_n),
                force(r.metrics.hook_load_mean_n),
                finite_or_dash(r.metrics.propagation_m, |m| {
                    quantity::one(m, Kind::Depth, units)
                }),
                if r.feasible { "yes" } else { "no" }.into(),
                tool_words::buckling_cell(r.tool_checks.as_ref(), units),
                r.note.clone(),
            ]
        })
        .collect()
}

/// A finite number, or JSON null.
fn num(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn mode_json(mode: &CompareMode) -> Value {
    match mode {
        // The one old spelling left: compare.json's `mode` value, kept so the format (pinned by
        // tests/golden) does not change.
        CompareMode::Optimize { budget } => json!({ "mode": "optimise", "budget": budget }),
        CompareMode::At { setting, full_run } => json!({
            "mode": "at",
            "amplitude_N": setting.amplitude_n,
            "frequency_Hz": setting.frequency_hz,
            "placement_m": setting.placement_m,
            "run": if *full_run { "full" } else { "reduced" },
        }),
    }
}

fn row_json(r: &ComparisonRow, scenario: Option<&Scenario>) -> Value {
    let mut v = json!({
        "name": r.name,
        "scenario_file": scenario.and_then(|s| s.file.as_ref()).map(|p| p.display().to_string()),
        "scenario_sha256": r.scenario_sha256,
        "amplitude_N": num(r.setting.amplitude_n),
        "frequency_Hz": num(r.setting.frequency_hz),
        "placement_m": num(r.setting.placement_m),
        "drag_reduction": num(r.metrics.drag_reduction),
        "propagation_length_m": num(r.metrics.propagation_m),
        "wob_fluctuation_ratio": num(r.metrics.wob_fluctuation_ratio),
        "hook_load_static_N": num(r.metrics.hook_load_static_n),
        "hook_load_mean_N": num(r.metrics.hook_load_mean_n),
        "feasible": r.feasible,
        "note": r.note,
        "search_box": r.search_box,
        "flow_rate_m3_s": r.flow.as_ref().map(|f| f.flow_rate_m3_s),
        "tool": r.flow.as_ref().map(|f| &f.tool),
        "hydraulics": r.hydraulics.as_ref().map(super::hydraulics::hydraulics_object),
        "string": scenario.map(string_summary),
        "provenance": scenario.map(provenance::provenance),
    });
    if let Value::Object(o) = &mut v {
        o.extend(tool_words::json_keys(r.tool_checks.as_ref()));
        if !r.setting.further_placements_m.is_empty() {
            o.insert("placements_m".into(), json!(r.setting.placements_m()));
        }
    }
    v
}

/// Whether a case runs several HOTs.
pub fn several_tools(cases: &[(String, Scenario)]) -> bool {
    cases.iter().any(|(_, s)| s.hot.tool_count() > 1)
}

/// The JSON export: `cases` holds one entry per case run, in order.
pub fn compare_json(cases: &[(String, Scenario)], c: &Comparison) -> Value {
    let scenario_of = |name: &str| cases.iter().find(|(n, _)| n == name).map(|(_, s)| s);
    let mut out = json!({
        "tool": "hotadvisor",
        "tool_version": env!("CARGO_PKG_VERSION"),
        "run": mode_json(&c.mode),
        "cases": c.rows.iter().map(|r| row_json(r, scenario_of(&r.name))).collect::<Vec<_>>(),
        "base_case": cases.first().map(|(n, _)| n),
        "changes_from_base": cases.first().map(|(_, base)| {
            cases[1..]
                .iter()
                .map(|(n, s)| (n.clone(), differences(base, s)))
                .collect::<std::collections::BTreeMap<_, _>>()
        }),
        "interrupted": c.termination,
        "wall_s": c.wall_s,
    });
    if let (Value::Object(o), true) = (&mut out, several_tools(cases)) {
        o.insert(
            "left_out".into(),
            json!(crate::optimize::phases::MUD_COUPLING_LEFT_OUT),
        );
    }
    out
}

/// The string from the bit upward, e.g. `bit 0.3 m · motor 8.0 m · … · HOT 4.0 m · …`.
pub fn string_summary(scenario: &Scenario) -> String {
    let parts: Vec<String> = scenario
        .sections
        .iter()
        .map(|s| {
            let label = if s.kind == SectionKind::Hot {
                "HOT".to_string()
            } else {
                s.name.clone()
            };
            format!(
                "{label} {:.1} m ({:.1} kg/m)",
                s.length_m, s.linear_mass_kg_per_m
            )
        })
        .collect();
    parts.join(" · ")
}

/// Rows of the differences table: case, where, field, base → candidate; one row saying so
/// for a candidate that changes nothing. The first case is the base.
pub fn difference_rows(cases: &[(String, Scenario)]) -> Vec<Vec<String>> {
    let Some((_, base)) = cases.first() else {
        return Vec::new();
    };
    cases[1..]
        .iter()
        .flat_map(|(name, s)| {
            let diffs = differences(base, s);
            if diffs.is_empty() {
                return vec![vec![
                    name.clone(),
                    "–".into(),
                    "–".into(),
                    "no difference from the base case".into(),
                    "".into(),
                ]];
            }
            diffs
                .into_iter()
                .map(|d| {
                    let field = super::plain_text::key_in_words(&d.field);
                    vec![name.clone(), d.place, field, d.base, d.candidate]
                })
                .collect()
        })
        .collect()
}

/// How far from the bit the strips' magnified rows reach (one scale for all cases): half as
/// far again as the highest HOT top.
fn strip_length_m(cases: &[(String, Scenario)], c: &Comparison) -> f64 {
    let hot_tops = c.rows.iter().filter_map(|r| {
        let (_, s) = cases.iter().find(|(n, _)| *n == r.name)?;
        let hot = s.sections.iter().find(|x| x.kind == SectionKind::Hot)?;
        let highest = r.setting.placements_m().into_iter().fold(0.0, f64::max);
        Some(highest + hot.length_m)
    });
    1.5 * hot_tops.fold(0.0, f64::max)
}

/// A chart group: legend name and the value of each row (already in the chart's unit).
type Group<'a> = (String, &'a dyn Fn(&ComparisonRow) -> f64);

/// A bar chart of `groups` per case, `y_label` with its unit.
fn chart(c: &Comparison, title: &str, y_label: &str, groups: &[Group]) -> BarChart {
    let mut bar = BarChart::new(title, y_label);
    bar.x_label = "case".into();
    bar.categories = c.rows.iter().map(|r| r.name.clone()).collect();
    bar.groups = groups
        .iter()
        .map(|(name, value)| (name.clone(), c.rows.iter().map(value).collect()))
        .collect();
    bar.height = 420;
    bar
}

/// `compare.html` and `compare.json` for the comparison named `name`: what was run, the
/// cases side by side, what each changes, their pressure budgets and tools, their strings,
/// the charts and the cases' files.
pub fn compare_page(
    name: &str,
    cases: &[(String, Scenario)],
    c: &Comparison,
) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    let mut page = HtmlReport::for_job(
        &format!("BHA comparison: {name}"),
        name,
        &crate::time::today_utc(),
    );
    how_it_ran(&mut page, cases, c);
    let units = cases.first().map(|b| b.1.display_units).unwrap_or_default();
    side_by_side(&mut page, c, units);
    changes_from_base(&mut page, cases);
    each_case_tools(&mut page, c, units);
    strings_section(&mut page, cases, c);
    charts_section(&mut page, cases, c, units)?;
    cases_section(&mut page, cases);
    files.add("compare.html", page.to_html().into_bytes());
    let json = compare_json(cases, c);
    files.add("compare.json", super::json_bytes(&json));
    Ok(Page { files, json })
}

/// What each case ran (the optimizer's best or one setting), the wall time, and the notes on
/// an interrupted comparison and on several HOTs.
fn how_it_ran(page: &mut HtmlReport, cases: &[(String, Scenario)], c: &Comparison) {
    let run = match c.mode {
        CompareMode::Optimize { budget } => format!("the optimizer's best setting for each case ({budget} reduced-time runs per case)"),
        CompareMode::At { full_run, .. } => format!("one HOT setting per case ({} run); values not given on the command line are each case's [hot]", if full_run { "full" } else { "reduced-time" }),
    };
    page.key_values(&[
        ("cases".into(), c.rows.len().to_string()),
        ("each case runs".into(), run),
        ("wall time".into(), format!("{:.1} s", c.wall_s)),
    ]);
    if c.termination.is_interrupted() {
        page.note("The comparison was interrupted: cases not run are missing, and an interrupted optimization shows its best so far.");
    }
    if several_tools(cases) {
        page.note(&format!(
            "Several HOTs: each candidate runs at every relative phase of the tools and DR is the phase mean (MODEL.md Section 15); left out: {}.",
            crate::optimize::phases::MUD_COUPLING_LEFT_OUT
        ));
    }
}

/// The side-by-side table, one sentence per case on where its tools sit against the buckled
/// intervals (in `units`), and what the columns mean.
fn side_by_side(page: &mut HtmlReport, c: &Comparison, units: UnitSystem) {
    page.heading(2, "Side by side");
    page.table(&HEADERS, &table_rows(c, units));
    page.list(
        &c.rows
            .iter()
            .filter_map(|r| {
                let sentences = tool_words::tool_sentences(r.tool_checks.as_ref()?, units);
                Some(format!("{}: {}.", r.name, sentences.join("; ")))
            })
            .collect::<Vec<_>>(),
    );
    page.paragraph("DR is the drag reduction rate 1 − D1/D0. Feasible: WOB fluctuation within the scenario's limit and no strongly coupled axial mode within the resonance margin. Hook loads are the dynamic model's top-element tension (no block weight): static while sliding, and the mean with the HOT running.");
}

/// What each candidate changes from the base case (the first), when there are candidates.
fn changes_from_base(page: &mut HtmlReport, cases: &[(String, Scenario)]) {
    if cases.len() < 2 {
        return;
    }
    page.heading(2, "What each candidate changes from the base case");
    page.paragraph(&format!(
        "The base case is {}. Every effective parameter that differs, from the resolved scenarios (sections are numbered from 0 at the bit, as in the scenario file; a top section whose length is \"rest\" absorbs length changes).",
        cases[0].0
    ));
    page.table(
        &["case", "where", "field", "base", "candidate"],
        &difference_rows(cases),
    );
}

/// Each case's pressure budget at its flow (flow-searched cases) and every tool checked:
/// buckling, resonance and each tool's pressure drop, all in `units` (the base case's).
fn each_case_tools(page: &mut HtmlReport, c: &Comparison, units: UnitSystem) {
    for r in &c.rows {
        if let (Some(h), Some(flow)) = (&r.hydraulics, &r.flow) {
            page.heading(
                2,
                &format!(
                    "{}: pressure budget ({}, {})",
                    r.name,
                    flow.tool,
                    super::quantity::flow_rate(flow.flow_rate_m3_s, units)
                ),
            );
            page.table(
                &["quantity", "value"],
                &super::hydraulics::summary_rows(h, units),
            );
            page.table(
                &super::hydraulics::CONSTRAINT_HEADERS,
                &super::hydraulics::constraint_rows(&h.constraints, units),
            );
        }
    }
    if c.rows.iter().all(|r| r.tool_checks.is_none()) {
        return;
    }
    page.heading(2, "Every tool of each case");
    for r in &c.rows {
        tool_words::tool_section(page, &r.name, r.tool_checks.as_ref(), units);
    }
}

/// Each case's string as it runs, its HOT(s) where the comparison puts them, one scale for all.
fn strings_section(page: &mut HtmlReport, cases: &[(String, Scenario)], c: &Comparison) {
    page.heading(2, "The strings");
    page.paragraph("Each case's string as it runs in the comparison, the HOT where the comparison puts it: on top the whole string from the bit (left) to the surface, below it the lower string magnified (one scale for all cases). Box widths are to scale with length, heights with OD; hover a box for its details.");
    let shown_m = strip_length_m(cases, c);
    for r in &c.rows {
        if let Some((_, s)) = cases.iter().find(|(n, _)| *n == r.name) {
            let title = format!("{}: the string from the bit", r.name);
            page.svg(
                &format!(
                    "{}: HOT at {} from the bit",
                    r.name,
                    super::optimize::placements_cell(&r.setting)
                ),
                &bha_strip_svg(
                    &title,
                    &string_as_run(s, &r.setting.placements_m()),
                    shown_m,
                    s.display_units,
                ),
            );
        }
    }
}

/// The bar charts per case: DR, placement, WOB fluctuation with its limit, hook loads and
/// propagation; lengths and forces in `units` (m and kN, or ft and klbf).
fn charts_section(
    page: &mut HtmlReport,
    cases: &[(String, Scenario)],
    c: &Comparison,
    units: UnitSystem,
) -> Result<(), ReportError> {
    let limit = cases.first().map(|(_, s)| s.optimize.wob_fluctuation_limit);
    let ((length_unit, per_m), (force_unit, per_n)) =
        (quantity::depth_axis(units), quantity::force_axis(units));
    let dr = chart(
        c,
        "Drag reduction",
        "DR (%)",
        &[("DR (%)".into(), &|r| 100.0 * r.metrics.drag_reduction)],
    );
    let placement_title = if matches!(c.mode, CompareMode::Optimize { .. }) {
        "Best HOT placement"
    } else {
        "HOT placement"
    };
    let placement = chart(
        c,
        placement_title,
        &format!("distance from bit to HOT ({length_unit})"),
        &[(format!("placement ({length_unit})"), &|r| {
            r.setting.placement_m * per_m
        })],
    );
    let mut wob = chart(
        c,
        "WOB fluctuation",
        "amplitude / set point",
        &[("WOB fluctuation ratio".into(), &|r| {
            r.metrics.wob_fluctuation_ratio
        })],
    );
    if let Some(l) = limit {
        wob.horizontal_markers
            .push(Marker::new(l, &format!("limit {l}")));
    }
    let hook = chart(
        c,
        "Hook load",
        &format!("hook load ({force_unit})"),
        &[
            (format!("static ({force_unit})"), &|r| {
                r.metrics.hook_load_static_n * per_n
            }),
            (format!("mean with HOT ({force_unit})"), &|r| {
                r.metrics.hook_load_mean_n * per_n
            }),
        ],
    );
    let propagation = chart(
        c,
        "Propagation of the vibration",
        &format!("length ({length_unit})"),
        &[(format!("propagation ({length_unit})"), &|r| {
            r.metrics.propagation_m * per_m
        })],
    );
    page.heading(2, "Charts");
    page.svg("Drag reduction per case", &dr.to_svg()?);
    page.svg(
        &format!("{placement_title} per case (distance from the bit to the tool's lower end)"),
        &placement.to_svg()?,
    );
    page.svg(
        "WOB fluctuation ratio per case, with the limit",
        &wob.to_svg()?,
    );
    page.svg(
        "Hook load per case: static and mean with the HOT",
        &hook.to_svg()?,
    );
    page.svg(
        "Propagation length of the vibration per case",
        &propagation.to_svg()?,
    );
    Ok(())
}

/// The cases: file, description and string, and each one's provenance.
fn cases_section(page: &mut HtmlReport, cases: &[(String, Scenario)]) {
    page.heading(2, "Cases");
    let rows: Vec<Vec<String>> = cases
        .iter()
        .map(|(n, s)| {
            vec![
                n.clone(),
                s.file
                    .as_ref()
                    .map_or_else(String::new, |p| p.display().to_string()),
                s.description.clone(),
                string_summary(s),
            ]
        })
        .collect();
    page.table(
        &["case", "file", "description", "string from the bit upward"],
        &rows,
    );
    for (n, s) in cases {
        page.paragraph(&format!("{n}: {}", provenance::provenance_line(s)));
    }
}
