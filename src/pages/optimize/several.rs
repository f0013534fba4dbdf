//! The several-tools parts of the placement report (MODEL.md Section 15): the intro (phases
//! run, objective, what is left out), what the extra tools buy, the string with the tools,
//! the best's phases and the diagnostic; the plan page shares the intro and the diagnostic.

use super::tables::{
    pct, phase_rows, placements_in, versus_single_rows, PHASE_HEADERS, VERSUS_SINGLE_HEADERS,
};
use crate::optimize::versus_single::{Diagnostic, SeveralTools};
use crate::optimize::OptimizeResult;
use crate::report::HtmlReport;
use crate::scenario::Scenario;

/// The heading and note a page's several-tools section opens with (MODEL.md Section 15):
/// the phases run (`where_run`, e.g. ` at every depth`), the objective and what is left out.
pub fn several_tools_intro(page: &mut HtmlReport, several: &SeveralTools, where_run: &str) {
    page.heading(
        2,
        &format!(
            "{} tools: relative phase and what the extra tools buy",
            several.tools
        ),
    );
    page.note(&format!(
        "Each candidate is run at {} relative phases of the tools{where_run}; DR is their {} ({}). Every constraint holds at every phase. Left out: {}.",
        several.phase_set_rad.len(),
        several.objective.name(),
        if several.objective == crate::scenario::PhaseObjective::Mean {
            "what tools whose phase drifts give over time"
        } else {
            "the worst phase"
        },
        several.left_out
    ));
}

/// The diagnostic's sentence (MODEL.md Section 15), `at` where it was run (e.g. ` at TD`).
pub fn diagnostic_paragraph(page: &mut HtmlReport, d: &Diagnostic, at: &str) {
    page.paragraph(&format!(
        "Diagnostic{at} (not optimised): with tool 2 running {:.0} % faster, so the phase drifts through the run, DR is {} against the phase mean {}.",
        100.0 * (d.frequency_ratio - 1.0),
        pct(d.drag_reduction),
        pct(d.drag_reduction_phase_mean)
    ));
}

/// The several-tools section of the page: what is left out, what the tools buy, the best's
/// phases and the diagnostic (MODEL.md Section 15).
pub(super) fn several_tools_section(
    page: &mut HtmlReport,
    scenario: &Scenario,
    r: &OptimizeResult,
) {
    let Some(several) = &r.several else {
        return;
    };
    let units = scenario.display_units;
    several_tools_intro(page, several, "");
    let rows = versus_single_rows(&r.recommendations, units);
    if !rows.is_empty() {
        page.table(&VERSUS_SINGLE_HEADERS, &rows);
    }
    if let Some(best) = r.recommendations.first() {
        let placements = best.candidate.setting.placements_m();
        let sections = crate::pages::bha_strip::string_as_run(scenario, &placements);
        let top = placements.iter().copied().fold(0.0, f64::max);
        page.svg(
            &format!(
                "The string with the tools at {} from the bit",
                placements_in(&best.candidate.setting, units)
            ),
            &crate::pages::bha_strip_svg(
                "The string from the bit, each HOT where the best recommendation runs it",
                &sections,
                1.5 * top + 50.0,
                units,
            ),
        );
        page.heading(3, "The best recommendation at each relative phase");
        page.table(&PHASE_HEADERS, &phase_rows(&best.candidate.phases, units));
    }
    if let Some(d) = &several.diagnostic {
        diagnostic_paragraph(page, d, "");
    }
}
