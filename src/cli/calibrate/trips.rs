//! `calibrate friction-factor` on a WITSML time log: trips found, picked (`--segments`),
//! binned and fitted ([`hotadvisor::calibrate::trip_calibration`]); tables, JSON, the drag-chart
//! overlay (SVG) and an HTML page.

use super::super::common::{self, Console};
use super::finish_outputs;
use anyhow::{bail, Result};
use hotadvisor::calibrate::hook_load_fit::{Efficiency, HookLoadFitOptions};
use hotadvisor::calibrate::trip_calibration::calibrate_trips;
use hotadvisor::measured::trips::{other_string_reason, TripOptions, TripSegment};
use hotadvisor::measured::witsml::{trip_log, TripLog, BIT_DEPTH_CURVES};
use hotadvisor::pages::calibrate::trips as trips_page;
use hotadvisor::pages::quantity;
use hotadvisor::report::text_table;
use hotadvisor::scenario::Scenario;
use hotadvisor::witsml::read_log_files;
use std::path::PathBuf;

/// The WITSML-specific choices of `calibrate friction-factor`.
pub struct TripArgs<'a> {
    /// The scenario.
    pub scenario: &'a Scenario,
    /// The log files.
    pub measured: &'a [PathBuf],
    /// Segments to use (1-based; empty = all).
    pub segments: &'a [usize],
    /// Bin width (m).
    pub bin_width_m: f64,
    /// Fit options.
    pub options: HookLoadFitOptions,
    /// Use the log's empty-hook reading as the block weight.
    pub block_weight_from_log: bool,
    /// `--json`.
    pub json: &'a Option<String>,
    /// The report folder and `--json`, checked before the fit.
    pub targets: &'a common::ReportTargets,
}

/// Run the calibration on a WITSML log.
pub fn run(args: TripArgs) -> Result<()> {
    let console = Console::new(args.json, false);
    let log = read_log_files(args.measured)?;
    let trips = trip_log(&log, TripOptions::with_block_weight(0.0))?;
    no_bit_depth_curve(&trips)?;
    let mut options = args.options;
    if args.block_weight_from_log {
        options.block_weight_n = trips.empty_hook_n;
    }
    let all = &trips.segmentation.segments;
    let chosen = choose_segments(
        all,
        args.segments,
        args.scenario.operation.string_in_hole_s,
        &console,
    )?;
    console.line(format!(
        "{} ({} rows, {} repeated rows of the same time and values merged): {} trip segment(s); empty-hook reading {}",
        trips.source,
        trips.segmentation.rows,
        trips.repeated_rows_dropped,
        all.len(),
        quantity::force(trips.empty_hook_n, args.scenario.display_units)
    ));
    console.line(text_table(
        &trips_page::SEGMENT_LIST_HEADERS,
        &trips_page::segment_list_rows(all, &chosen, args.scenario.display_units),
    ));
    if chosen.is_empty() {
        bail!(
            "{}: no trip segment to fit (the log has {})",
            trips.source,
            all.len()
        );
    }
    let cal = common::run_job(0, "fitting", |ctx| {
        calibrate_trips(args.scenario, &chosen, args.bin_width_m, &options, ctx)
    })??;
    if cal.termination.is_interrupted() {
        let dir = args.targets.dir();
        return Err(common::Exit::interrupted_unwritten("calibration", dir));
    }
    if !cal.unreachable_bins.is_empty() {
        console.warn(format!(
            "{} bin(s) left out: the scenario's string cannot put the bit there (segment, MD m): {}",
            cal.unreachable_bins.len(),
            cal.unreachable_bins.iter().map(|(s, d)| format!("({s}, {d:.1})")).collect::<Vec<_>>().join(" ")
        ));
    }
    console.line(text_table(
        &trips_page::FIT_HEADERS,
        &trips_page::fit_rows(&cal, args.scenario.display_units),
    ));
    console.line(trips_page::correlation_text(&cal.joint));
    console.line(text_table(
        &trips_page::SEGMENT_HEADERS,
        &trips_page::segment_rows(&cal, args.scenario.display_units),
    ));
    console.line(format!("{} soft-string solves", cal.model_solves));
    let mut page = trips_page::calibration_page(&cal, args.scenario, &trips, chosen.len())?;
    common::record_log_warnings(&console, &trips.warnings, &mut page.json);
    finish_outputs(args.targets, &page.files, &console, &page.json)
}

/// A log without a trip whose bit depth came from the last fallback curve (`Depth`, the hole
/// depth on a GwdTime log: it never moves like a trip) is refused naming the missing curve
/// (issue 32 item 5), as bad input (exit code 2), rather than "no trip segment to fit".
fn no_bit_depth_curve(trips: &TripLog) -> Result<()> {
    let [preferred @ .., fallback] = BIT_DEPTH_CURVES;
    let depth_from_fallback = trips
        .curves
        .iter()
        .any(|(role, name)| *role == "bit depth" && name.eq_ignore_ascii_case(fallback));
    if trips.segmentation.segments.is_empty() && depth_from_fallback {
        return Err(common::exit_2(format!(
            "--measured {}: log `{}` has no bit-depth curve ({}); its `{fallback}` curve, read in their place, gives no trip segment (on a GwdTime log `{fallback}` is the hole depth, which does not follow the bit): give a log with a {} curve",
            trips.source,
            trips.name,
            preferred.join(" or "),
            preferred.join(" or ")
        )));
    }
    Ok(())
}

/// The segments numbered in `wanted`; when none are, those made with the scenario's string
/// (inside its `string_in_hole` window, when it has one), the others listed as skipped with
/// the reason. An error names a number not listed.
pub fn choose_segments(
    all: &[TripSegment],
    wanted: &[usize],
    window: Option<(f64, f64)>,
    console: &Console,
) -> Result<Vec<TripSegment>> {
    if let (true, Some(window)) = (wanted.is_empty(), window) {
        let mut kept = Vec::new();
        for s in all {
            match other_string_reason(&s.span, window) {
                Some(reason) => console.line(format!(
                    "skipped trip {} ({}): {reason} (--segments overrides)",
                    s.span.number,
                    s.span.direction.name()
                )),
                None => kept.push(s.clone()),
            }
        }
        return Ok(kept);
    }
    if let Some(k) = wanted.iter().find(|&&k| k == 0 || k > all.len()) {
        bail!(
            "--segments: segment {k} does not exist; the log has {} trip segment(s), numbered 1 to {}",
            all.len(),
            all.len()
        );
    }
    Ok(all
        .iter()
        .filter(|s| wanted.is_empty() || wanted.contains(&s.span.number))
        .cloned()
        .collect())
}

/// `--efficiency`: `none`, `fit`, or `OUT,IN` factors.
pub fn parse_efficiency(text: &str) -> Result<Efficiency> {
    match text.trim() {
        "none" => Ok(Efficiency::Fixed {
            trip_out: 1.0,
            trip_in: 1.0,
        }),
        "fit" => Ok(Efficiency::Fitted),
        other => {
            let parts: Vec<f64> = other.split(',').map(|p| p.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|_| anyhow::anyhow!("--efficiency: expected none, fit or OUT,IN (e.g. 0.95,1.05), found `{other}`"))?;
            match parts.as_slice() {
                [o, i] if (0.5..=1.5).contains(o) && (0.5..=1.5).contains(i) => Ok(Efficiency::Fixed { trip_out: *o, trip_in: *i }),
                _ => bail!("--efficiency: expected two factors from 0.5 to 1.5 (trip out, trip in), found `{other}`"),
            }
        }
    }
}
