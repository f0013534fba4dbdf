//! Report output: SVG charts (plotters, no font files needed), a self-contained HTML report,
//! CSV/JSON/text-table helpers and atomic file writing.
//!
//! Every chart's SVG parses as XML, keeps a legend entry per series, and starts with a
//! `<desc>` element listing each series with its point counts, e.g.
//! `series "Tension (kN)" style=line colour=#1F77B4 points=1200 finite=1200 drawn=1200`.

#![warn(missing_docs)]

mod atomic;
mod bar;
mod chart;
mod csv_out;
mod downsample;
mod error;
mod heatmap;
mod html;
mod json_out;
pub mod jsonl;
mod outputs;
mod svg_util;
mod table;

pub use atomic::{write_all_atomic, write_atomic, OutputSet};
pub use bar::BarChart;
pub use chart::{LineChart, Marker, Series, SeriesStyle};
pub use csv_out::{csv_field, csv_text};
pub use downsample::{downsample_min_max, MAX_DRAWN_POINTS};
pub use error::ReportError;
pub use heatmap::HeatMap;
pub use html::{html_escape, HtmlReport};
pub use json_out::{json_text, write_json_to};
pub use outputs::{OutputFile, OutputPlan};
pub(crate) use svg_util::xml_escape;
pub use table::text_table;
