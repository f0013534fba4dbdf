//! Moving the HOT to a distance D from the bit (MODEL.md Section 11).
//!
//! **Decision** (generalising Section 11): the HOT is taken out of the string, the remaining
//! string is cut at distance D from the bit, the HOT is put back in the cut, and adjacent
//! sections that are the same pipe are joined. On the reference well this is exactly the
//! Section 11 rule (lengthen the 135 m DP below the tool and take the difference from the
//! 1620 m DP above, which is the same pipe), and it also works for placements inside the
//! HWDP or anywhere else, with the bit depth unchanged.

use super::{Section, SectionKind};

/// Why the HOT cannot go where asked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlacementError {
    /// The string has no `hot` section, or more than one.
    #[error("the string must contain exactly one section of kind `hot`, found {0}")]
    HotCount(usize),
    /// D outside `[0, string length − HOT length]`.
    #[error("HOT placement {placement_m:.2} m from the bit is outside the string: the tool's lower end must be between 0 and {max_m:.2} m from the bit")]
    OutsideString {
        /// Requested distance from the bit to the HOT's lower end (m).
        placement_m: f64,
        /// Largest distance that keeps the tool inside the string (m).
        max_m: f64,
    },
}

/// Index of the single HOT section.
pub fn hot_index(sections: &[Section]) -> Result<usize, PlacementError> {
    let hots: Vec<usize> = sections
        .iter()
        .enumerate()
        .filter(|(_, s)| s.kind == SectionKind::Hot)
        .map(|(i, _)| i)
        .collect();
    match hots.as_slice() {
        [one] => Ok(*one),
        _ => Err(PlacementError::HotCount(hots.len())),
    }
}

/// Distance from the bit to the lower end of the HOT (m) for sections listed bit first.
pub fn hot_placement_m(sections: &[Section]) -> Result<f64, PlacementError> {
    let i = hot_index(sections)?;
    Ok(sections[..i].iter().map(|s| s.length_m).sum())
}

/// The sections (bit first) with the HOT's lower end at `placement_from_bit_m` from the bit.
pub fn place_hot(
    sections: &[Section],
    placement_from_bit_m: f64,
) -> Result<Vec<Section>, PlacementError> {
    let i = hot_index(sections)?;
    let hot = sections[i].clone();
    let rest: Vec<Section> = sections
        .iter()
        .enumerate()
        .filter(|&(j, _)| j != i)
        .map(|(_, s)| s.clone())
        .collect();
    let rest_length: f64 = rest.iter().map(|s| s.length_m).sum();
    if !(placement_from_bit_m >= 0.0 && placement_from_bit_m <= rest_length) {
        return Err(PlacementError::OutsideString {
            placement_m: placement_from_bit_m,
            max_m: rest_length,
        });
    }
    let mut placed = Vec::with_capacity(rest.len() + 2);
    let mut below = 0.0;
    let mut inserted = false;
    for section in rest {
        let top = below + section.length_m;
        if !inserted && placement_from_bit_m < top {
            let cut = placement_from_bit_m - below;
            if cut > 0.0 {
                placed.push(Section {
                    length_m: cut,
                    ..section.clone()
                });
            }
            placed.push(hot.clone());
            placed.push(Section {
                length_m: top - placement_from_bit_m,
                ..section
            });
            inserted = true;
        } else {
            placed.push(section);
        }
        below = top;
    }
    if !inserted {
        placed.push(hot);
    }
    Ok(join_same_pipe(placed))
}

/// Join adjacent sections that are the same pipe (keeps the lower one's name).
fn join_same_pipe(sections: Vec<Section>) -> Vec<Section> {
    let mut joined: Vec<Section> = Vec::with_capacity(sections.len());
    for section in sections {
        match joined.last_mut() {
            Some(last) if last.same_pipe_as(&section) && section.kind != SectionKind::Hot => {
                last.length_m += section.length_m
            }
            _ => joined.push(section),
        }
    }
    joined
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pipe(name: &str, kind: SectionKind, length_m: f64, od: f64, id: f64, mlin: f64) -> Section {
        Section {
            name: name.into(),
            kind,
            length_m,
            outer_diameter_m: od,
            inner_diameter_m: id,
            linear_mass_kg_per_m: mlin,
            youngs_modulus_pa: 206e9,
            steel_density_kg_per_m3: 7850.0,
            joint_length_m: None,
            tool_joint_od_m: None,
        }
    }

    fn reference() -> Vec<Section> {
        vec![
            pipe("hwdp", SectionKind::Hwdp, 71.3, 0.1016, 0.0651, 44.5),
            pipe("dp below", SectionKind::Dp, 135.0, 0.1016, 0.0848, 23.4),
            pipe("hot", SectionKind::Hot, 4.0, 0.1207, 0.0508, 70.0),
            pipe("dp", SectionKind::Dp, 1620.0, 0.1016, 0.0848, 23.4),
            pipe("hwdp", SectionKind::Hwdp, 108.0, 0.1016, 0.0651, 44.5),
        ]
    }

    #[test]
    fn section_11_rule_moves_the_difference_between_the_two_dp_sections() {
        let moved = place_hot(&reference(), 400.0).unwrap();
        let lengths: Vec<f64> = moved.iter().map(|s| s.length_m).collect();
        assert_eq!(moved.len(), 5);
        assert!((lengths[1] - (135.0 + 400.0 - 206.3)).abs() < 1e-9);
        assert!((lengths[3] - (1620.0 - (400.0 - 206.3))).abs() < 1e-9);
        assert!((hot_placement_m(&moved).unwrap() - 400.0).abs() < 1e-9);
        let total: f64 = lengths.iter().sum();
        assert!((total - 1938.3).abs() < 1e-9);
    }

    #[test]
    fn placement_inside_hwdp_and_outside_string() {
        let moved = place_hot(&reference(), 30.0).unwrap();
        assert_eq!(moved[1].kind, SectionKind::Hot);
        assert!((moved[0].length_m - 30.0).abs() < 1e-12);
        assert!(matches!(
            place_hot(&reference(), -1.0),
            Err(PlacementError::OutsideString { .. })
        ));
        assert!(matches!(
            place_hot(&reference(), 5000.0),
            Err(PlacementError::OutsideString { .. })
        ));
    }
}
