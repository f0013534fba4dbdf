//! The static analysis of a scenario behind `hotadvisor static`: sliding with WOB, pick-up
//! and slack-off off bottom, the drag chart, and the summary figures.

use crate::scenario::Scenario;
use crate::statics::{drag_chart, solve, DragChart, StaticState, TripMode};
use crate::string::{Mesh, MeshError};
use serde::Serialize;

/// Summary figures (SI), the keys of `static --json`.
#[derive(Debug, Clone, Serialize)]
pub struct StaticSummary {
    /// Hook load while sliding with WOB at the bit (N), block weight included.
    pub hook_load_n: f64,
    /// Pick-up hook load off bottom (N).
    pub pickup_hook_load_n: f64,
    /// Slack-off hook load off bottom (N).
    pub slackoff_hook_load_n: f64,
    /// Free-hanging (rotating off bottom) hook load (N).
    pub free_hanging_hook_load_n: f64,
    /// Largest compression while sliding (N, positive).
    pub max_compression_n: f64,
    /// MD of the largest compression (m), if any.
    pub max_compression_md_m: Option<f64>,
    /// Force on the bit = WOB (N).
    pub bit_force_n: f64,
    /// Drag while sliding `Σ μ·Fn` (N).
    pub sliding_drag_n: f64,
    /// Nodes in the mesh.
    pub nodes: usize,
    /// Buoyed weight of the string (N).
    pub buoyed_weight_n: f64,
    /// Rotating off bottom, hook load and surface torque (MODEL.md Section 4.1).
    pub rotating_off_hook_load_n: f64,
    /// Rotating on bottom with WOB, hook load (N).
    pub rotating_on_hook_load_n: f64,
    /// Surface torque rotating off bottom (N·m).
    pub torque_off_n_m: f64,
    /// Surface torque rotating on bottom, bit torque included (N·m).
    pub torque_on_n_m: f64,
}

/// Everything `static` computes.
#[derive(Debug, Clone)]
pub struct StaticAnalysis {
    /// The mesh.
    pub mesh: Mesh,
    /// Sliding with WOB.
    pub sliding: StaticState,
    /// Picking up off bottom.
    pub pickup: StaticState,
    /// Slacking off off bottom.
    pub slackoff: StaticState,
    /// Hook load against bit depth over several friction factors.
    pub drag_chart: DragChart,
    /// The friction factors of the drag chart.
    pub drag_chart_friction_factors: Vec<f64>,
    /// Summary figures.
    pub summary: StaticSummary,
    /// Buckling limits and assessment (sliding and slack-off).
    pub buckling: super::ScenarioBuckling,
    /// Slack-off hook load at which buckling starts, against bit depth (drag chart).
    pub buckling_onset: crate::buckling::OnsetCurves,
}

impl StaticAnalysis {
    /// Compute the static analysis; `friction_factors` are the drag chart's μ values.
    pub fn compute(
        scenario: &Scenario,
        friction_factors: &[f64],
    ) -> Result<StaticAnalysis, MeshError> {
        let mesh = scenario.mesh()?;
        let mu = scenario.element_mu(&mesh);
        let buckling = super::check(scenario, &mesh);
        let sliding = buckling.sliding_state().clone();
        let pickup = solve(&mesh, &mu, TripMode::PickUp, None);
        let slackoff = solve(&mesh, &mu, TripMode::SlackOff, None);
        let free = solve(&mesh, &mu, TripMode::FreeHanging, None);
        let block = scenario.operation.block_weight_n;
        let bit_md = scenario.operation.bit_md_m;
        let shallowest = (bit_md * 0.1).max(
            mesh.sections
                .iter()
                .rev()
                .skip(1)
                .map(|s| s.length_m)
                .sum::<f64>()
                + 10.0,
        );
        let count = 40;
        let depths: Vec<f64> = (0..=count)
            .map(|i| shallowest + (bit_md - shallowest) * i as f64 / count as f64)
            .collect();
        let chart = drag_chart(&depths, friction_factors, block, &|d| {
            scenario.mesh_at_bit_depth(d)
        });
        let (max_compression_n, at) = sliding.max_compression();
        let loads = scenario.operation_loads(&mesh, &mu, &scenario.rotating_mu(&mesh));
        let summary = StaticSummary {
            hook_load_n: sliding.hook_load_n(block),
            pickup_hook_load_n: pickup.hook_load_n(block),
            slackoff_hook_load_n: slackoff.hook_load_n(block),
            free_hanging_hook_load_n: free.hook_load_n(block),
            max_compression_n,
            max_compression_md_m: at.map(|j| mesh.node_md_m[j]),
            bit_force_n: scenario.operation.wob_n,
            sliding_drag_n: sliding.drag_n(),
            nodes: mesh.node_md_m.len(),
            buoyed_weight_n: mesh.buoyed_weight_n(),
            rotating_off_hook_load_n: loads.rotating_off_n,
            rotating_on_hook_load_n: loads.rotating_on_n,
            torque_off_n_m: loads.torque_off_n_m,
            torque_on_n_m: loads.torque_on_n_m,
        };
        // The onset curves use one factor along the string: the open hole's (MODEL.md 6 v5).
        let sliding_mu = scenario.field_factor(false).mu;
        let buckling_onset = crate::buckling::drag_chart_onsets(
            &depths,
            sliding_mu,
            block,
            &scenario.wellbore,
            scenario.fluid.mud_density_kg_per_m3,
            &|d| scenario.mesh_at_bit_depth(d),
        );
        Ok(StaticAnalysis {
            mesh,
            sliding,
            pickup,
            slackoff,
            drag_chart: chart,
            drag_chart_friction_factors: friction_factors.to_vec(),
            summary,
            buckling,
            buckling_onset,
        })
    }

    /// Normal force per metre at each node (N/m): the node's share of element contact
    /// forces over its share of element lengths.
    pub fn normal_force_per_metre(&self, state: &StaticState) -> Vec<f64> {
        let n = self.mesh.elements();
        (0..=n)
            .map(|j| {
                let above = if j > 0 {
                    self.mesh.element_length_m[j - 1]
                } else {
                    0.0
                };
                let below = if j < n {
                    self.mesh.element_length_m[j]
                } else {
                    0.0
                };
                state.node_normal_force_n[j] / (0.5 * (above + below))
            })
            .collect()
    }
}
