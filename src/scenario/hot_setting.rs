//! The setting of the HOTs in a string (MODEL.md Sections 9–11 and 15): what the optimizer
//! searches, a sweep point runs, a plan recommends and the scenario's `[hot]` table gives
//! ([`super::Hot::setting`]). One type, each value with its [`ValueLimit`].

use super::Scenario;
use crate::limits::{ValueLimit, FREQUENCY_HZ, HOT_AMPLITUDE_N, HOT_PLACEMENT_M};
use crate::units::Dimension;
use serde::{Deserialize, Serialize};

/// The values of a setting a user names (a sweep's `--grid amplitude=…`, `compare --at
/// placement=…`, a points file's columns, the optimizer's box): the name, how a value written
/// with a unit is read, and its limit.
pub const SETTING_VALUES: [(&str, Dimension, &ValueLimit); 3] = [
    ("amplitude", Dimension::Force, &HOT_AMPLITUDE_N),
    ("frequency", Dimension::Frequency, &FREQUENCY_HZ),
    ("placement", Dimension::Length, &HOT_PLACEMENT_M),
];

/// The dimension and limit of setting value `name` (`amplitude`, `frequency`, `placement`).
pub fn setting_value(name: &str) -> Option<(Dimension, &'static ValueLimit)> {
    SETTING_VALUES
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|&(_, dimension, limit)| (dimension, limit))
}

/// A HOT setting: amplitude, frequency and placement (SI). With several tools (MODEL.md
/// Section 15) the amplitude is tool 1's (the others' scale with it from the scenario's own,
/// `analysis::further_amplitudes_n`), the frequency every tool's, `placement_m` tool 1's and
/// `further_placements_m` the others', bit first.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HotSetting {
    /// Force amplitude Fa (N).
    pub amplitude_n: f64,
    /// Frequency f (Hz).
    pub frequency_hz: f64,
    /// Distance from the bit to the tool's lower end D (m).
    pub placement_m: f64,
    /// Distance from the bit to the lower end of tools 2 and 3 (m); empty for one tool.
    #[serde(default, skip_serializing_if = "FurtherPlacements::is_empty")]
    pub further_placements_m: FurtherPlacements,
}

/// The placements of tools 2 and 3 (m from the bit), kept in a fixed array so a
/// [`HotSetting`] stays `Copy`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(try_from = "Vec<f64>", into = "Vec<f64>")]
pub struct FurtherPlacements([Option<f64>; 2]);

impl FurtherPlacements {
    /// The placements given (at most two; `None` beyond that).
    pub fn new(placements_m: &[f64]) -> Option<FurtherPlacements> {
        let mut out = [None; 2];
        if placements_m.len() > out.len() {
            return None;
        }
        for (slot, &d) in out.iter_mut().zip(placements_m) {
            *slot = Some(d);
        }
        Some(FurtherPlacements(out))
    }

    /// The placements, bit first.
    pub fn to_vec(&self) -> Vec<f64> {
        self.0.iter().flatten().copied().collect()
    }

    /// No further tool.
    pub fn is_empty(&self) -> bool {
        self.0[0].is_none()
    }
}

impl TryFrom<Vec<f64>> for FurtherPlacements {
    type Error = String;
    fn try_from(v: Vec<f64>) -> Result<Self, String> {
        FurtherPlacements::new(&v).ok_or_else(|| {
            format!(
                "{} further placements: a string carries at most three HOTs",
                v.len()
            )
        })
    }
}

impl From<FurtherPlacements> for Vec<f64> {
    fn from(p: FurtherPlacements) -> Vec<f64> {
        p.to_vec()
    }
}

impl HotSetting {
    /// One tool's setting.
    pub fn single(amplitude_n: f64, frequency_hz: f64, placement_m: f64) -> HotSetting {
        HotSetting {
            amplitude_n,
            frequency_hz,
            placement_m,
            further_placements_m: FurtherPlacements::default(),
        }
    }

    /// The setting with the scenario's further tools where it gives none (MODEL.md Section
    /// 15): they move with tool 1, keeping the scenario's spacing. One-tool scenarios and
    /// settings that place every tool are unchanged.
    pub fn with_scenario_tools(self, scenario: &Scenario) -> HotSetting {
        let own = &scenario.hot.setting;
        if !self.further_placements_m.is_empty() || own.further_placements_m.is_empty() {
            return self;
        }
        let shift_m = self.placement_m - own.placement_m;
        let further: Vec<f64> = own
            .further_placements_m
            .to_vec()
            .into_iter()
            .map(|d| d + shift_m)
            .collect();
        HotSetting {
            further_placements_m: FurtherPlacements::new(&further).unwrap_or_default(),
            ..self
        }
    }

    /// Every tool's placement (m from the bit), bit first.
    pub fn placements_m(&self) -> Vec<f64> {
        std::iter::once(self.placement_m)
            .chain(self.further_placements_m.to_vec())
            .collect()
    }
}
