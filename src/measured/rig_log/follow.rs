//! A rig log followed as it grows (`monitor --follow`, MODEL.md Section 16).
//!
//! One CSV or LAS file is read by the bytes appended since the last poll: the follower keeps
//! the byte offset and line number after the last whole line read, and the time of the last
//! row; a partial last line waits for its newline. The rows are those a read of the whole file
//! gives (the same row reader; checked by `tests/monitor.rs`). A file that shrank or was
//! replaced (another inode) is read again from the start, with a note; the monitor then skips
//! the rows it already has. WITSML parts or a folder, and a wrapped LAS file (rows spanning
//! lines), are read whole again when a file's length or modification time changes.

use super::text::TextLog;
use super::{expand, read_rig_log, RigLog};
use crate::measured::error::MeasuredError;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::time::SystemTime;

/// A rig log followed as it grows: [`RigLogFollower::open`] reads what is there,
/// [`RigLogFollower::poll`] what came since.
pub struct RigLogFollower {
    paths: Vec<PathBuf>,
    mode: Mode,
}

/// What a poll found.
#[derive(Debug)]
pub struct FollowUpdate {
    /// The new rows; after a read from the start, every row (a monitor skips the rows not
    /// later than its last).
    pub rows: RigLog,
    /// Why the log was read again from the start, if it was.
    pub note: Option<String>,
}

/// (file, length in bytes, modification time) of every file followed.
type Signature = Vec<(PathBuf, u64, Option<SystemTime>)>;

enum Mode {
    /// One CSV or LAS file read by its appended lines.
    Appended(Growing),
    /// Read whole again when the signature changes.
    Whole(Signature),
}

/// One file read up to its last whole line.
struct Growing {
    path: PathBuf,
    layout: TextLog,
    /// Bytes of the whole lines read.
    read_bytes: u64,
    /// The file's length at the last read (a partial line waits until it grows).
    seen_bytes: u64,
    /// 1-based line number of the next line.
    next_line: usize,
    /// Time of the last row read (s).
    last_time_s: Option<f64>,
    /// (device, inode) of the file read.
    identity: Option<(u64, u64)>,
}

/// What a poll of a growing file found.
enum Grown {
    Nothing,
    Rows(RigLog),
    /// The file must be read again from the start, for this reason.
    Restart(String),
}

impl RigLogFollower {
    /// Starts following `paths` (as [`read_rig_log`] takes them); returns the follower and the
    /// log as it is now (for one CSV or LAS file, up to its last whole line).
    pub fn open(paths: &[PathBuf]) -> Result<(RigLogFollower, RigLog), MeasuredError> {
        let seen = signature(paths);
        let files = expand(paths)?;
        if let [one] = files.as_slice() {
            if !crate::measured::is_witsml(one) {
                let (growing, log) = Growing::open(one)?;
                let mode = if growing.layout.appendable() {
                    Mode::Appended(growing)
                } else {
                    Mode::Whole(seen)
                };
                let paths = paths.to_vec();
                return Ok((RigLogFollower { paths, mode }, log));
            }
        }
        let log = read_rig_log(paths)?;
        let mode = Mode::Whole(seen);
        let paths = paths.to_vec();
        Ok((RigLogFollower { paths, mode }, log))
    }

    /// The rows that came since the last poll, `None` when nothing changed.
    pub fn poll(&mut self) -> Result<Option<FollowUpdate>, MeasuredError> {
        match &mut self.mode {
            Mode::Appended(growing) => match growing.poll()? {
                Grown::Nothing => Ok(None),
                Grown::Rows(rows) => Ok(Some(FollowUpdate { rows, note: None })),
                Grown::Restart(note) => {
                    let (fresh, rows) = RigLogFollower::open(&self.paths)?;
                    *self = fresh;
                    Ok(Some(FollowUpdate {
                        rows,
                        note: Some(note),
                    }))
                }
            },
            Mode::Whole(seen) => {
                let now = signature(&self.paths);
                if now == *seen {
                    return Ok(None);
                }
                *seen = now;
                let rows = read_rig_log(&self.paths)?;
                Ok(Some(FollowUpdate { rows, note: None }))
            }
        }
    }
}

impl Growing {
    /// Reads `path` up to its last whole line.
    fn open(path: &Path) -> Result<(Growing, RigLog), MeasuredError> {
        let io = |source| MeasuredError::Io {
            path: path.to_path_buf(),
            source,
        };
        // Identity first: a file replaced between the two is read again at the next poll.
        let identity = identity(&std::fs::metadata(path).map_err(io)?);
        let bytes = crate::input_file::read_input(path).map_err(io)?;
        let whole = whole_lines(&bytes);
        let text = text_of(whole, 0, path)?;
        let (layout, log) = TextLog::read(text, path)?;
        let growing = Growing {
            path: path.to_path_buf(),
            layout,
            read_bytes: whole.len() as u64,
            seen_bytes: bytes.len() as u64,
            next_line: 1 + newlines(whole),
            last_time_s: log.time_s.last().copied(),
            identity,
        };
        Ok((growing, log))
    }

    /// Reads the whole lines appended since the last read.
    fn poll(&mut self) -> Result<Grown, MeasuredError> {
        let io = |source| MeasuredError::Io {
            path: self.path.clone(),
            source,
        };
        if !std::fs::metadata(&self.path).map_err(io)?.is_file() {
            // A FIFO or device put in the file's place would block the open.
            return Err(io(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "is no longer a regular file",
            )));
        }
        let mut file = std::fs::File::open(&self.path).map_err(io)?;
        let meta = file.metadata().map_err(io)?;
        let name = self.path.display();
        if identity(&meta) != self.identity {
            return Ok(Grown::Restart(format!(
                "{name} was replaced by another file: read again from the start"
            )));
        }
        if meta.len() < self.read_bytes {
            return Ok(Grown::Restart(format!(
                "{name} shrank from {} to {} bytes: read again from the start",
                self.read_bytes,
                meta.len()
            )));
        }
        if meta.len() == self.seen_bytes {
            return Ok(Grown::Nothing);
        }
        file.seek(SeekFrom::Start(self.read_bytes)).map_err(io)?;
        let mut bytes = Vec::new();
        file.read_to_end(&mut bytes).map_err(io)?;
        self.seen_bytes = self.read_bytes + bytes.len() as u64;
        let whole = whole_lines(&bytes);
        if whole.is_empty() {
            return Ok(Grown::Nothing);
        }
        let text = text_of(whole, self.read_bytes, &self.path)?;
        let rows = self.layout.more(text, self.next_line, self.last_time_s)?;
        self.read_bytes += whole.len() as u64;
        self.next_line += newlines(whole);
        if let Some(&t) = rows.time_s.last() {
            self.last_time_s = Some(t);
        }
        Ok(if rows.is_empty() {
            Grown::Nothing
        } else {
            Grown::Rows(rows)
        })
    }
}

/// `bytes` up to and with its last newline (empty without one).
fn whole_lines(bytes: &[u8]) -> &[u8] {
    bytes
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(&[][..], |end| &bytes[..=end])
}

fn newlines(bytes: &[u8]) -> usize {
    bytes.iter().filter(|&&b| b == b'\n').count()
}

/// `bytes` (read from byte `offset` of `path` on) as text.
fn text_of<'a>(bytes: &'a [u8], offset: u64, path: &Path) -> Result<&'a str, MeasuredError> {
    std::str::from_utf8(bytes).map_err(|e| MeasuredError::NotText {
        source_name: path.display().to_string(),
        offset: offset as usize + e.valid_up_to(),
    })
}

/// (device, inode) of a file: another value means the file was replaced.
#[cfg(unix)]
fn identity(meta: &std::fs::Metadata) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    Some((meta.dev(), meta.ino()))
}

#[cfg(not(unix))]
fn identity(_meta: &std::fs::Metadata) -> Option<(u64, u64)> {
    None
}

/// (length, modification time) of every file of `paths` (folders expanded).
fn signature(paths: &[PathBuf]) -> Signature {
    expand(paths)
        .unwrap_or_default()
        .into_iter()
        .map(|p| {
            let meta = std::fs::metadata(&p).ok();
            let len = meta.as_ref().map_or(0, |m| m.len());
            let modified = meta.and_then(|m| m.modified().ok());
            (p, len, modified)
        })
        .collect()
}
