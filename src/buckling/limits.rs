//! Critical loads along the mesh: per node (for the assessment and the chart curves) and per
//! element (for the helical contact force), from each section's E·I and buoyed weight, the
//! survey inclination, the build rate between nodes and the wellbore's hole diameter.

use super::critical::{critical_loads, radial_clearance_m, CriticalLoads, PipeInHole};
use crate::string::Mesh;
use crate::wellbore::Wellbore;

/// Buckling limits along a mesh (N, compression positive; `f64::INFINITY` where the pipe has
/// no radial clearance). Node j's limits are the smaller of those computed with each adjacent
/// element's section and build rate, at the node's own inclination and hole diameter
/// (**Decision**: conservative at section boundaries and where a hold meets a build). Element
/// e's limits use its section, mean inclination, build rate `(θ[e+1] − θ[e])/L_e` and the hole
/// at mid-element.
#[derive(Debug, Clone, serde::Serialize)]
pub struct BucklingLimits {
    /// Node measured depth (m).
    pub node_md_m: Vec<f64>,
    /// Sinusoidal limit at each node (N).
    pub node_sinusoidal_n: Vec<f64>,
    /// Helical limit at each node (N).
    pub node_helical_n: Vec<f64>,
    /// Smallest radial clearance of the adjacent elements at each node (m).
    pub node_radial_clearance_m: Vec<f64>,
    /// Sinusoidal limit of each element (N).
    pub element_sinusoidal_n: Vec<f64>,
    /// Helical limit of each element (N).
    pub element_helical_n: Vec<f64>,
    /// Radial clearance of each element, pipe body OD (m); ≤ 0 when the pipe fills the hole.
    pub element_radial_clearance_m: Vec<f64>,
    /// Bending stiffness of each element's section (N·m²).
    pub element_ei_n_m2: Vec<f64>,
    /// Build rate of each element `dθ/ds` (rad/m), positive in a build.
    pub element_build_rate_rad_per_m: Vec<f64>,
}

impl BucklingLimits {
    /// Limits for `mesh` in `wellbore`, with mud density `mud_density_kg_per_m3` for the
    /// buoyed weight (the same as the mesh was built with).
    pub fn new(mesh: &Mesh, wellbore: &Wellbore, mud_density_kg_per_m3: f64) -> BucklingLimits {
        let n = mesh.elements();
        let build_rate: Vec<f64> = (0..n)
            .map(|e| {
                let length = mesh.element_length_m[e];
                let d_theta = mesh.node_inclination_rad[e + 1] - mesh.node_inclination_rad[e];
                if length > 0.0 && d_theta.is_finite() {
                    d_theta / length
                } else {
                    0.0
                }
            })
            .collect();
        let pipe = |e: usize, inclination_rad: f64, md_m: f64| {
            let section = &mesh.sections[mesh.element_section[e]];
            PipeInHole {
                ei_n_m2: section.bending_stiffness_n_m2(),
                buoyed_weight_n_per_m: section.buoyed_weight_n_per_m(mud_density_kg_per_m3),
                inclination_rad,
                build_rate_rad_per_m: build_rate[e],
                radial_clearance_m: radial_clearance_m(
                    wellbore.hole_diameter_at(md_m),
                    section.outer_diameter_m,
                ),
            }
        };
        let mut limits = BucklingLimits {
            node_md_m: mesh.node_md_m.clone(),
            node_sinusoidal_n: vec![f64::INFINITY; n + 1],
            node_helical_n: vec![f64::INFINITY; n + 1],
            node_radial_clearance_m: vec![f64::INFINITY; n + 1],
            element_sinusoidal_n: Vec::with_capacity(n),
            element_helical_n: Vec::with_capacity(n),
            element_radial_clearance_m: Vec::with_capacity(n),
            element_ei_n_m2: Vec::with_capacity(n),
            element_build_rate_rad_per_m: build_rate.clone(),
        };
        for e in 0..n {
            let element = pipe(
                e,
                mesh.element_mean_inclination_rad(e),
                mesh.element_mid_md_m(e),
            );
            let loads = critical_loads(&element);
            limits.element_sinusoidal_n.push(loads.sinusoidal_n);
            limits.element_helical_n.push(loads.helical_n);
            limits
                .element_radial_clearance_m
                .push(element.radial_clearance_m);
            limits.element_ei_n_m2.push(element.ei_n_m2);
            for node in [e, e + 1] {
                let at_node = pipe(e, mesh.node_inclination_rad[node], mesh.node_md_m[node]);
                let CriticalLoads {
                    sinusoidal_n,
                    helical_n,
                } = critical_loads(&at_node);
                limits.node_sinusoidal_n[node] = limits.node_sinusoidal_n[node].min(sinusoidal_n);
                limits.node_helical_n[node] = limits.node_helical_n[node].min(helical_n);
                limits.node_radial_clearance_m[node] =
                    limits.node_radial_clearance_m[node].min(at_node.radial_clearance_m);
            }
        }
        limits
    }

    /// The buckling-limit curves for the tension chart: at each node MD, the tension
    /// `−F_sin` and `−F_hel` (N, tension positive, so the curves lie below zero); NaN where
    /// the pipe has no clearance (a gap in the curve).
    pub fn tension_curves(&self) -> LimitCurves {
        let as_tension = |v: &Vec<f64>| {
            v.iter()
                .map(|&f| if f.is_finite() { -f } else { f64::NAN })
                .collect()
        };
        LimitCurves {
            md_m: self.node_md_m.clone(),
            sinusoidal_tension_n: as_tension(&self.node_sinusoidal_n),
            helical_tension_n: as_tension(&self.node_helical_n),
        }
    }
}

/// Buckling-limit curves along MD, as tensions, for drawing on the tension chart next to the
/// static tension: the string is buckled where its tension is below a curve.
#[derive(Debug, Clone, serde::Serialize)]
pub struct LimitCurves {
    /// Node measured depth (m).
    pub md_m: Vec<f64>,
    /// Sinusoidal buckling limit as a tension, `−F_sin` (N); NaN where not defined.
    pub sinusoidal_tension_n: Vec<f64>,
    /// Helical buckling limit as a tension, `−F_hel` (N); NaN where not defined.
    pub helical_tension_n: Vec<f64>,
}
