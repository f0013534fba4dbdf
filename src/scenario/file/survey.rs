//! `[survey]` and `[survey.tortuosity]` as written (MODEL.md Sections 2 and 2.1).

use super::Quantity;
use serde::Deserialize;

/// `[survey]`: either inline stations or a CSV file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurveyTable {
    /// Path of a survey CSV, relative to the scenario file.
    pub csv: Option<String>,
    /// Inline stations `[md, inclination_deg, azimuth_deg]`, MD in the file's length unit.
    pub stations: Option<Vec<Vec<f64>>>,
    /// Azimuth of the vertical section for the well-path chart (degrees); default: the
    /// azimuth of the deepest point.
    pub vertical_section_azimuth_deg: Option<f64>,
    /// The sine-wave tortuosity added to the survey (`[survey.tortuosity]`, MODEL.md 2.1).
    pub tortuosity: Option<TortuosityTable>,
}

/// `[survey.tortuosity]` (MODEL.md 2.1 v6): off unless given.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TortuosityTable {
    /// Inclination amplitude `a`, degrees.
    pub amplitude_deg: f64,
    /// Azimuth amplitude `b`, degrees; default `a`.
    pub azimuth_amplitude_deg: Option<f64>,
    /// Period `P` (a length); default 30 m.
    pub period: Option<Quantity>,
    /// Interval start (MD); default the last station of a survey file, else the kick-off.
    pub from: Option<Quantity>,
    /// Interval end (MD); default the last station.
    pub to: Option<Quantity>,
    /// Phase `φ`, degrees; default 0.
    pub phase_deg: Option<f64>,
}
