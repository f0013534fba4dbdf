//! Reading a sweep file back: the header, the rows with their line numbers and exact text,
//! and whether a partial last line (from a hard kill) was dropped.

use super::{SweepError, SweepHeader, SweepRow};
use crate::limits::SWEEP_POINTS;
use std::path::{Path, PathBuf};

/// One row as read: parsed, with its 1-based line number and its exact text.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepLine {
    /// 1-based line number in the file.
    pub line: usize,
    /// The row.
    pub row: SweepRow,
    /// The line's text, without the newline.
    pub text: String,
}

/// A sweep file as read.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepFile {
    /// Where it was read from.
    pub path: PathBuf,
    /// The header (`None` for a file without one complete line).
    pub header: Option<SweepHeader>,
    /// The complete rows, in file order.
    pub rows: Vec<SweepLine>,
    /// Bytes up to the end of the last complete line.
    pub complete_len: u64,
    /// Line number of a partial last line that was dropped (no trailing newline).
    pub dropped_partial_line: Option<usize>,
}

impl SweepFile {
    /// Read and check a sweep file. A partial last line is dropped (and reported in
    /// `dropped_partial_line`); any other unreadable line is an error naming the line.
    pub fn read(path: &Path) -> Result<SweepFile, SweepError> {
        let bytes =
            crate::input_file::read_input(path).map_err(|e| SweepError::io("read", path, e))?;
        let complete_len = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        let at = |line: usize, message: String| SweepError::file(path, Some(line), message);
        let text = std::str::from_utf8(&bytes[..complete_len]).map_err(|e| {
            SweepError::file(
                path,
                None,
                format!(
                    "not UTF-8 text (invalid byte at offset {}): not a sweep file",
                    e.valid_up_to()
                ),
            )
        })?;
        let lines: Vec<&str> = text.lines().collect();
        let dropped_partial_line = (complete_len < bytes.len()).then_some(lines.len() + 1);
        let mut file = SweepFile {
            path: path.to_path_buf(),
            header: None,
            rows: Vec::with_capacity(lines.len().saturating_sub(1)),
            complete_len: complete_len as u64,
            dropped_partial_line,
        };
        let Some((first, rest)) = lines.split_first() else {
            return Ok(file);
        };
        let header: SweepHeader = serde_json::from_str(first)
            .map_err(|e| at(1, format!("not a hotadvisor sweep header ({e}); sweep files start with {{\"hotadvisor_sweep\":1,...}}")))?;
        if header.hotadvisor_sweep != super::header::FORMAT_VERSION {
            return Err(at(
                1,
                format!(
                    "sweep file format {} is not supported (this hotadvisor reads format 1)",
                    header.hotadvisor_sweep
                ),
            ));
        }
        if SWEEP_POINTS.check(header.points).is_err() {
            return Err(at(
                1,
                format!(
                    "the header's `points` is {}: a sweep has {}",
                    header.points,
                    SWEEP_POINTS.help(SWEEP_POINTS.what)
                ),
            ));
        }
        for (i, text) in rest.iter().enumerate() {
            let line = i + 2;
            let row = SweepRow::from_line(text).map_err(|m| at(line, m))?;
            if row.index >= header.points {
                return Err(at(
                    line,
                    format!(
                        "point index {} is outside the grid of {} points",
                        row.index, header.points
                    ),
                ));
            }
            file.rows.push(SweepLine {
                line,
                row,
                text: text.to_string(),
            });
        }
        file.header = Some(header);
        Ok(file)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = r#"{"hotadvisor_sweep":1,"tool_version":"0.1.0","scenario":"w","scenario_sha256":"ab","grid":"g","grid_id":"12","points":4,"shard":null,"run":"reduced"}"#;
    const ROW: &str = r#"{"index":1,"point_id":"ff","scheme":"dahl","amplitude_N":1.0,"frequency_Hz":2.0,"placement_m":3.0,"error":"x"}"#;

    fn read(text: &str) -> Result<SweepFile, SweepError> {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.jsonl");
        std::fs::write(&path, text).unwrap();
        SweepFile::read(&path)
    }

    #[test]
    fn partial_last_line_is_dropped() {
        let f = read(&format!("{HEADER}\n{ROW}\n{}", &ROW[..20])).unwrap();
        assert_eq!(f.rows.len(), 1);
        assert_eq!(f.rows[0].line, 2);
        assert_eq!(f.dropped_partial_line, Some(3));
        assert_eq!(f.complete_len as usize, HEADER.len() + ROW.len() + 2);
        let empty = read(&HEADER[..10]).unwrap();
        assert!(
            empty.header.is_none()
                && empty.complete_len == 0
                && empty.dropped_partial_line == Some(1)
        );
    }

    #[test]
    fn bad_lines_are_errors_naming_the_line() {
        let e = read(&format!("{HEADER}\n{ROW}\n{{garbage\n{ROW}\n"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("s.jsonl line 3: not a sweep row"), "{e}");
        let e = read("a,b,c\n1,2,3\n").unwrap_err().to_string();
        assert!(e.contains("line 1: not a hotadvisor sweep header"), "{e}");
        let e = read(&format!(
            "{HEADER}\n{}\n",
            ROW.replace("\"index\":1", "\"index\":9")
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("line 2: point index 9 is outside the grid of 4 points"),
            "{e}"
        );
    }
}
