//! The report of `calibrate friction-factor` on a CSV or LAS log against bit depth (MODEL.md
//! Section 4): the result and point tables, `calibrate-friction-factor.svg` (measured and
//! predicted hook load), `.json` and `.toml` (the fragment to paste).
//!
//! Tables and chart axes are in the scenario's display units (its `units`, or `--units`),
//! tables with the other system beside (issue 30 item 2); the JSON stays SI.

use super::super::{json_line_bytes, Page};
use crate::calibrate::FrictionFactorFit;
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::pages::quantity::{self, depth_axis, force_axis};
use crate::report::{LineChart, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::UnitSystem;
use serde_json::{json, Value};

/// Column headers of [`point_rows`].
pub const POINT_HEADERS: [&str; 3] = ["bit depth", "measured", "predicted"];

/// The fitted factors (dimensionless), RMSE (in `units`, the other system beside) and MRE as
/// (quantity, value) rows.
pub fn result_rows(fit: &FrictionFactorFit, units: UnitSystem) -> Vec<Vec<String>> {
    let mut rows = vec![vec![
        "friction factor (one for all)".to_string(),
        format!("{:.4}", fit.friction_factor),
    ]];
    if fit.separate {
        rows.push(vec![
            "friction factor, cased".to_string(),
            format!("{:.4}", fit.cased),
        ]);
        rows.push(vec![
            "friction factor, open hole".to_string(),
            format!("{:.4}", fit.open_hole),
        ]);
        rows.push(vec![
            "RMSE, one factor".to_string(),
            quantity::force(fit.single_rmse_n, units),
        ]);
    }
    rows.push(vec!["RMSE".to_string(), quantity::force(fit.rmse_n, units)]);
    rows.push(vec!["MRE".to_string(), format!("{:.4}", fit.mre)]);
    rows
}

/// One row per compared bit depth: measured and predicted hook load, in `units` with the
/// other system beside.
pub fn point_rows(fit: &FrictionFactorFit, units: UnitSystem) -> Vec<Vec<String>> {
    fit.points
        .iter()
        .map(|p| {
            vec![
                quantity::length(p.md_m, units),
                quantity::force(p.measured_n, units),
                quantity::force(p.predicted_n, units),
            ]
        })
        .collect()
}

/// `calibrate-friction-factor.json` (and `--json`).
pub fn fit_json(fit: &FrictionFactorFit, scenario: &Scenario) -> Value {
    let points: Vec<Value> = fit.points.iter().map(|p| json!({ "md_m": p.md_m, "measured_N": p.measured_n, "predicted_N": p.predicted_n, "count": p.count, "line": p.line })).collect();
    json!({
        "scenario": scenario.name,
        "source": fit.source,
        "operation": fit.operation.name(),
        "friction_factor": fit.friction_factor,
        "separate": fit.separate,
        "friction_factor_cased": fit.cased,
        "friction_factor_open_hole": fit.open_hole,
        "rmse": fit.rmse_n,
        "rmse_N": fit.rmse_n,
        "rms_N": fit.rmse_n,
        "samples": fit.samples,
        "model_solves": fit.model_solves,
        "mre": fit.mre,
        "single_rmse_N": fit.single_rmse_n,
        "block_weight_N": fit.block_weight_n,
        "hook_load_definition": "axial force at node 0 (the surface) plus the block weight",
        "points": points,
        "intervals": fit.intervals,
        "provenance": provenance::provenance(scenario),
    })
}

/// Measured and predicted hook load against bit depth, both in `units` (kN and m, or klbf
/// and ft).
pub fn fit_chart(fit: &FrictionFactorFit, name: &str, units: UnitSystem) -> LineChart {
    let ((depth_unit, per_m), (force_unit, per_n)) = (depth_axis(units), force_axis(units));
    let mut sorted = fit.points.clone();
    sorted.sort_by(|a, b| a.md_m.total_cmp(&b.md_m));
    let label = if fit.separate {
        format!(
            "predicted, μ cased {:.3}, open hole {:.3}",
            fit.cased, fit.open_hole
        )
    } else {
        format!("predicted, μ = {:.3}", fit.friction_factor)
    };
    let mut chart = LineChart::new(
        &format!(
            "Friction-factor calibration ({}): {name}",
            fit.operation.name()
        ),
        &format!("Bit depth ({depth_unit} MD)"),
        &format!("Hook load ({force_unit})"),
    );
    chart.series.push(Series::new(
        "measured",
        sorted
            .iter()
            .map(|p| (p.md_m * per_m, p.measured_n * per_n))
            .collect(),
        SeriesStyle::Points,
    ));
    chart.series.push(Series::line(
        &label,
        sorted
            .iter()
            .map(|p| (p.md_m * per_m, p.predicted_n * per_n))
            .collect(),
    ));
    chart
}

/// `calibrate-friction-factor.svg`, `.json` and `.toml`.
pub fn fit_page(fit: &FrictionFactorFit, scenario: &Scenario) -> Result<Page, ReportError> {
    let json = fit_json(fit, scenario);
    let mut files = OutputSet::new();
    files.add(
        "calibrate-friction-factor.svg",
        fit_chart(fit, &scenario.name, scenario.display_units)
            .to_svg()?
            .into_bytes(),
    );
    files.add("calibrate-friction-factor.json", json_line_bytes(&json));
    files.add(
        "calibrate-friction-factor.toml",
        fit.scenario_fragment().into_bytes(),
    );
    Ok(Page { files, json })
}
