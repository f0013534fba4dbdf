//! Soft-string (Johancsik) torque-and-drag statics (MODEL.md Section 4): axial force and
//! normal contact force at every node, and the static hook load.

mod drag_chart;
mod operations;
mod soft_string;

pub use drag_chart::{drag_chart, DragChart, DragCurve};
pub use operations::{operation_loads, surface_torque_n_m, OperationInputs, OperationLoads};
pub use soft_string::{solve, ContactAddition, StaticState, TripMode};
