//! The axial modes a scenario's run sees (MODEL.md Section 9): the axial chain of the frozen
//! model with the bit spring of the run, and the resonance rule of the scenario's `[optimize]`
//! settings. Built here once for the run warnings, the optimizer and `hotadvisor modes`.

use crate::dynamics::{DynamicModel, RunSpec};
use crate::modal::{AxialChain, ResonanceRule};
use crate::scenario::Scenario;

/// The axial chain of `model` from the hook to the bit node, with the ground spring at the bit
/// that `spec` gives (kb for a rock bit, 0 for a force-controlled bit), for the modal solver.
pub fn axial_chain<'m>(model: &'m DynamicModel, spec: &RunSpec) -> AxialChain<'m> {
    AxialChain {
        node_mass_kg: &model.node_mass_kg,
        element_stiffness_n_per_m: &model.element_stiffness_n_per_m[..model.bit_node()],
        bit_spring_n_per_m: spec.bit_spring_n_per_m(),
    }
}

/// The resonance rule the scenario asks for: its relative margin and coupling threshold
/// (dimensionless), the modal module's default threshold when none is given.
pub fn resonance_rule(scenario: &Scenario) -> ResonanceRule {
    let o = &scenario.optimize;
    ResonanceRule {
        relative_margin: o.resonance_margin,
        coupling_threshold: o
            .resonance_coupling
            .unwrap_or(ResonanceRule::DEFAULT_COUPLING),
    }
}
