//! The validated `[plan]` table: the section plan's bit-depth interval, the slide limit's
//! minimum hook load, the drag chart's friction-factor lines and the objective (MODEL.md
//! Section 13).

use serde::Serialize;

/// What the recommended placement maximises over the depths.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PlanObjective {
    /// The lowest DR over the depths.
    Worst,
    /// The mean DR over the depths.
    Mean,
}

impl PlanObjective {
    /// Parse `worst` or `mean`.
    pub fn parse(text: &str) -> Option<PlanObjective> {
        match text {
            "worst" => Some(PlanObjective::Worst),
            "mean" => Some(PlanObjective::Mean),
            _ => None,
        }
    }
}

/// The validated `[plan]` table (SI); `None` fields take the defaults the plan computes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanSettings {
    /// First bit depth (m MD).
    pub from_md_m: Option<f64>,
    /// Last bit depth (m MD).
    pub to_md_m: Option<f64>,
    /// Number of bit depths.
    pub depths: Option<usize>,
    /// Distance between bit depths (m).
    pub step_m: Option<f64>,
    /// Minimum surface hook load (N).
    pub h_min_n: Option<f64>,
    /// Open-hole friction factors of the roadmap lines.
    pub friction_factors: Vec<f64>,
    /// Objective over the depths.
    pub objective: PlanObjective,
}

/// The default friction-factor lines of the roadmap (open hole, MODEL.md Section 13).
pub const DEFAULT_FRICTION_FACTORS: [f64; 5] = [0.1, 0.2, 0.3, 0.4, 0.5];
