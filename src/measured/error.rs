//! Errors of reading measured drilling data (hook-load logs) from CSV or LAS files.

use std::path::PathBuf;

/// Everything that can go wrong while reading a measured log.
///
/// Every variant names the source (the file path, or the name given to a `parse_*`
/// function); those about a place in the file give its 1-based line, and those about a value
/// give the column (CSV) or curve mnemonic (LAS) and what was expected.
#[derive(Debug, thiserror::Error)]
pub enum MeasuredError {
    /// The file could not be read from disk.
    #[error("cannot read measured data file `{path}`: {source}")]
    Io {
        /// The file that could not be read.
        path: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },

    /// The file is not text.
    #[error("{source_name}: not a text file (invalid UTF-8 at byte {offset}); expected a CSV or LAS 2.0 text file")]
    NotText {
        /// File path or name of the parsed text.
        source_name: String,
        /// Byte offset of the first invalid byte.
        offset: usize,
    },

    /// A CSV table (or a LAS curve list or value) breaks the table rules: header, columns,
    /// units, row width, field values (see [`crate::table::TableError`]).
    #[error(transparent)]
    Table(#[from] crate::table::TableError),

    /// A LAS curve has a unit this reader does not know.
    #[error("{source_name}, line {line}, curve `{mnemonic}`: unit `{unit}` is not accepted for {quantity}; expected one of {expected}")]
    UnknownUnit {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line of the curve definition.
        line: u64,
        /// The curve's mnemonic.
        mnemonic: String,
        /// The unit as written.
        unit: String,
        /// What the curve measures (depth, time or hook load).
        quantity: &'static str,
        /// Accepted spellings.
        expected: String,
    },

    /// The LAS file breaks the LAS 2.0 structure (sections, header lines, data layout).
    #[error("{source_name}, line {line}: {message}")]
    Las {
        /// File path or name of the parsed text.
        source_name: String,
        /// 1-based line number.
        line: u64,
        /// What is wrong and what was expected.
        message: String,
    },

    /// No usable data row (none at all, or every row has a NULL or empty value).
    #[error("{source_name}: no usable data rows ({detail})")]
    NoData {
        /// File path or name of the parsed text.
        source_name: String,
        /// Why, e.g. "3 rows, all with a NULL hook load".
        detail: String,
    },

    /// A row of a rig time log that breaks the log's order or belongs to another log: a time
    /// going backwards inside one file or part, a part of another well.
    #[error("{place}: {message}")]
    Row {
        /// "file, line N" (or the files) of the row.
        place: String,
        /// What is wrong and what was expected.
        message: String,
    },

    /// A WITSML log could not be read.
    #[error(transparent)]
    Witsml(#[from] crate::witsml::WitsmlError),
}
