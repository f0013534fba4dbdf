//! The run settings of a scenario file checked: `[dynamics]` (friction scheme, bit, time
//! step, run lengths) and `[optimize]` (the search box, constraints, budget).

use super::*;

/// `[dynamics]`: time step, run lengths, damping, the bit and the reduced runs' lengths.
pub(super) fn dynamics_of(ctx: &Ctx, t: &file::DynamicsTable) -> Result<DynamicsSettings> {
    let time_step = time_step_of(ctx, t.dt.as_ref())?;
    let duration_s = ctx.quantity_limited(
        "dynamics.duration",
        &t.duration,
        Dimension::Time,
        &DURATION_S,
    )?;
    let averaging_s = averaging_of(ctx, t, duration_s)?;
    let reduced = t.reduced.clone().unwrap_or_default();
    Ok(DynamicsSettings {
        element_length_m: ctx.quantity_limited(
            "dynamics.element_length",
            &t.element_length,
            Dimension::Length,
            &ELEMENT_LENGTH_M,
        )?,
        time_step,
        courant: ctx.limited("dynamics.courant", t.courant, &COURANT)?,
        duration_s,
        averaging_s,
        damping_alpha_per_s: ctx.limited(
            "dynamics.damping_alpha",
            t.damping_alpha,
            &DAMPING_ALPHA_PER_S,
        )?,
        bit: ctx.choice(
            "dynamics.bit",
            t.bit.as_deref(),
            &[("rock", BitMode::Rock), ("force", BitMode::Force)],
            BitMode::Rock,
        )?,
        bit_stiffness_n_per_m: ctx.quantity_limited(
            "dynamics.bit_stiffness",
            &t.bit_stiffness,
            Dimension::Stiffness,
            &BIT_STIFFNESS_N_PER_M,
        )?,
        bit_damping_n_s_per_m: ctx.limited(
            "dynamics.bit_damping",
            t.bit_damping,
            &BIT_DAMPING_N_S_PER_M,
        )?,
        reduced_settle_s: ctx.optional_limited(
            "dynamics.reduced.settle",
            &reduced.settle,
            Dimension::Time,
            &SETTLE_S,
        )?,
        reduced_averaging_s: ctx.optional_limited(
            "dynamics.reduced.averaging",
            &reduced.averaging,
            Dimension::Time,
            &AVERAGING_S,
        )?,
    })
}

/// `dynamics.dt`: `"auto"` (also when absent) or a fixed step (s) within its limit.
fn time_step_of(ctx: &Ctx, dt: Option<&Quantity>) -> Result<TimeStep> {
    match dt {
        None => Ok(TimeStep::Auto),
        Some(Quantity::Text(s)) if s.trim().eq_ignore_ascii_case("auto") => Ok(TimeStep::Auto),
        Some(q) => {
            let v = ctx.signed(
                Sign::Positive,
                "dynamics.dt",
                q,
                Dimension::Time,
                "the time step",
            )?;
            Ok(TimeStep::Fixed(
                TIME_STEP_S
                    .check_shown(v, &shown(q))
                    .map_err(|m| ctx.err("dynamics.dt", format!("{m} (or \"auto\")")))?,
            ))
        }
    }
}

/// The averaging window (s) of a run of `duration_s`: the duration less `dynamics.settle`
/// where given (shorter than the duration), else `dynamics.averaging` (default the lesser of
/// 20 s and half the duration), never longer than the duration.
fn averaging_of(ctx: &Ctx, t: &file::DynamicsTable, duration_s: f64) -> Result<f64> {
    let averaging_s = ctx.opt_positive(
        "dynamics.averaging",
        &t.averaging,
        Dimension::Time,
        "the averaging window",
        20.0_f64.min(duration_s / 2.0),
    )?;
    let averaging_s = match &t.settle {
        Some(q) => {
            let settle = ctx.signed(
                Sign::NonNegative,
                "dynamics.settle",
                q,
                Dimension::Time,
                "the settle time",
            )?;
            if settle >= duration_s {
                return Err(ctx.err(
                    "dynamics.settle",
                    format!(
                        "settle time {settle} s must be shorter than the duration {duration_s} s"
                    ),
                ));
            }
            duration_s - settle
        }
        None => averaging_s,
    };
    if averaging_s > duration_s {
        return Err(ctx.err(
            "dynamics.averaging",
            format!("averaging window {averaging_s} s is longer than the duration {duration_s} s"),
        ));
    }
    Ok(averaging_s)
}

pub(super) fn optimize_of(
    ctx: &Ctx,
    t: &file::OptimizeTable,
    max_placement_m: f64,
    scheme: crate::dynamics::FrictionScheme,
) -> Result<OptimizeSettings> {
    let amplitude_n = ctx.range(
        "optimize.amplitude",
        &t.amplitude,
        Dimension::Force,
        &HOT_AMPLITUDE_N,
        AMPLITUDE_RANGE_N,
    )?;
    let frequency_hz = ctx.range(
        "optimize.frequency",
        &t.frequency,
        Dimension::Frequency,
        &FREQUENCY_HZ,
        FREQUENCY_RANGE_HZ,
    )?;
    let placement_m = ctx.range(
        "optimize.placement",
        &t.placement,
        Dimension::Length,
        &HOT_PLACEMENT_M,
        (
            PLACEMENT_RANGE_M.0,
            PLACEMENT_RANGE_M.1.min(max_placement_m),
        ),
    )?;
    if placement_m.1 > max_placement_m {
        return Err(ctx.err("optimize.placement", format!("the placement range reaches {:.1} m from the bit, beyond the string ({max_placement_m:.1} m without the tool)", placement_m.1)));
    }
    let u = t.uncertainty.clone().unwrap_or_default();
    let tool_curve = tool_curve_of(ctx, t)?;
    let phase_objective = phase_objective_of(ctx, t)?;
    Ok(OptimizeSettings {
        phase_objective,
        amplitude_n,
        frequency_hz,
        placement_m,
        snap: ctx.choice(
            "optimize.snap",
            t.snap.as_deref(),
            &[
                ("element", PlacementSnap::Element),
                ("joint", PlacementSnap::Joint),
            ],
            PlacementSnap::Element,
        )?,
        wob_fluctuation_limit: ctx.limited(
            "optimize.wob_fluctuation_limit",
            t.wob_fluctuation_limit,
            &WOB_FLUCTUATION_LIMIT,
        )?,
        resonance_margin: ctx.limited(
            "optimize.resonance_margin",
            t.resonance_margin,
            &RESONANCE_MARGIN,
        )?,
        resonance_coupling: t
            .resonance_coupling
            .map(|c| ctx.limited("optimize.resonance_coupling", Some(c), &RESONANCE_COUPLING))
            .transpose()?,
        seed: t.seed.unwrap_or(SEED),
        budget: t
            .budget
            .map(|b| OPTIMIZER_BUDGET.check(b))
            .transpose()
            .map_err(|m| ctx.err("optimize.budget", m))?,
        top: RECOMMENDATIONS
            .check(t.top.unwrap_or(DEFAULT_RECOMMENDATIONS))
            .map_err(|m| ctx.err("optimize.top", m))?,
        uncertainty: Uncertainty {
            recommendations: RECOMMENDATIONS
                .check(u.recommendations.unwrap_or(DEFAULT_RECOMMENDATIONS))
                .map_err(|m| ctx.err("optimize.uncertainty.recommendations", m))?,
        },
        tool_curve,
        unknowns: super::unknowns::unknowns_of(ctx, t.unknowns.as_ref(), scheme)?,
    })
}

/// `[optimize] tool_curve`: the tool's frequency and force against flow rate, at least two
/// points with strictly increasing flow rates (none: no curve).
fn tool_curve_of(ctx: &Ctx, t: &file::OptimizeTable) -> Result<Vec<ToolCurvePoint>> {
    let mut tool_curve = Vec::new();
    for (i, p) in t.tool_curve.iter().flatten().enumerate() {
        let key = |k: &str| format!("optimize.tool_curve[{i}].{k}");
        tool_curve.push(ToolCurvePoint {
            flow_rate_m3_per_s: ctx.signed(
                Sign::Positive,
                &key("flow_rate"),
                &p.flow_rate,
                Dimension::FlowRate,
                "the flow rate",
            )?,
            frequency_hz: ctx.signed(
                Sign::Positive,
                &key("frequency"),
                &p.frequency,
                Dimension::Frequency,
                "the frequency",
            )?,
            amplitude_n: ctx.signed(
                Sign::Positive,
                &key("amplitude"),
                &p.amplitude,
                Dimension::Force,
                "the amplitude",
            )?,
        });
    }
    if tool_curve.len() == 1 {
        return Err(ctx.err(
            "optimize.tool_curve",
            "a tool curve needs at least two points",
        ));
    }
    if tool_curve
        .windows(2)
        .any(|w| w[1].flow_rate_m3_per_s <= w[0].flow_rate_m3_per_s)
    {
        return Err(ctx.err(
            "optimize.tool_curve",
            "tool-curve flow rates must be strictly increasing",
        ));
    }
    Ok(tool_curve)
}

/// `[optimize] phase`: the objective over the tools' relative phase (MODEL.md Section 15),
/// the mean unless given.
fn phase_objective_of(ctx: &Ctx, t: &file::OptimizeTable) -> Result<PhaseObjective> {
    match t.phase.as_deref() {
        None => Ok(PhaseObjective::Mean),
        Some(word) => PhaseObjective::parse(word).ok_or_else(|| {
            ctx.err(
                "optimize.phase",
                format!("expected \"mean\" or \"worst\" (the objective over the tools' relative phase, MODEL.md Section 15), found \"{word}\""),
            )
        }),
    }
}
