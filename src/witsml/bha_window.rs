//! The time window a string was in the hole (issue 21 item 5): from the `dTimStart` of the
//! bhaRun that ran the tubular to its `dTimStop`, else to the next bhaRun's `dTimStart` (the
//! next string went in), as the `[operation] string_in_hole` key of an imported scenario.

use super::BhaRun;

/// (start, end) in s since the Unix epoch of the bhaRun running tubular `tubular_uid`;
/// `None` without such a run with a start and an end.
pub fn string_window(runs: &[BhaRun], tubular_uid: &str) -> Option<(f64, f64)> {
    let run = runs
        .iter()
        .filter(|r| r.tubular_uid == tubular_uid)
        .find(|r| r.start_s.is_some())?;
    let start = run.start_s?;
    let end = run.stop_s.or_else(|| {
        runs.iter()
            .filter_map(|r| r.start_s)
            .filter(|&s| s > start)
            .min_by(f64::total_cmp)
    })?;
    Some((start, end))
}
