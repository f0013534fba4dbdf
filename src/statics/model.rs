//! Which static model solves a mesh (MODEL.md Sections 4 and 4.2): the soft string, or the
//! stiff string when the mesh carries the hole's path ([`Mesh::stiff_path`]). Every static
//! operation, the normal forces fed to the dynamics, buckling and the section plan go through
//! [`solve`], so the choice made when the mesh is built reaches all of them.

use super::soft_string::solve_with_turns;
use super::stiff_string::solve_stiff;
use super::{ContactAddition, StaticState, TripMode};
use crate::string::Mesh;

/// The scenario's `statics.model` (MODEL.md Section 4.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum StaticsModel {
    /// The soft string, a cable on the hole's path (Section 4, the default).
    #[default]
    Soft,
    /// The stiff string with each element's bending stiffness (Section 4.2).
    Stiff,
}

impl StaticsModel {
    /// The words and models of `statics.model` and `--statics`.
    pub const CHOICES: [(&'static str, StaticsModel); 2] =
        [("soft", StaticsModel::Soft), ("stiff", StaticsModel::Stiff)];

    /// True for the soft string (the default).
    pub fn is_soft(&self) -> bool {
        *self == StaticsModel::Soft
    }

    /// The model's word.
    pub fn name(self) -> &'static str {
        match self {
            StaticsModel::Soft => "soft",
            StaticsModel::Stiff => "stiff",
        }
    }
}

/// Solve the static state of `mode` on `mesh` with friction `element_mu[e]` (and, with
/// `contact`, the extra normal force): the stiff string when the mesh carries a path, else
/// the soft string (MODEL.md Sections 4, 4.2).
pub fn solve(
    mesh: &Mesh,
    element_mu: &[f64],
    mode: TripMode,
    contact: Option<&dyn ContactAddition>,
) -> StaticState {
    match &mesh.stiff_path {
        Some(path) => solve_stiff(mesh, path, element_mu, mode, contact).state,
        None => solve_with_turns(mesh, element_mu, mode, contact, |e| {
            crate::string::ElementTurn::of(mesh, e)
        }),
    }
}
