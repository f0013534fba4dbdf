//! The one delimited-table reader (survey, lab and measured CSV): delimiter detection, header
//! aliases given by each caller as data ([`ColumnSpec`]), units from header suffixes or
//! brackets via the one unit catalogue, the row-width rule ([`row_width`]), and the file's
//! own line numbers in every error ([`kept_lines`]).
//!
//! - `header`: which header cell is which column, in which unit.
//! - `row_width`: a data row has as many fields as its header.
//! - `kept_lines`: the text without blank and `#` lines, and the way back to the file's lines.
//! - `error`: [`TableError`], each naming the source, the line and the column.
//! - this file: [`read`], giving a [`Table`] whose rows the caller turns into its own records.
//!
//! Format: lines that are blank or start with `#` are skipped anywhere; the first other line
//! is the header. The delimiter is a comma, or a semicolon or tab when the header has no
//! comma. Fields are trimmed; CSV quoting is allowed. Extra columns are ignored.

mod error;
mod header;
pub mod kept_lines;
pub mod row_width;

pub use error::TableError;
pub use header::{ColumnSpec, Located};

use kept_lines::KeptLines;
use row_width::RowWidth;

/// Longest field text quoted in an error message, characters.
const QUOTE_MAX_CHARS: usize = 40;

/// A table read against the caller's columns.
#[derive(Debug, Clone)]
pub struct Table {
    /// File path or name of the parsed text, for messages.
    pub source_name: String,
    /// 1-based line of the header.
    pub header_line: usize,
    /// The header cells as written, trimmed.
    pub header: Vec<String>,
    /// The field delimiter found (`,`, `;` or tab).
    pub delimiter: u8,
    /// Per caller column (same order as the specs), where the header gives it.
    pub columns: Vec<Option<Located>>,
    /// The data rows, in file order.
    pub rows: Vec<Row>,
}

/// One data row: its 1-based line in the file and its trimmed fields.
#[derive(Debug, Clone)]
pub struct Row {
    /// 1-based line in the file.
    pub line: usize,
    /// The fields, as many as the header's.
    pub fields: csv::StringRecord,
}

/// Read `text` (named `source_name` in errors) against `specs`: finds the header, recognises
/// the columns, checks every row's width. A header without data rows is an error; whether a
/// column is required is the caller's business ([`Table::require`]).
pub fn read(text: &str, source_name: &str, specs: &[ColumnSpec]) -> Result<Table, TableError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let delimiter = detect_delimiter(text);
    let mut table: Option<Table> = None;
    for_each_record(text, 1, delimiter, source_name, |record, line| {
        match table.as_mut() {
            None => table = Some(header_of(&record, line, source_name, delimiter, specs)?),
            Some(t) => t.rows.push(t.row(record, line)?),
        }
        Ok(())
    })?;
    let Some(table) = table else {
        return Err(TableError::Empty {
            source_name: source_name.to_string(),
            expected: expected_columns(specs),
        });
    };
    if table.rows.is_empty() {
        return Err(TableError::NoRows {
            source_name: source_name.to_string(),
            header_line: table.header_line,
        });
    }
    Ok(table)
}

/// Calls `each(record, line in the file)` for every non-empty record of `text`, whose first
/// line is the file's 1-based line `first_line`.
fn for_each_record(
    text: &str,
    first_line: usize,
    delimiter: u8,
    source_name: &str,
    mut each: impl FnMut(csv::StringRecord, usize) -> Result<(), TableError>,
) -> Result<(), TableError> {
    let kept = KeptLines::starting_at(text, first_line);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .delimiter(delimiter)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(kept.body.as_bytes());
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| kept.line_in_file(p.line()));
            TableError::Malformed {
                source_name: source_name.to_string(),
                line,
                message: e.to_string(),
            }
        })?;
        let line = record.position().map_or(0, |p| kept.line_in_file(p.line()));
        if !record.iter().all(str::is_empty) {
            each(record, line)?;
        }
    }
    Ok(())
}

/// The canonical column names, comma separated, for messages.
fn expected_columns(specs: &[ColumnSpec]) -> String {
    specs.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
}

/// The table's header: which cell gives which column; two cells for one column are an error.
fn header_of(
    record: &csv::StringRecord,
    line: usize,
    source_name: &str,
    delimiter: u8,
    specs: &[ColumnSpec],
) -> Result<Table, TableError> {
    let mut columns: Vec<Option<Located>> = vec![None; specs.len()];
    for (position, cell) in record.iter().enumerate() {
        for (spec, slot) in specs.iter().zip(columns.iter_mut()) {
            let Some(found) = header::recognise(spec, cell, position, (source_name, line))? else {
                continue;
            };
            if let Some(first) = slot {
                return Err(TableError::DuplicateColumn {
                    source_name: source_name.to_string(),
                    line,
                    column: spec.name,
                    first: first.name.clone(),
                    second: found.name,
                });
            }
            *slot = Some(found);
            break;
        }
    }
    Ok(Table {
        source_name: source_name.to_string(),
        header_line: line,
        header: record.iter().map(str::to_string).collect(),
        delimiter,
        columns,
        rows: Vec::new(),
    })
}

impl Table {
    /// The data rows of `more`, text that follows this table's text in its file from 1-based
    /// line `first_line` on (the lines appended to a growing file), read as [`read`] reads
    /// rows; the table itself is left as it is.
    pub fn more_rows(&self, more: &str, first_line: usize) -> Result<Vec<Row>, TableError> {
        let mut rows = Vec::new();
        for_each_record(
            more,
            first_line,
            self.delimiter,
            &self.source_name,
            |record, line| {
                rows.push(self.row(record, line)?);
                Ok(())
            },
        )?;
        Ok(rows)
    }

    /// A data row, its width checked against the header's.
    fn row(&self, fields: csv::StringRecord, line: usize) -> Result<Row, TableError> {
        RowWidth::check(fields.len(), self.header.len(), self.header_line as u64).map_err(
            |width| TableError::RowWidth {
                source_name: self.source_name.clone(),
                line,
                width,
            },
        )?;
        Ok(Row { line, fields })
    }

    /// Column `index` of the specs, or the missing-column error naming `what` (the column and
    /// its accepted names).
    pub fn require(&self, index: usize, what: &str) -> Result<&Located, TableError> {
        self.columns
            .get(index)
            .and_then(Option::as_ref)
            .ok_or_else(|| self.missing(what))
    }

    /// The missing-column error naming `what`, with the header's columns.
    pub fn missing(&self, what: &str) -> TableError {
        TableError::MissingColumn {
            source_name: self.source_name.clone(),
            line: self.header_line,
            what: format!("{what} in the header"),
            found: self.header.join(", "),
        }
    }

    /// The value of `column` on `row` in the column's wanted unit: `None` when the field is
    /// empty, an error when it is not a finite number. With a `;` or tab delimiter a decimal
    /// comma (`12,5`) is read as a decimal point.
    pub fn number(&self, row: &Row, column: &Located) -> Result<Option<f64>, TableError> {
        let text = row.fields.get(column.position).unwrap_or_default();
        if text.is_empty() {
            return Ok(None);
        }
        let owned;
        let text = if self.delimiter != b',' && text.contains(',') && !text.contains('.') {
            owned = text.replace(',', ".");
            owned.as_str()
        } else {
            text
        };
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(v * column.factor)),
            Ok(_) => Err(self.invalid(row, column, "a finite number")),
            Err(_) => Err(self.invalid(row, column, "a number")),
        }
    }

    /// An invalid-field error for `column` on `row`: expected `expected` (the column's unit
    /// name is added in brackets when it has one).
    pub fn invalid(&self, row: &Row, column: &Located, expected: &str) -> TableError {
        let expected = match column.unit {
            Some(unit) => format!("{expected} ({})", unit.name),
            None => expected.to_string(),
        };
        TableError::InvalidField {
            source_name: self.source_name.clone(),
            line: row.line,
            column: column.name.clone(),
            expected,
            found: shorten(row.fields.get(column.position).unwrap_or_default()),
        }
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

/// At most `QUOTE_MAX_CHARS` characters of a field, with `…` when cut, and control
/// characters (NUL bytes, newlines inside quotes) escaped so the message stays one line.
pub fn shorten(text: &str) -> String {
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
