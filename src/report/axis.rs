//! Axis ticks that label both ends of an axis: a line chart's axis runs exactly over its
//! range (a depth axis from the shallowest plotted depth to TD), so its ends are labelled
//! whatever the round tick step.

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::Ranged;
use std::ops::Range;

/// A linear `f64` axis whose bold ticks (the labelled ones) are given: [`end_ticks`] of its
/// range. It draws no light grid lines.
pub(crate) struct TickedAxis {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl TickedAxis {
    /// The axis from `lo` to `hi` with about `count` labelled ticks, both ends among them.
    pub(crate) fn new(lo: f64, hi: f64, count: usize) -> Self {
        TickedAxis {
            linear: (lo..hi).into(),
            ticks: end_ticks(lo, hi, count),
        }
    }
}

impl Ranged for TickedAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.linear.range()
    }
}

/// The tick positions of an axis from `lo` to `hi` (`lo < hi`): both ends, and the multiples
/// of a round step (1, 2, 2.5 or 5 × 10ᵏ, about `count` ticks over the span) that are not
/// within 40 % of a step of an end, so no two labels collide.
pub(crate) fn end_ticks(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let span = hi - lo;
    if !(span.is_finite() && span > 0.0) {
        return vec![lo];
    }
    let step = round_step(span / count.max(1) as f64);
    let mut ticks = vec![lo];
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    for k in first..=last {
        let v = k as f64 * step;
        if v - lo > 0.4 * step && hi - v > 0.4 * step {
            ticks.push(v);
        }
    }
    ticks.push(hi);
    ticks
}

/// The round step (1, 2, 2.5 or 5 × 10ᵏ) nearest above `raw`.
fn round_step(raw: f64) -> f64 {
    let power = 10f64.powf(raw.log10().floor());
    let mantissa = raw / power;
    let m = [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .find(|&m| m >= mantissa - 1e-9)
        .unwrap_or(10.0);
    m * power
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_ends_are_ticks_and_the_inside_is_round() {
        let t = end_ticks(2900.0, 3778.1, 8);
        assert_eq!(t.first(), Some(&2900.0));
        assert_eq!(t.last(), Some(&3778.1));
        // 878 m over about 8 ticks: step 200 m, 3000 … 3600 inside (3000 is more than 40 %
        // of a step from 2900, so both are labelled).
        assert_eq!(t, vec![2900.0, 3000.0, 3200.0, 3400.0, 3600.0, 3778.1]);
        // An interior tick 40 % of a step from an end is dropped (no overlapping labels).
        // 90 is 3 from 93, under 40 % of the step 10.
        let t = end_ticks(0.0, 93.0, 10);
        assert_eq!(
            t,
            vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 93.0]
        );
        assert_eq!(round_step(0.7), 1.0);
        assert_eq!(round_step(2.2), 2.5);
        assert_eq!(end_ticks(1.0, 1.0, 8), vec![1.0]);
    }
}
