//! Torque-and-drag statics: axial force and normal contact force at every node, and the
//! static hook load, from the soft string (MODEL.md Section 4) or the stiff string (4.2).

mod drag_chart;
mod model;
mod operations;
mod soft_string;
mod stiff_string;

pub use drag_chart::{drag_chart, DragChart, DragCurve};
pub use model::{solve, StaticsModel};
pub use operations::{operation_loads, surface_torque_n_m, OperationInputs, OperationLoads};
pub use soft_string::{ContactAddition, StaticState, TripMode};
pub use stiff_string::{
    element_bending_stiffness_n_m2, solve_stiff, CurvatureField, StiffSolution,
    MAX_SMOOTHING_WINDOW_M,
};
