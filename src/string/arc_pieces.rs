//! The arc pieces of an element that spans survey stations (MODEL.md Section 4; issue 18
//! item 4). Between two stations the hole is one circular arc, so the angle between an
//! element's end tangents is its dogleg exactly while it lies in one interval, and also when
//! it spans stations whose arcs turn in one plane and one sense (a planar well). Where the turn
//! changes plane or sense at a station inside the element, the end tangents under-count the
//! dogleg (a build then a turn: about √(β1² + β2²) instead of β1 + β2). Where only the
//! curvature's size changes (a hold then a build), the dogleg is exact but the contact force
//! `T·κ + w·g⊥` may flip to the other side of the hole at the station, and one element's
//! `|Σ|` then under-counts `Σ|·|`. In both cases the soft-string balance sums the element over
//! its pieces between the stations.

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

/// The pieces of each element, bottom first, for the elements that span a station where the
/// hole's curvature changes: its plane or sense (the sum of the pieces' doglegs above the
/// end-to-end angle by more than round-off) or its size (the dogleg severities of the two
/// survey intervals meeting there differ by more than 1e-3 relative); empty for every other
/// element, whose balance stays the one-piece form. `node_direction_rad[j]` is (inclination,
/// azimuth) at node j.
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
            let count = stations[from..]
                .iter()
                .take_while(|s| s.md_m < bottom - 1e-9)
                .count();
            if count == 0 {
                return Vec::new();
            }
            let mut points = vec![at(top, node_direction_rad[e])];
            points.extend_from_slice(&stations[from..from + count]);
            points.push(at(bottom, node_direction_rad[e + 1]));
            let pieces_dogleg: f64 = points
                .windows(2)
                .map(|p| dogleg_angle_rad(&p[0], &p[1]))
                .sum();
            let ends_dogleg = dogleg_angle_rad(&points[0], &points[points.len() - 1]);
            let turns = pieces_dogleg > ends_dogleg * (1.0 + 1e-9) + 1e-12;
            if !turns && !(from..from + count).any(|k| severity_changes_at(stations, k)) {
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

/// Whether the dogleg severity (rad/m) of the survey intervals before and after station `k`
/// differs by more than 1e-3 relative (station round-off of a constant rate stays far below;
/// a station at either end of the survey: no).
fn severity_changes_at(stations: &[Station], k: usize) -> bool {
    if k == 0 || k + 1 >= stations.len() {
        return false;
    }
    let severity = |a: &Station, b: &Station| dogleg_angle_rad(a, b) / (b.md_m - a.md_m);
    let before = severity(&stations[k - 1], &stations[k]);
    let after = severity(&stations[k], &stations[k + 1]);
    (before - after).abs() > 1e-3 * before.max(after) + 1e-12
}
