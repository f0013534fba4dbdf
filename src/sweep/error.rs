//! The error type of sweeps: every message names the file (and line) or the flag, and what to
//! do about it.

use std::path::PathBuf;

/// Why a sweep, a resume or a merge cannot go on.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// A bad command-line value (`--grid`, `--shard`, run length): a usage error.
    #[error("{flag}: {message}")]
    Usage {
        /// The flag, e.g. `--grid`.
        flag: &'static str,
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
    /// Inputs that cannot go together (merging different sweeps, missing points).
    #[error("{0}")]
    Inconsistent(String),
    /// Writing a report file or chart failed.
    #[error(transparent)]
    Report(#[from] crate::report::ReportError),
}

impl SweepError {
    /// A usage error for `flag`.
    pub fn usage(flag: &'static str, message: impl Into<String>) -> SweepError {
        SweepError::Usage {
            flag,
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
