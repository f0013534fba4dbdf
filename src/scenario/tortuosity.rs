//! The scenario's tortuosity (MODEL.md 2.1 v6): what `[survey.tortuosity]` or `--tortuosity`
//! asks for, its defaults and checks (one set for the file and the flag), and the scenario
//! with a tortuosity added to its survey as given.

use super::model::Scenario;
use crate::limits::{TORTUOSITY_AMPLITUDE_DEG, TORTUOSITY_PERIOD_M};
use crate::survey::{Survey, Tortuosity};
use crate::units::compact_number;
use std::sync::Arc;

/// A tortuosity as asked for, before its defaults (MODEL.md 2.1): degrees and metres.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TortuosityRequest {
    /// Inclination amplitude `a`, deg.
    pub amplitude_deg: f64,
    /// Azimuth amplitude `b`, deg; default `a`.
    pub azimuth_amplitude_deg: Option<f64>,
    /// Period `P`, m; default 30 m ([`TORTUOSITY_PERIOD_M`]).
    pub period_m: Option<f64>,
    /// Interval start `s1`, m MD; default the last station of a measured survey (a survey
    /// file), else the kick-off of the plan.
    pub from_md_m: Option<f64>,
    /// Interval end `s2`, m MD; default the last station.
    pub to_md_m: Option<f64>,
    /// Phase `φ`, deg; default 0.
    pub phase_deg: Option<f64>,
}

/// A value of a [`TortuosityRequest`] refused: which one (`amplitude_deg`, `azimuth_amplitude_deg`,
/// `period`, `from`, `to`, `phase_deg`, the file's key names) and why.
#[derive(Debug, Clone, PartialEq)]
pub struct TortuosityFault {
    /// The key in `[survey.tortuosity]` at fault.
    pub field: &'static str,
    /// What was expected and found.
    pub message: String,
}

fn fault(field: &'static str, message: impl Into<String>) -> TortuosityFault {
    TortuosityFault {
        field,
        message: message.into(),
    }
}

impl TortuosityRequest {
    /// The tortuosity with its defaults filled in for `survey` (measured: read from a survey
    /// file) and checked (MODEL.md 2.1): amplitudes within 0–10°, a period of at least the
    /// element length `element_length_m` and at most 1000 m, a finite phase, and an interval
    /// inside the survey with `from < to`.
    ///
    /// **Decision** (MODEL.md 2.1, issue 29 item 4): a measured survey keeps what it
    /// measured. Its default interval starts at its last station, which is also where it
    /// ends, so without `from` the tortuosity adds nothing (the bit cannot be below the
    /// survey); the reports state the empty interval. Only an interval the user gave must
    /// have `from < to`.
    pub fn resolve(
        &self,
        survey: &Survey,
        measured: bool,
        element_length_m: f64,
    ) -> Result<Tortuosity, TortuosityFault> {
        let amplitude = |field, v: f64| {
            TORTUOSITY_AMPLITUDE_DEG
                .check_shown(v, &format!("{} deg", compact_number(v)))
                .map_err(|m| fault(field, m))
        };
        let amplitude_deg = amplitude("amplitude_deg", self.amplitude_deg)?;
        let azimuth_amplitude_deg = amplitude(
            "azimuth_amplitude_deg",
            self.azimuth_amplitude_deg.unwrap_or(amplitude_deg),
        )?;
        let period_m = self
            .period_m
            .or(TORTUOSITY_PERIOD_M.default)
            .unwrap_or(f64::NAN);
        TORTUOSITY_PERIOD_M
            .check(period_m)
            .map_err(|m| fault("period", m))?;
        if period_m < element_length_m {
            return Err(fault("period", format!("the tortuosity period must be at least the element length {} m (a shorter wave falls between the nodes), found {} m", compact_number(element_length_m), compact_number(period_m))));
        }
        let phase_deg = self.phase_deg.unwrap_or(0.0);
        if !phase_deg.is_finite() {
            return Err(fault(
                "phase_deg",
                format!(
                    "the tortuosity phase must be a finite angle in degrees, found {phase_deg}"
                ),
            ));
        }
        let end = survey.final_md_m();
        let from_md_m =
            self.from_md_m
                .unwrap_or(if measured { end } else { kick_off_md_m(survey) });
        let to_md_m = self.to_md_m.unwrap_or(end);
        for (field, md) in [("from", from_md_m), ("to", to_md_m)] {
            if !(md.is_finite() && (0.0..=end).contains(&md)) {
                return Err(fault(field, format!("the tortuosity interval must lie inside the survey, 0 to {} m MD, found {} m", compact_number(end), compact_number(md))));
            }
        }
        let given = self.from_md_m.is_some() || self.to_md_m.is_some();
        if given && from_md_m >= to_md_m {
            let field = if self.to_md_m.is_some() { "to" } else { "from" };
            return Err(fault(field, format!("the tortuosity interval must run downward: from ({} m) must be above to ({} m)", compact_number(from_md_m), compact_number(to_md_m))));
        }
        Ok(Tortuosity {
            amplitude_deg,
            azimuth_amplitude_deg,
            period_m,
            from_md_m,
            to_md_m,
            phase_deg,
        })
    }
}

/// The kick-off of a plan, m MD: the top of its first interval with a dogleg (0 for a
/// straight survey). **Decision** (MODEL.md 2.1 "from the kick-off of a plan").
pub fn kick_off_md_m(survey: &Survey) -> f64 {
    survey
        .points()
        .windows(2)
        .find(|w| w[1].dogleg_severity_rad_per_m > 1e-9)
        .map_or(0.0, |w| w[0].md_m)
}

impl Scenario {
    /// The scenario with `tortuosity` added to its survey as given (MODEL.md 2.1), or
    /// without any (`None`); its `[[variant]]` cases alike. Every model then sees the
    /// tortuous path through [`Scenario::survey`].
    pub fn with_tortuosity(&self, tortuosity: Option<Tortuosity>) -> Result<Scenario, String> {
        let mut at = self.clone();
        at.survey = match tortuosity {
            Some(t) => Arc::new(t.apply(&self.survey_as_given).map_err(|e| e.to_string())?),
            None => self.survey_as_given.clone(),
        };
        at.tortuosity = tortuosity;
        at.variants = self
            .variants
            .iter()
            .map(|v| v.with_tortuosity(tortuosity))
            .collect::<Result<_, _>>()?;
        Ok(at)
    }

    /// The scenario with its tortuosity at another phase `φ` (deg), unchanged where it has
    /// none: the phase is an unknown of the band (MODEL.md 2.1 and 10.1).
    pub fn with_tortuosity_phase_deg(&self, phase_deg: f64) -> Result<Scenario, String> {
        match self.tortuosity {
            Some(t) => self.with_tortuosity(Some(t.with_phase_deg(phase_deg))),
            None => Ok(self.clone()),
        }
    }

    /// Whether its survey was measured (read from a survey file) rather than planned
    /// (inline stations): a measured survey gets tortuosity only below its last station
    /// unless `from` is given (MODEL.md 2.1).
    pub fn survey_is_measured(&self) -> bool {
        self.survey_file.is_some()
    }
}
