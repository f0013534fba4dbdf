//! The plausibility rules of MODEL.md 16.1: a sample whose bit depth is negative, deeper than
//! the hole depth by more than `hole_depth_tolerance_m`, or beyond the survey's last station
//! is dropped before the states and readings are found (so no reading is taken from it),
//! counted per rule with the first line named. A missing bit depth is not a rule's case: the
//! states name the missing curve.

use super::options::MonitorOptions;
use super::words::Quantities;
use crate::measured::rig_log::{RigCurve, RigLog};
use serde::Serialize;

/// Why a sample is dropped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Implausible {
    /// The bit above the rotary table.
    NegativeBitDepth,
    /// The bit deeper than the hole by more than the tolerance.
    BelowHoleBottom,
    /// The bit deeper than the survey's last station.
    BeyondSurvey,
}

impl Implausible {
    /// Every rule, in report order.
    pub const ALL: [Implausible; 3] = [
        Implausible::NegativeBitDepth,
        Implausible::BelowHoleBottom,
        Implausible::BeyondSurvey,
    ];

    /// The rule in words about the well.
    pub fn describe(self) -> &'static str {
        match self {
            Implausible::NegativeBitDepth => {
                "a negative bit depth (the bit above the rotary table)"
            }
            Implausible::BelowHoleBottom => {
                "a bit depth deeper than the hole depth by more than the tolerance"
            }
            Implausible::BeyondSurvey => "a bit depth beyond the survey's last station",
        }
    }
}

/// The samples dropped under one rule.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DroppedSamples {
    /// The rule.
    pub rule: Implausible,
    /// How many samples.
    pub count: usize,
    /// "file, line N" of the first.
    pub first: String,
    /// The first one's bit depth (m MD).
    pub first_bit_md_m: f64,
}

/// The rule row `row` of `log` breaks, if any, with the survey ending at `survey_end_m`.
pub fn implausible(
    log: &RigLog,
    row: usize,
    survey_end_m: f64,
    options: &MonitorOptions,
) -> Option<Implausible> {
    let bit = log.value(RigCurve::BitDepth, row);
    let hole = log.value(RigCurve::HoleDepth, row);
    if bit < 0.0 {
        Some(Implausible::NegativeBitDepth)
    } else if bit > survey_end_m {
        Some(Implausible::BeyondSurvey)
    } else if bit > hole + options.hole_depth_tolerance_m {
        Some(Implausible::BelowHoleBottom)
    } else {
        None
    }
}

/// Counts the dropped samples per rule, in the order of their first.
pub fn count(dropped: &mut Vec<DroppedSamples>, rule: Implausible, log: &RigLog, row: usize) {
    match dropped.iter_mut().find(|d| d.rule == rule) {
        Some(d) => d.count += 1,
        None => dropped.push(DroppedSamples {
            rule,
            count: 1,
            first: log.place(row),
            first_bit_md_m: log.value(RigCurve::BitDepth, row),
        }),
    }
}

/// One line per rule, the depth shown by `q`: "dropped 10 samples with a negative bit depth
/// (...), the first at FILE, line N (bit depth -14.3 m MD)".
pub fn describe(dropped: &[DroppedSamples], q: &dyn Quantities) -> Vec<String> {
    dropped
        .iter()
        .map(|d| {
            format!(
                "dropped {} sample(s) with {}, the first at {} (bit depth {})",
                d.count,
                d.rule.describe(),
                d.first,
                q.depth(d.first_bit_md_m)
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_rule_on_its_own_sample() {
        let text = "time_s,bit_depth_m,hole_depth_m\n0,-1.6,2000\n10,1000,2000\n20,2003,2000\n30,1e12,2000\n40,,2000\n";
        let log = crate::measured::rig_log::parse_rig_csv(text, "a.csv").unwrap();
        let o = MonitorOptions::default();
        let rules: Vec<_> = (0..log.len())
            .map(|i| implausible(&log, i, 3000.0, &o))
            .collect();
        assert_eq!(
            rules,
            [
                Some(Implausible::NegativeBitDepth),
                None,
                Some(Implausible::BelowHoleBottom),
                Some(Implausible::BeyondSurvey),
                None
            ]
        );
    }
}
