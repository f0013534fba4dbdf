//! The report of `calibrate friction-factor` on a WITSML time log
//! ([`crate::calibrate::trip_calibration`]): the segment, fit and per-segment tables,
//! `calibrate-friction-factor.json`, the drag-chart overlay (`.svg`), the job page (`.html`)
//! and the scenario fragment (`.toml`).
//!
//! Tables, sentences and chart axes are in the scenario's display units (its `units`, or
//! `--units`), tables with the other system beside (issue 30 item 2); the JSON stays SI.

use super::super::{json_line_bytes, Page};
use crate::calibrate::hook_load_fit::HookLoadFit;
use crate::calibrate::trip_calibration::{BinFit, SegmentFit, TripCalibration};
use crate::calibrate::unknowns_fragment;
use crate::measured::trips::{TripDirection, TripSegment};
use crate::measured::witsml::TripLog;
use crate::output::OutputSet;
use crate::pages::quantity::{self, depth_axis, force_axis, Kind};
use crate::pages::{job_page, provenance};
use crate::report::{LineChart, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::time::format_iso8601;
use crate::units::UnitSystem;
use serde_json::{json, Value};

/// Columns of [`segment_list_rows`].
pub const SEGMENT_LIST_HEADERS: [&str; 7] = [
    "segment",
    "direction",
    "start (UTC)",
    "end (UTC)",
    "bit depth",
    "points",
    "used",
];
/// Columns of the fit table ([`fit_rows`]).
pub const FIT_HEADERS: [&str; 7] = ["fit", "μ", "block weight", "e out", "e in", "RMS", "points"];
/// Columns of the per-segment table ([`segment_rows`]).
pub const SEGMENT_HEADERS: [&str; 8] = [
    "segment",
    "direction",
    "points",
    "RMS",
    "mean error",
    "μ without it",
    "RMS left out",
    "MRE left out",
];

/// One row per trip segment found in the log: times, bit depths (in `units`, the other
/// system beside), samples, and whether it is among `chosen`.
pub fn segment_list_rows(
    all: &[TripSegment],
    chosen: &[TripSegment],
    units: UnitSystem,
) -> Vec<Vec<String>> {
    all.iter()
        .map(|s| {
            vec![
                s.span.number.to_string(),
                crate::pages::plain_text::key_in_words(s.span.direction.name()),
                format_iso8601(s.span.start_s),
                format_iso8601(s.span.end_s),
                format!(
                    "{} → {}",
                    quantity::length(s.span.bit_md_from_m, units),
                    quantity::length(s.span.bit_md_to_m, units)
                ),
                s.samples.len().to_string(),
                if chosen.iter().any(|c| c.span.number == s.span.number) {
                    "yes"
                } else {
                    "no"
                }
                .into(),
            ]
        })
        .collect()
}

/// The joint fit and each direction's own fit: μ, block weight and RMS (in `units`, the
/// other system beside), efficiencies.
pub fn fit_rows(cal: &TripCalibration, units: UnitSystem) -> Vec<Vec<String>> {
    let row = |name: &str, f: &HookLoadFit| {
        vec![
            name.to_string(),
            format!("{:.4}", f.params.mu_cased),
            quantity::force(f.params.block_weight_n, units),
            format!("{:.4}", f.params.efficiency_out),
            format!("{:.4}", f.params.efficiency_in),
            quantity::force(f.rms_n, units),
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

/// One row per fitted segment with its leave-one-out result, forces in `units` with the
/// other system beside.
pub fn segment_rows(cal: &TripCalibration, units: UnitSystem) -> Vec<Vec<String>> {
    cal.segments
        .iter()
        .map(|s| {
            let loo = cal.leave_one_out.iter().find(|l| l.number == s.span.number);
            let mut row = segment_row(s, units);
            row.extend([
                loo.map_or("-".into(), |l| format!("{:.4}", l.friction_factor)),
                loo.map_or("-".into(), |l| quantity::force(l.rms_n, units)),
                loo.map_or("-".into(), |l| format!("{:.4}", l.mre)),
            ]);
            row
        })
        .collect()
}

/// Number, direction, points, RMS and mean error of a segment, as table cells (forces in
/// `units`, the other system beside).
pub fn segment_row(s: &SegmentFit, units: UnitSystem) -> Vec<String> {
    vec![
        s.span.number.to_string(),
        crate::pages::plain_text::key_in_words(s.span.direction.name()),
        s.points.to_string(),
        quantity::force(s.rms_n, units),
        quantity::force(s.mean_error_n, units),
    ]
}

/// The correlation matrix of the joint fit's free parameters, one line per parameter, under
/// a title line naming them.
pub fn correlation_text(fit: &HookLoadFit) -> String {
    let lines = fit
        .correlation
        .iter()
        .zip(&fit.free)
        .map(|(row, name)| {
            let name = crate::pages::plain_text::key_in_words(name);
            format!(
                "  {name:<28} {}",
                row.iter()
                    .map(|c| format!("{c:+.3}"))
                    .collect::<Vec<_>>()
                    .join("  ")
            )
        })
        .collect::<Vec<_>>()
        .join("\n");
    let names: Vec<String> = fit
        .free
        .iter()
        .map(|n| crate::pages::plain_text::key_in_words(n))
        .collect();
    format!("correlation ({}):\n{lines}", names.join(", "))
}

/// Measured bins over the model, trip out and trip in (hook load against bit depth, both in
/// `units`).
pub fn overlay_chart(bins: &[BinFit], title: &str, units: UnitSystem) -> LineChart {
    let ((depth_unit, per_m), (force_unit, per_n)) = (depth_axis(units), force_axis(units));
    // Drawn as drag charts are: hook load across, bit depth downward.
    let mut chart = LineChart::new(
        title,
        &format!("Hook load ({force_unit})"),
        &format!("Bit depth ({depth_unit} MD)"),
    );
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
            bins.iter()
                .map(|b| (b.measured_n * per_n, b.md_m * per_m))
                .collect(),
            SeriesStyle::Points,
        ));
        chart.series.push(Series::line(
            &format!("model, {label}"),
            bins.iter()
                .map(|b| (b.predicted_n * per_n, b.md_m * per_m))
                .collect(),
        ));
    }
    chart
}

fn direction_json(f: &Option<HookLoadFit>) -> Value {
    match f {
        Some(f) => {
            json!({ "friction_factor": f.params.mu_cased, "friction_factor_open_hole": f.params.mu_open, "rms_N": f.rms_n, "points": f.points })
        }
        None => Value::Null,
    }
}

/// `calibrate-friction-factor.json` (and `--json`) of a trip calibration on `trips`.
pub fn calibration_json(cal: &TripCalibration, scenario: &Scenario, trips: &TripLog) -> Value {
    let seg = &trips.segmentation;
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
        "source": trips.source,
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
        "segments": cal.segments.iter().map(|s| json!({ "number": s.span.number, "direction": s.span.direction.name(), "start": format_iso8601(s.span.start_s), "end": format_iso8601(s.span.end_s), "bit_md_from_m": s.span.bit_md_from_m, "bit_md_to_m": s.span.bit_md_to_m, "points": s.points, "bins": s.bins, "rms_N": s.rms_n, "mean_error_N": s.mean_error_n })).collect::<Vec<_>>(),
        "leave_one_out": { "segments": cal.leave_one_out, "mean_error_N": loo_mean, "rms_N": loo_rms, "mre": loo_mre },
        "bins": cal.bins,
        "bin_width_m": cal.bin_width_m,
        "intervals": cal.intervals,
        "unreachable_bins": cal.unreachable_bins,
        "segmentation": { "rows": seg.rows, "dropped": seg.dropped, "options": seg.options, "found": seg.segments.len() },
        "model_solves": cal.model_solves,
        "hook_load_definition": "e(direction) x (axial force at node 0 + block weight)",
        "provenance": provenance::provenance(scenario),
    })
}

/// The `[wellbore]` and `[operation]` fragment of the joint fit, to paste into a scenario,
/// with the factors' intervals in `[optimize.unknowns]` (source `calibrate friction-factor
/// (trips 2, 3 of <log>)`); the block weight and the RMS in `units` (kN, or klbf on an
/// oilfield scenario: the scenario reads either).
pub fn fragment(cal: &TripCalibration, source: &str, units: UnitSystem) -> String {
    let p = &cal.joint.params;
    let trips: Vec<String> = cal
        .segments
        .iter()
        .map(|s| s.span.number.to_string())
        .collect();
    let what = format!("trips {} of {source}", trips.join(", "));
    format!(
        "# Friction factor fitted to the trips of {source} (both directions, RMS {}).\n[wellbore]\nfriction_factor_cased = {:.4}\nfriction_factor_open_hole = {:.4}\n\n[operation]\nblock_weight = \"{}\"\n{}",
        quantity::force(cal.joint.rms_n, units),
        p.mu_cased,
        p.mu_open,
        quantity::one(p.block_weight_n, Kind::Force, units),
        unknowns_fragment(&cal.intervals, &what)
    )
}

/// The report of a trip calibration on `trips`, of which `segments_used` segments were
/// fitted: `calibrate-friction-factor.svg`, `.html`, `.json` and `.toml`.
pub fn calibration_page(
    cal: &TripCalibration,
    scenario: &Scenario,
    trips: &TripLog,
    segments_used: usize,
) -> Result<Page, ReportError> {
    let json = calibration_json(cal, scenario, trips);
    let units = scenario.display_units;
    let svg = overlay_chart(
        &cal.bins,
        &format!("Drag chart, measured and fitted: {}", scenario.name),
        units,
    )
    .to_svg()?;
    let mut page = job_page(
        &format!(
            "Friction-factor calibration on {}: {}",
            trips.name, scenario.name
        ),
        scenario,
    );
    page.paragraph(&format!("Measured hook loads from {} ({} segment(s) used), binned every {} by bit depth (median), over the soft-string model at the fitted parameters.", trips.source, segments_used, quantity::length(cal.bin_width_m, units)));
    page.table(&FIT_HEADERS, &fit_rows(cal, units));
    page.table(&SEGMENT_HEADERS, &segment_rows(cal, units));
    page.preformatted(&correlation_text(&cal.joint));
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
    files.add("calibrate-friction-factor.json", json_line_bytes(&json));
    files.add(
        "calibrate-friction-factor.toml",
        fragment(cal, &trips.source, units).into_bytes(),
    );
    Ok(Page { files, json })
}
