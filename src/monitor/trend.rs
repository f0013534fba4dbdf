//! The friction-factor trend against depth per operation (MODEL.md Section 16, the rule of
//! 16.1 v6): every reading with a factor, and the smoothed factor at each, the mean of that
//! operation's latest readings within a depth window (`trend_window_stands` stands of
//! `stand_length_m` either side of the reading's bit depth, at most `smoothing_readings`):
//! inside the window the pumps-off readings are used where there are at least two, else the
//! pumps-on ones, and the point says which. A smoothed factor that rises by more than
//! `trend_rise` over the last `trend_readings` points raises an alarm (hole cleaning).
//! [`Trend::line`] gives the points in depth order, as the line is drawn.

use super::alarms::{Alarm, AlarmKind};
use super::factor::Reading;
use super::options::MonitorOptions;
use super::readings::Operation;
use serde::Serialize;

/// One point of the trend.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrendPoint {
    /// Time (s).
    pub time_s: f64,
    /// Bit depth (m MD).
    pub bit_md_m: f64,
    /// The reading's friction factor.
    pub friction_factor: f64,
    /// Whether the pumps were on.
    pub pumps_on: bool,
    /// Whether the smoothed factor at this point averages this reading (a pumps-on reading
    /// is left out where the window holds two pumps-off ones).
    pub used: bool,
    /// The smoothed factor at this reading.
    pub smoothed: f64,
    /// Whether the smoothed factor rests on pumps-on readings (fewer than two pumps-off
    /// readings in the window).
    pub smoothed_pumps_on: bool,
    /// How many readings the smoothed factor averages.
    pub smoothed_readings: usize,
}

/// The operations with a friction factor.
pub const TREND_OPERATIONS: [Operation; 3] = [
    Operation::PickUp,
    Operation::SlackOff,
    Operation::OffBottomTorque,
];

/// The trend of every operation with a factor.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trend {
    points: [Vec<TrendPoint>; 3],
}

fn slot(op: Operation) -> Option<usize> {
    TREND_OPERATIONS.iter().position(|&o| o == op)
}

/// The smoothed factor of a reading at `bit_md_m` with factor `mu` and pumps `pumps_on`,
/// given the earlier `points` of its operation: (mean, pumps-on basis, count, this reading
/// used).
fn smoothed_at(
    points: &[TrendPoint],
    bit_md_m: f64,
    mu: f64,
    pumps_on: bool,
    options: &MonitorOptions,
) -> (f64, bool, usize, bool) {
    let reach_m = options.trend_window_stands * options.stand_length_m;
    let mut window: Vec<(f64, bool)> = points
        .iter()
        .filter(|p| (p.bit_md_m - bit_md_m).abs() <= reach_m)
        .map(|p| (p.friction_factor, p.pumps_on))
        .collect();
    window.push((mu, pumps_on));
    let pumps_off = window.iter().filter(|w| !w.1).count();
    let use_pumps_on = pumps_off < 2;
    let chosen: Vec<f64> = window
        .iter()
        .filter(|w| use_pumps_on || !w.1)
        .map(|w| w.0)
        .collect();
    let n = options.smoothing_readings.max(1);
    let tail = &chosen[chosen.len().saturating_sub(n)..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let used = use_pumps_on || !pumps_on;
    let basis_pumps_on = use_pumps_on && window.iter().any(|w| w.1);
    (mean, basis_pumps_on, tail.len(), used)
}

impl Trend {
    /// The points of `op` in the order the readings came (empty for an operation without a
    /// factor).
    pub fn points(&self, op: Operation) -> &[TrendPoint] {
        slot(op).map_or(&[], |k| self.points[k].as_slice())
    }

    /// The points of `op` in depth order (then time), as its line is drawn.
    pub fn line(&self, op: Operation) -> Vec<TrendPoint> {
        let mut line = self.points(op).to_vec();
        line.sort_by(|a, b| {
            a.bit_md_m
                .total_cmp(&b.bit_md_m)
                .then(a.time_s.total_cmp(&b.time_s))
        });
        line
    }

    /// The latest smoothed factor of `op`.
    pub fn smoothed(&self, op: Operation) -> Option<f64> {
        self.points(op).last().map(|p| p.smoothed)
    }

    /// Adds a reading (ignored without a factor); returns a rising-trend alarm if it raises
    /// one.
    pub fn add(&mut self, r: &Reading, options: &MonitorOptions) -> Option<Alarm> {
        let (k, mu) = (slot(r.raw.operation)?, r.friction_factor?);
        let points = &mut self.points[k];
        let (smoothed, smoothed_pumps_on, smoothed_readings, used) =
            smoothed_at(points, r.raw.bit_md_m, mu, r.raw.pumps_on, options);
        points.push(TrendPoint {
            time_s: r.raw.time_s,
            bit_md_m: r.raw.bit_md_m,
            friction_factor: mu,
            pumps_on: r.raw.pumps_on,
            used,
            smoothed,
            smoothed_pumps_on,
            smoothed_readings,
        });
        let back = options.trend_readings.max(1);
        if points.len() <= back {
            return None;
        }
        let before = points[points.len() - 1 - back].smoothed;
        let rise = smoothed - before;
        (rise > options.trend_rise).then(|| Alarm {
            time_s: r.raw.time_s,
            bit_md_m: r.raw.bit_md_m,
            kind: AlarmKind::RisingTrend,
            operation: r.raw.operation,
            value: smoothed,
            expected_low: f64::NEG_INFINITY,
            expected_high: before + options.trend_rise,
            model_n: None,
            slide_drag: None,
            reason: format!(
                "the smoothed {} friction factor rose from {before:.3} to {smoothed:.3} over the last {back} readings (more than {}): hole cleaning?",
                r.raw.operation.name().replace('_', "-"),
                options.trend_rise
            ),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(bit_md_m: f64, mu: f64, pumps_on: bool) -> TrendPoint {
        TrendPoint {
            time_s: 0.0,
            bit_md_m,
            friction_factor: mu,
            pumps_on,
            used: true,
            smoothed: mu,
            smoothed_pumps_on: pumps_on,
            smoothed_readings: 1,
        }
    }

    #[test]
    fn the_window_follows_the_hole_and_prefers_two_pumps_off_readings() {
        let o = MonitorOptions::default();
        // Six early pumps-off readings at 0.464 far up the hole (the F-4 case of 16.1):
        // they are outside the window of a reading 500 m deeper.
        let mut pts: Vec<TrendPoint> = (0..6)
            .map(|k| point(1000.0 + k as f64, 0.464, false))
            .collect();
        pts.extend([point(1500.0, 0.30, true), point(1510.0, 0.34, true)]);
        let (mean, on, n, used) = smoothed_at(&pts, 1520.0, 0.32, true, &o);
        assert!((mean - 0.32).abs() < 1e-12 && on && n == 3 && used);
        // Inside the window two pumps-off readings win over pumps-on ones.
        pts.extend([point(1515.0, 0.20, false), point(1518.0, 0.22, false)]);
        let (mean, on, n, used) = smoothed_at(&pts, 1520.0, 0.40, true, &o);
        assert!((mean - 0.21).abs() < 1e-12 && !on && n == 2 && !used);
    }
}
