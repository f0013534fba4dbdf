//! The report of `calibrate hot` (MODEL.md 16.1): per slide the measured drag against the
//! model with and without the tool, the fit (θ, its interval, the DR it implies, the slides it
//! rests on, the alarm), `calibrate-hot.html` with its charts (`calibrate-hot-drag.svg`,
//! `calibrate-hot-cost.svg`), `calibrate-hot.json` and `calibrate-hot.toml` (the fragment).
//!
//! Depths, WOB, drags and chart axes are in the scenario's display units (its `units`, or
//! `--units`), tables with the other system beside (issue 30 item 2); the JSON stays SI.
//! **Decision**: δ0 stays in mm on every page (a Dahl pre-sliding distance of 0.15 mm would
//! read 0.0059 in; `--range` and the fragment's `[friction.dahl]` take mm too).

use super::quantity::{self, depth_axis, force_axis};
use super::{add_chart_page, job_page, json_line_bytes, provenance, Page};
use crate::calibrate::{HotFit, HotUnknown};
use crate::output::OutputSet;
use crate::report::{LineChart, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::UnitSystem;
use serde_json::{json, Value};

/// Columns of [`slide_rows`].
pub const SLIDE_HEADERS: [&str; 7] = [
    "bit depth",
    "WOB",
    "measured drag Dm",
    "model without the tool D0",
    "model with the tool D1",
    "Dm − D1",
    "reading",
];

/// θ with its unit, 4 significant digits.
fn with_unit(fit: &HotFit, x: f64) -> String {
    match fit.unknown {
        HotUnknown::Delta0 => format!("{x:.4} mm"),
        HotUnknown::Force => format!("{x:.3}"),
    }
}

/// One line: `δ0 = 0.1500 mm (0.1400–0.1600 mm, ±2 standard errors) from 4 slides at 2 bit
/// depths; DR at the value 27.3 %`, the RMS residual in `units` with the other beside.
pub fn result_line(fit: &HotFit, units: UnitSystem) -> String {
    format!(
        "{} = {} ({} to {}, ±2 standard errors; searched {} to {}) from {} slides at {} bit depths; DR at the value {:.1} %, RMS residual {}",
        fit.unknown.symbol(),
        with_unit(fit, fit.value),
        with_unit(fit, fit.low),
        with_unit(fit, fit.high),
        with_unit(fit, fit.range.0),
        with_unit(fit, fit.range.1),
        fit.n_slides,
        fit.n_depths,
        100.0 * fit.drag_reduction,
        quantity::force(fit.rms_residual_n, units)
    )
}

/// What the fit says beyond the value: the alarm, or that θ ran to the high end.
pub fn verdict(fit: &HotFit) -> String {
    match (&fit.alarm, fit.at_high_end) {
        (Some(alarm), _) => format!("ALARM: {alarm}"),
        (None, true) => format!(
            "{} is at the high end of its range: the slides show more drag reduction than the range allows; widen it with --range",
            fit.unknown.symbol()
        ),
        (None, false) => "the tool works as modelled at the fitted value".to_string(),
    }
}

/// One row per slide: depth, WOB, the three drags, the residual (in `units`, the other
/// system beside) and where it was read.
pub fn slide_rows(fit: &HotFit, units: UnitSystem) -> Vec<Vec<String>> {
    fit.slides
        .iter()
        .map(|s| {
            let d = &s.drags;
            vec![
                quantity::length(d.reading.bit_md_m, units),
                quantity::force(d.reading.wob_n, units),
                quantity::force(d.measured_drag_n, units),
                quantity::force(d.drag_without_hot_n, units),
                quantity::force(s.with_hot.drag_with_hot_n, units),
                quantity::force(s.residual_n, units),
                d.reading.place.clone(),
            ]
        })
        .collect()
}

/// `calibrate-hot.json` (and `--json`).
pub fn fit_json(fit: &HotFit, scenario: &Scenario, log: &str) -> Value {
    json!({
        "scenario": scenario.name,
        "source": log,
        "unknown": fit.unknown.name(),
        "unit": fit.unit,
        "value": fit.value,
        "low": fit.low,
        "high": fit.high,
        "range": [fit.range.0, fit.range.1],
        "standard_error": if fit.standard_error.is_finite() { json!(fit.standard_error) } else { Value::Null },
        "drag_reduction": fit.drag_reduction,
        "rms_residual_N": fit.rms_residual_n,
        "at_low_end": fit.at_low_end,
        "at_high_end": fit.at_high_end,
        "alarm": fit.alarm,
        "n_slides": fit.n_slides,
        "n_depths": fit.n_depths,
        "runs": fit.runs,
        "cost_curve": fit.cost_curve.iter().map(|(t, c)| json!({ "theta": t, "sse_N2": c })).collect::<Vec<_>>(),
        "slides": fit.slides,
        "provenance": provenance::provenance(scenario),
    })
}

/// Measured drag, D0 and D1 against bit depth, one point per slide, both in `units`.
fn drag_chart(fit: &HotFit, units: UnitSystem) -> LineChart {
    let ((depth_unit, per_m), (force_unit, per_n)) = (depth_axis(units), force_axis(units));
    let mut chart = LineChart::new(
        "Slide drag: measured against the model with and without the tool",
        &format!("Bit depth ({depth_unit} MD)"),
        &format!("Slide drag ({force_unit})"),
    );
    let points = |f: &dyn Fn(&crate::calibrate::SlideFit) -> f64| -> Vec<(f64, f64)> {
        fit.slides
            .iter()
            .map(|s| (s.drags.reading.bit_md_m * per_m, per_n * f(s)))
            .collect()
    };
    chart.series.push(Series::new(
        "measured Dm = Hfree(W) − H",
        points(&|s| s.drags.measured_drag_n),
        SeriesStyle::Points,
    ));
    chart.series.push(Series::new(
        "model without the tool D0",
        points(&|s| s.drags.drag_without_hot_n),
        SeriesStyle::Points,
    ));
    chart.series.push(Series::new(
        &format!("model with the tool D1 at {}", with_unit(fit, fit.value)),
        points(&|s| s.with_hot.drag_with_hot_n),
        SeriesStyle::Points,
    ));
    chart
}

/// The least-squares cost (in the square of `units`' force unit) against θ over every θ
/// tried.
fn cost_chart(fit: &HotFit, units: UnitSystem) -> LineChart {
    let (force_unit, per_n) = force_axis(units);
    let x_label = match fit.unknown {
        HotUnknown::Delta0 => "δ0 (mm)",
        HotUnknown::Force => "η, factor on the tool's force",
    };
    let mut chart = LineChart::new(
        "The fit: sum of squared drag residuals",
        x_label,
        &format!("Σ (D1 − Dm)² ({force_unit}²)"),
    );
    chart.series.push(Series::new(
        "runs",
        fit.cost_curve
            .iter()
            .map(|&(t, c)| (t, per_n * per_n * c))
            .collect(),
        SeriesStyle::Points,
    ));
    chart
}

/// The report of a fit of the tool's effect to the slides of `log` on `scenario`.
pub fn hot_page(fit: &HotFit, scenario: &Scenario, log: &str) -> Result<Page, ReportError> {
    let json = fit_json(fit, scenario, log);
    let fragment = fit.scenario_fragment(log);
    let mut page = job_page(
        "calibrate hot: the tool's effect learned from slides",
        scenario,
    );
    page.heading(2, "The fit");
    let units = scenario.display_units;
    page.paragraph(&result_line(fit, units));
    page.paragraph(&verdict(fit));
    page.paragraph(&format!(
        "Measured drag Dm = Hfree(W) − H (the frictionless hook load with the slide's WOB at the bit, less its hook load); D0 the static sliding drag at the scenario's friction factors; D1 the mean friction of a reduced force-bit run with the tool at the slide's depth and WOB (MODEL.md 16.1). {} runs.",
        fit.runs
    ));
    page.heading(2, "Slides");
    page.table(&SLIDE_HEADERS, &slide_rows(fit, units));
    page.heading(2, "Scenario fragment (calibrate-hot.toml)");
    page.preformatted(&fragment);
    let charts = vec![
        (
            "calibrate-hot-drag.svg",
            "Slide drag per slide",
            drag_chart(fit, units).to_svg()?,
        ),
        (
            "calibrate-hot-cost.svg",
            "Least-squares cost against the unknown",
            cost_chart(fit, units).to_svg()?,
        ),
    ];
    let mut files = OutputSet::new();
    add_chart_page(page, charts, scenario, "calibrate-hot.html", &mut files);
    files.add("calibrate-hot.json", json_line_bytes(&json));
    files.add("calibrate-hot.toml", fragment.into_bytes());
    Ok(Page { files, json })
}
