//! One evaluated HOT setting and what it carries: its run's metrics, its constraints and
//! their rejections, the resonance check, and the flow it was searched at.

use super::constraint::Constraint;
use super::phases::{PhaseObjective, PhaseOutcome};
use super::Rejection;
use crate::analysis::RunMetrics;
use crate::scenario::HotSetting;
use serde::Serialize;

/// The resonance check of one candidate (MODEL.md Section 9).
#[derive(Debug, Clone, Serialize)]
pub struct ResonanceSummary {
    /// Relative distance to the nearest strongly coupled mode, `min |f − fn|/fn` (∞ if none).
    pub margin: f64,
    /// That mode's frequency (Hz).
    pub nearest_mode_hz: Option<f64>,
    /// Its coupling |φ(bit)|·|φ(HOT)|.
    pub coupling: f64,
    /// Whether the frequency is inside the resonance margin.
    pub violates: bool,
}

/// The flow rate and catalogue tool of a candidate searched on the flow (MODEL.md Section 14):
/// its amplitude and frequency are what the tool delivers at this flow.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlowChoice {
    /// Flow rate Q (m³/s), inside the tool's operating window.
    pub flow_rate_m3_s: f64,
    /// The tool's index in the `[[hot_tool]]` catalogue.
    pub tool_index: usize,
    /// The tool's name.
    pub tool: String,
}

/// One evaluated HOT setting.
#[derive(Debug, Clone, Serialize)]
pub struct Candidate {
    /// The setting (placement snapped).
    pub setting: HotSetting,
    /// The run's metrics (NaN when the setting could not be run).
    pub metrics: RunMetrics,
    /// Mean WOB minus the set point (N).
    pub wob_gain_n: f64,
    /// Resonance check.
    pub resonance: ResonanceSummary,
    /// Whether every constraint holds.
    pub feasible: bool,
    /// Why it is infeasible (empty when feasible).
    pub rejections: Vec<Rejection>,
    /// Each constraint with its numbers (empty when the setting could not be run).
    #[serde(skip)]
    pub constraints: Vec<Constraint>,
    /// The flow rate and tool, when the search is on the flow.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow: Option<FlowChoice>,
    /// Every tool's placement (m from the bit), bit first, with several tools.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub placements_m: Vec<f64>,
    /// Each relative phase's outcome, with several tools (MODEL.md Section 15).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub phases: Vec<PhaseOutcome>,
    /// What `metrics.drag_reduction` is over the phases (`mean` or `worst`), with several
    /// tools.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub objective: Option<PhaseObjective>,
}

impl Candidate {
    /// A setting that could not be run (or placed): NaN metrics, infeasible for `why`.
    pub fn failed(setting: HotSetting, why: Rejection) -> Candidate {
        Candidate {
            setting,
            metrics: RunMetrics::not_run(),
            wob_gain_n: f64::NAN,
            resonance: ResonanceSummary {
                margin: f64::NAN,
                nearest_mode_hz: None,
                coupling: f64::NAN,
                violates: true,
            },
            feasible: false,
            rejections: vec![why],
            constraints: Vec::new(),
            flow: None,
            placements_m: Vec::new(),
            phases: Vec::new(),
            objective: None,
        }
    }
}
