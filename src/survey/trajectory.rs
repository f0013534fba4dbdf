//! The survey: validated stations and their minimum-curvature positions (MODEL.md Sections
//! 2–3).

use super::error::{Location, SurveyError};
use super::min_curvature::{
    angle_between, arc_displacement, direction_angles, slerp, tangent, Vec3,
};
use super::parse::{parse_csv, read_csv};
use super::station::{Station, SurveyPoint};
use super::station_checks::check_station;
use super::units::LengthUnit;
use std::path::Path;

/// Source name used in errors for stations passed to [`Survey::new`].
const CODE_SOURCE: &str = "stations";

/// A well trajectory: survey stations joined by minimum-curvature arcs (MODEL.md Section 2),
/// with positions (TVD, north, east, m) computed at every station. Angles in rad, lengths in m.
#[derive(Debug, Clone, PartialEq)]
pub struct Survey {
    /// Validated stations, MD strictly increasing from 0.
    stations: Vec<Station>,
    /// One point per station.
    points: Vec<SurveyPoint>,
    /// Unit tangent (north, east, down) at each station.
    tangents: Vec<Vec3>,
    /// Dogleg angle of interval `i` (station `i` to `i + 1`), rad.
    doglegs: Vec<f64>,
    /// Unit vector of interval `i`'s arc plane perpendicular to its upper tangent, so that
    /// `t(x) = cos(x·β)·t_i + sin(x·β)·u_i` (zero for a straight interval).
    arc_normals: Vec<Vec3>,
}

impl Survey {
    /// Validate stations (MD m, angles rad) and compute the trajectory by minimum curvature
    /// (MODEL.md Section 2). Errors name the source `stations` and the 0-based index into
    /// `stations`; see [`Survey::with_source`] to give another name.
    ///
    /// Rules: at least 2 stations; every value finite; MD ≥ 0 and strictly increasing;
    /// inclination within 0..=π (values within 1e-12 rad outside are rounding and are
    /// clamped); azimuth any finite value, normalised to [0, 2π); two consecutive stations may
    /// not point in opposite directions (a dogleg within 1e-6 rad of 180°, where no arc is
    /// defined).
    ///
    /// **Decision** (MODEL.md Section 2): the trajectory starts at MD 0 with TVD = north =
    /// east = 0. If the first station is deeper than MD 0, a station at MD 0 with the first
    /// station's inclination and azimuth is prepended: a straight tangent, no dogleg, up to
    /// the first station. For Volve 15/9-F-5, whose first station (145.9 m) is vertical, this
    /// treats the riser interval as vertical. [`Survey::stations`] then holds one station
    /// more than given.
    pub fn new(stations: Vec<Station>) -> Result<Survey, SurveyError> {
        Survey::with_source(stations, CODE_SOURCE)
    }

    /// As [`Survey::new`] (MODEL.md Section 2), with `source` (e.g. a file name) naming the stations in errors.
    pub fn with_source(stations: Vec<Station>, source: &str) -> Result<Survey, SurveyError> {
        let at = Location::source(source);
        if stations.len() < 2 {
            return Err(SurveyError::TooFewStations {
                at: Box::new(at),
                count: stations.len(),
            });
        }
        let mut checked: Vec<Station> = Vec::with_capacity(stations.len() + 1);
        for (index, station) in stations.iter().enumerate() {
            let s = check_station(index, station, checked.last(), &at, None)?;
            checked.push(s);
        }
        if let Some(first) = checked.first().copied() {
            if first.md_m > 0.0 {
                checked.insert(0, Station { md_m: 0.0, ..first });
            }
        }
        Ok(Survey::from_checked(checked))
    }

    /// Read a survey CSV file ([`read_csv`]) and build the survey (MODEL.md Section 2); errors
    /// name the file, and its line where one row is at fault.
    pub fn from_csv(path: &Path, default_md_unit: LengthUnit) -> Result<Survey, SurveyError> {
        let stations = read_csv(path, default_md_unit)?;
        Survey::with_source(stations, &path.display().to_string())
    }

    /// Parse survey CSV text ([`parse_csv`]) and build the survey (MODEL.md Section 2); errors
    /// name `source`.
    pub fn from_csv_text(
        text: &str,
        source: &str,
        default_md_unit: LengthUnit,
    ) -> Result<Survey, SurveyError> {
        let stations = parse_csv(text, source, default_md_unit)?;
        Survey::with_source(stations, source)
    }

    /// Minimum curvature over validated stations (at least 2, MD strictly increasing from 0).
    fn from_checked(stations: Vec<Station>) -> Survey {
        let tangents: Vec<Vec3> = stations
            .iter()
            .map(|s| tangent(s.inclination_rad, s.azimuth_rad))
            .collect();
        let doglegs: Vec<f64> = tangents
            .windows(2)
            .map(|w| angle_between(w[0], w[1]))
            .collect();
        let arc_normals = tangents
            .windows(2)
            .zip(&doglegs)
            .map(|(w, &beta)| {
                if beta > 0.0 {
                    let (sin, cos) = beta.sin_cos();
                    [
                        (w[1][0] - cos * w[0][0]) / sin,
                        (w[1][1] - cos * w[0][1]) / sin,
                        (w[1][2] - cos * w[0][2]) / sin,
                    ]
                } else {
                    [0.0; 3]
                }
            })
            .collect();
        let mut points = Vec::with_capacity(stations.len());
        let mut position: Vec3 = [0.0; 3];
        for (i, s) in stations.iter().enumerate() {
            if i > 0 {
                let length = s.md_m - stations[i - 1].md_m;
                let d = arc_displacement(length, doglegs[i - 1], tangents[i - 1], tangents[i]);
                position = [position[0] + d[0], position[1] + d[1], position[2] + d[2]];
            }
            let interval = i.saturating_sub(1);
            let dls = doglegs[interval] / (stations[interval + 1].md_m - stations[interval].md_m);
            points.push(SurveyPoint {
                md_m: s.md_m,
                inclination_rad: s.inclination_rad,
                azimuth_rad: s.azimuth_rad,
                tvd_m: position[2],
                north_m: position[0],
                east_m: position[1],
                dogleg_severity_rad_per_m: dls,
            });
        }
        Survey {
            stations,
            points,
            tangents,
            doglegs,
            arc_normals,
        }
    }

    /// The validated stations (m, rad; azimuths in [0, 2π)), including the station prepended
    /// at MD 0 when the first given station was deeper (see [`Survey::new`]; MODEL.md
    /// Section 2).
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// One trajectory point per station of [`Survey::stations`], positions in m, angles in rad
    /// (MODEL.md Section 2).
    pub fn points(&self) -> &[SurveyPoint] {
        &self.points
    }

    /// MD of the last station, m (MODEL.md Section 2).
    pub fn final_md_m(&self) -> f64 {
        self.stations.last().map_or(0.0, |s| s.md_m)
    }

    /// The trajectory point at `md_m` (m), on the minimum-curvature arc (MODEL.md Sections
    /// 2–3). Never panics.
    ///
    /// Inside an interval of dogleg β the direction is the spherical interpolation
    /// `t(x) = [sin((1−x)β)·t1 + sin(xβ)·t2]/sin β`, `x` the fraction of the interval's MD,
    /// and the position is the minimum-curvature step over the partial arc (length `x·ΔMD`,
    /// dogleg `x·β`, from `t1` to `t(x)`), so the point lies exactly on the circular arc;
    /// inclination and azimuth are recovered from `t(x)` (a vertical direction keeps the
    /// interval's upper-station azimuth). At a station the station's own values are returned.
    ///
    /// **Decision**: beyond the last station the trajectory continues straight along the
    /// last station's direction (dogleg severity 0); an MD below 0 is clamped to 0; a NaN MD
    /// gives a point whose fields are all NaN.
    pub fn at(&self, md_m: f64) -> SurveyPoint {
        let (Some(first), Some(last)) = (self.points.first(), self.points.last()) else {
            return nan_point();
        };
        if md_m.is_nan() {
            return nan_point();
        }
        if md_m <= first.md_m {
            return *first;
        }
        if md_m >= last.md_m {
            if md_m == last.md_m {
                return *last;
            }
            let t = self.tangents[self.tangents.len() - 1];
            let extra = md_m - last.md_m;
            return SurveyPoint {
                md_m,
                tvd_m: last.tvd_m + extra * t[2],
                north_m: last.north_m + extra * t[0],
                east_m: last.east_m + extra * t[1],
                dogleg_severity_rad_per_m: 0.0,
                ..*last
            };
        }
        // Interval i: stations[i].md <= md < stations[i + 1].md, with 0 <= i < n - 1.
        let i = self
            .stations
            .partition_point(|s| s.md_m <= md_m)
            .saturating_sub(1);
        let (a, b) = (&self.stations[i], &self.stations[i + 1]);
        let start = &self.points[i];
        if md_m == a.md_m {
            return *start;
        }
        let length = b.md_m - a.md_m;
        let beta = self.doglegs[i];
        let x = ((md_m - a.md_m) / length).clamp(0.0, 1.0);
        let (t1, t2) = (self.tangents[i], self.tangents[i + 1]);
        let t = slerp(t1, t2, beta, x);
        let d = arc_displacement(x * length, x * beta, t1, t);
        let (inclination_rad, azimuth) = direction_angles(t);
        SurveyPoint {
            md_m,
            inclination_rad,
            azimuth_rad: azimuth.unwrap_or(a.azimuth_rad),
            tvd_m: start.tvd_m + d[2],
            north_m: start.north_m + d[0],
            east_m: start.east_m + d[1],
            dogleg_severity_rad_per_m: beta / length,
        }
    }

    /// Unit tangent (north, east, down) of the minimum-curvature path at `md_m` (m): the
    /// direction of [`Survey::at`] without the position, for the stiff string's curvature
    /// windows (MODEL.md Section 4.2). Straight beyond the last station, clamped above the
    /// first. `interval` is a search hint (any value works) and comes back as the interval
    /// found, so nearby depths in turn cost a step or two instead of a search.
    pub fn tangent_near(&self, md_m: f64, interval: &mut usize) -> [f64; 3] {
        let last = self.stations.len() - 1;
        if !(md_m > self.stations[0].md_m) {
            return self.tangents[0];
        }
        if md_m >= self.stations[last].md_m {
            return self.tangents[last];
        }
        let mut i = (*interval).min(last - 1);
        while md_m < self.stations[i].md_m {
            i -= 1;
        }
        while md_m >= self.stations[i + 1].md_m {
            i += 1;
        }
        *interval = i;
        let (a, b) = (self.stations[i].md_m, self.stations[i + 1].md_m);
        let (sin, cos) = ((md_m - a) / (b - a) * self.doglegs[i]).sin_cos();
        let (t, u) = (self.tangents[i], self.arc_normals[i]);
        [
            cos * t[0] + sin * u[0],
            cos * t[1] + sin * u[1],
            cos * t[2] + sin * u[2],
        ]
    }

    /// Horizontal displacement at `md_m` (m) projected on the vertical-section azimuth
    /// `azimuth_rad` (rad from north), m: `north·cos(az) + east·sin(az)`, from [`Survey::at`]
    /// (MODEL.md Section 2).
    pub fn vertical_section_m(&self, md_m: f64, azimuth_rad: f64) -> f64 {
        self.at(md_m).vertical_section_m(azimuth_rad)
    }

    /// The largest interval dogleg severity, rad/m, and the MD (m) of the end of that interval
    /// (the first such interval on a tie; MODEL.md Sections 2–3).
    pub fn max_dogleg_severity(&self) -> (f64, f64) {
        let mut best = (0.0, self.final_md_m());
        let mut found = false;
        for (i, beta) in self.doglegs.iter().enumerate() {
            let end = self.stations[i + 1].md_m;
            let dls = beta / (end - self.stations[i].md_m);
            if !found || dls > best.0 {
                best = (dls, end);
                found = true;
            }
        }
        best
    }
}

/// A point with every field NaN (the answer to a NaN MD).
fn nan_point() -> SurveyPoint {
    SurveyPoint {
        md_m: f64::NAN,
        inclination_rad: f64::NAN,
        azimuth_rad: f64::NAN,
        tvd_m: f64::NAN,
        north_m: f64::NAN,
        east_m: f64::NAN,
        dogleg_severity_rad_per_m: f64::NAN,
    }
}
