//! The monitor page's charts against bit depth (MODEL.md Section 16): the roadmap with the
//! readings coloured by operation, and the friction-factor trend, on axes in the display
//! units (`pages::quantity`).

use super::words::operation;
use crate::monitor::{ModelAt, Monitor, Operation, TREND_OPERATIONS};
use crate::pages::quantity::{depth_axis, force_axis};
use crate::report::{LineChart, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::UnitSystem;

/// The series colour of `op` on every chart of the page (its place in [`Operation::ALL`]):
/// pick-up, slack-off, free-rotating, off-bottom torque and slide each keep one colour.
fn colour(op: Operation) -> usize {
    Operation::ALL.iter().position(|&o| o == op).unwrap_or(0)
}

/// The roadmap over the logged depths: pick-up and slack-off at the planned factor and at the
/// band's ends, with every hook-load reading as points coloured by operation, in `units`.
pub fn roadmap_chart(scenario: &Scenario, m: &Monitor, units: UnitSystem) -> LineChart {
    let (depth_unit, per_m) = depth_axis(units);
    let (force_unit, per_n) = force_axis(units);
    let mut chart = LineChart::new(
        "Roadmap: hook load against bit depth, readings by operation",
        &format!("Bit depth ({depth_unit} MD)"),
        &format!("Hook load ({force_unit})"),
    );
    // Every reading the scenario's string reaches is drawn from the first one on, with a
    // factor or not (one made with another string too); the model's lines span their depths,
    // at least a stand around a single one.
    let modelled: Vec<_> = m
        .readings
        .iter()
        .filter(|r| r.buoyed_weight_n.is_some())
        .collect();
    let (lo, hi) = modelled
        .iter()
        .map(|r| r.raw.bit_md_m)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), d| {
            (a.min(d), b.max(d))
        });
    let pad = (0.5 * (m.options.stand_length_m - (hi - lo))).max(0.0);
    let (lo, hi) = ((lo - pad).max(0.0), hi + pad);
    if lo < hi {
        let grid: Vec<f64> = (0..=20).map(|k| lo + (hi - lo) * k as f64 / 20.0).collect();
        let models: Vec<Option<ModelAt>> =
            grid.iter().map(|&d| ModelAt::new(scenario, d)).collect();
        let band = m.options.band_half_width;
        for op in [Operation::PickUp, Operation::SlackOff] {
            // One legend entry per operation; the band's lines in its colour, each μ at its
            // end, as a drag chart reads.
            for (offset, style) in [
                (0.0, SeriesStyle::Line),
                (-band, SeriesStyle::Dashed),
                (band, SeriesStyle::Dashed),
            ] {
                let points: Vec<(f64, f64)> = grid
                    .iter()
                    .zip(&models)
                    .filter_map(|(&d, at)| {
                        let at = at.as_ref()?;
                        let mu = (at.planned_factor(op) + offset).max(0.0);
                        Some((d * per_m, at.value(op, mu, 0.0) * per_n))
                    })
                    .collect();
                let mu = models
                    .iter()
                    .flatten()
                    .next()
                    .map_or(0.0, |a| (a.planned_factor(op) + offset).max(0.0));
                let line = Series::new(
                    &format!("{} model μ={mu:.2} (dashed: the alarm band)", operation(op)),
                    points,
                    style,
                )
                .coloured_as(colour(op))
                .labelled_at_end(&format!("{mu:.2}"));
                chart.series.push(match style {
                    SeriesStyle::Line => line,
                    _ => line.unlisted(),
                });
            }
        }
    }
    for op in [
        Operation::PickUp,
        Operation::SlackOff,
        Operation::FreeRotating,
        Operation::Slide,
    ] {
        let points: Vec<(f64, f64)> = modelled
            .iter()
            .filter(|r| r.raw.operation == op)
            .map(|r| (r.raw.bit_md_m * per_m, r.raw.value * per_n))
            .collect();
        if !points.is_empty() {
            chart.series.push(
                Series::new(
                    &format!("{} readings", operation(op)),
                    points,
                    SeriesStyle::Points,
                )
                .coloured_as(colour(op)),
            );
        }
    }
    chart
}

/// The friction factor of each reading against depth (in `units`) per operation, with the
/// smoothed line.
pub fn trend_chart(m: &Monitor, units: UnitSystem) -> LineChart {
    let (depth_unit, per_m) = depth_axis(units);
    let mut chart = LineChart::new(
        "Friction factor per reading and its smoothed trend",
        &format!("Bit depth ({depth_unit} MD)"),
        "Friction factor",
    );
    for op in TREND_OPERATIONS {
        // Drawn in depth order (MODEL.md 16.1), so a trip's line follows the hole.
        let points = m.trend.line(op);
        if points.is_empty() {
            continue;
        }
        let name = operation(op);
        chart.series.push(
            Series::new(
                &format!("{name} readings"),
                points
                    .iter()
                    .map(|p| (p.bit_md_m * per_m, p.friction_factor))
                    .collect(),
                SeriesStyle::Points,
            )
            .coloured_as(colour(op)),
        );
        chart.series.push(
            Series::line(
                &format!("{name} smoothed"),
                points
                    .iter()
                    .map(|p| (p.bit_md_m * per_m, p.smoothed))
                    .collect(),
            )
            .coloured_as(colour(op)),
        );
    }
    chart
}
