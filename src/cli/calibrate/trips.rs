//! `calibrate friction-factor` on a WITSML time log: trips found, picked (`--segments`),
//! binned and fitted ([`crate::calibrate::trip_calibration`]); tables, JSON, the drag-chart
//! overlay (SVG) and an HTML page.

use super::super::common::{self, Console};
use super::finish_outputs;
use crate::calibrate::hook_load_fit::{Efficiency, HookLoadFit, HookLoadFitOptions};
use crate::calibrate::trip_calibration::{calibrate_trips, BinFit, SegmentFit, TripCalibration};
use crate::measured::trips::{TripDirection, TripOptions, TripSegment};
use crate::report::{provenance, text_table, LineChart, OutputSet, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::format_force;
use crate::witsml::{format_iso8601, measured::trip_log, read_log_files};
use anyhow::{bail, Result};
use serde_json::json;
use std::path::PathBuf;

/// Columns of the fit table.
const FIT_HEADERS: [&str; 7] = ["fit", "μ", "block weight", "e out", "e in", "RMS", "points"];
/// Columns of the per-segment table.
const SEGMENT_HEADERS: [&str; 8] = [
    "segment",
    "direction",
    "points",
    "RMS",
    "mean error",
    "μ without it",
    "RMS left out",
    "MRE left out",
];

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
    /// `--out`.
    pub out: &'a Option<PathBuf>,
}

/// Run the calibration on a WITSML log.
pub fn run(args: TripArgs) -> Result<()> {
    let console = Console::new(args.json, false);
    let log = read_log_files(args.measured)?;
    let trips = trip_log(&log, TripOptions::with_block_weight(0.0))?;
    let mut options = args.options;
    if args.block_weight_from_log {
        options.block_weight_n = trips.empty_hook_n;
    }
    let all = &trips.segmentation.segments;
    let chosen = choose_segments(all, args.segments)?;
    console.line(format!(
        "{} ({} rows, {} repeated part-boundary rows dropped): {} trip segment(s); empty-hook reading {}",
        trips.source,
        trips.segmentation.rows,
        trips.repeated_rows_dropped,
        all.len(),
        format_force(trips.empty_hook_n)
    ));
    let rows: Vec<Vec<String>> = all
        .iter()
        .map(|s| {
            vec![
                s.number.to_string(),
                s.direction.name().into(),
                format_iso8601(s.start_s),
                format_iso8601(s.end_s),
                format!("{:.1} → {:.1}", s.bit_md_from_m, s.bit_md_to_m),
                s.samples.len().to_string(),
                if chosen.iter().any(|c| c.number == s.number) {
                    "yes"
                } else {
                    "no"
                }
                .into(),
            ]
        })
        .collect();
    console.line(text_table(
        &[
            "segment",
            "direction",
            "start (UTC)",
            "end (UTC)",
            "bit depth (m)",
            "points",
            "used",
        ],
        &rows,
    ));
    if chosen.is_empty() {
        bail!(
            "{}: no trip segment to fit (the log has {})",
            trips.source,
            all.len()
        );
    }
    let cal = calibrate_trips(args.scenario, &chosen, args.bin_width_m, &options)?;
    if !cal.unreachable_bins.is_empty() {
        console.warn(format!(
            "{} bin(s) left out: the scenario's string cannot put the bit there (segment, MD m): {}",
            cal.unreachable_bins.len(),
            cal.unreachable_bins.iter().map(|(s, d)| format!("({s}, {d:.1})")).collect::<Vec<_>>().join(" ")
        ));
    }
    console.line(text_table(&FIT_HEADERS, &fit_rows(&cal)));
    console.line(format!(
        "correlation ({}):\n{}",
        cal.joint.free.join(", "),
        correlation_text(&cal.joint)
    ));
    let seg_rows: Vec<Vec<String>> = cal
        .segments
        .iter()
        .map(|s| {
            let loo = cal.leave_one_out.iter().find(|l| l.number == s.number);
            let mut row = segment_row(s);
            row.extend([
                loo.map_or("-".into(), |l| format!("{:.4}", l.friction_factor)),
                loo.map_or("-".into(), |l| format_force(l.rms_n)),
                loo.map_or("-".into(), |l| format!("{:.4}", l.mre)),
            ]);
            row
        })
        .collect();
    console.line(text_table(&SEGMENT_HEADERS, &seg_rows));
    console.line(format!("{} soft-string solves", cal.model_solves));
    let value = calibration_json(&cal, args.scenario, &trips.source, &trips.segmentation);
    let chart = overlay_chart(
        &cal.bins,
        &format!("Drag chart, measured and fitted: {}", args.scenario.name),
    );
    let svg = chart.to_svg()?;
    let mut page = crate::report::job_page(
        &format!(
            "Friction-factor calibration on {}: {}",
            trips.name, args.scenario.name
        ),
        args.scenario,
    );
    page.paragraph(&format!("Measured hook loads from {} ({} segment(s) used), binned every {} m by bit depth (median), over the soft-string model at the fitted parameters.", trips.source, chosen.len(), args.bin_width_m));
    page.table(&FIT_HEADERS, &fit_rows(&cal));
    page.table(&SEGMENT_HEADERS, &seg_rows);
    page.preformatted(&format!(
        "correlation ({}):\n{}",
        cal.joint.free.join(", "),
        correlation_text(&cal.joint)
    ));
    page.svg(
        "Drag chart: measured bins and the model at the fitted parameters",
        &svg,
    );
    let mut files = OutputSet::new();
    files.add("calibrate-friction-factor.svg", svg.into_bytes());
    files.add(
        "calibrate-friction-factor.html",
        page.to_html().into_bytes(),
    );
    files.add(
        "calibrate-friction-factor.json",
        format!("{}\n", serde_json::to_string_pretty(&value)?).into_bytes(),
    );
    files.add(
        "calibrate-friction-factor.toml",
        fragment(&cal, &trips.source).into_bytes(),
    );
    finish_outputs(
        &files,
        &common::report_dir(args.out, args.scenario),
        &console,
        args.json,
        &value,
    )
}

fn fit_rows(cal: &TripCalibration) -> Vec<Vec<String>> {
    let row = |name: &str, f: &HookLoadFit| {
        vec![
            name.to_string(),
            format!("{:.4}", f.params.mu_cased),
            format_force(f.params.block_weight_n),
            format!("{:.4}", f.params.efficiency_out),
            format!("{:.4}", f.params.efficiency_in),
            format_force(f.rms_n),
            f.points.to_string(),
        ]
    };
    let mut rows = vec![row("joint (both directions)", &cal.joint)];
    if let Some(f) = &cal.trip_out {
        rows.push(row("trip out only", f));
    }
    if let Some(f) = &cal.trip_in {
        rows.push(row("trip in only", f));
    }
    rows
}

fn correlation_text(fit: &HookLoadFit) -> String {
    fit.correlation
        .iter()
        .zip(&fit.free)
        .map(|(row, name)| {
            format!(
                "  {name:<28} {}",
                row.iter()
                    .map(|c| format!("{c:+.3}"))
                    .collect::<Vec<_>>()
                    .join("  ")
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn direction_json(f: &Option<HookLoadFit>) -> serde_json::Value {
    match f {
        Some(f) => {
            json!({ "friction_factor": f.params.mu_cased, "friction_factor_open_hole": f.params.mu_open, "rms_N": f.rms_n, "points": f.points })
        }
        None => serde_json::Value::Null,
    }
}

fn calibration_json(
    cal: &TripCalibration,
    scenario: &Scenario,
    source: &str,
    seg: &crate::measured::trips::Segmentation,
) -> serde_json::Value {
    let j = &cal.joint;
    let loo_points: usize = cal.leave_one_out.iter().map(|l| l.points).sum();
    let loo_rms = (cal
        .leave_one_out
        .iter()
        .map(|l| l.rms_n * l.rms_n * l.points as f64)
        .sum::<f64>()
        / loo_points.max(1) as f64)
        .sqrt();
    let loo_mean = cal
        .leave_one_out
        .iter()
        .map(|l| l.mean_error_n * l.points as f64)
        .sum::<f64>()
        / loo_points.max(1) as f64;
    let loo_mre = cal.leave_one_out.iter().map(|l| l.mre).sum::<f64>()
        / cal.leave_one_out.len().max(1) as f64;
    json!({
        "scenario": scenario.name,
        "source": source,
        "friction_factor": j.params.mu_cased,
        "friction_factor_cased": j.params.mu_cased,
        "friction_factor_open_hole": j.params.mu_open,
        "block_weight_N": j.params.block_weight_n,
        "efficiency_trip_out": j.params.efficiency_out,
        "efficiency_trip_in": j.params.efficiency_in,
        "rms_N": j.rms_n,
        "points": j.points,
        "free_parameters": j.free,
        "std_errors": j.std_errors,
        "correlation": j.correlation,
        "by_direction": { "trip_out": direction_json(&cal.trip_out), "trip_in": direction_json(&cal.trip_in) },
        "segments": cal.segments.iter().map(|s| json!({ "number": s.number, "direction": s.direction.name(), "start": format_iso8601(s.start_s), "end": format_iso8601(s.end_s), "bit_md_from_m": s.bit_md_from_m, "bit_md_to_m": s.bit_md_to_m, "points": s.points, "bins": s.bins, "rms_N": s.rms_n, "mean_error_N": s.mean_error_n })).collect::<Vec<_>>(),
        "leave_one_out": { "segments": cal.leave_one_out, "mean_error_N": loo_mean, "rms_N": loo_rms, "mre": loo_mre },
        "bins": cal.bins,
        "bin_width_m": cal.bin_width_m,
        "unreachable_bins": cal.unreachable_bins,
        "segmentation": { "rows": seg.rows, "dropped": seg.dropped, "options": seg.options, "found": seg.segments.len() },
        "model_solves": cal.model_solves,
        "hook_load_definition": "e(direction) x (axial force at node 0 + block weight)",
        "provenance": provenance::provenance(scenario),
    })
}

fn fragment(cal: &TripCalibration, source: &str) -> String {
    let p = &cal.joint.params;
    format!(
        "# Friction factor fitted to the trips of {source} (both directions, RMS {}).\n[wellbore]\nfriction_factor_cased = {:.4}\nfriction_factor_open_hole = {:.4}\n\n[operation]\nblock_weight = \"{:.1} kN\"\n",
        format_force(cal.joint.rms_n),
        p.mu_cased,
        p.mu_open,
        p.block_weight_n * 1e-3
    )
}

/// Number, direction, points, RMS and mean error of a segment, as table cells.
pub fn segment_row(s: &SegmentFit) -> Vec<String> {
    vec![
        s.number.to_string(),
        s.direction.name().into(),
        s.points.to_string(),
        format_force(s.rms_n),
        format_force(s.mean_error_n),
    ]
}

/// The segments numbered in `wanted` (all when empty); an error names a number not listed.
pub fn choose_segments(all: &[TripSegment], wanted: &[usize]) -> Result<Vec<TripSegment>> {
    if let Some(k) = wanted.iter().find(|&&k| k == 0 || k > all.len()) {
        bail!(
            "--segments: segment {k} does not exist; the log has {} trip segment(s), numbered 1 to {}",
            all.len(),
            all.len()
        );
    }
    Ok(all
        .iter()
        .filter(|s| wanted.is_empty() || wanted.contains(&s.number))
        .cloned()
        .collect())
}

/// Measured bins over the model, trip out and trip in (kN against bit depth).
pub fn overlay_chart(bins: &[BinFit], title: &str) -> LineChart {
    // Drawn as drag charts are: hook load across, bit depth downward.
    let mut chart = LineChart::new(title, "Hook load (kN)", "Bit depth (m MD)");
    chart.y_inverted = true;
    chart.height = 640;
    for (direction, label) in [
        (TripDirection::TripOut, "trip out"),
        (TripDirection::TripIn, "trip in"),
    ] {
        let mut bins: Vec<_> = bins.iter().filter(|b| b.direction == direction).collect();
        if bins.is_empty() {
            continue;
        }
        bins.sort_by(|a, b| a.md_m.total_cmp(&b.md_m));
        chart.series.push(Series::new(
            &format!("measured, {label} (bin medians)"),
            bins.iter().map(|b| (b.measured_n * 1e-3, b.md_m)).collect(),
            SeriesStyle::Points,
        ));
        chart.series.push(Series::line(
            &format!("model, {label}"),
            bins.iter()
                .map(|b| (b.predicted_n * 1e-3, b.md_m))
                .collect(),
        ));
    }
    chart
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
