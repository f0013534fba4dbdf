//! The charts of the section plan (MODEL.md Section 13), every one with bit depth downward
//! from the shallowest planned depth to TD, in the scenario's units (`units`, or `--units`):
//! the roadmap and the torque (each operation one colour, each friction factor one dash),
//! DR with its uncertainty band shaded (0–100 % at most), the slide margin and the SPP.

use super::quantity::{depth_axis, force_axis, pressure_axis, torque_axis};
use crate::plan::{PlanRecommendation, SectionPlan};
use crate::report::{Band, LineChart, Marker, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::statics::OperationLoads;
use crate::units::UnitSystem;

/// A load of one operation (N, or N·m for a torque), and its name on a chart.
pub(crate) type Operation = (&'static str, fn(&OperationLoads) -> f64);

/// The operations of a drag chart, in the order (and so the colours) every page draws them.
pub(crate) const HOOK_LOAD_OPERATIONS: [Operation; 5] = [
    ("trip out", |l| l.trip_out_n),
    ("trip in", |l| l.trip_in_n),
    ("sliding (planned WOB)", |l| l.sliding_n),
    ("rotating off bottom", |l| l.rotating_off_n),
    ("rotating on bottom", |l| l.rotating_on_n),
];

/// The palette index of an operation's colour on every page: its place in
/// [`HOOK_LOAD_OPERATIONS`] (torque rotating off and on bottom share their hook load's).
pub(crate) fn operation_colour(name: &str) -> usize {
    HOOK_LOAD_OPERATIONS
        .iter()
        .position(|(n, _)| *n == name)
        .unwrap_or(HOOK_LOAD_OPERATIONS.len())
}

/// A chart of a value (across) against bit depth (down, in `units`).
fn depth_chart(title: &str, value_label: &str, units: UnitSystem) -> LineChart {
    let (depth_unit, _) = depth_axis(units);
    let mut chart = LineChart::new(title, value_label, &format!("Bit depth ({depth_unit} MD)"));
    chart.y_inverted = true;
    chart
}

/// `(value(i)·scale, depth i)` for every depth of the plan, depth in `units`.
fn against_depth(
    plan: &SectionPlan,
    units: UnitSystem,
    scale: f64,
    value: &dyn Fn(usize) -> f64,
) -> Vec<(f64, f64)> {
    let per_m = depth_axis(units).1;
    plan.depths_m
        .iter()
        .enumerate()
        .map(|(i, &d)| (value(i) * scale, d * per_m))
        .collect()
}

/// Each of `operations` against bit depth as a line in its colour, then for each friction-factor line of
/// the plan each of `lines`, dashed in its operation's colour with the dash of its μ (one
/// dash per μ on every chart) and labelled with its μ at its deep end; the legend has one
/// entry per operation's family of lines.
fn add_operation_curves(
    chart: &mut LineChart,
    plan: &SectionPlan,
    (units, scale): (UnitSystem, f64),
    operations: &[Operation],
    lines: &[Operation],
) {
    let r = &plan.roadmap;
    for (name, load) in operations {
        let points = against_depth(plan, units, scale, &|i| load(&r[i].loads));
        chart
            .series
            .push(Series::line(name, points).coloured_as(operation_colour(name)));
    }
    for (name, load) in lines {
        let colour = operation_colour(name);
        for (k, mu) in plan.friction_factor_lines.iter().enumerate() {
            let line = Series::new(
                &format!("{name}, open hole μ lines (μ at the deep end)"),
                against_depth(plan, units, scale, &|i| load(&r[i].lines[k])),
                SeriesStyle::Dashed,
            )
            .coloured_as(colour)
            .dashed_as(k)
            .labelled_at_end(&format!("μ {mu}"));
            chart
                .series
                .push(if k == 0 { line } else { line.unlisted() });
        }
    }
}

/// The roadmap: hook load (across) against bit depth (down), every operation, the
/// friction-factor lines, the sliding hook load with the HOT and the measured log.
pub fn roadmap_chart(
    scenario: &Scenario,
    plan: &SectionPlan,
    measured: &[(f64, f64)],
) -> LineChart {
    let units = scenario.display_units;
    let (unit, scale) = force_axis(units);
    let per_m = depth_axis(units).1;
    let mut chart = depth_chart(
        &format!("Roadmap (hook load against bit depth): {}", scenario.name),
        &format!("Hook load ({unit})"),
        units,
    );
    chart.x_bounds = Some((0.0, f64::INFINITY));
    chart.height = 640;
    add_operation_curves(
        &mut chart,
        plan,
        (units, scale),
        &HOOK_LOAD_OPERATIONS,
        &[HOOK_LOAD_OPERATIONS[0], HOOK_LOAD_OPERATIONS[1]],
    );
    if let Some(best) = plan.recommendations.first() {
        chart.series.push(Series::new(
            "sliding with the tool (recommendation 1)",
            best.per_depth
                .iter()
                .map(|p| (p.hook_load_with_hot_n * scale, p.bit_md_m * per_m))
                .collect(),
            SeriesStyle::Points,
        ));
    }
    if !measured.is_empty() {
        chart.series.push(Series::new(
            "measured",
            measured
                .iter()
                .map(|&(d, h)| (h * scale, d * per_m))
                .collect(),
            SeriesStyle::Points,
        ));
    }
    chart.vertical_markers.push(Marker::new(
        plan.h_min_n * scale,
        "lowest hook load to slide with",
    ));
    chart
}

/// Surface torque (across) against bit depth (down), rotating off and on bottom.
pub fn torque_chart(scenario: &Scenario, plan: &SectionPlan) -> LineChart {
    let units = scenario.display_units;
    let (unit, scale) = torque_axis(units);
    let mut chart = depth_chart(
        &format!("Surface torque against bit depth: {}", scenario.name),
        &format!("Surface torque ({unit})"),
        units,
    );
    chart.x_bounds = Some((0.0, f64::INFINITY));
    add_operation_curves(
        &mut chart,
        plan,
        (units, scale),
        &[
            ("rotating off bottom", |l| l.torque_off_n_m),
            ("rotating on bottom", |l| l.torque_on_n_m),
        ],
        &[("rotating on bottom", |l| l.torque_on_n_m)],
    );
    chart
}

/// DR (across, 0–100 % at most) against bit depth (down) for each recommendation, with the
/// uncertainty band of the first shaded.
pub fn dr_chart(plan: &SectionPlan, units: UnitSystem) -> LineChart {
    let per_m = depth_axis(units).1;
    let (depth_unit, _) = depth_axis(units);
    let mut chart = depth_chart("Drag reduction against bit depth", "DR (%)", units);
    chart.x_bounds = Some((0.0, 100.0));
    for rec in &plan.recommendations {
        chart.series.push(Series::line(
            &format!(
                "recommendation {} (tool {:.0} {depth_unit} from the bit)",
                rec.rank,
                rec.setting.placement_m * per_m
            ),
            rec.per_depth
                .iter()
                .map(|p| (100.0 * p.drag_reduction, p.bit_md_m * per_m))
                .collect(),
        ));
    }
    if let Some(best) = plan.recommendations.first() {
        let edge = |pick: fn((f64, f64)) -> f64| -> Vec<(f64, f64)> {
            best.per_depth
                .iter()
                .filter_map(|p| {
                    p.drag_reduction_band
                        .map(|b| (100.0 * pick(b), p.bit_md_m * per_m))
                })
                .collect()
        };
        let lower = edge(|b| b.0);
        if !lower.is_empty() {
            chart.bands.push(Band {
                name: "recommendation 1, lowest to highest over the unknowns".into(),
                lower,
                upper: edge(|b| b.1),
                colour_of: 0,
            });
        }
    }
    chart
}

/// Slide margin (across) against bit depth (down) without and with the HOT
/// (recommendation 1).
pub fn slide_margin_chart(plan: &SectionPlan, units: UnitSystem) -> LineChart {
    let (unit, scale) = force_axis(units);
    let per_m = depth_axis(units).1;
    let mut chart = depth_chart(
        "Slide margin (sliding hook load less the lowest to slide with) against bit depth",
        &format!("Slide margin ({unit})"),
        units,
    );
    chart.series.push(Series::line(
        "without the tool",
        plan.roadmap
            .iter()
            .map(|r| {
                (
                    (r.loads.sliding_n - plan.h_min_n) * scale,
                    r.bit_md_m * per_m,
                )
            })
            .collect(),
    ));
    if let Some(best) = plan.recommendations.first() {
        chart.series.push(Series::line(
            "with the tool (recommendation 1)",
            best.per_depth
                .iter()
                .map(|p| (p.slide_margin_with_hot_n * scale, p.bit_md_m * per_m))
                .collect(),
        ));
    }
    chart.vertical_markers.push(Marker::new(0.0, "slide limit"));
    chart
}

/// SPP (across) against bit depth (down) at a recommendation's flow, with the pressure
/// limit (MODEL.md Section 14: in a plan, SPP against depth).
pub fn spp_depth_chart(
    plan: &SectionPlan,
    rec: &PlanRecommendation,
    units: UnitSystem,
) -> LineChart {
    let (unit, scale) = pressure_axis(units);
    let per_m = depth_axis(units).1;
    let mut chart = depth_chart(
        &format!(
            "Standpipe pressure against bit depth (recommendation {})",
            rec.rank
        ),
        &format!("SPP ({unit})"),
        units,
    );
    let points = plan
        .depths_m
        .iter()
        .zip(&rec.hydraulics)
        .map(|(&md, h)| (h.budget.spp_pa * scale, md * per_m))
        .collect();
    chart
        .series
        .push(Series::line("SPP at the recommended flow", points));
    if let Some(limits) = rec.hydraulics.first().map(|h| h.limits) {
        if let Some(p) = limits.max_pressure_pa {
            chart.vertical_markers.push(Marker::new(
                p * limits.pressure_safety_factor * scale,
                "pressure limit (rated pressure times the safety factor)",
            ));
        }
    }
    chart
}
