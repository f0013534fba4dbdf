//! The hydraulics tables checked (MODEL.md Section 14): the mud's rheology keys of `[fluid]`,
//! `[bit]`, `[motor]`, `[mwd]`, `[surface]`, the `[[hot_tool]]` catalogue, `[pump]` and
//! `[hydraulic_limits]`, into a [`crate::hydraulics`] input set.

use super::{shown, Ctx, Result};
use crate::hydraulics::bit::DEFAULT_DISCHARGE_COEFFICIENT;
use crate::hydraulics::constraints::{DEFAULT_PRESSURE_SAFETY_FACTOR, DEFAULT_PUMP_EFFICIENCY};
use crate::hydraulics::datum::{ORIFICE_FLOW_EXPONENT, SURFACE_FLOW_EXPONENT};
use crate::hydraulics::{
    parse_nozzles, Bit, FannReadings, FlowDatum, HotTool, HydraulicLimits, Motor, Rheology,
    RheologyError,
};
use crate::limits::hydraulics::{
    ANNULAR_VELOCITY_M_S, DIFFERENTIAL_PRESSURE_PA, FANN_READING_DEG, FLOW_RATE_M3_S,
    MAX_ECD_KG_M3, MUD_DENSITY_KG_M3, PLASTIC_VISCOSITY_PA_S, PRESSURE_DROP_PA, PRESSURE_RATING_PA,
    PUMP_POWER_W, TOTAL_FLOW_AREA_M2, YIELD_POINT_PA,
};
use crate::limits::ValueLimit;
use crate::scenario::file::{BitTable, DatumTable, FluidTable, MotorTable, Quantity, ScenarioFile};
use crate::scenario::model::HydraulicsInputs;
use crate::units::Dimension;

/// Whether the file has any hydraulics input at all.
fn has_any(raw: &ScenarioFile) -> bool {
    let f = &raw.fluid;
    raw.bit.is_some()
        || raw.motor.is_some()
        || raw.mwd.is_some()
        || raw.surface.is_some()
        || !raw.hot_tool.is_empty()
        || raw.pump.is_some()
        || raw.hydraulic_limits.is_some()
        || [f.fann_600, f.fann_300, f.fann_100, f.fann_3]
            .iter()
            .any(Option::is_some)
        || f.plastic_viscosity.is_some()
        || f.yield_point.is_some()
}

/// The checked hydraulics inputs, `None` when the file has none; once any is given, `[bit]`
/// and the rheology are required, the mud density must be within [`MUD_DENSITY_KG_M3`] and
/// the string must carry the mud to the bit ([`super::hydraulic_string`]).
pub(super) fn hydraulics_of(
    ctx: &Ctx,
    raw: &ScenarioFile,
    mud_density_kg_m3: f64,
) -> Result<Option<HydraulicsInputs>> {
    if !has_any(raw) {
        return Ok(None);
    }
    MUD_DENSITY_KG_M3
        .check_shown(mud_density_kg_m3, &shown(&raw.fluid.mud_density))
        .map_err(|m| {
            ctx.err(
                "fluid.mud_density",
                format!("{m}; the hydraulics scale every drop with it"),
            )
        })?;
    super::hydraulic_string::check(ctx, raw)?;
    let rheology = rheology_of(ctx, &raw.fluid)?;
    let Some(bit) = &raw.bit else {
        return Err(ctx.err("bit", "the hydraulics need the bit's nozzles: add [bit] with nozzles = \"3x13, 2x12\" (32nds of an inch) or tfa = \"0.39 in2\""));
    };
    let motor = raw
        .motor
        .as_ref()
        .map(|m| motor_of(ctx, m, mud_density_kg_m3))
        .transpose()?;
    let mwd = raw
        .mwd
        .as_ref()
        .map(|t| datum_of(ctx, "mwd", t, ORIFICE_FLOW_EXPONENT, mud_density_kg_m3))
        .transpose()?;
    let surface = raw
        .surface
        .as_ref()
        .map(|t| datum_of(ctx, "surface", t, SURFACE_FLOW_EXPONENT, mud_density_kg_m3))
        .transpose()?;
    let tools = tools_of(ctx, raw, mud_density_kg_m3)?;
    Ok(Some(HydraulicsInputs {
        rheology,
        bit: bit_of(ctx, bit)?,
        motor,
        mwd,
        surface,
        tools,
        limits: limits_of(ctx, raw)?,
    }))
}

/// `[mwd]` or `[surface]` (named `table`): a pressure drop at a flow rate and density, scaled
/// with `flow_exponent`.
fn datum_of(
    ctx: &Ctx,
    table: &str,
    t: &DatumTable,
    flow_exponent: f64,
    mud_density_kg_m3: f64,
) -> Result<FlowDatum> {
    Ok(FlowDatum {
        pressure_drop_pa: ctx.quantity_in(
            &format!("{table}.pressure_drop"),
            &t.pressure_drop,
            Dimension::Pressure,
            &PRESSURE_DROP_PA,
        )?,
        flow_rate_m3_s: required_flow(
            ctx,
            &format!("{table}.flow_rate"),
            &t.flow_rate,
            "the pressure drop",
        )?,
        density_kg_m3: ctx.density_or(
            &format!("{table}.density"),
            &t.density,
            mud_density_kg_m3,
        )?,
        flow_exponent,
    })
}

/// `[motor]`: the no-load drop (an orifice datum), the differential pressure and the flow
/// range.
fn motor_of(ctx: &Ctx, m: &MotorTable, mud_density_kg_m3: f64) -> Result<Motor> {
    Ok(Motor {
        no_load: FlowDatum {
            pressure_drop_pa: ctx.quantity_in(
                "motor.no_load_pressure_drop",
                &m.no_load_pressure_drop,
                Dimension::Pressure,
                &PRESSURE_DROP_PA,
            )?,
            flow_rate_m3_s: required_flow(
                ctx,
                "motor.no_load_flow_rate",
                &m.no_load_flow_rate,
                "the no-load pressure drop",
            )?,
            density_kg_m3: ctx.density_or(
                "motor.no_load_density",
                &m.no_load_density,
                mud_density_kg_m3,
            )?,
            flow_exponent: ORIFICE_FLOW_EXPONENT,
        },
        differential_pressure_pa: ctx.quantity_in(
            "motor.differential_pressure",
            &m.differential_pressure,
            Dimension::Pressure,
            &DIFFERENTIAL_PRESSURE_PA,
        )?,
        flow_range_m3_s: ctx.flow_range("motor.flow_range", &m.flow_range)?,
    })
}

/// The `[[hot_tool]]` catalogue, each name used once.
fn tools_of(ctx: &Ctx, raw: &ScenarioFile, mud_density_kg_m3: f64) -> Result<Vec<HotTool>> {
    let mut tools = Vec::with_capacity(raw.hot_tool.len());
    for (i, t) in raw.hot_tool.iter().enumerate() {
        let tool = super::hot_tool::tool_of(ctx, i, t, mud_density_kg_m3)?;
        if tools.iter().any(|other: &HotTool| other.name == tool.name) {
            return Err(ctx.err(
                &format!("hot_tool[{i}].name"),
                format!(
                    "two tools are named `{}`: give each catalogue entry its own name",
                    tool.name
                ),
            ));
        }
        tools.push(tool);
    }
    Ok(tools)
}

/// A datum's flow rate within [`FLOW_RATE_M3_S`], which a drop needs: an error naming `key`
/// when it is left out.
fn required_flow(ctx: &Ctx, key: &str, q: &Option<Quantity>, of: &str) -> Result<f64> {
    match q {
        Some(q) => ctx.quantity_in(key, q, Dimension::FlowRate, &FLOW_RATE_M3_S),
        None => Err(ctx.err(
            key,
            format!(
                "{of} is a datum and needs the flow rate it was measured at: add `{}`",
                key.rsplit('.').next().unwrap_or(key)
            ),
        )),
    }
}

/// The power laws from `[fluid]`: Fann readings, or PV and YP.
fn rheology_of(ctx: &Ctx, f: &FluidTable) -> Result<Rheology> {
    let fann = [f.fann_600, f.fann_300, f.fann_100, f.fann_3];
    let bingham = f.plastic_viscosity.is_some() || f.yield_point.is_some();
    if fann.iter().any(Option::is_some) && bingham {
        return Err(ctx.err(
            "fluid.plastic_viscosity",
            "give either the Fann readings or plastic_viscosity and yield_point, not both",
        ));
    }
    if bingham {
        let (Some(pv), Some(yp)) = (&f.plastic_viscosity, &f.yield_point) else {
            let missing = if f.plastic_viscosity.is_none() {
                "fluid.plastic_viscosity"
            } else {
                "fluid.yield_point"
            };
            return Err(ctx.err(missing, "a Bingham mud needs both plastic_viscosity (e.g. \"20 cP\") and yield_point (e.g. \"16 lbf/100ft2\")"));
        };
        let pv = ctx.quantity_in(
            "fluid.plastic_viscosity",
            pv,
            Dimension::Viscosity,
            &PLASTIC_VISCOSITY_PA_S,
        )?;
        let yp = ctx.quantity_in(
            "fluid.yield_point",
            yp,
            Dimension::YieldStress,
            &YIELD_POINT_PA,
        )?;
        return Rheology::from_bingham(pv, yp).map_err(|e| {
            let key = match e {
                RheologyError::NotPositive {
                    what: "the yield point",
                    ..
                } => "fluid.yield_point",
                _ => "fluid.plastic_viscosity",
            };
            ctx.err(key, e.to_string())
        });
    }
    let [Some(theta600), Some(theta300), Some(theta100), Some(theta3)] = fann else {
        let names = [
            "fluid.fann_600",
            "fluid.fann_300",
            "fluid.fann_100",
            "fluid.fann_3",
        ];
        let missing = names
            .iter()
            .zip(fann)
            .find(|(_, v)| v.is_none())
            .map_or("fluid.fann_600", |(n, _)| *n);
        return Err(ctx.err(missing, "the hydraulics need the mud's rheology: give the Fann dial readings fann_600, fann_300, fann_100 and fann_3, or plastic_viscosity and yield_point"));
    };
    for (key, reading) in [
        ("fluid.fann_600", theta600),
        ("fluid.fann_300", theta300),
        ("fluid.fann_100", theta100),
        ("fluid.fann_3", theta3),
    ] {
        ctx.limited(key, Some(reading), &FANN_READING_DEG)?;
    }
    Rheology::from_fann(&FannReadings {
        theta600,
        theta300,
        theta100,
        theta3,
    })
    .map_err(|e| {
        let key = match &e {
            RheologyError::OutOfOrder { high_rpm: 600, .. } => "fluid.fann_600",
            RheologyError::OutOfOrder { high_rpm: 300, .. } => "fluid.fann_300",
            RheologyError::OutOfOrder { .. } => "fluid.fann_3",
            RheologyError::NotPositive { what, .. } => match *what {
                "θ600" => "fluid.fann_600",
                "θ300" => "fluid.fann_300",
                "θ100" => "fluid.fann_100",
                _ => "fluid.fann_3",
            },
            RheologyError::IndexOutOfRange {
                geometry: "pipe", ..
            } => "fluid.fann_600",
            RheologyError::IndexOutOfRange { .. } => "fluid.fann_3",
        };
        ctx.err(key, e.to_string())
    })
}

fn bit_of(ctx: &Ctx, t: &BitTable) -> Result<Bit> {
    let total_flow_area_m2 = match (&t.nozzles, &t.tfa) {
        (Some(_), Some(_)) => return Err(ctx.err("bit.tfa", "give either bit.nozzles or bit.tfa, not both")),
        (None, None) => return Err(ctx.err("bit", "give the nozzles (nozzles = \"3x13, 2x12\", 32nds of an inch) or the total flow area (tfa = \"0.39 in2\")")),
        (Some(text), None) => parse_nozzles(text).map_err(|e| ctx.err("bit.nozzles", e.to_string()))?,
        // Every nozzle string parse_nozzles reads lies within TOTAL_FLOW_AREA_M2.
        (None, Some(q)) => ctx.quantity_in("bit.tfa", q, Dimension::Area, &TOTAL_FLOW_AREA_M2)?,
    };
    let discharge_coefficient = ctx.number_in(
        "bit.discharge_coefficient",
        t.discharge_coefficient,
        DEFAULT_DISCHARGE_COEFFICIENT,
        (0.5, 1.0),
        "the discharge coefficient",
    )?;
    Ok(Bit {
        total_flow_area_m2,
        discharge_coefficient,
    })
}

fn limits_of(ctx: &Ctx, raw: &ScenarioFile) -> Result<HydraulicLimits> {
    let pump = raw.pump.clone().unwrap_or_default();
    let hole = raw.hydraulic_limits.clone().unwrap_or_default();
    let opt = |key: &str, q: &Option<Quantity>, dim: Dimension, limit: &ValueLimit| {
        ctx.optional_limited(key, q, dim, limit)
    };
    Ok(HydraulicLimits {
        max_pressure_pa: opt(
            "pump.max_pressure",
            &pump.max_pressure,
            Dimension::Pressure,
            &PRESSURE_RATING_PA,
        )?,
        pressure_safety_factor: ctx.number_in(
            "pump.safety_factor",
            pump.safety_factor,
            DEFAULT_PRESSURE_SAFETY_FACTOR,
            (0.01, 1.0),
            "the safety factor on the pressure rating",
        )?,
        pump_power_w: opt("pump.power", &pump.power, Dimension::Power, &PUMP_POWER_W)?,
        pump_efficiency: ctx.number_in(
            "pump.efficiency",
            pump.efficiency,
            DEFAULT_PUMP_EFFICIENCY,
            (0.01, 1.0),
            "the pump efficiency",
        )?,
        min_flow_rate_m3_s: opt(
            "hydraulic_limits.min_flow_rate",
            &hole.min_flow_rate,
            Dimension::FlowRate,
            &ValueLimit {
                what: "the minimum flow rate",
                ..FLOW_RATE_M3_S
            },
        )?,
        min_annular_velocity_m_s: opt(
            "hydraulic_limits.min_annular_velocity",
            &hole.min_annular_velocity,
            Dimension::Speed,
            &ANNULAR_VELOCITY_M_S,
        )?,
        max_ecd_kg_m3: opt(
            "hydraulic_limits.max_ecd",
            &hole.max_ecd,
            Dimension::Density,
            &MAX_ECD_KG_M3,
        )?,
    })
}
