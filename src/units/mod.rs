//! Physical quantities with units: SI inside, oilfield units accepted at the edges
//! (MODEL.md Section 1).
//!
//! A quantity in a scenario file or on the command line is either a bare number, read in the
//! file's default unit system, or a string with a unit, e.g. `"20 kN"`, `"4.5klbf"`,
//! `"1300ft"`, `"12 m/h"`, `"10.2 ppg"`, `"26 L/s"`.
//!
//! - [`catalog`]: the one unit catalogue — every unit once, by [`QuantityKind`], with its spellings
//!   and SI factor; every reader (scenario, survey, lab and measured columns, LAS, WITSML
//!   `uom`) looks units up there.
//! - this file: the scenario front — [`Dimension`] (a kind plus its oilfield default unit),
//!   [`parse_quantity`] and the formatting helpers for people.

pub mod catalog;

pub use catalog::{
    QuantityKind, Unit, DEGREE_RAD, FOOT_M, INCH_M, KILOFOOT_POUND_FORCE_NM, KILOGRAM_FORCE_N,
    KILOPOUND_FORCE_N, POUND_FORCE_N, POUND_KG, US_GALLON_M3,
};

use std::fmt;

/// What a quantity measures; decides which units are accepted and the default unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// Measured depth, section length, distance (SI m; oilfield ft).
    Length,
    /// Pipe and hole diameters (SI m; oilfield in).
    Diameter,
    /// Small lengths such as the Dahl pre-sliding distance (SI m; oilfield in).
    SmallLength,
    /// Force: WOB, amplitude, hook load (SI N; oilfield lbf).
    Force,
    /// Mass per unit length (SI kg/m; oilfield lb/ft).
    LinearMass,
    /// Density (SI kg/m³; oilfield ppg).
    Density,
    /// Speed such as ROP (SI m/s; oilfield ft/h).
    Speed,
    /// Volumetric flow rate (SI m³/s; oilfield gpm).
    FlowRate,
    /// Frequency (Hz in both systems).
    Frequency,
    /// Spring stiffness (SI N/m; oilfield lbf/in).
    Stiffness,
    /// Mass (SI kg; oilfield lb).
    Mass,
    /// Pressure and elastic modulus (SI Pa; oilfield psi).
    Pressure,
    /// Time (s in both systems).
    Time,
    /// Area such as a nozzle TFA or a pump-open area (SI m²; oilfield in²).
    Area,
    /// Dynamic viscosity such as a plastic viscosity (SI Pa·s; oilfield cP).
    Viscosity,
    /// Power such as a pump rating (SI W; oilfield hp).
    Power,
    /// A mud's yield point (SI Pa; oilfield lbf/100ft²).
    YieldStress,
}

impl Dimension {
    /// Every dimension.
    pub const ALL: [Dimension; 17] = [
        Dimension::Length,
        Dimension::Diameter,
        Dimension::SmallLength,
        Dimension::Force,
        Dimension::LinearMass,
        Dimension::Density,
        Dimension::Speed,
        Dimension::FlowRate,
        Dimension::Frequency,
        Dimension::Stiffness,
        Dimension::Mass,
        Dimension::Pressure,
        Dimension::Time,
        Dimension::Area,
        Dimension::Viscosity,
        Dimension::Power,
        Dimension::YieldStress,
    ];
}

/// The unit system used for bare numbers in a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum UnitSystem {
    /// SI: m, kg, s, N, Pa (the default).
    #[default]
    Si,
    /// Oilfield: ft, in, lb/ft, lbf, ppg, ft/h, gpm, lbf/in, lb, psi, in², cP, hp, lbf/100ft².
    Oilfield,
}

impl Dimension {
    /// The kind of quantity this dimension is, which decides the units of the one table
    /// ([`catalog`]) it accepts.
    pub fn kind(self) -> QuantityKind {
        use Dimension::*;
        match self {
            Length | Diameter | SmallLength => QuantityKind::Length,
            Force => QuantityKind::Force,
            LinearMass => QuantityKind::LinearMass,
            Density => QuantityKind::Density,
            Speed => QuantityKind::Velocity,
            FlowRate => QuantityKind::FlowRate,
            Frequency => QuantityKind::Frequency,
            Stiffness => QuantityKind::Stiffness,
            Mass => QuantityKind::Mass,
            Pressure | YieldStress => QuantityKind::Pressure,
            Time => QuantityKind::Time,
            Area => QuantityKind::Area,
            Viscosity => QuantityKind::Viscosity,
            Power => QuantityKind::Power,
        }
    }
}

/// The unit a bare number is read in, for a dimension and a unit system.
pub fn default_unit(dimension: Dimension, system: UnitSystem) -> &'static str {
    use Dimension::*;
    match (system, dimension) {
        (UnitSystem::Si, d) => d.kind().si_unit().symbols[0],
        (UnitSystem::Oilfield, Length) => "ft",
        (UnitSystem::Oilfield, Diameter | SmallLength) => "in",
        (UnitSystem::Oilfield, Force) => "lbf",
        (UnitSystem::Oilfield, LinearMass) => "lb/ft",
        (UnitSystem::Oilfield, Density) => "ppg",
        (UnitSystem::Oilfield, Speed) => "ft/h",
        (UnitSystem::Oilfield, FlowRate) => "gpm",
        (UnitSystem::Oilfield, Stiffness) => "lbf/in",
        (UnitSystem::Oilfield, Mass) => "lb",
        (UnitSystem::Oilfield, Pressure) => "psi",
        (UnitSystem::Oilfield, Area) => "in2",
        (UnitSystem::Oilfield, Viscosity) => "cP",
        (UnitSystem::Oilfield, Power) => "hp",
        (UnitSystem::Oilfield, YieldStress) => "lbf/100ft2",
        (UnitSystem::Oilfield, d @ (Frequency | Time)) => d.kind().si_unit().symbols[0],
    }
}

/// SI factor of a unit spelling for a dimension (case-sensitive first, then case-insensitive).
pub fn unit_factor(dimension: Dimension, unit: &str) -> Option<f64> {
    dimension.kind().factor(unit)
}

/// Why a quantity could not be read.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitError {
    /// The text that was given.
    pub text: String,
    /// What was expected, as a sentence fragment.
    pub expected: String,
}

impl fmt::Display for UnitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "expected {}, found `{}`", self.expected, self.text)
    }
}

impl std::error::Error for UnitError {}

/// The accepted units of a dimension (main symbols), for error messages.
pub fn accepted_units(dimension: Dimension) -> String {
    dimension.kind().accepted()
}

/// Convert a number given in the default unit of `system` to SI.
pub fn number_to_si(value: f64, dimension: Dimension, system: UnitSystem) -> f64 {
    let unit = default_unit(dimension, system);
    value * unit_factor(dimension, unit).unwrap_or(1.0)
}

/// Parse `"20 kN"`, `"4.5klbf"`, `"1300ft"` or a bare number (read in `system`'s default
/// unit) into an SI value. Rejects NaN and infinities.
pub fn parse_quantity(
    text: &str,
    dimension: Dimension,
    system: UnitSystem,
) -> Result<f64, UnitError> {
    let trimmed = text.trim();
    let error = || UnitError {
        text: text.to_string(),
        expected: format!(
            "a finite number, optionally followed by a unit ({}); a bare number is in {}",
            accepted_units(dimension),
            default_unit(dimension, system)
        ),
    };
    let split = trimmed
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit() || c == '.' || c == '+' || c == '-' || c == '_')
                && !((c == 'e' || c == 'E') && exponent_follows(&trimmed[i + 1..]))
        })
        .map(|(i, _)| i)
        .unwrap_or(trimmed.len());
    let (number, unit) = trimmed.split_at(split);
    let value: f64 = number.replace('_', "").parse().map_err(|_| error())?;
    if !value.is_finite() {
        return Err(error());
    }
    let unit = unit.trim();
    let factor = if unit.is_empty() {
        unit_factor(dimension, default_unit(dimension, system)).unwrap_or(1.0)
    } else {
        unit_factor(dimension, unit).ok_or_else(error)?
    };
    // A finite number can still overflow in the conversion: "1e308 MN".
    let si = value * factor;
    if si.is_finite() {
        Ok(si)
    } else {
        Err(error())
    }
}

fn exponent_follows(rest: &str) -> bool {
    let rest = rest.strip_prefix(['+', '-']).unwrap_or(rest);
    rest.starts_with(|c: char| c.is_ascii_digit())
}

/// Format a force for people: kN and klbf side by side, e.g. `"80.0 kN (17.98 klbf)"`.
pub fn format_force(newtons: f64) -> String {
    format!(
        "{:.1} kN ({:.2} klbf)",
        newtons / 1e3,
        newtons / KILOPOUND_FORCE_N
    )
}

/// Format a torque for people: kN·m and kft·lbf side by side, e.g. `"12.3 kN·m (9.07 kft·lbf)"`.
pub fn format_torque(newton_metres: f64) -> String {
    format!(
        "{:.2} kN·m ({:.2} kft·lbf)",
        newton_metres / 1e3,
        newton_metres / KILOFOOT_POUND_FORCE_NM
    )
}

/// Format a length for people: m and ft side by side, e.g. `"400.0 m (1312 ft)"`.
pub fn format_length(metres: f64) -> String {
    format!("{:.1} m ({:.0} ft)", metres, metres / FOOT_M)
}

/// Format a pressure for people: MPa and psi side by side, e.g. `"8.06 MPa (1169 psi)"`.
pub fn format_pressure(pascals: f64) -> String {
    format!(
        "{:.2} MPa ({:.0} psi)",
        pascals / 1e6,
        pascals / 6_894.757_293_168_36
    )
}

/// Format a flow rate for people: L/s and gpm side by side, e.g. `"26.0 L/s (412 gpm)"`.
pub fn format_flow_rate(m3_per_s: f64) -> String {
    format!(
        "{:.1} L/s ({:.0} gpm)",
        m3_per_s * 1e3,
        m3_per_s / US_GALLON_M3 * 60.0
    )
}

/// A number for a message: exponent form when huge or tiny, so 1e308 does not print 309 digits.
pub fn number_text(x: f64) -> String {
    exponent_outside(x, 1e-4, 1e9)
}

/// A number as a person writes it in a file: `5`, `0.9`, and powers of ten for the large and
/// the small (`2e6`, `5e7`, `1e-7`), so a default or a bound reads as it would be typed.
pub fn compact_number(x: f64) -> String {
    exponent_outside(x, 1e-3, 1e5)
}

/// `x` plainly when its magnitude is in `lo..hi` (or it is 0 or not finite), else in exponent
/// form.
fn exponent_outside(x: f64, lo: f64, hi: f64) -> String {
    if x != 0.0 && x.is_finite() && !(lo..hi).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_numbers_and_units() {
        let si = UnitSystem::Si;
        assert_eq!(parse_quantity("20kN", Dimension::Force, si).unwrap(), 20e3);
        assert!((parse_quantity("4.5 klbf", Dimension::Force, si).unwrap() - 20_017.0).abs() < 0.1);
        assert!((parse_quantity("1300ft", Dimension::Length, si).unwrap() - 396.24).abs() < 1e-9);
        assert!(
            (parse_quantity("12 m/h", Dimension::Speed, si).unwrap() - 12.0 / 3600.0).abs() < 1e-15
        );
        assert_eq!(
            parse_quantity("2e6", Dimension::Stiffness, si).unwrap(),
            2e6
        );
        assert_eq!(
            parse_quantity("-1.5e-3 m", Dimension::Length, si).unwrap(),
            -1.5e-3
        );
        assert!(
            (parse_quantity("10", Dimension::Density, UnitSystem::Oilfield).unwrap() - 1198.26)
                .abs()
                < 0.01
        );
        assert!(
            (parse_quantity("8.5", Dimension::Diameter, UnitSystem::Oilfield).unwrap() - 0.2159)
                .abs()
                < 1e-12
        );
    }

    #[test]
    fn rejects_garbage_nan_and_wrong_units() {
        for bad in [
            "", "abc", "NaN", "inf", "1e999", "20 kg", "20 k N x", "--3", "1e308 MN",
        ] {
            let err = parse_quantity(bad, Dimension::Force, UnitSystem::Si).unwrap_err();
            assert!(err.to_string().contains("kN"), "{bad}: {err}");
        }
    }
}
