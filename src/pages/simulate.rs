//! The files of `hotadvisor simulate`: time series and per-node CSV, hook load and WOB
//! against time, the vibration-amplitude profile with the propagation extent, the friction
//! profile with and without the HOT, and the JSON summary.

use super::provenance;
use super::{curve, Page};
use crate::dynamics::SimulationResult;
use crate::output::{csv_text, OutputSet};
use crate::pages::quantity::{self, depth_axis, force_axis, Kind};
use crate::pages::{add_chart_page, job_page, PageChart};
use crate::report::{LineChart, Marker, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::UnitSystem;
use serde_json::{json, Value};

const MM_S: f64 = 1e3;

/// The JSON summary of one simulation (keys named with units).
pub fn simulate_json(scenario: &Scenario, r: &SimulationResult) -> Value {
    let mut out = json!({
        "scenario": scenario.name,
        "scheme": r.scheme.name(),
        "amplitude_N": r.spec.amplitude_n,
        "frequency_Hz": r.spec.frequency_hz,
        "placement_m": r.placement_m,
        "excitation": r.spec.excitation.name(),
        "bit": r.spec.bit,
        "drag_reduction": r.drag_reduction,
        "drag_without_hot_N": r.drag_without_hot_n,
        "drag_with_hot_N": r.drag_with_hot_n,
        "propagation_length_m": r.propagation.length_m,
        "propagation_above_m": r.propagation.above_m,
        "propagation_below_m": r.propagation.below_m,
        "propagation_top_md_m": r.propagation.top_md_m,
        "propagation_bottom_md_m": r.propagation.bottom_md_m,
        "other_nodes_above_threshold": r.propagation.other_nodes_above_threshold,
        "hook_load_static_N": r.hook_load_static_n,
        "hook_load_mean_N": r.hook_load.mean,
        "hook_load_min_N": r.hook_load.min,
        "hook_load_max_N": r.hook_load.max,
        "hook_load_definition": "tension of the top element (mean of its end tensions), without block weight",
        "wob_mean_N": r.wob.mean,
        "wob_amplitude_N": r.wob_amplitude_n,
        "wob_std_N": r.wob.std,
        "wob_fluctuation_ratio": r.wob_fluctuation_ratio,
        "wob_gain_N": r.wob_gain_n,
        "zone_nodes_mean": r.zone_nodes_mean,
        "stick_slip": r.stick_slip,
        "dt_s": r.dt_s,
        "dt_bound_s": r.dt_bound_s,
        "duration_s": r.duration_s,
        "averaging_s": r.averaging_s,
        "nodes": r.nodes,
        "steps": r.steps,
        "warnings": r.warnings,
        "friction_factors": scenario.field_factors(),
        "provenance": provenance::provenance(scenario),
    });
    if let (Value::Object(o), false) = (&mut out, r.tool_zones.is_empty()) {
        // Several tools (MODEL.md Section 15), run at relative phase 0.
        o.insert("placements_m".into(), json!(r.tool_placements_m));
        o.insert("tool_zones".into(), json!(r.tool_zones));
        o.insert("relative_phase_rad".into(), json!(0.0));
        o.insert(
            "left_out".into(),
            json!(crate::optimize::phases::MUD_COUPLING_LEFT_OUT),
        );
    }
    out
}

/// What the terminal and `simulate.html` say when the run stick-slips without the HOT.
pub const STICK_SLIP_NOTE: &str = "with the D-R law at the planned ROP, steady sliding is unstable: the string stick-slips axially without the HOT (a real prediction of this friction law); D0 is the mean drag of a no-HOT run";

/// Two forces (N) in `units` with the other beside, separated by `between`, e.g.
/// `12.0 kN (2.70 klbf) / …`.
fn forces(a_n: f64, between: &str, b_n: f64, units: UnitSystem) -> String {
    format!(
        "{} {between} {}",
        quantity::force(a_n, units),
        quantity::force(b_n, units)
    )
}

/// The summary table (quantity, value) shown in the terminal and on `simulate.html`.
/// Quantities in `units`, the other system beside.
pub fn summary_rows(result: &SimulationResult, units: UnitSystem) -> Vec<Vec<String>> {
    let length = |m: f64| quantity::length(m, units);
    let force = |n: f64| quantity::force(n, units);
    let p = &result.propagation;
    vec![
        vec![
            "HOT amplitude, frequency".into(),
            format!(
                "{}, {} Hz",
                force(result.spec.amplitude_n),
                result.spec.frequency_hz
            ),
        ],
        vec![
            "HOT placement (lower end from bit)".into(),
            length(result.placement_m),
        ],
        vec![
            "drag reduction".into(),
            format!("{:.2} %", 100.0 * result.drag_reduction),
        ],
        vec![
            "drag without / with HOT".into(),
            forces(
                result.drag_without_hot_n,
                "/",
                result.drag_with_hot_n,
                units,
            ),
        ],
        vec![
            "propagation length".into(),
            format!(
                "{} ({} above, {} below)",
                length(p.length_m),
                quantity::one(p.above_m, Kind::Depth, units),
                quantity::one(p.below_m, Kind::Depth, units)
            ),
        ],
        vec![
            "hook load static / mean".into(),
            forces(result.hook_load_static_n, "/", result.hook_load.mean, units),
        ],
        vec![
            "hook load min .. max".into(),
            forces(result.hook_load.min, "..", result.hook_load.max, units),
        ],
        vec![
            "WOB mean (gain)".into(),
            format!(
                "{} ({:+.*} {})",
                force(result.wob.mean),
                quantity::shown(Kind::Force, units).digits,
                result.wob_gain_n * force_axis(units).1,
                force_axis(units).0
            ),
        ],
        vec![
            "WOB amplitude (fluctuation)".into(),
            format!(
                "{} ({:.3})",
                force(result.wob_amplitude_n),
                result.wob_fluctuation_ratio
            ),
        ],
        vec![
            "stick-slip without HOT".into(),
            if result.stick_slip {
                "yes".into()
            } else {
                "no".into()
            },
        ],
    ]
}

/// Where a run's tools are, for a chart title, in `units`: `HOT at 555 m from the bit` for
/// one tool, `tool 1 at 555 m and tool 2 at 705 m from the bit` for several.
fn placements_text(r: &SimulationResult, units: UnitSystem) -> String {
    let (unit, per_m) = depth_axis(units);
    let d: Vec<String> = if r.tool_placements_m.is_empty() {
        vec![format!("{:.0}", r.placement_m * per_m)]
    } else {
        r.tool_placements_m
            .iter()
            .map(|x| format!("{:.0}", x * per_m))
            .collect()
    };
    match d.as_slice() {
        [one] => format!("HOT at {one} {unit} from the bit"),
        several => {
            let each: Vec<String> = several
                .iter()
                .enumerate()
                .map(|(i, d)| format!("tool {} at {d} {unit}", i + 1))
                .collect();
            format!("{} from the bit", each.join(" and "))
        }
    }
}

/// Hook load and WOB against time, forces in the scenario's units.
pub fn time_chart(scenario: &Scenario, r: &SimulationResult) -> Option<LineChart> {
    let series = r.series.as_ref()?;
    let units = scenario.display_units;
    let (force_unit, per_n) = force_axis(units);
    let pts = |y: &[f64]| curve(&series.time_s, y, per_n);
    let mut chart = LineChart::new(
        &format!(
            "Hook load and WOB: {} ({}, Fa {}, f {:.2} Hz, {})",
            scenario.name,
            r.scheme,
            quantity::one(r.spec.amplitude_n, Kind::Force, units),
            r.spec.frequency_hz,
            placements_text(r, units)
        ),
        "Time (s)",
        &format!("Force ({force_unit})"),
    );
    chart.series.push(Series::line(
        "hook load (top element)",
        pts(&series.hook_load_n),
    ));
    chart.series.push(Series::line("WOB", pts(&series.wob_n)));
    chart.horizontal_markers.push(Marker::new(
        r.hook_load_static_n * per_n,
        "static hook load",
    ));
    chart.horizontal_markers.push(Marker::new(
        scenario.operation.wob_n * per_n,
        "WOB set point",
    ));
    chart.shaded_x_ranges.push((
        r.duration_s - r.averaging_s,
        r.duration_s,
        "averaging window".into(),
    ));
    Some(chart)
}

/// Vibration velocity amplitude (mm/s in either system: a small velocity) against distance
/// from the bit in the scenario's units, with vs and the extent.
pub fn amplitude_chart(scenario: &Scenario, r: &SimulationResult) -> LineChart {
    let p = &r.profile;
    let (depth_unit, per_m) = depth_axis(scenario.display_units);
    let length = |m: f64| quantity::one(m, Kind::Depth, scenario.display_units);
    let points = p
        .distance_from_bit_m
        .iter()
        .zip(&p.va_m_per_s)
        .skip(1)
        .map(|(&d, &va)| (d * per_m, va * MM_S))
        .collect();
    let mut chart = LineChart::new(
        &format!(
            "Vibration velocity amplitude: {} ({})",
            scenario.name, r.scheme
        ),
        &format!("Distance from bit ({depth_unit})"),
        "va (mm/s)",
    );
    chart.series.push(Series::line("va (lock-in at f)", points));
    chart.horizontal_markers.push(Marker::new(
        scenario.sliding_velocity_m_per_s() * MM_S,
        "sliding velocity vs",
    ));
    let bit = scenario.operation.bit_md_m;
    if r.tool_zones.is_empty() {
        if r.propagation.length_m > 0.0 {
            chart.shaded_x_ranges.push((
                (bit - r.propagation.bottom_md_m) * per_m,
                (bit - r.propagation.top_md_m) * per_m,
                format!("propagation {}", length(r.propagation.length_m)),
            ));
        }
        chart
            .vertical_markers
            .push(Marker::new(r.placement_m * per_m, "HOT"));
        return chart;
    }
    // Several tools (MODEL.md Section 15): each tool and its zone.
    for (i, (zone, &d)) in r.tool_zones.iter().zip(&r.tool_placements_m).enumerate() {
        let shaded = (
            (bit - zone.bottom_md_m) * per_m,
            (bit - zone.top_md_m) * per_m,
        );
        let sharing: Vec<String> = (0..r.tool_zones.len())
            .filter(|&k| {
                let z = &r.tool_zones[k];
                ((bit - z.bottom_md_m) * per_m, (bit - z.top_md_m) * per_m) == shaded
            })
            .map(|k| (k + 1).to_string())
            .collect();
        if zone.length_m > 0.0 && !chart.shaded_x_ranges.iter().any(|s| (s.0, s.1) == shaded) {
            let label = match sharing.len() {
                1 => format!("zone of tool {} ({})", i + 1, length(zone.length_m)),
                _ => format!(
                    "zone of tools {}, merged ({})",
                    sharing.join(" and "),
                    length(zone.length_m)
                ),
            };
            chart.shaded_x_ranges.push((shaded.0, shaded.1, label));
        }
        chart
            .vertical_markers
            .push(Marker::new(d * per_m, &format!("HOT {}", i + 1)));
    }
    chart
}

/// Mean friction per node with and without the HOT, in the scenario's units.
pub fn friction_chart(scenario: &Scenario, r: &SimulationResult) -> LineChart {
    let p = &r.profile;
    let units = scenario.display_units;
    let (depth_unit, per_m) = depth_axis(units);
    let (force_unit, per_n) = force_axis(units);
    let curve = |f: &[f64]| {
        p.distance_from_bit_m
            .iter()
            .zip(f)
            .skip(1)
            .map(|(&d, &f)| (d * per_m, f * per_n))
            .collect::<Vec<_>>()
    };
    let mut chart = LineChart::new(
        &format!(
            "Mean friction per node: {} ({}, DR {:.1} %)",
            scenario.name,
            r.scheme,
            100.0 * r.drag_reduction
        ),
        &format!("Distance from bit ({depth_unit})"),
        &format!("Mean friction ({force_unit} per node, uphole +)"),
    );
    chart.series.push(Series::new(
        "without HOT",
        curve(&p.friction_without_hot_n),
        SeriesStyle::Dashed,
    ));
    chart
        .series
        .push(Series::line("with HOT", curve(&p.friction_with_hot_n)));
    chart
        .vertical_markers
        .push(Marker::new(r.placement_m * per_m, "HOT"));
    chart
}

/// Per-node CSV rows.
pub fn nodes_csv(r: &SimulationResult) -> String {
    let p = &r.profile;
    let rows: Vec<Vec<f64>> = (0..p.md_m.len())
        .map(|j| {
            vec![
                p.md_m[j],
                p.distance_from_bit_m[j],
                p.va_m_per_s[j],
                p.friction_with_hot_n[j],
                p.friction_without_hot_n[j],
                p.static_tension_n[j],
                p.normal_force_n[j],
            ]
        })
        .collect();
    csv_text(
        &[
            "md_m",
            "distance_from_bit_m",
            "va_m_per_s",
            "mean_friction_with_hot_N",
            "mean_friction_without_hot_N",
            "static_tension_N",
            "normal_force_N",
        ],
        &rows,
    )
}

/// All files of `simulate`.
pub fn simulate_page(scenario: &Scenario, r: &SimulationResult) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    if let Some(series) = &r.series {
        let rows: Vec<Vec<f64>> = (0..series.time_s.len())
            .map(|i| {
                vec![
                    series.time_s[i],
                    series.hook_load_n[i],
                    series.wob_n[i],
                    series.hot_force_n[i],
                ]
            })
            .collect();
        files.add(
            "simulate-timeseries.csv",
            csv_text(&["time_s", "hook_load_N", "wob_N", "hot_force_N"], &rows).into_bytes(),
        );
    }
    files.add("simulate-nodes.csv", nodes_csv(r).into_bytes());
    let mut charts: Vec<PageChart> = Vec::new();
    if let Some(chart) = time_chart(scenario, r) {
        charts.push((
            "simulate-hook-wob.svg",
            "Hook load and WOB against time",
            chart.to_svg()?,
        ));
    }
    charts.push((
        "simulate-amplitude.svg",
        "Vibration velocity amplitude along the string, with the propagation extent",
        amplitude_chart(scenario, r).to_svg()?,
    ));
    charts.push((
        "simulate-friction.svg",
        "Mean friction per node with and without the HOT",
        friction_chart(scenario, r).to_svg()?,
    ));
    let mut page = job_page(
        &format!("Simulation with the HOT: {}", scenario.name),
        scenario,
    );
    page.key_values(&[
        ("friction scheme".into(), r.scheme.name().into()),
        ("bit model".into(), format!("{:?}", r.spec.bit).to_lowercase()),
        ("excitation".into(), r.spec.excitation.name().into()),
        (
            "run".into(),
            format!(
                "{} nodes, dt {:.3e} s (bound {:.3e} s), {:.1} s simulated, averaged over the last {:.2} s",
                r.nodes, r.dt_s, r.dt_bound_s, r.duration_s, r.averaging_s
            ),
        ),
    ]);
    page.heading(2, "Result");
    page.table(
        &["quantity", "value"],
        &summary_rows(r, scenario.display_units),
    );
    if r.stick_slip {
        page.note(STICK_SLIP_NOTE);
    }
    for w in &r.warnings {
        page.note(w);
    }
    add_chart_page(page, charts, scenario, "simulate.html", &mut files);
    let json = simulate_json(scenario, r);
    files.add("simulate.json", super::json_bytes(&json));
    Ok(Page { files, json })
}
