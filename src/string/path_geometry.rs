//! What the stiff string (MODEL.md Section 4.2) takes from the mesh's nodes on the hole's path
//! alone: node tangents, element frames, each element's turn (Section 4) and the path's
//! curvature averaged over one element length. None of it depends on the tension, so
//! [`super::Mesh::with_stiff_path`] computes it once and each static solve only runs the force
//! recursion (issue 18 item 7: the trigonometry was most of a stiff solve's time).

use super::Mesh;
use crate::survey::Survey;
use std::f64::consts::PI;

/// A vector in north, east, down.
pub type Vec3 = [f64; 3];

/// `a − b`.
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a·k`.
pub fn scale(a: Vec3, k: f64) -> Vec3 {
    [a[0] * k, a[1] * k, a[2] * k]
}

/// The dot product `a·b`.
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Wrap an angle difference to (−π, π] so an azimuth crossing north is a small turn.
pub fn wrap_angle_rad(angle: f64) -> f64 {
    let mut a = angle % (2.0 * PI);
    if a <= -PI {
        a += 2.0 * PI;
    } else if a > PI {
        a -= 2.0 * PI;
    }
    a
}

/// The turn of an element between its end nodes, what the soft-string balance of MODEL.md
/// Section 4 reads from the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementTurn {
    /// `Δθ = θ_upper − θ_lower` (rad).
    pub inclination_change_rad: f64,
    /// `Δφ = φ_upper − φ_lower` wrapped to (−π, π] (rad).
    pub azimuth_change_rad: f64,
    /// `sin θ̄`, θ̄ the mean inclination ([`Mesh::element_mean_inclination_rad`]).
    pub mean_inclination_sin: f64,
    /// `cos θ̄`.
    pub mean_inclination_cos: f64,
}

impl ElementTurn {
    /// The turn of element `e` of `mesh`.
    pub fn of(mesh: &Mesh, e: usize) -> ElementTurn {
        let mean = mesh.element_mean_inclination_rad(e);
        ElementTurn {
            inclination_change_rad: mesh.node_inclination_rad[e] - mesh.node_inclination_rad[e + 1],
            azimuth_change_rad: wrap_angle_rad(
                mesh.node_azimuth_rad[e] - mesh.node_azimuth_rad[e + 1],
            ),
            mean_inclination_sin: mean.sin(),
            mean_inclination_cos: mean.cos(),
        }
    }
}

/// Largest of the values of the elements on either side of node `j` (MODEL.md 4.2: a node's
/// `EI`, `h` and OD are the larger of its two elements').
pub fn node_max(values: &[f64], j: usize) -> f64 {
    let above = if j > 0 { values[j - 1] } else { f64::MIN };
    let below = values.get(j).copied().unwrap_or(f64::MIN);
    above.max(below)
}

/// The mean curvature vector of `path` over the window of `window_m` (m) centred on `md_m`
/// and clipped to `[top_md_m, bit_md_m]`, `k̄ = (t(b) − t(a))/(b − a)` with `t` the
/// minimum-curvature tangent (1/m, MODEL.md Section 4.2). `hint_a` and `hint_b` are
/// [`Survey::tangent_near`]'s search hints for the window's two ends.
pub fn window_curvature_per_m(
    path: &Survey,
    md_m: f64,
    window_m: f64,
    (top_md_m, bit_md_m): (f64, f64),
    (hint_a, hint_b): (&mut usize, &mut usize),
) -> Vec3 {
    let (a, b) = (
        (md_m - 0.5 * window_m).max(top_md_m),
        (md_m + 0.5 * window_m).min(bit_md_m),
    );
    scale(
        sub(path.tangent_near(b, hint_b), path.tangent_near(a, hint_a)),
        1.0 / (b - a),
    )
}

/// The geometry of a mesh on the hole's path that the stiff string's solve reads
/// (MODEL.md Section 4.2).
#[derive(Debug, Clone)]
pub struct PathGeometry {
    /// Unit tangent of the path at each node (north, east, down).
    pub node_tangent: Vec<Vec3>,
    /// Smoothing window `h` of each node when the bending length is not longer (m): the
    /// longer of its two elements.
    pub node_element_window_m: Vec<f64>,
    /// The path's mean curvature vector over `node_element_window_m` around each node
    /// ([`window_curvature_per_m`], 1/m).
    pub node_element_window_curvature_per_m: Vec<Vec3>,
    /// High-side unit vector `e_θ = e_φ × t̄` of each element, `t̄` its end tangents' mean
    /// normalised (the direction of the soft string's vertical `Fn` part, MODEL.md Section 4).
    pub element_high_side: Vec<Vec3>,
    /// Lateral unit vector `e_φ` of each element: `down × t̄` normalised, from the azimuth
    /// along a vertical hole (the soft string's lateral `Fn` part).
    pub element_lateral: Vec<Vec3>,
    /// Each element's turn between its end nodes.
    pub element_turn: Vec<ElementTurn>,
}

impl PathGeometry {
    /// The geometry of `mesh`'s nodes on `path`.
    pub fn new(mesh: &Mesh, path: &Survey) -> PathGeometry {
        let ends = (mesh.node_md_m[0], mesh.bit_md_m());
        let (mut at_a, mut at_node, mut at_b) = (0, 0, 0);
        let node_tangent: Vec<Vec3> = mesh
            .node_md_m
            .iter()
            .map(|&md| path.tangent_near(md, &mut at_node))
            .collect();
        let node_element_window_m: Vec<f64> = (0..mesh.node_md_m.len())
            .map(|j| node_max(&mesh.element_length_m, j))
            .collect();
        let node_element_window_curvature_per_m = mesh
            .node_md_m
            .iter()
            .zip(&node_element_window_m)
            .map(|(&md, &h)| window_curvature_per_m(path, md, h, ends, (&mut at_a, &mut at_b)))
            .collect();
        let (element_high_side, element_lateral) = (0..mesh.elements())
            .map(|e| element_frame(mesh, &node_tangent, e))
            .unzip();
        let element_turn = (0..mesh.elements())
            .map(|e| ElementTurn::of(mesh, e))
            .collect();
        PathGeometry {
            node_tangent,
            node_element_window_m,
            node_element_window_curvature_per_m,
            element_high_side,
            element_lateral,
            element_turn,
        }
    }
}

/// The high-side and lateral unit vectors of element `e` from the node tangents.
fn element_frame(mesh: &Mesh, node_tangent: &[Vec3], e: usize) -> (Vec3, Vec3) {
    let (a, b) = (node_tangent[e], node_tangent[e + 1]);
    let mean = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
    let mean = scale(mean, 1.0 / dot(mean, mean).sqrt());
    // Lateral e_φ = down × t normalised; along a vertical hole, from the azimuth.
    let horizontal = (mean[0] * mean[0] + mean[1] * mean[1]).sqrt();
    let lateral = if horizontal > 1e-9 {
        [-mean[1] / horizontal, mean[0] / horizontal, 0.0]
    } else {
        let phi = mesh.node_azimuth_rad[e + 1];
        [-phi.sin(), phi.cos(), 0.0]
    };
    // High side e_θ = e_φ × t.
    let high_side = [
        lateral[1] * mean[2] - lateral[2] * mean[1],
        lateral[2] * mean[0] - lateral[0] * mean[2],
        lateral[0] * mean[1] - lateral[1] * mean[0],
    ];
    (high_side, lateral)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_azimuth_difference() {
        let d = wrap_angle_rad(1f64.to_radians() - 359f64.to_radians());
        assert!((d - 2f64.to_radians()).abs() < 1e-12);
        assert!((wrap_angle_rad(PI) - PI).abs() < 1e-15);
        assert!((wrap_angle_rad(-PI) - PI).abs() < 1e-15);
    }
}
