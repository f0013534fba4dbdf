//! The drag (broomstick) and torque charts of `static`, bit depth downward in the display
//! units, drawn as the plan's roadmap draws them: each operation its colour on every page
//! (trip out = pick-up, trip in = slack-off), the scenario's own friction as solid lines,
//! each friction factor of the chart its own dash, labelled with its μ at the deep end.

use super::plan_charts::operation_colour;
use super::quantity::{depth_axis, force_axis, torque_axis};
use crate::analysis::StaticAnalysis;
use crate::report::{LineChart, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::statics::{OperationLoads, TripMode};

/// Colour (palette index) of the free-hanging line and of the two buckling onsets: colours
/// no operation uses.
const FREE_HANGING_COLOUR: usize = 7;
const SINUSOIDAL_COLOUR: usize = 5;
const HELICAL_COLOUR: usize = 6;

/// A chart of a value (across) against bit depth (down) in the scenario's display units.
fn depth_chart(title: &str, value_label: &str, scenario: &Scenario) -> LineChart {
    let (unit, _) = depth_axis(scenario.display_units);
    let mut chart = LineChart::new(title, value_label, &format!("Bit depth ({unit} MD)"));
    chart.y_inverted = true;
    chart
}

/// One operation with the scenario's friction at each drag-chart depth, `(value·scale,
/// depth)`, skipping depths where the string cannot be built.
fn own_friction_curve(
    analysis: &StaticAnalysis,
    per_m: f64,
    scale: f64,
    value: fn(&OperationLoads) -> f64,
) -> Vec<(f64, f64)> {
    analysis
        .drag_chart
        .bit_md_m
        .iter()
        .zip(&analysis.loads_by_depth)
        .filter_map(|(&d, l)| l.as_ref().map(|l| (value(l) * scale, d * per_m)))
        .collect()
}

/// Hook load (across) against bit depth (down): trip out and trip in with the scenario's
/// friction, free hanging, each friction factor's pick-up and slack-off dashed, and the
/// buckling onsets.
pub fn drag_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let units = scenario.display_units;
    let (unit, scale) = force_axis(units);
    let per_m = depth_axis(units).1;
    let mut chart = depth_chart(
        &format!(
            "Drag chart (hook load against bit depth): {}",
            scenario.name
        ),
        &format!("Hook load ({unit})"),
        scenario,
    );
    chart.x_bounds = Some((0.0, f64::INFINITY));
    let mu = scenario.field_factor(false).mu;
    for (name, value) in [
        ("trip out", (|l| l.trip_out_n) as fn(&OperationLoads) -> f64),
        ("trip in", |l| l.trip_in_n),
    ] {
        let series = Series::line(
            &format!("{name}, the scenario's friction (open hole μ {mu:.3})"),
            own_friction_curve(analysis, per_m, scale, value),
        );
        chart
            .series
            .push(series.coloured_as(operation_colour(name)));
    }
    let data = &analysis.drag_chart;
    let depth: Vec<f64> = data.bit_md_m.iter().map(|d| d * per_m).collect();
    let line = |h: &[f64]| -> Vec<(f64, f64)> {
        h.iter()
            .zip(&depth)
            .map(|(&h, &d)| (h * scale, d))
            .collect()
    };
    for (mode, name) in [
        (TripMode::PickUp, "trip out"),
        (TripMode::SlackOff, "trip in"),
    ] {
        let factors = data.curves.iter().filter(|c| c.mode == mode);
        for (k, c) in factors.enumerate() {
            let s = Series::new(
                &format!("{name}, μ lines (μ at the deep end)"),
                line(&c.hook_load_n),
                SeriesStyle::Dashed,
            )
            .coloured_as(operation_colour(name))
            .dashed_as(k)
            .labelled_at_end(&format!("μ {}", c.friction_factor));
            chart.series.push(if k == 0 { s } else { s.unlisted() });
        }
    }
    if let Some(free) = data.curves.iter().find(|c| c.mode == TripMode::FreeHanging) {
        chart.series.push(
            Series::line("free hanging (no friction)", line(&free.hook_load_n))
                .coloured_as(FREE_HANGING_COLOUR),
        );
    }
    let onset = &analysis.buckling_onset;
    let onset_depth: Vec<f64> = onset.bit_md_m.iter().map(|d| d * per_m).collect();
    for (kind, h, colour) in [
        (
            "sinusoidal",
            &onset.sinusoidal_hook_load_n,
            SINUSOIDAL_COLOUR,
        ),
        ("helical", &onset.helical_hook_load_n, HELICAL_COLOUR),
    ] {
        chart.series.push(
            Series::new(
                &format!(
                    "{kind} buckling starts below this slack-off hook load (μ {:.3})",
                    onset.friction_factor
                ),
                h.iter()
                    .zip(&onset_depth)
                    .map(|(&h, &d)| (h * scale, d))
                    .collect(),
                SeriesStyle::Points,
            )
            .coloured_as(colour),
        );
    }
    chart
}

/// Surface torque (across) against bit depth (down), rotating off and on bottom with the
/// scenario's friction (MODEL.md Section 4.1).
pub fn torque_chart(scenario: &Scenario, analysis: &StaticAnalysis) -> LineChart {
    let units = scenario.display_units;
    let (unit, scale) = torque_axis(units);
    let per_m = depth_axis(units).1;
    let mut chart = depth_chart(
        &format!("Surface torque against bit depth: {}", scenario.name),
        &format!("Surface torque ({unit})"),
        scenario,
    );
    chart.x_bounds = Some((0.0, f64::INFINITY));
    for (name, value) in [
        (
            "rotating off bottom",
            (|l| l.torque_off_n_m) as fn(&OperationLoads) -> f64,
        ),
        ("rotating on bottom", |l| l.torque_on_n_m),
    ] {
        chart.series.push(
            Series::line(name, own_friction_curve(analysis, per_m, scale, value))
                .coloured_as(operation_colour(name)),
        );
    }
    chart
}

/// The note a page gives when the scenario states no bit torque: on-bottom torque is then
/// the string's alone, and can read below off-bottom torque (docs/decisions.md: flagged,
/// not estimated).
pub fn bit_torque_note(scenario: &Scenario) -> Option<String> {
    (scenario.operation.bit_torque_n_m == 0.0).then(|| {
        "The scenario gives no bit torque, so the bit torque is taken as zero: the torque rotating on bottom is the string's friction torque alone (with the WOB set down it can read below the torque off bottom). Give the bit's torque in the operation table (bit torque in N·m) to include it.".to_string()
    })
}
