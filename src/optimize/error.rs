//! Why the optimizer cannot start: the scenario's search cannot be set up. Each variant names
//! the scenario key that fixes it; the CLI prefixes the scenario file.

use crate::analysis::hydraulics::HydraulicsError;

/// Why [`super::HotProblem`] (and so [`super::optimize`]) cannot be set up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptimizeError {
    /// The tools' flow windows cannot be evaluated (the hydraulics inputs).
    #[error(transparent)]
    Hydraulics(#[from] HydraulicsError),
    /// A tool curve without the flow rate to read it at.
    #[error("the scenario has a tool curve but no planned flow rate: set operation.flow_rate")]
    NoPlannedFlowRate,
    /// The planned flow rate lies outside the tool curve.
    #[error(
        "the planned flow rate {:.1} L/s is outside the tool curve ({:.1}–{:.1} L/s)",
        .flow_rate_m3_s * 1e3,
        .curve_low_m3_s * 1e3,
        .curve_high_m3_s * 1e3
    )]
    FlowRateOutsideToolCurve {
        /// The scenario's `operation.flow_rate` (m³/s).
        flow_rate_m3_s: f64,
        /// The curve's lowest flow rate (m³/s).
        curve_low_m3_s: f64,
        /// The curve's highest flow rate (m³/s).
        curve_high_m3_s: f64,
    },
    /// No catalogue tool has a flow rate at which every hydraulic constraint holds.
    #[error("no catalogue tool has a flow rate at which every hydraulic constraint holds")]
    NoFeasibleFlowRate,
    /// The placement box is shorter than the tools' spread.
    #[error(
        "the placement box optimize.placement [{low_m:.1}, {high_m:.1}] m cannot hold {tools} tools {min_spacing_m:.1} m apart (hot.min_spacing): widen optimize.placement to at least {spread_m:.1} m, lower hot.min_spacing or run fewer tools"
    )]
    PlacementBoxTooShort {
        /// `optimize.placement`'s lower end (m from the bit).
        low_m: f64,
        /// Its upper end (m from the bit).
        high_m: f64,
        /// The HOTs on the string.
        tools: usize,
        /// `hot.min_spacing` (m).
        min_spacing_m: f64,
        /// The spread the tools need (m).
        spread_m: f64,
    },
}
