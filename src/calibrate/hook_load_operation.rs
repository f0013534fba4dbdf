//! What the string was doing while hook loads were measured (MODEL.md Section 4): the
//! operation every hook-load fit and prediction is made for.

use crate::statics::TripMode;

/// What the string was doing while the hook loads were measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum HookLoadOperation {
    /// Running in (slacking off) off bottom: friction acts uphole, no WOB.
    SlackOff,
    /// Pulling out (picking up) off bottom: friction acts downhole, no WOB.
    PickUp,
    /// Sliding on bottom with the scenario's WOB.
    Sliding,
}

impl HookLoadOperation {
    /// The name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            HookLoadOperation::SlackOff => "slackoff",
            HookLoadOperation::PickUp => "pickup",
            HookLoadOperation::Sliding => "sliding",
        }
    }

    /// The statics trip mode (MODEL.md Section 4), with `wob_n` (N) for sliding.
    pub fn trip_mode(self, wob_n: f64) -> TripMode {
        match self {
            HookLoadOperation::SlackOff => TripMode::SlackOff,
            HookLoadOperation::PickUp => TripMode::PickUp,
            HookLoadOperation::Sliding => TripMode::Sliding { wob_n },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn operation_names_and_modes() {
        assert_eq!(HookLoadOperation::PickUp.name(), "pickup");
        assert_eq!(
            HookLoadOperation::Sliding.trip_mode(5.0),
            TripMode::Sliding { wob_n: 5.0 }
        );
        assert_eq!(
            HookLoadOperation::SlackOff.trip_mode(5.0),
            TripMode::SlackOff
        );
    }
}
