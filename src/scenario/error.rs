//! Scenario errors: each names the file, the line and key where it can, and what was expected.

use std::fmt;
use std::path::PathBuf;

/// Where in a scenario file something went wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct Location {
    /// The scenario file.
    pub file: PathBuf,
    /// 1-based line, when it could be found.
    pub line: Option<usize>,
    /// 1-based column, when known.
    pub column: Option<usize>,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        match (self.line, self.column) {
            (Some(l), Some(c)) => write!(f, ":{l}:{c}"),
            (Some(l), None) => write!(f, ":{l}"),
            _ => Ok(()),
        }
    }
}

/// Why a scenario could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read scenario file {}: {source}; check the path", file.display())]
    Read {
        /// The file.
        file: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// TOML syntax, an unknown key or a value of the wrong type.
    #[error("{location}: {message}")]
    Syntax {
        /// Where.
        location: Location,
        /// What the parser said, with the fix where we know it.
        message: String,
    },
    /// A value that parsed but makes no sense (negative length, OD ≤ ID, …).
    #[error("{location}: key `{key}`: {message}")]
    Invalid {
        /// Where.
        location: Location,
        /// Dotted key path, e.g. `string[3].od`.
        key: String,
        /// What is wrong and what was expected.
        message: String,
    },
}
