//! WITSML unit-of-measure (`uom`) conversion to SI for the quantities hotadvisor reads.
//! Spellings follow the Energistics unit dictionary used by WITSML 1.4.1.1 (`m`, `ft`, `in`,
//! `rad`, `dega`, `N`, `kN`, `kgf`, `lbf`, `N.m`, `kg/m3`, `m3/s`, `c/s`, `rpm`, …).

use std::f64::consts::PI;

/// What a value measures (its SI unit in brackets).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UomQuantity {
    /// Depth, length, diameter [m].
    Length,
    /// Inclination, azimuth [rad].
    Angle,
    /// Dogleg severity, build and turn rates [rad/m].
    AnglePerLength,
    /// Hook load, weight on bit [N].
    Force,
    /// Torque [N·m].
    Torque,
    /// Mud density [kg/m³].
    Density,
    /// Flow rate [m³/s].
    FlowRate,
    /// Rotary speed [rev/s].
    RotaryFrequency,
    /// Mass per unit length of pipe [kg/m].
    LinearMass,
    /// Pressure, yield strength [Pa].
    Pressure,
}

const FT: f64 = 0.3048;
const INCH: f64 = 0.0254;
const LBF: f64 = 4.448_221_615_260_5;
const KGF: f64 = 9.806_65;
const DEG: f64 = PI / 180.0;
const GAL_US: f64 = 3.785_411_784e-3;

impl UomQuantity {
    /// Name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            UomQuantity::Length => "a length",
            UomQuantity::Angle => "an angle",
            UomQuantity::AnglePerLength => "an angle per length",
            UomQuantity::Force => "a force",
            UomQuantity::Torque => "a torque",
            UomQuantity::Density => "a density",
            UomQuantity::FlowRate => "a flow rate",
            UomQuantity::RotaryFrequency => "a rotary speed",
            UomQuantity::LinearMass => "a mass per length",
            UomQuantity::Pressure => "a pressure",
        }
    }

    /// The accepted spellings and their factors to SI.
    fn table(self) -> &'static [(&'static str, f64)] {
        match self {
            UomQuantity::Length => &[
                ("m", 1.0),
                ("km", 1e3),
                ("cm", 1e-2),
                ("mm", 1e-3),
                ("ft", FT),
                ("ftUS", 1200.0 / 3937.0),
                ("in", INCH),
            ],
            UomQuantity::Angle => &[("rad", 1.0), ("dega", DEG), ("deg", DEG)],
            UomQuantity::AnglePerLength => &[
                ("rad/m", 1.0),
                ("dega/m", DEG),
                ("dega/30m", DEG / 30.0),
                ("dega/100ft", DEG / (100.0 * FT)),
                ("dega/30ft", DEG / (30.0 * FT)),
                ("dega/ft", DEG / FT),
            ],
            UomQuantity::Force => &[
                ("N", 1.0),
                ("kN", 1e3),
                ("MN", 1e6),
                ("kgf", KGF),
                ("tonf[metric]", 1e3 * KGF),
                ("lbf", LBF),
                ("klbf", 1e3 * LBF),
                ("1000 lbf", 1e3 * LBF),
            ],
            UomQuantity::Torque => &[
                ("N.m", 1.0),
                ("kN.m", 1e3),
                ("ft.lbf", FT * LBF),
                ("kft.lbf", 1e3 * FT * LBF),
            ],
            UomQuantity::Density => &[
                ("kg/m3", 1.0),
                ("g/cm3", 1e3),
                ("sg", 1e3),
                ("lbm/galUS", 0.453_592_37 / GAL_US),
                ("ppg", 0.453_592_37 / GAL_US),
            ],
            UomQuantity::FlowRate => &[
                ("m3/s", 1.0),
                ("m3/min", 1.0 / 60.0),
                ("m3/h", 1.0 / 3600.0),
                ("L/s", 1e-3),
                ("L/min", 1e-3 / 60.0),
                ("galUS/min", GAL_US / 60.0),
                ("gpm", GAL_US / 60.0),
            ],
            UomQuantity::RotaryFrequency => &[
                ("c/s", 1.0),
                ("Hz", 1.0),
                ("rpm", 1.0 / 60.0),
                ("c/min", 1.0 / 60.0),
                ("rad/s", 1.0 / (2.0 * PI)),
            ],
            UomQuantity::LinearMass => &[("kg/m", 1.0), ("lbm/ft", 0.453_592_37 / FT)],
            UomQuantity::Pressure => &[
                ("Pa", 1.0),
                ("kPa", 1e3),
                ("MPa", 1e6),
                ("bar", 1e5),
                ("psi", LBF / (INCH * INCH)),
            ],
        }
    }

    /// Factor from `uom` to SI, or `None` for a unit not accepted for this quantity.
    pub fn factor(self, uom: &str) -> Option<f64> {
        let uom = uom.trim();
        self.table()
            .iter()
            .find(|(name, _)| *name == uom)
            .map(|(_, f)| *f)
    }

    /// The accepted spellings, comma separated (for messages).
    pub fn accepted(self) -> String {
        self.table()
            .iter()
            .map(|(name, _)| *name)
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_against_definitions() {
        assert_eq!(UomQuantity::Length.factor("ft"), Some(0.3048));
        assert_eq!(UomQuantity::Force.factor("kgf"), Some(9.80665));
        let dls = UomQuantity::AnglePerLength.factor("dega/30m").unwrap();
        assert!((dls * 30.0 - 1f64.to_radians()).abs() < 1e-15);
        let ppg = UomQuantity::Density.factor("ppg").unwrap();
        assert!((ppg - 119.826_427).abs() < 1e-5);
        assert_eq!(UomQuantity::RotaryFrequency.factor("rpm"), Some(1.0 / 60.0));
        assert_eq!(UomQuantity::Force.factor("furlong"), None);
    }
}
