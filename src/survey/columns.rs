//! Survey CSV columns, given to the one table reader ([`crate::table`]) as data (MODEL.md
//! Sections 1–2): aliases of MD, inclination and azimuth, their kinds in the unit catalogue
//! (MD a length, default the caller's unit; angles default degrees).

use super::units::LengthUnit;
use crate::table::ColumnSpec;
use crate::units::QuantityKind;

/// Accepted names of each column, for a missing-column message (same order as [`specs`]).
pub(crate) const ACCEPTED: [(&str, &str); 3] = [
    (
        "measured depth",
        "`md`, `md_m`, `md_ft`, `measured_depth`, `depth`, `dmea`, `MD (m)`, `MD (ft)`",
    ),
    (
        "inclination",
        "`inc`, `inc_deg`, `inc_rad`, `incl`, `inclination`, `Inclination (deg)`",
    ),
    (
        "azimuth",
        "`azi`, `azi_deg`, `azi_rad`, `az`, `azim`, `azimuth`",
    ),
];

/// The three columns of a survey file, values in m and rad; an MD without a unit is in
/// `default_md_unit`.
pub(crate) fn specs(default_md_unit: LengthUnit) -> [ColumnSpec; 3] {
    let angle = |name: &'static str, aliases: &'static [&'static str]| ColumnSpec {
        name,
        aliases,
        kind: Some(QuantityKind::Angle),
        unit: None,
        default_unit: Some("deg"),
    };
    [
        ColumnSpec {
            name: ACCEPTED[0].0,
            aliases: &["md", "measured_depth", "depth", "dmea"],
            kind: Some(QuantityKind::Length),
            unit: None,
            default_unit: Some(default_md_unit.symbol()),
        },
        angle(ACCEPTED[1].0, &["inc", "incl", "inclination"]),
        angle(ACCEPTED[2].0, &["azi", "az", "azim", "azimuth"]),
    ]
}
