//! The first line of a sweep file: what the rows below were computed from.

use super::{SweepError, SweepInput};
use crate::limits::{AVERAGING_S, SETTLE_S};
use serde::{Deserialize, Serialize};

/// How long each point's run is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RunLength {
    /// The scenario's reduced run for the point's scheme (MODEL.md Section 8; the default).
    Reduced,
    /// The scenario's full run (`[dynamics] duration`, `averaging`).
    Full,
    /// Given settle and averaging times (s): short runs for tests and quick looks.
    Custom {
        /// Settle time before averaging (s).
        settle_s: f64,
        /// Averaging window (s).
        averaging_s: f64,
    },
}

impl RunLength {
    /// From `--run reduced|full` and optional `--settle`/`--averaging` (both or neither).
    pub fn from_flags(
        run: &str,
        settle_s: Option<f64>,
        averaging_s: Option<f64>,
    ) -> Result<RunLength, SweepError> {
        match (settle_s, averaging_s) {
            (Some(settle_s), Some(averaging_s)) => {
                SETTLE_S
                    .check(settle_s)
                    .map_err(|e| SweepError::usage(SweepInput::Settle, e))?;
                AVERAGING_S
                    .check(averaging_s)
                    .map_err(|e| SweepError::usage(SweepInput::Averaging, e))?;
                Ok(RunLength::Custom {
                    settle_s,
                    averaging_s,
                })
            }
            (Some(_), None) | (None, Some(_)) => Err(SweepError::usage(
                SweepInput::Settle,
                "give the settle time and the averaging window together",
            )),
            (None, None) => match run.trim().to_ascii_lowercase().as_str() {
                "reduced" => Ok(RunLength::Reduced),
                "full" => Ok(RunLength::Full),
                _ => Err(SweepError::usage(
                    SweepInput::Run,
                    format!("expected reduced or full, found `{run}`"),
                )),
            },
        }
    }

    /// Canonical text for the header: `reduced`, `full` or `settle=S,averaging=S`.
    pub fn describe(&self) -> String {
        match self {
            RunLength::Reduced => "reduced".into(),
            RunLength::Full => "full".into(),
            RunLength::Custom {
                settle_s,
                averaging_s,
            } => format!("settle={settle_s},averaging={averaging_s}"),
        }
    }
}

/// The header line of a sweep file.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepHeader {
    /// File format version (1).
    pub hotadvisor_sweep: u32,
    /// hotadvisor version that computed the rows.
    pub tool_version: String,
    /// Scenario name.
    pub scenario: String,
    /// SHA-256 of the scenario file.
    pub scenario_sha256: String,
    /// Canonical grid description (SI value lists, or the listed points' source).
    pub grid: String,
    /// Grid id: hash of every point id in order.
    pub grid_id: String,
    /// Points in the whole grid (all shards).
    pub points: usize,
    /// `K/N`, or `None` for an unsharded or merged sweep.
    pub shard: Option<String>,
    /// Run length ([`RunLength::describe`]).
    pub run: String,
}

/// The current file format version.
pub const FORMAT_VERSION: u32 = 1;

impl SweepHeader {
    /// The first difference that makes rows of `other` unusable with `self` (ignoring the
    /// shard when `ignore_shard`), as "what: here X, there Y".
    pub fn difference(&self, other: &SweepHeader, ignore_shard: bool) -> Option<String> {
        let show = |s: &Option<String>| s.clone().unwrap_or_else(|| "none".into());
        let pairs = [
            (
                "file format",
                self.hotadvisor_sweep.to_string(),
                other.hotadvisor_sweep.to_string(),
            ),
            (
                "scenario sha256",
                self.scenario_sha256.clone(),
                other.scenario_sha256.clone(),
            ),
            ("grid id", self.grid_id.clone(), other.grid_id.clone()),
            (
                "point count",
                self.points.to_string(),
                other.points.to_string(),
            ),
            ("run length", self.run.clone(), other.run.clone()),
            (
                "hotadvisor version",
                self.tool_version.clone(),
                other.tool_version.clone(),
            ),
            (
                "shard",
                show(&self.shard),
                if ignore_shard {
                    show(&self.shard)
                } else {
                    show(&other.shard)
                },
            ),
        ];
        pairs
            .into_iter()
            .find(|(_, a, b)| a != b)
            .map(|(what, a, b)| {
                let extra = if what == "grid id" {
                    format!(" (grids `{}` and `{}`)", self.grid, other.grid)
                } else {
                    String::new()
                };
                let extra = if what == "scenario sha256" {
                    format!(" (scenarios `{}` and `{}`)", self.scenario, other.scenario)
                } else {
                    extra
                };
                format!("{what} differs: {a} against {b}{extra}")
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_length_flags() {
        assert_eq!(
            RunLength::from_flags("reduced", None, None).unwrap(),
            RunLength::Reduced
        );
        assert_eq!(
            RunLength::from_flags("FULL", None, None).unwrap(),
            RunLength::Full
        );
        assert_eq!(
            RunLength::from_flags("full", Some(1.0), Some(0.5))
                .unwrap()
                .describe(),
            "settle=1,averaging=0.5"
        );
        assert!(RunLength::from_flags("long", None, None).is_err());
        assert!(RunLength::from_flags("reduced", Some(1.0), None).is_err());
        assert!(RunLength::from_flags("reduced", Some(1.0), Some(0.0)).is_err());
    }
}
