//! The constraints of a HOT setting (MODEL.md Sections 9–10) as data: each knows its slack
//! (how close it is to binding), the penalty the search subtracts from the score when it is
//! violated, and the [`Rejection`] it gives. The optimizer, the section plan's binding
//! constraint and the pages all read these; a new constraint (the pump window, the buckling of
//! a tool) is one new variant with its three arms.

use super::Rejection;
use serde::Serialize;

/// Score taken off any point that violates a constraint, before the part that grows with the
/// violation (DR fraction, 0.2 = 20 pp): a violated point then ranks below every feasible
/// point with at least −20 % DR however small the violation, so the search is drawn back into
/// the feasible region instead of creeping along its edge.
pub const VIOLATION_STEP: f64 = 0.2;

/// Score taken off per unit of WOB fluctuation ratio above the limit (DR fraction per unit of
/// ratio): 2.0, so 0.05 over the usual 0.15 limit costs 10 pp beside the step, steeper than
/// the DR a stronger (more fluctuating) setting gains.
pub const WOB_FLUCTUATION_SLOPE: f64 = 2.0;

/// Score taken off per unit of relative resonance margin short of the required one (DR
/// fraction per unit of margin): 1.0.
pub const RESONANCE_SLOPE: f64 = 1.0;

/// One constraint of a candidate, with its numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "constraint", rename_all = "snake_case")]
pub enum Constraint {
    /// The WOB fluctuation ratio (dimensionless) against the scenario's limit.
    WobFluctuation {
        /// The run's WOB fluctuation ratio.
        ratio: f64,
        /// The limit (`optimize.wob_fluctuation_limit`).
        limit: f64,
    },
    /// The relative distance of the HOT frequency to the nearest mode that couples the HOT
    /// to the bit, against the required margin (MODEL.md Section 9).
    Resonance {
        /// The HOT frequency (Hz).
        frequency_hz: f64,
        /// The relative distance `min |f − fn|/fn` (∞ when no mode couples).
        margin: f64,
        /// The required relative margin (`optimize.resonance_margin`, 0.05 = ±5 %).
        required: f64,
        /// The strongly coupled mode nearest the frequency (Hz).
        mode_hz: Option<f64>,
        /// That mode's coupling |φ(bit)|·|φ(HOT)|.
        coupling: f64,
        /// Whether the rule is violated (also for an invalid frequency, MODEL.md 9).
        violates: bool,
    },
}

impl Constraint {
    /// Relative slack, negative when violated: WOB fluctuation `1 − ratio/limit`, resonance
    /// `margin/required − 1`. The smallest one over a plan's depths is its binding constraint.
    pub fn slack(&self) -> f64 {
        match *self {
            Constraint::WobFluctuation { ratio, limit } => 1.0 - ratio / limit,
            Constraint::Resonance {
                margin, required, ..
            } => margin / required - 1.0,
        }
    }

    /// What the search subtracts from the score (0 when the constraint holds):
    /// [`VIOLATION_STEP`] plus the slope times the violation.
    pub fn penalty(&self) -> f64 {
        match *self {
            Constraint::WobFluctuation { ratio, limit } if ratio > limit => {
                VIOLATION_STEP + WOB_FLUCTUATION_SLOPE * (ratio - limit)
            }
            Constraint::Resonance {
                margin,
                required,
                violates: true,
                ..
            } if margin.is_finite() => VIOLATION_STEP + RESONANCE_SLOPE * (required - margin),
            _ => 0.0,
        }
    }

    /// The rejection it gives when violated.
    pub fn rejection(&self) -> Option<Rejection> {
        match *self {
            Constraint::WobFluctuation { ratio, limit } => {
                (ratio > limit).then_some(Rejection::WobFluctuation { ratio, limit })
            }
            Constraint::Resonance {
                frequency_hz,
                required,
                mode_hz,
                coupling,
                violates,
                ..
            } => violates.then_some(Rejection::Resonance {
                frequency_hz,
                relative_margin: required,
                mode_hz,
                coupling,
            }),
        }
    }
}

/// The constraint with the least slack and what it was found at (a plan's depth), the first
/// of equals; `None` when no slack compares below +∞ (none given, or every one ∞ or NaN).
pub fn binding<T>(
    constraints: impl IntoIterator<Item = (T, Constraint)>,
) -> Option<(T, Constraint)> {
    let mut best: Option<(f64, T, Constraint)> = None;
    for (at, c) in constraints {
        let slack = c.slack();
        if slack < best.as_ref().map_or(f64::INFINITY, |b| b.0) {
            best = Some((slack, at, c));
        }
    }
    best.map(|(_, at, c)| (at, c))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slack_penalty_and_rejection_of_each_constraint() {
        let wob = Constraint::WobFluctuation {
            ratio: 0.2,
            limit: 0.15,
        };
        assert!((wob.slack() - (1.0 - 0.2 / 0.15)).abs() < 1e-15);
        assert!((wob.penalty() - (0.2 + 2.0 * 0.05)).abs() < 1e-15);
        assert_eq!(
            wob.rejection().map(|r| r.kind()),
            Some(crate::optimize::RejectionKind::WobFluctuation)
        );
        let held = Constraint::WobFluctuation {
            ratio: 0.1,
            limit: 0.15,
        };
        assert_eq!((held.penalty(), held.rejection()), (0.0, None));
        let near = Constraint::Resonance {
            frequency_hz: 16.0,
            margin: 0.02,
            required: 0.05,
            mode_hz: Some(16.3),
            coupling: 0.3,
            violates: true,
        };
        assert!((near.slack() - (0.02 / 0.05 - 1.0)).abs() < 1e-15);
        assert!((near.penalty() - (0.2 + 0.03)).abs() < 1e-15);
        assert!(near.rejection().is_some());
        // The binding one is the least slack: the resonance here (−0.6 against −0.33).
        assert_eq!(binding([(1, wob), (2, near), (3, held)]), Some((2, near)));
        assert_eq!(binding(Vec::<(usize, Constraint)>::new()), None);
    }
}
