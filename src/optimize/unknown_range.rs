//! The unknowns of one run and their ranges (MODEL.md 10.1): each unknown the scheme has,
//! at its base (the run's own value) and the values the sensitivity and the band take, with
//! where the range came from: `[optimize.unknowns]` (a calibration's fragment merged into the
//! scenario, or the engineer's own range), else 10.1's default.

use super::unknown::{Unknown, UnknownAt, UnknownValue};
use crate::dynamics::{ExcitationMode, RunSpec};
use crate::friction::EmpiricalReading;
use crate::scenario::{Scenario, UnknownEntry};
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

/// The tortuosity phases the band takes where tortuosity is on (deg, MODEL.md 2.1 and 10.1).
pub const TORTUOSITY_PHASES_DEG: [f64; 4] = [0.0, 90.0, 180.0, 270.0];

/// Half-width of a planned field friction factor's default range (MODEL.md 10.1).
pub const FRICTION_FACTOR_HALF_WIDTH: f64 = 0.05;
/// Default δ0 range without a sound lab fit (m, MODEL.md 10.1).
pub const DELTA0_RANGE_M: (f64, f64) = (0.05e-3, 0.2e-3);
/// Default κ range without a tool sheet (N/m, MODEL.md 10.1).
pub const HOT_SPRING_RANGE_N_PER_M: (f64, f64) = (0.5e6, 5e6);
/// Default mass-proportional damping range (1/s, MODEL.md 10.1).
pub const DAMPING_RANGE_PER_S: (f64, f64) = (0.25, 1.0);

/// One unknown of a run with its range.
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownRange {
    /// Which unknown.
    pub unknown: Unknown,
    /// The run's own value.
    pub base: UnknownValue,
    /// The values the unknown takes one at a time: its two ends, low first (the four phases
    /// for the tortuosity phase).
    pub points: Vec<UnknownValue>,
    /// Where the range came from.
    pub source: String,
}

impl UnknownRange {
    /// The unknowns of `scenario` under `spec`'s scheme, in MODEL.md 10.1's order.
    pub fn of(scenario: &Scenario, spec: &RunSpec) -> Vec<UnknownRange> {
        let scheme = spec.friction.scheme;
        let stated = |name: &str| scenario.optimize.unknowns.iter().find(|e| e.name == name);
        let mut ranges = Vec::new();
        for (unknown, cased) in [
            (Unknown::FrictionFactorOpenHole, false),
            (Unknown::FrictionFactorCased, true),
        ] {
            let base = scenario.field_factor(cased).mu;
            let default = (
                (base - FRICTION_FACTOR_HALF_WIDTH).max(0.0),
                base + FRICTION_FACTOR_HALF_WIDTH,
                "the planned value ± 0.05 (MODEL.md 10.1)",
            );
            ranges.push(numeric(unknown, base, stated(unknown.name()), default));
        }
        if Unknown::PreslidingDistance.applies_to(scheme) {
            let (lo, hi) = DELTA0_RANGE_M;
            let default = (
                lo,
                hi,
                "MODEL.md 10.1 default 0.05–0.2 mm (no sound lab fit)",
            );
            let base = spec.friction.dahl.presliding_distance_m;
            let unknown = Unknown::PreslidingDistance;
            ranges.push(numeric(unknown, base, stated(unknown.name()), default));
        }
        let (lo, hi) = HOT_SPRING_RANGE_N_PER_M;
        let default = (
            lo,
            hi,
            "MODEL.md 10.1 default 0.5e6–5e6 N/m (no tool sheet)",
        );
        let base = scenario.hot.stiffness_n_per_m;
        ranges.push(numeric(
            Unknown::HotSpring,
            base,
            stated("hot_spring"),
            default,
        ));
        let (lo, hi) = DAMPING_RANGE_PER_S;
        let default = (lo, hi, "MODEL.md 10.1 default 0.25–1 1/s");
        let base = spec.damping_alpha_per_s;
        ranges.push(numeric(Unknown::Damping, base, stated("damping"), default));
        // Decision (MODEL.md 10.1 is silent): the force factor is an unknown only where its
        // range is stated (a `calibrate hot --fit force` fragment merged, or the engineer's),
        // around the base 1, the force the setting asks for, as every base is the run's own
        // value.
        if let Some(e) = stated(Unknown::HotForceFactor.name()) {
            ranges.push(UnknownRange {
                unknown: Unknown::HotForceFactor,
                base: UnknownValue::Number(1.0),
                points: vec![
                    UnknownValue::Number(e.low_si),
                    UnknownValue::Number(e.high_si),
                ],
                source: e.source.clone(),
            });
        }
        let modes = [ExcitationMode::External, ExcitationMode::Pair];
        ranges.push(UnknownRange {
            unknown: Unknown::Excitation,
            base: UnknownValue::Excitation(spec.excitation),
            points: modes.map(UnknownValue::Excitation).to_vec(),
            source: "MODEL.md 10.1: how the tool's force enters the string".to_string(),
        });
        if Unknown::EmpiricalReading.applies_to(scheme) {
            let readings = [EmpiricalReading::AsPrinted, EmpiricalReading::Scaled];
            ranges.push(UnknownRange {
                unknown: Unknown::EmpiricalReading,
                base: UnknownValue::Reading(spec.friction.empirical_reading),
                points: readings.map(UnknownValue::Reading).to_vec(),
                source: "MODEL.md 12: the lab table's velocity column read two ways".to_string(),
            });
        }
        if let Some(t) = scenario.tortuosity {
            ranges.push(UnknownRange {
                unknown: Unknown::TortuosityPhase,
                base: UnknownValue::Number(t.phase_deg),
                points: TORTUOSITY_PHASES_DEG.map(UnknownValue::Number).to_vec(),
                source: "MODEL.md 2.1: where the doglegs fall is not known before drilling"
                    .to_string(),
            });
        }
        ranges
    }

    /// The unknown at each of its one-at-a-time values.
    pub fn settings(&self) -> impl Iterator<Item = UnknownAt> + '_ {
        self.points.iter().map(|&value| UnknownAt {
            unknown: self.unknown,
            value,
        })
    }
}

/// A numeric unknown at `base` over the stated entry, else `default` (low, high, source).
fn numeric(
    unknown: Unknown,
    base: f64,
    entry: Option<&UnknownEntry>,
    default: (f64, f64, &str),
) -> UnknownRange {
    let (low, high, source) = match entry {
        Some(e) => (e.low_si, e.high_si, e.source.clone()),
        None => (default.0, default.1, default.2.to_string()),
    };
    UnknownRange {
        unknown,
        base: UnknownValue::Number(base),
        points: vec![UnknownValue::Number(low), UnknownValue::Number(high)],
        source,
    }
}

/// A value in the unknown's table unit (δ0 in mm): a JSON number, or the word of a choice.
pub(super) fn shown_value(unknown: Unknown, value: UnknownValue) -> serde_json::Value {
    match value {
        UnknownValue::Number(v) => serde_json::json!(v / unknown.to_si()),
        UnknownValue::Excitation(mode) => mode.name().into(),
        UnknownValue::Reading(EmpiricalReading::AsPrinted) => "as printed".into(),
        UnknownValue::Reading(_) => "scaled".into(),
    }
}

/// `{name, base, low, high, unit, source}`, the values in the table unit (δ0 in mm), low and
/// high the first and last of the one-at-a-time values.
impl Serialize for UnknownRange {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let u = self.unknown;
        let mut s = serializer.serialize_struct("UnknownRange", 6)?;
        s.serialize_field("name", u.name())?;
        s.serialize_field("base", &shown_value(u, self.base))?;
        let first = self.points.first().copied().unwrap_or(self.base);
        let last = self.points.last().copied().unwrap_or(self.base);
        s.serialize_field("low", &shown_value(u, first))?;
        s.serialize_field("high", &shown_value(u, last))?;
        s.serialize_field("unit", u.unit())?;
        s.serialize_field("source", &self.source)?;
        s.end()
    }
}
