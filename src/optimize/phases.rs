//! Several tools at unknown relative phase (MODEL.md Section 15): the phase set a candidate
//! is run at, the extra excitation sources of one phase, each phase's outcome (DR, WOB
//! fluctuation, each tool's zone and where zones merge) and the objective over phase.
//!
//! Nothing locks two valves together, so a fixed-phase run is a quasi-static picture of
//! tools whose phase drifts; the coupling of the tools through the mud's pressure pulses is
//! left out ([`MUD_COUPLING_LEFT_OUT`], said in every output).

use crate::analysis::RunMetrics;
use crate::dynamics::{ExtraSources, Propagation, SimulationResult};
use serde::Serialize;
use std::f64::consts::FRAC_PI_2;

/// What every output with several tools says (MODEL.md Section 15).
pub const MUD_COUPLING_LEFT_OUT: &str = "the coupling of the tools through the mud's pressure pulses (an upper tool's shock sub also feels the valves below; MODEL.md Section 15, v5)";

pub use crate::scenario::PhaseObjective;

/// The relative phases each candidate is run at (MODEL.md Section 15): for two tools
/// φ2 ∈ {0, π/2, π, 3π/2}; for three the 16 points of the 4×4 grid of (φ2, φ3); each entry
/// holds the phases of tools 2.. relative to tool 1 (rad). One tool: one entry, empty.
pub fn phase_set(tools: usize) -> Vec<Vec<f64>> {
    let quarter = |i: usize| i as f64 * FRAC_PI_2;
    match tools {
        0 | 1 => vec![Vec::new()],
        2 => (0..4).map(|i| vec![quarter(i)]).collect(),
        _ => (0..4)
            .flat_map(|i| (0..4).map(move |j| vec![quarter(i), quarter(j)]))
            .collect(),
    }
}

/// The extra sources of one phase: every further tool at `amplitude_n` (one model at one
/// flow), at `phases_rad`, tool 2 at `frequency_ratio` (see
/// [`crate::analysis::extra_sources`]).
pub fn extra_sources(amplitude_n: f64, phases_rad: &[f64], frequency_ratio: f64) -> ExtraSources {
    crate::analysis::extra_sources(
        &vec![amplitude_n; phases_rad.len()],
        phases_rad,
        frequency_ratio,
    )
}

/// One tool's vibrating zone in one phase.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToolZone {
    /// Tool number, 1 = nearest the bit.
    pub tool: usize,
    /// MD of the zone's top (m).
    pub top_md_m: f64,
    /// MD of the zone's bottom (m).
    pub bottom_md_m: f64,
    /// Zone length (m); 0 when the tool itself is below threshold.
    pub length_m: f64,
}

/// Where the zones of tools i and i+1 join into one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ZoneMerge {
    /// The lower tool's number.
    pub lower_tool: usize,
    /// MD between the two tools where the vibration is weakest (m).
    pub md_m: f64,
}

/// The outcome of one relative phase.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PhaseOutcome {
    /// Tool 2's phase relative to tool 1 (rad); with three tools, `[φ2, φ3]`.
    pub relative_phase_rad: PhaseValue,
    /// Drag reduction at this phase.
    pub drag_reduction: f64,
    /// WOB fluctuation ratio at this phase.
    pub wob_fluctuation: f64,
    /// Each tool's zone.
    pub zones: Vec<ToolZone>,
    /// Where neighbouring zones are one run of vibrating nodes.
    pub zones_merge: Vec<ZoneMerge>,
}

/// A relative phase: one number for two tools, a pair for three.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum PhaseValue {
    /// φ2 (rad).
    One(f64),
    /// φ2 and φ3 (rad).
    Several(Vec<f64>),
}

impl PhaseValue {
    fn of(phases_rad: &[f64]) -> PhaseValue {
        match phases_rad {
            [one] => PhaseValue::One(*one),
            many => PhaseValue::Several(many.to_vec()),
        }
    }

    /// In degrees, for pages and consoles: `90°` or `90°/180°`.
    pub fn degrees(&self) -> String {
        let deg = |r: f64| format!("{:.0}°", r.to_degrees());
        match self {
            PhaseValue::One(r) => deg(*r),
            PhaseValue::Several(v) => v.iter().map(|&r| deg(r)).collect::<Vec<_>>().join("/"),
        }
    }
}

/// The outcome of the run at `phases_rad`.
pub fn outcome(phases_rad: &[f64], run: &SimulationResult) -> PhaseOutcome {
    let zones: Vec<ToolZone> = run
        .tool_zones
        .iter()
        .enumerate()
        .map(|(i, z): (usize, &Propagation)| ToolZone {
            tool: i + 1,
            top_md_m: z.top_md_m,
            bottom_md_m: z.bottom_md_m,
            length_m: z.length_m,
        })
        .collect();
    let p = &run.profile;
    let zones_merge = run
        .tool_zones
        .windows(2)
        .enumerate()
        .filter(|(_, w)| {
            w[0].length_m > 0.0 && w[1].length_m > 0.0 && w[0].top_md_m <= w[1].bottom_md_m
        })
        .map(|(i, w)| {
            // The weakest node between the two tools: below tool i+2's lower end, above tool
            // i+1's upper end (tool i+2 is the shallower).
            let shallow = w[1].bottom_md_m - w[1].below_m;
            let deep = w[0].top_md_m + w[0].above_m;
            let md_m = (0..p.md_m.len())
                .filter(|&j| p.md_m[j] >= shallow - 1e-9 && p.md_m[j] <= deep + 1e-9)
                .min_by(|&a, &b| p.va_m_per_s[a].total_cmp(&p.va_m_per_s[b]))
                .map_or(0.5 * (shallow + deep), |j| p.md_m[j]);
            ZoneMerge {
                lower_tool: i + 1,
                md_m,
            }
        })
        .collect();
    PhaseOutcome {
        relative_phase_rad: PhaseValue::of(phases_rad),
        drag_reduction: run.drag_reduction,
        wob_fluctuation: run.wob_fluctuation_ratio,
        zones,
        zones_merge,
    }
}

/// The candidate's metrics over its phases: the DR is the objective over phase, the WOB
/// fluctuation the worst phase's (every constraint must hold at every phase), every other
/// quantity the mean over phase.
pub fn metrics_over_phases(runs: &[SimulationResult], objective: PhaseObjective) -> RunMetrics {
    let mut m = RunMetrics::of(&runs[0]);
    let mean =
        |f: &dyn Fn(&SimulationResult) -> f64| runs.iter().map(f).sum::<f64>() / runs.len() as f64;
    let dr: Vec<f64> = runs.iter().map(|r| r.drag_reduction).collect();
    m.drag_reduction = objective.of(&dr);
    m.wob_fluctuation_ratio = runs
        .iter()
        .map(|r| r.wob_fluctuation_ratio)
        .fold(f64::NEG_INFINITY, f64::max);
    m.wob_amplitude_n = runs
        .iter()
        .map(|r| r.wob_amplitude_n)
        .fold(f64::NEG_INFINITY, f64::max);
    m.propagation_m = mean(&|r| r.propagation.length_m);
    m.propagation_above_m = mean(&|r| r.propagation.above_m);
    m.propagation_below_m = mean(&|r| r.propagation.below_m);
    m.hook_load_mean_n = mean(&|r| r.hook_load.mean);
    m.wob_mean_n = mean(&|r| r.wob.mean);
    m.stick_slip = runs.iter().any(|r| r.stick_slip);
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn the_phase_sets_of_section_15() {
        assert_eq!(phase_set(1), vec![Vec::<f64>::new()]);
        let two = phase_set(2);
        assert_eq!(
            two,
            vec![vec![0.0], vec![0.5 * PI], vec![PI], vec![1.5 * PI]]
        );
        let three = phase_set(3);
        assert_eq!(three.len(), 16);
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(
                    three[4 * i + j],
                    vec![i as f64 * 0.5 * PI, j as f64 * 0.5 * PI]
                );
            }
        }
    }

    #[test]
    fn the_objective_is_the_mean_or_the_worst_phase() {
        let dr = [0.30, 0.20, 0.10, 0.24];
        assert!((PhaseObjective::Mean.of(&dr) - 0.21).abs() < 1e-15);
        assert_eq!(PhaseObjective::Worst.of(&dr), 0.10);
        assert_eq!(PhaseObjective::default(), PhaseObjective::Mean);
        assert_eq!(PhaseObjective::parse(" Worst"), Some(PhaseObjective::Worst));
        assert_eq!(PhaseObjective::parse("median"), None);
    }

    #[test]
    fn the_extra_sources_of_a_phase() {
        let s = extra_sources(20e3, &[PI, 0.5 * PI], 1.02);
        let v: Vec<_> = s.iter().copied().collect();
        assert_eq!(v.len(), 2);
        assert_eq!(
            (v[0].tool, v[0].relative_phase_rad, v[0].frequency_ratio),
            (1, PI, 1.02)
        );
        assert_eq!(
            (v[1].tool, v[1].relative_phase_rad, v[1].frequency_ratio),
            (2, 0.5 * PI, 1.0)
        );
        assert!(extra_sources(20e3, &[], 1.0).is_empty());
    }
}
