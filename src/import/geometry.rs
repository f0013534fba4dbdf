//! The survey and the casing programme of an imported scenario: `[survey]` from the
//! trajectory's stations, `[wellbore]` and its `[[wellbore.casing]]` from the wbGeometry.

use crate::scenario::defaults::{default_of, IMPORTED_FRICTION_FACTOR};
use crate::scenario::writer::{
    compact, fixed, list, quantity, rows, text, ScenarioWriter, WriteError,
};
use crate::witsml::{Trajectory, WbGeometry};

/// Both wellbore friction factors of an imported scenario, to calibrate.
const FRICTION_FACTOR: f64 = default_of(IMPORTED_FRICTION_FACTOR);

/// One inch (m), for the casing's name in inches.
const INCH_M: f64 = 0.0254;

/// `[survey]`: the stations [MD m, inclination deg, azimuth deg].
pub(super) fn write_survey(writer: &mut ScenarioWriter, trajectory: &Trajectory) {
    let stations = trajectory.stations.iter().map(|s| {
        list([
            fixed(s.md_m, 4),
            fixed(s.incl_rad.to_degrees(), 6),
            fixed(s.azi_rad.to_degrees(), 6),
        ])
    });
    writer.table("survey").key_below(
        "[MD m, inclination deg, azimuth deg] from the trajectory",
        "stations",
        rows(stations),
    );
}

/// The open-hole diameter (m): the open-hole section's ID, else the deepest casing's ID with
/// a note saying so; `None` for a wbGeometry without sections.
pub(super) fn open_hole_m(geometry: &WbGeometry) -> Option<(f64, Option<String>)> {
    let open = geometry.sections.iter().find(|s| !s.is_cased());
    let deepest_cased = geometry.sections.iter().rfind(|s| s.is_cased());
    match (open, deepest_cased) {
        (Some(o), _) => Some((o.id_m, None)),
        (None, Some(c)) => Some((c.id_m, Some(format!("open hole: the wbGeometry has no open-hole section; its diameter is set to the deepest casing ID {:.4} m", c.id_m)))),
        (None, None) => None,
    }
}

/// `[wellbore]` (the open hole, the friction factors to calibrate) and one
/// `[[wellbore.casing]]` per cased section (riser, casing, liner), in the wbGeometry's order.
pub(super) fn write_wellbore(
    writer: &mut ScenarioWriter,
    geometry: &WbGeometry,
    open_hole_m: f64,
) -> Result<(), WriteError> {
    // The two notes start in one column, as a person would write them.
    let note_column = 35;
    writer
        .table("wellbore")
        .key("open_hole_diameter", quantity(open_hole_m, 6, "m"))
        .key_noted(
            "friction_factor_cased",
            compact(FRICTION_FACTOR),
            "to calibrate",
            note_column,
        )
        .key_noted(
            "friction_factor_open_hole",
            compact(FRICTION_FACTOR),
            "to calibrate",
            note_column,
        );
    for c in geometry.sections.iter().filter(|s| s.is_cased()) {
        let od_in = c.od_m.unwrap_or(c.id_m) / INCH_M;
        writer
            .array_table("wellbore", "casing")?
            .key(
                "name",
                text(&format!("{} {od_in:.3} in", c.type_hole_casing)),
            )
            .key("top_md", quantity(c.md_top_m, 3, "m"))
            .key("shoe_md", quantity(c.md_bottom_m, 3, "m"))
            .key("id", quantity(c.id_m, 6, "m"));
    }
    Ok(())
}
