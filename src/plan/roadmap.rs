//! One row of the roadmap (MODEL.md Sections 4.1 and 13): at a bit depth, every drag-chart
//! operation for the scenario's friction factors and for each friction-factor line, the
//! slide margin without the HOT and the helical lock-up check.

use crate::buckling::LockUpRisk;
use crate::scenario::Scenario;
use crate::statics::OperationLoads;
use serde::Serialize;

/// The static picture at one bit depth.
#[derive(Debug, Clone, Serialize)]
pub struct RoadmapRow {
    /// Bit depth (m MD).
    pub bit_md_m: f64,
    /// The five operations with the scenario's friction factors.
    #[serde(flatten)]
    pub loads: OperationLoads,
    /// The same for each friction-factor line (open hole; cased factor held), in order.
    pub lines: Vec<OperationLoads>,
    /// Buoyed weight of the string (N).
    pub buoyed_weight_n: f64,
    /// Available set-down weight minus helical-buckling drag while sliding (N): ≤ 0 is
    /// helical lock-up.
    pub lock_up_reserve_n: f64,
    /// Whether helical lock-up is reported while sliding.
    pub lock_up: bool,
}

impl RoadmapRow {
    /// What the slide limit interpolates (N): the slide margin, or where helical lock-up is
    /// reported the lower of it and the lock-up reserve (≤ 0 there), so lock-up ends the slide.
    pub fn limit_indicator_n(&self, slide_margin_n: f64) -> f64 {
        if self.lock_up {
            slide_margin_n.min(self.lock_up_reserve_n)
        } else {
            slide_margin_n
        }
    }
}

/// The roadmap row of `at`, a scenario already moved to its bit depth by
/// [`Scenario::at_bit_depth`] (`None` when the mesh cannot be built there).
pub fn roadmap_at(at: &Scenario, line_factors: &[f64]) -> Option<RoadmapRow> {
    let bit_md_m = at.operation.bit_md_m;
    let mesh = at.mesh().ok()?;
    let rotating = at.rotating_mu(&mesh);
    let loads = at.operation_loads(&mesh, &at.element_mu(&mesh), &rotating);
    let lines = line_factors
        .iter()
        .map(|&mu| {
            let line = at.line_mu(&mesh, mu);
            let rotating_line = match at.rotating_friction_factor {
                Some(_) => rotating.clone(),
                None => line.clone(),
            };
            at.operation_loads(&mesh, &line, &rotating_line)
        })
        .collect();
    let lock = crate::analysis::check(at, &mesh).sliding.lock_up;
    Some(RoadmapRow {
        bit_md_m,
        loads,
        lines,
        buoyed_weight_n: mesh.buoyed_weight_n(),
        lock_up_reserve_n: lock.available_n - lock.helical_drag_n,
        lock_up: lock.risk == LockUpRisk::LockUp,
    })
}
