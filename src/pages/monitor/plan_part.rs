//! The monitor page's plan parts: the plan update for the rest of the section (slide limits,
//! H_min, the HOT recommendation), the re-planned placement and whether it moved, and the
//! tool's effect learned from the slides, in the display units ([`Shown`]).

use super::words::{factor_applies_to, factor_basis, Shown};
use crate::monitor::{Monitor, PlanUpdate, Quantities};
use crate::report::HtmlReport;

/// The tool's effect learned from the slides (MODEL.md 16.1), with a HOT in the string.
pub fn learning_part(page: &mut HtmlReport, m: &Monitor) {
    if let Some(learning) = &m.hot_learning {
        page.heading(2, "The tool's effect learned from the slides");
        page.note(&learning.describe());
    }
}

/// A slide limit: the depth, or beyond TD.
fn limit_text(limit_md_m: Option<f64>, q: &Shown) -> String {
    limit_md_m.map_or("beyond TD".into(), |d| q.depth(d))
}

/// The latest plan update with its re-planned placement and whether it moved.
pub fn plan_update_part(page: &mut HtmlReport, m: &Monitor, q: &Shown) {
    page.heading(2, "Plan update (rest of the section)");
    let Some(p) = m.plan_updates.last() else {
        page.note("no friction-factor reading yet");
        return;
    };
    let scenario = m.scenario();
    let mut rows = vec![(
        "measured factor".to_string(),
        format!(
            "{:.3} ({} trend, applied to the {} factor)",
            p.friction_factor,
            factor_basis(p.basis),
            factor_applies_to(p.applies_to)
        ),
    )];
    if p.depths_m.is_empty() {
        rows.push((
            "rest of the section".into(),
            p.note_in(scenario, q).unwrap_or_else(|| "none".into()),
        ));
    } else {
        rows.extend([
            (
                "slide limit without HOT".into(),
                limit_text(p.slide_limit_md_without_hot, q),
            ),
            (
                "slide limit with the HOT".into(),
                if p.sliding_hook_load_with_hot_n.is_empty() {
                    "no HOT in the string".into()
                } else {
                    limit_text(p.slide_limit_md_with_hot, q)
                },
            ),
            (q.key("H_min"), q.force(p.h_min_n)),
        ]);
    }
    rows.extend(advice_rows(m, p, q));
    if !p.depths_m.is_empty() {
        rows.push((
            "HOT recommendation".into(),
            p.hot_recommendation_in(scenario, q),
        ));
        rows.push((
            "note".into(),
            p.note_in(scenario, q).unwrap_or_else(|| "-".into()),
        ));
    }
    page.key_values(&rows);
}

/// The re-plan of the latest update (issue 33 item 4): the tool's effect it used, its advice
/// (or, when it made none, the latest earlier one, with where it was made) and whether it
/// moved against the pre-job plan and the previous stand.
fn advice_rows(m: &Monitor, p: &PlanUpdate, q: &Shown) -> Vec<(String, String)> {
    let scenario = m.scenario();
    let earlier = m
        .plan_updates
        .iter()
        .rev()
        .find_map(|u| u.advice.as_ref().map(|a| (u, a)));
    let placement = match (&p.advice, earlier) {
        (Some(a), _) => format!(
            "{}, worst-case DR {:.1} % over the remaining depths",
            a.describe_in(q),
            100.0 * a.worst_drag_reduction
        ),
        (None, Some((u, a))) => format!(
            "{} (re-planned at {}; none now: {})",
            a.describe_in(q),
            q.depth(u.bit_md_m),
            p.advice_note_in(scenario, q).as_deref().unwrap_or("-")
        ),
        (None, None) => p.advice_note_in(scenario, q).unwrap_or_else(|| "-".into()),
    };
    let moved = match earlier {
        Some((u, now)) if !u.moves.is_empty() => (u.moves.iter())
            .map(|mv| mv.text_in(now, q))
            .chain(u.held_note_in(q))
            .collect::<Vec<_>>()
            .join("; "),
        _ => "the first advice (no pre-job plan given)".to_string(),
    };
    vec![
        ("tool's effect used".into(), p.hot_effect.describe()),
        ("re-planned placement".into(), placement),
        ("moved?".into(), moved),
    ]
}
