//! Tortuosity (MODEL.md 2.1 v6): the small doglegs of a drilled hole, added to a smooth
//! survey as a sine wave in inclination and azimuth, with a taper at both ends, resampled and
//! joined by minimum curvature like any survey.

use super::error::SurveyError;
use super::station::Station;
use super::trajectory::Survey;
use serde::Serialize;
use std::f64::consts::{PI, TAU};

/// Stations per period of the resampled path (MODEL.md 2.1: "every `P/16`").
pub const STEPS_PER_PERIOD: usize = 16;

/// Two resampled MDs closer than this (m) are one station: the original station is kept.
const SAME_STATION_M: f64 = 1e-3;

/// A sine-wave tortuosity over an MD interval (MODEL.md 2.1 v6). Degrees and metres, as the
/// reports' JSON `tortuosity` block states it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tortuosity {
    /// Inclination amplitude `a`, deg.
    pub amplitude_deg: f64,
    /// Azimuth amplitude `b`, deg (the file's default is `a`: a corkscrew).
    pub azimuth_amplitude_deg: f64,
    /// Period `P`, m MD.
    pub period_m: f64,
    /// Start of the interval `s1`, m MD.
    pub from_md_m: f64,
    /// End of the interval `s2`, m MD.
    pub to_md_m: f64,
    /// Phase `φ`, deg.
    pub phase_deg: f64,
}

impl Tortuosity {
    /// The same tortuosity with another phase `φ` (deg): where the doglegs fall is not known
    /// before the hole is drilled (MODEL.md 2.1 and 10.1, the phase as an unknown).
    pub fn with_phase_deg(self, phase_deg: f64) -> Tortuosity {
        Tortuosity { phase_deg, ..self }
    }

    /// Whether it changes nothing: both amplitudes zero, or an empty interval. The survey is
    /// then used as given, so its results are the survey's own bit for bit.
    pub fn is_nil(&self) -> bool {
        (self.amplitude_deg == 0.0 && self.azimuth_amplitude_deg == 0.0)
            || self.to_md_m <= self.from_md_m
    }

    /// The taper `w(s) = min(1, (s − s1)/P, (s2 − s)/P)`, 0 outside the interval
    /// (MODEL.md 2.1), so the path has no kink at either end.
    pub fn taper(&self, md_m: f64) -> f64 {
        let (s1, s2, p) = (self.from_md_m, self.to_md_m, self.period_m);
        if md_m <= s1 || md_m >= s2 {
            return 0.0;
        }
        ((md_m - s1) / p).min((s2 - md_m) / p).min(1.0)
    }

    /// The offsets added to the smooth path's inclination and azimuth at `md_m`, rad:
    /// `w·a·sin ψ` and `w·b·cos ψ`, `ψ = 2π(s − s1)/P + φ` (MODEL.md 2.1).
    pub fn offsets_rad(&self, md_m: f64) -> (f64, f64) {
        let w = self.taper(md_m);
        if w == 0.0 {
            return (0.0, 0.0);
        }
        let psi = TAU * (md_m - self.from_md_m) / self.period_m + self.phase_deg.to_radians();
        let (sin, cos) = psi.sin_cos();
        (
            w * self.amplitude_deg.to_radians() * sin,
            w * self.azimuth_amplitude_deg.to_radians() * cos,
        )
    }

    /// The tortuous path of `survey` (MODEL.md 2.1), resampled every `P/16` inside the
    /// interval plus every original station; see [`Tortuosity::apply_with_steps`].
    pub fn apply(&self, survey: &Survey) -> Result<Survey, SurveyError> {
        self.apply_with_steps(survey, STEPS_PER_PERIOD)
    }

    /// The tortuous path of `survey` with `steps_per_period` stations per period (at least 1)
    /// inside the interval, plus every original station (so the path keeps every measured
    /// MD), each station the smooth path's minimum-curvature direction at its MD plus
    /// [`Tortuosity::offsets_rad`]; then minimum curvature as for any survey (MODEL.md 2.1).
    /// A nil tortuosity ([`Tortuosity::is_nil`]) returns the survey as given.
    ///
    /// **Decision**: an inclination pushed below 0 (a wobble at a vertical kick-off) is
    /// reflected through the vertical (`−θ` at azimuth `+π`), the same direction; likewise
    /// above π.
    pub fn apply_with_steps(
        &self,
        survey: &Survey,
        steps_per_period: usize,
    ) -> Result<Survey, SurveyError> {
        if self.is_nil() {
            return Ok(survey.clone());
        }
        let stations = resampled_mds(survey, self, steps_per_period.max(1))
            .into_iter()
            .map(|md_m| {
                let smooth = survey.at(md_m);
                let (d_inc, d_azi) = self.offsets_rad(md_m);
                reflected(Station {
                    md_m,
                    inclination_rad: smooth.inclination_rad + d_inc,
                    azimuth_rad: smooth.azimuth_rad + d_azi,
                })
            })
            .collect();
        Survey::with_source(stations, "the tortuous survey")
    }
}

/// Every original station's MD and `s1 + k·P/steps` inside `[s1, s2]` (plus `s2`), sorted;
/// a grid point within [`SAME_STATION_M`] of an original station is that station.
fn resampled_mds(survey: &Survey, t: &Tortuosity, steps: usize) -> Vec<f64> {
    let step = t.period_m / steps as f64;
    let end = t.to_md_m.min(survey.final_md_m());
    let count = ((end - t.from_md_m) / step).floor().max(0.0) as usize;
    let grid = (0..=count)
        .map(|k| t.from_md_m + k as f64 * step)
        .chain(std::iter::once(end));
    let originals: Vec<f64> = survey.stations().iter().map(|s| s.md_m).collect();
    let mut mds: Vec<f64> = originals.clone();
    for md in grid {
        let i = originals.partition_point(|&m| m < md);
        let near = |j: usize| {
            originals
                .get(j)
                .is_some_and(|&m| (m - md).abs() < SAME_STATION_M)
        };
        if !(near(i) || (i > 0 && near(i - 1))) {
            mds.push(md);
        }
    }
    mds.sort_by(f64::total_cmp);
    mds.dedup();
    mds
}

/// A station whose inclination left 0..=π, reflected through the vertical to the same
/// direction (see [`Tortuosity::apply_with_steps`]).
fn reflected(s: Station) -> Station {
    if s.inclination_rad < 0.0 {
        Station {
            inclination_rad: -s.inclination_rad,
            azimuth_rad: s.azimuth_rad + PI,
            ..s
        }
    } else if s.inclination_rad > PI {
        Station {
            inclination_rad: TAU - s.inclination_rad,
            azimuth_rad: s.azimuth_rad + PI,
            ..s
        }
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lateral() -> Survey {
        Survey::new(vec![
            Station::from_degrees(0.0, 90.0, 10.0),
            Station::from_degrees(95.0, 90.0, 10.0),
            Station::from_degrees(200.0, 90.0, 10.0),
        ])
        .unwrap()
    }

    fn wave(from_md_m: f64, to_md_m: f64) -> Tortuosity {
        Tortuosity {
            amplitude_deg: 1.0,
            azimuth_amplitude_deg: 1.0,
            period_m: 30.0,
            from_md_m,
            to_md_m,
            phase_deg: 0.0,
        }
    }

    #[test]
    fn the_taper_is_zero_at_both_ends_and_one_inside() {
        let t = wave(20.0, 180.0);
        assert_eq!(t.taper(20.0), 0.0);
        assert_eq!(t.taper(180.0), 0.0);
        assert_eq!(t.taper(35.0), 0.5);
        assert_eq!(t.taper(100.0), 1.0);
        assert_eq!(t.offsets_rad(10.0), (0.0, 0.0));
    }

    #[test]
    fn resampling_keeps_every_station_and_steps_p_over_16() {
        let survey = lateral();
        let path = wave(20.0, 180.0).apply(&survey).unwrap();
        let mds: Vec<f64> = path.stations().iter().map(|s| s.md_m).collect();
        for s in survey.stations() {
            assert!(mds.contains(&s.md_m), "{} m missing", s.md_m);
        }
        let inside: Vec<&f64> = mds.iter().filter(|&&m| m > 20.0 && m < 180.0).collect();
        assert!(inside.windows(2).all(|w| w[1] - w[0] <= 30.0 / 16.0 + 1e-9));
    }

    #[test]
    fn a_wobble_at_a_vertical_start_stays_a_valid_direction() {
        let survey = Survey::new(vec![
            Station::from_degrees(0.0, 0.0, 0.0),
            Station::from_degrees(300.0, 0.0, 0.0),
        ])
        .unwrap();
        let path = wave(0.0, 300.0).apply(&survey).unwrap();
        assert!(path
            .stations()
            .iter()
            .all(|s| (0.0..=PI).contains(&s.inclination_rad)));
    }
}
