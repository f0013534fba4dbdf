//! Errors of reading WITSML 1.4.1.1 files: every message names the file, and where the
//! problem sits in it, the element and its line and column.

use std::path::PathBuf;

/// Everything that can go wrong while reading WITSML objects.
#[derive(Debug, thiserror::Error)]
pub enum WitsmlError {
    /// A file or folder could not be read from disk.
    #[error("cannot read WITSML `{path}`: {source}")]
    Io {
        /// The path that could not be read.
        path: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },

    /// The file is not well-formed XML.
    #[error(
        "{file}:{line}:{column}: not well-formed XML: {message}; expected a WITSML 1.4.1.1 file"
    )]
    NotXml {
        /// The file.
        file: String,
        /// 1-based line.
        line: u32,
        /// 1-based column.
        column: u32,
        /// What the XML parser reported.
        message: String,
    },

    /// Something is wrong at an element of the file.
    #[error("{file}:{line}:{column}: <{element}>: {message}")]
    At {
        /// The file.
        file: String,
        /// 1-based line of the element.
        line: u32,
        /// 1-based column of the element.
        column: u32,
        /// The element's name (with its parent where that helps, e.g. `trajectoryStation/md`).
        element: String,
        /// What is wrong and what was expected.
        message: String,
    },

    /// Something is wrong with a file or a set of files as a whole.
    #[error("{file}: {message}")]
    File {
        /// The file (or files, comma separated).
        file: String,
        /// What is wrong and what was expected.
        message: String,
    },
}
