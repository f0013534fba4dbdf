//! The slide margin of a setting (MODEL.md Section 13, used by the sensitivity of 10.1): the
//! sliding hook load with the HOT less `H_min`, the lowest hook load the driller can slide
//! with. The static part is the soft-string sliding hook load (Section 4, block weight
//! included) at the scenario's own field factors, so an unknown that changes the scenario (a
//! friction factor, κ, the tortuosity phase) has its statics solved again; the run's part is
//! its mean hook-load change and, with the rock bit, its WOB gain, so an unknown of the
//! dynamics only (δ0, α, the excitation) moves the margin through the tool's effect.

use crate::analysis::RunMetrics;
use crate::dynamics::BitMode;
use crate::scenario::Scenario;

/// The sliding hook load with the HOT (N), MODEL.md Section 13: the static sliding hook load
/// `static_sliding_n` plus the run's mean hook-load change; with the rock bit the run's WOB
/// gain `wob_gain_n` is added back, since it is drag saved that the force bit (WOB held at
/// the set point) would show at the hook.
pub fn sliding_hook_load_with_hot_n(
    static_sliding_n: f64,
    run: &RunMetrics,
    wob_gain_n: f64,
    bit: BitMode,
) -> f64 {
    let gain = if bit == BitMode::Rock {
        wob_gain_n
    } else {
        0.0
    };
    static_sliding_n + run.hook_load_change_n() + gain
}

/// The static sliding hook load of `scenario` (N, MODEL.md Section 4.1: sliding on bottom at
/// its WOB, its field factors, the block weight included), as the plan's roadmap has it;
/// NaN when the string cannot be meshed.
pub fn static_sliding_hook_load_n(scenario: &Scenario) -> f64 {
    match scenario.mesh() {
        Ok(mesh) => {
            let sliding = scenario.element_mu(&mesh);
            let rotating = scenario.rotating_mu(&mesh);
            scenario
                .operation_loads(&mesh, &sliding, &rotating)
                .sliding_n
        }
        Err(_) => f64::NAN,
    }
}

/// `H_min` of one bit depth (N, MODEL.md Section 13) where no plan sets it (`optimize`):
/// `plan.h_min` where the scenario gives it, else the block weight plus 10 % of the string's
/// buoyed weight with the bit where the scenario has it (the plan's default at its last
/// depth).
pub fn h_min_at_bit_n(scenario: &Scenario) -> f64 {
    scenario.plan.h_min_n.unwrap_or_else(|| {
        let buoyed_n = scenario.mesh().map_or(f64::NAN, |m| m.buoyed_weight_n());
        crate::scenario::defaults::h_min_default_n(scenario.operation.block_weight_n, buoyed_n)
    })
}
