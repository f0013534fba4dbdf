//! `trajectory` objects: survey stations (MD, inclination, azimuth) with the file's own TVD
//! and north/east displacements, SI.

use super::error::WitsmlError;
use super::source::{ItemPlace, ObjectSource};
use super::uom::UomQuantity;
use super::xml::Ctx;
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
/// by MD (the survey's rules are checked where a survey is built from them: `import witsml`
/// names each breach at the station's [`ItemPlace`]).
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
    Ok(Trajectory {
        source: ctx.source(node),
        name: ctx.object_name(node),
        azi_ref: ctx.text(node, "aziRef").map(str::to_string),
        stations,
    })
}
