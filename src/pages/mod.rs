//! The pages of every command: each takes the library's result types and returns a [`Page`]
//! (the files of its report folder as bytes, and its JSON value), built from the widgets of
//! [`crate::report`]; the CLI only calls a page, prints its console lines and writes the
//! files atomically.
//!
//! - [`optimize`]: `index.html` and `optimize.json` (recommendations, DR map, frequency
//!   sweep, the best candidate's run, sensitivity).
//! - [`plan`]: `plan.html`, `job-sheet.html` and `plan.json` (the advice first, then the
//!   roadmap, torque, DR and slide margin against bit depth, per-depth tables); its charts in
//!   `plan_charts`, its first screen in [`first_screen`], the one-page job sheet in
//!   `job_sheet`, quantities in the display units in [`quantity`].
//! - [`simulate`]: the time-series and per-node CSVs, charts, `simulate.html`, `simulate.json`.
//! - [`static_page`]: `static.csv`, the well path, tension, normal-force and drag charts,
//!   `static.html`, `static.json`.
//! - [`compare`]: `compare.html` and `compare.json` (cases side by side, strings, bar charts).
//! - [`validate`]: `validate.svg` and `validate.json` (predicted against measured hook load).
//! - [`calibrate`]: `calibrate-<law>.svg/.json/.toml` of the lab fits, and
//!   `calibrate-friction-factor.svg/.json/.toml` (`.html` on trips).
//! - [`calibrate_hot`]: `calibrate-hot.html/.json/.toml` and its charts (the tool's effect
//!   learned from slides).
//! - [`hydraulics`]: `hydraulics.html`, `spp-flow.svg` and `hydraulics.json` (the pressure
//!   budget, constraints and the operating window).
//! - [`modes`]: `modes.svg` and `modes.json` (axial modes and their coupling).
//! - [`trend`]: the DR trend chart across sweeps and the history table.
//! - the scaffolding every page shares: `job_page` (the HTML shell with the scenario's
//!   header and provenance footer, chart pages), [`provenance`] (what produced a report),
//!   `bha_strip` (the string drawn bit to surface with its tools), `tortuosity` (the line
//!   stating it and the dogleg-severity chart, MODEL.md 2.1).

mod bha_strip;
pub mod calibrate;
pub mod calibrate_hot;
pub mod compare;
pub mod first_screen;
pub mod hydraulics;
mod job_page;
mod job_sheet;
pub mod modes;
pub mod monitor;
pub mod optimize;
pub mod plain_text;
pub mod plan;
mod plan_charts;
pub mod provenance;
pub mod quantity;
pub mod simulate;
mod static_drag;
pub mod static_page;
pub mod tool_words;
mod tornado;
mod tortuosity;
pub mod trend;
pub mod unknowns;
pub mod validate;
pub mod wording;

pub(crate) use bha_strip::bha_strip_svg;
pub(crate) use job_page::{add_chart_page, job_page, PageChart};

use crate::output::OutputSet;
use crate::report::HtmlReport;
use serde_json::Value;

/// What a command writes: the files of its report folder and the JSON value it prints with
/// `--json`.
#[derive(Debug, Clone)]
pub struct Page {
    /// The report folder's files, by relative name, in the order written.
    pub files: OutputSet,
    /// The JSON summary (the same value as the page's `.json` file).
    pub json: Value,
}

/// `(x[i], scale·y[i])` for each index both columns have: a chart curve with its values
/// converted for display (e.g. `1e-3` for N → kN).
fn curve(x: &[f64], y: &[f64], scale: f64) -> Vec<(f64, f64)> {
    x.iter().zip(y).map(|(&x, &y)| (x, y * scale)).collect()
}

/// A section of `page`: a level-2 `heading`, then `rows` as a table under `headers`, or the
/// `empty` note when there are none. Returns whether the table was drawn.
fn table_section(
    page: &mut HtmlReport,
    heading: &str,
    headers: &[&str],
    rows: &[Vec<String>],
    empty: &str,
) -> bool {
    page.heading(2, heading);
    if rows.is_empty() {
        page.note(empty);
    } else {
        page.table(headers, rows);
    }
    !rows.is_empty()
}

/// The run's notes (inputs it left unused, named with why; issue 32) as `notes[]` of `json`,
/// only when there are any (a run without notes keeps its JSON as before).
fn add_notes_json(json: &mut Value, notes: &[String]) {
    if let (Value::Object(o), false) = (json, notes.is_empty()) {
        o.insert("notes".into(), serde_json::json!(notes));
    }
}

/// `value` as pretty JSON bytes (the `.json` files of `static`, `simulate`, `plan`, `modes`).
fn json_bytes(value: &Value) -> Vec<u8> {
    serde_json::to_vec_pretty(value).unwrap_or_default()
}

/// `value` as pretty JSON bytes ending in a newline (the `.json` files of `validate` and
/// `calibrate`).
fn json_line_bytes(value: &Value) -> Vec<u8> {
    let mut bytes = json_bytes(value);
    bytes.push(b'\n');
    bytes
}
