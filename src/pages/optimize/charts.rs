//! The charts of the placement report in the scenario's units: the DR map over placement
//! and amplitude, DR against frequency with the string's axial modes, and the optimizer's
//! convergence.

use crate::optimize::{DrMap, OptimizeResult, Recommendation};
use crate::pages::quantity::{depth_axis, force_axis};
use crate::report::{HeatMap, LineChart, Marker, Series, SeriesStyle};
use crate::units::UnitSystem;

/// A DR map as a heat map (DR in %, placement and amplitude in `units`), the best point
/// marked.
pub(super) fn dr_map_chart(
    map: &DrMap,
    title: &str,
    best: &Recommendation,
    units: UnitSystem,
) -> HeatMap {
    let (placements, amplitudes, values) = map;
    let (depth_unit, per_m) = depth_axis(units);
    let (force_unit, per_n) = force_axis(units);
    let mut chart = HeatMap::new(
        title,
        &format!("HOT distance from bit ({depth_unit})"),
        &format!("Amplitude ({force_unit})"),
        "DR (%)",
    );
    chart.x = placements.iter().map(|p| p * per_m).collect();
    chart.y = amplitudes.iter().map(|a| a * per_n).collect();
    chart.values = values
        .iter()
        .map(|row| row.iter().map(|v| 100.0 * v).collect())
        .collect();
    chart.highlight = Some((
        best.candidate.setting.placement_m * per_m,
        best.candidate.setting.amplitude_n * per_n,
    ));
    chart
}

/// DR against frequency at the best amplitude and placement: every evaluation, the rejected
/// and the feasible as points, and each mode coupled at least `coupling_threshold` as a
/// vertical line.
pub(super) fn frequency_chart(r: &OptimizeResult, coupling_threshold: f64) -> LineChart {
    let mut chart = LineChart::new(
        "Drag reduction against frequency at the best amplitude and placement",
        "Frequency (Hz)",
        "DR (%)",
    );
    let points = |keep: &dyn Fn(bool) -> bool| -> Vec<(f64, f64)> {
        r.dr_vs_frequency
            .iter()
            .filter(|p| keep(p.2))
            .map(|p| (p.0, 100.0 * p.1))
            .collect()
    };
    chart
        .series
        .push(Series::line("DR (all)", points(&|_| true)));
    // Rejected before feasible: the palette then draws them orange and green.
    chart.series.push(Series::new(
        "rejected",
        points(&|feasible| !feasible),
        SeriesStyle::Points,
    ));
    chart.series.push(Series::new(
        "feasible",
        points(&|feasible| feasible),
        SeriesStyle::Points,
    ));
    for (f, coupling) in &r.modes_at_best {
        if *coupling >= coupling_threshold {
            chart
                .vertical_markers
                .push(Marker::new(*f, &format!("mode {f:.2} Hz")));
        }
    }
    chart
}

/// The best feasible DR so far and each feasible evaluation against the evaluation count.
pub(super) fn convergence_chart(r: &OptimizeResult) -> LineChart {
    let mut chart = LineChart::new(
        "Optimizer convergence",
        "Evaluation",
        "Best feasible DR (%)",
    );
    chart.series.push(Series::new(
        "best so far",
        r.convergence
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, v)| ((i + 1) as f64, 100.0 * v))
            .collect(),
        SeriesStyle::Step,
    ));
    chart.series.push(Series::new(
        "each evaluation (feasible)",
        r.candidates
            .iter()
            .enumerate()
            .filter(|(_, c)| c.feasible)
            .map(|(i, c)| ((i + 1) as f64, 100.0 * c.metrics.drag_reduction))
            .collect(),
        SeriesStyle::Points,
    ));
    chart
}
