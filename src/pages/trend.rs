//! The page of `hotadvisor sweep-trend`: the DR trend chart across sweeps (from the history
//! files of `merge --history`) and the table of every history entry.

use crate::report::{LineChart, Series, SeriesStyle};
use crate::sweep::trend::TrendEntry;
use crate::time::days_of;

/// Column headers of [`history_rows`].
pub const HISTORY_HEADERS: [&str; 7] = [
    "date",
    "label",
    "scenario",
    "scheme",
    "points",
    "best DR %",
    "mean DR %",
];

/// One row per entry and scheme: date, label, scenario, points, best and mean DR (%).
pub fn history_rows(entries: &[TrendEntry]) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    for e in entries {
        for s in &e.schemes {
            rows.push(vec![
                e.date.clone(),
                e.label.clone().unwrap_or_default(),
                e.sweep.scenario.clone(),
                s.scheme.clone(),
                s.evaluated.to_string(),
                format!("{:.2}", 100.0 * s.best_dr),
                format!("{:.2}", 100.0 * s.mean_dr),
            ]);
        }
    }
    rows
}

/// The trend chart: best and mean DR (%) per scheme against days since the first sweep, over
/// the entries of the newest entry's scenario and grid (others are counted in the note).
pub fn trend_chart(entries: &[TrendEntry]) -> (LineChart, Option<String>) {
    let mut sorted: Vec<&TrendEntry> = entries.iter().collect();
    sorted.sort_by_key(|e| days_of(&e.date).unwrap_or(0));
    let newest = sorted
        .last()
        .map(|e| (e.sweep.scenario_sha256.clone(), e.sweep.grid_id.clone()));
    let same: Vec<&TrendEntry> = sorted
        .iter()
        .copied()
        .filter(|e| Some((e.sweep.scenario_sha256.clone(), e.sweep.grid_id.clone())) == newest)
        .collect();
    let skipped = sorted.len() - same.len();
    let first_day = same.first().and_then(|e| days_of(&e.date)).unwrap_or(0);
    let first_date = same.first().map_or(String::new(), |e| e.date.clone());
    let scenario = same
        .first()
        .map_or(String::new(), |e| e.sweep.scenario.clone());
    let mut chart = LineChart::new(
        &format!("Drag reduction across sweeps: {scenario}"),
        &format!("Days since {first_date}"),
        "Drag reduction (%)",
    );
    let mut schemes: Vec<String> = Vec::new();
    for e in &same {
        for s in &e.schemes {
            if !schemes.contains(&s.scheme) {
                schemes.push(s.scheme.clone());
            }
        }
    }
    for scheme in &schemes {
        let pick = |best: bool| -> Vec<(f64, f64)> {
            same.iter()
                .filter_map(|e| {
                    let s = e
                        .schemes
                        .iter()
                        .find(|s| &s.scheme == scheme && s.evaluated > 0)?;
                    let x = (days_of(&e.date)? - first_day) as f64;
                    Some((x, 100.0 * if best { s.best_dr } else { s.mean_dr }))
                })
                .collect()
        };
        chart.series.push(Series::new(
            &format!("best DR, {scheme} (%)"),
            pick(true),
            SeriesStyle::Line,
        ));
        chart.series.push(Series::new(
            &format!("mean DR, {scheme} (%)"),
            pick(false),
            SeriesStyle::Dashed,
        ));
    }
    let note = (skipped > 0)
        .then(|| format!("{skipped} history entr(ies) of other scenarios or grids are not drawn"));
    (chart, note)
}
