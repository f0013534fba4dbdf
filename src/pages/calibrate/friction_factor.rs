//! The report of `calibrate friction-factor` on a CSV or LAS log against bit depth (MODEL.md
//! Section 4): the result and point tables, `calibrate-friction-factor.svg` (measured and
//! predicted hook load), `.json` and `.toml` (the fragment to paste).

use super::super::{json_line_bytes, Page};
use crate::calibrate::FrictionFactorFit;
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::report::{LineChart, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::{format_force, format_length};
use serde_json::{json, Value};

/// Column headers of [`point_rows`].
pub const POINT_HEADERS: [&str; 3] = ["bit depth", "measured", "predicted"];

/// The fitted factors, RMSE and MRE as (quantity, value) rows.
pub fn result_rows(fit: &FrictionFactorFit) -> Vec<Vec<String>> {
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
            format_force(fit.single_rmse_n),
        ]);
    }
    rows.push(vec!["RMSE".to_string(), format_force(fit.rmse_n)]);
    rows.push(vec!["MRE".to_string(), format!("{:.4}", fit.mre)]);
    rows
}

/// One row per compared bit depth: measured and predicted hook load.
pub fn point_rows(fit: &FrictionFactorFit) -> Vec<Vec<String>> {
    fit.points
        .iter()
        .map(|p| {
            vec![
                format_length(p.md_m),
                format_force(p.measured_n),
                format_force(p.predicted_n),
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

/// Measured and predicted hook load against bit depth (kN).
pub fn fit_chart(fit: &FrictionFactorFit, name: &str) -> LineChart {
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
        "Bit depth (m MD)",
        "Hook load (kN)",
    );
    chart.series.push(Series::new(
        "measured",
        sorted
            .iter()
            .map(|p| (p.md_m, p.measured_n * 1e-3))
            .collect(),
        SeriesStyle::Points,
    ));
    chart.series.push(Series::line(
        &label,
        sorted
            .iter()
            .map(|p| (p.md_m, p.predicted_n * 1e-3))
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
        fit_chart(fit, &scenario.name).to_svg()?.into_bytes(),
    );
    files.add("calibrate-friction-factor.json", json_line_bytes(&json));
    files.add(
        "calibrate-friction-factor.toml",
        fit.scenario_fragment().into_bytes(),
    );
    Ok(Page { files, json })
}
