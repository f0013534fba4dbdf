//! The arc pieces of an element that spans survey stations (MODEL.md Section 4; issue 18
//! item 4). Between two stations the hole is one circular arc, so the angle between an
//! element's end tangents is its dogleg exactly while it lies in one interval, and also when
//! it spans stations whose arcs turn in one plane and one sense (a planar well). Where the turn
//! changes plane or sense at a station inside the element, the end tangents under-count the
//! dogleg (a build then a turn: about √(β1² + β2²) instead of β1 + β2); the soft-string balance
//! then sums the element over its pieces between the stations.

use crate::survey::{dogleg_angle_rad, Station, Survey};

/// One piece of an element between survey stations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcPiece {
    /// Share of the element's length (0 to 1).
    pub length_fraction: f64,
    /// Inclination at the piece's upper and lower end (rad).
    pub inclination_rad: [f64; 2],
    /// Azimuth at the piece's upper and lower end (rad).
    pub azimuth_rad: [f64; 2],
}

/// The pieces of each element, bottom first, for the elements whose end tangents under-count
/// their dogleg (the sum of the pieces' doglegs above the end-to-end angle by more than
/// round-off); empty for every other element, whose balance stays the one-piece form.
/// `node_direction_rad[j]` is (inclination, azimuth) at node j.
pub(crate) fn element_arc_pieces(
    survey: &Survey,
    node_md_m: &[f64],
    node_direction_rad: &[(f64, f64)],
) -> Vec<Vec<ArcPiece>> {
    let stations = survey.stations();
    let at = |md_m: f64, (inclination_rad, azimuth_rad): (f64, f64)| Station {
        md_m,
        inclination_rad,
        azimuth_rad,
    };
    (0..node_md_m.len().saturating_sub(1))
        .map(|e| {
            let (top, bottom) = (node_md_m[e], node_md_m[e + 1]);
            let from = stations.partition_point(|s| s.md_m <= top + 1e-9);
            let inside = stations[from..]
                .iter()
                .take_while(|s| s.md_m < bottom - 1e-9);
            let mut points = vec![at(top, node_direction_rad[e])];
            points.extend(inside.copied());
            points.push(at(bottom, node_direction_rad[e + 1]));
            if points.len() == 2 {
                return Vec::new();
            }
            let pieces_dogleg: f64 = points
                .windows(2)
                .map(|p| dogleg_angle_rad(&p[0], &p[1]))
                .sum();
            let ends_dogleg = dogleg_angle_rad(&points[0], &points[points.len() - 1]);
            if pieces_dogleg <= ends_dogleg * (1.0 + 1e-9) + 1e-12 {
                return Vec::new();
            }
            let length = bottom - top;
            points
                .windows(2)
                .rev()
                .map(|p| ArcPiece {
                    length_fraction: (p[1].md_m - p[0].md_m) / length,
                    inclination_rad: [p[0].inclination_rad, p[1].inclination_rad],
                    azimuth_rad: [p[0].azimuth_rad, p[1].azimuth_rad],
                })
                .collect()
        })
        .collect()
}
