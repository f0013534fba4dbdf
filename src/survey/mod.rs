//! Survey and trajectory (MODEL.md Sections 2–3): survey stations (MD, inclination, azimuth)
//! read from CSV, validated, and joined by minimum-curvature arcs, so every MD along the
//! string has a position (TVD, north, east), a direction and a dogleg severity.
//!
//! SI throughout (m, rad, rad/m); [`deg_per_30m`] and [`deg_per_100ft`] convert dogleg
//! severities for display. Build a [`Survey`] with [`Survey::new`] or [`Survey::from_csv`],
//! then ask it for points with [`Survey::at`].
//!
//! One file per job: station and point types, minimum-curvature geometry, the validation
//! rules, the tortuous path (MODEL.md 2.1), CSV header recognition, the CSV reader, unit conversions, and the errors.

mod columns;
mod error;
mod min_curvature;
mod parse;
mod station;
mod station_checks;
mod tortuosity;
mod trajectory;
mod units;

pub use error::{Location, SurveyError};
pub use min_curvature::{dogleg_angle_rad, ratio_factor};
pub use parse::{parse_csv, parse_csv_bytes, read_csv};
pub use station::{Station, SurveyPoint};
pub use tortuosity::{Tortuosity, STEPS_PER_PERIOD};
pub use trajectory::Survey;
pub use units::{deg_per_100ft, deg_per_30m, LengthUnit, FOOT_M};
