//! Measured hook-load logs from CSV: columns found by name (case-insensitive, any order,
//! extra columns ignored), the unit in the column name's suffix. Every data row has as many
//! fields as the header ([`crate::row_width`]).
//!
//! A row whose hook-load field or index field (the depth, else the time) is empty is skipped and counted in
//! [`MeasuredLog::skipped_rows`]; any other value that is not a finite number in range is an
//! error naming the line and column.

use super::error::MeasuredError;
use super::{valid_hook_load, LogFormat, MeasuredLog, MeasuredPoint};
use crate::row_width::RowWidth;

/// A CSV column: accepted header name and SI factor of its unit.
type Columns = &'static [(&'static str, f64)];

const DEPTH_COLUMNS: Columns = &[("md_m", 1.0), ("md_ft", 0.3048)];
const TIME_COLUMNS: Columns = &[("time_s", 1.0), ("time_min", 60.0), ("time_h", 3600.0)];
const HOOK_LOAD_COLUMNS: Columns = &[
    ("hook_load_N", 1.0),
    ("hook_load_kN", 1e3),
    ("hook_load_lbf", 4.448_221_615_260_5),
    ("hook_load_klbf", 4_448.221_615_260_5),
];

/// A located column: its header text, position and SI factor.
struct Located {
    name: String,
    position: usize,
    factor: f64,
}

/// Parses a measured hook-load log from CSV text; `source_name` names it in messages.
///
/// Needs a hook-load column and a depth or time column (see the module documentation of
/// [`crate::measured`]); values are converted to m, s and N.
pub fn parse_csv(text: &str, source_name: &str) -> Result<MeasuredLog, MeasuredError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut header: Option<(u64, Option<Located>, Option<Located>, Located)> = None;
    let mut header_fields = 0;
    let mut points = Vec::new();
    let mut skipped_rows = 0;
    for (index, raw) in text.lines().enumerate() {
        let line = index as u64 + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let record = split_line(trimmed, line, source_name)?;
        let Some((header_line, depth, time, hook)) = &header else {
            header = Some(locate(&record, line, source_name)?);
            header_fields = record.len();
            continue;
        };
        RowWidth::check(record.len(), header_fields, *header_line).map_err(|width| {
            MeasuredError::Csv {
                source_name: source_name.to_string(),
                line,
                message: width.to_string(),
            }
        })?;
        let field = |column: &Located| -> Result<Option<f64>, MeasuredError> {
            read_field(&record, column, line, source_name)
        };
        let md_m = depth.as_ref().map(field).transpose()?.flatten();
        let time_s = time.as_ref().map(field).transpose()?.flatten();
        // The index is the depth when there is a depth column, else the time.
        let index_missing = if depth.is_some() {
            md_m.is_none()
        } else {
            time_s.is_none()
        };
        let Some(hook_load_n) = field(hook)?.filter(|_| !index_missing) else {
            skipped_rows += 1;
            continue;
        };
        if !valid_hook_load(hook_load_n) {
            return Err(invalid(
                source_name,
                line,
                &hook.name,
                "a positive hook load",
                &record,
                hook,
            ));
        }
        if let (Some(md), Some(column)) = (md_m, depth) {
            if md < 0.0 {
                return Err(invalid(
                    source_name,
                    line,
                    &column.name,
                    "a depth >= 0",
                    &record,
                    column,
                ));
            }
        }
        points.push(MeasuredPoint {
            md_m,
            time_s,
            hook_load_n,
            line,
        });
    }
    let Some((header_line, ..)) = header else {
        return Err(MeasuredError::Empty {
            source_name: source_name.to_string(),
            expected: "a CSV header with a depth column (md_m or md_ft) or a time column (time_s), and a hook-load column (hook_load_N, hook_load_kN or hook_load_klbf)".to_string(),
        });
    };
    if points.is_empty() {
        return Err(MeasuredError::NoData {
            source_name: source_name.to_string(),
            detail: if skipped_rows == 0 {
                format!("nothing after the header on line {header_line}")
            } else {
                format!("all {skipped_rows} rows have an empty depth, time or hook-load field")
            },
        });
    }
    Ok(MeasuredLog {
        source: source_name.to_string(),
        format: LogFormat::Csv,
        points,
        skipped_rows,
    })
}

/// Finds the depth, time and hook-load columns of the header on `line`.
fn locate(
    record: &::csv::StringRecord,
    line: u64,
    source_name: &str,
) -> Result<(u64, Option<Located>, Option<Located>, Located), MeasuredError> {
    let find = |columns: Columns| {
        columns.iter().find_map(|&(name, factor)| {
            record
                .iter()
                .position(|h| h.eq_ignore_ascii_case(name))
                .map(|position| Located {
                    name: record[position].to_string(),
                    position,
                    factor,
                })
        })
    };
    let found = || record.iter().collect::<Vec<_>>().join(", ");
    let missing = |what: &str| MeasuredError::MissingColumn {
        source_name: source_name.to_string(),
        line,
        what: what.to_string(),
        found: found(),
    };
    let hook = find(HOOK_LOAD_COLUMNS).ok_or_else(|| missing("hook-load column `hook_load_N`, `hook_load_kN`, `hook_load_lbf` or `hook_load_klbf` in the header"))?;
    let depth = find(DEPTH_COLUMNS);
    let time = find(TIME_COLUMNS);
    if depth.is_none() && time.is_none() {
        return Err(missing("depth column (`md_m` or `md_ft`) and no time column (`time_s`, `time_min` or `time_h`) in the header"));
    }
    Ok((line, depth, time, hook))
}

/// The value of `column` on a row: `None` when the field is empty, an error when it is
/// missing or not a finite number.
fn read_field(
    record: &::csv::StringRecord,
    column: &Located,
    line: u64,
    source_name: &str,
) -> Result<Option<f64>, MeasuredError> {
    let text = record
        .get(column.position)
        .ok_or_else(|| MeasuredError::MissingField {
            source_name: source_name.to_string(),
            line,
            column: column.name.clone(),
            fields: record.len(),
            position: column.position + 1,
        })?;
    if text.is_empty() {
        return Ok(None);
    }
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(Some(v * column.factor)),
        _ => Err(invalid(
            source_name,
            line,
            &column.name,
            "a finite number",
            record,
            column,
        )),
    }
}

fn invalid(
    source_name: &str,
    line: u64,
    name: &str,
    expected: &str,
    record: &::csv::StringRecord,
    column: &Located,
) -> MeasuredError {
    MeasuredError::InvalidField {
        source_name: source_name.to_string(),
        line,
        column: name.to_string(),
        expected: expected.to_string(),
        found: record.get(column.position).unwrap_or("").to_string(),
    }
}

/// Splits one line into trimmed fields (CSV quoting allowed within the line). A line without
/// quotes is split directly: building a CSV reader per line cost 90 % of reading a
/// 100,000-row log.
fn split_line(
    text: &str,
    line: u64,
    source_name: &str,
) -> Result<::csv::StringRecord, MeasuredError> {
    if !text.contains('"') {
        return Ok(text.split(',').map(str::trim).collect());
    }
    let mut reader = ::csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(::csv::Trim::All)
        .from_reader(text.as_bytes());
    let mut record = ::csv::StringRecord::new();
    reader
        .read_record(&mut record)
        .map(|_| record)
        .map_err(|e| MeasuredError::Csv {
            source_name: source_name.to_string(),
            line,
            message: e.to_string(),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_comments_and_empty_fields() {
        let text = "# log\nmd_ft,extra,hook_load_klbf\n1000,x,100\n\n2000,y,\n3000,z,110.5\n";
        let log = parse_csv(text, "t.csv").unwrap();
        assert_eq!(log.points.len(), 2);
        assert_eq!(log.skipped_rows, 1);
        assert!((log.points[0].md_m.unwrap() - 304.8).abs() < 1e-9);
        assert!((log.points[1].hook_load_n - 110.5 * 4_448.221_615_260_5).abs() < 1e-6);
        assert_eq!(log.points[1].line, 6);
    }

    #[test]
    fn errors_name_line_and_column() {
        let err = parse_csv("md_m,hook_load_kN\n100,1\n200,abc\n", "t.csv").unwrap_err();
        assert!(
            err.to_string()
                .contains("t.csv, line 3, column `hook_load_kN`"),
            "{err}"
        );
        let err = parse_csv("md_m,load\n100,1\n", "t.csv").unwrap_err();
        assert!(
            err.to_string().contains("line 1: no hook-load column"),
            "{err}"
        );
        let err = parse_csv("hook_load_N\n100\n", "t.csv").unwrap_err();
        assert!(err.to_string().contains("no depth column"), "{err}");
        let err = parse_csv("md_m,hook_load_N\n100,-5\n", "t.csv").unwrap_err();
        assert!(
            err.to_string()
                .contains("expected a positive hook load, found `-5`"),
            "{err}"
        );
    }
}
