//! Rig state per sample (MODEL.md Section 16), from flags evaluated on the values of a window
//! centred on the sample, never sample to sample:
//!
//! - in slips: the slips flag (window mean > 0.5), or the window-mean hook load below the
//!   block weight + `slips_margin_n`;
//! - on bottom: window-mean (hole depth − bit depth) < `on_bottom_m`;
//! - moving: the bit-depth rate over the window (last − first sample, a centred difference)
//!   beyond `moving_m_per_s`, up or down;
//! - rotating: window-mean |RPM| > `rotating_rev_per_s` (surface torque is not a sign of
//!   rotation: a slide holds the motor's reactive torque at surface);
//! - pumping: window-mean flow > `pumping_flow_m3_per_s` or standpipe pressure >
//!   `pumping_spp_pa`.
//!
//! Precedence: in slips > on bottom > moving > rotating > pumping. A flag that decides the
//! state but whose curve the log lacks (or has only missing values in the window) makes the
//! state `unknown`, naming the curve.
//!
//! **Decision** (MODEL.md lists no such state): on bottom without rotation or pumps is
//! `on_bottom` (tagging bottom, or a stalled slide with the pumps off).

use super::options::MonitorOptions;
use crate::measured::rig_log::{RigCurve, RigLog};
use serde::Serialize;

/// What the rig is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RigState {
    /// On bottom, rotating.
    RotaryDrilling,
    /// On bottom, pumping, not rotating.
    SlideDrilling,
    /// On bottom, neither rotating nor pumping.
    OnBottom,
    /// Off bottom, moving down, rotating and pumping.
    Reaming,
    /// Off bottom, moving up, rotating and pumping.
    BackReaming,
    /// Off bottom, moving down (pumps or rotation, not both).
    TrippingIn,
    /// Off bottom, moving up (pumps or rotation, not both).
    TrippingOut,
    /// Off bottom, not moving, rotating.
    RotatingOffBottom,
    /// Off bottom, not moving, not rotating.
    StationaryOffBottom,
    /// In slips.
    InSlips,
    /// A curve a flag needs is missing.
    Unknown,
}

impl RigState {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            RigState::RotaryDrilling => "rotary_drilling",
            RigState::SlideDrilling => "slide_drilling",
            RigState::OnBottom => "on_bottom",
            RigState::Reaming => "reaming",
            RigState::BackReaming => "back_reaming",
            RigState::TrippingIn => "tripping_in",
            RigState::TrippingOut => "tripping_out",
            RigState::RotatingOffBottom => "rotating_off_bottom",
            RigState::StationaryOffBottom => "stationary_off_bottom",
            RigState::InSlips => "in_slips",
            RigState::Unknown => "unknown",
        }
    }

    /// Every state, for legends.
    pub const ALL: [RigState; 11] = [
        RigState::RotaryDrilling,
        RigState::SlideDrilling,
        RigState::OnBottom,
        RigState::Reaming,
        RigState::BackReaming,
        RigState::TrippingIn,
        RigState::TrippingOut,
        RigState::RotatingOffBottom,
        RigState::StationaryOffBottom,
        RigState::InSlips,
        RigState::Unknown,
    ];
}

/// The state of one sample with the flags that qualify it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SampleState {
    /// The state.
    pub state: RigState,
    /// Pumping (false when unknown).
    pub pumps_on: bool,
    /// Rotating (false when unknown).
    pub rotating: bool,
    /// For `unknown`: the curve that is missing.
    pub missing: Option<&'static str>,
}

/// Window means of the sample's neighbourhood; `None` where a curve is absent or all missing.
struct Window<'a> {
    log: &'a RigLog,
    lo: usize,
    hi: usize,
}

impl Window<'_> {
    fn mean(&self, curve: RigCurve, f: impl Fn(f64) -> f64) -> Option<f64> {
        let c = self.log.curve(curve)?;
        let (sum, n) = c[self.lo..=self.hi]
            .iter()
            .filter(|v| v.is_finite())
            .fold((0.0, 0usize), |(s, n), &v| (s + f(v), n + 1));
        (n > 0).then(|| sum / n as f64)
    }

    /// Bit-depth rate (m/s) between the window's first and last samples with a depth.
    fn rate(&self) -> Option<f64> {
        let d = self.log.curve(RigCurve::BitDepth)?;
        let t = &self.log.time_s;
        let valid: Vec<usize> = (self.lo..=self.hi).filter(|&j| d[j].is_finite()).collect();
        let (&a, &b) = (valid.first()?, valid.last()?);
        Some(if t[b] > t[a] {
            (d[b] - d[a]) / (t[b] - t[a])
        } else {
            0.0
        })
    }
}

/// The window of row `i`: rows within `window_s / 2` of its time, at least the row itself.
pub fn window_of(time_s: &[f64], i: usize, window_s: f64) -> (usize, usize) {
    let half = 0.5 * window_s;
    let mut lo = i;
    while lo > 0 && time_s[i] - time_s[lo - 1] <= half {
        lo -= 1;
    }
    let mut hi = i;
    while hi + 1 < time_s.len() && time_s[hi + 1] - time_s[i] <= half {
        hi += 1;
    }
    (lo, hi)
}

fn unknown(curve: &'static str) -> SampleState {
    SampleState {
        state: RigState::Unknown,
        pumps_on: false,
        rotating: false,
        missing: Some(curve),
    }
}

/// The state of row `i` of `log` (see the module documentation); `block_weight_n` is the
/// empty-hook reading of the slips test.
pub fn sample_state(
    log: &RigLog,
    i: usize,
    options: &MonitorOptions,
    block_weight_n: f64,
) -> SampleState {
    let (lo, hi) = window_of(&log.time_s, i, options.window_s);
    let w = Window { log, lo, hi };
    let slips_flag = w.mean(RigCurve::InSlips, |v| v).map(|m| m > 0.5);
    let slips_hook = w
        .mean(RigCurve::HookLoad, |v| v)
        .map(|h| h < block_weight_n + options.slips_margin_n);
    let in_slips = match (slips_flag, slips_hook) {
        (Some(true), _) | (_, Some(true)) => true,
        (Some(false), _) | (_, Some(false)) => false,
        (None, None) => return unknown(RigCurve::HookLoad.name()),
    };
    let state = |state, pumps_on, rotating| SampleState {
        state,
        pumps_on,
        rotating,
        missing: None,
    };
    if in_slips {
        return state(RigState::InSlips, false, false);
    }
    let Some(rate) = w.rate() else {
        return unknown(RigCurve::BitDepth.name());
    };
    let Some(off_bottom_m) = w
        .mean(RigCurve::HoleDepth, |v| v)
        .map(|hole| hole - w.mean(RigCurve::BitDepth, |v| v).unwrap_or(f64::NAN))
    else {
        return unknown(RigCurve::HoleDepth.name());
    };
    let on_bottom = off_bottom_m < options.on_bottom_m;
    let Some(rotating) = w
        .mean(RigCurve::Rpm, f64::abs)
        .map(|r| r > options.rotating_rev_per_s)
    else {
        return unknown(RigCurve::Rpm.name());
    };
    let flow = w
        .mean(RigCurve::Flow, |v| v)
        .map(|q| q > options.pumping_flow_m3_per_s);
    let spp = w
        .mean(RigCurve::Spp, |v| v)
        .map(|p| p > options.pumping_spp_pa);
    let pumps_on = match (flow, spp) {
        (Some(true), _) | (_, Some(true)) => true,
        (Some(false), _) | (_, Some(false)) => false,
        (None, None) => return unknown("flow (and spp)"),
    };
    let s = if on_bottom {
        if rotating {
            RigState::RotaryDrilling
        } else if pumps_on {
            RigState::SlideDrilling
        } else {
            RigState::OnBottom
        }
    } else if rate > options.moving_m_per_s {
        if rotating && pumps_on {
            RigState::Reaming
        } else {
            RigState::TrippingIn
        }
    } else if rate < -options.moving_m_per_s {
        if rotating && pumps_on {
            RigState::BackReaming
        } else {
            RigState::TrippingOut
        }
    } else if rotating {
        RigState::RotatingOffBottom
    } else {
        RigState::StationaryOffBottom
    };
    state(s, pumps_on, rotating)
}

/// What each curve the log lacks changes, as the states above use the curves (one line per
/// missing curve): a curve with a stand-in (the slips flag beside the hook load, flow beside
/// the standpipe pressure) changes no state; one without makes the states that need it
/// `unknown`; the torque and WOB only take readings away.
pub fn missing_curve_notes(log: &RigLog) -> Vec<String> {
    let has = |c: RigCurve| log.curve(c).is_some();
    RigCurve::ALL
        .iter()
        .filter(|&&c| !has(c))
        .map(|&c| {
            let effect = match c {
                RigCurve::InSlips if has(RigCurve::HookLoad) => {
                    "in slips is found from the hook load alone (below the block weight + the slips margin)"
                }
                RigCurve::HookLoad if has(RigCurve::InSlips) => {
                    "in slips is found from the slips flag alone; no hook-load reading is taken"
                }
                RigCurve::InSlips | RigCurve::HookLoad => {
                    "neither the hook load nor the slips flag is logged: every state is unknown"
                }
                RigCurve::BitDepth => "no state off the slips can be found: they are unknown",
                RigCurve::HoleDepth => {
                    "on bottom cannot be told: every state off the slips is unknown"
                }
                RigCurve::Rpm => "rotation cannot be told: every state off the slips is unknown",
                RigCurve::Flow if has(RigCurve::Spp) => {
                    "pumping is found from the standpipe pressure alone"
                }
                RigCurve::Spp if has(RigCurve::Flow) => "pumping is found from the flow alone",
                RigCurve::Flow | RigCurve::Spp => {
                    "neither flow nor standpipe pressure is logged: every state off the slips is unknown"
                }
                RigCurve::Torque => "no off-bottom torque reading is taken",
                RigCurve::Wob => "slide readings have no surface WOB: no slide drag or HOT check",
            };
            format!("missing curve {}: {effect}", c.name())
        })
        .collect()
}

/// Consecutive samples of one state (and the same pumps and rotation flags).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StateInterval {
    /// First sample's time (s).
    pub start_s: f64,
    /// Last sample's time (s).
    pub end_s: f64,
    /// The state.
    pub state: RigState,
    /// Bit depth at the first sample (m MD; NaN when missing).
    pub bit_md_from_m: f64,
    /// Bit depth at the last sample (m MD).
    pub bit_md_to_m: f64,
    /// Pumping.
    pub pumps_on: bool,
    /// Rotating.
    pub rotating: bool,
    /// For `unknown`: the missing curve.
    pub missing: Option<&'static str>,
    /// First row.
    #[serde(skip)]
    pub first_row: usize,
    /// Last row.
    #[serde(skip)]
    pub last_row: usize,
}

impl StateInterval {
    /// A one-sample interval at `row`.
    pub fn start(log: &RigLog, row: usize, s: SampleState) -> Self {
        let d = log.value(RigCurve::BitDepth, row);
        StateInterval {
            start_s: log.time_s[row],
            end_s: log.time_s[row],
            state: s.state,
            bit_md_from_m: d,
            bit_md_to_m: d,
            pumps_on: s.pumps_on,
            rotating: s.rotating,
            missing: s.missing,
            first_row: row,
            last_row: row,
        }
    }

    /// Whether sample state `s` continues this interval.
    pub fn continues(&self, s: SampleState) -> bool {
        self.state == s.state
            && self.pumps_on == s.pumps_on
            && self.rotating == s.rotating
            && self.missing == s.missing
    }

    /// Extends the interval to `row`.
    pub fn extend(&mut self, log: &RigLog, row: usize) {
        self.end_s = log.time_s[row];
        self.bit_md_to_m = log.value(RigCurve::BitDepth, row);
        self.last_row = row;
    }
}
