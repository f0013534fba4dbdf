//! The imported well checked against physical sense and across its objects before a scenario
//! is written from it (issue 23): the casing programme within the trajectory and in order,
//! each string able to pass the one above it, and the string inside the hole. A breach is an
//! error at the element (file, line, element, its number and uid); a benign one is a note
//! for the scenario's header, saying what the scenario does instead.

use super::error::WitsmlError;
use super::geometry::{GeometrySection, WbGeometry};
use super::trajectory::Trajectory;
use super::tubular::Tubular;

/// Depths and diameters closer than this (m) are equal (rounding in unit conversions).
const TOLERANCE_M: f64 = 1e-6;

/// Checks `geometry` and `tubular` against `trajectory` and each other; the notes on benign
/// departures.
pub fn check_well(
    trajectory: &Trajectory,
    geometry: &WbGeometry,
    tubular: &Tubular,
) -> Result<Vec<String>, WitsmlError> {
    let td_m = trajectory.stations.last().map_or(0.0, |s| s.md_m);
    // Cased strings from the outermost (shallowest shoe) in: each runs through the one before.
    let mut cased: Vec<&GeometrySection> =
        geometry.sections.iter().filter(|s| s.is_cased()).collect();
    cased.sort_by(|a, b| a.md_bottom_m.total_cmp(&b.md_bottom_m));
    check_sections_within_td(trajectory, geometry, td_m)?;
    let mut notes = check_casing_nesting(&cased)?;
    notes.extend(check_open_hole(geometry, &cased)?);
    check_string(trajectory, geometry, tubular, td_m)?;
    Ok(notes)
}

/// "the trajectory's deepest station (file, place of uid)", for messages about TD.
fn deepest_station(trajectory: &Trajectory) -> String {
    match trajectory.stations.last() {
        Some(s) => format!(
            "the trajectory's deepest station ({}, {} of {})",
            s.place.file,
            s.place.describe(),
            trajectory.source.uid
        ),
        None => "the trajectory".into(),
    }
}

/// Every section of `geometry` starts at or below the MD origin and above TD `td_m` (m MD),
/// and no casing shoe lies below TD.
fn check_sections_within_td(
    trajectory: &Trajectory,
    geometry: &WbGeometry,
    td_m: f64,
) -> Result<(), WitsmlError> {
    for s in &geometry.sections {
        if s.md_top_m < 0.0 {
            return Err(s.place.err(format!(
                "mdTop {} m is above the MD origin; expected 0 m or deeper",
                s.md_top_m
            )));
        }
        if s.md_top_m >= td_m - TOLERANCE_M {
            return Err(s.place.err(format!(
                "the {} starts at mdTop {:.2} m, at or below TD {td_m:.2} m, {}",
                s.type_hole_casing,
                s.md_top_m,
                deepest_station(trajectory)
            )));
        }
        if s.is_cased() && s.md_bottom_m > td_m + TOLERANCE_M {
            return Err(s.place.err(format!(
                "the {} shoe (mdBottom {:.2} m) lies below TD {td_m:.2} m, {}: casing over the open hole",
                s.type_hole_casing,
                s.md_bottom_m,
                deepest_station(trajectory)
            )));
        }
    }
    Ok(())
}

/// Each casing of `cased` (outermost first) passes the one above it: an OD not below the
/// outer ID is an error where they overlap, a note where they only meet.
fn check_casing_nesting(cased: &[&GeometrySection]) -> Result<Vec<String>, WitsmlError> {
    let mut notes = Vec::new();
    for pair in cased.windows(2) {
        let (outer, inner) = (pair[0], pair[1]);
        let inner_od_m = inner.od_m.unwrap_or(inner.id_m);
        if inner_od_m < outer.id_m - TOLERANCE_M {
            continue;
        }
        let clash = format!(
            "its OD {:.4} m is not below the ID {:.4} m of the {} above it, {}",
            inner_od_m,
            outer.id_m,
            outer.type_hole_casing,
            outer.place.describe()
        );
        if inner.md_top_m < outer.md_bottom_m - TOLERANCE_M {
            return Err(inner.place.err(format!(
                "{clash}, which it overlaps from {:.2} to {:.2} m: the string cannot run inside it",
                inner.md_top_m, outer.md_bottom_m
            )));
        }
        notes.push(format!(
            "casing: {} of {}: {clash}; the sections only meet at {:.2} m, so they are kept as given (the model sees the ID at each depth)",
            inner.place.describe(),
            inner.place.file,
            inner.md_top_m
        ));
    }
    Ok(notes)
}

/// The open hole of `geometry` ends below the deepest shoe of `cased` (an error otherwise);
/// notes for an open hole wider than the casing above it and for several open-hole sections.
fn check_open_hole(
    geometry: &WbGeometry,
    cased: &[&GeometrySection],
) -> Result<Vec<String>, WitsmlError> {
    let mut notes = Vec::new();
    let open: Vec<&GeometrySection> = geometry.sections.iter().filter(|s| !s.is_cased()).collect();
    if let (Some(o), Some(shoe)) = (open.first(), cased.last()) {
        if o.md_bottom_m <= shoe.md_bottom_m + TOLERANCE_M {
            return Err(o.place.err(format!(
                "the open hole ends at {:.2} m, not below the deepest shoe at {:.2} m of {}: sections out of order",
                o.md_bottom_m,
                shoe.md_bottom_m,
                shoe.place.describe()
            )));
        }
        if o.id_m > shoe.id_m + TOLERANCE_M {
            notes.push(format!(
                "open hole: {} of {} is {:.4} m across, wider than the ID {:.4} m of the casing above it (an under-reamed hole?); kept as given",
                o.place.describe(),
                o.place.file,
                o.id_m,
                shoe.id_m
            ));
        }
    }
    if open.len() > 1 {
        notes.push(format!(
            "open hole: {} open-hole sections in the wbGeometry; the scenario has one open-hole diameter, {:.4} m of the shallowest, {}",
            open.len(),
            open[0].id_m,
            open[0].place.describe()
        ));
    }
    Ok(notes)
}

/// The string with its bit at its own length: no deeper than TD, and every component's OD
/// within the ID of each section it lies in.
fn check_string(
    trajectory: &Trajectory,
    geometry: &WbGeometry,
    tubular: &Tubular,
    td_m: f64,
) -> Result<(), WitsmlError> {
    let length_m = tubular.length_m();
    if length_m > td_m + TOLERANCE_M {
        return Err(WitsmlError::File {
            file: tubular.source.file.clone(),
            message: format!(
                "tubular uid {} is {length_m:.2} m long, deeper than TD {td_m:.2} m of trajectory uid {} ({}): the bit would be below the well",
                tubular.source.uid, trajectory.source.uid, trajectory.source.file
            ),
        });
    }
    // The bit end is at the string's length; component k spans up from the sum below it.
    let mut bottom_m = length_m;
    for c in &tubular.components {
        let top_m = bottom_m - c.len_m;
        let tight = geometry.sections.iter().find(|s| {
            s.md_top_m < bottom_m - TOLERANCE_M
                && s.md_bottom_m > top_m + TOLERANCE_M
                && c.od_m > s.id_m + TOLERANCE_M
        });
        if let Some(s) = tight {
            return Err(c.place.err(format!(
                "{} (sequence {}) from {top_m:.2} to {bottom_m:.2} m MD with the bit at {length_m:.2} m: its od {:.4} m is wider than the ID {:.4} m of the {} there, {} of {}",
                c.kind,
                c.sequence,
                c.od_m,
                s.id_m,
                s.type_hole_casing,
                s.place.describe(),
                s.place.file
            )));
        }
        bottom_m = top_m;
    }
    Ok(())
}
