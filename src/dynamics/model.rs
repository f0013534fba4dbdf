//! The frozen dynamic model of one string in one well (MODEL.md Section 5): masses, element
//! springs, axial weight, frozen normal forces and the initial (static) state. Built once
//! per mesh; every run with other HOT settings reuses it.

use crate::statics::StaticState;
use crate::string::Mesh;

/// Per-node arrays for time stepping (SI). Node 0 is the hook, node N the bit.
#[derive(Debug, Clone)]
pub struct DynamicModel {
    /// Node measured depth (m).
    pub node_md_m: Vec<f64>,
    /// Lumped node mass (kg).
    pub node_mass_kg: Vec<f64>,
    /// Element stiffness (N/m), length N+1 with a zero "ghost" element below the bit so the
    /// node loop needs no special case.
    pub element_stiffness_n_per_m: Vec<f64>,
    /// Axial buoyed weight share at each node (N), MODEL.md Section 5.
    pub node_axial_weight_n: Vec<f64>,
    /// Frozen static normal force at each node `Nj` (N).
    pub node_normal_force_n: Vec<f64>,
    /// Sliding friction at each node `Σ ½·μe·Fn,e` over adjacent elements (N), μe the field
    /// factor μf of the element's interval (MODEL.md Section 6 v5; `μs·Nj` without factors).
    /// Every law's level follows it: Coulomb and the zones' μs, Dahl's `Kt = s·μ0·N/δ0`, the
    /// empirical `s·k`.
    pub node_sliding_friction_n: Vec<f64>,
    /// Normal force the rate-dependent D-R law multiplies at each node, `Σ ½·s_e·Fn,e` with
    /// `s_e = μf,e/μDR(vs)` (N), so the `dr` scheme's friction is `s·μDR(v)·N` (MODEL.md
    /// Section 6 v5); equal to `node_normal_force_n` where no factor is given (s = 1).
    pub node_dr_normal_force_n: Vec<f64>,
    /// Initial displacement reproducing the static tensions (m), MODEL.md Section 5.
    pub initial_displacement_m: Vec<f64>,
    /// Upper and lower node of each HOT, bit first (tool 1 first), MODEL.md Section 15.
    pub hot_nodes: Vec<(usize, usize)>,
    /// Sliding velocity vs (m/s).
    pub sliding_velocity_m_per_s: f64,
    /// WOB set point (N).
    pub wob_set_point_n: f64,
    /// Static tension of the top element, mean of its end tensions (N), MODEL.md Section 8.
    pub static_top_element_tension_n: f64,
    /// Static hook load `T(node 0)` (N), without block weight.
    pub static_hook_load_n: f64,
    /// Static element tension (mean of end tensions) (N), length N.
    pub static_element_tension_n: Vec<f64>,
}

impl DynamicModel {
    /// Build from the mesh and the sliding static state, with the WOB set point and vs.
    pub fn new(
        mesh: &Mesh,
        state: &StaticState,
        wob_set_point_n: f64,
        sliding_velocity_m_per_s: f64,
    ) -> DynamicModel {
        let n = mesh.elements();
        let mut stiffness = mesh.element_stiffness_n_per_m.clone();
        stiffness.push(0.0);
        let element_tension: Vec<f64> = (0..n).map(|e| state.element_tension_n(e)).collect();
        let mut u = vec![0.0; n + 1];
        for e in 0..n {
            u[e + 1] = u[e] + element_tension[e] / mesh.element_stiffness_n_per_m[e];
        }
        let mut sliding = vec![0.0; n + 1];
        for e in 0..n {
            let half = 0.5 * state.element_mu[e] * state.element_normal_force_n[e];
            sliding[e] += half;
            sliding[e + 1] += half;
        }
        DynamicModel {
            node_md_m: mesh.node_md_m.clone(),
            node_mass_kg: mesh.node_mass_kg.clone(),
            element_stiffness_n_per_m: stiffness,
            node_axial_weight_n: mesh.node_axial_weight_n(),
            node_normal_force_n: state.node_normal_force_n.clone(),
            node_dr_normal_force_n: state.node_normal_force_n.clone(),
            node_sliding_friction_n: sliding,
            initial_displacement_m: u,
            hot_nodes: match mesh.hot_nodes() {
                nodes if nodes.is_empty() => vec![(mesh.hot_upper_node(), mesh.hot_lower_node())],
                nodes => nodes,
            },
            sliding_velocity_m_per_s,
            wob_set_point_n,
            static_top_element_tension_n: state.top_element_tension_n(),
            static_hook_load_n: state.node_tension_n[0],
            static_element_tension_n: element_tension,
        }
    }

    /// The model with the D-R law scaled to the field factors the static `state` used
    /// (MODEL.md Section 6 v5): `node_dr_normal_force_n = Σ ½·(μe/μDR(vs))·Fn,e`, with
    /// `dr_sliding_mu` = μDR(vs). Where μe = μDR(vs) the scale is exactly 1.
    pub fn scaled_to_field_factors(mut self, state: &StaticState, dr_sliding_mu: f64) -> Self {
        let n = state.element_normal_force_n.len();
        let mut normal = vec![0.0; n + 1];
        for e in 0..n {
            let half =
                0.5 * (state.element_mu[e] / dr_sliding_mu) * state.element_normal_force_n[e];
            normal[e] += half;
            normal[e + 1] += half;
        }
        self.node_dr_normal_force_n = normal;
        self
    }

    /// Node at the upper end of tool 1, the HOT nearest the bit.
    pub fn hot_upper_node(&self) -> usize {
        self.hot_nodes[0].0
    }

    /// Node at the lower end of tool 1.
    pub fn hot_lower_node(&self) -> usize {
        self.hot_nodes[0].1
    }

    /// The node each tool's force acts on in the `external` mode (its upper node), bit first:
    /// the nodes the resonance coupling looks at (MODEL.md Sections 9 and 15).
    pub fn hot_force_nodes(&self) -> Vec<usize> {
        self.hot_nodes.iter().map(|&(upper, _)| upper).collect()
    }

    /// Number of nodes N+1.
    pub fn nodes(&self) -> usize {
        self.node_mass_kg.len()
    }

    /// Bit node index N.
    pub fn bit_node(&self) -> usize {
        self.node_mass_kg.len() - 1
    }

    /// No-HOT drag `D0 = Σ μs·Nj` over the free nodes (N), MODEL.md Section 8.
    pub fn sliding_drag_n(&self) -> f64 {
        self.node_sliding_friction_n[1..].iter().sum()
    }

    /// Gershgorin stability bound of the explicit step (s), MODEL.md Section 7:
    /// `dt ≤ min_j 2·sqrt(mj / Rj)`, `Rj = 2·Σ k(adjacent elements) + k(ground springs)`,
    /// the ground springs being the bit–rock spring and, for Dahl, `Kt = μ0·Nj/δ0`.
    pub fn stable_time_step_s(
        &self,
        bit_spring_n_per_m: f64,
        dahl_stiffness_per_node: Option<&dyn Fn(usize) -> f64>,
    ) -> f64 {
        let n = self.bit_node();
        let k = &self.element_stiffness_n_per_m;
        (1..=n)
            .map(|j| {
                let mut row = 2.0 * (k[j - 1] + k[j]);
                if j == n {
                    row += bit_spring_n_per_m;
                }
                if let Some(kt) = dahl_stiffness_per_node {
                    row += kt(j);
                }
                2.0 * (self.node_mass_kg[j] / row).sqrt()
            })
            .fold(f64::INFINITY, f64::min)
    }
}
