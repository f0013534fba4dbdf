//! Errors of the table reader: every one names the source and, where it applies, the 1-based
//! line (as an editor counts, comments and blank lines included) and the column.

use super::row_width::RowWidth;

/// Everything that can go wrong reading a delimited table (survey, lab or measured CSV).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    /// The CSV layer could not split a record into fields.
    #[error("{source_name}, line {line}: malformed CSV: {message}")]
    Malformed {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line number.
        line: usize,
        /// What the CSV reader reported.
        message: String,
    },

    /// No header line: the text is empty or holds only blank and `#` comment lines.
    #[error("{source_name}: no header line (the file is empty or holds only blank lines and `#` comments); expected a header with {expected}")]
    Empty {
        /// File path or name of the parsed text.
        source_name: String,
        /// The columns the header needs.
        expected: String,
    },

    /// A header and no data rows below it.
    #[error("{source_name}: no data rows after the header on line {header_line}")]
    NoRows {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line of the header.
        header_line: usize,
    },

    /// A required column is missing from the header.
    #[error("{source_name}, line {line}: no {what} (found: {found})")]
    MissingColumn {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line of the header.
        line: usize,
        /// The column wanted, with its accepted names and where it was looked for.
        what: String,
        /// The header's columns as written, comma separated.
        found: String,
    },

    /// Two header columns give the same quantity.
    #[error("{source_name}, line {line}: columns `{first}` and `{second}` both give the {column}; keep one")]
    DuplicateColumn {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line of the header.
        line: usize,
        /// The column's canonical name.
        column: &'static str,
        /// The first header text.
        first: String,
        /// The second header text.
        second: String,
    },

    /// A column's unit (suffix or brackets) is not one of its kind in the unit catalogue.
    #[error("{source_name}, line {line}, column `{column}`: unit `{unit}` is not accepted for {quantity}; use one of {accepted}")]
    BadUnit {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line of the header.
        line: usize,
        /// The header text as written.
        column: String,
        /// The unit as written.
        unit: String,
        /// What the column holds, e.g. `the measured depth`.
        quantity: String,
        /// The accepted unit symbols.
        accepted: String,
    },

    /// A data row with more or fewer fields than the header.
    #[error("{source_name}, line {line}: {width}")]
    RowWidth {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line number.
        line: usize,
        /// The row's and the header's field counts.
        width: RowWidth,
    },

    /// A field is not a number, not finite, or out of its physical range.
    #[error("{source_name}, line {line}, column `{column}`: expected {expected}, found {}", quoted(.found))]
    InvalidField {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line number.
        line: usize,
        /// The header text of the column (or a LAS curve mnemonic).
        column: String,
        /// What the field must hold, e.g. `a finite number (feet)`.
        expected: String,
        /// The text found (shortened when long).
        found: String,
    },
}

impl TableError {
    /// The 1-based line the error is on, when it is about one.
    pub fn line(&self) -> Option<usize> {
        match self {
            TableError::Empty { .. } => None,
            TableError::NoRows { header_line, .. } => Some(*header_line),
            TableError::Malformed { line, .. }
            | TableError::MissingColumn { line, .. }
            | TableError::DuplicateColumn { line, .. }
            | TableError::BadUnit { line, .. }
            | TableError::RowWidth { line, .. }
            | TableError::InvalidField { line, .. } => Some(*line),
        }
    }
}

/// A field's text for a message: `` `abc` ``, or `an empty field`.
fn quoted(found: &str) -> String {
    if found.is_empty() {
        "an empty field".to_string()
    } else {
        format!("`{found}`")
    }
}
