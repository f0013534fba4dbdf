//! Run metrics (MODEL.md Section 8): hook load, WOB and its fluctuation, drag and drag
//! reduction, propagation of the vibration, and the per-node profile.

use super::recorder::{RawRun, Stats, TimeSeries};
use super::{DynamicModel, FrictionScheme, RunSpec};
use serde::Serialize;

/// How far the HOT's vibration reaches: the contiguous run of nodes with mean `va > vs`
/// that contains the tool (the paper's effective propagation distance).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Propagation {
    /// Extent above the tool's upper end (m).
    pub above_m: f64,
    /// Extent below the tool's lower end (m).
    pub below_m: f64,
    /// Total length of the run, tool included (m); 0 when the tool itself is below threshold.
    pub length_m: f64,
    /// MD of the top of the run (m).
    pub top_md_m: f64,
    /// MD of the bottom of the run (m).
    pub bottom_md_m: f64,
    /// Nodes above threshold outside that run (standing-wave antinodes).
    pub other_nodes_above_threshold: usize,
    /// MD ranges of those other nodes (m).
    pub other_ranges_md_m: Vec<(f64, f64)>,
}

/// Per-node profile for charts.
#[derive(Debug, Clone, Serialize)]
pub struct NodeProfile {
    /// MD (m).
    pub md_m: Vec<f64>,
    /// Distance from the bit (m).
    pub distance_from_bit_m: Vec<f64>,
    /// Mean vibration velocity amplitude va (m/s).
    pub va_m_per_s: Vec<f64>,
    /// Mean friction force magnitude with the HOT (N, uphole positive).
    pub friction_with_hot_n: Vec<f64>,
    /// Mean friction force magnitude without the HOT (N).
    pub friction_without_hot_n: Vec<f64>,
    /// Static tension (N).
    pub static_tension_n: Vec<f64>,
    /// Frozen normal force (N).
    pub normal_force_n: Vec<f64>,
}

/// Everything a simulation reports.
#[derive(Debug, Clone, Serialize)]
pub struct SimulationResult {
    /// Friction scheme.
    pub scheme: FrictionScheme,
    /// The run's inputs.
    pub spec: RunSpec,
    /// Distance from the bit to the HOT's lower end (m).
    pub placement_m: f64,
    /// Effective time step (s).
    pub dt_s: f64,
    /// Stability bound of the step (s).
    pub dt_bound_s: f64,
    /// Simulated time (s).
    pub duration_s: f64,
    /// Averaging window actually used, whole periods (s).
    pub averaging_s: f64,
    /// Node count N+1.
    pub nodes: usize,
    /// Steps taken (the HOT run only).
    pub steps: u64,
    /// Static hook load as the dynamic model sees it: the top element's tension (N).
    pub hook_load_static_n: f64,
    /// Hook load over the averaging window (N).
    pub hook_load: Stats,
    /// WOB over the averaging window (N).
    pub wob: Stats,
    /// WOB amplitude `(max − min)/2` (N).
    pub wob_amplitude_n: f64,
    /// WOB fluctuation ratio = amplitude / set point.
    pub wob_fluctuation_ratio: f64,
    /// Mean WOB minus the set point (N): where the saved drag goes with the rock bit.
    pub wob_gain_n: f64,
    /// No-HOT drag D0 (N).
    pub drag_without_hot_n: f64,
    /// Drag with the HOT D1 (N).
    pub drag_with_hot_n: f64,
    /// Drag reduction rate `1 − D1/D0`.
    pub drag_reduction: f64,
    /// Propagation of the vibration around tool 1.
    pub propagation: Propagation,
    /// Each tool's zone, bit first, with several tools (MODEL.md Section 15); empty for one.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub tool_zones: Vec<Propagation>,
    /// Each tool's distance from the bit to its lower end (m), bit first, with several tools.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub tool_placements_m: Vec<f64>,
    /// Self-excited stick-slip of steady sliding without the HOT (`dr` only).
    pub stick_slip: bool,
    /// Mean nodes in the vibrating zone over the averaging periods.
    pub zone_nodes_mean: f64,
    /// Zone size at the end of each period.
    pub zone_nodes_per_period: Vec<u32>,
    /// Warnings for the engineer (calibration range, numerics).
    pub warnings: Vec<String>,
    /// Per-node profile.
    #[serde(skip)]
    pub profile: NodeProfile,
    /// Decimated time series.
    #[serde(skip)]
    pub series: Option<TimeSeries>,
}

/// Propagation from the mean va profile (MODEL.md Section 8), around tool 1.
pub fn propagation(model: &DynamicModel, mean_va: &[f64]) -> Propagation {
    propagation_around(model, mean_va, model.hot_nodes[0])
}

/// Each tool's zone, bit first (MODEL.md Section 15): the run of nodes above threshold that
/// contains the tool; two tools whose zones are one run share it (the zones merge).
pub fn tool_zones(model: &DynamicModel, mean_va: &[f64]) -> Vec<Propagation> {
    model
        .hot_nodes
        .iter()
        .map(|&nodes| propagation_around(model, mean_va, nodes))
        .collect()
}

/// Propagation around the tool of nodes `(hu, hl)`.
fn propagation_around(
    model: &DynamicModel,
    mean_va: &[f64],
    (hu, hl): (usize, usize),
) -> Propagation {
    let vs = model.sliding_velocity_m_per_s;
    let md = &model.node_md_m;
    let above = |j: usize| mean_va[j] > vs;
    let n = model.bit_node();
    let (mut top, mut bottom) = (hu, hl);
    let in_run = above(hu) || above(hl);
    if in_run {
        if above(hu) {
            while top > 1 && above(top - 1) {
                top -= 1;
            }
        } else {
            top = hl;
        }
        if above(hl) {
            while bottom < n && above(bottom + 1) {
                bottom += 1;
            }
        } else {
            bottom = hu;
        }
    }
    let other = |j: usize| above(j) && !(in_run && (top..=bottom).contains(&j));
    let mut others = Vec::new();
    let mut count = 0;
    let mut j = 1;
    while j <= n {
        if other(j) {
            let start = j;
            while j < n && other(j + 1) {
                j += 1;
            }
            count += j - start + 1;
            others.push((md[start], md[j]));
        }
        j += 1;
    }
    if !in_run {
        return Propagation {
            above_m: 0.0,
            below_m: 0.0,
            length_m: 0.0,
            top_md_m: md[hu],
            bottom_md_m: md[hl],
            other_nodes_above_threshold: count,
            other_ranges_md_m: others,
        };
    }
    Propagation {
        above_m: (md[hu] - md[top]).max(0.0),
        below_m: (md[bottom] - md[hl]).max(0.0),
        length_m: md[bottom] - md[top],
        top_md_m: md[top],
        bottom_md_m: md[bottom],
        other_nodes_above_threshold: count,
        other_ranges_md_m: others,
    }
}

/// Form the metrics of a HOT run, with the no-HOT baseline run for `dr`.
pub fn metrics(
    model: &DynamicModel,
    spec: &RunSpec,
    placement_m: f64,
    run: RawRun,
    baseline: Option<&RawRun>,
    warnings: Vec<String>,
) -> SimulationResult {
    let nodes = model.nodes();
    let friction_with: Vec<f64> = run.mean_friction_n.iter().map(|f| -f).collect();
    let friction_without: Vec<f64> = match baseline {
        Some(b) => b.mean_friction_n.iter().map(|f| -f).collect(),
        None => model.node_sliding_friction_n.clone(),
    };
    let d0: f64 = friction_without[1..].iter().sum();
    let d1: f64 = friction_with[1..].iter().sum();
    let wob_amplitude = 0.5 * (run.wob.max - run.wob.min);
    let set_point = model.wob_set_point_n;
    let averaging_periods = run.averaging_periods;
    let zone_tail =
        &run.zone_nodes_per_period[run.zone_nodes_per_period.len() - averaging_periods..];
    let zone_nodes_mean =
        zone_tail.iter().map(|&z| z as f64).sum::<f64>() / averaging_periods as f64;
    let stick_slip = match baseline {
        Some(b) => {
            b.max_velocity_departure_m_per_s > 0.5 * model.sliding_velocity_m_per_s
                || b.stuck_fraction > 0.0
        }
        None => false,
    };
    let bit_md = model.node_md_m[model.bit_node()];
    SimulationResult {
        scheme: spec.friction.scheme,
        spec: *spec,
        placement_m,
        dt_s: run.dt_s,
        dt_bound_s: run.dt_bound_s,
        duration_s: run.steps as f64 * run.dt_s,
        averaging_s: averaging_periods as f64 / spec.frequency_hz,
        nodes,
        steps: run.steps,
        hook_load_static_n: model.static_top_element_tension_n,
        hook_load: run.hook_load,
        wob: run.wob,
        wob_amplitude_n: wob_amplitude,
        wob_fluctuation_ratio: if set_point > 0.0 {
            wob_amplitude / set_point
        } else {
            0.0
        },
        wob_gain_n: run.wob.mean - set_point,
        drag_without_hot_n: d0,
        drag_with_hot_n: d1,
        drag_reduction: if d0 > 0.0 { 1.0 - d1 / d0 } else { 0.0 },
        propagation: propagation(model, &run.mean_va_m_per_s),
        tool_zones: match model.hot_nodes.len() {
            1 => Vec::new(),
            _ => tool_zones(model, &run.mean_va_m_per_s),
        },
        tool_placements_m: match model.hot_nodes.len() {
            1 => Vec::new(),
            _ => model
                .hot_nodes
                .iter()
                .map(|&(_, lower)| bit_md - model.node_md_m[lower])
                .collect(),
        },
        stick_slip,
        zone_nodes_mean,
        zone_nodes_per_period: run.zone_nodes_per_period.clone(),
        warnings,
        profile: NodeProfile {
            md_m: model.node_md_m.clone(),
            distance_from_bit_m: model.node_md_m.iter().map(|m| bit_md - m).collect(),
            va_m_per_s: run.mean_va_m_per_s,
            friction_with_hot_n: friction_with,
            friction_without_hot_n: friction_without,
            static_tension_n: {
                let mut t = model.static_element_tension_n.clone();
                t.push(-model.wob_set_point_n);
                t
            },
            normal_force_n: model.node_normal_force_n.clone(),
        },
        series: run.series,
    }
}
