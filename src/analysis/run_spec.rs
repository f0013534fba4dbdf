//! The runs a scenario asks for: the full run (`simulate`) and the reduced run the optimizer,
//! sweeps, plans and comparisons use (MODEL.md Section 8). [`RunSpec`] itself is the
//! dynamics' plain input; its constructors from a scenario live here.

use crate::dynamics::{ReducedRun, RunSpec};
use crate::scenario::Scenario;

impl RunSpec {
    /// The scenario's full run (duration and averaging from `[dynamics]`).
    pub fn full(scenario: &Scenario) -> RunSpec {
        let d = &scenario.dynamics;
        RunSpec {
            friction: scenario.friction,
            amplitude_n: scenario.hot.setting.amplitude_n,
            frequency_hz: scenario.hot.setting.frequency_hz,
            excitation: scenario.hot.excitation,
            bit: d.bit,
            bit_stiffness_n_per_m: d.bit_stiffness_n_per_m,
            bit_damping_n_s_per_m: d.bit_damping_n_s_per_m,
            damping_alpha_per_s: d.damping_alpha_per_s,
            time_step: d.time_step,
            courant: d.courant,
            duration_s: d.duration_s,
            averaging_s: d.averaging_s,
            record_series: true,
            extra_sources: crate::dynamics::ExtraSources::default(),
        }
    }

    /// The scenario's reduced run (used by the optimizer and sweeps).
    pub fn reduced(scenario: &Scenario) -> RunSpec {
        let d = &scenario.dynamics;
        let defaults = ReducedRun::default_for(scenario.friction.scheme, d.bit);
        let settle = d.reduced_settle_s.unwrap_or(defaults.settle_s);
        let averaging = d.reduced_averaging_s.unwrap_or(defaults.averaging_s);
        RunSpec {
            duration_s: settle + averaging,
            averaging_s: averaging,
            record_series: false,
            ..Self::full(scenario)
        }
    }
}
