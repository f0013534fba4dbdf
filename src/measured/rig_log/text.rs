//! One CSV or LAS rig-log file: its layout (the header, read once) and its rows, from the
//! whole text or from the lines appended to a growing file.

use super::csv::CsvLayout;
use super::las::LasLayout;
use super::RigLog;
use crate::measured::error::MeasuredError;
use crate::measured::{detect_format, LogFormat};
use std::path::Path;

/// The layout of a CSV or LAS rig log.
pub(super) enum TextLog {
    /// A CSV table.
    Csv(CsvLayout),
    /// A LAS 1.2/2.0 file.
    Las(LasLayout),
}

impl TextLog {
    /// The layout and rows of the text of file `path`: LAS by the extension `.las` (CSV by
    /// `.csv`), else by content (a first line starting with `~`).
    pub(super) fn read(text: &str, path: &Path) -> Result<(TextLog, RigLog), MeasuredError> {
        let source_name = path.display().to_string();
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        let las = match extension.as_deref() {
            Some("las") => true,
            Some("csv") => false,
            _ => detect_format(text) == LogFormat::Las,
        };
        if las {
            let (layout, log) = LasLayout::read(text, &source_name)?;
            Ok((TextLog::Las(layout), log))
        } else {
            let (layout, rows) = CsvLayout::read(text, &source_name)?;
            let mut log = layout.empty_log();
            layout.push_rows(&rows, None, &mut log)?;
            Ok((TextLog::Csv(layout), log))
        }
    }

    /// The rows of `more`, whole lines appended to the file from 1-based line `first_line`
    /// on, the first after a row at `before` s.
    pub(super) fn more(
        &self,
        more: &str,
        first_line: usize,
        before: Option<f64>,
    ) -> Result<RigLog, MeasuredError> {
        match self {
            TextLog::Csv(layout) => layout.more(more, first_line, before),
            TextLog::Las(layout) => layout.more(more, first_line as u64, before),
        }
    }

    /// Whether appended lines can be read alone: not for a wrapped LAS file, whose rows span
    /// lines.
    pub(super) fn appendable(&self) -> bool {
        match self {
            TextLog::Csv(_) => true,
            TextLog::Las(layout) => !layout.wrapped(),
        }
    }
}
