//! The report of `hotadvisor validate`: predicted against measured hook load per friction
//! scheme (MODEL.md Sections 6, 8 and 11) as `validate.svg` and `validate.json`, and the
//! scheme table the terminal shows; on a WITSML time log, the static trip model against the
//! binned trips.

use super::calibrate::trips::overlay_chart;
use super::{json_line_bytes, Page};
use crate::calibrate::trip_calibration::TripPrediction;
use crate::measured::{LogKind, MeasuredLog};
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::pages::quantity::{self, depth_axis, force_axis};
use crate::report::{LineChart, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::UnitSystem;
use crate::validate::Validation;
use serde_json::{json, Value};

/// Column headers of [`scheme_rows`].
pub const SCHEME_HEADERS: [&str; 4] = ["scheme", "MRE", "RMSE", "prediction"];

/// One row per friction scheme: MRE, RMSE (in `units`, the other beside) and how it was
/// predicted (or why it failed).
pub fn scheme_rows(v: &Validation, units: UnitSystem) -> Vec<Vec<String>> {
    v.schemes
        .iter()
        .map(|s| match (s.mre, s.rmse_n) {
            (Some(mre), Some(rmse)) => vec![
                s.scheme.to_string(),
                format!("{mre:.4}"),
                quantity::force(rmse, units),
                s.method.to_string(),
            ],
            _ => vec![
                s.scheme.to_string(),
                "-".into(),
                "-".into(),
                format!("failed: {}", s.error.as_deref().unwrap_or("?")),
            ],
        })
        .collect()
}

/// `validate.json` (and `--json`) of a validation against a depth or time log.
pub fn validation_json(v: &Validation, scenario: &Scenario) -> Value {
    let schemes: serde_json::Map<String, Value> = v
        .schemes
        .iter()
        .map(|s| {
            let points: Vec<Value> = s.points.iter().map(|p| json!({ "md_m": p.md_m, "time_s": p.time_s, "measured_N": p.measured_n, "predicted_N": p.predicted_n })).collect();
            let entry = json!({ "mre": s.mre, "rmse_N": s.rmse_n, "method": s.method, "predicted_std_N": s.predicted_std_n, "error": s.error, "warnings": s.warnings, "points": points });
            (s.scheme.to_string(), entry)
        })
        .collect();
    json!({
        "scenario": scenario.name,
        "source": v.source,
        "kind": v.kind,
        "measured_points": v.measured_points,
        "compared_points": v.compared_points,
        "bit_md_m": v.bit_md_m,
        "measured_mean_N": v.measured_mean_n,
        "measured_std_N": v.measured_std_n,
        "hook_load_definition": v.hook_load_definition,
        "metrics": "mre = mean |pred - meas| / meas; rmse_N = sqrt(mean (pred - meas)^2) in N",
        "schemes": schemes,
        "provenance": provenance::provenance(scenario),
    })
}

/// Every measured hook load and each scheme's prediction, against depth or time, in `units`.
pub fn validation_chart(
    v: &Validation,
    log: &MeasuredLog,
    name: &str,
    units: UnitSystem,
) -> LineChart {
    let (depth_unit, per_m) = depth_axis(units);
    let (force_unit, per_n) = force_axis(units);
    let x = |md: Option<f64>, t: Option<f64>| match v.kind {
        LogKind::Depth => md.map_or(f64::NAN, |m| m * per_m),
        LogKind::Time => t.unwrap_or(f64::NAN),
    };
    let x_label = if v.kind == LogKind::Depth {
        format!("Bit depth ({depth_unit} MD)")
    } else {
        "Time (s)".to_string()
    };
    let mut chart = LineChart::new(
        &format!("Hook load, measured and predicted: {name}"),
        &x_label,
        &format!("Hook load ({force_unit})"),
    );
    let measured: Vec<(f64, f64)> = log
        .points
        .iter()
        .map(|p| (x(p.md_m, p.time_s), p.hook_load_n * per_n))
        .collect();
    let label = format!(
        "measured ({} samples, {} compared)",
        log.points.len(),
        v.compared_points
    );
    chart
        .series
        .push(Series::new(&label, measured, SeriesStyle::Points));
    for s in v.schemes.iter().filter(|s| !s.points.is_empty()) {
        let mut points: Vec<(f64, f64)> = s
            .points
            .iter()
            .map(|p| (x(p.md_m, p.time_s), p.predicted_n * per_n))
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        if v.kind == LogKind::Time {
            points = vec![points[0], points[points.len() - 1]];
        }
        let label = format!("{} (MRE {:.4})", s.scheme, s.mre.unwrap_or(f64::NAN));
        chart.series.push(Series::new(
            &label,
            points,
            if v.kind == LogKind::Time {
                SeriesStyle::Dashed
            } else {
                SeriesStyle::Line
            },
        ));
    }
    chart
}

/// The report of a validation against a depth or time log.
pub fn validation_page(
    v: &Validation,
    log: &MeasuredLog,
    scenario: &Scenario,
) -> Result<Page, ReportError> {
    let json = validation_json(v, scenario);
    report(
        &validation_chart(v, log, &scenario.name, scenario.display_units),
        json,
    )
}

/// `validate.json` of the static trip model against the trips of the WITSML log `source`.
pub fn trips_json(p: &TripPrediction, scenario: &Scenario, source: &str) -> Value {
    json!({
        "scenario": scenario.name,
        "source": source,
        "kind": "trips",
        "measured_points": p.points,
        "compared_points": p.points,
        "hook_load_definition": "axial force at node 0 (the surface) plus the block weight; pick-up for trip-out bins, slack-off for trip-in bins",
        "metrics": "mre = mean |pred - meas| / meas over the bin medians; rmse_N = sample-weighted RMS of the bin medians in N",
        "schemes": { "coulomb": { "mre": p.mre, "rmse_N": p.rms_n, "method": "static soft-string, pick-up / slack-off per trip direction" } },
        "segments": p.segments,
        "bins": p.bins,
        "unreachable_bins": p.unreachable_bins,
        "provenance": provenance::provenance(scenario),
    })
}

/// The report of the static trip model against the trips of the WITSML log `source`.
pub fn trips_page(
    p: &TripPrediction,
    scenario: &Scenario,
    source: &str,
) -> Result<Page, ReportError> {
    let chart = overlay_chart(
        &p.bins,
        &format!(
            "Hook load on trips, measured and predicted: {}",
            scenario.name
        ),
        scenario.display_units,
    );
    report(&chart, trips_json(p, scenario, source))
}

/// `validate.svg` and `validate.json`.
fn report(chart: &LineChart, json: Value) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    files.add("validate.svg", chart.to_svg()?.into_bytes());
    files.add("validate.json", json_line_bytes(&json));
    Ok(Page { files, json })
}
