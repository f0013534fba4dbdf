//! Moving the HOT, or each of several HOTs, to a distance D from the bit (MODEL.md Sections
//! 11 and 15).
//!
//! **Decision** (generalising Section 11): the HOT is taken out of the string, the remaining
//! string is cut at distance D from the bit, the HOT is put back in the cut, and adjacent
//! sections that are the same pipe are joined. On the reference well this is exactly the
//! Section 11 rule (lengthen the 135 m DP below the tool and take the difference from the
//! 1620 m DP above, which is the same pipe), and it also works for placements inside the
//! HWDP or anywhere else, with the bit depth unchanged.

use super::{Section, SectionKind};

/// Most HOTs one string may carry (MODEL.md Section 15, v5).
pub const MAX_TOOLS: usize = 3;

/// Why the HOT cannot go where asked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlacementError {
    /// The string has no `hot` section, or more than [`MAX_TOOLS`].
    #[error("the string must contain one to {max} sections of kind `hot`, found {found}", max = MAX_TOOLS)]
    HotCount {
        /// HOT sections found.
        found: usize,
    },
    /// A one-tool operation on a string with several HOTs.
    #[error("this needs a string with exactly one HOT, it has {0}")]
    NotSingle(usize),
    /// Placements given for a different number of tools than the string has.
    #[error(
        "{given} placements given for {tools} HOT sections: give one placement per tool, bit first"
    )]
    PlacementCount {
        /// Placements given.
        given: usize,
        /// HOT sections in the string.
        tools: usize,
    },
    /// D outside `[0, string length − HOT lengths]`.
    #[error("HOT placement {placement_m:.2} m from the bit is outside the string: the tool's lower end must be between 0 and {max_m:.2} m from the bit")]
    OutsideString {
        /// Requested distance from the bit to the HOT's lower end (m).
        placement_m: f64,
        /// Largest distance that keeps the tool inside the string (m).
        max_m: f64,
    },
    /// Tool i+1 starts below the top of tool i (placements bit first).
    #[error("HOT {upper} at {upper_m:.2} m from the bit overlaps HOT {lower} ({lower_m:.2} m to {lower_top_m:.2} m): list the tools bit first, each lower end above the tool below")]
    Overlap {
        /// 1-based number of the lower tool.
        lower: usize,
        /// Its lower end (m from the bit).
        lower_m: f64,
        /// Its upper end (m from the bit).
        lower_top_m: f64,
        /// 1-based number of the upper tool.
        upper: usize,
        /// Its lower end (m from the bit).
        upper_m: f64,
    },
}

/// Indices of the HOT sections, bit first (one to [`MAX_TOOLS`]).
pub fn hot_indices(sections: &[Section]) -> Result<Vec<usize>, PlacementError> {
    let hots: Vec<usize> = sections
        .iter()
        .enumerate()
        .filter(|(_, s)| s.kind == SectionKind::Hot)
        .map(|(i, _)| i)
        .collect();
    if hots.is_empty() || hots.len() > MAX_TOOLS {
        return Err(PlacementError::HotCount { found: hots.len() });
    }
    Ok(hots)
}

/// Index of the single HOT section.
pub fn hot_index(sections: &[Section]) -> Result<usize, PlacementError> {
    match hot_indices(sections)?.as_slice() {
        [one] => Ok(*one),
        many => Err(PlacementError::NotSingle(many.len())),
    }
}

/// Distance from the bit to the lower end of each HOT (m), bit first, for sections listed
/// bit first.
pub fn hot_placements_m(sections: &[Section]) -> Result<Vec<f64>, PlacementError> {
    Ok(hot_indices(sections)?
        .into_iter()
        .map(|i| sections[..i].iter().map(|s| s.length_m).sum())
        .collect())
}

/// Distance from the bit to the lower end of the HOT nearest the bit (m).
pub fn hot_placement_m(sections: &[Section]) -> Result<f64, PlacementError> {
    Ok(hot_placements_m(sections)?[0])
}

/// The sections (bit first) with the single HOT's lower end at `placement_from_bit_m`.
pub fn place_hot(
    sections: &[Section],
    placement_from_bit_m: f64,
) -> Result<Vec<Section>, PlacementError> {
    hot_index(sections)?;
    place_hots(sections, &[placement_from_bit_m])
}

/// The sections (bit first) with HOT i's lower end at `placements_from_bit_m[i]` from the bit
/// (tools bit first, MODEL.md Section 15). Every HOT is taken out, the rest of the string is
/// cut at each tool's depth and the tool put back there (the Section 11 rule, once per tool);
/// tool i+1's lower end must lie at or above tool i's top.
pub fn place_hots(
    sections: &[Section],
    placements_from_bit_m: &[f64],
) -> Result<Vec<Section>, PlacementError> {
    let indices = hot_indices(sections)?;
    if placements_from_bit_m.len() != indices.len() {
        return Err(PlacementError::PlacementCount {
            given: placements_from_bit_m.len(),
            tools: indices.len(),
        });
    }
    let hots: Vec<Section> = indices.iter().map(|&i| sections[i].clone()).collect();
    let rest: Vec<Section> = sections
        .iter()
        .filter(|s| s.kind != SectionKind::Hot)
        .cloned()
        .collect();
    let rest_length: f64 = rest.iter().map(|s| s.length_m).sum();
    // Cut depths in the string without its tools: tool i's D less the tools below it.
    let mut cuts = Vec::with_capacity(hots.len());
    let mut tools_below_m = 0.0;
    for (i, (&d, hot)) in placements_from_bit_m.iter().zip(&hots).enumerate() {
        let cut = d - tools_below_m;
        if !(cut >= 0.0 && cut <= rest_length) {
            return Err(PlacementError::OutsideString {
                placement_m: d,
                max_m: rest_length + tools_below_m,
            });
        }
        if i > 0 && cut < cuts[i - 1] - 1e-9 {
            let lower_m = placements_from_bit_m[i - 1];
            return Err(PlacementError::Overlap {
                lower: i,
                lower_m,
                lower_top_m: lower_m + hots[i - 1].length_m,
                upper: i + 1,
                upper_m: d,
            });
        }
        cuts.push(cut.max(cuts.last().copied().unwrap_or(0.0)));
        tools_below_m += hot.length_m;
    }
    let mut placed = Vec::with_capacity(rest.len() + 2 * hots.len());
    let mut below = 0.0;
    let mut next = 0;
    for section in rest {
        let top = below + section.length_m;
        let mut from = below;
        while next < hots.len() && cuts[next] < top {
            if cuts[next] > from {
                placed.push(Section {
                    length_m: cuts[next] - from,
                    ..section.clone()
                });
                from = cuts[next];
            }
            placed.push(hots[next].clone());
            next += 1;
        }
        // A section no tool cuts keeps its exact length.
        if from == below {
            placed.push(section);
        } else {
            placed.push(Section {
                length_m: top - from,
                ..section
            });
        }
        below = top;
    }
    placed.extend(hots[next..].iter().cloned());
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
    fn two_tools_each_cut_into_the_string_and_overlap_is_refused() {
        let mut sections = reference();
        sections.insert(
            0,
            pipe("hot 1", SectionKind::Hot, 4.0, 0.1207, 0.0508, 70.0),
        );
        let moved = place_hots(&sections, &[100.0, 400.0]).unwrap();
        let at = hot_placements_m(&moved).unwrap();
        assert!(
            (at[0] - 100.0).abs() < 1e-9 && (at[1] - 400.0).abs() < 1e-9,
            "{at:?}"
        );
        let total: f64 = moved.iter().map(|s| s.length_m).sum();
        assert!((total - 1942.3).abs() < 1e-9);
        assert!(matches!(
            place_hots(&sections, &[100.0, 102.0]),
            Err(PlacementError::Overlap {
                lower: 1,
                upper: 2,
                ..
            })
        ));
        // Touching tools (the upper's lower end at the lower's top) are allowed.
        assert!(place_hots(&sections, &[100.0, 104.0]).is_ok());
        assert!(matches!(
            place_hots(&sections, &[100.0]),
            Err(PlacementError::PlacementCount { given: 1, tools: 2 })
        ));
        assert!(matches!(
            place_hot(&sections, 100.0),
            Err(PlacementError::NotSingle(2))
        ));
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
