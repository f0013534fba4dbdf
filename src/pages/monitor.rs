//! The report of `hotadvisor monitor` (MODEL.md Section 16): `monitor.html` and
//! `monitor.json`. The page shows the current state, the plan update (slide limit and HOT
//! recommendation for the rest of the section), the alarms, the roadmap with the readings
//! coloured by operation, the friction-factor trend with its smoothed line, and the rig
//! states as a band against time.

use super::Page;
use crate::monitor::json::monitor_json;
use crate::monitor::{ModelAt, Monitor, Operation, RigState, SlideDrag, TREND_OPERATIONS};
use crate::output::OutputSet;
use crate::pages::{job_page, provenance};
use crate::report::{html_escape, LineChart, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::time::format_iso8601;
use crate::units::format_force;

/// Colours of the state band, one per [`RigState::ALL`].
const STATE_COLOURS: [&str; 11] = [
    "#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#1f78b4", "#a6761d", "#e6ab02",
    "#bbbbbb", "#444444", "#ff0000",
];

/// The series colour of `op` on every chart of the page (its place in [`Operation::ALL`]):
/// pick-up, slack-off, free-rotating, off-bottom torque and slide each keep one colour.
fn colour(op: Operation) -> usize {
    Operation::ALL.iter().position(|&o| o == op).unwrap_or(0)
}

/// The rig states against time as a band of coloured intervals with a legend (SVG).
pub fn state_band_svg(m: &Monitor) -> String {
    let (w, h, band) = (900.0, 120.0, 40.0);
    let mut intervals: Vec<_> = m.intervals.iter().collect();
    if let Some(open) = m.open_interval() {
        intervals.push(open);
    }
    let (t0, t1) = match (intervals.first(), intervals.last()) {
        (Some(a), Some(b)) if b.end_s > a.start_s => (a.start_s, b.end_s),
        _ => (0.0, 1.0),
    };
    let x = |t: f64| 10.0 + (w - 20.0) * (t - t0) / (t1 - t0);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\"><desc>Rig states against time</desc>"
    );
    for s in &intervals {
        let k = RigState::ALL
            .iter()
            .position(|&r| r == s.state)
            .unwrap_or(10);
        let width = (x(s.end_s) - x(s.start_s)).max(0.5);
        svg.push_str(&format!(
            "<rect x=\"{:.2}\" y=\"10\" width=\"{width:.2}\" height=\"{band}\" fill=\"{}\"><title>{} {} to {}</title></rect>",
            x(s.start_s),
            STATE_COLOURS[k],
            s.state.name(),
            format_iso8601(s.start_s),
            format_iso8601(s.end_s)
        ));
    }
    svg.push_str(&format!(
        "<text x=\"10\" y=\"64\" font-size=\"11\" font-family=\"sans-serif\">{}</text><text x=\"{}\" y=\"64\" font-size=\"11\" font-family=\"sans-serif\" text-anchor=\"end\">{}</text>",
        format_iso8601(t0),
        w - 10.0,
        format_iso8601(t1)
    ));
    for (k, state) in RigState::ALL.iter().enumerate() {
        let (lx, ly) = (10.0 + (k % 6) as f64 * 148.0, 82.0 + (k / 6) as f64 * 18.0);
        svg.push_str(&format!(
            "<rect x=\"{lx}\" y=\"{ly}\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{}\" y=\"{}\" font-size=\"11\" font-family=\"sans-serif\">{}</text>",
            STATE_COLOURS[k],
            lx + 16.0,
            ly + 10.0,
            state.name()
        ));
    }
    svg.push_str("</svg>");
    svg
}

/// The roadmap over the logged depths: pick-up and slack-off at the planned factor and at the
/// band's ends, with every hook-load reading as points coloured by operation (kN).
pub fn roadmap_chart(scenario: &Scenario, m: &Monitor) -> LineChart {
    let mut chart = LineChart::new(
        "Roadmap: hook load against bit depth, readings by operation",
        "Bit depth (m MD)",
        "Hook load (kN)",
    );
    // Every reading the scenario's string reaches is drawn from the first one on, with a
    // factor or not (one made with another string too); the model's lines span their depths,
    // at least a stand around a single one.
    let modelled: Vec<_> = m
        .readings
        .iter()
        .filter(|r| r.buoyed_weight_n.is_some())
        .collect();
    let (lo, hi) = modelled
        .iter()
        .map(|r| r.raw.bit_md_m)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| {
            (a.min(d), b.max(d))
        });
    let pad = (0.5 * (m.options.stand_length_m - (hi - lo))).max(0.0);
    let (lo, hi) = ((lo - pad).max(0.0), hi + pad);
    if lo < hi {
        let grid: Vec<f64> = (0..=20).map(|k| lo + (hi - lo) * k as f64 / 20.0).collect();
        let models: Vec<Option<ModelAt>> =
            grid.iter().map(|&d| ModelAt::new(scenario, d)).collect();
        let band = m.options.band_half_width;
        for op in [Operation::PickUp, Operation::SlackOff] {
            // One legend entry per operation; the band's lines in its colour, each μ at its
            // end, as a drag chart reads.
            for (offset, style) in [
                (0.0, SeriesStyle::Line),
                (-band, SeriesStyle::Dashed),
                (band, SeriesStyle::Dashed),
            ] {
                let points: Vec<(f64, f64)> = grid
                    .iter()
                    .zip(&models)
                    .filter_map(|(&d, at)| {
                        let at = at.as_ref()?;
                        let mu = (at.planned_factor(op) + offset).max(0.0);
                        Some((d, at.value(op, mu, 0.0) / 1e3))
                    })
                    .collect();
                let mu = models
                    .iter()
                    .flatten()
                    .next()
                    .map_or(0.0, |a| (a.planned_factor(op) + offset).max(0.0));
                let line = Series::new(
                    &format!(
                        "{} model μ={mu:.2} (dashed: the alarm band)",
                        op.name().replace('_', "-")
                    ),
                    points,
                    style,
                )
                .coloured_as(colour(op))
                .labelled_at_end(&format!("{mu:.2}"));
                chart.series.push(match style {
                    SeriesStyle::Line => line,
                    _ => line.unlisted(),
                });
            }
        }
    }
    for op in [
        Operation::PickUp,
        Operation::SlackOff,
        Operation::FreeRotating,
        Operation::Slide,
    ] {
        let points: Vec<(f64, f64)> = modelled
            .iter()
            .filter(|r| r.raw.operation == op)
            .map(|r| (r.raw.bit_md_m, r.raw.value / 1e3))
            .collect();
        if !points.is_empty() {
            chart.series.push(
                Series::new(
                    &format!("{} readings", op.name().replace('_', "-")),
                    points,
                    SeriesStyle::Points,
                )
                .coloured_as(colour(op)),
            );
        }
    }
    chart
}

/// The friction factor of each reading against depth per operation, with the smoothed line.
pub fn trend_chart(m: &Monitor) -> LineChart {
    let mut chart = LineChart::new(
        "Friction factor per reading and its smoothed trend",
        "Bit depth (m MD)",
        "Friction factor",
    );
    for op in TREND_OPERATIONS {
        // Drawn in depth order (MODEL.md 16.1), so a trip's line follows the hole.
        let points = m.trend.line(op);
        if points.is_empty() {
            continue;
        }
        let name = op.name().replace('_', "-");
        chart.series.push(
            Series::new(
                &format!("{name} readings"),
                points
                    .iter()
                    .map(|p| (p.bit_md_m, p.friction_factor))
                    .collect(),
                SeriesStyle::Points,
            )
            .coloured_as(colour(op)),
        );
        chart.series.push(
            Series::line(
                &format!("{name} smoothed"),
                points.iter().map(|p| (p.bit_md_m, p.smoothed)).collect(),
            )
            .coloured_as(colour(op)),
        );
    }
    chart
}

fn opt_text(v: Option<f64>, f: impl Fn(f64) -> String) -> String {
    v.map_or("-".into(), f)
}

/// The page body that changes as the log grows (the live page swaps it in).
pub fn live_html(scenario: &Scenario, m: &Monitor) -> String {
    let mut page = crate::report::HtmlReport::new("live");
    current_state(&mut page, m);
    plan_update_part(&mut page, m);
    learning_part(&mut page, m);
    alarms_part(&mut page, m);
    page.heading(2, "Charts");
    let svg = |c: LineChart| {
        c.to_svg()
            .unwrap_or_else(|e| format!("<p>{}</p>", html_escape(&e.to_string())))
    };
    page.svg(
        "Roadmap with the readings coloured by operation",
        &svg(roadmap_chart(scenario, m)),
    );
    page.svg("Friction-factor trend", &svg(trend_chart(m)));
    page.svg("Rig states against time", &state_band_svg(m));
    latest_readings(&mut page, m);
    // The row count the page's header shows, carried with every live part.
    format!(
        "<span hidden=\"hidden\" data-rows=\"{}\"></span>{}",
        m.log.len(),
        page.blocks_html()
    )
}

/// The current state and the samples dropped.
fn current_state(page: &mut crate::report::HtmlReport, m: &Monitor) {
    page.heading(2, "Current state");
    match m.current() {
        Some(s) => page.key_values(&[
            (
                "state".into(),
                s.state.name().to_string()
                    + s.missing
                        .map(|c| format!(" (missing curve: {c})"))
                        .unwrap_or_default()
                        .as_str(),
            ),
            ("since".into(), format_iso8601(s.start_s)),
            ("bit depth".into(), format!("{:.1} m", s.bit_md_to_m)),
            ("pumps".into(), if s.pumps_on { "on" } else { "off" }.into()),
            ("rows".into(), m.log.len().to_string()),
        ]),
        None => page.note("no rows yet"),
    }
    for line in crate::monitor::describe_dropped(&m.dropped) {
        page.note(&format!(
            "{line} (MODEL.md 16.1: no reading is taken from such samples)."
        ));
    }
}

/// The tool's effect learned from the slides (MODEL.md 16.1), with a HOT in the string.
fn learning_part(page: &mut crate::report::HtmlReport, m: &Monitor) {
    if let Some(learning) = &m.hot_learning {
        page.heading(2, "The tool's effect learned from the slides");
        page.note(&learning.describe());
    }
}

/// The latest plan update with its re-planned placement and whether it moved.
fn plan_update_part(page: &mut crate::report::HtmlReport, m: &Monitor) {
    page.heading(2, "Plan update (rest of the section)");
    let Some(p) = m.plan_updates.last() else {
        page.note("no friction-factor reading yet");
        return;
    };
    let mut rows = vec![(
        "measured factor".to_string(),
        format!(
            "{:.3} ({} trend, applied to the {} factor)",
            p.friction_factor, p.basis, p.applies_to
        ),
    )];
    if p.depths_m.is_empty() {
        rows.push((
            "rest of the section".into(),
            p.note.clone().unwrap_or_else(|| "none".into()),
        ));
    } else {
        rows.extend([
            (
                "slide limit without HOT".into(),
                opt_text(p.slide_limit_md_without_hot, |d| format!("{d:.1} m MD"))
                    .replace('-', "beyond TD"),
            ),
            (
                "slide limit with the HOT".into(),
                if p.sliding_hook_load_with_hot_n.is_empty() {
                    "no HOT in the string".into()
                } else {
                    opt_text(p.slide_limit_md_with_hot, |d| format!("{d:.1} m MD"))
                        .replace('-', "beyond TD")
                },
            ),
            ("H_min".into(), format_force(p.h_min_n)),
        ]);
    }
    rows.extend(advice_rows(m, p));
    if !p.depths_m.is_empty() {
        rows.push(("HOT recommendation".into(), p.hot_recommendation.clone()));
        rows.push(("note".into(), p.note.clone().unwrap_or_else(|| "-".into())));
    }
    page.key_values(&rows);
}

/// The re-plan of the latest update (issue 33 item 4): the tool's effect it used, its advice
/// (or, when it made none, the latest earlier one, with where it was made) and whether it
/// moved against the pre-job plan and the previous stand.
fn advice_rows(m: &Monitor, p: &crate::monitor::PlanUpdate) -> Vec<(String, String)> {
    let earlier = m
        .plan_updates
        .iter()
        .rev()
        .find_map(|u| u.advice.as_ref().map(|a| (u, a)));
    let placement = match (&p.advice, earlier) {
        (Some(a), _) => format!(
            "{}, worst-case DR {:.1} % over the remaining depths",
            a.describe(),
            100.0 * a.worst_drag_reduction
        ),
        (None, Some((u, a))) => format!(
            "{} (re-planned at {:.1} m MD; none now: {})",
            a.describe(),
            u.bit_md_m,
            p.advice_note.as_deref().unwrap_or("-")
        ),
        (None, None) => p.advice_note.clone().unwrap_or_else(|| "-".into()),
    };
    let moves = earlier.map_or(&p.moves, |(u, _)| &u.moves);
    let moved = if moves.is_empty() {
        "the first advice (no pre-job plan given)".to_string()
    } else {
        moves
            .iter()
            .map(|mv| mv.text.clone())
            .collect::<Vec<_>>()
            .join("; ")
    };
    vec![
        ("tool's effect used".into(), p.hot_effect.describe()),
        ("re-planned placement".into(), placement),
        ("moved?".into(), moved),
    ]
}

/// The latest alarms, newest first.
fn alarms_part(page: &mut crate::report::HtmlReport, m: &Monitor) {
    page.heading(2, "Alarms");
    let rows: Vec<Vec<String>> = m
        .alarms
        .iter()
        .rev()
        .take(50)
        .map(|a| {
            vec![
                format_iso8601(a.time_s),
                format!("{:.1}", a.bit_md_m),
                a.kind.name().into(),
                a.reason.clone(),
            ]
        })
        .collect();
    if rows.is_empty() {
        page.note("none");
    } else {
        page.table(&["time (UTC)", "bit depth (m)", "kind", "reason"], &rows);
    }
}

/// The latest readings, newest first.
fn latest_readings(page: &mut crate::report::HtmlReport, m: &Monitor) {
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
                format!("{:.1}", r.raw.bit_md_m),
                r.raw.operation.name().into(),
                match r.raw.operation {
                    Operation::OffBottomTorque => format!("{:.2} kN.m", r.raw.value / 1e3),
                    _ => format_force(r.raw.value),
                },
                r.raw.samples.to_string(),
                pumps_text(r),
                opt_text(r.friction_factor, |f| format!("{f:.3}")),
                match &r.slide_drag {
                    Some(d) => slide_drag_text(d),
                    None => r.reason.clone().unwrap_or_default(),
                },
            ]
        })
        .collect();
    page.table(
        &[
            "time (UTC)",
            "bit depth (m)",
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
fn pumps_text(r: &crate::monitor::Reading) -> String {
    match (r.raw.pumps_on, r.pumps_on_correction) {
        (false, _) => "off".into(),
        (true, Some(c)) => format!(
            "on, +{} (jet {}, annulus pressure {}, shear {})",
            format_force(c.total_n),
            format_force(c.jet_impact_n),
            format_force(c.annulus_pressure_n),
            format_force(c.annulus_shear_n)
        ),
        (true, None) if r.pumps_on_note.is_some() => "on, uncorrected".into(),
        (true, None) => "on".into(),
    }
}

/// A slide reading's drag against the model (MODEL.md Section 16), for the readings table.
fn slide_drag_text(d: &SlideDrag) -> String {
    let model = match (d.model_with_hot_n, d.drag_reduction) {
        (Some(with), Some(dr)) => format!(
            "model {} without the HOT, {} with it (DR {:.0} %)",
            format_force(d.model_without_hot_n),
            format_force(with),
            100.0 * dr
        ),
        _ => format!(
            "model {}; {}",
            format_force(d.model_without_hot_n),
            d.note.as_deref().unwrap_or("no model with the HOT")
        ),
    };
    format!(
        "slide drag {} at the surface WOB; {model}; sliding factor {:.2} ({})",
        format_force(d.measured_n),
        d.sliding_factor,
        d.sliding_factor_basis.replace('_', "-")
    )
}

/// The page of the monitor so far; with `live_script`, it listens to `/events` and swaps its
/// live part in on each message.
pub fn monitor_html(scenario: &Scenario, m: &Monitor, live_script: bool) -> String {
    let page = job_page("Monitor: the well against the roadmap", scenario);
    let mut html = page.to_html();
    // The header's row count is a span the live script updates with each live part.
    let header = format!(
        "<p>Log: {} (<span id=\"log-rows\">{}</span> rows).</p>",
        html_escape(&m.log.source()),
        m.log.len()
    );
    let live = format!("<div id=\"live\">{}</div>", live_html(scenario, m));
    let script = if live_script {
        "<script>const es=new EventSource('/events');es.onmessage=e=>{const l=document.getElementById('live');l.innerHTML=JSON.parse(e.data);l.dataset.updates=String(Number(l.dataset.updates||0)+1);const r=l.querySelector('[data-rows]');if(r){document.getElementById('log-rows').textContent=r.dataset.rows;}};</script>"
    } else {
        ""
    };
    // Timestamps (the first column of the alarm and reading tables) never wrap.
    let style = "<style>#live td:first-child{white-space:nowrap}</style>";
    let tail = format!(
        "{style}{header}{live}<p>{}</p>{script}",
        html_escape(&provenance::provenance_line(scenario))
    );
    match html.rfind("</main>") {
        Some(p) => html.insert_str(p, &tail),
        None => html.push_str(&tail),
    }
    html
}

/// The files (`monitor.html`, `monitor.json`) and JSON of the monitor so far.
pub fn monitor_page(scenario: &Scenario, m: &Monitor) -> Page {
    let json = monitor_json(m);
    let mut files = OutputSet::new();
    files.add(
        "monitor.html",
        monitor_html(scenario, m, false).into_bytes(),
    );
    files.add("monitor.json", super::json_line_bytes(&json));
    Page { files, json }
}
