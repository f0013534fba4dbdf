//! Why a candidate HOT setting is infeasible (MODEL.md Sections 9–10), as data: the optimizer
//! counts rejections by kind, the pages print them with [`std::fmt::Display`].

use crate::analysis::EvaluationError;
use serde::{Serialize, Serializer};
use std::fmt;

/// One reason a candidate is infeasible. Serialises as its sentence.
#[derive(Debug, Clone, PartialEq)]
pub enum Rejection {
    /// The HOT cannot go there, or the mesh cannot be built.
    Placement(EvaluationError),
    /// The reduced run failed.
    Run(EvaluationError),
    /// The WOB fluctuation ratio (dimensionless) is above the scenario's limit.
    WobFluctuation {
        /// The run's WOB fluctuation ratio.
        ratio: f64,
        /// The limit it exceeds.
        limit: f64,
    },
    /// The frequency lies within the resonance margin of a mode that couples the HOT to the
    /// bit (MODEL.md Section 9).
    Resonance {
        /// The HOT frequency (Hz).
        frequency_hz: f64,
        /// The rule's relative margin (dimensionless, 0.05 = ±5 %).
        relative_margin: f64,
        /// The strongly coupled mode it is near (Hz).
        mode_hz: Option<f64>,
        /// That mode's coupling |φ(bit)|·|φ(HOT)|.
        coupling: f64,
    },
}

/// The kinds the optimizer counts rejections by, in the words of its summary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RejectionKind {
    /// [`Rejection::WobFluctuation`].
    WobFluctuation,
    /// [`Rejection::Resonance`].
    Resonance,
    /// [`Rejection::Placement`] or [`Rejection::Run`].
    Failed,
}

impl Rejection {
    /// The kind it is counted as.
    pub fn kind(&self) -> RejectionKind {
        match self {
            Rejection::WobFluctuation { .. } => RejectionKind::WobFluctuation,
            Rejection::Resonance { .. } => RejectionKind::Resonance,
            Rejection::Placement(_) | Rejection::Run(_) => RejectionKind::Failed,
        }
    }
}

impl fmt::Display for Rejection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Rejection::Placement(e) => write!(f, "cannot place the HOT: {e}"),
            Rejection::Run(e) => write!(f, "the run failed: {e}"),
            Rejection::WobFluctuation { ratio, limit } => {
                write!(f, "WOB fluctuation {ratio:.3} above the limit {limit}")
            }
            Rejection::Resonance {
                frequency_hz,
                relative_margin,
                mode_hz,
                coupling,
            } => write!(
                f,
                "{frequency_hz:.2} Hz is within {:.0} % of the {:.2} Hz mode that couples the HOT to the bit (coupling {coupling:.2})",
                100.0 * relative_margin,
                mode_hz.unwrap_or(f64::NAN),
            ),
        }
    }
}

impl fmt::Display for RejectionKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RejectionKind::WobFluctuation => "WOB fluctuation above the limit",
            RejectionKind::Resonance => "frequency near a mode coupling the HOT to the bit",
            RejectionKind::Failed => "run or placement failed",
        })
    }
}

/// Serialised as its sentence, the text the reports have always shown.
impl Serialize for Rejection {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

/// Serialised as its summary words.
impl Serialize for RejectionKind {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sentences_and_kinds() {
        let wob = Rejection::WobFluctuation {
            ratio: 0.1834,
            limit: 0.15,
        };
        assert_eq!(
            wob.to_string(),
            "WOB fluctuation 0.183 above the limit 0.15"
        );
        assert_eq!(wob.kind(), RejectionKind::WobFluctuation);
        let mode = Rejection::Resonance {
            frequency_hz: 16.5,
            relative_margin: 0.05,
            mode_hz: Some(16.213),
            coupling: 0.187,
        };
        assert_eq!(
            mode.to_string(),
            "16.50 Hz is within 5 % of the 16.21 Hz mode that couples the HOT to the bit (coupling 0.19)"
        );
        assert_eq!(
            serde_json::to_string(&mode.kind()).unwrap(),
            "\"frequency near a mode coupling the HOT to the bit\""
        );
    }
}
