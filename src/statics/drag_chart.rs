//! Hook load against bit depth for several friction factors: the "broomstick" drag chart
//! torque-and-drag engineers compare with the rig's weight indicator.

use super::{solve, TripMode};
use crate::string::Mesh;

/// One curve of the drag chart.
#[derive(Debug, Clone, serde::Serialize)]
pub struct DragCurve {
    /// Legend text, e.g. "pick-up μ=0.25".
    pub label: String,
    /// Friction factor used (dimensionless).
    pub friction_factor: f64,
    /// Pick-up, slack-off or free-hanging.
    pub mode: TripMode,
    /// Hook load at each depth (N), block weight included.
    pub hook_load_n: Vec<f64>,
}

/// The drag chart: bit depths and one hook-load curve per (mode, friction factor).
#[derive(Debug, Clone, serde::Serialize)]
pub struct DragChart {
    /// Bit depths (m MD).
    pub bit_md_m: Vec<f64>,
    /// Curves; depths where the string could not be built are NaN.
    pub curves: Vec<DragCurve>,
}

/// Build the drag chart. `mesh_at` returns the string with its bit at a given MD (the top
/// section shortened or lengthened), or `None` where that is impossible.
pub fn drag_chart(
    bit_md_m: &[f64],
    friction_factors: &[f64],
    block_weight_n: f64,
    mesh_at: &dyn Fn(f64) -> Option<Mesh>,
) -> DragChart {
    let meshes: Vec<Option<Mesh>> = bit_md_m.iter().map(|&d| mesh_at(d)).collect();
    let mut curves = Vec::new();
    let mut curve = |label: String, mu: f64, mode: TripMode| {
        let hook_load_n = meshes
            .iter()
            .map(|m| match m {
                Some(mesh) => {
                    solve(mesh, &vec![mu; mesh.elements()], mode, None).hook_load_n(block_weight_n)
                }
                None => f64::NAN,
            })
            .collect();
        curves.push(DragCurve {
            label,
            friction_factor: mu,
            mode,
            hook_load_n,
        });
    };
    curve(
        "free hanging (no friction)".into(),
        0.0,
        TripMode::FreeHanging,
    );
    for &mu in friction_factors {
        curve(format!("pick-up μ={mu}"), mu, TripMode::PickUp);
        curve(format!("slack-off μ={mu}"), mu, TripMode::SlackOff);
    }
    DragChart {
        bit_md_m: bit_md_m.to_vec(),
        curves,
    }
}
