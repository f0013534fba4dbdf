//! The pages of every command: each takes the library's result types and returns the files
//! of its report (SVG, HTML, CSV, JSON bytes) and its JSON value, built from the widgets of
//! [`crate::report`]; the CLI only calls a page and writes its files atomically.
//!
//! - [`optimize`]: `index.html` and `optimize.json` of `optimize` (recommendations, DR map,
//!   frequency sweep, the best candidate's run, sensitivity).
//! - [`plan`]: `plan.html` and `plan.json` of `plan` (roadmap, torque, DR and slide margin
//!   against bit depth).
//! - [`simulate`]: the CSVs, charts, `simulate.html` and `simulate.json` of `simulate`.
//! - [`static_page`]: the CSV, charts, `static.html` and `static.json` of `static`.
//! - [`compare`]: `compare.html` and `compare.json` of `compare` (cases side by side).

pub mod compare;
pub mod optimize;
pub mod plan;
pub mod simulate;
pub mod static_page;
