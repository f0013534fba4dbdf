//! The monitor page's live tables: the current state, the alarms and the latest readings,
//! every quantity in the display units with the other system beside (`pages::quantity`),
//! every state, kind and operation in words ([`super::words`]).

use super::words::{alarm_kind, factor_basis, operation, rig_state, Shown};
use crate::monitor::{reading_value, Monitor, Quantities, Reading, SlideDrag};
use crate::pages::plain_text::key_in_words;
use crate::pages::quantity;
use crate::report::HtmlReport;
use crate::time::format_iso8601;

/// The current state and the samples dropped.
pub fn current_state(page: &mut HtmlReport, m: &Monitor, q: &Shown) {
    page.heading(2, "Current state");
    match m.current() {
        Some(s) => page.key_values(&[
            (
                "state".into(),
                rig_state(s.state).to_string()
                    + s.missing
                        .map(|c| format!(" (missing curve: {})", key_in_words(c)))
                        .unwrap_or_default()
                        .as_str(),
            ),
            ("since".into(), format_iso8601(s.start_s)),
            (
                "bit depth (MD)".into(),
                quantity::length(s.bit_md_to_m, q.0),
            ),
            ("pumps".into(), if s.pumps_on { "on" } else { "off" }.into()),
            ("rows".into(), m.log.len().to_string()),
        ]),
        None => page.note("no rows yet"),
    }
    for line in crate::monitor::describe_dropped(&m.dropped, q) {
        page.note(&format!(
            "{line} (MODEL.md 16.1: no reading is taken from such samples)."
        ));
    }
}

/// The latest alarms, newest first.
pub fn alarms_part(page: &mut HtmlReport, m: &Monitor, q: &Shown) {
    page.heading(2, "Alarms");
    let rows: Vec<Vec<String>> = m
        .alarms
        .iter()
        .rev()
        .take(50)
        .map(|a| {
            vec![
                format_iso8601(a.time_s),
                quantity::length(a.bit_md_m, q.0),
                alarm_kind(a.kind).into(),
                a.reason_in(q),
            ]
        })
        .collect();
    if rows.is_empty() {
        page.note("none");
    } else {
        page.table(&["time (UTC)", "bit depth (MD)", "kind", "reason"], &rows);
    }
}

/// The latest readings, newest first.
pub fn latest_readings(page: &mut HtmlReport, m: &Monitor, q: &Shown) {
    page.heading(2, "Latest readings");
    page.note("A slide gives no friction factor (the bit's WOB is not known at surface); with the surface WOB it gives its drag against the model, with and without the HOT.");
    page.note(&pumps_on_note(m));
    let rows: Vec<Vec<String>> = m
        .readings
        .iter()
        .rev()
        .take(30)
        .map(|r| {
            vec![
                format_iso8601(r.raw.time_s),
                quantity::length(r.raw.bit_md_m, q.0),
                operation(r.raw.operation).into(),
                reading_value(q, r.raw.operation, r.raw.value),
                r.raw.samples.to_string(),
                pumps_text(r, q),
                r.friction_factor.map_or("-".into(), |f| format!("{f:.3}")),
                match (&r.slide_drag, &r.no_factor) {
                    (Some(d), _) => slide_drag_text(d, q),
                    (None, Some(why)) => why.describe(q),
                    (None, None) => String::new(),
                },
            ]
        })
        .collect();
    page.table(
        &[
            "time (UTC)",
            "bit depth (MD)",
            "operation",
            "value",
            "samples",
            "pumps (correction added)",
            "friction factor",
            "reason, or the slide drag",
        ],
        &rows,
    );
}

/// What the page says of the pumps-on hook loads (MODEL.md 16.1): corrected by the
/// scenario's circulating system, or, without one, flagged and uncorrected.
fn pumps_on_note(m: &Monitor) -> String {
    if m.scenario().hydraulics.is_some() {
        "Pumps-on pick-up, slack-off and free-rotating weights are corrected by the circulating system (MODEL.md 16.1): the bit's jet impact, the annulus's frictional pressure on the string and the annular flow's wall shear lift the string; that force is added to the reading before its factor is found, and the model and band are shown pumps on.".into()
    } else {
        "Pumps-on readings are not corrected: the scenario has no circulating system (MODEL.md Section 14: [fluid] rheology, [bit] nozzles). They are flagged pumps on, and the trend prefers pumps-off readings in its window.".into()
    }
}

/// The pumps column: off, on with the hydraulic correction added (MODEL.md 16.1), or on and
/// uncorrected.
fn pumps_text(r: &Reading, q: &Shown) -> String {
    match (r.raw.pumps_on, r.pumps_on_correction) {
        (false, _) => "off".into(),
        (true, Some(c)) => format!(
            "on, +{} (jet {}, annulus pressure {}, shear {})",
            q.force(c.total_n),
            q.force(c.jet_impact_n),
            q.force(c.annulus_pressure_n),
            q.force(c.annulus_shear_n)
        ),
        (true, None) if r.pumps_on_note.is_some() => "on, uncorrected".into(),
        (true, None) => "on".into(),
    }
}

/// A slide reading's drag against the model (MODEL.md Section 16), for the readings table.
fn slide_drag_text(d: &SlideDrag, q: &Shown) -> String {
    let model = match (d.model_with_hot_n, d.drag_reduction) {
        (Some(with), Some(dr)) => format!(
            "model {} without the HOT, {} with it (DR {:.0} %)",
            q.force(d.model_without_hot_n),
            q.force(with),
            100.0 * dr
        ),
        _ => format!(
            "model {}; {}",
            q.force(d.model_without_hot_n),
            d.note.as_deref().unwrap_or("no model with the HOT")
        ),
    };
    format!(
        "slide drag {} at the surface WOB; {model}; sliding factor {:.2} ({})",
        q.force(d.measured_n),
        d.sliding_factor,
        factor_basis(d.sliding_factor_basis)
    )
}
