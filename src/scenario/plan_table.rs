//! The `[plan]` table: the section plan's bit-depth interval, the slide limit's minimum hook
//! load, the drag chart's friction-factor lines and the objective (MODEL.md Section 13).

use super::checks::{Ctx, Result};
use super::file::Quantity;
use crate::units::Dimension;
use serde::{Deserialize, Serialize};

/// `[plan]` as written.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanTable {
    /// First bit depth (MD); default the deepest casing shoe, else 1000 m above the bit.
    pub from_md: Option<Quantity>,
    /// Last bit depth (MD); default the scenario's bit depth.
    pub to_md: Option<Quantity>,
    /// Number of bit depths, both ends included (default 10).
    pub depths: Option<usize>,
    /// Or the distance between bit depths (the last one is `to_md`).
    pub step: Option<Quantity>,
    /// The lowest surface hook load the driller can run with; default the block weight plus
    /// 10 % of the string's buoyed weight at `to_md`.
    pub h_min: Option<Quantity>,
    /// Open-hole friction factors of the roadmap's lines (cased factor held); default 0.1–0.5.
    pub friction_factors: Option<Vec<f64>>,
    /// `"worst"` (default) or `"mean"` DR over the depths.
    pub objective: Option<String>,
}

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

pub(super) fn plan_of(ctx: &Ctx, t: &PlanTable) -> Result<PlanSettings> {
    let md = |key: &str, q: &Option<Quantity>, what: &str| -> Result<Option<f64>> {
        q.as_ref()
            .map(|q| ctx.positive(key, q, Dimension::Length, what))
            .transpose()
    };
    if t.depths.is_some() && t.step.is_some() {
        return Err(ctx.err(
            "plan.step",
            "give either plan.depths or plan.step, not both",
        ));
    }
    if let Some(n) = t.depths {
        crate::limits::PLAN_DEPTHS
            .check(n)
            .map_err(|message| ctx.err("plan.depths", message))?;
    }
    let friction_factors = match &t.friction_factors {
        Some(list) => {
            for &mu in list {
                ctx.limited(
                    "plan.friction_factors",
                    Some(mu),
                    &super::defaults::FRICTION_FACTOR,
                )?;
            }
            list.clone()
        }
        None => DEFAULT_FRICTION_FACTORS.to_vec(),
    };
    let objective = match &t.objective {
        None => PlanObjective::Worst,
        Some(text) => PlanObjective::parse(text).ok_or_else(|| {
            ctx.err(
                "plan.objective",
                format!("expected `worst` or `mean`, found `{text}`"),
            )
        })?,
    };
    Ok(PlanSettings {
        from_md_m: md("plan.from_md", &t.from_md, "the first bit depth")?,
        to_md_m: md("plan.to_md", &t.to_md, "the last bit depth")?,
        depths: t.depths,
        step_m: md("plan.step", &t.step, "the step between bit depths")?,
        h_min_n: ctx.optional_limited(
            "plan.h_min",
            &t.h_min,
            Dimension::Force,
            &crate::limits::H_MIN_N,
        )?,
        friction_factors,
        objective,
    })
}
