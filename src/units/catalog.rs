//! The one unit catalogue (MODEL.md Section 1: SI inside, oilfield units accepted at the edges):
//! every unit hotadvisor reads, once, by the kind of quantity it measures, with its accepted
//! spellings and its factor to SI. Scenario quantities, survey / lab / measured column
//! suffixes, LAS curve units and WITSML `uom` attributes all look units up here.
//!
//! Lookup is exact first, then ASCII case-insensitive (`KLBF`, `FT` as LAS files write them);
//! within one kind no two spellings differ only by case, so the fallback is never ambiguous.
//! **Decision**: `tonne`, `tf`, `mt` and `kkgf` are the metric tonne-force (9806.65 N) when
//! a force is read; a bare `ton` is rejected as ambiguous (short ton or tonne).

use std::f64::consts::PI;

/// One international foot, m (exact by definition).
pub const FOOT_M: f64 = 0.3048;
/// One inch, m (exact by definition).
pub const INCH_M: f64 = 0.0254;
/// One pound-force, N (exact: 0.45359237 kg × 9.80665 m/s²).
pub const POUND_FORCE_N: f64 = 4.448_221_615_260_5;
/// One thousand pounds-force (klbf, kip), N.
pub const KILOPOUND_FORCE_N: f64 = 4_448.221_615_260_5;
/// One kilogram-force, N (exact: standard gravity 9.80665 m/s²).
pub const KILOGRAM_FORCE_N: f64 = 9.806_65;
/// One pound (avoirdupois), kg (exact by definition).
pub const POUND_KG: f64 = 0.453_592_37;
/// One US gallon, m³ (exact: 231 in³).
pub const US_GALLON_M3: f64 = 3.785_411_784e-3;
/// One thousand foot-pounds-force (kft·lbf), N·m.
pub const KILOFOOT_POUND_FORCE_NM: f64 = 1_355.817_948_331_4;
/// One degree, rad.
pub const DEGREE_RAD: f64 = PI / 180.0;

/// What a quantity measures: decides which units it accepts. The SI unit is in brackets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum QuantityKind {
    /// Depth, length, diameter (m).
    Length,
    /// Force: WOB, amplitude, hook load (N).
    Force,
    /// Mass per unit length of pipe (kg/m).
    LinearMass,
    /// Density (kg/m³).
    Density,
    /// Speed such as ROP or a sliding velocity (m/s).
    Velocity,
    /// Volumetric flow rate (m³/s).
    FlowRate,
    /// Pressure, elastic modulus, yield strength (Pa).
    Pressure,
    /// Torque (N·m).
    Torque,
    /// Inclination, azimuth (rad).
    Angle,
    /// Dogleg severity, build and turn rates (rad/m).
    AnglePerLength,
    /// Time (s).
    Time,
    /// Frequency and rotary speed (Hz = rev/s).
    Frequency,
    /// Spring stiffness (N/m).
    Stiffness,
    /// Mass (kg).
    Mass,
    /// Area, e.g. a nozzle total flow area (m²).
    Area,
    /// Dynamic viscosity, e.g. a mud's plastic viscosity (Pa·s).
    Viscosity,
    /// Power, e.g. a pump rating (W).
    Power,
}

impl QuantityKind {
    /// Every kind, in table order.
    pub const ALL: [QuantityKind; 17] = [
        QuantityKind::Length,
        QuantityKind::Force,
        QuantityKind::LinearMass,
        QuantityKind::Density,
        QuantityKind::Velocity,
        QuantityKind::FlowRate,
        QuantityKind::Pressure,
        QuantityKind::Torque,
        QuantityKind::Angle,
        QuantityKind::AnglePerLength,
        QuantityKind::Time,
        QuantityKind::Frequency,
        QuantityKind::Stiffness,
        QuantityKind::Mass,
        QuantityKind::Area,
        QuantityKind::Viscosity,
        QuantityKind::Power,
    ];

    /// The kind for messages, with its article: `a length`, `a force`.
    pub fn name(self) -> &'static str {
        match self {
            QuantityKind::Length => "a length",
            QuantityKind::Force => "a force",
            QuantityKind::LinearMass => "a mass per length",
            QuantityKind::Density => "a density",
            QuantityKind::Velocity => "a velocity",
            QuantityKind::FlowRate => "a flow rate",
            QuantityKind::Pressure => "a pressure",
            QuantityKind::Torque => "a torque",
            QuantityKind::Angle => "an angle",
            QuantityKind::AnglePerLength => "an angle per length",
            QuantityKind::Time => "a time",
            QuantityKind::Frequency => "a frequency or rotary speed",
            QuantityKind::Stiffness => "a stiffness",
            QuantityKind::Mass => "a mass",
            QuantityKind::Area => "an area",
            QuantityKind::Viscosity => "a viscosity",
            QuantityKind::Power => "a power",
        }
    }

    /// The units of this kind, SI unit first.
    pub fn units(self) -> impl Iterator<Item = &'static Unit> {
        UNITS.iter().filter(move |u| u.kind == self)
    }

    /// The unit a spelling names for this kind: exact match first, then ASCII
    /// case-insensitive; `None` for a spelling the table does not know for this kind.
    pub fn unit(self, spelling: &str) -> Option<&'static Unit> {
        let spelling = spelling.trim();
        self.units()
            .find(|u| u.symbols.contains(&spelling))
            .or_else(|| {
                self.units()
                    .find(|u| u.symbols.iter().any(|s| s.eq_ignore_ascii_case(spelling)))
            })
    }

    /// SI factor of a spelling for this kind (SI value = number × factor), `None` if unknown.
    pub fn factor(self, spelling: &str) -> Option<f64> {
        self.unit(spelling).map(|u| u.factor_to_si)
    }

    /// The SI unit of this kind (the first of the table).
    pub fn si_unit(self) -> &'static Unit {
        // Every kind has at least its SI unit in the table (checked by a test).
        self.units().next().unwrap_or(&UNITS[0])
    }

    /// The units' main symbols, comma separated, for messages (`m, km, cm, mm, ft, ftUS, in`).
    pub fn accepted(self) -> String {
        self.units()
            .map(|u| u.symbols[0])
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// One unit: the kind it measures, its spellings (the first is the one printed), its name in
/// messages, and its factor to SI (SI value = number × factor).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// What the unit measures.
    pub kind: QuantityKind,
    /// Accepted spellings; the first is the main symbol.
    pub symbols: &'static [&'static str],
    /// Plural name for messages: `metres`, `feet`, `degrees`.
    pub name: &'static str,
    /// SI value per one of this unit.
    pub factor_to_si: f64,
}

const fn unit(
    kind: QuantityKind,
    symbols: &'static [&'static str],
    name: &'static str,
    factor_to_si: f64,
) -> Unit {
    Unit {
        kind,
        symbols,
        name,
        factor_to_si,
    }
}

use QuantityKind as K;

/// Every unit, grouped by kind, SI unit first in each kind. Factors that are not exact by
/// definition keep the digits the scenario parser has always used, so results do not move.
#[rustfmt::skip]
pub const UNITS: &[Unit] = &[
    // Length [m]. `F` is the usual LAS abbreviation of feet; `ftUS` the US survey foot.
    unit(K::Length, &["m", "metre", "metres", "meter", "meters"], "metres", 1.0),
    unit(K::Length, &["km"], "kilometres", 1e3),
    unit(K::Length, &["cm"], "centimetres", 1e-2),
    unit(K::Length, &["mm"], "millimetres", 1e-3),
    unit(K::Length, &["ft", "f", "feet", "foot"], "feet", FOOT_M),
    unit(K::Length, &["ftUS"], "US survey feet", 1200.0 / 3937.0),
    unit(K::Length, &["in", "inch", "inches"], "inches", INCH_M),
    // Force [N].
    unit(K::Force, &["N", "newton", "newtons"], "newtons", 1.0),
    unit(K::Force, &["daN"], "decanewtons", 10.0),
    unit(K::Force, &["kN"], "kilonewtons", 1e3),
    unit(K::Force, &["kdaN"], "kilodecanewtons", 1e4),
    unit(K::Force, &["MN"], "meganewtons", 1e6),
    unit(K::Force, &["lbf"], "pounds-force", POUND_FORCE_N),
    unit(K::Force, &["klbf", "klb", "kip", "kips"], "kilopounds-force", KILOPOUND_FORCE_N),
    unit(K::Force, &["kgf"], "kilograms-force", KILOGRAM_FORCE_N),
    unit(K::Force, &["tf", "tonne", "mt", "kkgf"], "tonnes-force", 9_806.65),
    // Mass per length [kg/m].
    unit(K::LinearMass, &["kg/m"], "kilograms per metre", 1.0),
    unit(K::LinearMass, &["lb/ft", "ppf", "lbm/ft"], "pounds per foot", 1.488_163_943_569_554),
    // Density [kg/m³].
    unit(K::Density, &["kg/m3", "kg/m³"], "kilograms per cubic metre", 1.0),
    unit(K::Density, &["g/cm3", "g/cc", "g/cm³"], "grams per cubic centimetre", 1e3),
    unit(K::Density, &["sg"], "specific gravity", 1e3),
    unit(K::Density, &["ppg", "lb/gal", "lbm/gal"], "pounds per US gallon", 119.826_427_316_897),
    unit(K::Density, &["lb/ft3", "pcf"], "pounds per cubic foot", 16.018_463_373_960_1),
    // Velocity [m/s].
    unit(K::Velocity, &["m/s"], "metres per second", 1.0),
    unit(K::Velocity, &["mm/s"], "millimetres per second", 1e-3),
    unit(K::Velocity, &["m/h", "m/hr"], "metres per hour", 1.0 / 3600.0),
    unit(K::Velocity, &["m/min"], "metres per minute", 1.0 / 60.0),
    unit(K::Velocity, &["ft/h", "ft/hr"], "feet per hour", FOOT_M / 3600.0),
    unit(K::Velocity, &["ft/min"], "feet per minute", FOOT_M / 60.0),
    unit(K::Velocity, &["ft/s"], "feet per second", FOOT_M),
    // Flow rate [m³/s].
    unit(K::FlowRate, &["m3/s", "m³/s"], "cubic metres per second", 1.0),
    unit(K::FlowRate, &["m3/min", "m³/min"], "cubic metres per minute", 1.0 / 60.0),
    unit(K::FlowRate, &["m3/h", "m³/h"], "cubic metres per hour", 1.0 / 3600.0),
    unit(K::FlowRate, &["L/s", "l/s"], "litres per second", 1e-3),
    unit(K::FlowRate, &["L/min", "lpm"], "litres per minute", 1e-3 / 60.0),
    // 5e-11 below the exact 3.785411784e-3/60: kept, the golden outputs pin it.
    unit(K::FlowRate, &["gpm", "gal/min"], "US gallons per minute", 6.309_019_640_344e-5),
    unit(K::FlowRate, &["bbl/min", "bpm"], "barrels per minute", 42.0 * US_GALLON_M3 / 60.0),
    // Pressure [Pa].
    unit(K::Pressure, &["Pa"], "pascals", 1.0),
    unit(K::Pressure, &["kPa"], "kilopascals", 1e3),
    unit(K::Pressure, &["MPa"], "megapascals", 1e6),
    unit(K::Pressure, &["GPa"], "gigapascals", 1e9),
    unit(K::Pressure, &["bar"], "bar", 1e5),
    unit(K::Pressure, &["psi"], "psi", 6_894.757_293_168_36),
    unit(K::Pressure, &["ksi"], "ksi", 6_894_757.293_168_36),
    unit(K::Pressure, &["Mpsi"], "Mpsi", 6_894_757_293.168_36),
    // A mud's yield point and gel strengths: 1 lbf per 100 ft².
    unit(K::Pressure, &["lbf/100ft2", "lbf/100ft²", "lbf/100 ft2"], "pounds-force per 100 square feet", POUND_FORCE_N / (100.0 * FOOT_M * FOOT_M)),
    // Torque [N·m].
    unit(K::Torque, &["N.m", "N·m", "Nm"], "newton-metres", 1.0),
    unit(K::Torque, &["kN.m", "kN·m", "kNm"], "kilonewton-metres", 1e3),
    unit(K::Torque, &["ft.lbf", "ft·lbf", "ft-lbf", "lbf.ft"], "foot-pounds-force", 1.355_817_948_331_4),
    unit(K::Torque, &["kft.lbf", "kft·lbf", "kft-lbf", "klbf.ft"], "kilofoot-pounds-force", KILOFOOT_POUND_FORCE_NM),
    // Angle [rad].
    unit(K::Angle, &["rad", "radian", "radians"], "radians", 1.0),
    unit(K::Angle, &["deg", "degree", "degrees", "°"], "degrees", DEGREE_RAD),
    // Angle per length [rad/m].
    unit(K::AnglePerLength, &["rad/m"], "radians per metre", 1.0),
    unit(K::AnglePerLength, &["deg/m"], "degrees per metre", DEGREE_RAD),
    unit(K::AnglePerLength, &["deg/30m"], "degrees per 30 m", DEGREE_RAD / 30.0),
    unit(K::AnglePerLength, &["deg/100ft"], "degrees per 100 ft", DEGREE_RAD / (100.0 * FOOT_M)),
    unit(K::AnglePerLength, &["deg/30ft"], "degrees per 30 ft", DEGREE_RAD / (30.0 * FOOT_M)),
    unit(K::AnglePerLength, &["deg/ft"], "degrees per foot", DEGREE_RAD / FOOT_M),
    // Time [s].
    unit(K::Time, &["s", "sec"], "seconds", 1.0),
    unit(K::Time, &["ms"], "milliseconds", 1e-3),
    unit(K::Time, &["min"], "minutes", 60.0),
    unit(K::Time, &["h", "hr"], "hours", 3600.0),
    // Frequency and rotary speed [Hz = cycles or revolutions per second].
    unit(K::Frequency, &["Hz", "c/s"], "hertz", 1.0),
    unit(K::Frequency, &["kHz"], "kilohertz", 1e3),
    unit(K::Frequency, &["rpm", "c/min"], "revolutions per minute", 1.0 / 60.0),
    unit(K::Frequency, &["rad/s"], "radians per second", 1.0 / (2.0 * PI)),
    // Stiffness [N/m].
    unit(K::Stiffness, &["N/m"], "newtons per metre", 1.0),
    unit(K::Stiffness, &["kN/m"], "kilonewtons per metre", 1e3),
    unit(K::Stiffness, &["MN/m"], "meganewtons per metre", 1e6),
    unit(K::Stiffness, &["kN/mm"], "kilonewtons per millimetre", 1e6),
    unit(K::Stiffness, &["N/mm"], "newtons per millimetre", 1e3),
    unit(K::Stiffness, &["lbf/in"], "pounds-force per inch", 175.126_835_246_476_8),
    unit(K::Stiffness, &["lbf/ft"], "pounds-force per foot", 14.593_902_937_206_4),
    // Mass [kg].
    unit(K::Mass, &["kg"], "kilograms", 1.0),
    unit(K::Mass, &["t", "tonne"], "tonnes", 1e3),
    unit(K::Mass, &["lb", "lbm"], "pounds", POUND_KG),
    // Area [m²].
    unit(K::Area, &["m2", "m²"], "square metres", 1.0),
    unit(K::Area, &["cm2", "cm²"], "square centimetres", 1e-4),
    unit(K::Area, &["mm2", "mm²"], "square millimetres", 1e-6),
    unit(K::Area, &["in2", "in²", "sq in"], "square inches", INCH_M * INCH_M),
    // Viscosity [Pa·s].
    unit(K::Viscosity, &["Pa.s", "Pa·s"], "pascal-seconds", 1.0),
    unit(K::Viscosity, &["cP", "mPa.s", "mPa·s"], "centipoise", 1e-3),
    // Power [W]; hp is the mechanical horsepower (550 ft·lbf/s).
    unit(K::Power, &["W"], "watts", 1.0),
    unit(K::Power, &["kW"], "kilowatts", 1e3),
    unit(K::Power, &["MW"], "megawatts", 1e6),
    unit(K::Power, &["hp"], "horsepower", 550.0 * FOOT_M * POUND_FORCE_N),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_starts_with_its_si_unit_and_spellings_are_unambiguous() {
        for kind in QuantityKind::ALL {
            assert_eq!(kind.si_unit().factor_to_si, 1.0, "{kind:?}");
            assert_eq!(kind.si_unit().kind, kind);
            // Spellings of different units never differ only by case.
            let units: Vec<&Unit> = kind.units().collect();
            for (i, a) in units.iter().enumerate() {
                for b in &units[i + 1..] {
                    for sa in a.symbols {
                        let clash = b.symbols.iter().any(|sb| sa.eq_ignore_ascii_case(sb));
                        assert!(!clash, "{kind:?}: `{sa}` names two units");
                    }
                }
            }
        }
    }

    /// Independent definitions (NIST SP 811 / the unit definitions), written out here rather
    /// than taken from the table's constants.
    #[test]
    fn factors_match_independent_definitions() {
        let lbf = 4.4482216152605; // N
        let ft = 0.3048; // m
        let inch = 0.0254; // m
        let ppg = 119.826427; // kg/m³ (1 lb / 1 US gal)
        let gal = 3.785411784e-3; // m³
        let psi = 6894.757293168; // Pa
        let cases: &[(QuantityKind, &str, f64)] = &[
            (K::Length, "ft", ft),
            (K::Length, "F", ft),
            (K::Length, "feet", ft),
            (K::Length, "in", inch),
            (K::Length, "ftUS", 0.3048006096),
            (K::Force, "lbf", lbf),
            (K::Force, "klbf", 1e3 * lbf),
            (K::Force, "kip", 1e3 * lbf),
            (K::Force, "kips", 1e3 * lbf),
            (K::Force, "klb", 1e3 * lbf),
            (K::Force, "daN", 10.0),
            (K::Force, "kdaN", 1e4),
            (K::Force, "kgf", 9.80665),
            (K::Force, "tonne", 9806.65),
            (K::Force, "tf", 9806.65),
            (K::Force, "mt", 9806.65),
            (K::LinearMass, "lb/ft", 0.45359237 / ft),
            (K::LinearMass, "ppf", 0.45359237 / ft),
            (K::Density, "ppg", ppg),
            (K::Density, "lb/gal", ppg),
            (K::Density, "sg", 1000.0),
            (K::Density, "lb/ft3", 16.01846337),
            (K::Velocity, "ft/h", ft / 3600.0),
            (K::Velocity, "m/h", 1.0 / 3600.0),
            (K::FlowRate, "gpm", gal / 60.0),
            (K::FlowRate, "bbl/min", 0.158987294928 / 60.0),
            (K::FlowRate, "L/min", 1e-3 / 60.0),
            (K::Pressure, "psi", psi),
            (K::Pressure, "ksi", 1e3 * psi),
            (K::Pressure, "bar", 1e5),
            (K::Torque, "ft.lbf", ft * lbf),
            (K::Torque, "kft.lbf", 1e3 * ft * lbf),
            (K::Angle, "deg", std::f64::consts::PI / 180.0),
            (
                K::AnglePerLength,
                "deg/30m",
                std::f64::consts::PI / 180.0 / 30.0,
            ),
            (
                K::AnglePerLength,
                "deg/100ft",
                std::f64::consts::PI / 180.0 / 30.48,
            ),
            (K::Time, "hr", 3600.0),
            (K::Frequency, "rpm", 1.0 / 60.0),
            (K::Frequency, "rad/s", 1.0 / (2.0 * std::f64::consts::PI)),
            (K::Stiffness, "lbf/in", lbf / inch),
            (K::Stiffness, "lbf/ft", lbf / ft),
            (K::Mass, "lb", 0.45359237),
            (K::Mass, "tonne", 1000.0),
            (K::Pressure, "lbf/100ft2", 0.4788025898),
            (K::Area, "in2", 6.4516e-4),
            (K::Viscosity, "cP", 1e-3),
            (K::Power, "hp", 745.6998716),
            (K::Power, "kW", 1e3),
        ];
        for &(kind, spelling, expected) in cases {
            let factor = kind.factor(spelling).unwrap_or(f64::NAN);
            assert!(
                ((factor - expected) / expected).abs() < 1e-8,
                "{kind:?} `{spelling}`: {factor} vs {expected}"
            );
        }
    }

    #[test]
    fn lookup_is_exact_then_case_insensitive_and_ton_is_rejected() {
        assert_eq!(QuantityKind::Force.factor("KLBF"), Some(KILOPOUND_FORCE_N));
        assert_eq!(QuantityKind::Force.factor("MN"), Some(1e6));
        assert_eq!(QuantityKind::Pressure.factor("MPa"), Some(1e6));
        assert_eq!(QuantityKind::Length.factor(" FT "), Some(FOOT_M));
        assert_eq!(QuantityKind::Force.factor("ton"), None);
        assert_eq!(QuantityKind::Force.factor("kg"), None);
    }
}
