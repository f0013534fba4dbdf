//! The drillstring: sections listed from the bit upward (MODEL.md Section 2), the HOT
//! placement rule (Section 11) and the discretisation into a lumped axial mesh (Section 3).

mod arc_pieces;
mod mesh;
mod path_geometry;
mod placement;
mod section;

pub use arc_pieces::ArcPiece;
pub use mesh::{Mesh, MeshError};
pub(crate) use path_geometry::{dot, node_max, scale, sub, window_curvature_per_m};
pub use path_geometry::{wrap_angle_rad, ElementTurn, PathGeometry, Vec3};
pub use placement::{
    hot_index, hot_indices, hot_placement_m, hot_placements_m, place_hot, place_hots,
    PlacementError, MAX_TOOLS,
};
pub use section::{Section, SectionKind};

/// Standard acceleration of gravity (m/s²), MODEL.md Sections 4 and 7.
pub const GRAVITY_M_PER_S2: f64 = 9.80665;
