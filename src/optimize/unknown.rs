//! The inputs the model does not know (MODEL.md Section 10.1) as data: each [`Unknown`] at a
//! value applies itself to a scenario (what the string and the wellbore are), to a run spec
//! (how the run is made) or to the setting (the force the tools deliver), so the band and the
//! sensitivity vary them all the same way. A new unknown (the tortuosity phase of MODEL.md
//! 2.1) is one new variant here: its [`Unknown::applies_to`] arm, its arm in
//! [`UnknownAt::apply_to_scenario`], [`UnknownAt::apply_to_spec`] or
//! [`UnknownAt::apply_to_setting`] and its label.

use crate::dynamics::{ExcitationMode, FrictionScheme, RunSpec};
use crate::friction::{Empirical, EmpiricalReading};
use crate::scenario::{HotSetting, Scenario, UNKNOWN_NAMES};
use serde::{Serialize, Serializer};
use std::fmt;

/// One unknown of MODEL.md Section 10.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Unknown {
    /// The open-hole field friction factor (dimensionless).
    FrictionFactorOpenHole,
    /// The cased-hole field friction factor (dimensionless).
    FrictionFactorCased,
    /// The Dahl pre-sliding distance δ0 (m), under the Dahl-based schemes.
    PreslidingDistance,
    /// Every HOT's equivalent spring stiffness κ (N/m).
    HotSpring,
    /// The mass-proportional damping α (1/s).
    Damping,
    /// How the HOT force enters the string (`external` or `pair`).
    Excitation,
    /// Which reading of the lab vibration table the empirical law is fitted to (dr+empirical
    /// only; MODEL.md Section 12).
    EmpiricalReading,
    /// The tortuosity's phase φ (deg), where tortuosity is on (MODEL.md 2.1).
    TortuosityPhase,
    /// A factor η on the force every tool delivers (dimensionless; 1 = the force it is set
    /// to), an unknown where `[optimize.unknowns]` states its range (`calibrate hot --fit
    /// force`, MODEL.md 16.1).
    HotForceFactor,
}

impl Unknown {
    /// Its name in `[optimize.unknowns]` and the JSON (`delta0`, `hot_spring`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Unknown::FrictionFactorOpenHole => "friction_factor_open_hole",
            Unknown::FrictionFactorCased => "friction_factor_cased",
            Unknown::PreslidingDistance => "delta0",
            Unknown::HotSpring => "hot_spring",
            Unknown::Damping => "damping",
            Unknown::Excitation => "excitation",
            Unknown::EmpiricalReading => "empirical_reading",
            Unknown::TortuosityPhase => "tortuosity_phase",
            Unknown::HotForceFactor => "hot_force_factor",
        }
    }

    /// The unit its values are shown in (`mm` for δ0; [`UNKNOWN_NAMES`] for the table's
    /// unknowns, `deg` for the phase, empty for a choice or a factor).
    pub fn unit(self) -> &'static str {
        match self {
            Unknown::TortuosityPhase => "deg",
            u => UNKNOWN_NAMES
                .iter()
                .find(|n| n.0 == u.name())
                .map_or("", |n| n.1),
        }
    }

    /// The factor from its shown unit to SI (1e-3 for δ0 in mm; 1 otherwise).
    pub fn to_si(self) -> f64 {
        UNKNOWN_NAMES
            .iter()
            .find(|n| n.0 == self.name())
            .map_or(1.0, |n| n.2)
    }

    /// Whether the unknown exists under `scheme` (δ0 only with a Dahl law, the reading only
    /// with the empirical law; the others under every scheme).
    pub fn applies_to(self, scheme: FrictionScheme) -> bool {
        match self {
            Unknown::PreslidingDistance => {
                matches!(scheme, FrictionScheme::Dahl | FrictionScheme::DrDahl)
            }
            Unknown::EmpiricalReading => scheme == FrictionScheme::DrEmpirical,
            Unknown::FrictionFactorOpenHole
            | Unknown::FrictionFactorCased
            | Unknown::HotSpring
            | Unknown::Damping
            | Unknown::Excitation
            | Unknown::TortuosityPhase
            | Unknown::HotForceFactor => true,
        }
    }
}

/// The value an unknown is set to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum UnknownValue {
    /// A number in the unknown's SI unit.
    Number(f64),
    /// An excitation mode.
    Excitation(ExcitationMode),
    /// A reading of the lab vibration table.
    Reading(EmpiricalReading),
}

/// One unknown at one value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnknownAt {
    /// Which unknown.
    pub unknown: Unknown,
    /// Its value.
    pub value: UnknownValue,
}

impl UnknownAt {
    /// Whether applying it changes the scenario (the string or the wellbore), so the model
    /// must be built again; otherwise only the run spec changes.
    pub fn changes_scenario(&self) -> bool {
        matches!(
            self.unknown,
            Unknown::FrictionFactorOpenHole
                | Unknown::FrictionFactorCased
                | Unknown::HotSpring
                | Unknown::TortuosityPhase
        )
    }

    /// Set the unknown in the scenario when it lives there (the field friction factors, κ);
    /// otherwise, or for a value of the wrong kind, nothing changes.
    pub fn apply_to_scenario(&self, scenario: &mut Scenario) {
        match (self.unknown, self.value) {
            (Unknown::FrictionFactorOpenHole, UnknownValue::Number(mu)) => {
                scenario.set_field_factor(false, mu);
            }
            (Unknown::FrictionFactorCased, UnknownValue::Number(mu)) => {
                scenario.set_field_factor(true, mu);
            }
            // Decision: one κ for every tool of the string (the tools of one plan are one
            // model; a tool sheet gives one spring).
            (Unknown::HotSpring, UnknownValue::Number(k)) => {
                scenario.hot.stiffness_n_per_m = k;
                for tool in &mut scenario.hot.further {
                    tool.stiffness_n_per_m = k;
                }
            }
            // The phase only moves where the doglegs fall: the tortuosity that loaded is
            // valid at any phase, so the rebuild does not fail (and a scenario without
            // tortuosity stays as it is).
            (Unknown::TortuosityPhase, UnknownValue::Number(phase_deg)) => {
                if let Ok(s) = scenario.with_tortuosity_phase_deg(phase_deg) {
                    *scenario = s;
                }
            }
            _ => {}
        }
    }

    /// Scale the setting's force when the unknown is the force factor η (every tool's
    /// amplitude × η: the tools of one setting share one amplitude); otherwise, or for a
    /// value of the wrong kind, nothing changes.
    pub fn apply_to_setting(&self, setting: &mut HotSetting) {
        if let (Unknown::HotForceFactor, UnknownValue::Number(eta)) = (self.unknown, self.value) {
            setting.amplitude_n *= eta;
        }
    }

    /// Set the unknown in the run spec when it lives there (δ0, α, the excitation, the
    /// empirical reading); otherwise, or for a value of the wrong kind, nothing changes.
    pub fn apply_to_spec(&self, spec: &mut RunSpec) {
        match (self.unknown, self.value) {
            (Unknown::PreslidingDistance, UnknownValue::Number(d)) => {
                spec.friction.dahl.presliding_distance_m = d;
            }
            (Unknown::Damping, UnknownValue::Number(alpha)) => spec.damping_alpha_per_s = alpha,
            (Unknown::Excitation, UnknownValue::Excitation(mode)) => spec.excitation = mode,
            (Unknown::EmpiricalReading, UnknownValue::Reading(reading)) => {
                spec.friction.empirical = Empirical::for_reading(reading);
                spec.friction.empirical_reading = reading;
            }
            _ => {}
        }
    }
}

/// The label the band's variants have always had in pages and JSON (`δ0 0.05 mm`,
/// `external`, `empirical as printed`, ...).
impl fmt::Display for UnknownAt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.unknown, self.value) {
            (Unknown::PreslidingDistance, UnknownValue::Number(d)) => {
                write!(f, "δ0 {:.2} mm", d * 1e3)
            }
            (Unknown::FrictionFactorOpenHole, UnknownValue::Number(mu)) => {
                write!(f, "open-hole friction factor {mu:.3}")
            }
            (Unknown::FrictionFactorCased, UnknownValue::Number(mu)) => {
                write!(f, "cased friction factor {mu:.3}")
            }
            (Unknown::HotSpring, UnknownValue::Number(k)) => write!(f, "κ {k:.3e} N/m"),
            (Unknown::Damping, UnknownValue::Number(alpha)) => write!(f, "α {alpha:.2} 1/s"),
            (Unknown::TortuosityPhase, UnknownValue::Number(phase)) => {
                write!(f, "tortuosity phase {phase:.0}°")
            }
            (Unknown::HotForceFactor, UnknownValue::Number(eta)) => {
                write!(f, "tool force × {eta:.2}")
            }
            (_, UnknownValue::Excitation(mode)) => f.write_str(mode.name()),
            (_, UnknownValue::Reading(reading)) => f.write_str(match reading {
                EmpiricalReading::AsPrinted => "empirical as printed",
                _ => "empirical scaled",
            }),
            (unknown, UnknownValue::Number(v)) => write!(f, "{unknown:?} {v}"),
        }
    }
}

/// One variant of the band: some unknowns at chosen values, the others at their base.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Variant {
    /// The unknowns set, in the order of the label.
    pub values: Vec<UnknownAt>,
}

impl Variant {
    /// The base: nothing varied.
    pub fn nominal() -> Variant {
        Variant::default()
    }

    /// `setting` with the variant's force factor applied (the setting itself without one).
    pub fn setting(&self, setting: HotSetting) -> HotSetting {
        let mut s = setting;
        for value in &self.values {
            value.apply_to_setting(&mut s);
        }
        s
    }

    /// `scenario` and `spec` with the variant's unknowns set: the scenario only when one of
    /// them changes it (`None`: the model of `scenario` stands).
    pub fn apply(&self, scenario: &Scenario, spec: &RunSpec) -> (Option<Scenario>, RunSpec) {
        let mut varied_spec = *spec;
        for value in &self.values {
            value.apply_to_spec(&mut varied_spec);
        }
        let varied = self
            .values
            .iter()
            .any(UnknownAt::changes_scenario)
            .then(|| {
                let mut s = scenario.clone();
                for value in &self.values {
                    value.apply_to_scenario(&mut s);
                }
                s
            });
        (varied, varied_spec)
    }
}

/// `nominal`, or the unknowns' labels joined by commas (`δ0 0.05 mm, external`).
impl fmt::Display for Variant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.values.is_empty() {
            return f.write_str("nominal");
        }
        for (i, value) in self.values.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{value}")?;
        }
        Ok(())
    }
}

/// Serialised as its label, the text the reports have always shown.
impl Serialize for Variant {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario() -> Scenario {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/well-xx1.toml");
        Scenario::from_path(&path).expect("well-xx1 loads")
    }

    fn at(unknown: Unknown, value: UnknownValue) -> UnknownAt {
        UnknownAt { unknown, value }
    }

    #[test]
    fn each_unknown_sets_what_it_names_and_nothing_else() {
        let base = scenario();
        let spec = RunSpec::reduced(&base);
        let n = UnknownValue::Number;
        let cases = [
            at(Unknown::FrictionFactorOpenHole, n(0.41)),
            at(Unknown::FrictionFactorCased, n(0.17)),
            at(Unknown::PreslidingDistance, n(0.3e-3)),
            at(Unknown::HotSpring, n(7e5)),
            at(Unknown::Damping, n(0.6)),
            at(
                Unknown::Excitation,
                UnknownValue::Excitation(ExcitationMode::Pair),
            ),
        ];
        for value in cases {
            let (varied, s) = Variant {
                values: vec![value],
            }
            .apply(&base, &spec);
            assert_eq!(varied.is_some(), value.changes_scenario(), "{value}");
            let v = varied.unwrap_or_else(|| base.clone());
            match value.unknown {
                Unknown::FrictionFactorOpenHole => assert_eq!(v.field_factor(false).mu, 0.41),
                Unknown::FrictionFactorCased => assert_eq!(v.field_factor(true).mu, 0.17),
                Unknown::PreslidingDistance => {
                    assert_eq!(s.friction.dahl.presliding_distance_m, 0.3e-3)
                }
                Unknown::HotSpring => assert_eq!(v.hot.stiffness_n_per_m, 7e5),
                Unknown::Damping => assert_eq!(s.damping_alpha_per_s, 0.6),
                Unknown::Excitation => assert_eq!(s.excitation, ExcitationMode::Pair),
                Unknown::EmpiricalReading | Unknown::TortuosityPhase | Unknown::HotForceFactor => {
                    unreachable!()
                }
            }
            // The spec changes only for the spec's unknowns.
            assert_eq!(s == spec, value.changes_scenario(), "{value}");
        }
        // A value of the wrong kind changes nothing.
        let wrong = at(
            Unknown::Damping,
            UnknownValue::Excitation(ExcitationMode::Pair),
        );
        let (varied, s) = Variant {
            values: vec![wrong],
        }
        .apply(&base, &spec);
        assert!(varied.is_none() && s == spec);
        // The force factor scales the setting's force and changes neither.
        let eta = Variant {
            values: vec![at(Unknown::HotForceFactor, n(0.6))],
        };
        let (varied, s) = eta.apply(&base, &spec);
        assert!(varied.is_none() && s == spec);
        let setting = eta.setting(base.hot.setting);
        assert_eq!(setting.amplitude_n, 0.6 * base.hot.setting.amplitude_n);
        assert_eq!(setting.placement_m, base.hot.setting.placement_m);
        assert_eq!(eta.to_string(), "tool force × 0.60");
    }

    #[test]
    fn labels_are_the_band_s_words() {
        let v = Variant {
            values: vec![
                at(Unknown::PreslidingDistance, UnknownValue::Number(0.05e-3)),
                at(
                    Unknown::Excitation,
                    UnknownValue::Excitation(ExcitationMode::External),
                ),
            ],
        };
        assert_eq!(v.to_string(), "δ0 0.05 mm, external");
        assert_eq!(Variant::nominal().to_string(), "nominal");
        assert_eq!(
            serde_json::to_string(&v).unwrap(),
            "\"δ0 0.05 mm, external\""
        );
        assert!(Unknown::PreslidingDistance.applies_to(FrictionScheme::DrDahl));
        assert!(!Unknown::PreslidingDistance.applies_to(FrictionScheme::Coulomb));
        assert!(Unknown::EmpiricalReading.applies_to(FrictionScheme::DrEmpirical));
        assert!(!Unknown::EmpiricalReading.applies_to(FrictionScheme::DrDahl));
    }
}
