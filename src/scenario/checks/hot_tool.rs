//! The `[[hot_tool]]` catalogue checked (MODEL.md Section 14): each tool's reference point or
//! flow curve, its flow range and its pressure drop, into a [`crate::hydraulics::HotTool`].

use super::{Ctx, Result};
use crate::hydraulics::tool::DEFAULT_PULSE_RATIO;
use crate::hydraulics::{HotTool, ToolCurveRow, ToolModel, ToolReference};
use crate::limits::hydraulics::{
    CURVE_AMPLITUDE_N, FLOW_RATE_M3_S, PRESSURE_DROP_PA, PUMP_OPEN_AREA_M2,
};
use crate::limits::{ValueLimit, FREQUENCY_HZ};
use crate::scenario::file::{HotToolTable, Quantity};
use crate::units::Dimension;

/// `[[hot_tool]]` table `i`: its model (a measured curve, or a reference point at which the
/// mud density is `mud_density_kg_m3` unless given) and its allowed flow range.
pub(super) fn tool_of(
    ctx: &Ctx,
    i: usize,
    t: &HotToolTable,
    mud_density_kg_m3: f64,
) -> Result<HotTool> {
    let key = |k: &str| tool_key(i, k);
    let reference = [
        &t.reference_flow_rate,
        &t.reference_pressure_drop,
        &t.reference_frequency,
        &t.pump_open_area,
    ];
    let (model, span) = match &t.curve {
        Some(_) if reference.iter().any(|q| q.is_some()) => {
            return Err(ctx.err(&key("curve"), "give either the reference point (reference_flow_rate, reference_pressure_drop, reference_frequency, pump_open_area) or a curve, not both"));
        }
        Some(rows) => {
            let rows = curve_of(ctx, &key("curve"), rows)?;
            let span = (rows[0].flow_rate_m3_s, rows[rows.len() - 1].flow_rate_m3_s);
            let density_kg_m3 =
                ctx.density_or(&key("curve_density"), &t.curve_density, mud_density_kg_m3)?;
            (
                ToolModel::Curve {
                    density_kg_m3,
                    rows,
                },
                Some(span),
            )
        }
        None => (
            ToolModel::Reference(reference_of(ctx, i, t, mud_density_kg_m3)?),
            None,
        ),
    };
    Ok(HotTool {
        name: t.name.clone(),
        model,
        flow_range_m3_s: flow_range_of(ctx, i, t, span)?,
    })
}

/// The key `hot_tool[i].k` of tool `i`'s value `k`.
fn tool_key(i: usize, k: &str) -> String {
    format!("hot_tool[{i}].{k}")
}

/// Tool `i`'s reference point: flow rate, density, pressure drop, frequency and pump-open
/// area, each required (the curve is the alternative), and the pulse ratio ζ.
fn reference_of(
    ctx: &Ctx,
    i: usize,
    t: &HotToolTable,
    mud_density_kg_m3: f64,
) -> Result<ToolReference> {
    let key = |k: &str| tool_key(i, k);
    let need = |k: &str,
                q: &Option<Quantity>,
                dim: Dimension,
                what: &str,
                limit: &ValueLimit|
     -> Result<f64> {
        match q {
            Some(q) => ctx.quantity_in(&key(k), q, dim, limit),
            None => Err(ctx.err(
                &key(k),
                format!("the tool needs {what} (or a measured `curve`): add `{k}`"),
            )),
        }
    };
    let reference_flow = match (&t.reference_pressure_drop, &t.reference_flow_rate) {
        (Some(_), None) => return Err(ctx.err(&key("reference_flow_rate"), "the reference pressure drop is a datum and needs the flow rate it was measured at: add `reference_flow_rate`")),
        _ => need("reference_flow_rate", &t.reference_flow_rate, Dimension::FlowRate, "its reference flow rate", &FLOW_RATE_M3_S)?,
    };
    Ok(ToolReference {
        flow_rate_m3_s: reference_flow,
        density_kg_m3: ctx.density_or(
            &key("reference_density"),
            &t.reference_density,
            mud_density_kg_m3,
        )?,
        pressure_drop_pa: need(
            "reference_pressure_drop",
            &t.reference_pressure_drop,
            Dimension::Pressure,
            "its pressure drop at the reference flow",
            &PRESSURE_DROP_PA,
        )?,
        frequency_hz: need(
            "reference_frequency",
            &t.reference_frequency,
            Dimension::Frequency,
            "its frequency at the reference flow",
            &FREQUENCY_HZ,
        )?,
        pump_open_area_m2: need(
            "pump_open_area",
            &t.pump_open_area,
            Dimension::Area,
            "the shock tool's pump-open area",
            &PUMP_OPEN_AREA_M2,
        )?,
        pulse_ratio: ctx.number_in(
            &key("pulse_ratio"),
            t.pulse_ratio,
            DEFAULT_PULSE_RATIO,
            (0.01, 1.0),
            "ζ (the pulse's half-range over the mean drop)",
        )?,
    })
}

/// Tool `i`'s `flow_range` (m³/s): as given, inside the curve's `span` where there is a curve;
/// without it, the curve's span, and required for a reference-point tool.
fn flow_range_of(
    ctx: &Ctx,
    i: usize,
    t: &HotToolTable,
    span: Option<(f64, f64)>,
) -> Result<(f64, f64)> {
    let key = tool_key(i, "flow_range");
    match (&t.flow_range, span) {
        (Some(values), _) => {
            let range = ctx.flow_range(&key, values)?;
            if let Some((lo, hi)) = span {
                if range.0 < lo || range.1 > hi {
                    return Err(ctx.err(&key, format!("the flow range [{}, {}] m³/s reaches beyond the curve's [{lo}, {hi}] m³/s: a tool curve is never extrapolated", range.0, range.1)));
                }
            }
            Ok(range)
        }
        (None, Some(span)) => Ok(span),
        (None, None) => Err(ctx.err(
            &key,
            "the tool needs its allowed flow range: add `flow_range = [min, max]`",
        )),
    }
}

/// Curve rows `[Q, ΔP, f, Fa]`, at least two, flow rising, every value positive.
fn curve_of(ctx: &Ctx, key: &str, rows: &[Vec<Quantity>]) -> Result<Vec<ToolCurveRow>> {
    if rows.len() < 2 {
        return Err(ctx.err(
            key,
            "a tool curve needs at least two rows [flow rate, pressure drop, frequency, amplitude]",
        ));
    }
    let mut out: Vec<ToolCurveRow> = Vec::with_capacity(rows.len());
    for (j, row) in rows.iter().enumerate() {
        let [q, dp, f, fa] = row.as_slice() else {
            return Err(ctx.err(key, format!("row {} has {} values: expected [flow rate, pressure drop, frequency, amplitude]", j + 1, row.len())));
        };
        let r = ToolCurveRow {
            flow_rate_m3_s: ctx.quantity_in(key, q, Dimension::FlowRate, &FLOW_RATE_M3_S)?,
            pressure_drop_pa: ctx.quantity_in(key, dp, Dimension::Pressure, &PRESSURE_DROP_PA)?,
            frequency_hz: ctx.quantity_in(key, f, Dimension::Frequency, &FREQUENCY_HZ)?,
            amplitude_n: ctx.quantity_in(key, fa, Dimension::Force, &CURVE_AMPLITUDE_N)?,
        };
        if out
            .last()
            .is_some_and(|prev| prev.flow_rate_m3_s >= r.flow_rate_m3_s)
        {
            return Err(ctx.err(
                key,
                format!("row {}: the flow rates must rise from row to row", j + 1),
            ));
        }
        out.push(r);
    }
    Ok(out)
}
