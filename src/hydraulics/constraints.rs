//! The constraints of MODEL.md Section 14, each optional and reported with its margin:
//! `SPP ≤ Pmax·safety`, `SPP·Q ≤ η·Ppump`, `Q ≥ Qmin` (or a minimum annular velocity in the
//! largest annulus), the motor's and each tool's flow range, `ECD ≤` a limit.

use super::system::{CirculatingSystem, PressureBudget};
use serde::Serialize;

/// The default pump efficiency η (hydraulic over rated power). **Decision**: 0.85, a typical
/// triplex mechanical-times-volumetric efficiency; MODEL.md leaves it to the input.
pub const DEFAULT_PUMP_EFFICIENCY: f64 = 0.85;

/// The default safety factor on the pressure rating. **Decision**: 1.0 (the rating as given).
pub const DEFAULT_PRESSURE_SAFETY_FACTOR: f64 = 1.0;

/// The pump, line, hole-cleaning and ECD limits (SI); `None` = not constrained.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HydraulicLimits {
    /// Pump or surface-line pressure rating Pmax (Pa).
    pub max_pressure_pa: Option<f64>,
    /// Safety factor on Pmax (0 < s ≤ 1).
    pub pressure_safety_factor: f64,
    /// Rated pump power Ppump (W).
    pub pump_power_w: Option<f64>,
    /// Pump efficiency η (0 < η ≤ 1).
    pub pump_efficiency: f64,
    /// Minimum flow rate for hole cleaning (m³/s).
    pub min_flow_rate_m3_s: Option<f64>,
    /// Minimum annular velocity in the largest annulus (m/s).
    pub min_annular_velocity_m_s: Option<f64>,
    /// ECD limit at the bit (kg/m³).
    pub max_ecd_kg_m3: Option<f64>,
}

/// Which side of the flow window a constraint closes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// A lower bound on Q (hole cleaning, the bottom of a flow range).
    Lower,
    /// An upper bound on Q (pressure, power, ECD, the top of a flow range).
    Upper,
}

/// One constraint at one flow rate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Constraint {
    /// Its name (`spp`, `hydraulic_power`, `ecd`, `motor_flow_min`, ...).
    pub name: String,
    /// The constrained value at this flow, in `unit`.
    pub value: f64,
    /// Its limit, in `unit`.
    pub limit: f64,
    /// How far inside the limit (limit − value for an upper bound, value − limit for a lower
    /// one), in `unit`; negative when violated.
    pub margin: f64,
    /// Whether it holds.
    pub ok: bool,
    /// The SI unit of value, limit and margin.
    pub unit: &'static str,
    /// Which side of the flow window it closes.
    pub side: Side,
}

/// A constraint of the circuit: how to compute its value and its limit.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Check {
    /// The constraint's name.
    pub name: String,
    /// Its unit.
    pub unit: &'static str,
    /// Which side it bounds.
    pub side: Side,
    /// Its limit.
    pub limit: f64,
    /// What it measures.
    pub measure: Measure,
}

/// The value a check compares with its limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Measure {
    /// The flow rate itself (a flow range or a hole-cleaning minimum), m³/s.
    Flow,
    /// The mean velocity in the largest annulus of area (m²), m/s.
    AnnularVelocity(f64),
    /// SPP (Pa).
    Spp,
    /// SPP·Q (W).
    HydraulicPower,
    /// ECD at the bit (kg/m³).
    Ecd,
}

impl Check {
    /// The value at `budget`.
    pub fn value(&self, budget: &PressureBudget) -> f64 {
        let q = budget.flow_rate_m3_s;
        match self.measure {
            Measure::Flow => q,
            Measure::AnnularVelocity(area) => q / area,
            Measure::Spp => budget.spp_pa,
            Measure::HydraulicPower => budget.spp_pa * q,
            Measure::Ecd => budget.ecd_kg_m3,
        }
    }

    /// The constraint at `budget`.
    pub fn at(&self, budget: &PressureBudget) -> Constraint {
        let value = self.value(budget);
        let margin = match self.side {
            Side::Upper => self.limit - value,
            Side::Lower => value - self.limit,
        };
        Constraint {
            name: self.name.clone(),
            value,
            limit: self.limit,
            margin,
            ok: margin >= 0.0,
            unit: self.unit,
            side: self.side,
        }
    }

    /// The flow rate at which a check on the flow itself binds (m³/s), `None` for the others.
    pub fn flow_bound_m3_s(&self) -> Option<f64> {
        match self.measure {
            Measure::Flow => Some(self.limit),
            Measure::AnnularVelocity(area) => Some(self.limit * area),
            _ => None,
        }
    }
}

fn check(name: &str, unit: &'static str, side: Side, limit: f64, measure: Measure) -> Check {
    Check {
        name: name.to_string(),
        unit,
        side,
        limit,
        measure,
    }
}

/// Every check that applies to `system` under `limits`.
pub(super) fn checks(system: &CirculatingSystem, limits: &HydraulicLimits) -> Vec<Check> {
    let mut out = Vec::new();
    if let Some(p) = limits.max_pressure_pa {
        out.push(check(
            "spp",
            "Pa",
            Side::Upper,
            p * limits.pressure_safety_factor,
            Measure::Spp,
        ));
    }
    if let Some(w) = limits.pump_power_w {
        out.push(check(
            "hydraulic_power",
            "W",
            Side::Upper,
            w * limits.pump_efficiency,
            Measure::HydraulicPower,
        ));
    }
    if let Some(q) = limits.min_flow_rate_m3_s {
        out.push(check(
            "hole_cleaning_flow",
            "m3/s",
            Side::Lower,
            q,
            Measure::Flow,
        ));
    }
    if let Some(v) = limits.min_annular_velocity_m_s {
        let area = system.largest_annulus_area_m2();
        out.push(check(
            "annular_velocity",
            "m/s",
            Side::Lower,
            v,
            Measure::AnnularVelocity(area),
        ));
    }
    if let Some(motor) = &system.motor {
        let (lo, hi) = motor.item.flow_range_m3_s;
        out.push(check(
            "motor_flow_min",
            "m3/s",
            Side::Lower,
            lo,
            Measure::Flow,
        ));
        out.push(check(
            "motor_flow_max",
            "m3/s",
            Side::Upper,
            hi,
            Measure::Flow,
        ));
    }
    for tool in &system.tools {
        let (lo, hi) = tool.item.flow_range_m3_s;
        out.push(check(
            &format!("tool_flow_min ({})", tool.item.name),
            "m3/s",
            Side::Lower,
            lo,
            Measure::Flow,
        ));
        out.push(check(
            &format!("tool_flow_max ({})", tool.item.name),
            "m3/s",
            Side::Upper,
            hi,
            Measure::Flow,
        ));
    }
    if let Some(ecd) = limits.max_ecd_kg_m3 {
        out.push(check("ecd", "kg/m3", Side::Upper, ecd, Measure::Ecd));
    }
    out
}

/// Every constraint of `system` under `limits` at `budget` (MODEL.md Section 14).
pub fn evaluate(
    system: &CirculatingSystem,
    limits: &HydraulicLimits,
    budget: &PressureBudget,
) -> Vec<Constraint> {
    checks(system, limits)
        .iter()
        .map(|c| c.at(budget))
        .collect()
}
