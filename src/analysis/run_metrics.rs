//! The metrics of one run as the optimizer, the section plan, comparisons and sweeps keep
//! them (MODEL.md Section 8): one type, one spelling of each quantity.

use crate::dynamics::SimulationResult;
use serde::{Deserialize, Serialize};

/// The metrics of one run (MODEL.md Section 8), SI: what the optimizer, the section plan,
/// comparisons and sweeps keep of a [`SimulationResult`]. The keys are those of a sweep row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunMetrics {
    /// Drag reduction rate `1 − D1/D0`.
    pub drag_reduction: f64,
    /// Propagation length, tool included (m).
    pub propagation_m: f64,
    /// Propagation above the tool (m).
    pub propagation_above_m: f64,
    /// Propagation below the tool (m).
    pub propagation_below_m: f64,
    /// Mean hook load (N).
    #[serde(rename = "hook_load_mean_N")]
    pub hook_load_mean_n: f64,
    /// Static hook load, top element (N).
    #[serde(rename = "hook_load_static_N")]
    pub hook_load_static_n: f64,
    /// Mean WOB (N).
    #[serde(rename = "wob_mean_N")]
    pub wob_mean_n: f64,
    /// WOB amplitude (N).
    #[serde(rename = "wob_amplitude_N")]
    pub wob_amplitude_n: f64,
    /// WOB fluctuation ratio.
    pub wob_fluctuation_ratio: f64,
    /// Self-excited stick-slip without the HOT (`dr` only).
    pub stick_slip: bool,
    /// Time step (s).
    pub dt_s: f64,
    /// Steps of the HOT run.
    pub steps: u64,
    /// Nodes.
    pub nodes: usize,
    /// Simulated time (s).
    pub duration_s: f64,
    /// Averaging window used (s).
    pub averaging_s: f64,
}

impl RunMetrics {
    /// The metrics of a finished run.
    pub fn of(r: &SimulationResult) -> RunMetrics {
        RunMetrics {
            drag_reduction: r.drag_reduction,
            propagation_m: r.propagation.length_m,
            propagation_above_m: r.propagation.above_m,
            propagation_below_m: r.propagation.below_m,
            hook_load_mean_n: r.hook_load.mean,
            hook_load_static_n: r.hook_load_static_n,
            wob_mean_n: r.wob.mean,
            wob_amplitude_n: r.wob_amplitude_n,
            wob_fluctuation_ratio: r.wob_fluctuation_ratio,
            stick_slip: r.stick_slip,
            dt_s: r.dt_s,
            steps: r.steps,
            nodes: r.nodes,
            duration_s: r.duration_s,
            averaging_s: r.averaging_s,
        }
    }

    /// The metrics of a setting that could not be run: every quantity NaN (counts 0), so
    /// it ranks below any run and prints as "NaN".
    pub fn not_run() -> RunMetrics {
        RunMetrics {
            drag_reduction: f64::NAN,
            propagation_m: f64::NAN,
            propagation_above_m: f64::NAN,
            propagation_below_m: f64::NAN,
            hook_load_mean_n: f64::NAN,
            hook_load_static_n: f64::NAN,
            wob_mean_n: f64::NAN,
            wob_amplitude_n: f64::NAN,
            wob_fluctuation_ratio: f64::NAN,
            stick_slip: false,
            dt_s: f64::NAN,
            steps: 0,
            nodes: 0,
            duration_s: f64::NAN,
            averaging_s: f64::NAN,
        }
    }

    /// Mean hook load with the HOT minus the static hook load (N).
    pub fn hook_load_change_n(&self) -> f64 {
        self.hook_load_mean_n - self.hook_load_static_n
    }

    /// Whether every quantity is finite.
    pub fn is_finite(&self) -> bool {
        let m = self;
        [
            m.drag_reduction,
            m.propagation_m,
            m.propagation_above_m,
            m.propagation_below_m,
            m.hook_load_mean_n,
            m.hook_load_static_n,
            m.wob_mean_n,
            m.wob_amplitude_n,
            m.wob_fluctuation_ratio,
            m.dt_s,
            m.duration_s,
            m.averaging_s,
        ]
        .iter()
        .all(|v| v.is_finite())
    }
}
