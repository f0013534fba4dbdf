//! The stiff string (MODEL.md Section 4.2): the soft-string element balance of Section 4 plus
//! the bending terms of `wc = −(T − EI·κ²)·t′ + EI·(t‴)⊥ − w⊥` and the axial balance
//! `(T + ½·EI·κ²)′ = −w·t ± μ·|wc|`, each element with its own `EI`, the curvature taken from
//! the survey's path smoothed over `Ls = min(max(h, sqrt(EI/|T|)), 30 m)` around each node.
//!
//! **Decision** (MODEL.md 4.2 is silent on which curvature the tension term uses): the
//! `−T·t′` term stays the soft string's, from the element's end tangents on the path; only the
//! bending terms `EI·κ̄²·k̄ + EI·(k̄″)⊥` and `½·EI·κ̄²` use the smoothed curvature vector `k̄`.
//! An element with `EI = 0` is then Section 4's formula term by term (test 1), and the sinusoidal
//! path's change against an `EI = 0` run is `EI·(κ″ + ½κ³)` with no smoothing bias in the
//! tension term (test 4). See docs/stiff-string.md for what this does to test 3.

use super::soft_string::{element_balance, soft_element_step, solve_with_turns};
use super::{ContactAddition, StaticState, TripMode};
use crate::string::{dot, node_max, scale, sub, window_curvature_per_m, Mesh, PathGeometry, Vec3};
use crate::survey::Survey;

/// Longest curvature-smoothing window `Ls` (m), MODEL.md Section 4.2 (caps it near the
/// neutral point, where `sqrt(EI/|T|)` grows without limit).
pub const MAX_SMOOTHING_WINDOW_M: f64 = 30.0;

/// A stiff-string solve: the static state and the smoothed curvature field it used.
#[derive(Debug, Clone)]
pub struct StiffSolution {
    /// Tension, normal forces and friction as in the soft string (N).
    pub state: StaticState,
    /// The curvature field of the solve.
    pub curvature: CurvatureField,
}

/// The survey path's curvature vector averaged over a window around each node (MODEL.md
/// Section 4.2), with what the bending terms take from it.
#[derive(Debug, Clone)]
pub struct CurvatureField {
    /// Smoothing window `Ls` at each node (m).
    pub node_window_m: Vec<f64>,
    /// Bending length `sqrt(EI/|T|)` at each node from the soft-string tension (m; infinite
    /// where T = 0).
    pub node_bending_length_m: Vec<f64>,
    /// Magnitude of the smoothed curvature `κ̄ = |k̄|` at each node (rad/m).
    pub node_curvature_rad_per_m: Vec<f64>,
    /// `κ̄²·k̄ + (k̄″)⊥` at each node (1/m³): the bending contact force per length over EI.
    node_bending_load_per_m3: Vec<Vec3>,
}

/// Bending stiffness `EI` of each element (N·m²), from its section (MODEL.md Section 4.2).
pub fn element_bending_stiffness_n_m2(mesh: &Mesh) -> Vec<f64> {
    mesh.element_section
        .iter()
        .map(|&s| mesh.sections[s].bending_stiffness_n_m2())
        .collect()
}

impl CurvatureField {
    /// The field on `mesh` along `path`, with node tensions `node_tension_n` (N, the soft
    /// string's) setting the bending length `ℓ = sqrt(EI/|T|)` and the window
    /// `Ls = min(max(h, ℓ), 30 m)`; `EI` and `h` of a node are the larger of its two elements'.
    /// `k̄ = (t(s + Ls/2) − t(s − Ls/2))/Ls` is the exact mean of the path's curvature vector
    /// over the window (clipped to the string's ends); `k̄″` is its three-point difference.
    pub fn smoothed(mesh: &Mesh, path: &Survey, ei_n_m2: &[f64], node_tension_n: &[f64]) -> Self {
        Self::smoothed_on(
            mesh,
            path,
            &mesh.path_geometry(path),
            ei_n_m2,
            node_tension_n,
        )
    }

    /// [`CurvatureField::smoothed`] with the nodes' `geometry` on `path` given: a node whose
    /// window is its element length takes the geometry's mean curvature, the others sample
    /// the path's tangent at their window's ends.
    fn smoothed_on(
        mesh: &Mesh,
        path: &Survey,
        geometry: &PathGeometry,
        ei_n_m2: &[f64],
        node_tension_n: &[f64],
    ) -> Self {
        let nodes = mesh.node_md_m.len();
        let ends = (mesh.node_md_m[0], mesh.bit_md_m());
        let mut field = CurvatureField {
            node_window_m: Vec::with_capacity(nodes),
            node_bending_length_m: Vec::with_capacity(nodes),
            node_curvature_rad_per_m: Vec::with_capacity(nodes),
            node_bending_load_per_m3: vec![[0.0; 3]; nodes],
        };
        let mut k_bar = Vec::with_capacity(nodes);
        let (mut at_a, mut at_b) = (0, 0);
        for (j, &md) in mesh.node_md_m.iter().enumerate() {
            let ell = (node_max(ei_n_m2, j) / node_tension_n[j].abs()).sqrt();
            let element_window = geometry.node_element_window_m[j];
            let window = element_window.max(ell).min(MAX_SMOOTHING_WINDOW_M);
            let k = if window == element_window {
                geometry.node_element_window_curvature_per_m[j]
            } else {
                window_curvature_per_m(path, md, window, ends, (&mut at_a, &mut at_b))
            };
            field.node_window_m.push(window);
            field.node_bending_length_m.push(ell);
            field.node_curvature_rad_per_m.push(dot(k, k).sqrt());
            k_bar.push(k);
        }
        let s = &mesh.node_md_m;
        let second: Vec<Vec3> = (1..nodes.saturating_sub(1))
            .map(|j| {
                let (ha, hb) = (s[j] - s[j - 1], s[j + 1] - s[j]);
                let slope_a = scale(sub(k_bar[j], k_bar[j - 1]), 1.0 / ha);
                let slope_b = scale(sub(k_bar[j + 1], k_bar[j]), 1.0 / hb);
                scale(sub(slope_b, slope_a), 2.0 / (ha + hb))
            })
            .collect();
        if nodes < 3 {
            return field;
        }
        for j in 0..nodes {
            // End nodes take their neighbour's second difference (k̄′ linear there).
            let kpp = second[j.clamp(1, nodes - 2) - 1];
            let t = geometry.node_tangent[j];
            let kpp_perp = sub(kpp, scale(t, dot(kpp, t)));
            let kappa2 = dot(k_bar[j], k_bar[j]);
            field.node_bending_load_per_m3[j] = [
                kappa2 * k_bar[j][0] + kpp_perp[0],
                kappa2 * k_bar[j][1] + kpp_perp[1],
                kappa2 * k_bar[j][2] + kpp_perp[2],
            ];
        }
        field
    }

    /// Bending stress `σb = E·κ̄·OD/2` at each node (Pa), the larger of its two elements'
    /// (MODEL.md Section 4.2).
    pub fn node_bending_stress_pa(&self, mesh: &Mesh) -> Vec<f64> {
        let per_curvature: Vec<f64> = mesh
            .element_section
            .iter()
            .map(|&s| 0.5 * mesh.sections[s].youngs_modulus_pa * mesh.sections[s].outer_diameter_m)
            .collect();
        self.node_curvature_rad_per_m
            .iter()
            .enumerate()
            .map(|(j, k)| k * node_max(&per_curvature, j))
            .collect()
    }

    /// The bending contact force of element `e` (N, north-east-down): `EI·L·` the mean of its
    /// end nodes' `κ̄²·k̄ + (k̄″)⊥`.
    fn element_bending_force_n(&self, mesh: &Mesh, e: usize, ei: f64) -> Vec3 {
        let (up, lo) = (
            self.node_bending_load_per_m3[e],
            self.node_bending_load_per_m3[e + 1],
        );
        scale(
            [up[0] + lo[0], up[1] + lo[1], up[2] + lo[2]],
            0.5 * ei * mesh.element_length_m[e],
        )
    }
}

/// Solve the stiff string (MODEL.md Section 4.2) for `mode` on `mesh` along `path`, with
/// friction `element_mu[e]` and, with `contact`, the extra normal force added to `Fn`. The
/// window's bending length comes from the soft-string solve of the same operation. From the
/// bit up, element e at lower-end tension T:
///
/// ```text
/// Fn      = |soft-string Fn vector + EI·L·(κ̄²·k̄ + (k̄″)⊥)|
/// T_upper = T + W·cos θ̄ + ½·EI·(κ̄²_lower − κ̄²_upper) + sign·μ·Fn
/// ```
///
/// An element with `EI = 0` takes the soft-string branch unchanged.
pub fn solve_stiff(
    mesh: &Mesh,
    path: &Survey,
    element_mu: &[f64],
    mode: TripMode,
    contact: Option<&dyn ContactAddition>,
) -> StiffSolution {
    let ei = element_bending_stiffness_n_m2(mesh);
    let geometry = mesh.path_geometry(path);
    let turn = |e: usize| geometry.element_turn[e];
    let soft = solve_with_turns(mesh, element_mu, mode, contact, turn);
    let field = CurvatureField::smoothed_on(mesh, path, &geometry, &ei, &soft.node_tension_n);
    let n = mesh.elements();
    let mut tension = soft.node_tension_n;
    let mut fn_element = soft.element_normal_force_n;
    let sign = mode.friction_sign();
    let kappa = &field.node_curvature_rad_per_m;
    for e in (0..n).rev() {
        let t = tension[e + 1];
        if ei[e] == 0.0 {
            // The soft-string branch unchanged, arc pieces included (MODEL.md 4.2 test 1).
            let (normal, upper) =
                soft_element_step(mesh, e, t, sign * element_mu[e], contact, turn);
            fn_element[e] = normal;
            tension[e] = upper;
            continue;
        }
        // The bending terms use the element's end tangents and the smoothed curvature field;
        // an element spanning a change of plane at a station is not pieced here (the window
        // already averages the curvature over the station).
        let balance = element_balance(mesh, e, t, &geometry.element_turn[e]);
        let force = field.element_bending_force_n(mesh, e, ei[e]);
        let (high_side, lateral) = (geometry.element_high_side[e], geometry.element_lateral[e]);
        let (lateral_n, vertical_n) = (
            balance.lateral_n + dot(force, lateral),
            balance.vertical_n + dot(force, high_side),
        );
        let bending_axial = 0.5 * ei[e] * (kappa[e + 1] * kappa[e + 1] - kappa[e] * kappa[e]);
        let mut normal = (lateral_n * lateral_n + vertical_n * vertical_n).sqrt();
        if let Some(extra) = contact {
            normal += extra.extra_normal_force_n(e, t);
        }
        fn_element[e] = normal;
        tension[e] = t + balance.axial_weight_n + bending_axial + sign * element_mu[e] * normal;
    }
    StiffSolution {
        state: StaticState::from_elements(mode, tension, fn_element, element_mu),
        curvature: field,
    }
}
