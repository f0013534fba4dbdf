//! The report's extras around the best recommendation of `hotadvisor optimize`: the DR
//! maps, the DR-vs-frequency sweep, the sensitivity to the decision variables, the modes at
//! the best placement and the best run with its series.

use super::candidate::Candidate;
use super::dr_map::{even, DrMap, MapGrid};
use super::problem::HotProblem;
use crate::analysis::model_with_tools_at;
use crate::dynamics::{simulate, RunSpec, SimulationResult};
use crate::modal::Mode;
use crate::scenario::{HotSetting, Scenario};
use rayon::prelude::*;
use serde::Serialize;

/// A decision variable the sensitivity steps around the best point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum SensitivityVariable {
    /// The HOT force amplitude Fa (step in N).
    #[serde(rename = "amplitude_N")]
    Amplitude,
    /// The HOT frequency f (step in Hz).
    #[serde(rename = "frequency_Hz")]
    Frequency,
    /// Tool 1's distance from the bit D (step in m).
    #[serde(rename = "placement_m")]
    Placement,
}

/// DR of the best candidate against one decision variable.
#[derive(Debug, Clone, Serialize)]
pub struct Sensitivity {
    /// The variable stepped.
    pub variable: SensitivityVariable,
    /// Step applied (the variable's SI unit: N, Hz or m).
    pub step: f64,
    /// DR change for a step down and up (fractions).
    pub drag_reduction_change: (f64, f64),
}

/// What the report shows beside the recommendations (see the fields of
/// [`super::OptimizeResult`] of the same names), and the runs it cost.
#[derive(Default)]
pub(super) struct Extras {
    pub sensitivity: Vec<Sensitivity>,
    pub dr_map: Option<DrMap>,
    pub dr_map_near_best: Option<DrMap>,
    pub dr_vs_frequency: Vec<(f64, f64, bool)>,
    pub modes_at_best: Vec<(f64, f64)>,
    pub best_run: Option<SimulationResult>,
    pub runs: usize,
}

/// The settings the extras evaluate around `best`, in order: the two DR maps' grids (none
/// when the tool curve fixes the amplitude), the frequency sweep, then each sensitivity
/// step down and up. Also the maps, the sweep's length and the steps.
struct Around {
    settings: Vec<HotSetting>,
    maps: Option<[MapGrid; 2]>,
    freq_len: usize,
    steps: [(SensitivityVariable, f64); 3],
}

fn around(scenario: &Scenario, problem: &HotProblem, best: HotSetting) -> Around {
    let o = &scenario.optimize;
    let fixed = problem.fixed_hot().is_some();
    // The maps vary the amplitude: none when the tool curve fixes it.
    let snap = |d: f64| problem.snap_placement(d);
    let maps = (!fixed).then(|| {
        [
            MapGrid::whole_box(o.placement_m, o.amplitude_n, &best, &snap),
            MapGrid::near_best(o.placement_m, o.amplitude_n, &best, &snap),
        ]
    });
    let frequencies = if fixed {
        vec![best.frequency_hz]
    } else {
        even(o.frequency_hz.0, o.frequency_hz.1, 13)
    };
    let mut settings: Vec<HotSetting> = Vec::new();
    for grid in maps.iter().flatten() {
        settings.extend(grid.settings(best.frequency_hz));
    }
    for &f in &frequencies {
        settings.push(HotSetting {
            frequency_hz: f,
            ..best
        });
    }
    let clamp = |v: f64, (lo, hi): (f64, f64)| v.clamp(lo, hi);
    let steps = [
        (SensitivityVariable::Amplitude, 0.1 * best.amplitude_n),
        (SensitivityVariable::Frequency, 1.0),
        (
            SensitivityVariable::Placement,
            4.0 * scenario.dynamics.element_length_m,
        ),
    ];
    for (variable, step) in steps {
        for sign in [-1.0, 1.0] {
            let mut s = best;
            match variable {
                SensitivityVariable::Amplitude => {
                    s.amplitude_n = clamp(best.amplitude_n + sign * step, o.amplitude_n)
                }
                SensitivityVariable::Frequency => {
                    s.frequency_hz = clamp(best.frequency_hz + sign * step, o.frequency_hz)
                }
                SensitivityVariable::Placement => {
                    s.placement_m = problem.snap_placement(best.placement_m + sign * step)
                }
            }
            settings.push(s);
        }
    }
    Around {
        settings,
        maps,
        freq_len: frequencies.len(),
        steps,
    }
}

/// Sensitivity, DR maps, DR-vs-frequency sweep, modes and the best run's series around the
/// `best` candidate.
pub(super) fn report_extras(
    scenario: &Scenario,
    problem: &HotProblem,
    spec: &RunSpec,
    best: &Candidate,
) -> Extras {
    if problem.tools() > 1 {
        // The maps, the frequency sweep and the sensitivity vary one tool's setting: with
        // several tools only the best run and the modes are formed.
        return Extras {
            runs: 1,
            ..best_run_and_modes(scenario, problem, spec, best.setting)
        };
    }
    let Around {
        settings,
        maps,
        freq_len,
        steps,
    } = around(scenario, problem, best.setting);
    let evaluated: Vec<Candidate> = settings
        .par_iter()
        .map(|s| problem.evaluate_setting(*s, spec))
        .collect();
    let map_len = settings.len() - freq_len - 2 * steps.len();
    let best_dr = best.metrics.drag_reduction;
    let mut extras = best_run_and_modes(scenario, problem, spec, best.setting);
    if let Some([whole, near]) = &maps {
        let whole_len = whole.placements_m.len() * whole.amplitudes_n.len();
        extras.dr_map = Some(whole.map(&evaluated[..whole_len]));
        extras.dr_map_near_best = Some(near.map(&evaluated[whole_len..map_len]));
    }
    extras.dr_vs_frequency = evaluated[map_len..map_len + freq_len]
        .iter()
        .map(|c| (c.setting.frequency_hz, c.metrics.drag_reduction, c.feasible))
        .collect();
    let stepped = &evaluated[map_len + freq_len..];
    extras.sensitivity = steps
        .iter()
        .zip(stepped.chunks(2))
        .map(|(&(variable, step), pair)| Sensitivity {
            variable,
            step,
            drag_reduction_change: (
                pair[0].metrics.drag_reduction - best_dr,
                pair[1].metrics.drag_reduction - best_dr,
            ),
        })
        .collect();
    extras.runs = settings.len() + 1;
    extras
}

/// The best candidate's modes and its run with series (with several tools, at relative
/// phase 0).
fn best_run_and_modes(
    scenario: &Scenario,
    problem: &HotProblem,
    spec: &RunSpec,
    best: HotSetting,
) -> Extras {
    let placements = best.placements_m();
    let Ok((mesh, model)) = model_with_tools_at(scenario, &placements) else {
        return Extras::default();
    };
    let modes: std::sync::Arc<Vec<Mode>> = problem.modes_at(&model, &placements);
    let modes_at_best = modes
        .iter()
        .map(|m| {
            (
                m.frequency_hz,
                m.bit_tools_coupling(&model.hot_force_nodes()),
            )
        })
        .collect();
    let phase_0 = vec![0.0; placements.len() - 1];
    let series_spec = RunSpec {
        record_series: true,
        extra_sources: super::phases::extra_sources(best.amplitude_n, &phase_0, 1.0),
        ..spec.with_hot(best.amplitude_n, best.frequency_hz)
    };
    let warnings = crate::analysis::guards::run_warnings(scenario, &mesh, &series_spec);
    Extras {
        modes_at_best,
        best_run: simulate(&model, &series_spec, best.placement_m, warnings).ok(),
        ..Extras::default()
    }
}
