//! Scenario files (TOML): one file describes a job: survey, wellbore, string, fluid,
//! operation, HOT, friction, numerics and the optimiser's search box.
//!
//! [`file`] is the format as written (unknown keys rejected); [`Scenario`] is the validated,
//! SI model every command works from. See the README for the format with units.

mod error;
pub mod file;
mod locate;
mod model;
mod validate;

pub use error::{Location, ScenarioError};
pub use model::{
    PlacementOrMeshError,
    BucklingMode, Fluid, Hot, Operation, OptimizeSettings, PlacementSnap, Scenario, ToolCurvePoint, Uncertainty,
};
