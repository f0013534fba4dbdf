//! `monitor --replay SPEED`: a finished log played as if live, SPEED log seconds per second,
//! each idle stretch longer than `--replay-idle` played as that long (the bit within
//! [`IDLE_BIT_M`], no rotation, no flow), so a live page shows the first readings within its
//! first minute.

use super::monitor::{write_checked, Io};
use anyhow::Result;
use hotadvisor::measured::rig_log::{RigCurve, RigLog};
use hotadvisor::monitor::{Monitor, MonitorOptions};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// The bit moving less than this (m) is idle for `--replay-idle`.
pub(super) const IDLE_BIT_M: f64 = 0.5;

/// The replay's clock: each row's play time (log seconds from the first row) with every idle
/// stretch longer than `idle_s` shortened to `idle_s`.
pub(super) struct ReplayClock {
    play_s: Vec<f64>,
    /// Idle stretches shortened.
    pub(super) stretches: usize,
    /// Log seconds skipped.
    pub(super) skipped_s: f64,
}

impl ReplayClock {
    /// The clock of `log` with idle stretches longer than `idle_s` shortened to it.
    pub(super) fn new(log: &RigLog, idle_s: f64) -> ReplayClock {
        let defaults = MonitorOptions::default();
        let busy = |i: usize| {
            log.value(RigCurve::Rpm, i).abs() > defaults.rotating_rev_per_s
                || log.value(RigCurve::Flow, i) > defaults.pumping_flow_m3_per_s
        };
        let bit = |i: usize| log.value(RigCurve::BitDepth, i);
        let moved = |i: usize, from: usize| {
            bit(i).is_finite()
                && (!bit(from).is_finite() || (bit(i) - bit(from)).abs() > IDLE_BIT_M)
        };
        let t = &log.time_s;
        let (mut play_s, mut stretches, mut skipped_s) = (Vec::with_capacity(log.len()), 0, 0.0);
        // The idle stretch open at row i starts at row `start`.
        let mut start = 0;
        for i in 0..log.len() {
            if i > 0 && (busy(i) || moved(i, start)) {
                start = i;
            }
            let over = |j: usize| (t[j] - t[start] - idle_s).max(0.0);
            let over_before = if start < i { over(i - 1) } else { 0.0 };
            if over_before == 0.0 && over(i) > 0.0 {
                stretches += 1;
            }
            skipped_s += over(i) - over_before;
            play_s.push(t[i] - t[0] - skipped_s);
        }
        ReplayClock {
            play_s,
            stretches,
            skipped_s,
        }
    }
}

/// Plays `log` at `speed` log seconds per wall second on the clock `play`. The refits and
/// plan updates are made in place, in order (each stand's search awaited before the next
/// rows), so a replay gives the outputs of the log read whole whatever the timing.
pub(super) fn replay(
    m: &mut Monitor,
    log: &RigLog,
    speed: f64,
    play: &ReplayClock,
    io: &mut Io,
) -> Result<()> {
    let Io {
        journals,
        stop,
        live,
        ..
    } = io;
    if log.is_empty() {
        return Ok(());
    }
    let start = Instant::now();
    let mut next = 0;
    while next < log.len() && !stop.load(Ordering::Relaxed) {
        let due = start.elapsed().as_secs_f64() * speed;
        let upto = next + play.play_s[next..].partition_point(|&t| t <= due);
        if upto > next {
            m.push(log, next..upto);
            next = upto;
            m.advance(false, stop);
            write_checked(journals, m)?;
        }
        if let Some(server) = live.as_mut() {
            server.tick(m, false);
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    if next == log.len() {
        m.advance(true, stop);
    }
    write_checked(journals, m)
}
