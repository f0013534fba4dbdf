//! Buckling for a whole scenario: the limits, the sliding and slack-off assessments, the
//! contact solve when the scenario asks for it (`buckling = "contact"`). Free functions on
//! `&Scenario` and `&Mesh`; each tool of a recommendation is checked in `tool_checks`.

use crate::buckling::{
    assess, solve_with_buckling, Assessment, BucklingLimits, ContactOptions, ContactSolution,
};
use crate::scenario::{BucklingMode, Scenario};
use crate::statics::{solve, StaticState, TripMode};
use crate::string::Mesh;
use crate::units::UnitSystem;

/// Limits for `mesh` in the scenario's wellbore and mud.
pub fn limits(scenario: &Scenario, mesh: &Mesh) -> BucklingLimits {
    BucklingLimits::new(
        mesh,
        &scenario.wellbore,
        scenario.fluid.mud_density_kg_per_m3,
    )
}

/// Static state slacking off, off bottom (`T(bit) = 0`), with the scenario's friction.
pub fn slack_off_state(scenario: &Scenario, mesh: &Mesh) -> StaticState {
    solve(mesh, &scenario.element_mu(mesh), TripMode::SlackOff, None)
}

/// Sliding with the scenario's WOB, with the helical contact force (mean tension, iterated to
/// 1 N): the state `buckling = "contact"` gives to statics and dynamics.
pub fn sliding_state_with_buckling(scenario: &Scenario, mesh: &Mesh) -> ContactSolution {
    contact_solve(scenario, mesh, &limits(scenario, mesh))
}

fn contact_solve(scenario: &Scenario, mesh: &Mesh, limits: &BucklingLimits) -> ContactSolution {
    solve_with_buckling(
        mesh,
        &scenario.element_mu(mesh),
        TripMode::Sliding {
            wob_n: scenario.operation.wob_n,
        },
        limits,
        &ContactOptions::default(),
    )
}

/// The buckling picture of a scenario at one mesh (HOT placement).
#[derive(Debug, Clone, serde::Serialize)]
pub struct ScenarioBuckling {
    /// Treatment asked for by the scenario.
    pub mode: BucklingMode,
    /// Limits along the mesh.
    pub limits: BucklingLimits,
    /// Sliding with WOB, assessed on the state the model uses: the plain soft-string state
    /// for `check`, the contact state for `contact`.
    pub sliding: Assessment,
    /// Slack-off, off bottom (no contact added: the check reading).
    pub slack_off: Assessment,
    /// The contact solve (only for `contact`).
    pub contact: Option<ContactSolution>,
    /// The plain soft-string sliding state (hook load without buckling contact).
    pub plain_sliding_state: StaticState,
}

/// Assess a scenario at `mesh`: limits, sliding and slack-off, and the contact solve for
/// `buckling = "contact"` (solved once: [`ScenarioBuckling::sliding_state`] is the state the
/// rest of the evaluation uses).
pub fn check(scenario: &Scenario, mesh: &Mesh) -> ScenarioBuckling {
    let limits = limits(scenario, mesh);
    let plain = scenario.plain_sliding_state(mesh);
    let slack = slack_off_state(scenario, mesh);
    let slack_off = assess(mesh, &limits, &slack, false);
    let (sliding, contact) = match scenario.buckling {
        BucklingMode::Check => (assess(mesh, &limits, &plain, false), None),
        BucklingMode::Contact => {
            let solution = contact_solve(scenario, mesh, &limits);
            (assess(mesh, &limits, &solution.state, true), Some(solution))
        }
    };
    ScenarioBuckling {
        mode: scenario.buckling,
        limits,
        sliding,
        slack_off,
        contact,
        plain_sliding_state: plain,
    }
}

impl ScenarioBuckling {
    /// The sliding state the rest of the model should use: the contact state for `contact`
    /// (its node normal forces feed the dynamic friction), the plain one for `check`.
    pub fn sliding_state(&self) -> &StaticState {
        self.contact
            .as_ref()
            .map_or(&self.plain_sliding_state, |c| &c.state)
    }

    /// All warnings: sliding, then slack-off, then the contact solve's own notes; in SI (the
    /// JSON's), [`ScenarioBuckling::warnings_in`] for a page.
    pub fn warnings(&self) -> Vec<String> {
        self.warnings_in(UnitSystem::Si)
    }

    /// [`ScenarioBuckling::warnings`] with forces and depths in `system`.
    pub fn warnings_in(&self, system: UnitSystem) -> Vec<String> {
        let mut out = self.sliding.warnings_in(system);
        // Clearance and stiffness notes are the same for both states: say them once.
        let repeated = self.slack_off.no_clearance.len() + self.slack_off.no_stiffness.len();
        let slack = self.slack_off.warnings_in(system);
        let keep = slack.len().saturating_sub(repeated);
        out.extend(slack.into_iter().take(keep));
        if let Some(c) = &self.contact {
            if !c.converged && c.finite {
                out.push(format!(
                    "buckling contact: the soft-string balance did not converge in {} passes (last change {:.0} N); results are from the last pass",
                    c.iterations, c.last_change_n
                ));
            }
        }
        out
    }
}
