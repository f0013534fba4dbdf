//! The error type of the widgets: a chart that cannot be drawn, or an output that cannot be
//! written (the output layer's [`OutputError`], passed through unchanged).

use crate::output::OutputError;

/// Errors from drawing charts and writing the files of a report.
#[derive(thiserror::Error, Debug)]
pub enum ReportError {
    /// The plotting library failed while drawing a chart (a bug: please report it).
    #[error(
        "cannot draw chart {title:?}: {message}; this is a bug in hotadvisor, please report it"
    )]
    Chart {
        /// The chart's title.
        title: String,
        /// The plotting library's message.
        message: String,
    },
    /// Writing an output failed (names the path and what to do).
    #[error(transparent)]
    Output(#[from] OutputError),
}
