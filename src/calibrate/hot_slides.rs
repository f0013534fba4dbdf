//! The slide readings `calibrate hot` fits, the unknown it fits, and the model's drags at a
//! slide (MODEL.md 16.1, "Learning the tool's effect from slides"):
//!
//! - measured drag `Dm = Hfree(W) − H`: the frictionless hook load with `W` at the bit less
//!   the reading's hook load (Section 4, every factor 0);
//! - the model without the tool `D0 = Hfree(W) − Hslide(μ, W)`: the static sliding drag at
//!   the scenario's field factors (Section 4);
//! - the model with the tool `D1(θ)`: the mean friction of a reduced force-bit run (Sections
//!   5–8) with the bit at the reading's depth, `W` as the bit's force and θ applied. **Not**
//!   `(1 − DR)·D0` with a DR from a run at another WOB (16.1).
//!
//! **Decisions** (MODEL.md is silent): the sliding factor is the scenario's own (calibrate it
//! on trips first and merge that fragment: a drifted factor must not read as a tool that
//! stopped working); the surface WOB is taken as the bit's, as the monitor's HOT check does.

use super::hot_error::HotFitError;
use crate::analysis::evaluate;
use crate::dynamics::{BitMode, FrictionScheme, RunSpec};
use crate::scenario::Scenario;
use crate::statics::{solve, TripMode};
use serde::Serialize;

/// One slide reading: median hook load and surface WOB while slide drilling.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SlideReading {
    /// Time of its last sample (s).
    pub time_s: f64,
    /// Median bit depth (m MD).
    pub bit_md_m: f64,
    /// Median hook load (N, block weight included).
    #[serde(rename = "hook_load_N")]
    pub hook_load_n: f64,
    /// Median surface WOB (N), taken as the bit's.
    #[serde(rename = "wob_N")]
    pub wob_n: f64,
    /// Where it came from ("file, line N" of its last sample).
    pub place: String,
}

/// The one unknown `calibrate hot` fits (MODEL.md 16.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum HotUnknown {
    /// The Dahl pre-sliding distance δ0 (mm), schemes `dahl` and `dr+dahl`.
    Delta0,
    /// A factor η on the force of every tool (dimensionless), any scheme.
    Force,
}

impl HotUnknown {
    /// The name in `[optimize.unknowns]` and the JSON: `delta0` or `hot_force_factor`.
    pub fn name(self) -> &'static str {
        match self {
            HotUnknown::Delta0 => "delta0",
            HotUnknown::Force => "hot_force_factor",
        }
    }

    /// The unit of θ: `mm` or `` (a factor).
    pub fn unit(self) -> &'static str {
        match self {
            HotUnknown::Delta0 => "mm",
            HotUnknown::Force => "",
        }
    }

    /// The symbol in messages: `δ0` or `η`.
    pub fn symbol(self) -> &'static str {
        match self {
            HotUnknown::Delta0 => "δ0",
            HotUnknown::Force => "η",
        }
    }

    /// The default range of θ. δ0: 0.05–0.2 mm, the range of MODEL.md 10.1. η: **decision**
    /// 0.1–1.5, from a tool delivering a tenth of its sheet force (not working) to half as
    /// much again; 0 itself is no tool, which `D0` already is.
    pub fn default_range(self) -> (f64, f64) {
        match self {
            HotUnknown::Delta0 => (0.05, 0.2),
            HotUnknown::Force => (0.1, 1.5),
        }
    }

    /// Whether `scenario` can have this unknown fitted: a tool with force in the string, and
    /// for δ0 a scheme with the Dahl law.
    pub fn check(self, scenario: &Scenario) -> Result<(), HotFitError> {
        let amplitude_n = scenario.hot.setting.amplitude_n;
        if amplitude_n.is_nan() || amplitude_n <= 0.0 {
            return Err(HotFitError::NoTool);
        }
        let dahl = matches!(
            scenario.friction.scheme,
            FrictionScheme::Dahl | FrictionScheme::DrDahl
        );
        if self == HotUnknown::Delta0 && !dahl {
            return Err(HotFitError::NoDelta0 {
                scheme: scenario.friction.scheme.name(),
            });
        }
        Ok(())
    }

    /// `scenario` with θ applied: δ0 = θ mm, or every tool's force × θ.
    pub fn apply(self, scenario: &mut Scenario, theta: f64) {
        match self {
            HotUnknown::Delta0 => scenario.friction.dahl.presliding_distance_m = theta * 1e-3,
            HotUnknown::Force => {
                scenario.hot.setting.amplitude_n *= theta;
                for tool in &mut scenario.hot.further {
                    tool.amplitude_n *= theta;
                }
            }
        }
    }
}

/// The static side of one slide: its measured drag and the model's without the tool.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SlideDrags {
    /// The reading.
    pub reading: SlideReading,
    /// `Hfree(W)`: the hook load with `W` at the bit and no friction (N).
    #[serde(rename = "frictionless_hook_load_N")]
    pub frictionless_hook_load_n: f64,
    /// `Dm = Hfree(W) − H` (N).
    #[serde(rename = "measured_drag_N")]
    pub measured_drag_n: f64,
    /// `D0`: the static sliding drag at the scenario's factors (N).
    #[serde(rename = "drag_without_hot_N")]
    pub drag_without_hot_n: f64,
}

/// The measured drag and the static model's at `reading` (MODEL.md Section 4).
pub fn slide_drags(scenario: &Scenario, reading: &SlideReading) -> Result<SlideDrags, HotFitError> {
    let mesh = scenario
        .mesh_at_bit_depth(reading.bit_md_m)
        .ok_or_else(|| HotFitError::NoString {
            place: reading.place.clone(),
            bit_md_m: reading.bit_md_m,
        })?;
    let block_n = scenario.operation.block_weight_n;
    let wob_n = reading.wob_n;
    let frictionless = solve(
        &mesh,
        &vec![0.0; mesh.elements()],
        TripMode::RotatingOnBottom { wob_n },
        None,
    )
    .hook_load_n(block_n);
    let sliding = solve(
        &mesh,
        &scenario.element_mu(&mesh),
        TripMode::Sliding { wob_n },
        None,
    )
    .hook_load_n(block_n);
    Ok(SlideDrags {
        reading: reading.clone(),
        frictionless_hook_load_n: frictionless,
        measured_drag_n: frictionless - reading.hook_load_n,
        drag_without_hot_n: frictionless - sliding,
    })
}

/// The model with the tool at one slide and one θ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ToolDrag {
    /// `D1(θ)`: the run's mean friction with the tool (N).
    #[serde(rename = "drag_with_hot_N")]
    pub drag_with_hot_n: f64,
    /// The run's drag reduction `1 − D1/D0run`.
    pub drag_reduction: f64,
}

/// `D1(θ)` at `reading`: a reduced force-bit run of `scenario` with the bit at its depth,
/// its WOB as the bit's force and `unknown` = `theta` (MODEL.md 16.1).
pub fn tool_drag(
    scenario: &Scenario,
    reading: &SlideReading,
    unknown: HotUnknown,
    theta: f64,
) -> Result<ToolDrag, HotFitError> {
    let mut at = scenario
        .at_bit_depth(reading.bit_md_m)
        .ok_or_else(|| HotFitError::NoString {
            place: reading.place.clone(),
            bit_md_m: reading.bit_md_m,
        })?;
    at.operation.wob_n = reading.wob_n;
    at.dynamics.bit = BitMode::Force;
    unknown.apply(&mut at, theta);
    let run =
        evaluate(&at, at.hot.setting, &RunSpec::reduced(&at)).map_err(|e| HotFitError::Run {
            place: reading.place.clone(),
            message: e.to_string(),
        })?;
    Ok(ToolDrag {
        drag_with_hot_n: run.drag_with_hot_n,
        drag_reduction: run.drag_reduction,
    })
}
