//! Reading survey stations from CSV (MODEL.md Section 2: stations MD, inclination, azimuth).
//!
//! Read by the one table reader ([`crate::table`]). Format: a header row, then one station
//! per row. Lines that are blank or start with `#` are skipped anywhere. The delimiter is a comma, or a semicolon or tab when the header has no
//! comma (with a semicolon delimiter a decimal comma, `12,5`, is accepted). Column aliases and
//! units: see [`parse_csv`]. Extra columns are ignored; every data row has exactly as many
//! fields as the header ([`crate::table::row_width`]), so a decimal comma in a comma-separated file
//! is an error naming the line, not a shifted column.

use super::columns::{specs, ACCEPTED};
use super::error::{Location, SurveyError};
use super::station::Station;
use super::station_checks::{check_station, ColumnNames};
use super::units::LengthUnit;
use crate::table::{self, Located, Table, TableError};
use std::path::Path;

/// Read survey stations (MD m, angles rad; MODEL.md Section 2) from a CSV file (see
/// [`parse_csv`] for the format); errors name the file as `path` was given. Invalid UTF-8 (binary data) is an error, not a panic.
pub fn read_csv(path: &Path, default_md_unit: LengthUnit) -> Result<Vec<Station>, SurveyError> {
    let source = path.display().to_string();
    let bytes = crate::input_file::read_input(path).map_err(|cause| SurveyError::Io {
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
/// `inc_deg`, `azi_rad`) or brackets (`MD (m)`, `Inclination (deg)`): MD in any length unit
/// of [`crate::units::catalog`] (m, ft, …), angles in deg or rad (default degrees). Every row is checked as [`super::Survey::new`] checks
/// stations (finite, MD ≥ 0 and strictly increasing, inclination 0–180°), and errors name the
/// file, the 1-based line and the column: `volve.csv, line 12, column `inc_deg`: expected a
/// number (degrees), found `abc``. A header without rows is an error; fewer than two rows is
/// left to [`super::Survey::new`].
pub fn parse_csv(
    text: &str,
    source: &str,
    default_md_unit: LengthUnit,
) -> Result<Vec<Station>, SurveyError> {
    let file = Location::source(source);
    let table =
        table::read(text, source, &specs(default_md_unit)).map_err(|error| match error {
            TableError::Empty { .. } => SurveyError::Empty {
                at: Box::new(file.clone()),
            },
            TableError::NoRows { header_line, .. } => SurveyError::NoStations {
                at: Box::new(file.clone().with_line(header_line)),
            },
            error => SurveyError::table(&file, error),
        })?;
    let [Some(md), Some(inclination), Some(azimuth)] = &table.columns[..] else {
        return Err(missing_columns(&table, &file));
    };
    let names = ColumnNames {
        md: &md.name,
        inclination: &inclination.name,
        azimuth: &azimuth.name,
    };
    let mut stations: Vec<Station> = Vec::with_capacity(table.rows.len());
    for row in &table.rows {
        let value = |column: &Located| match table.number(row, column) {
            Ok(Some(v)) => Ok(v),
            Ok(None) => Err(SurveyError::table(
                &file,
                table.invalid(row, column, "a number"),
            )),
            Err(e) => Err(SurveyError::table(&file, e)),
        };
        let station = Station {
            md_m: value(md)?,
            inclination_rad: value(inclination)?,
            azimuth_rad: value(azimuth)?,
        };
        let at = file.clone().with_line(row.line);
        let checked = check_station(stations.len(), &station, stations.last(), &at, Some(names))?;
        stations.push(checked);
    }
    Ok(stations)
}

/// The missing-columns error: which of the three are missing, the names accepted for each,
/// and the header's columns.
fn missing_columns(table: &Table, file: &Location) -> SurveyError {
    let missing: Vec<String> = ACCEPTED
        .iter()
        .zip(&table.columns)
        .filter(|(_, c)| c.is_none())
        .map(|((name, accepted), _)| format!("{name} (accepted, any case: {accepted})"))
        .collect();
    let found: Vec<String> = table.header.iter().map(|h| format!("`{h}`")).collect();
    SurveyError::MissingColumns {
        at: Box::new(file.clone().with_line(table.header_line)),
        missing: missing.join("; "),
        found: found.join(", "),
    }
}
