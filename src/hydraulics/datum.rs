//! Drops known at one operating point and scaled with the flow (MODEL.md Section 14):
//! the motor's no-load drop and the MWD as `ρ·Q²`, the surface equipment as `ρ·Q^1.86`.

/// The flow exponent of the motor and the MWD (an orifice-like drop).
pub const ORIFICE_FLOW_EXPONENT: f64 = 2.0;

/// The flow exponent of the surface equipment (MODEL.md Section 14).
pub const SURFACE_FLOW_EXPONENT: f64 = 1.86;

/// A pressure drop measured at one flow rate and mud density: `ΔP = ΔPref·(ρ/ρref)·(Q/Qref)^e`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FlowDatum {
    /// The drop at the datum (Pa).
    pub pressure_drop_pa: f64,
    /// The datum's flow rate (m³/s).
    pub flow_rate_m3_s: f64,
    /// The datum's mud density (kg/m³).
    pub density_kg_m3: f64,
    /// The exponent e of the flow rate.
    pub flow_exponent: f64,
}

impl FlowDatum {
    /// The drop (Pa) at `flow_rate_m3_s` of density `density_kg_m3`.
    pub fn pressure_drop_at(&self, density_kg_m3: f64, flow_rate_m3_s: f64) -> f64 {
        self.pressure_drop_pa
            * (density_kg_m3 / self.density_kg_m3)
            * (flow_rate_m3_s / self.flow_rate_m3_s).powf(self.flow_exponent)
    }
}

/// The positive-displacement motor: `ΔPmotor = ΔPno-load(Q) + ΔPdiff` (MODEL.md Section 14).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Motor {
    /// The no-load drop datum (scaled as ρ·Q²).
    pub no_load: FlowDatum,
    /// Differential pressure at the planned WOB, from the motor sheet (Pa).
    pub differential_pressure_pa: f64,
    /// The motor's allowed flow range (m³/s).
    pub flow_range_m3_s: (f64, f64),
}

impl Motor {
    /// The motor's drop (Pa) at `flow_rate_m3_s` of density `density_kg_m3`.
    pub fn pressure_drop_at(&self, density_kg_m3: f64, flow_rate_m3_s: f64) -> f64 {
        self.no_load.pressure_drop_at(density_kg_m3, flow_rate_m3_s) + self.differential_pressure_pa
    }
}
