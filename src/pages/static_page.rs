//! The files of `hotadvisor static`: per-node CSV, well path, tension, normal force, the
//! drag (broomstick) and torque charts (in `static_drag`), and a JSON summary with
//! provenance.

use super::provenance;
use super::quantity::{self, depth_axis, force_axis, pressure_axis, Kind};
use super::Page;
use crate::analysis::{StaticAnalysis, StaticSummary};
use crate::output::{csv_text, OutputSet};
use crate::pages::{add_chart_page, job_page, PageChart};
use crate::report::{LineChart, Marker, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::UnitSystem;

/// The JSON summary (`static --json` and `static.json`).
pub fn static_json(scenario: &Scenario, analysis: &StaticAnalysis) -> serde_json::Value {
    let s = &analysis.summary;
    let mut json = serde_json::json!({
        "scenario": scenario.name,
        "hook_load_N": s.hook_load_n,
        "pickup_hook_load_N": s.pickup_hook_load_n,
        "slackoff_hook_load_N": s.slackoff_hook_load_n,
        "free_hanging_hook_load_N": s.free_hanging_hook_load_n,
        "rotating_off_hook_load_N": s.rotating_off_hook_load_n,
        "rotating_on_hook_load_N": s.rotating_on_hook_load_n,
        "torque_off_Nm": s.torque_off_n_m,
        "torque_on_Nm": s.torque_on_n_m,
        "max_compression_N": s.max_compression_n,
        "max_compression_md_m": s.max_compression_md_m,
        "bit_force_N": s.bit_force_n,
        "sliding_drag_N": s.sliding_drag_n,
        "buoyed_weight_N": s.buoyed_weight_n,
        "block_weight_N": scenario.operation.block_weight_n,
        "nodes": s.nodes,
        "buckling_mode": scenario.buckling,
        "buckling_sliding": analysis.buckling.sliding,
        "buckling_slackoff": analysis.buckling.slack_off,
        "buckling_warnings": analysis.buckling.warnings(),
        "hook_load_definition": "axial force at node 0 (the surface) plus the block weight",
        "friction_factors": scenario.field_factors(),
        "provenance": provenance::provenance(scenario),
    });
    if let Some(soft) = &analysis.soft {
        add_stiff_keys(&mut json, analysis, soft);
    }
    json
}

/// The hook loads and torques of a summary as (JSON key, value in SI), in report order.
fn load_figures(s: &StaticSummary) -> [(&'static str, f64); 8] {
    [
        ("hook_load_N", s.hook_load_n),
        ("pickup_hook_load_N", s.pickup_hook_load_n),
        ("slackoff_hook_load_N", s.slackoff_hook_load_n),
        ("free_hanging_hook_load_N", s.free_hanging_hook_load_n),
        ("rotating_off_hook_load_N", s.rotating_off_hook_load_n),
        ("rotating_on_hook_load_N", s.rotating_on_hook_load_n),
        ("torque_off_Nm", s.torque_off_n_m),
        ("torque_on_Nm", s.torque_on_n_m),
    ]
}

/// The stiff string's keys (MODEL.md 4.2): the model, the element length and smoothing
/// window, the largest bending stress, and each hook load and torque of the soft string with
/// the difference (stiff − soft); only with `statics.model = "stiff"`, so the soft string's
/// JSON stays as it was.
fn add_stiff_keys(json: &mut serde_json::Value, analysis: &StaticAnalysis, soft: &StaticAnalysis) {
    let (stress, stress_md) = analysis.max_bending_stress();
    let (window_min, window_max) = analysis.smoothing_window_range_m();
    let stiff_figures = load_figures(&analysis.summary);
    let soft_figures = load_figures(&soft.summary);
    let soft_values: serde_json::Map<String, serde_json::Value> = soft_figures
        .iter()
        .map(|(k, v)| (k.to_string(), (*v).into()))
        .collect();
    let differences: serde_json::Map<String, serde_json::Value> = stiff_figures
        .iter()
        .zip(&soft_figures)
        .map(|((k, a), (_, b))| (k.to_string(), (a - b).into()))
        .collect();
    let contact = analysis.largest_contact_change().map(|(md, soft_n, stiff_n)| {
        serde_json::json!({"md_m": md, "soft_N_per_m": soft_n, "stiff_N_per_m": stiff_n})
    });
    let extra = serde_json::json!({
        "statics_model": analysis.model,
        "element_length_m": analysis.element_length_m,
        "smoothing_window_m": {"min": window_min, "max": window_max},
        "max_bending_stress_Pa": stress,
        "max_bending_stress_md_m": stress_md,
        "soft_string": soft_values,
        "stiff_minus_soft": differences,
        "largest_contact_change": contact,
        "statics_warnings": analysis.statics_warnings(),
    });
    if let (Some(map), serde_json::Value::Object(extra)) = (json.as_object_mut(), extra) {
        map.extend(extra);
    }
}

/// The columns of [`summary_rows`]: the value alone, or with the stiff string the value, the
/// soft string's and the difference.
pub fn summary_headers(analysis: &StaticAnalysis) -> Vec<&'static str> {
    match analysis.soft {
        None => vec!["quantity", "value"],
        Some(_) => vec!["quantity", "stiff string", "soft string", "stiff − soft"],
    }
}

/// The summary table shown in the terminal and on `static.html` (columns:
/// [`summary_headers`]); with the stiff string each hook load and torque has the soft
/// string's value and the difference beside it, and the bending rows follow.
/// Forces, torques and depths in `units`, the other system beside.
pub fn summary_rows(analysis: &StaticAnalysis, units: UnitSystem) -> Vec<Vec<String>> {
    let s = &analysis.summary;
    let force = |n: f64| quantity::force(n, units);
    let length = |m: f64| quantity::length(m, units);
    let compression_at = s.max_compression_md_m.map_or("-".to_string(), length);
    let labels = [
        "hook load, sliding with WOB",
        "hook load, pick-up off bottom",
        "hook load, slack-off off bottom",
        "hook load, free hanging",
        "hook load, rotating off bottom",
        "hook load, rotating on bottom",
        "surface torque, rotating off bottom",
        "surface torque, rotating on bottom",
    ];
    let soft = analysis.soft.as_ref().map(|a| load_figures(&a.summary));
    let mut rows: Vec<Vec<String>> = labels
        .iter()
        .zip(load_figures(s))
        .enumerate()
        .map(|(i, (label, (_, value)))| {
            let text = |v: f64| {
                if i < 6 {
                    force(v)
                } else {
                    quantity::torque(v, units)
                }
            };
            let mut row = vec![label.to_string(), text(value)];
            if let Some(soft) = &soft {
                row.push(text(soft[i].1));
                row.push(text(value - soft[i].1));
            }
            row
        })
        .collect();
    let blank = |row: Vec<String>| -> Vec<String> {
        let width = if soft.is_some() { 4 } else { 2 };
        let mut row = row;
        row.resize(width, String::new());
        row
    };
    rows.push(blank(vec![
        "max compression (sliding)".into(),
        format!("{} at {}", force(s.max_compression_n), compression_at),
    ]));
    rows.push(blank(vec!["bit force (WOB)".into(), force(s.bit_force_n)]));
    rows.push(blank(vec![
        "drag while sliding".into(),
        force(s.sliding_drag_n),
    ]));
    rows.push(blank(vec!["nodes".into(), s.nodes.to_string()]));
    let (stress, stress_md) = analysis.max_bending_stress();
    rows.push(blank(vec![
        "max bending stress (sliding)".into(),
        format!(
            "{} at {}",
            quantity::pressure(stress, units),
            length(stress_md)
        ),
    ]));
    if analysis.soft.is_some() {
        let (low, high) = analysis.smoothing_window_range_m();
        rows.push(blank(vec![
            "curvature smoothing window Ls".into(),
            format!(
                "{:.2} to {:.2} {}",
                low * depth_axis(units).1,
                high * depth_axis(units).1,
                depth_axis(units).0
            ),
        ]));
        if let Some((md, soft_n, stiff_n)) = analysis.largest_contact_change() {
            let per_length = |x: f64| quantity::one(x, Kind::ForcePerLength, units);
            let shown = quantity::shown(Kind::ForcePerLength, units);
            rows.push(vec![
                "largest contact-force change (sliding)".into(),
                format!("{} at {}", per_length(stiff_n), length(md)),
                per_length(soft_n),
                format!(
                    "{:+.*} {}",
                    shown.digits,
                    (stiff_n - soft_n) * shown.per_si,
                    shown.unit
                ),
            ]);
        }
    }
    rows
}

/// The well path in the vertical section (TVD down), of the survey as given.
pub fn well_path_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let (unit, per_m) = depth_axis(scenario.display_units);
    let survey = &scenario.survey_as_given;
    let last = survey.at(survey.final_md_m());
    let azimuth = scenario
        .vertical_section_azimuth_rad
        .unwrap_or_else(|| last.east_m.atan2(last.north_m));
    let steps = 400;
    let path: Vec<(f64, f64)> = (0..=steps)
        .map(|i| {
            let md = survey.final_md_m() * i as f64 / steps as f64;
            (
                survey.vertical_section_m(md, azimuth) * per_m,
                survey.at(md).tvd_m * per_m,
            )
        })
        .collect();
    let string: Vec<(f64, f64)> = analysis
        .mesh
        .node_md_m
        .iter()
        .map(|&md| {
            (
                survey.vertical_section_m(md, azimuth) * per_m,
                survey.at(md).tvd_m * per_m,
            )
        })
        .collect();
    let mut chart = LineChart::new(
        &format!(
            "Well path: {} (vertical section at {:.1}° azimuth)",
            scenario.name,
            azimuth.to_degrees().rem_euclid(360.0)
        ),
        &format!("Vertical section ({unit})"),
        &format!("TVD ({unit})"),
    );
    chart.y_inverted = true;
    chart
        .series
        .push(Series::new("survey", path, SeriesStyle::Dashed));
    chart.series.push(Series::line("string", string));
    chart
}

/// Axial force along MD for sliding, pick-up and slack-off.
pub fn tension_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let units = scenario.display_units;
    let (depth_unit, per_m) = depth_axis(units);
    let (force_unit, per_n) = force_axis(units);
    let along = |md: &[f64], t: &[f64]| -> Vec<(f64, f64)> {
        md.iter()
            .zip(t)
            .map(|(&x, &y)| (x * per_m, y * per_n))
            .collect()
    };
    let md = &analysis.mesh.node_md_m;
    let tension = |t: &[f64]| along(md, t);
    let mut chart = LineChart::new(
        &format!("Axial force along the string: {}", scenario.name),
        &format!("MD ({depth_unit})"),
        &format!("Axial force ({force_unit}, tension +)"),
    );
    chart.series.push(Series::line(
        "sliding with WOB",
        tension(&analysis.sliding.node_tension_n),
    ));
    chart.series.push(Series::new(
        "pick-up (off bottom)",
        tension(&analysis.pickup.node_tension_n),
        SeriesStyle::Dashed,
    ));
    chart.series.push(Series::new(
        "slack-off (off bottom)",
        tension(&analysis.slackoff.node_tension_n),
        SeriesStyle::Dashed,
    ));
    let limits = analysis.buckling.limits.tension_curves();
    let limit = |t: &[f64]| along(&limits.md_m, t);
    chart.series.push(Series::new(
        "sinusoidal buckling limit",
        limit(&limits.sinusoidal_tension_n),
        SeriesStyle::Dashed,
    ));
    chart.series.push(Series::new(
        "helical buckling limit",
        limit(&limits.helical_tension_n),
        SeriesStyle::Dashed,
    ));
    chart.horizontal_markers.push(Marker::new(0.0, "neutral"));
    if let Some(md) = analysis.summary.max_compression_md_m {
        chart.vertical_markers.push(Marker::new(
            md * per_m,
            &format!(
                "max compression {}",
                quantity::one(analysis.summary.max_compression_n, Kind::Force, units)
            ),
        ));
    }
    chart
}

/// Normal contact force per metre along MD while sliding; with the stiff string, the soft
/// string's beside it.
pub fn normal_force_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let units = scenario.display_units;
    let (depth_unit, per_m) = depth_axis(units);
    let (force_unit, per_n_m) = quantity::axis(Kind::ForcePerLength, units);
    let along = |a: &StaticAnalysis| -> Vec<(f64, f64)> {
        let per_metre = a.normal_force_per_metre(&a.sliding);
        a.mesh
            .node_md_m
            .iter()
            .zip(per_metre)
            .map(|(&md, n)| (md * per_m, n * per_n_m))
            .collect()
    };
    let mut chart = LineChart::new(
        &format!("Normal contact force while sliding: {}", scenario.name),
        &format!("MD ({depth_unit})"),
        &format!("Normal force ({force_unit})"),
    );
    match &analysis.soft {
        None => chart
            .series
            .push(Series::line("sliding with WOB", along(analysis))),
        Some(soft) => {
            chart.series.push(Series::line(
                "stiff string, sliding with WOB",
                along(analysis),
            ));
            chart.series.push(Series::new(
                "soft string, sliding with WOB",
                along(soft),
                SeriesStyle::Dashed,
            ));
        }
    }
    chart
}

/// Bending stress `σb = E·κ̄·OD/2` along the string while sliding (MPa), MODEL.md 4.2.
pub fn bending_stress_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let units = scenario.display_units;
    let (depth_unit, per_m) = depth_axis(units);
    let (pressure_unit, per_pa) = pressure_axis(units);
    let mut chart = LineChart::new(
        &format!("Bending stress while sliding: {}", scenario.name),
        &format!("MD ({depth_unit})"),
        &format!("Bending stress ({pressure_unit})"),
    );
    chart.series.push(Series::line(
        "σb = E·κ·OD/2, curvature smoothed over Ls",
        analysis
            .mesh
            .node_md_m
            .iter()
            .zip(&analysis.node_bending_stress_pa)
            .map(|(&md, &s)| (md * per_m, s * per_pa))
            .collect(),
    ));
    chart
}

/// All files of the static report.
pub fn static_page(scenario: &Scenario, analysis: &StaticAnalysis) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    let mesh = &analysis.mesh;
    let per_m = analysis.normal_force_per_metre(&analysis.sliding);
    let rows: Vec<Vec<f64>> = (0..mesh.node_md_m.len())
        .map(|j| {
            vec![
                mesh.node_md_m[j],
                mesh.node_tvd_m[j],
                mesh.node_inclination_rad[j].to_degrees(),
                analysis.sliding.node_tension_n[j],
                analysis.pickup.node_tension_n[j],
                analysis.slackoff.node_tension_n[j],
                analysis.sliding.node_normal_force_n[j],
                per_m[j],
                analysis.node_bending_stress_pa[j],
            ]
        })
        .collect();
    let headers = [
        "md_m",
        "tvd_m",
        "inclination_deg",
        "tension_sliding_N",
        "tension_pickup_N",
        "tension_slackoff_N",
        "normal_force_N",
        "normal_force_N_per_m",
        "bending_stress_Pa",
    ];
    files.add("static.csv", csv_text(&headers, &rows).into_bytes());
    let mut charts: Vec<PageChart> = vec![
        (
            "well-path.svg",
            "Well path in the vertical section, TVD down",
            well_path_chart(scenario, analysis).to_svg()?,
        ),
        (
            "tension.svg",
            "Axial force along the string with the buckling limits",
            tension_chart(scenario, analysis).to_svg()?,
        ),
        (
            "normal-force.svg",
            "Normal contact force per metre while sliding",
            normal_force_chart(scenario, analysis).to_svg()?,
        ),
        (
            "bending-stress.svg",
            "Bending stress along the string while sliding (the curvature smoothed over the bending length)",
            bending_stress_chart(scenario, analysis).to_svg()?,
        ),
        (
            "drag-chart.svg",
            "Hook load against bit depth for several friction factors, with the buckling onset",
            super::static_drag::drag_chart(scenario, analysis).to_svg()?,
        ),
        (
            "torque.svg",
            "Surface torque rotating off and on bottom against bit depth, with the scenario's friction",
            super::static_drag::torque_chart(scenario, analysis).to_svg()?,
        ),
    ];
    if let Some(chart) = super::tortuosity::dogleg_chart(scenario) {
        let caption = "Dogleg severity against MD, with the tortuosity and as given";
        charts.push(("dogleg-severity.svg", caption, chart.to_svg()?));
    }
    let mut page = job_page(
        &format!("Static torque and drag: {}", scenario.name),
        scenario,
    );
    page.heading(2, "Hook loads and compression");
    page.table(
        &summary_headers(analysis),
        &summary_rows(analysis, scenario.display_units),
    );
    for w in analysis.buckling.warnings_in(scenario.display_units) {
        page.note(&w);
    }
    for w in analysis.statics_warnings() {
        page.note(&w);
    }
    if let Some(note) = super::static_drag::bit_torque_note(scenario) {
        page.note(&note);
    }
    add_chart_page(page, charts, scenario, "static.html", &mut files);
    let json = static_json(scenario, analysis);
    files.add("static.json", super::json_bytes(&json));
    Ok(Page { files, json })
}
