//! The files of `hotadvisor static`: per-node CSV, well path, tension, normal force and the
//! drag (broomstick) chart, and a JSON summary with provenance.

use super::{curve, Page};
use crate::analysis::StaticAnalysis;
use crate::report::{add_chart_page, job_page, PageChart};
use crate::report::{
    csv_text, provenance, LineChart, Marker, OutputSet, ReportError, Series, SeriesStyle,
};
use crate::scenario::Scenario;
use crate::units::{format_force, format_length, format_torque};

const KN: f64 = 1e-3;

/// The JSON summary (`static --json` and `static.json`).
pub fn static_json(scenario: &Scenario, analysis: &StaticAnalysis) -> serde_json::Value {
    let s = &analysis.summary;
    serde_json::json!({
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
    })
}

/// The summary table (quantity, value) shown in the terminal and on `static.html`.
pub fn summary_rows(analysis: &StaticAnalysis) -> Vec<Vec<String>> {
    let s = &analysis.summary;
    let compression_at = s
        .max_compression_md_m
        .map_or("-".to_string(), format_length);
    vec![
        vec![
            "hook load, sliding with WOB".into(),
            format_force(s.hook_load_n),
        ],
        vec![
            "hook load, pick-up off bottom".into(),
            format_force(s.pickup_hook_load_n),
        ],
        vec![
            "hook load, slack-off off bottom".into(),
            format_force(s.slackoff_hook_load_n),
        ],
        vec![
            "hook load, free hanging".into(),
            format_force(s.free_hanging_hook_load_n),
        ],
        vec![
            "hook load, rotating off bottom".into(),
            format_force(s.rotating_off_hook_load_n),
        ],
        vec![
            "hook load, rotating on bottom".into(),
            format_force(s.rotating_on_hook_load_n),
        ],
        vec![
            "surface torque, rotating off bottom".into(),
            format_torque(s.torque_off_n_m),
        ],
        vec![
            "surface torque, rotating on bottom".into(),
            format_torque(s.torque_on_n_m),
        ],
        vec![
            "max compression (sliding)".into(),
            format!(
                "{} at {}",
                format_force(s.max_compression_n),
                compression_at
            ),
        ],
        vec!["bit force (WOB)".into(), format_force(s.bit_force_n)],
        vec!["drag while sliding".into(), format_force(s.sliding_drag_n)],
        vec!["nodes".into(), s.nodes.to_string()],
    ]
}

/// The well path in the vertical section (TVD down).
pub fn well_path_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let survey = &scenario.survey;
    let last = survey.at(survey.final_md_m());
    let azimuth = scenario
        .vertical_section_azimuth_rad
        .unwrap_or_else(|| last.east_m.atan2(last.north_m));
    let steps = 400;
    let path: Vec<(f64, f64)> = (0..=steps)
        .map(|i| {
            let md = survey.final_md_m() * i as f64 / steps as f64;
            (survey.vertical_section_m(md, azimuth), survey.at(md).tvd_m)
        })
        .collect();
    let string: Vec<(f64, f64)> = analysis
        .mesh
        .node_md_m
        .iter()
        .map(|&md| (survey.vertical_section_m(md, azimuth), survey.at(md).tvd_m))
        .collect();
    let mut chart = LineChart::new(
        &format!(
            "Well path: {} (vertical section at {:.1}° azimuth)",
            scenario.name,
            azimuth.to_degrees().rem_euclid(360.0)
        ),
        "Vertical section (m)",
        "TVD (m)",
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
    let md = &analysis.mesh.node_md_m;
    let tension = |t: &[f64]| curve(md, t, KN);
    let mut chart = LineChart::new(
        &format!("Axial force along the string: {}", scenario.name),
        "MD (m)",
        "Axial force (kN, tension +)",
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
    let limit = |t: &[f64]| curve(&limits.md_m, t, KN);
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
            md,
            &format!(
                "max compression {:.0} kN",
                analysis.summary.max_compression_n * KN
            ),
        ));
    }
    chart
}

/// Normal contact force per metre along MD while sliding.
pub fn normal_force_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let per_m = analysis.normal_force_per_metre(&analysis.sliding);
    let points = analysis
        .mesh
        .node_md_m
        .iter()
        .zip(&per_m)
        .map(|(&m, &n)| (m, n))
        .collect();
    let mut chart = LineChart::new(
        &format!("Normal contact force while sliding: {}", scenario.name),
        "MD (m)",
        "Normal force (N/m)",
    );
    chart.series.push(Series::line("sliding with WOB", points));
    chart
}

/// Hook load against bit depth over several friction factors (broomstick).
pub fn drag_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let chart_data = &analysis.drag_chart;
    let mut chart = LineChart::new(
        &format!("Drag chart (hook load vs bit depth): {}", scenario.name),
        "Bit depth (m MD)",
        "Hook load (kN)",
    );
    for drag in &chart_data.curves {
        let points = curve(&chart_data.bit_md_m, &drag.hook_load_n, KN);
        let style = if drag.label.starts_with("slack") {
            SeriesStyle::Dashed
        } else {
            SeriesStyle::Line
        };
        chart.series.push(Series::new(&drag.label, points, style));
    }
    let onset = &analysis.buckling_onset;
    let onset_curve = |h: &[f64]| curve(&onset.bit_md_m, h, KN);
    chart.series.push(Series::new(
        &format!("sinusoidal buckling onset (μ={:.3})", onset.friction_factor),
        onset_curve(&onset.sinusoidal_hook_load_n),
        SeriesStyle::Points,
    ));
    chart.series.push(Series::new(
        &format!("helical buckling onset (μ={:.3})", onset.friction_factor),
        onset_curve(&onset.helical_hook_load_n),
        SeriesStyle::Points,
    ));
    chart
        .vertical_markers
        .push(Marker::new(scenario.operation.bit_md_m, "bit depth"));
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
    ];
    files.add("static.csv", csv_text(&headers, &rows).into_bytes());
    let charts: Vec<PageChart> = vec![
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
            "drag-chart.svg",
            "Hook load against bit depth for several friction factors, with the buckling onset",
            drag_chart(scenario, analysis).to_svg()?,
        ),
    ];
    let mut page = job_page(
        &format!("Static torque and drag: {}", scenario.name),
        scenario,
    );
    page.heading(2, "Hook loads and compression");
    page.table(&["quantity", "value"], &summary_rows(analysis));
    for w in analysis.buckling.warnings() {
        page.note(&w);
    }
    add_chart_page(page, charts, scenario, "static.html", &mut files);
    let json = static_json(scenario, analysis);
    files.add("static.json", super::json_bytes(&json));
    Ok(Page { files, json })
}
