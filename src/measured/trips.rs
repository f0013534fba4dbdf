//! Trip segmentation of a time log (hook load, bit depth, flow, rotary speed): which rows are
//! the string moving steadily in or out of the hole on the elevator, grouped into trips.
//!
//! A row is kept when:
//! - the bit depth is valid (finite, ≥ 0) at it and its two neighbours, and the time steps to
//!   them are at most `max_step_s`;
//! - it is **steady moving**: the backward and forward bit-depth rates have the same sign,
//!   each between `min_speed` and `max_speed` (a BITDEP jump is faster than any trip), the
//!   smaller at least half the larger. The sign gives the direction (bit depth increasing =
//!   trip in). `RigActivityCode` is not used: on Volve F-4 it says "tripping in" while tubing
//!   is pulled;
//! - no flow (`FLOWIN` ≤ `max_flow`), no rotation (`SURF_RPM` ≤ `max_rotary`: 5 rpm by
//!   default, above the 0.23 rpm creep the Volve store flags as rotating);
//! - not in slips: `INSLIPS_STATUS` is not 1 where the log has it, and the hook load is more
//!   than `slips_margin` above the block weight (an empty hook reads the block weight).
//!
//! Kept rows in time order form runs of one direction; a run ends at a direction change or a
//! gap longer than `max_gap_s`. A run shorter than `min_run_rows` between two runs of the
//! other direction (a short slack-off to set the slips during a trip out) is dropped,
//! adjacent runs of one direction then merge (within `max_gap_s`: a trip pulls a joint or a
//! stand, sets the slips, makes the connection, and moves again), and trips with fewer than
//! `min_points` rows are dropped.

use super::bins::median;

/// The direction the string moves in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TripDirection {
    /// Pulling out of hole (pick-up): friction acts downhole, hook load above free hanging.
    TripOut,
    /// Running in hole (slack-off): friction acts uphole, hook load below free hanging.
    TripIn,
}

impl TripDirection {
    /// `trip_out` / `trip_in`, as in JSON.
    pub fn name(self) -> &'static str {
        match self {
            TripDirection::TripOut => "trip_out",
            TripDirection::TripIn => "trip_in",
        }
    }
}

/// The channels of a time log, SI, one value per row (NaN = missing).
#[derive(Debug, Clone, Copy)]
pub struct TripChannels<'a> {
    /// Time (s).
    pub time_s: &'a [f64],
    /// Bit depth (m MD).
    pub bit_md_m: &'a [f64],
    /// Hook load (N).
    pub hook_load_n: &'a [f64],
    /// Flow rate in (m³/s), if logged.
    pub flow_m3_per_s: Option<&'a [f64]>,
    /// Surface rotary speed (rev/s), if logged.
    pub rotary_rev_per_s: Option<&'a [f64]>,
    /// In-slips status (1 = in slips), if logged.
    pub in_slips: Option<&'a [f64]>,
}

/// Thresholds of [`segment_trips`] (SI).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TripOptions {
    /// Slowest steady movement (m/s); default 0.05.
    pub min_speed_m_per_s: f64,
    /// Fastest plausible movement (m/s); a faster change of bit depth is a jump; default 2.
    pub max_speed_m_per_s: f64,
    /// Longest time step between rows used for a rate (s); default 60.
    pub max_step_s: f64,
    /// Largest flow rate of a kept row (m³/s); default 5e-4 (30 L/min).
    pub max_flow_m3_per_s: f64,
    /// Largest surface rotary speed of a kept row (rev/s); default 5 rpm.
    pub max_rotary_rev_per_s: f64,
    /// Block weight (N): the empty-hook reading.
    pub block_weight_n: f64,
    /// A row within this much of the block weight is in slips (N); default 50 kN.
    pub slips_margin_n: f64,
    /// Longest gap inside a trip (s); default 2400.
    pub max_gap_s: f64,
    /// Shortest run of one direction kept inside a trip (rows); default 3.
    pub min_run_rows: usize,
    /// Fewest rows of a trip; default 10.
    pub min_points: usize,
}

impl TripOptions {
    /// The defaults with the given block weight (N).
    pub fn with_block_weight(block_weight_n: f64) -> Self {
        TripOptions {
            min_speed_m_per_s: 0.05,
            max_speed_m_per_s: 2.0,
            max_step_s: 60.0,
            max_flow_m3_per_s: 5e-4,
            max_rotary_rev_per_s: 5.0 / 60.0,
            block_weight_n,
            slips_margin_n: 50e3,
            max_gap_s: 2400.0,
            min_run_rows: 3,
            min_points: 10,
        }
    }
}

/// One kept row.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TripSample {
    /// Row in the log.
    pub row: usize,
    /// Time (s).
    pub time_s: f64,
    /// Bit depth (m MD).
    pub bit_md_m: f64,
    /// Hook load (N).
    pub hook_load_n: f64,
}

/// What names a trip: its number, direction, and time and bit-depth span (shared by the
/// segment and by every result about it).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TripSpan {
    /// 1-based number, in time order (how a caller picks segments).
    pub number: usize,
    /// Direction.
    pub direction: TripDirection,
    /// First kept row's time (s since the Unix epoch).
    pub start_s: f64,
    /// Last kept row's time (s since the Unix epoch).
    pub end_s: f64,
    /// Bit depth at the start (m MD).
    pub bit_md_from_m: f64,
    /// Bit depth at the end (m MD).
    pub bit_md_to_m: f64,
}

/// One trip: kept rows of one direction.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TripSegment {
    /// Number, direction and spans.
    #[serde(flatten)]
    pub span: TripSpan,
    /// The kept rows, in time order.
    pub samples: Vec<TripSample>,
}

/// Why rows were not kept (a row counts under the first reason that applies).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct DropCounts {
    /// Missing hook load or bit depth, negative bit depth, or a time gap.
    pub invalid: usize,
    /// Stationary, accelerating or jumping bit depth.
    pub not_steady: usize,
    /// Flow above the threshold.
    pub flow: usize,
    /// Rotation above the threshold.
    pub rotation: usize,
    /// In slips.
    pub in_slips: usize,
    /// In a run or trip too short to keep.
    pub short: usize,
}

/// The trips found in a log.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Segmentation {
    /// Rows in the log.
    pub rows: usize,
    /// The trips, in time order.
    pub segments: Vec<TripSegment>,
    /// Rows not kept, by reason.
    pub dropped: DropCounts,
    /// The thresholds used.
    pub options: TripOptions,
}

/// Why the trip `span` was not made with the scenario's string, if it was not: a trip counts
/// as made with the string in the hole when it lies wholly inside the string's time window
/// `(start, end)` (s since the Unix epoch; the scenario's `operation.string_in_hole`).
pub fn other_string_reason(span: &TripSpan, window: (f64, f64)) -> Option<String> {
    let inside = span.start_s >= window.0 && span.end_s <= window.1;
    (!inside).then(|| {
        format!(
            "made with another string: outside the scenario's string_in_hole window {} to {}",
            crate::time::format_iso8601(window.0),
            crate::time::format_iso8601(window.1)
        )
    })
}

/// Finds the trips of a time log (see the module documentation).
pub fn segment_trips(ch: &TripChannels, opt: &TripOptions) -> Segmentation {
    let mut dropped = DropCounts::default();
    let kept = kept_rows(ch, opt, &mut dropped);
    let runs = runs_of(&kept, ch.time_s, opt.max_gap_s);
    let trips = trips_of(&runs, ch.time_s, opt, &mut dropped);
    let segments = segments_of(trips, ch, opt.min_points, &mut dropped);
    Segmentation {
        rows: ch.time_s.len(),
        segments,
        dropped,
        options: *opt,
    }
}

/// The rows kept (valid, steady moving, no flow, no rotation, not in slips), each with the
/// direction the string moves in; every other row counted in `dropped` under its first reason.
fn kept_rows(
    ch: &TripChannels,
    opt: &TripOptions,
    dropped: &mut DropCounts,
) -> Vec<(usize, TripDirection)> {
    let n = ch.time_s.len();
    let valid = |i: usize| {
        let d = ch.bit_md_m[i];
        d.is_finite() && d >= 0.0 && ch.hook_load_n[i].is_finite() && ch.time_s[i].is_finite()
    };
    let above = |c: Option<&[f64]>, i: usize, limit: f64| c.is_some_and(|c| c[i] > limit);
    let mut kept: Vec<(usize, TripDirection)> = Vec::new();
    for i in 0..n {
        if i == 0 || i + 1 == n || !(valid(i - 1) && valid(i) && valid(i + 1)) {
            dropped.invalid += 1;
            continue;
        }
        let (dt_b, dt_f) = (
            ch.time_s[i] - ch.time_s[i - 1],
            ch.time_s[i + 1] - ch.time_s[i],
        );
        if !(dt_b > 0.0 && dt_f > 0.0 && dt_b <= opt.max_step_s && dt_f <= opt.max_step_s) {
            dropped.invalid += 1;
            continue;
        }
        let v_b = (ch.bit_md_m[i] - ch.bit_md_m[i - 1]) / dt_b;
        let v_f = (ch.bit_md_m[i + 1] - ch.bit_md_m[i]) / dt_f;
        if !is_steady(v_b, v_f, opt) {
            dropped.not_steady += 1;
        } else if above(ch.flow_m3_per_s, i, opt.max_flow_m3_per_s) {
            dropped.flow += 1;
        } else if above(ch.rotary_rev_per_s, i, opt.max_rotary_rev_per_s) {
            dropped.rotation += 1;
        } else if ch.in_slips.is_some_and(|s| s[i] == 1.0)
            || ch.hook_load_n[i] <= opt.block_weight_n + opt.slips_margin_n
        {
            dropped.in_slips += 1;
        } else {
            let direction = if v_b > 0.0 {
                TripDirection::TripIn
            } else {
                TripDirection::TripOut
            };
            kept.push((i, direction));
        }
    }
    kept
}

/// Whether the backward and forward bit-depth rates `v_b`, `v_f` (m/s) are steady movement:
/// the same sign, each between the slowest and fastest speed, the smaller at least half the
/// larger.
fn is_steady(v_b: f64, v_f: f64, opt: &TripOptions) -> bool {
    let (slow, fast) = (v_b.abs().min(v_f.abs()), v_b.abs().max(v_f.abs()));
    v_b * v_f > 0.0
        && slow >= opt.min_speed_m_per_s
        && fast <= opt.max_speed_m_per_s
        && slow >= 0.5 * fast
}

/// The trips made of `runs`: a short run between two runs of the other direction (a blip)
/// dropped (counted in `dropped`), adjacent runs of one direction within `max_gap_s` merged.
fn trips_of(
    runs: &[Vec<(usize, TripDirection)>],
    time_s: &[f64],
    opt: &TripOptions,
    dropped: &mut DropCounts,
) -> Vec<Vec<(usize, TripDirection)>> {
    let gap = |a: &[(usize, TripDirection)], b: &[(usize, TripDirection)]| {
        time_s[b[0].0] - time_s[a[a.len() - 1].0]
    };
    // A short run whose neighbours (within the gap) both go the other way is a blip.
    let blip = |k: usize| {
        let run = &runs[k];
        let other = |j: usize, before: bool| {
            let (a, b) = if before {
                (&runs[j], run)
            } else {
                (run, &runs[j])
            };
            runs[j][0].1 != run[0].1 && gap(a, b) <= opt.max_gap_s
        };
        run.len() < opt.min_run_rows
            && k > 0
            && k + 1 < runs.len()
            && other(k - 1, true)
            && other(k + 1, false)
    };
    let mut trips: Vec<Vec<(usize, TripDirection)>> = Vec::new();
    for (k, run) in runs.iter().enumerate() {
        if blip(k) {
            dropped.short += run.len();
            continue;
        }
        match trips.last_mut() {
            Some(last) if last[0].1 == run[0].1 && gap(last, run) <= opt.max_gap_s => {
                last.extend(run.iter().copied())
            }
            _ => trips.push(run.clone()),
        }
    }
    trips
}

/// The numbered segments of `trips` with at least `min_points` rows (the rows of shorter ones
/// counted in `dropped`).
fn segments_of(
    trips: Vec<Vec<(usize, TripDirection)>>,
    ch: &TripChannels,
    min_points: usize,
    dropped: &mut DropCounts,
) -> Vec<TripSegment> {
    trips
        .into_iter()
        .filter(|t| {
            let keep = t.len() >= min_points;
            if !keep {
                dropped.short += t.len();
            }
            keep
        })
        .enumerate()
        .map(|(k, rows)| segment(k + 1, &rows, ch))
        .collect()
}

/// Trip `number` made of the kept `rows` of one direction.
fn segment(number: usize, rows: &[(usize, TripDirection)], ch: &TripChannels) -> TripSegment {
    let samples: Vec<TripSample> = rows
        .iter()
        .map(|&(i, _)| TripSample {
            row: i,
            time_s: ch.time_s[i],
            bit_md_m: ch.bit_md_m[i],
            hook_load_n: ch.hook_load_n[i],
        })
        .collect();
    TripSegment {
        span: TripSpan {
            number,
            direction: rows[0].1,
            start_s: samples[0].time_s,
            end_s: samples[samples.len() - 1].time_s,
            bit_md_from_m: samples[0].bit_md_m,
            bit_md_to_m: samples[samples.len() - 1].bit_md_m,
        },
        samples,
    }
}

/// Consecutive kept rows of one direction without a gap longer than `max_gap_s`.
fn runs_of(
    kept: &[(usize, TripDirection)],
    time_s: &[f64],
    max_gap_s: f64,
) -> Vec<Vec<(usize, TripDirection)>> {
    let mut runs: Vec<Vec<(usize, TripDirection)>> = Vec::new();
    for &(i, d) in kept {
        match runs.last_mut() {
            Some(run) if run[0].1 == d && time_s[i] - time_s[run[run.len() - 1].0] <= max_gap_s => {
                run.push((i, d))
            }
            _ => runs.push(vec![(i, d)]),
        }
    }
    runs
}

/// The log's empty-hook reading (N): the hook load the log shows most often (the string
/// spends most of a trip in slips, with the block alone on the hook), as the median of the
/// readings within 10 kN of the fullest 2 kN histogram bin. `None` without readings.
pub fn empty_hook_reading_n(hook_load_n: &[f64]) -> Option<f64> {
    let finite: Vec<f64> = hook_load_n
        .iter()
        .copied()
        .filter(|h| h.is_finite() && *h > 0.0)
        .collect();
    if finite.is_empty() {
        return None;
    }
    let mut counts = std::collections::BTreeMap::new();
    for h in &finite {
        *counts.entry((h / 2e3).floor() as i64).or_insert(0usize) += 1;
    }
    let (&mode_bin, _) = counts
        .iter()
        .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))?;
    let centre = (mode_bin as f64 + 0.5) * 2e3;
    let mut near: Vec<f64> = finite
        .into_iter()
        .filter(|h| (h - centre).abs() <= 10e3)
        .collect();
    Some(median(&mut near))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pull at 0.2 m/s for 20 rows, 10 rows in slips, a run in at 0.3 m/s for 20 rows.
    #[test]
    fn finds_one_trip_out_and_one_trip_in() {
        let mut t = Vec::new();
        let mut d = Vec::new();
        let mut h = Vec::new();
        let mut depth = 1000.0;
        for i in 0..50 {
            t.push(i as f64 * 15.0);
            let (v, hook) = match i {
                0..=19 => (-0.2, 900e3),
                20..=29 => (0.0, 600e3),
                _ => (0.3, 800e3),
            };
            depth += v * 15.0;
            d.push(depth);
            h.push(hook);
        }
        let s = segment_trips(
            &TripChannels {
                time_s: &t,
                bit_md_m: &d,
                hook_load_n: &h,
                flow_m3_per_s: None,
                rotary_rev_per_s: None,
                in_slips: None,
            },
            &TripOptions::with_block_weight(600e3),
        );
        let dirs: Vec<_> = s
            .segments
            .iter()
            .map(|g| (g.span.direction, g.samples.len()))
            .collect();
        // Out: rows 1–18 (row 0 has no backward rate, row 19 a stationary forward one); in:
        // rows 30–48 (row 49 has no forward rate).
        assert_eq!(
            dirs,
            vec![(TripDirection::TripOut, 18), (TripDirection::TripIn, 19)]
        );
    }

    #[test]
    fn empty_hook_is_the_most_common_reading() {
        let mut h = vec![659e3; 50];
        h.extend([1500e3; 20]);
        h.push(661e3);
        assert_eq!(empty_hook_reading_n(&h), Some(659e3));
    }
}
