//! The analysis layer: turns a validated [`crate::scenario::Scenario`] into the plain typed
//! inputs of the physics modules (survey, string, statics, friction, dynamics, modal,
//! buckling), which never see the scenario, and owns what is derived from it once.
//!
//! - [`mesh`]: the scenario's mesh (the HOT at its placement or at another D, another bit
//!   depth or element length), the friction factor per element (sliding μ, rotating μr,
//!   drag-chart lines), the drag-chart operation loads and the sliding state;
//! - [`run_spec`]: the full and the reduced run of a scenario ([`crate::dynamics::RunSpec`]);
//! - [`RunMetrics`]: what the optimizer, plan, comparisons and sweeps keep of a run;
//! - [`modes`]: the axial chain with the bit spring, and the scenario's resonance rule;
//! - [`buckling`]: limits, assessments and the contact solve of a scenario (solved once per
//!   evaluation);
//! - [`tool_checks()`]: every tool of a placement checked for buckling, resonance and its
//!   pressure drop;
//! - [`evaluate()`]: one HOT setting on a scenario (mesh, static state, dynamics, warnings);
//! - [`guards`]: the run warnings (calibration range, Courant factor, wavelength, resonance);
//! - [`StaticAnalysis`]: everything `hotadvisor static` computes.
//!
//! The optimizer, the section plan, comparisons, sweeps and the model-vs-log checks call this
//! layer; SI units throughout.

pub mod buckling;
pub mod evaluate;
pub mod guards;
pub mod hydraulics;
pub mod mesh;
pub mod modes;
pub mod run_metrics;
pub mod run_spec;
mod statics;
pub mod tool_checks;

pub use buckling::{check, limits, slack_off_state, sliding_state_with_buckling, ScenarioBuckling};
pub use evaluate::{
    evaluate, extra_sources, further_amplitudes_n, model_at, model_with_tools_at, with_origin,
    EvaluationError,
};
pub use hydraulics::{HydraulicsAnalysis, HydraulicsError};
pub use mesh::{BitDepthOutOfRange, FactorSource, FieldFactor};
pub use modes::{axial_chain, resonance_rule};
pub use run_metrics::RunMetrics;
pub use statics::{StaticAnalysis, StaticSummary};
pub use tool_checks::{tool_checks, ToolCheck, ToolChecks};
