//! Append-only JSON-lines files (the monitor's `readings.jsonl` and `alarms.jsonl`): each
//! line is written whole, by one `write` of the full line with its newline, then flushed, so
//! a process killed at any moment leaves whole lines and at most one torn last line. Opening
//! a file finds its complete lines and cuts a torn last line off (it is written again).

use super::OutputError;
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// An open JSON-lines file.
pub struct JsonlFile {
    file: File,
    path: PathBuf,
    /// Complete lines in the file.
    pub lines: usize,
}

/// What [`JsonlFile::open`] found.
pub struct Existing {
    /// The complete lines already in the file, without their newlines.
    pub lines: Vec<String>,
    /// Bytes of a torn last line that were cut off.
    pub torn_bytes: usize,
}

impl JsonlFile {
    /// Opens (or creates) `path` for appending; returns its complete lines and cuts a torn
    /// last line (one without its newline) off.
    pub fn open(path: &Path) -> Result<(JsonlFile, Existing), OutputError> {
        let io = |action, e| OutputError::io(action, path, e);
        let mut file = OpenOptions::new()
            .read(true)
            .append(true)
            .create(true)
            .open(path)
            .map_err(|e| io("open", e))?;
        let mut text = String::new();
        file.read_to_string(&mut text).map_err(|e| io("read", e))?;
        let whole = text.rfind('\n').map_or(0, |p| p + 1);
        let torn_bytes = text.len() - whole;
        if torn_bytes > 0 {
            file.set_len(whole as u64).map_err(|e| io("truncate", e))?;
            file.seek(SeekFrom::End(0)).map_err(|e| io("seek", e))?;
        }
        let lines: Vec<String> = text[..whole].lines().map(str::to_string).collect();
        Ok((
            JsonlFile {
                file,
                path: path.to_path_buf(),
                lines: lines.len(),
            },
            Existing { lines, torn_bytes },
        ))
    }

    /// Appends one line (`line` without a newline): one write of the whole line, then flush.
    pub fn append(&mut self, line: &str) -> Result<(), OutputError> {
        let mut bytes = Vec::with_capacity(line.len() + 1);
        bytes.extend_from_slice(line.as_bytes());
        bytes.push(b'\n');
        self.file
            .write_all(&bytes)
            .and_then(|()| self.file.flush())
            .map_err(|e| OutputError::io("append to", &self.path, e))?;
        self.lines += 1;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_torn_last_line_is_cut_and_whole_lines_kept() {
        let dir = std::env::temp_dir().join(format!("jsonl-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.jsonl");
        std::fs::write(&path, "{\"a\":1}\n{\"a\":2}\n{\"a\"").unwrap();
        let (mut f, existing) = JsonlFile::open(&path).unwrap();
        assert_eq!(existing.lines, vec!["{\"a\":1}", "{\"a\":2}"]);
        assert_eq!(existing.torn_bytes, 4);
        f.append("{\"a\":3}").unwrap();
        drop(f);
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "{\"a\":1}\n{\"a\":2}\n{\"a\":3}\n"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
