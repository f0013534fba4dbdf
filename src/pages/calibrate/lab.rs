//! The reports of the lab fits of MODEL.md Section 12 (`calibrate dr`, `calibrate empirical`,
//! `calibrate dahl`): the parameter tables, and per law `calibrate-<law>.svg` (lab data and
//! fitted curve), `.json` and `.toml` (the fragment to paste).
//!
//! **Decision** (issue 30 item 2): these pages stay in the lab's SI units (mm/s, N, mm) on
//! every run, `--units oilfield` too: the lab commands take a lab table and no scenario, so
//! there is no scenario's unit system to follow, and a tribometer's data are SI.

use super::super::{json_line_bytes, Page};
use crate::calibrate::{DahlFit, DrFit, EmpiricalFit};
use crate::friction::{DieterichRuina, EmpiricalReading};
use crate::output::OutputSet;
use crate::report::{LineChart, ReportError, Series, SeriesStyle};
use serde_json::{json, Value};
use std::path::Path;

/// Points drawn on each fitted curve.
const CURVE_POINTS: usize = 60;

/// Column headers of [`dr_rows`].
pub const DR_HEADERS: [&str; 3] = ["parameter", "fitted", "paper (MODEL.md §6)"];
/// Column headers of [`empirical_rows`].
pub const EMPIRICAL_HEADERS: [&str; 5] = ["reading", "k", "c", "RMSE", "R²"];
/// Column headers of [`dahl_rows`].
pub const DAHL_HEADERS: [&str; 2] = ["parameter", "fitted"];
/// Column headers of [`dahl_test_rows`].
pub const DAHL_TEST_HEADERS: [&str; 4] = ["test", "ξ", "measured μdf", "simulated μdf"];

/// The name of a reading of the vibration table's velocity column (`as-printed`, `scaled`).
pub fn reading_name(reading: EmpiricalReading) -> &'static str {
    match reading {
        EmpiricalReading::AsPrinted => "as-printed",
        EmpiricalReading::Scaled => "scaled",
    }
}

/// The file name of `path` (the whole path when it has none).
fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// A fit chart titled `title` with the lab table's points drawn first.
fn lab_chart(title: &str, x_label: &str, y_label: &str, data: Vec<(f64, f64)>) -> LineChart {
    let mut chart = LineChart::new(title, x_label, y_label);
    chart
        .series
        .push(Series::new("lab data", data, SeriesStyle::Points));
    chart
}

/// The fitted D-R parameters beside the paper's, then RMSE and R².
pub fn dr_rows(fit: &DrFit) -> Vec<Vec<String>> {
    let l = &fit.law;
    let paper = DieterichRuina::PAPER;
    [
        ("mu_star", l.mu_star, paper.mu_star),
        ("v_star_mm_s", l.v_star_mm_s, paper.v_star_mm_s),
        ("a", l.a, paper.a),
        ("b", l.b, paper.b),
        ("c", l.c, paper.c),
        ("eps_mm_s", l.eps_mm_s, paper.eps_mm_s),
        ("RMSE", fit.rmse, fit.paper_rmse),
    ]
    .iter()
    .map(|(name, fitted, paper)| {
        vec![
            name.to_string(),
            format!("{fitted:.6}"),
            format!("{paper:.6}"),
        ]
    })
    .chain(std::iter::once(vec![
        "R²".to_string(),
        format!("{:.4}", fit.r_squared),
        String::new(),
    ]))
    .collect()
}

/// The report of a D-R fit to the lab table `data`: `calibrate-dr.svg`, `.json`, `.toml`.
pub fn dr_page(fit: &DrFit, data: &Path) -> Result<Page, ReportError> {
    let l = &fit.law;
    let json = json!({
        "source": data.display().to_string(),
        "mu_star": l.mu_star, "v_star_mm_s": l.v_star_mm_s, "a": l.a, "b": l.b, "c": l.c, "eps_mm_s": l.eps_mm_s,
        "rmse": fit.rmse, "r_squared": fit.r_squared, "paper_rmse": fit.paper_rmse, "n_points": fit.n_points,
        "free_v_star": fit.free_v_star, "free_eps": fit.free_eps, "sign_constrained": fit.sign_constrained, "c_at_bound": fit.c_at_bound,
    });
    let mut chart = lab_chart(
        &format!("Dieterich-Ruina fit: {}", file_name(data)),
        "Sliding velocity (mm/s)",
        "Friction coefficient μ",
        fit.data_points(),
    );
    chart.series.push(Series::line(
        &format!("fitted law (RMSE {:.4})", fit.rmse),
        fit.curve(CURVE_POINTS),
    ));
    let paper: Vec<(f64, f64)> = fit
        .curve(CURVE_POINTS)
        .iter()
        .map(|&(v, _)| (v, DieterichRuina::PAPER.mu_mm_s(v)))
        .collect();
    chart.series.push(Series::new(
        &format!("paper's law (RMSE {:.4})", fit.paper_rmse),
        paper,
        SeriesStyle::Dashed,
    ));
    fit_page("dr", &chart, json, &fit.scenario_fragment())
}

/// One row per reading: k, c, RMSE and R².
pub fn empirical_rows(fits: &[&EmpiricalFit]) -> Vec<Vec<String>> {
    fits.iter()
        .map(|f| {
            vec![
                reading_name(f.reading).to_string(),
                format!("{:.4}", f.law.k),
                format!("{:.4}", f.law.c),
                format!("{:.4}", f.rmse),
                format!("{:.4}", f.r_squared),
            ]
        })
        .collect()
}

fn empirical_json(fit: &EmpiricalFit) -> Value {
    json!({ "reading": reading_name(fit.reading), "k": fit.law.k, "c": fit.law.c, "rmse": fit.rmse, "r_squared": fit.r_squared, "rmse_log": fit.rmse_log })
}

/// The report of the empirical-law fits to the lab table `data`, `primary` (one of
/// `readings`) charted and at the top of the JSON: `calibrate-empirical.svg`, `.json`, `.toml`.
pub fn empirical_page(
    primary: &EmpiricalFit,
    readings: [&EmpiricalFit; 2],
    data: &Path,
) -> Result<Page, ReportError> {
    let mut json = empirical_json(primary);
    json["source"] = json!(data.display().to_string());
    json["n_points"] = json!(primary.n_points);
    json["readings"] = json!(readings.map(empirical_json));
    let mut chart = lab_chart(
        &format!(
            "Empirical law fit ({} velocities): {}",
            reading_name(primary.reading),
            file_name(data)
        ),
        "Velocity ratio ξ = va/vs",
        "Mean vibrating friction coefficient μdf",
        primary.data_points(),
    );
    chart.series.push(Series::line(
        &format!(
            "k·ξ^c, k = {:.4}, c = {:.4} (RMSE {:.4})",
            primary.law.k, primary.law.c, primary.rmse
        ),
        primary.curve(CURVE_POINTS),
    ));
    fit_page("empirical", &chart, json, &primary.scenario_fragment())
}

/// δ0, μ0, RMSE and R² of a Dahl fit.
pub fn dahl_rows(fit: &DahlFit) -> Vec<Vec<String>> {
    let mu0 = fit.mu0.map_or(
        "per test (sliding_friction_N / normal_load_N)".to_string(),
        |m| format!("{m:.4}"),
    );
    let delta0 = if fit.soundness.sound {
        format!("{:.4}", fit.delta0_mm)
    } else {
        format!("{:.4} (not a result: see below)", fit.delta0_mm)
    };
    vec![
        vec!["delta0_mm".to_string(), delta0],
        vec!["mu0".to_string(), mu0],
        vec!["RMSE".to_string(), format!("{:.4}", fit.rmse)],
        vec!["R²".to_string(), format!("{:.4}", fit.r_squared)],
        vec!["fit".to_string(), soundness_word(fit).to_string()],
    ]
}

/// `sound` or `NOT SOUND`.
fn soundness_word(fit: &DahlFit) -> &'static str {
    if fit.soundness.sound {
        "sound"
    } else {
        "NOT SOUND"
    }
}

/// One row per lab test: ξ, measured and simulated μdf.
pub fn dahl_test_rows(fit: &DahlFit) -> Vec<Vec<String>> {
    fit.tests
        .iter()
        .map(|t| {
            vec![
                format!("{}", t.index + 1),
                format!("{:.2}", t.velocity_ratio),
                format!("{:.4}", t.measured_mu_df),
                format!("{:.4}", t.simulated_mu_df),
            ]
        })
        .collect()
}

/// The report of a Dahl fit to the lab table `data`: `calibrate-dahl.svg`, `.json`, `.toml`.
pub fn dahl_page(fit: &DahlFit, data: &Path) -> Result<Page, ReportError> {
    let json = json!({
        "source": data.display().to_string(), "reading": reading_name(fit.reading),
        "delta0_mm": fit.delta0_mm, "mu0": fit.mu0, "rmse": fit.rmse, "r_squared": fit.r_squared, "n_points": fit.n_points,
        "at_search_bound": fit.at_search_bound, "sound": fit.soundness.sound, "not_sound_because": fit.soundness.reasons,
        "steps_per_cycle": fit.steps_per_cycle, "tests": fit.tests,
    });
    let title = if fit.soundness.sound {
        format!(
            "Dahl fit, δ0 = {:.3} mm: {}",
            fit.delta0_mm,
            file_name(data)
        )
    } else {
        format!(
            "Dahl fit NOT SOUND (δ0 at its search bound or R² < 0: no δ0 from this table): {}",
            file_name(data)
        )
    };
    let mut chart = lab_chart(
        &title,
        "Velocity ratio ξ = va/vs",
        "Mean vibrating friction coefficient μdf",
        fit.data_points(),
    );
    let simulated: Vec<(f64, f64)> = fit
        .tests
        .iter()
        .map(|t| (t.velocity_ratio, t.simulated_mu_df))
        .collect();
    chart.series.push(Series::new(
        &format!("simulated tests (RMSE {:.4})", fit.rmse),
        simulated,
        SeriesStyle::Points,
    ));
    chart.series.push(Series::new(
        "simulated, mean test",
        fit.curve(CURVE_POINTS),
        SeriesStyle::Dashed,
    ));
    fit_page("dahl", &chart, json, &fit.scenario_fragment())
}

/// `calibrate-<law>.svg`, `.json` and `.toml`.
fn fit_page(
    law: &str,
    chart: &LineChart,
    json: Value,
    fragment: &str,
) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    files.add(
        &format!("calibrate-{law}.svg"),
        chart.to_svg()?.into_bytes(),
    );
    files.add(&format!("calibrate-{law}.json"), json_line_bytes(&json));
    files.add(
        &format!("calibrate-{law}.toml"),
        fragment.as_bytes().to_vec(),
    );
    Ok(Page { files, json })
}
