//! The static analysis of a scenario behind `hotadvisor static`: sliding with WOB, pick-up
//! and slack-off off bottom, the drag chart, and the summary figures.

use crate::scenario::Scenario;
use crate::statics::{
    drag_chart, element_bending_stiffness_n_m2, solve, CurvatureField, DragChart, OperationLoads,
    StaticState, StaticsModel, TripMode,
};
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
    /// Every operation with the scenario's own friction factors (MODEL.md Section 4.1) at
    /// each bit depth of the drag chart: its torque chart and the drag chart's own-μ lines
    /// (`None` where the string cannot be built).
    pub loads_by_depth: Vec<Option<OperationLoads>>,
    /// Summary figures.
    pub summary: StaticSummary,
    /// Buckling limits and assessment (sliding and slack-off).
    pub buckling: super::ScenarioBuckling,
    /// Slack-off hook load at which buckling starts, against bit depth (drag chart).
    pub buckling_onset: crate::buckling::OnsetCurves,
    /// The static model used (`statics.model`, MODEL.md Section 4.2).
    pub model: StaticsModel,
    /// The target element length h of the mesh (m), MODEL.md Section 3.
    pub element_length_m: f64,
    /// The path's curvature smoothed around each node for the sliding state (MODEL.md 4.2):
    /// the stiff string's field, and the pipe curvature of the bending stress in both models.
    pub curvature: CurvatureField,
    /// Bending stress `σb = E·κ̄·OD/2` at each node while sliding (Pa), MODEL.md 4.2.
    pub node_bending_stress_pa: Vec<f64>,
    /// With the stiff string: the soft-string analysis of the same scenario, the baseline each
    /// result is reported against.
    pub soft: Option<Box<StaticAnalysis>>,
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
        let block = scenario.operation.block_weight_n;
        let depths = chart_depths_m(scenario, &mesh);
        let chart = drag_chart(&depths, friction_factors, block, &|d| {
            scenario.mesh_at_bit_depth(d)
        });
        let loads_by_depth = loads_by_depth(scenario, &depths);
        let summary = summary_of(scenario, &mesh, &mu, [&sliding, &pickup, &slackoff]);
        let curvature = sliding_curvature(scenario, &mesh, &mu, sliding.mode);
        let node_bending_stress_pa = curvature.node_bending_stress_pa(&mesh);
        let soft = soft_baseline(scenario, friction_factors)?;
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
            loads_by_depth,
            summary,
            buckling,
            buckling_onset,
            model: scenario.statics_model,
            element_length_m: scenario.dynamics.element_length_m,
            curvature,
            node_bending_stress_pa,
            soft,
        })
    }

    /// Largest bending stress while sliding (Pa) and its MD (m).
    pub fn max_bending_stress(&self) -> (f64, f64) {
        self.node_bending_stress_pa
            .iter()
            .zip(&self.mesh.node_md_m)
            .fold((0.0, self.mesh.node_md_m[0]), |best, (&s, &md)| {
                if s > best.0 {
                    (s, md)
                } else {
                    best
                }
            })
    }

    /// The range of the smoothing window `Ls` over the nodes (m), MODEL.md 4.2.
    pub fn smoothing_window_range_m(&self) -> (f64, f64) {
        let w = &self.curvature.node_window_m;
        (
            w.iter().copied().fold(f64::INFINITY, f64::min),
            w.iter().copied().fold(0.0, f64::max),
        )
    }

    /// With the stiff string, the largest change of the sliding normal force per metre
    /// against the soft string: (MD m, soft N/m, stiff N/m).
    pub fn largest_contact_change(&self) -> Option<(f64, f64, f64)> {
        let soft = self.soft.as_ref()?;
        let stiff = self.normal_force_per_metre(&self.sliding);
        let base = soft.normal_force_per_metre(&soft.sliding);
        (0..stiff.len())
            .max_by(|&a, &b| {
                (stiff[a] - base[a])
                    .abs()
                    .total_cmp(&(stiff[b] - base[b]).abs())
            })
            .map(|j| (self.mesh.node_md_m[j], base[j], stiff[j]))
    }

    /// The stiff string's coarse-mesh warning (MODEL.md 4.2): where the element is more than
    /// twice the bending length `sqrt(EI/|T|)` over more than a quarter of the string, the
    /// window is the element and the smoothing coarser than the pipe bends.
    pub fn statics_warnings(&self) -> Vec<String> {
        if self.model != StaticsModel::Stiff {
            return Vec::new();
        }
        let mesh = &self.mesh;
        let ell = &self.curvature.node_bending_length_m;
        let coarse: f64 = (0..mesh.elements())
            .filter(|&e| mesh.element_length_m[e] > 2.0 * ell[e].min(ell[e + 1]))
            .map(|e| mesh.element_length_m[e])
            .sum();
        let total: f64 = mesh.element_length_m.iter().sum();
        if coarse <= 0.25 * total {
            return Vec::new();
        }
        let shortest = ell.iter().copied().fold(f64::INFINITY, f64::min);
        let h = mesh.element_length_m.iter().copied().fold(0.0, f64::max);
        vec![format!(
            "stiff string: the elements (up to {h:.2} m) are more than twice the bending length sqrt(EI/|T|) over {:.0} % of the string (down to {shortest:.2} m): the curvature is smoothed over the element there, coarser than the pipe bends; refine with --element-length {:.1} (dynamics.element_length)",
            100.0 * coarse / total,
            (0.5 * shortest).max(crate::limits::ELEMENT_LENGTH_M.min)
        )]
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

/// The drag chart's 41 bit depths (m MD), evenly from the shallowest (a tenth of the bit
/// depth, or 10 m below the string's bottom sections, whichever is deeper) to the bit depth.
fn chart_depths_m(scenario: &Scenario, mesh: &Mesh) -> Vec<f64> {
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
    (0..=count)
        .map(|i| shallowest + (bit_md - shallowest) * i as f64 / count as f64)
        .collect()
}

/// Every operation with the scenario's own friction factors at each of `depths` (MODEL.md
/// Section 4.1); `None` where the string cannot be built.
fn loads_by_depth(scenario: &Scenario, depths: &[f64]) -> Vec<Option<OperationLoads>> {
    depths
        .iter()
        .map(|&d| {
            let at = scenario.at_bit_depth(d)?;
            let mesh = at.mesh().ok()?;
            Some(at.operation_loads(&mesh, &at.element_mu(&mesh), &at.rotating_mu(&mesh)))
        })
        .collect()
}

/// The summary figures from the sliding, pick-up and slack-off `states` on `mesh` with the
/// sliding factors `mu`; solves the free-hanging state and the rotating loads.
fn summary_of(
    scenario: &Scenario,
    mesh: &Mesh,
    mu: &[f64],
    states: [&StaticState; 3],
) -> StaticSummary {
    let [sliding, pickup, slackoff] = states;
    let block = scenario.operation.block_weight_n;
    let free = solve(mesh, mu, TripMode::FreeHanging, None);
    let (max_compression_n, at) = sliding.max_compression();
    let loads = scenario.operation_loads(mesh, mu, &scenario.rotating_mu(mesh));
    StaticSummary {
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
    }
}

/// The path's curvature smoothed around each node (MODEL.md 4.2), with the soft string's
/// tensions of the sliding `mode` on `mesh`.
fn sliding_curvature(
    scenario: &Scenario,
    mesh: &Mesh,
    mu: &[f64],
    mode: TripMode,
) -> CurvatureField {
    let soft_mesh = mesh.clone().with_stiff_path(None);
    CurvatureField::smoothed(
        mesh,
        &scenario.survey,
        &element_bending_stiffness_n_m2(mesh),
        &solve(&soft_mesh, mu, mode, None).node_tension_n,
    )
}

/// With the stiff string, the soft-string analysis of the same scenario (the baseline);
/// `None` with the soft string.
fn soft_baseline(
    scenario: &Scenario,
    friction_factors: &[f64],
) -> Result<Option<Box<StaticAnalysis>>, MeshError> {
    match scenario.statics_model {
        StaticsModel::Soft => Ok(None),
        StaticsModel::Stiff => {
            let soft_scenario = Scenario {
                statics_model: StaticsModel::Soft,
                variants: Vec::new(),
                ..scenario.clone()
            };
            Ok(Some(Box::new(StaticAnalysis::compute(
                &soft_scenario,
                friction_factors,
            )?)))
        }
    }
}
