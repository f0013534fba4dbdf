//! The `[hot]` table checked against the string's `hot` sections: one tool, or two or three
//! sharing one frequency (MODEL.md Sections 5, 11 and 15). A key may give one value (tool 1's
//! placement; every tool's amplitude, stiffness and frequency) or one value per tool, bit
//! first.

use super::{Ctx, Result, Sign, EXCITATIONS};
use crate::dynamics::ExcitationMode;
use crate::limits::{FREQUENCY_HZ, HOT_AMPLITUDE_N, HOT_PLACEMENT_M};
use crate::scenario::defaults::HOT_STIFFNESS_N_PER_M;
use crate::scenario::file::{HotTable, Quantity, QuantityList};
use crate::scenario::hot_setting::{FurtherPlacements, HotSetting};
use crate::scenario::model::{FurtherTool, Hot};
use crate::string::{hot_indices, hot_placements_m, place_hots, Section};
use crate::units::Dimension;

/// Default least distance between two tools' lower ends (m), MODEL.md Section 15.
pub const DEFAULT_MIN_SPACING_M: f64 = 30.0;

/// The checked `[hot]` table; `sections` get each tool at its placement.
pub(super) fn hot_of(ctx: &Ctx, t: &HotTable, sections: &mut Vec<Section>) -> Result<Hot> {
    let tools = hot_indices(sections)
        .map_err(|e| {
            ctx.err(
                "string",
                format!("{e}: add each HOT as a [[string]] section with kind = \"hot\""),
            )
        })?
        .len();
    let min_spacing_m = match &t.min_spacing {
        Some(q) => ctx.signed(
            Sign::Positive,
            "hot.min_spacing",
            q,
            Dimension::Length,
            "the least spacing of two tools",
        )?,
        None => DEFAULT_MIN_SPACING_M,
    };
    let placements = placements(ctx, t, sections, tools, min_spacing_m)?;
    let frequency_hz = frequency(ctx, &t.frequency, tools)?;
    let amplitudes = per_tool(ctx, "hot.amplitude", Some(&t.amplitude), tools, |q| {
        ctx.quantity_limited(
            "hot.amplitude",
            &Some(q.clone()),
            Dimension::Force,
            &HOT_AMPLITUDE_N,
        )
    })?;
    let mut stiffnesses = per_tool(ctx, "hot.stiffness", t.stiffness.as_ref(), tools, |q| {
        ctx.quantity_limited(
            "hot.stiffness",
            &Some(q.clone()),
            Dimension::Stiffness,
            &HOT_STIFFNESS_N_PER_M,
        )
    })?;
    if stiffnesses.is_empty() {
        let default = HOT_STIFFNESS_N_PER_M.default.unwrap_or(f64::NAN);
        stiffnesses = vec![default; tools];
    }
    Ok(Hot {
        setting: HotSetting {
            amplitude_n: amplitudes[0],
            frequency_hz,
            placement_m: placements[0],
            further_placements_m: FurtherPlacements::new(&placements[1..]).ok_or_else(|| {
                ctx.err(
                    "string",
                    format!("{tools} HOT sections: a string carries at most three"),
                )
            })?,
        },
        stiffness_n_per_m: stiffnesses[0],
        excitation: ctx.choice(
            "hot.excitation",
            t.excitation.as_deref(),
            &EXCITATIONS,
            ExcitationMode::External,
        )?,
        further: (1..tools)
            .map(|i| FurtherTool {
                amplitude_n: amplitudes[i],
                stiffness_n_per_m: stiffnesses[i],
            })
            .collect(),
        min_spacing_m,
    })
}

/// One value for every tool, or one per tool; empty when the key is absent.
fn per_tool(
    ctx: &Ctx,
    key: &str,
    list: Option<&QuantityList>,
    tools: usize,
    value: impl Fn(&Quantity) -> Result<f64>,
) -> Result<Vec<f64>> {
    let Some(list) = list else {
        return Ok(Vec::new());
    };
    let values = list.values();
    match (list, values.len()) {
        (QuantityList::One(q), _) => Ok(vec![value(q)?; tools]),
        (QuantityList::Many(_), n) if n == tools => values.iter().map(value).collect(),
        (QuantityList::Many(_), n) => Err(ctx.err(
            key,
            format!("{n} values for {tools} HOT section(s) in [[string]]: give one value for every tool, or one per tool, bit first"),
        )),
    }
}

/// The one frequency of every tool (MODEL.md Section 15: v5 refuses tools of different
/// frequencies, the lock-in and the zone being defined at one frequency).
fn frequency(ctx: &Ctx, list: &QuantityList, tools: usize) -> Result<f64> {
    let key = "hot.frequency";
    let values = per_tool(ctx, key, Some(list), tools, |q| {
        let f = ctx.signed(
            Sign::Positive,
            key,
            q,
            Dimension::Frequency,
            "the HOT frequency",
        )?;
        FREQUENCY_HZ.check(f).map_err(|m| ctx.err(key, m))
    })?;
    let first = values[0];
    if let Some(other) = values.iter().find(|&&f| f != first) {
        return Err(ctx.err(
            key,
            format!("tools of different frequencies ({first} Hz and {other} Hz) are refused: the lock-in and the vibrating zone are defined at one frequency (MODEL.md Section 15, v5); run tools of one model at one flow, one frequency"),
        ));
    }
    Ok(first)
}

/// Each tool's placement, bit first, the sections cut to put them there.
fn placements(
    ctx: &Ctx,
    t: &HotTable,
    sections: &mut Vec<Section>,
    tools: usize,
    min_spacing_m: f64,
) -> Result<Vec<f64>> {
    let key = "hot.placement";
    let placements = match &t.placement {
        Some(QuantityList::One(_)) if tools > 1 => {
            return Err(ctx.err(
                key,
                format!("one placement for {tools} HOT sections: give one per tool, bit first (e.g. placement = [206.3, 606.3]), or leave it out to keep where [[string]] puts them"),
            ))
        }
        Some(list) => {
            let d = per_tool(ctx, key, Some(list), tools, |q| {
                ctx.quantity_limited(key, &Some(q.clone()), Dimension::Length, &HOT_PLACEMENT_M)
            })?;
            *sections = place_hots(sections, &d).map_err(|e| ctx.err(key, e.to_string()))?;
            d
        }
        None => hot_placements_m(sections).map_err(|e| ctx.err("string", e.to_string()))?,
    };
    let origin = if t.placement.is_some() { key } else { "string" };
    for pair in placements.windows(2) {
        if pair[1] - pair[0] < min_spacing_m - 1e-9 {
            return Err(ctx.err(
                origin,
                format!(
                    "HOTs at {:.1} m and {:.1} m from the bit are {:.1} m apart, below the least spacing of {:.1} m (hot.min_spacing, MODEL.md Section 15): move them apart or lower hot.min_spacing",
                    pair[0],
                    pair[1],
                    pair[1] - pair[0],
                    min_spacing_m
                ),
            ));
        }
    }
    Ok(placements)
}
