//! One evaluation of a HOT setting on a scenario: move the tool, rebuild the mesh and the
//! static state, run the dynamics. Shared by `simulate`, the optimiser and sweeps.

use crate::dynamics::{self, DynamicModel, DynamicsError, RunSpec, SimulationResult};
use crate::scenario::{PlacementOrMeshError, Scenario};
use crate::string::Mesh;
use serde::{Deserialize, Serialize};

/// A HOT setting: amplitude, frequency and placement (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HotSetting {
    /// Force amplitude Fa (N).
    pub amplitude_n: f64,
    /// Frequency f (Hz).
    pub frequency_hz: f64,
    /// Distance from the bit to the tool's lower end D (m).
    pub placement_m: f64,
}

/// Why an evaluation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EvaluationError {
    /// The tool cannot go there or the mesh cannot be built.
    #[error(transparent)]
    Placement(#[from] PlacementOrMeshError),
    /// The run stopped.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A setting the user gave made the run impossible: the error names where the value came
    /// from (the scenario's line and key, or the flag) and what to change there.
    #[error("{origin}: {error}: {fix}")]
    Setting {
        /// Where the value came from (`well.toml:53: dynamics.dt`, `--dt 0.01`).
        origin: String,
        /// What went wrong.
        error: DynamicsError,
        /// What to change.
        fix: String,
    },
}

/// The mesh and frozen dynamic model with the HOT at `placement_m`.
pub fn model_at(
    scenario: &Scenario,
    placement_m: f64,
) -> Result<(Mesh, DynamicModel), EvaluationError> {
    let mesh = scenario.mesh_with_hot_at(placement_m)?;
    let state = scenario.sliding_state(&mesh);
    let model = DynamicModel::new(
        &mesh,
        &state,
        scenario.operation.wob_n,
        scenario.sliding_velocity_m_per_s(),
    );
    Ok((mesh, model))
}

/// Simulate `setting` on `scenario` with the run length and friction of `spec`.
pub fn evaluate(
    scenario: &Scenario,
    setting: HotSetting,
    spec: &RunSpec,
) -> Result<SimulationResult, EvaluationError> {
    let (mesh, model) = model_at(scenario, setting.placement_m)?;
    let spec = spec.with_hot(setting.amplitude_n, setting.frequency_hz);
    let mut warnings = crate::guards::run_warnings(scenario, &mesh, &spec);
    warnings.extend(crate::guards::resonance_warning(scenario, &model, &spec));
    warnings.extend(crate::buckling::check(scenario, &mesh).warnings());
    dynamics::simulate(&model, &spec, mesh.hot_placement_m(), warnings)
        .map_err(|e| with_origin(scenario, e))
}

/// A run error caused by a setting, as [`EvaluationError::Setting`] naming where the value
/// came from; other errors unchanged.
pub fn with_origin(scenario: &Scenario, error: DynamicsError) -> EvaluationError {
    match error {
        DynamicsError::UnstableTimeStep { .. } => {
            let origin = &scenario.time_step_origin;
            let fix = origin.fix(
                "set `dt = \"auto\"` in [dynamics] (the largest stable step) or a step below the bound",
                "use --dt auto (the largest stable step) or a step below the bound",
                "use an automatic time step",
            );
            EvaluationError::Setting {
                origin: origin.to_string(),
                error,
                fix: fix.to_string(),
            }
        }
        e => EvaluationError::Dynamics(e),
    }
}
