//! The placement report of `hotadvisor optimize`: `index.html` (self-contained, SVGs
//! inline; the advice first, the detail behind collapsed blocks) and `optimize.json`, in the
//! scenario's units (`units`, or `--units`).
//!
//! - [`tables`]: the recommendations, what the extra tools buy, each relative phase (page and
//!   console).
//! - `charts`: the DR map, DR against frequency, the convergence.
//! - [`several`]: the several-tools section (MODEL.md Section 15), shared with the plan page.
//! - [`json`]: `optimize.json`.
//! - this file: the page, section by section.

mod charts;
pub mod json;
pub mod several;
pub mod tables;

pub use json::{optimize_json, several_tools_json};
pub use several::{diagnostic_paragraph, several_tools_intro};
pub use tables::{
    buckling_details, phase_rows, placements_cell, placements_in, recommendation_rows,
    versus_single_rows, PHASE_HEADERS, RECOMMENDATION_HEADERS, VERSUS_SINGLE_HEADERS,
};

use super::simulate::{amplitude_chart, friction_chart, time_chart};
use super::wording;
use super::Page;
use crate::optimize::{OptimizeResult, Recommendation};
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::pages::quantity::{self, Kind};
use crate::report::{HtmlReport, ReportError};
use crate::scenario::Scenario;
use tables::pct;

/// The search box as searched: the free (Fa, f) box with the placement, or the placement
/// alone where Fa and f follow from a flow or a tool curve.
fn search_box_text(scenario: &Scenario, r: &OptimizeResult) -> String {
    let o = &scenario.optimize;
    let units = scenario.display_units;
    let range = |(lo, hi): (f64, f64), kind| {
        let s = quantity::shown(kind, units);
        format!("{:.0}–{:.0} {}", lo * s.per_si, hi * s.per_si, s.unit)
    };
    let placement = format!(
        "placement {} from the bit",
        range(o.placement_m, Kind::Depth)
    );
    if r.search_box.starts_with("free") {
        format!(
            "force amplitude {}, frequency {}–{} Hz, {placement}",
            range(o.amplitude_n, Kind::Force),
            o.frequency_hz.0,
            o.frequency_hz.1,
        )
    } else if let Some(flows) = searched_flows(scenario, r) {
        format!("flow rate {flows}, {placement}; the force amplitude and frequency follow from the flow")
    } else {
        format!("{placement}; {}", r.search_box)
    }
}

/// The flow rates a flow search ran over, each catalogue tool's operating window, e.g.
/// `22.0 L/s (349 gpm) to 25.3 L/s (401 gpm) with agitator 4.75 in` (`None` for another
/// search box).
fn searched_flows(scenario: &Scenario, r: &OptimizeResult) -> Option<String> {
    if !r.search_box.starts_with("flow") {
        return None;
    }
    let windows = crate::analysis::hydraulics::tool_windows(scenario).ok()??;
    let units = scenario.display_units;
    let flow = |q| quantity::flow_rate(q, units);
    let each: Vec<String> = windows
        .iter()
        .map(|w| {
            format!(
                "{} to {} with {}",
                flow(w.window.q_min_m3_s),
                flow(w.window.q_max_m3_s),
                w.tool.name
            )
        })
        .collect();
    Some(each.join(", or "))
}

/// All files of the placement report (`index.html`, `optimize.json`).
pub fn optimize_page(
    scenario: &Scenario,
    r: &OptimizeResult,
    coupling_threshold: f64,
) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    let title = format!("HOT placement report: {}", scenario.name);
    let mut page = HtmlReport::for_job(&title, &scenario.name, &crate::time::today_utc());
    page.first_screen(
        "The advice",
        &super::first_screen::optimize_advice(scenario, r, scenario.display_units),
    );
    search_details(&mut page, scenario, r, coupling_threshold);
    if r.termination.is_interrupted() {
        page.note("The optimization was interrupted: these are the best results found so far.");
    }
    recommendations_section(&mut page, scenario, r);
    several::several_tools_section(&mut page, scenario, r);
    hydraulics_sections(&mut page, scenario, &r.recommendations);
    rejections_section(&mut page, r);
    if let Some(best) = r.recommendations.first() {
        dr_map_section(&mut page, scenario, r, best)?;
        if !r.dr_vs_frequency.is_empty() {
            page.heading(2, "Frequency and the string's axial modes");
            page.svg(
                "DR against frequency; vertical lines are modes that couple the HOT to the bit",
                &charts::frequency_chart(r, coupling_threshold).to_svg()?,
            );
        }
        best_run_section(&mut page, scenario, r)?;
        sensitivity_section(&mut page, r, best);
    }
    super::unknowns::optimize_section(&mut page, r)?;
    page.details("Optimizer convergence");
    page.svg(
        "Best feasible DR against evaluations",
        &charts::convergence_chart(r).to_svg()?,
    );
    page.end_details();
    page.paragraph(&provenance::provenance_line(scenario));
    files.add("index.html", page.to_html().into_bytes());
    let json = optimize_json(scenario, r);
    files.add("optimize.json", super::json_bytes(&json));
    Ok(Page { files, json })
}

/// How the search was made, collapsed: the scheme, the bit, the depth, the WOB and ROP, the
/// search box, the constraints, the evaluations and the notes.
fn search_details(
    page: &mut HtmlReport,
    scenario: &Scenario,
    r: &OptimizeResult,
    coupling_threshold: f64,
) {
    let units = scenario.display_units;
    page.details("How the search was made");
    if !scenario.description.is_empty() {
        page.paragraph(&format!("Scenario: {}", scenario.description));
    }
    page.key_values(&[
        (
            "friction scheme".into(),
            r.spec.friction.scheme.name().into(),
        ),
        (
            "bit model".into(),
            format!("{:?}", r.spec.bit).to_lowercase(),
        ),
        (
            "bit depth".into(),
            format!(
                "{} MD",
                quantity::length(scenario.operation.bit_md_m, units)
            ),
        ),
        (
            "WOB set point, ROP".into(),
            format!(
                "{}, {}",
                quantity::force(scenario.operation.wob_n, units),
                quantity::both(scenario.operation.rop_m_per_s, Kind::Rop, units)
            ),
        ),
        ("search box".into(), search_box_text(scenario, r)),
        (
            "constraints".into(),
            format!(
                "WOB fluctuation ≤ {}, no strongly coupled mode within ±{:.0} % (coupling ≥ {})",
                scenario.optimize.wob_fluctuation_limit,
                100.0 * scenario.optimize.resonance_margin,
                coupling_threshold
            ),
        ),
        (
            "evaluations".into(),
            format!(
                "{} search + {} re-evaluations, reduced runs of {:.0} s ({:.1} s wall)",
                r.evaluations,
                r.total_evaluations - r.evaluations,
                r.spec.duration_s,
                r.wall_s
            ),
        ),
    ]);
    page.paragraph(&format!("Search: {}.", r.search_box));
    for n in &r.notes {
        page.note(n);
    }
    page.end_details();
}

/// The recommendations table, the buckling sentence of each and what DR means.
fn recommendations_section(page: &mut HtmlReport, scenario: &Scenario, r: &OptimizeResult) {
    if super::table_section(
        page,
        "Recommendations",
        &RECOMMENDATION_HEADERS,
        &recommendation_rows(&r.recommendations, scenario.display_units),
        "No feasible setting was found in the search box: widen the box or relax the constraints.",
    ) {
        page.list(&buckling_details(
            &r.recommendations,
            scenario.display_units,
        ));
        page.paragraph("DR is the drag reduction rate 1 − D1/D0 of a reduced-time run. The DR range re-evaluates each recommendation over what the model does not know: the Dahl pre-sliding distance δ0, the excitation mode (external force or pressure pair) and, for dr+empirical, the reading of the lab table.");
        crate::pages::tool_words::tool_section(
            page,
            "Recommendation 1",
            r.recommendations[0].tool_checks.as_ref(),
            scenario.display_units,
        );
    }
}

/// Each flow-searched recommendation's pressure budget and constraints (MODEL.md Section
/// 14), each behind its own collapsed block.
fn hydraulics_sections(
    page: &mut HtmlReport,
    scenario: &Scenario,
    recommendations: &[Recommendation],
) {
    let units = scenario.display_units;
    for rec in recommendations {
        let (Some(analysis), Some(flow)) = (&rec.hydraulics, &rec.candidate.flow) else {
            continue;
        };
        page.details(&format!(
            "Recommendation {}: pressure budget ({}, {})",
            rec.rank,
            flow.tool,
            quantity::flow_rate(flow.flow_rate_m3_s, units)
        ));
        page.table(
            &["quantity", "value"],
            &super::hydraulics::summary_rows(analysis, units),
        );
        super::hydraulics::budget_tables(page, analysis, units);
        page.end_details();
    }
}

/// The candidates rejected, by reason.
fn rejections_section(page: &mut HtmlReport, r: &OptimizeResult) {
    if r.rejections.is_empty() {
        return;
    }
    page.heading(2, "Rejected candidates");
    page.table(
        &["reason", "candidates"],
        &r.rejections
            .iter()
            .map(|(k, n)| vec![k.to_string(), n.to_string()])
            .collect::<Vec<_>>(),
    );
}

/// The DR map over the search box at the best frequency, and resolved near the best point.
fn dr_map_section(
    page: &mut HtmlReport,
    scenario: &Scenario,
    r: &OptimizeResult,
    best: &Recommendation,
) -> Result<(), ReportError> {
    let Some(map) = &r.dr_map else {
        return Ok(());
    };
    let units = scenario.display_units;
    let f = best.candidate.setting.frequency_hz;
    page.heading(2, "Drag reduction map");
    let whole = charts::dr_map_chart(
        map,
        &format!("Drag reduction over the search box at {f:.2} Hz (grey: infeasible)"),
        best,
        units,
    );
    page.svg(
        "DR over placement × amplitude at the best frequency; the best's own placement and amplitude are a column and a row of the grid, so the marked cell is the best itself",
        &whole.to_svg()?,
    );
    if let Some(near) = &r.dr_map_near_best {
        let near = charts::dr_map_chart(
            near,
            &format!("Drag reduction near the best point at {f:.2} Hz (grey: infeasible)"),
            best,
            units,
        );
        page.svg(
            "The same map resolved around the best point (half a grid step either side): the feasible island between the string's axial modes",
            &near.to_svg()?,
        );
    }
    Ok(())
}

/// The best candidate's full run, collapsed: the vibration amplitude, the friction, the hook
/// load and WOB against time, and the run's warnings.
fn best_run_section(
    page: &mut HtmlReport,
    scenario: &Scenario,
    r: &OptimizeResult,
) -> Result<(), ReportError> {
    let Some(run) = &r.best_run else {
        return Ok(());
    };
    page.details("The best candidate's run: vibration, friction, hook load and WOB");
    page.svg(
        "Vibration velocity amplitude along the string",
        &amplitude_chart(scenario, run).to_svg()?,
    );
    page.svg(
        "Mean friction per node with and without the HOT",
        &friction_chart(scenario, run).to_svg()?,
    );
    if let Some(chart) = time_chart(scenario, run) {
        page.svg("Hook load and WOB against time", &chart.to_svg()?);
    }
    for w in &run.warnings {
        page.note(w);
    }
    page.end_details();
    Ok(())
}

/// The DR change a step of each variable makes around the best point, and the best under
/// the model's unknowns.
fn sensitivity_section(page: &mut HtmlReport, r: &OptimizeResult, best: &Recommendation) {
    if !r.sensitivity.is_empty() {
        page.heading(2, "Sensitivity around the best point");
        let rows: Vec<Vec<String>> = r
            .sensitivity
            .iter()
            .map(|s| {
                let (variable, step) = wording::sensitivity_step(s.variable, s.step);
                vec![
                    variable,
                    step,
                    format!("{:+.2} pp", 100.0 * s.drag_reduction_change.0),
                    format!("{:+.2} pp", 100.0 * s.drag_reduction_change.1),
                ]
            })
            .collect();
        page.table(
            &[
                "variable",
                "step",
                "DR change, step down",
                "DR change, step up",
            ],
            &rows,
        );
    }
    if let Some(u) = &best.uncertainty {
        page.heading(2, "The best recommendation under the model's unknowns");
        page.table(
            &["variant", "DR"],
            &u.variants
                .iter()
                .map(|(l, v)| vec![l.to_string(), pct(*v)])
                .collect::<Vec<_>>(),
        );
    }
}
