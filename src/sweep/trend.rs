//! DR across sweeps: a history file of merged-sweep summaries (one JSON line per sweep,
//! appended by `merge --history`); the trend chart drawn from it is in
//! [`crate::pages::trend`].

use super::{SweepError, SweepHeader, SweepRow};
use crate::time::days_of;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// DR over one scheme's points of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SchemeSummary {
    /// Scheme name.
    pub scheme: String,
    /// Points that ran.
    pub evaluated: usize,
    /// Points whose run failed.
    pub failed: usize,
    /// Best DR.
    pub best_dr: f64,
    /// Mean DR.
    pub mean_dr: f64,
    /// Id of the best point.
    pub best_point_id: String,
    /// The best point's amplitude (N), frequency (Hz) and placement (m).
    pub best_setting: [f64; 3],
}

/// One history line: a merged sweep's summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrendEntry {
    /// Date of the sweep, `YYYY-MM-DD`.
    pub date: String,
    /// Free label (e.g. the commit).
    pub label: Option<String>,
    /// The sweep's header.
    pub sweep: SweepHeader,
    /// Per scheme, in the grid's order.
    pub schemes: Vec<SchemeSummary>,
}

/// Summarise merged rows for the history.
pub fn summarise(
    header: &SweepHeader,
    rows: &[SweepRow],
    date: &str,
    label: Option<String>,
) -> TrendEntry {
    TrendEntry {
        date: date.to_string(),
        label,
        sweep: header.clone(),
        schemes: scheme_summaries(rows),
    }
}

/// Best and mean DR per scheme, schemes in order of first appearance.
pub fn scheme_summaries(rows: &[SweepRow]) -> Vec<SchemeSummary> {
    let mut schemes: Vec<SchemeSummary> = Vec::new();
    for r in rows {
        let pos = match schemes.iter().position(|s| s.scheme == r.scheme) {
            Some(p) => p,
            None => {
                schemes.push(SchemeSummary {
                    scheme: r.scheme.clone(),
                    evaluated: 0,
                    failed: 0,
                    best_dr: f64::NEG_INFINITY,
                    mean_dr: 0.0,
                    best_point_id: String::new(),
                    best_setting: [0.0; 3],
                });
                schemes.len() - 1
            }
        };
        let s = &mut schemes[pos];
        let Some(m) = &r.metrics else {
            s.failed += 1;
            continue;
        };
        s.evaluated += 1;
        s.mean_dr += m.drag_reduction;
        if m.drag_reduction > s.best_dr {
            s.best_dr = m.drag_reduction;
            s.best_point_id = r.point_id.clone();
            s.best_setting = [r.amplitude_n, r.frequency_hz, r.placement_m];
        }
    }
    for s in &mut schemes {
        s.mean_dr = if s.evaluated > 0 {
            s.mean_dr / s.evaluated as f64
        } else {
            0.0
        };
        if s.evaluated == 0 {
            s.best_dr = 0.0;
        }
    }
    schemes
}

/// The text of the history file `path` with `entry` appended as one line, to be written
/// atomically with the other outputs of a merge. The existing history must read back (a bad
/// line is an error before anything is written; a partial last line is dropped); a missing
/// file starts a new history.
pub fn history_with(path: &Path, entry: &TrendEntry) -> Result<String, SweepError> {
    let mut text = match crate::input_file::read_input_text(path) {
        Ok(text) => {
            parse_history(path, &text)?;
            text.rfind('\n')
                .map_or(String::new(), |i| text[..=i].to_string())
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => return Err(SweepError::io("read", path, e)),
    };
    text.push_str(&serde_json::to_string(entry).unwrap_or_default());
    text.push('\n');
    Ok(text)
}

/// Read a history file; a partial last line is ignored, any other bad line is an error.
pub fn read_history(path: &Path) -> Result<Vec<TrendEntry>, SweepError> {
    let text =
        crate::input_file::read_input_text(path).map_err(|e| SweepError::io("read", path, e))?;
    parse_history(path, &text)
}

/// The entries of the history text read from `path` (see [`read_history`]).
fn parse_history(path: &Path, text: &str) -> Result<Vec<TrendEntry>, SweepError> {
    let complete = text.rfind('\n').map_or("", |i| &text[..i]);
    let mut out = Vec::new();
    for (i, line) in complete
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let entry: TrendEntry = serde_json::from_str(line).map_err(|e| {
            SweepError::file(path, Some(i + 1), format!("not a sweep history entry: {e}"))
        })?;
        days_of(&entry.date).ok_or_else(|| {
            SweepError::file(
                path,
                Some(i + 1),
                format!("bad date `{}` (expected YYYY-MM-DD)", entry.date),
            )
        })?;
        out.push(entry);
    }
    Ok(out)
}
