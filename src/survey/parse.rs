//! Reading survey stations from CSV (MODEL.md Section 2: stations MD, inclination, azimuth).
//!
//! Format: a header row, then one station per row. Lines that are blank or start with `#` are
//! skipped anywhere. The delimiter is a comma, or a semicolon or tab when the header has no
//! comma (with a semicolon delimiter a decimal comma, `12,5`, is accepted). Column aliases and
//! units: see [`parse_csv`]. Extra columns are ignored; every data row has exactly as many
//! fields as the header ([`crate::row_width`]), so a decimal comma in a comma-separated file
//! is an error naming the line, not a shifted column.

use super::columns::{layout, Column, Layout};
use super::error::{Location, SurveyError};
use super::station::Station;
use super::units::LengthUnit;
use super::validate::{check_station, ColumnNames};
use crate::row_width::RowWidth;
use crate::table_lines::KeptLines;
use std::path::Path;

/// Longest field text quoted in an error message, characters.
const QUOTE_MAX_CHARS: usize = 40;

/// Read survey stations (MD m, angles rad; MODEL.md Section 2) from a CSV file (see
/// [`parse_csv`] for the format); errors name the file as `path` was given. Invalid UTF-8 (binary data) is an error, not a panic.
pub fn read_csv(path: &Path, default_md_unit: LengthUnit) -> Result<Vec<Station>, SurveyError> {
    let source = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|cause| SurveyError::Io {
        at: Box::new(Location::source(&source)),
        cause,
    })?;
    parse_csv_bytes(&bytes, &source, default_md_unit)
}

/// As [`parse_csv`] (MODEL.md Section 2; m and rad), from raw bytes that must be UTF-8 (an optional byte-order mark is
/// skipped); invalid UTF-8 gives [`SurveyError::InvalidUtf8`] with the line of the first bad
/// byte.
pub fn parse_csv_bytes(
    bytes: &[u8],
    source: &str,
    default_md_unit: LengthUnit,
) -> Result<Vec<Station>, SurveyError> {
    match std::str::from_utf8(bytes) {
        Ok(text) => parse_csv(text, source, default_md_unit),
        Err(e) => {
            let before = bytes.get(..e.valid_up_to()).unwrap_or_default();
            let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
            Err(SurveyError::InvalidUtf8 {
                at: Box::new(Location::source(source).with_line(line)),
            })
        }
    }
}

/// Parse survey stations (MD m, angles rad; MODEL.md Section 2) from CSV text. `source` names
/// the text in errors (a file name); `default_md_unit` applies to an MD column without a unit.
///
/// Columns, matched case-insensitively, ignoring spaces, underscores, hyphens and dots:
/// MD `md`, `measured_depth`, `depth`, `dmea`; inclination `inc`, `incl`, `inclination`;
/// azimuth `azi`, `az`, `azim`, `azimuth`. A unit comes from a suffix word (`md_ft`,
/// `inc_deg`, `azi_rad`) or brackets (`MD (m)`, `Inclination (deg)`): MD in m or ft, angles
/// in deg or rad (default degrees). Every row is checked as [`super::Survey::new`] checks
/// stations (finite, MD ≥ 0 and strictly increasing, inclination 0–180°), and errors name the
/// file, the 1-based line and the column: `volve.csv line 12, column `inc_deg`: expected a
/// number (degrees), found `abc``. A header without rows is an error; fewer than two rows is
/// left to [`super::Survey::new`].
pub fn parse_csv(
    text: &str,
    source: &str,
    default_md_unit: LengthUnit,
) -> Result<Vec<Station>, SurveyError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let file = Location::source(source);
    let delimiter = detect_delimiter(text);
    let kept = KeptLines::new(text);
    let line_in_file = |reader_line: u64| kept.line_in_file(reader_line);
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(false)
        .delimiter(delimiter)
        .flexible(true)
        .trim(::csv::Trim::All)
        .from_reader(kept.body.as_bytes());

    // (columns, header line, header field count)
    let mut layout_found: Option<(Layout, usize, usize)> = None;
    let mut stations: Vec<Station> = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| malformed(&file, &e, line_in_file))?;
        let line = record.position().map_or(0, |p| line_in_file(p.line()));
        let fields: Vec<&str> = record.iter().collect();
        if skipped(&fields) {
            continue;
        }
        let at = file.clone().with_line(line);
        match &layout_found {
            None => {
                layout_found = Some((layout(&fields, &at, default_md_unit)?, line, fields.len()))
            }
            Some((columns, header_line, header_fields)) => {
                RowWidth::check(fields.len(), *header_fields, *header_line as u64).map_err(
                    |width| SurveyError::RowWidth {
                        at: Box::new(at.clone()),
                        width,
                    },
                )?;
                let station = row(&fields, columns, &at, delimiter)?;
                let names = ColumnNames {
                    md: &columns.md.name,
                    inclination: &columns.inclination.name,
                    azimuth: &columns.azimuth.name,
                };
                let index = stations.len();
                let checked = check_station(index, &station, stations.last(), &at, Some(names))?;
                stations.push(checked);
            }
        }
    }
    match layout_found {
        None => Err(SurveyError::Empty { at: Box::new(file) }),
        Some((_, header_line, _)) if stations.is_empty() => Err(SurveyError::NoStations {
            at: Box::new(file.with_line(header_line)),
        }),
        Some(_) => Ok(stations),
    }
}

/// Comma, unless the header line has none and has a semicolon (or else a tab).
fn detect_delimiter(text: &str) -> u8 {
    let header = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .unwrap_or("");
    if header.contains(',') {
        b','
    } else if header.contains(';') {
        b';'
    } else if header.contains('\t') {
        b'\t'
    } else {
        b','
    }
}

/// A row of empty fields only (`,,`), skipped like a blank line.
fn skipped(fields: &[&str]) -> bool {
    fields.iter().all(|f| f.is_empty())
}

/// The station of one data row, in SI, unchecked.
fn row(
    fields: &[&str],
    columns: &Layout,
    at: &Location,
    delimiter: u8,
) -> Result<Station, SurveyError> {
    let value = |c: &Column| -> Result<f64, SurveyError> {
        let here = || Box::new(at.clone().with_column(&c.name));
        // The row has the header's width (checked by the caller), so the column is there.
        let text = fields.get(c.index).copied().unwrap_or_default();
        let owned;
        let text = if delimiter != b',' && text.contains(',') && !text.contains('.') {
            owned = text.replace(',', ".");
            owned.as_str()
        } else {
            text
        };
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v * c.scale),
            Ok(_) => Err(SurveyError::BadNumber {
                at: here(),
                expected: format!("a finite number ({})", c.unit),
                found: shorten(text),
            }),
            Err(_) => Err(SurveyError::BadNumber {
                at: here(),
                expected: format!("a number ({})", c.unit),
                found: shorten(text),
            }),
        }
    };
    Ok(Station {
        md_m: value(&columns.md)?,
        inclination_rad: value(&columns.inclination)?,
        azimuth_rad: value(&columns.azimuth)?,
    })
}

/// At most [`QUOTE_MAX_CHARS`] characters of a field, with `…` when cut, and control
/// characters (NUL bytes, newlines inside quotes) escaped so the message stays one readable line.
fn shorten(text: &str) -> String {
    let escape = |c: char| -> String {
        if c.is_control() {
            c.escape_default().collect()
        } else {
            c.to_string()
        }
    };
    let mut s: String = text.chars().take(QUOTE_MAX_CHARS).map(escape).collect();
    if text.chars().count() > QUOTE_MAX_CHARS {
        s.push('…');
    }
    s
}

/// A CSV-reader error as [`SurveyError::Malformed`], with its line when known.
fn malformed(
    file: &Location,
    e: &::csv::Error,
    line_in_file: impl Fn(u64) -> usize,
) -> SurveyError {
    let at = match e.position() {
        Some(p) => file.clone().with_line(line_in_file(p.line())),
        None => file.clone(),
    };
    SurveyError::Malformed {
        at: Box::new(at),
        message: e.to_string(),
    }
}
