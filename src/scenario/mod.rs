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
mod locate;
pub mod starter;
pub mod writer;
pub use locate::line_of;
mod hot_setting;
mod load;
mod model;
mod origin;
mod plan_settings;
mod tortuosity;
mod unknown_entry;
mod variant;

pub use error::{Location, ScenarioError};
pub use hot_setting::{setting_value, FurtherPlacements, HotSetting, SETTING_VALUES};
pub use locate::key_error;
pub use model::{
    BucklingMode, Fluid, FurtherTool, Hot, HydraulicsInputs, Operation, OptimizeSettings,
    PhaseObjective, PlacementSnap, Scenario, ToolCurvePoint, Uncertainty,
};
pub use origin::Origin;
pub use plan_settings::{PlanObjective, PlanSettings, DEFAULT_FRICTION_FACTORS};
pub use tortuosity::{kick_off_md_m, TortuosityFault, TortuosityRequest};
pub use unknown_entry::{unknown_exists_for, UnknownEntry, UNKNOWN_NAMES};
pub use variant::is_valid_name;
