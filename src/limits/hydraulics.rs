//! The physical range of every hydraulics input (MODEL.md Section 14, issue 32 item 1): each
//! value of `[fluid]`'s rheology, `[bit]`, `[motor]`, `[mwd]`, `[surface]`, `[[hot_tool]]`,
//! `[pump]`, `[hydraulic_limits]`, `operation.flow_rate` and `hydraulics --flow`. A value
//! outside its range is a typing error (or outside what the model treats), refused where it
//! is read, naming the key or flag; inside the ranges every drop of the budget is finite.

use super::ValueLimit;

/// The mud's density when the hydraulics are evaluated (kg/m³): `fluid.mud_density` (with any
/// hydraulics table) and every datum's, tool's or curve's own density.
pub const MUD_DENSITY_KG_M3: ValueLimit = ValueLimit {
    what: "the mud density",
    unit: "kg/m³",
    min: 500.0,
    above_min: false,
    max: 3000.0,
    default: None,
    why:
        "light oil-based muds to the heaviest weighted ones, 2.6 SG; foam and air are not modelled",
};

/// `hydraulic_limits.max_ecd` (kg/m³), on the scale of [`MUD_DENSITY_KG_M3`].
pub const MAX_ECD_KG_M3: ValueLimit = ValueLimit {
    what: "the ECD limit",
    ..MUD_DENSITY_KG_M3
};

/// Bingham plastic viscosity (Pa·s): `fluid.plastic_viscosity`.
pub const PLASTIC_VISCOSITY_PA_S: ValueLimit = ValueLimit {
    what: "the plastic viscosity",
    unit: "Pa·s",
    min: 0.0,
    above_min: true,
    max: 0.5,
    default: None,
    why: "500 cP, far above any drilling mud: 5 to 80 cP",
};

/// Bingham yield point (Pa): `fluid.yield_point`.
pub const YIELD_POINT_PA: ValueLimit = ValueLimit {
    what: "the yield point",
    unit: "Pa",
    min: 0.0,
    above_min: true,
    max: 100.0,
    default: None,
    why: "209 lbf/100ft², far above any drilling mud: 5 to 40 lbf/100ft²",
};

/// A Fann viscometer dial reading (degrees): `fluid.fann_600`, `fann_300`, `fann_100`,
/// `fann_3`.
pub const FANN_READING_DEG: ValueLimit = ValueLimit {
    what: "a Fann dial reading (degrees)",
    unit: "",
    min: 0.0,
    above_min: true,
    max: 300.0,
    default: None,
    why: "the end of a Fann 35 viscometer's dial",
};

/// A pressure drop at a datum (Pa): `mwd.pressure_drop`, `surface.pressure_drop`,
/// `motor.no_load_pressure_drop`, `hot_tool[N].reference_pressure_drop`, a curve's drops.
pub const PRESSURE_DROP_PA: ValueLimit = ValueLimit {
    what: "the pressure drop",
    unit: "Pa",
    min: 0.0,
    above_min: true,
    max: 1e8,
    default: None,
    why: "100 MPa, above the rating of any mud pump: 52 MPa, 7500 psi",
};

/// `motor.differential_pressure` (Pa): 0 (off bottom) up to [`PRESSURE_DROP_PA`]'s top.
pub const DIFFERENTIAL_PRESSURE_PA: ValueLimit = ValueLimit {
    what: "the differential pressure",
    above_min: false,
    ..PRESSURE_DROP_PA
};

/// `pump.max_pressure` (Pa), on the scale of [`PRESSURE_DROP_PA`].
pub const PRESSURE_RATING_PA: ValueLimit = ValueLimit {
    what: "the pressure rating",
    ..PRESSURE_DROP_PA
};

/// A flow rate (m³/s): `operation.flow_rate`, `hydraulics --flow`, every datum's and tool's
/// reference flow, a curve's flows, `hydraulic_limits.min_flow_rate`, the top of a flow range.
/// Its top is also where the operating window's search ends (MODEL.md Section 14).
pub const FLOW_RATE_M3_S: ValueLimit = ValueLimit {
    what: "the flow rate",
    unit: "m³/s",
    min: 1e-4,
    above_min: false,
    max: 0.2,
    default: None,
    why: "0.1 to 200 L/s, 3170 gpm: no rig pumps more",
};

/// A bound of a `[min, max]` flow range (m³/s): the bottom may be 0.
pub const FLOW_RANGE_BOUND_M3_S: ValueLimit = ValueLimit {
    what: "a flow range bound",
    min: 0.0,
    ..FLOW_RATE_M3_S
};

/// The bit's total flow area (m²): `bit.tfa`, and the area of `bit.nozzles`.
pub const TOTAL_FLOW_AREA_M2: ValueLimit = ValueLimit {
    what: "the total flow area",
    unit: "m²",
    min: 5e-7,
    above_min: false,
    max: 0.05,
    default: None,
    why: "the nozzle strings span one 1/32 in nozzle, 7.7e-7 m², to twenty 2 in ones, 0.041 m²",
};

/// A HOT's pump-open area Apo (m²): `hot_tool[N].pump_open_area`.
pub const PUMP_OPEN_AREA_M2: ValueLimit = ValueLimit {
    what: "the pump-open area",
    unit: "m²",
    min: 0.0,
    above_min: true,
    max: 0.05,
    default: None,
    why: "the bore of a 10 in tool",
};

/// `pump.power` (W).
pub const PUMP_POWER_W: ValueLimit = ValueLimit {
    what: "the pump power",
    unit: "W",
    min: 0.0,
    above_min: true,
    max: 1e7,
    default: None,
    why: "10 MW, several of the largest mud pumps at 1.6 MW each",
};

/// `hydraulic_limits.min_annular_velocity` (m/s).
pub const ANNULAR_VELOCITY_M_S: ValueLimit = ValueLimit {
    what: "the minimum annular velocity",
    unit: "m/s",
    min: 0.0,
    above_min: true,
    max: 10.0,
    default: None,
    why: "hole cleaning needs 0.5 to 1.5 m/s",
};

/// A tool curve row's amplitude (N): above 0, at most [`super::HOT_AMPLITUDE_N`]'s top.
pub const CURVE_AMPLITUDE_N: ValueLimit = ValueLimit {
    above_min: true,
    ..super::HOT_AMPLITUDE_N
};

#[cfg(test)]
mod tests {
    use super::*;

    /// The flow range's bottom may be 0; a flow rate may not; nothing non-finite passes.
    #[test]
    fn ranges_refuse_the_degenerate_values() {
        assert!(FLOW_RANGE_BOUND_M3_S.accepts(0.0));
        assert!(!FLOW_RATE_M3_S.accepts(0.0));
        assert!(!FLOW_RATE_M3_S.accepts(1e-303));
        assert!(FLOW_RATE_M3_S.accepts(0.026));
        assert!(!MUD_DENSITY_KG_M3.accepts(0.0));
        assert!(!PLASTIC_VISCOSITY_PA_S.accepts(1e297));
        assert!(DIFFERENTIAL_PRESSURE_PA.accepts(0.0));
        assert!(!PRESSURE_DROP_PA.accepts(0.0));
        for limit in [
            MUD_DENSITY_KG_M3,
            YIELD_POINT_PA,
            TOTAL_FLOW_AREA_M2,
            PUMP_POWER_W,
        ] {
            assert!(!limit.accepts(f64::INFINITY) && !limit.accepts(f64::NAN));
        }
    }
}
