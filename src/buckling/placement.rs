//! Whether each HOT sits in a buckled interval: one check per tool of a recommendation, on
//! the assessment of that recommendation's own mesh (issue 30: every tool, not tool 1 only).

use super::assessment::{Assessment, BucklingInterval, BucklingKind};
use crate::string::Mesh;

/// Whether one HOT of a placement sits in a buckled interval.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PlacementBuckling {
    /// Which tool: 1 is the one nearest the bit.
    pub tool: usize,
    /// Distance from the bit to the tool's lower end (m).
    pub placement_from_bit_m: f64,
    /// The tool's upper end (m MD).
    pub top_md_m: f64,
    /// The tool's lower end (m MD).
    pub bottom_md_m: f64,
    /// Worst buckling state over the tool.
    pub kind: BucklingKind,
    /// The buckled interval it sits in, if any.
    pub interval: Option<BucklingInterval>,
}

impl PlacementBuckling {
    /// One line for the tool called `name` (`HOT` alone, `tool 2` with several), e.g. "HOT at
    /// 400 m from the bit (3374–3378 m MD) sits in sinusoidal buckling 3100–3500 m MD" or
    /// "... is not in a buckled interval".
    pub fn describe(&self, name: &str) -> String {
        let head = format!(
            "{name} at {:.0} m from the bit ({:.0}–{:.0} m MD)",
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

/// Check every HOT of `mesh` against `assessment` (which must be of the same mesh: the HOTs'
/// placement changes the string, so assess each recommendation's own mesh), bit first.
pub fn hot_placement_buckling(assessment: &Assessment, mesh: &Mesh) -> Vec<PlacementBuckling> {
    let md = |node: usize| mesh.node_md_m.get(node).copied().unwrap_or(f64::NAN);
    mesh.hot_nodes()
        .into_iter()
        .enumerate()
        .map(|(i, (upper, lower))| {
            let (top_md_m, bottom_md_m) = (md(upper), md(lower));
            let (kind, interval) = assessment.worst_in(top_md_m, bottom_md_m);
            PlacementBuckling {
                tool: i + 1,
                placement_from_bit_m: mesh.bit_md_m() - bottom_md_m,
                top_md_m,
                bottom_md_m,
                kind,
                interval,
            }
        })
        .collect()
}
