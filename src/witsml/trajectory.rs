//! `trajectory` objects: survey stations (MD, inclination, azimuth) with the file's own TVD
//! and north/east displacements, SI.

use super::error::WitsmlError;
use super::source::{ItemPlace, ObjectSource};
use super::uom::UomQuantity;
use super::xml::Ctx;
use crate::survey::{check_station, Location, Station, SurveyError};
use roxmltree::Node;

/// One `trajectoryStation` (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryStation {
    /// Measured depth (m).
    pub md_m: f64,
    /// Inclination (rad).
    pub incl_rad: f64,
    /// Azimuth (rad), the file's `aziRef`.
    pub azi_rad: f64,
    /// True vertical depth as written in the file (m), if any.
    pub tvd_m: Option<f64>,
    /// North displacement as written in the file (m), if any.
    pub disp_ns_m: Option<f64>,
    /// East displacement as written in the file (m), if any.
    pub disp_ew_m: Option<f64>,
    /// Where the station is in its file.
    pub place: ItemPlace,
}

/// A `trajectory` object: stations in increasing MD.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// The file it came from and its `uid`.
    pub source: ObjectSource,
    /// `<name>`.
    pub name: String,
    /// `<aziRef>` (e.g. "true north"), if given.
    pub azi_ref: Option<String>,
    /// Stations, sorted by MD.
    pub stations: Vec<TrajectoryStation>,
}

/// Reads the `trajectory` object `node`: at least two stations with MD, incl and azi, sorted
/// by MD and checked by the survey's rules (MODEL.md Section 2: MD ≥ 0 and strictly
/// increasing, inclination 0–180°, no reversal), each error at the station's element.
pub fn read_trajectory(ctx: &Ctx, node: Node) -> Result<Trajectory, WitsmlError> {
    let mut stations = ctx.items(node, "trajectoryStation", |s, place| {
        Ok(TrajectoryStation {
            md_m: ctx.required_measure(s, "md", UomQuantity::Length)?,
            incl_rad: ctx.required_measure(s, "incl", UomQuantity::Angle)?,
            azi_rad: ctx.required_measure(s, "azi", UomQuantity::Angle)?,
            tvd_m: ctx.measure(s, "tvd", UomQuantity::Length)?,
            disp_ns_m: ctx.measure(s, "dispNs", UomQuantity::Length)?,
            disp_ew_m: ctx.measure(s, "dispEw", UomQuantity::Length)?,
            place,
        })
    })?;
    if stations.len() < 2 {
        return Err(ctx.err(
            node,
            format!(
                "{} trajectoryStation element(s); a well path needs at least two stations",
                stations.len()
            ),
        ));
    }
    stations.sort_by(|a, b| a.md_m.total_cmp(&b.md_m));
    let survey_station = |s: &TrajectoryStation| Station {
        md_m: s.md_m,
        inclination_rad: s.incl_rad,
        azimuth_rad: s.azi_rad,
    };
    let mut previous: Option<Station> = None;
    for (k, s) in stations.iter().enumerate() {
        let checked = check_station(
            k,
            &survey_station(s),
            previous.as_ref(),
            &Location::source(ctx.file),
            None,
        )
        .map_err(|e| station_error(&stations, k, e))?;
        previous = Some(checked);
    }
    Ok(Trajectory {
        source: ctx.source(node),
        name: ctx.object_name(node),
        azi_ref: ctx.text(node, "aziRef").map(str::to_string),
        stations,
    })
}

/// A survey-rule breach at station `k` (of the MD-sorted stations) as an error at its element,
/// naming the station before it where the rule compares two.
fn station_error(stations: &[TrajectoryStation], k: usize, e: SurveyError) -> WitsmlError {
    let here = &stations[k];
    let md = here.md_m;
    let before = || stations[k.saturating_sub(1)].place.describe();
    let message = match e {
        SurveyError::NegativeMd { md_m, .. } => {
            format!("md {md_m} m is negative; expected 0 m or deeper")
        }
        SurveyError::MdNotIncreasing { .. } => format!(
            "md {md} m is the MD of {} too: two stations at one depth; remove one",
            before()
        ),
        SurveyError::InclinationOutOfRange {
            inclination_deg, ..
        } => format!(
            "at MD {md:.2} m: incl {}° is outside 0 to 180°",
            (inclination_deg * 1e6).round() / 1e6
        ),
        SurveyError::Reversal { dogleg_deg, .. } => format!(
            "at MD {md:.2} m: the dogleg from {} is {dogleg_deg:.1}°, a reversal: no minimum-curvature arc joins the two stations",
            before()
        ),
        other => format!("at MD {md:.2} m: {other}"),
    };
    here.place.err(message)
}
