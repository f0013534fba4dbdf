//! The circulating system (MODEL.md Section 14): the HOT as a flow-driven tool inside the
//! pump's pressure budget. Plain typed SI inputs in, plain values out; no scenario here.
//!
//! - [`rheology`]: the API RP 13D power law (n, K) from Fann readings or Bingham PV/YP.
//! - [`friction_factor`]: the laminar / transitional / turbulent Fanning blend.
//! - [`conduit`]: one pipe or annulus interval: velocity, wall shear, Reynolds, loss.
//! - [`bit`]: nozzle strings (`3x13, 2x12` in 32nds of an inch), TFA, the bit's drop.
//! - [`datum`]: a drop known at one flow and density, scaled as ρ·Q^e (motor, MWD, surface).
//! - [`tool`]: the HOT catalogue entry (reference point, or a measured curve).
//! - [`system`]: the whole circuit at one flow rate: the pressure budget, SPP and ECD.
//! - [`constraints`]: the pump, hole-cleaning, flow-range and ECD limits with their margins.
//! - [`window`]: the operating window of flow rates and the constraints binding at its ends.

pub mod bit;
pub mod conduit;
pub mod constraints;
pub mod datum;
pub mod friction_factor;
pub mod rheology;
pub mod system;
pub mod tool;
pub mod window;

pub use bit::{parse_nozzles, Bit, NozzleError};
pub use conduit::{Conduit, ConduitFlow};
pub use constraints::{evaluate as evaluate_constraints, Side};
pub use constraints::{Constraint, HydraulicLimits};
pub use datum::{FlowDatum, Motor};
pub use rheology::{FannReadings, PowerLaw, Rheology, RheologyError};
pub use system::{
    CirculatingSystem, Component, ComponentKind, Interval, MdSpan, Placed, PressureBudget,
};
pub use tool::{HotTool, ToolCurveRow, ToolError, ToolModel, ToolOperatingPoint, ToolReference};
pub use window::{operating_window, EmptyWindow, OperatingWindow, WindowBinding, WindowError};

/// Standard gravity g (m/s²), for the ECD (MODEL.md Section 14).
pub const GRAVITY_M_PER_S2: f64 = 9.80665;
