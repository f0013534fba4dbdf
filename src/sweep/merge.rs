//! Joining shard outputs into one sweep in point order, checking that they are one sweep.

use super::{SweepError, SweepFile, SweepHeader, SweepLine, SweepRow};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The merged sweep, ready to write.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// The common header, with `shard: None`.
    pub header: SweepHeader,
    /// The rows in point order.
    pub rows: Vec<SweepRow>,
    /// Indices of grid points no input has.
    pub missing: Vec<usize>,
    /// Notes for the user: dropped identical duplicates, dropped partial lines.
    pub notes: Vec<String>,
    text: String,
}

impl Merged {
    /// The merged file's text: the header line, then every row's line as read, in point order.
    pub fn text(&self) -> &str {
        &self.text
    }
}

/// Merge sweep files: same scenario hash, grid, run length and version (an error names the
/// first file that differs), rows in point order. Identical duplicates are dropped with a
/// note; duplicates with different results are an error naming both places. Missing points
/// are listed in [`Merged::missing`] (the caller decides whether that is an error).
pub fn merge(paths: &[PathBuf]) -> Result<Merged, SweepError> {
    let mut header: Option<(SweepHeader, PathBuf)> = None;
    let mut notes = Vec::new();
    let mut by_index: BTreeMap<usize, (SweepLine, PathBuf)> = BTreeMap::new();
    let mut duplicates = 0;
    for path in paths {
        let file = SweepFile::read(path)?;
        let Some(h) = file.header else {
            return Err(SweepError::file(
                path,
                None,
                "empty: no header line (was the sweep killed before it started?)",
            ));
        };
        if let Some(line) = file.dropped_partial_line {
            notes.push(format!("{}: dropped the partial last line {line} (a killed sweep); rerun that shard with --resume to complete it", path.display()));
        }
        match &header {
            None => header = Some((h, path.clone())),
            Some((first, first_path)) => {
                if let Some(diff) = first.difference(&h, true) {
                    return Err(SweepError::file(
                        path,
                        Some(1),
                        format!(
                            "not from the same sweep as {}: {diff}",
                            first_path.display()
                        ),
                    ));
                }
            }
        }
        for l in file.rows {
            if let Some((seen, seen_path)) = by_index.get(&l.row.index) {
                if seen.text != l.text {
                    return Err(SweepError::Inconsistent(format!(
                        "conflicting results for point {} (id {}): {} line {} and {} line {} differ",
                        l.row.index,
                        l.row.point_id,
                        seen_path.display(),
                        seen.line,
                        path.display(),
                        l.line
                    )));
                }
                duplicates += 1;
                continue;
            }
            by_index.insert(l.row.index, (l, path.clone()));
        }
    }
    let Some((mut header, _)) = header else {
        return Err(SweepError::Inconsistent("no input files to merge".into()));
    };
    if duplicates > 0 {
        notes.push(format!(
            "dropped {duplicates} duplicate row(s) with identical results"
        ));
    }
    header.shard = None;
    let missing: Vec<usize> = (0..header.points)
        .filter(|i| !by_index.contains_key(i))
        .collect();
    let mut text = serde_json::to_string(&header).unwrap_or_default() + "\n";
    let mut rows = Vec::with_capacity(by_index.len());
    for (l, _) in by_index.into_values() {
        text.push_str(&l.text);
        text.push('\n');
        rows.push(l.row);
    }
    Ok(Merged {
        header,
        rows,
        missing,
        notes,
        text,
    })
}

/// Compact text of sorted indices: `3, 7, 10-19`.
pub fn index_ranges(indices: &[usize]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < indices.len() {
        let mut j = i;
        while j + 1 < indices.len() && indices[j + 1] == indices[j] + 1 {
            j += 1;
        }
        parts.push(if j == i {
            indices[i].to_string()
        } else {
            format!("{}-{}", indices[i], indices[j])
        });
        i = j + 1;
    }
    parts.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_compact() {
        assert_eq!(index_ranges(&[3, 7, 10, 11, 12, 19]), "3, 7, 10-12, 19");
        assert_eq!(index_ranges(&[]), "");
    }
}
