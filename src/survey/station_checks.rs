//! Station checks shared by [`super::Survey::new`] and the CSV reader (MODEL.md Section 2), so
//! a file error names its line and a code error names its station index, from the same rules.

use super::error::{Location, SurveyError};
use super::min_curvature::{dogleg_angle_rad, normalise_azimuth};
use super::station::Station;
use std::f64::consts::PI;

/// Inclinations this far outside 0..=π (rad) are taken as rounding and clamped.
const INCLINATION_SLACK_RAD: f64 = 1e-12;

/// Doglegs closer than this to π (rad) are a reversal: the arc's plane is undefined.
pub(crate) const REVERSAL_MARGIN_RAD: f64 = 1e-6;

/// Column names to quote in errors, when the stations come from a file.
#[derive(Clone, Copy)]
pub(crate) struct ColumnNames<'a> {
    pub md: &'a str,
    pub inclination: &'a str,
    pub azimuth: &'a str,
}

/// Check one station against the rules of [`super::Survey::new`] and return it with the
/// inclination clamped to 0..=π and the azimuth wrapped to [0, 2π). `at` names the source
/// (and line, for a file); `index` is the 0-based station index.
pub(crate) fn check_station(
    index: usize,
    station: &Station,
    previous: Option<&Station>,
    at: &Location,
    columns: Option<ColumnNames<'_>>,
) -> Result<Station, SurveyError> {
    let here = |column: Option<&str>| {
        let loc = at.clone().with_station(index);
        Box::new(match column {
            Some(c) => loc.with_column(c),
            None => loc,
        })
    };
    let fields = [
        ("measured depth", station.md_m, columns.map(|c| c.md)),
        (
            "inclination",
            station.inclination_rad,
            columns.map(|c| c.inclination),
        ),
        ("azimuth", station.azimuth_rad, columns.map(|c| c.azimuth)),
    ];
    for (quantity, value, column) in fields {
        if !value.is_finite() {
            return Err(SurveyError::NonFinite {
                at: here(column),
                quantity,
                value,
            });
        }
    }
    let md_column = columns.map(|c| c.md);
    if station.md_m < 0.0 {
        return Err(SurveyError::NegativeMd {
            at: here(md_column),
            md_m: station.md_m,
        });
    }
    if let Some(prev) = previous {
        if station.md_m <= prev.md_m {
            return Err(SurveyError::MdNotIncreasing {
                at: here(md_column),
                station: index,
                previous_md_m: prev.md_m,
                md_m: station.md_m,
            });
        }
    }
    let inc = station.inclination_rad;
    if !(-INCLINATION_SLACK_RAD..=PI + INCLINATION_SLACK_RAD).contains(&inc) {
        return Err(SurveyError::InclinationOutOfRange {
            at: here(columns.map(|c| c.inclination)),
            inclination_deg: inc.to_degrees(),
        });
    }
    let checked = Station {
        md_m: station.md_m,
        inclination_rad: inc.clamp(0.0, PI),
        azimuth_rad: normalise_azimuth(station.azimuth_rad),
    };
    if let Some(prev) = previous {
        let dogleg = dogleg_angle_rad(prev, &checked);
        if dogleg > PI - REVERSAL_MARGIN_RAD {
            return Err(SurveyError::Reversal {
                at: here(None),
                station: index,
                dogleg_deg: dogleg.to_degrees(),
            });
        }
    }
    Ok(checked)
}
