//! The widgets, drilling-free: SVG charts (plotters, no font files needed), a self-contained
//! HTML report and terminal text tables. Files are written by the layer below,
//! [`crate::output`].
//!
//! Every chart's SVG parses as XML, keeps a legend entry per series, and starts with a
//! `<desc>` element listing each series with its point counts, e.g.
//! `series "Tension (kN)" style=line colour=#1F77B4 points=1200 finite=1200 drawn=1200`.

#![warn(missing_docs)]

mod axis;
mod bar;
mod chart;
mod downsample;
mod error;
mod heatmap;
mod html;
mod series;
mod svg_util;
mod text_table;

pub use bar::BarChart;
pub use chart::{Band, LineChart, Marker, Series, SeriesStyle};
pub use downsample::{downsample_min_max, MAX_DRAWN_POINTS};
pub use error::ReportError;
pub use heatmap::HeatMap;
pub use html::{html_escape, HtmlReport};
pub(crate) use svg_util::xml_escape;
pub use text_table::text_table;
