//! The `[plan]` table checked (MODEL.md Section 13).

use super::{Ctx, Result, Sign};
use crate::scenario::defaults::FRICTION_FACTOR;
use crate::scenario::file::{PlanTable, Quantity};
use crate::scenario::plan_settings::{PlanObjective, PlanSettings, DEFAULT_FRICTION_FACTORS};
use crate::units::Dimension;

pub(super) fn plan_of(ctx: &Ctx, t: &PlanTable) -> Result<PlanSettings> {
    let md = |key: &str, q: &Option<Quantity>, what: &str| -> Result<Option<f64>> {
        q.as_ref()
            .map(|q| ctx.signed(Sign::Positive, key, q, Dimension::Length, what))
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
                ctx.limited("plan.friction_factors", Some(mu), &FRICTION_FACTOR)?;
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
