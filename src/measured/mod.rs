//! Measured drilling data: hook-load logs against bit depth or time, read from CSV or from
//! LAS 2.0 well-log files, for `calibrate friction-factor` and `validate` (MODEL.md
//! Sections 4, 8 and 11).
//!
//! - CSV (`csv`, read by [`crate::table`]): a header with a depth column (`md_m`, `md_ft`)
//!   and/or a time column (`time_s`, `time_min`, `time_h`), and a hook-load column
//!   (`hook_load_N`, `hook_load_kN`, `hook_load_klbf`, `hook_load_kip`, `hook_load_daN`, …:
//!   any unit of [`crate::units::catalog`]); `#` comment lines and blank lines are skipped.
//! - LAS 2.0 (`las`): hook load from curve `HKLD` (or `HKLA`), depth from `DBTM` (bit
//!   depth), `DMEA`, `DEPT`, `DEPTH` or `MD`, time from `TIME`, `ETIM` or `ETIME`, with the
//!   units of the `~Curve` section; rows with the file's `NULL` value are skipped.
//!
//! - WITSML 1.4.1.1 `log` objects ([`crate::witsml`]): a depth log's rows, or a time log cut
//!   into trips ([`trips`]); [`read_measured_files`] joins a log split over several files.
//!
//! [`read_measured`] picks the format by extension (`.las` / `.csv` / `.xml`), else by
//! content (a first line starting with `~` is LAS, with `<` WITSML). Everything is converted
//! to SI (m, s, N).

pub mod bins;
mod csv;
mod error;
mod las;
mod las_text;
pub mod rig_log;
pub mod trips;
mod units;
pub mod witsml;

pub use self::csv::parse_csv;
pub use error::MeasuredError;
pub use las::parse_las;

use std::path::Path;

/// One measured sample (SI).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MeasuredPoint {
    /// Bit depth (m MD), when the log has a depth column or curve.
    pub md_m: Option<f64>,
    /// Time (s), when the log has a time column or curve.
    pub time_s: Option<f64>,
    /// Measured hook load (N), positive.
    pub hook_load_n: f64,
    /// 1-based line of the sample in its file (for messages).
    pub line: u64,
}

/// The file format of a measured log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LogFormat {
    /// Comma-separated values with a named header.
    Csv,
    /// LAS 1.2/2.0 (Log ASCII Standard).
    Las,
    /// WITSML 1.4.1.1 `log` (XML).
    Witsml,
}

/// What a log is indexed by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LogKind {
    /// Every sample has a bit depth: hook load against depth.
    Depth,
    /// Samples have a time and no depth: a time series at one bit depth.
    Time,
}

/// A measured hook-load log (SI), in file order.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MeasuredLog {
    /// File path or name the log came from.
    pub source: String,
    /// The format it was read as.
    pub format: LogFormat,
    /// The usable samples, in file order.
    pub points: Vec<MeasuredPoint>,
    /// Data rows skipped because a needed value was NULL (LAS) or empty (CSV).
    pub skipped_rows: usize,
    /// What the reader read as missing or merged, with counts (a WITSML log's
    /// [`crate::witsml::WitsmlLog::warnings`]); printed and recorded in the JSON.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

impl MeasuredLog {
    /// Depth when every sample has a depth, else time when every sample has a time. The
    /// readers guarantee one of the two.
    pub fn kind(&self) -> LogKind {
        if self.points.iter().all(|p| p.md_m.is_some()) {
            LogKind::Depth
        } else {
            LogKind::Time
        }
    }

    /// The measured hook loads (N), in file order.
    pub fn hook_loads_n(&self) -> Vec<f64> {
        self.points.iter().map(|p| p.hook_load_n).collect()
    }
}

/// Reads a measured log from a CSV or LAS file (format by extension, else by content).
pub fn read_measured(path: impl AsRef<Path>) -> Result<MeasuredLog, MeasuredError> {
    let path = path.as_ref();
    let source_name = path.display().to_string();
    let bytes = crate::input_file::read_input(path).map_err(|source| MeasuredError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let extension = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let text = match extension.as_deref() {
        Some("xml") => crate::witsml::text::decode(&source_name, bytes)?,
        _ => String::from_utf8(bytes).map_err(|e| MeasuredError::NotText {
            source_name: source_name.clone(),
            offset: e.utf8_error().valid_up_to(),
        })?,
    };
    let format = match extension.as_deref() {
        Some("las") => LogFormat::Las,
        Some("csv") => LogFormat::Csv,
        Some("xml") => LogFormat::Witsml,
        _ => detect_format(&text),
    };
    parse_measured(&text, &source_name, format)
}

/// Parses a measured log from text in the given format; `source_name` names it in messages.
pub fn parse_measured(
    text: &str,
    source_name: &str,
    format: LogFormat,
) -> Result<MeasuredLog, MeasuredError> {
    match format {
        LogFormat::Csv => parse_csv(text, source_name),
        LogFormat::Las => parse_las(text, source_name),
        LogFormat::Witsml => {
            let log = crate::witsml::parse_log(source_name, text)?;
            Ok(witsml::measured_log(&log)?)
        }
    }
}

/// Reads a measured log from one CSV or LAS file, or from WITSML files holding the parts of
/// one log (any order; they are joined on the index).
pub fn read_measured_files(paths: &[std::path::PathBuf]) -> Result<MeasuredLog, MeasuredError> {
    match paths {
        [one] if !is_witsml(one) => read_measured(one),
        _ if paths.iter().all(|p| is_witsml(p)) => {
            let log = crate::witsml::read_log_files(paths)?;
            Ok(witsml::measured_log(&log)?)
        }
        _ => Err(MeasuredError::NoData {
            source_name: paths
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", "),
            detail: "several measured files are read only as the parts of one WITSML log; give one CSV or LAS file".into(),
        }),
    }
}

/// Whether a measured file is WITSML: extension `.xml`, else content starting with `<`.
pub fn is_witsml(path: &Path) -> bool {
    match path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
    {
        Some(e) if e == "xml" => true,
        Some(e) if e == "csv" || e == "las" => false,
        _ => crate::witsml::looks_like_xml(path),
    }
}

/// LAS when the first non-blank line starts with `~` (a LAS section), else CSV.
pub fn detect_format(text: &str) -> LogFormat {
    let first = text
        .trim_start_matches('\u{feff}')
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty());
    match first {
        Some(line) if line.starts_with('~') => LogFormat::Las,
        Some(line) if line.starts_with('<') => LogFormat::Witsml,
        _ => LogFormat::Csv,
    }
}

/// Whether a row lacks its index: the depth when the log has a depth column or curve, else
/// the time.
fn index_missing(has_depth: bool, md_m: Option<f64>, time_s: Option<f64>) -> bool {
    if has_depth {
        md_m.is_none()
    } else {
        time_s.is_none()
    }
}

/// Checks a hook load (N) read from a file: finite and positive.
fn valid_hook_load(value: f64) -> bool {
    value.is_finite() && value > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_detection_by_content() {
        assert_eq!(detect_format("\n ~VERSION\n"), LogFormat::Las);
        assert_eq!(detect_format("md_m,hook_load_kN\n"), LogFormat::Csv);
        assert_eq!(detect_format(""), LogFormat::Csv);
    }
}
