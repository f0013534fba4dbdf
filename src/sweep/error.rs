//! The error type of sweeps: every message names the file (and line) or the input, and what
//! to do about it. Inputs are named in the library's terms ([`SweepInput`]); the command line
//! maps them to its flags.

use std::path::PathBuf;

/// A sweep input a usage error is about; the command line names each by its flag.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepInput {
    /// The grid of points (`amplitude=…,frequency=…`).
    Grid,
    /// The run length: `reduced` or `full`.
    Run,
    /// A custom settle time per point (s).
    Settle,
    /// A custom averaging window per point (s).
    Averaging,
    /// The shard `K/N` of the grid to run.
    Shard,
}

impl std::fmt::Display for SweepInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            SweepInput::Grid => "the grid",
            SweepInput::Run => "the run length",
            SweepInput::Settle => "the settle time",
            SweepInput::Averaging => "the averaging window",
            SweepInput::Shard => "the shard",
        })
    }
}

/// Why a sweep, a resume or a merge cannot go on.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// A bad input value (the grid, the shard, the run length): a usage error.
    #[error("{input}: {message}")]
    Usage {
        /// The input at fault.
        input: SweepInput,
        /// What is wrong.
        message: String,
    },
    /// A file whose content is wrong (a points file, a sweep file, a history).
    #[error("{}{}: {message}", .path.display(), .line.map_or(String::new(), |l| format!(" line {l}")))]
    File {
        /// The file.
        path: PathBuf,
        /// 1-based line, when one line is at fault.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// Reading or writing a file failed.
    #[error("cannot {action} {}: {source}", .path.display())]
    Io {
        /// What was being done, e.g. `append to`.
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// The sweep file is already there and a new sweep would overwrite it.
    #[error("{}: the file already exists: resume that sweep, or remove the file to start again", .0.display())]
    Exists(PathBuf),
    /// Inputs that cannot go together (merging different sweeps, missing points).
    #[error("{0}")]
    Inconsistent(String),
    /// A points file the table reader refuses (names the file, line and column).
    #[error(transparent)]
    Table(#[from] crate::table::TableError),
    /// Writing an output file failed.
    #[error(transparent)]
    Output(#[from] crate::output::OutputError),
}

impl SweepError {
    /// A usage error about `input`.
    pub fn usage(input: SweepInput, message: impl Into<String>) -> SweepError {
        SweepError::Usage {
            input,
            message: message.into(),
        }
    }

    /// A content error in `path` (at `line` when given).
    pub fn file(
        path: impl Into<PathBuf>,
        line: Option<usize>,
        message: impl Into<String>,
    ) -> SweepError {
        SweepError::File {
            path: path.into(),
            line,
            message: message.into(),
        }
    }

    /// An I/O error while doing `action` on `path`.
    pub fn io(
        action: &'static str,
        path: impl Into<PathBuf>,
        source: std::io::Error,
    ) -> SweepError {
        SweepError::Io {
            action,
            path: path.into(),
            source,
        }
    }

    /// Whether this is a usage error (exit code 2).
    pub fn is_usage(&self) -> bool {
        matches!(self, SweepError::Usage { .. })
    }
}
