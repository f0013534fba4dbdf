//! Survey stations and trajectory points (MODEL.md Sections 1–2: SI, m and radians).

use serde::{Deserialize, Serialize};

/// One survey station (MODEL.md Section 2): measured depth, m; inclination from vertical,
/// rad (0 = vertical down, π/2 = horizontal); azimuth clockwise from north, rad.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Station {
    /// Measured depth along the hole from the rig floor, m.
    pub md_m: f64,
    /// Inclination from vertical, rad, within 0..=π.
    pub inclination_rad: f64,
    /// Azimuth clockwise from north, rad (normalised to [0, 2π) by [`super::Survey::new`]).
    pub azimuth_rad: f64,
}

impl Station {
    /// A station from MD in m and angles in degrees (the usual survey listing, MODEL.md
    /// Section 2), stored in m and rad.
    pub fn from_degrees(md_m: f64, inclination_deg: f64, azimuth_deg: f64) -> Station {
        Station {
            md_m,
            inclination_rad: inclination_deg.to_radians(),
            azimuth_rad: azimuth_deg.to_radians(),
        }
    }
}

/// A point on the trajectory from minimum curvature (MODEL.md Sections 2–3). Positions are
/// relative to the well head at MD 0: TVD positive down, north and east in m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SurveyPoint {
    /// Measured depth, m.
    pub md_m: f64,
    /// Inclination from vertical, rad, within 0..=π.
    pub inclination_rad: f64,
    /// Azimuth clockwise from north, rad, in [0, 2π).
    pub azimuth_rad: f64,
    /// True vertical depth below MD 0, m.
    pub tvd_m: f64,
    /// Northing from MD 0, m.
    pub north_m: f64,
    /// Easting from MD 0, m.
    pub east_m: f64,
    /// Dogleg severity of the survey interval containing the point, rad/m. A point at a
    /// station takes the interval ending there (the first interval for MD 0); beyond the last
    /// station it is 0 (straight extrapolation).
    pub dogleg_severity_rad_per_m: f64,
}

impl SurveyPoint {
    /// Horizontal displacement projected on a vertical-section azimuth (rad), m:
    /// `north·cos(az) + east·sin(az)` (MODEL.md Section 2).
    pub fn vertical_section_m(&self, azimuth_rad: f64) -> f64 {
        self.north_m * azimuth_rad.cos() + self.east_m * azimuth_rad.sin()
    }

    /// Horizontal distance from the well head (closure), m (MODEL.md Section 2).
    pub fn horizontal_displacement_m(&self) -> f64 {
        self.north_m.hypot(self.east_m)
    }
}
