//! The report of `hotadvisor monitor` (MODEL.md Section 16): `monitor.html` and
//! `monitor.json`. The page shows the current state, the plan update (slide limit and HOT
//! recommendation for the rest of the section), the alarms, the roadmap with the readings
//! coloured by operation, the friction-factor trend with its smoothed line, and the rig
//! states as a band against time, every quantity in the scenario's display units with the
//! other system beside (issue 30; `--units` overrides them) and every state, kind and
//! operation in words. The JSON keeps SI and its snake_case names.
//!
//! - `live_tables`: the current state, the alarms, the latest readings.
//! - `plan_part`: the plan update, the re-planned placement, the tool's effect learned.
//! - `charts`: the roadmap and the friction-factor trend against bit depth.
//! - `state_band`: the rig states against time.
//! - `words`: the enums in words, and the library sentences' quantities ([`Shown`]).

mod charts;
mod live_tables;
mod plan_part;
mod state_band;
mod words;

pub use charts::{roadmap_chart, trend_chart};
pub use state_band::state_band_svg;
pub use words::{alarm_kind, factor_applies_to, factor_basis, operation, rig_state, Shown};

use super::Page;
use crate::monitor::json::monitor_json;
use crate::monitor::Monitor;
use crate::output::OutputSet;
use crate::pages::{job_page, provenance};
use crate::report::{html_escape, LineChart};
use crate::scenario::Scenario;
use live_tables::{alarms_part, current_state, latest_readings};
use plan_part::{learning_part, plan_update_part};

/// The page body that changes as the log grows (the live page swaps it in), in the
/// scenario's display units (`--units` overrides them).
pub fn live_html(scenario: &Scenario, m: &Monitor) -> String {
    let units = scenario.display_units;
    let q = Shown(units);
    let mut page = crate::report::HtmlReport::new("live");
    current_state(&mut page, m, &q);
    plan_update_part(&mut page, m, &q);
    learning_part(&mut page, m);
    alarms_part(&mut page, m, &q);
    page.heading(2, "Charts");
    let svg = |c: LineChart| {
        c.to_svg()
            .unwrap_or_else(|e| format!("<p>{}</p>", html_escape(&e.to_string())))
    };
    page.svg(
        "Roadmap with the readings coloured by operation",
        &svg(roadmap_chart(scenario, m, units)),
    );
    page.svg("Friction-factor trend", &svg(trend_chart(m, units)));
    page.svg("Rig states against time", &state_band_svg(m));
    latest_readings(&mut page, m, &q);
    // The row count the page's header shows, carried with every live part.
    format!(
        "<span hidden=\"hidden\" data-rows=\"{}\"></span>{}",
        m.log.len(),
        page.blocks_html()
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
