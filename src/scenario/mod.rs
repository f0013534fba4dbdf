//! Scenario files (TOML): one file describes a job: survey, wellbore, string, fluid,
//! operation, HOT, friction, numerics and the optimizer's search box.
//!
//! [`file`](mod@file) is the format as written (unknown keys rejected); [`Scenario`] is the validated,
//! SI model every command works from. See the README for the format with units.
//!
//! A file may also list candidate BHAs as `[[variant]]` tables ([`file::VariantTable`]): each
//! becomes a full scenario, validated like the base ([`Scenario::cases`], `hotadvisor compare`).
//!
//! The scenario is input only: its mesh, friction per element, sliding state and run specs
//! are built by [`crate::analysis`].

mod checks;
pub mod defaults;
mod error;
pub mod file;
pub mod starter;
pub mod writer;
mod hot_table;
mod hydraulics_table;
mod locate;
pub use locate::line_of;
mod model;
mod origin;
mod plan_table;
mod variant;

pub use error::{Location, ScenarioError};
pub use hydraulics_table::HydraulicsInputs;
pub use locate::key_error;
pub use model::{
    BucklingMode, Fluid, FurtherTool, Hot, Operation, OptimizeSettings, PhaseObjective,
    PlacementSnap, Scenario, ToolCurvePoint, Uncertainty,
};
pub use origin::Origin;
pub use plan_table::{PlanObjective, PlanSettings};
pub use variant::is_valid_name;
