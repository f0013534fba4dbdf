//! The error type of the output layer: every I/O failure names the path and says what to do.

use std::io;
use std::path::PathBuf;

/// Errors from writing output files (reports, CSV, JSON, JSON lines).
///
/// I/O failures carry the path and a short, lower-case reason, e.g.
/// `cannot write reports/well-xx1/static.csv: permission denied; check the directory or write the report elsewhere`.
/// The reason is part of the message, so the underlying `io::Error` is kept as a plain field
/// (`cause`) rather than as an error source: chained printing (`{:#}`) does not repeat it.
#[derive(thiserror::Error, Debug)]
pub enum OutputError {
    /// A file or directory operation failed.
    #[error("cannot {action} {}: {}; check the directory or write the report elsewhere", .path.display(), io_reason(.cause))]
    Io {
        /// What was being done, e.g. `write` or `create the directory for`.
        action: &'static str,
        /// The file the operation was for.
        path: PathBuf,
        /// The operating-system error.
        cause: io::Error,
    },
    /// Writing to standard output failed (e.g. `--json -` piped into a closed pipe).
    #[error("cannot write {what} to stdout: {}", io_reason(.cause))]
    Stdout {
        /// What was being written, e.g. `JSON`.
        what: &'static str,
        /// The operating-system error.
        cause: io::Error,
    },
    /// A value could not be serialised to JSON.
    #[error("cannot serialise JSON for {target}: {cause}")]
    Json {
        /// Where the JSON was going (a path or `-`).
        target: String,
        /// The serialiser's error.
        cause: serde_json::Error,
    },
    /// An output path or file name is not usable.
    #[error("invalid output file name {name:?}: {reason}")]
    InvalidFileName {
        /// The rejected name.
        name: String,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// An output path a command must not or cannot write (see [`OutputPlan`](super::OutputPlan)):
    /// an input of the command, a folder, a path under a file, or the same file twice.
    #[error("{flag} {}: {reason}", .path.display())]
    Target {
        /// The flag that named the path, e.g. `--json` or `--out DIR`.
        flag: String,
        /// The path as given.
        path: PathBuf,
        /// Why it is refused and what to do.
        reason: String,
    },
    /// One file of an [`OutputSet`](super::OutputSet) failed after others were already written.
    #[error("{failed} ({} other file(s) of this set were already written and are complete: {})", .written.len(), list_paths(.written))]
    PartialCommit {
        /// Files of the set that were written completely before the failure.
        written: Vec<PathBuf>,
        /// The failure (names the failed file).
        failed: Box<OutputError>,
    },
}

impl OutputError {
    /// Build an [`OutputError::Io`] for `path`.
    pub fn io(action: &'static str, path: impl Into<PathBuf>, cause: io::Error) -> Self {
        OutputError::Io {
            action,
            path: path.into(),
            cause,
        }
    }
}

/// A short lower-case reason for an I/O error, without the `(os error N)` suffix where known.
fn io_reason(e: &io::Error) -> String {
    use io::ErrorKind as K;
    let s = match e.kind() {
        K::PermissionDenied => "permission denied",
        K::NotFound => "no such file or directory",
        K::AlreadyExists => "a file with that name already exists",
        K::ReadOnlyFilesystem => "read-only file system",
        K::StorageFull => "no space left on device",
        K::QuotaExceeded => "disk quota exceeded",
        K::NotADirectory => "a component of the path is not a directory",
        K::IsADirectory => "it is a directory",
        K::BrokenPipe => "broken pipe (the reader closed early)",
        _ => return e.to_string(),
    };
    s.to_string()
}

fn list_paths(paths: &[PathBuf]) -> String {
    paths
        .iter()
        .map(|p| p.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}
