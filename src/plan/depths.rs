//! The plan's bit depths (MODEL.md Section 13): from `from_md` to `to_md`, both ends, in N
//! depths or steps of a length; the defaults and the checks of the interval.

use crate::limits::PLAN_DEPTHS;
use crate::scenario::Scenario;
use crate::units::number_text;

/// What the caller asked for (flags over the `[plan]` table; `None` = default).
#[derive(Debug, Clone, Copy, Default)]
pub struct DepthRequest {
    /// First bit depth (m MD).
    pub from_md_m: Option<f64>,
    /// Last bit depth (m MD).
    pub to_md_m: Option<f64>,
    /// Number of depths, both ends included.
    pub depths: Option<usize>,
    /// Or the distance between depths (m).
    pub step_m: Option<f64>,
}

/// The input of the plan's interval an error is about; its text is the `[plan]` key, and the
/// command line names it by its flag where the flag gave it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanInput {
    /// The first bit depth (`plan.from_md`).
    From,
    /// The last bit depth (`plan.to_md`).
    To,
    /// The number of bit depths (`plan.depths`).
    Depths,
    /// The distance between bit depths (`plan.step`).
    Step,
}

impl std::fmt::Display for PlanInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PlanInput::From => "plan.from_md",
            PlanInput::To => "plan.to_md",
            PlanInput::Depths => "plan.depths",
            PlanInput::Step => "plan.step",
        })
    }
}

/// A plan interval that cannot be planned, naming the input at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{input}: {message}")]
pub struct PlanInputError {
    /// The input at fault.
    pub input: PlanInput,
    /// What was wrong and what was expected.
    pub message: String,
}

fn bad(input: PlanInput, message: String) -> PlanInputError {
    PlanInputError { input, message }
}

/// The bit depths (m MD, increasing) of the plan of `scenario` (MODEL.md Section 13).
/// Defaults: the deepest casing shoe (else 1000 m above the scenario's bit) to the
/// scenario's bit depth, 10 depths.
pub fn bit_depths(scenario: &Scenario, request: DepthRequest) -> Result<Vec<f64>, PlanInputError> {
    let settings = &scenario.plan;
    let bit = scenario.operation.bit_md_m;
    let shoe = scenario.wellbore.deepest_shoe_md_m();
    let to = request.to_md_m.or(settings.to_md_m).unwrap_or(bit);
    let from = request
        .from_md_m
        .or(settings.from_md_m)
        .unwrap_or(if shoe > 0.0 && shoe < to {
            shoe
        } else {
            (to - 1000.0).max(0.0)
        });
    let survey_end = scenario.survey.final_md_m();
    if !(from.is_finite() && from > 0.0) {
        return Err(bad(
            PlanInput::From,
            format!(
                "the first bit depth must be below the surface (> 0 m MD), found {} m",
                number_text(from)
            ),
        ));
    }
    if !(to.is_finite() && to <= survey_end + 1e-9) {
        return Err(bad(
            PlanInput::To,
            format!(
                "the last bit depth {} m is beyond the survey, which ends at {survey_end:.1} m MD",
                number_text(to)
            ),
        ));
    }
    if from >= to {
        return Err(bad(
            PlanInput::From,
            format!("the first bit depth ({from:.1} m) must be above the last one ({to:.1} m)"),
        ));
    }
    let rest: f64 = scenario.sections[..scenario.sections.len() - 1]
        .iter()
        .map(|s| s.length_m)
        .sum();
    if from <= rest {
        return Err(bad(PlanInput::From, format!("at {from:.1} m MD the string below its top section ({rest:.1} m of BHA and pipe) does not fit: start deeper than {rest:.1} m")));
    }
    // The count and the input that gave it: a step's count is blamed on the step.
    let (count, step) = match (request.depths, request.step_m) {
        (Some(_), Some(_)) => {
            return Err(bad(
                PlanInput::Depths,
                "give either the number of bit depths or the step between them, not both".into(),
            ))
        }
        (Some(n), None) => (n, None),
        (None, Some(step)) => (step_count(from, to, step)?, Some(step)),
        (None, None) => match settings.step_m {
            Some(step) if settings.depths.is_none() => (step_count(from, to, step)?, Some(step)),
            _ => (settings.depths.unwrap_or(10), None),
        },
    };
    PLAN_DEPTHS.check(count).map_err(|message| match step {
        None => bad(PlanInput::Depths, message),
        Some(step) => bad(
            PlanInput::Step,
            format!(
                "a step of {} m from {from:.1} to {to:.1} m MD gives {count} bit depths, but {message}: give a step of at least {} m",
                number_text(step),
                number_text((to - from) / (PLAN_DEPTHS.max - 1) as f64)
            ),
        ),
    })?;
    Ok((0..count)
        .map(|i| from + (to - from) * i as f64 / (count - 1) as f64)
        .collect())
}

/// Depths for a step: `ceil((to − from)/step) + 1`, evenly spaced so both ends are kept.
fn step_count(from: f64, to: f64, step: f64) -> Result<usize, PlanInputError> {
    if !(step.is_finite() && step > 0.0) {
        return Err(bad(
            PlanInput::Step,
            format!(
                "the step must be a positive length, found {}",
                number_text(step)
            ),
        ));
    }
    Ok(((to - from) / step - 1e-9).ceil().max(1.0) as usize + 1)
}
