//! Joining shard outputs into one sweep in point order, checking that they are one sweep.

use super::{Grid, SweepError, SweepFile, SweepHeader, SweepLine, SweepPoint, SweepRow};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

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
/// first file that differs), rows in point order. Every row is checked against the grid its
/// header claims ([`Grid::check_row`]; for a listed sweep, its parameters must give its
/// `point_id`, and a complete merge must give the header's `grid_id`), so an edited row is an
/// error naming its file and line. Identical duplicates are dropped with a
/// note; duplicates with different results are an error naming both places. Missing points
/// are listed in [`Merged::missing`] (the caller decides whether that is an error).
pub fn merge(paths: &[PathBuf]) -> Result<Merged, SweepError> {
    let mut header: Option<(SweepHeader, PathBuf)> = None;
    let mut notes = Vec::new();
    let mut by_index: BTreeMap<usize, (SweepLine, PathBuf)> = BTreeMap::new();
    let mut duplicates = 0;
    // The grid of the headers' `grid` description (`None` for a listed sweep), built once.
    let mut grid: Option<(String, Option<Grid>)> = None;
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
            notes.push(format!("{}: dropped the partial last line {line} (a killed sweep); resume that shard's sweep to complete it", path.display()));
        }
        if grid.as_ref().is_none_or(|(text, _)| *text != h.grid) {
            grid = Some((h.grid.clone(), claimed_grid(path, &h)?));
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
        let claimed = grid.as_ref().and_then(|(_, g)| g.as_ref());
        for l in file.rows {
            match claimed {
                Some(g) => g.check_row(&l.row),
                None => SweepPoint::of_row(&l.row).map(|_| ()),
            }
            .map_err(|m| SweepError::file(path, Some(l.line), m))?;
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
    if missing.is_empty() {
        // Every row's `point_id` was checked against its parameters above.
        let id = super::grid::grid_id(by_index.values().map(|(l, _)| l.row.point_id.as_str()));
        if id != header.grid_id {
            return Err(SweepError::Inconsistent(format!(
                "the rows' points give grid id {id}, but the headers say {}: a row was edited or the files are from another grid",
                header.grid_id
            )));
        }
    }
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

/// The factorial grid `header` describes, checked against its `grid_id` and `points`; `None`
/// for a listed sweep.
fn claimed_grid(path: &Path, header: &SweepHeader) -> Result<Option<Grid>, SweepError> {
    let bad = |m: String| {
        SweepError::file(
            path,
            Some(1),
            format!("the header's grid `{}`: {m}", header.grid),
        )
    };
    let Some(grid) = Grid::from_description(&header.grid).map_err(bad)? else {
        return Ok(None);
    };
    if grid.id != header.grid_id || grid.len() != header.points {
        return Err(bad(format!(
            "it has {} points with grid id {}, but the header says {} points with grid id {} (an edited header?)",
            grid.len(),
            grid.id,
            header.points,
            header.grid_id
        )));
    }
    Ok(Some(grid))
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
