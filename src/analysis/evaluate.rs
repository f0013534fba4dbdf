//! One evaluation of a HOT setting on a scenario: move the tool, rebuild the mesh and the
//! static state, run the dynamics. Shared by `simulate`, the optimizer and sweeps.

use crate::dynamics::{
    self, DynamicModel, DynamicsError, ExtraSources, RunSpec, SimulationResult, Source,
};
use crate::scenario::{HotSetting, Scenario};
use crate::statics::StaticState;
use crate::string::{Mesh, MeshError, PlacementError};

/// Why an evaluation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EvaluationError {
    /// The tool cannot go there (MODEL.md Section 11 rule).
    #[error(transparent)]
    Placement(#[from] PlacementError),
    /// The mesh with the tool there cannot be built.
    #[error(transparent)]
    Mesh(#[from] MeshError),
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

/// The mesh and frozen dynamic model with the HOT at `placement_m` (with several tools, tool
/// 1 there and the others moved with it, [`HotSetting::with_scenario_tools`]).
pub fn model_at(
    scenario: &Scenario,
    placement_m: f64,
) -> Result<(Mesh, DynamicModel), EvaluationError> {
    let setting = HotSetting::single(f64::NAN, f64::NAN, placement_m).with_scenario_tools(scenario);
    model_with_tools_at(scenario, &setting.placements_m())
}

/// The mesh and frozen dynamic model with each HOT at its placement, bit first (MODEL.md
/// Section 15).
pub fn model_with_tools_at(
    scenario: &Scenario,
    placements_m: &[f64],
) -> Result<(Mesh, DynamicModel), EvaluationError> {
    let mesh = scenario.mesh_with_hots_at(placements_m)?;
    let model = frozen_model(scenario, &mesh, &scenario.sliding_state(&mesh));
    Ok((mesh, model))
}

/// The dynamic model of `mesh` frozen on the static sliding `state` (MODEL.md Section 5).
pub(super) fn frozen_model(scenario: &Scenario, mesh: &Mesh, state: &StaticState) -> DynamicModel {
    let vs = scenario.sliding_velocity_m_per_s();
    DynamicModel::new(mesh, state, scenario.operation.wob_n, vs)
        .scaled_to_field_factors(state, scenario.friction.dieterich_ruina.mu(vs))
}

/// The amplitudes of tools 2.. of `scenario` when tool 1 runs at `amplitude_n` (N): the
/// scenario's own, scaled as tool 1's is (MODEL.md Section 15; the scenario's own where tool
/// 1's is zero). `tools` is the count run.
pub fn further_amplitudes_n(scenario: &Scenario, amplitude_n: f64, tools: usize) -> Vec<f64> {
    let own = scenario.hot.amplitudes_n();
    let scale = if own[0] > 0.0 {
        amplitude_n / own[0]
    } else {
        1.0
    };
    (1..tools)
        .map(|i| own.get(i).copied().unwrap_or(own[0]) * scale)
        .collect()
}

/// The excitation sources of tools 2.. (MODEL.md Section 15): tool i+2 at `amplitudes_n[i]`
/// (N) and relative phase `phases_rad[i]` (rad); tool 2 at `frequency_ratio` × the run's
/// frequency (1 but for the 2 % diagnostic), the others at the run's.
pub fn extra_sources(
    amplitudes_n: &[f64],
    phases_rad: &[f64],
    frequency_ratio: f64,
) -> ExtraSources {
    let sources: Vec<Source> = amplitudes_n
        .iter()
        .zip(phases_rad)
        .enumerate()
        .map(|(i, (&amplitude_n, &phase))| Source {
            tool: i + 1,
            amplitude_n,
            relative_phase_rad: phase,
            frequency_ratio: if i == 0 { frequency_ratio } else { 1.0 },
        })
        .collect();
    ExtraSources::new(&sources).unwrap_or_default()
}

/// Simulate `setting` on `scenario` with the run length and friction of `spec`; with several
/// tools at relative phase 0, each at the scenario's amplitude scaled as tool 1's. The sliding
/// state is solved once: the buckling check's state (the contact solve for `buckling =
/// "contact"`) freezes the dynamic model and gives the warnings.
pub fn evaluate(
    scenario: &Scenario,
    setting: HotSetting,
    spec: &RunSpec,
) -> Result<SimulationResult, EvaluationError> {
    let setting = setting.with_scenario_tools(scenario);
    let placements = setting.placements_m();
    let mesh = scenario.mesh_with_hots_at(&placements)?;
    let buckling = super::check(scenario, &mesh);
    let model = frozen_model(scenario, &mesh, buckling.sliding_state());
    let further = further_amplitudes_n(scenario, setting.amplitude_n, placements.len());
    let spec = RunSpec {
        extra_sources: extra_sources(&further, &vec![0.0; further.len()], 1.0),
        ..spec.with_hot(setting.amplitude_n, setting.frequency_hz)
    };
    let mut warnings = super::guards::run_warnings(scenario, &mesh, &spec);
    warnings.extend(super::guards::resonance_warning(scenario, &model, &spec));
    warnings.extend(buckling.warnings());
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
                |flag| format!("use {flag} auto (the largest stable step) or a step below the bound"),
                "use an automatic time step",
            );
            EvaluationError::Setting {
                origin: origin.to_string(),
                error,
                fix,
            }
        }
        e => EvaluationError::Dynamics(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::buckling::CONTACT_SOLVES;
    use crate::scenario::BucklingMode;

    /// The reference scenario with the helical contact in the model, a run of a few
    /// excitation periods, and the scenario's own HOT setting.
    fn contact_case() -> (Scenario, RunSpec, HotSetting) {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/well-xx1.toml");
        let mut scenario = Scenario::from_path(&path).expect("reference scenario");
        scenario.buckling = BucklingMode::Contact;
        let spec = RunSpec {
            duration_s: 0.4,
            averaging_s: 0.2,
            ..RunSpec::reduced(&scenario)
        };
        let setting = scenario.hot.setting;
        (scenario, spec, setting)
    }

    fn contact_solves_of(work: impl FnOnce()) -> usize {
        CONTACT_SOLVES.with(|n| n.set(0));
        work();
        CONTACT_SOLVES.with(|n| n.get())
    }

    #[test]
    fn one_evaluation_solves_the_contact_state_once() {
        let (scenario, spec, setting) = contact_case();
        let solves = contact_solves_of(|| {
            let run = evaluate(&scenario, setting, &spec).expect("run");
            assert!(run.drag_reduction.is_finite());
        });
        assert_eq!(solves, 1);
    }

    #[test]
    fn the_static_analysis_solves_the_contact_state_once() {
        let (scenario, _, _) = contact_case();
        let solves = contact_solves_of(|| {
            let analysis = super::super::StaticAnalysis::compute(&scenario, &[0.2]).expect("mesh");
            assert!(analysis.buckling.contact.is_some());
        });
        assert_eq!(solves, 1);
    }

    #[test]
    fn check_mode_makes_no_contact_solve() {
        let (mut scenario, spec, setting) = contact_case();
        scenario.buckling = BucklingMode::Check;
        let solves = contact_solves_of(|| {
            evaluate(&scenario, setting, &spec).expect("run");
        });
        assert_eq!(solves, 0);
    }
}
