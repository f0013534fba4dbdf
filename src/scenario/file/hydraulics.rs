//! The hydraulics tables as written (MODEL.md Section 14): `[bit]`, `[motor]`, `[mwd]`,
//! `[surface]`, the `[[hot_tool]]` catalogue, `[pump]` and `[hydraulic_limits]`.

use super::Quantity;
use serde::Deserialize;

/// `[bit]`: the nozzles (`nozzles = "3x13, 2x12"`, sizes in 32nds of an inch) or the total flow
/// area (`tfa`), and the discharge coefficient.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BitTable {
    /// Nozzle sizes in 32nds of an inch, `count x size` separated by commas.
    pub nozzles: Option<String>,
    /// Or the total flow area.
    pub tfa: Option<Quantity>,
    /// Discharge coefficient Cd; default 0.95.
    pub discharge_coefficient: Option<f64>,
}

/// `[mwd]` or `[surface]`: a pressure drop at a flow rate (and mud density).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DatumTable {
    /// The drop at the datum.
    pub pressure_drop: Quantity,
    /// The datum's flow rate (required).
    pub flow_rate: Option<Quantity>,
    /// The datum's mud density; default the scenario's mud density.
    pub density: Option<Quantity>,
}

/// `[motor]`: the no-load drop datum, the differential pressure of the planned WOB, the flow
/// range.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorTable {
    /// No-load drop at `no_load_flow_rate`.
    pub no_load_pressure_drop: Quantity,
    /// The flow rate of the no-load datum (required).
    pub no_load_flow_rate: Option<Quantity>,
    /// The mud density of the no-load datum; default the scenario's mud density.
    pub no_load_density: Option<Quantity>,
    /// Differential pressure at the planned WOB (motor sheet, typically 2–5.5 MPa).
    pub differential_pressure: Quantity,
    /// `[min, max]` flow rate.
    pub flow_range: Vec<Quantity>,
}

/// `[[hot_tool]]`: one HOT of the catalogue, by reference point or measured curve.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HotToolTable {
    /// The tool's name.
    pub name: String,
    /// `[min, max]` flow rate; default (curve only) the curve's span.
    pub flow_range: Option<Vec<Quantity>>,
    /// Reference flow rate Qref.
    pub reference_flow_rate: Option<Quantity>,
    /// Reference mud density ρref; default the scenario's mud density.
    pub reference_density: Option<Quantity>,
    /// Pressure drop at the reference point ΔPref.
    pub reference_pressure_drop: Option<Quantity>,
    /// Frequency at the reference point fref.
    pub reference_frequency: Option<Quantity>,
    /// The shock tool's pump-open area Apo.
    pub pump_open_area: Option<Quantity>,
    /// ζ, the pulse's half-range over the mean drop; default 0.5.
    pub pulse_ratio: Option<f64>,
    /// Or a measured curve: rows `[flow rate, pressure drop, frequency, amplitude]`.
    pub curve: Option<Vec<Vec<Quantity>>>,
    /// The curve's mud density; default the scenario's mud density.
    pub curve_density: Option<Quantity>,
}

/// `[pump]`: the pump and line limits.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PumpTable {
    /// Pump or surface-line pressure rating.
    pub max_pressure: Option<Quantity>,
    /// Safety factor on the rating (0 to 1); default 1.
    pub safety_factor: Option<f64>,
    /// Rated pump power.
    pub power: Option<Quantity>,
    /// Pump efficiency (0 to 1); default 0.85.
    pub efficiency: Option<f64>,
}

/// `[hydraulic_limits]`: hole cleaning and the ECD limit.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HydraulicLimitsTable {
    /// Minimum flow rate for hole cleaning.
    pub min_flow_rate: Option<Quantity>,
    /// Or a minimum annular velocity in the largest annulus.
    pub min_annular_velocity: Option<Quantity>,
    /// ECD limit at the bit, as an equivalent density.
    pub max_ecd: Option<Quantity>,
}
