//! The friction-factor trend against depth per operation (MODEL.md Section 16): every
//! reading with a factor, and the smoothed line, the mean of the last `smoothing_readings`
//! factors. Pump pressure and viscous forces are not in the model, so where an operation has
//! pumps-off readings the smoothed line uses only those. A smoothed factor that rises by more
//! than `trend_rise` over the last `trend_readings` readings raises an alarm (hole cleaning).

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
    /// Whether the smoothed line uses it.
    pub used: bool,
    /// The smoothed factor after this reading.
    pub smoothed: f64,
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

impl Trend {
    /// The points of `op` (empty for an operation without a factor).
    pub fn points(&self, op: Operation) -> &[TrendPoint] {
        slot(op).map_or(&[], |k| self.points[k].as_slice())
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
        let pumps_off_exist = !r.raw.pumps_on || points.iter().any(|p| !p.pumps_on);
        let used = !(pumps_off_exist && r.raw.pumps_on);
        let mut series: Vec<f64> = points
            .iter()
            .filter(|p| p.used && (!pumps_off_exist || !p.pumps_on))
            .map(|p| p.friction_factor)
            .collect();
        if used {
            series.push(mu);
        }
        let n = options.smoothing_readings.max(1);
        let tail = &series[series.len().saturating_sub(n)..];
        let smoothed = if tail.is_empty() {
            points.last().map_or(mu, |p| p.smoothed)
        } else {
            tail.iter().sum::<f64>() / tail.len() as f64
        };
        points.push(TrendPoint {
            time_s: r.raw.time_s,
            bit_md_m: r.raw.bit_md_m,
            friction_factor: mu,
            pumps_on: r.raw.pumps_on,
            used,
            smoothed,
        });
        if !used {
            return None;
        }
        let used_points: Vec<&TrendPoint> = points.iter().filter(|p| p.used).collect();
        let back = options.trend_readings.max(1);
        if used_points.len() <= back {
            return None;
        }
        let before = used_points[used_points.len() - 1 - back].smoothed;
        let rise = smoothed - before;
        (rise > options.trend_rise).then(|| Alarm {
            time_s: r.raw.time_s,
            bit_md_m: r.raw.bit_md_m,
            kind: AlarmKind::RisingTrend,
            operation: r.raw.operation,
            value: smoothed,
            expected_low: f64::NEG_INFINITY,
            expected_high: before + options.trend_rise,
            reason: format!(
                "the smoothed {} friction factor rose from {before:.3} to {smoothed:.3} over the last {back} readings (more than {}): hole cleaning?",
                r.raw.operation.name().replace('_', "-"),
                options.trend_rise
            ),
        })
    }
}
