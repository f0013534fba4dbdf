//! Whether the HOT sits in a buckled interval: one check per recommendation, on the
//! assessment of that recommendation's own mesh.

use super::assessment::{Assessment, BucklingInterval, BucklingKind};
use crate::string::Mesh;

/// Whether a HOT placement sits in a buckled interval (for each optimizer recommendation).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PlacementBuckling {
    /// Distance from the bit to the HOT's lower end (m).
    pub placement_from_bit_m: f64,
    /// HOT upper end (m MD).
    pub top_md_m: f64,
    /// HOT lower end (m MD).
    pub bottom_md_m: f64,
    /// Worst buckling state over the tool.
    pub kind: BucklingKind,
    /// The buckled interval it sits in, if any.
    pub interval: Option<BucklingInterval>,
}

impl PlacementBuckling {
    /// One line for a recommendation, e.g. "HOT at 400 m from the bit (3374–3378 m MD) sits
    /// in sinusoidal buckling 3100–3500 m MD" or "... is not in a buckled interval".
    pub fn describe(&self) -> String {
        let head = format!(
            "HOT at {:.0} m from the bit ({:.0}–{:.0} m MD)",
            self.placement_from_bit_m, self.top_md_m, self.bottom_md_m
        );
        match &self.interval {
            Some(i) => format!(
                "{head} sits in {} buckling {:.0}–{:.0} m MD",
                self.kind.name(),
                i.top_md_m,
                i.bottom_md_m
            ),
            None => format!("{head} is not in a buckled interval"),
        }
    }
}

/// Check the HOT of `mesh` against `assessment` (which must be of the same mesh: the HOT's
/// placement changes the string, so assess each recommendation's own mesh).
pub fn hot_placement_buckling(assessment: &Assessment, mesh: &Mesh) -> PlacementBuckling {
    let top_md_m = mesh
        .node_md_m
        .get(mesh.hot_upper_node())
        .copied()
        .unwrap_or(f64::NAN);
    let bottom_md_m = mesh
        .node_md_m
        .get(mesh.hot_lower_node())
        .copied()
        .unwrap_or(f64::NAN);
    let (kind, interval) = assessment.worst_in(top_md_m, bottom_md_m);
    PlacementBuckling {
        placement_from_bit_m: mesh.hot_placement_m(),
        top_md_m,
        bottom_md_m,
        kind,
        interval,
    }
}
