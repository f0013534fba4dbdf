//! Quantities as a page, a chart axis or the console shows them: in the display unit system
//! first (the scenario's `units`, or the `--units` flag), the other beside it in brackets,
//! e.g. `412 gpm (26.0 L/s)` on an oilfield well and `26.0 L/s (412 gpm)` on an SI one.
//!
//! The one formatter of every page: [`shown`] says, for a kind of quantity and a unit system,
//! which unit, factor from SI and decimals are used; [`both`], [`one`] and [`axis`] build
//! the table cell, the single-unit text and the chart axis from it.
//!
//! **Decision** (MODEL.md is silent on display units): oilfield pages show depths in ft,
//! forces in klbf, torques in kft·lbf, pressures in psi, flow in gpm, densities in ppg,
//! power in hp, velocities in ft/min, ROP in ft/h, force per length in lbf/ft and diameters in in; SI pages show m, kN,
//! kN·m, MPa, L/s, kg/m³, kW, m/s, m/h, N/m and mm.

use crate::units::{
    UnitSystem, FOOT_M, INCH_M, KILOFOOT_POUND_FORCE_NM, KILOPOUND_FORCE_N, POUND_FORCE_N,
    US_GALLON_M3,
};

/// Pascals per psi.
const PSI_PA: f64 = 6_894.757_293_168_36;
/// Watts per mechanical horsepower (550 ft·lbf/s).
const HORSEPOWER_W: f64 = 745.699_871_582_270_2;
/// kg/m³ per ppg (pound per US gallon).
const PPG_KG_M3: f64 = 119.826_427_316_897;

/// How one kind of quantity is shown in one unit system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shown {
    /// The unit's symbol, e.g. `klbf`.
    pub unit: &'static str,
    /// The factor from the SI value to the shown number (1/4448.2 for N → klbf).
    pub per_si: f64,
    /// Decimals shown in a table or sentence.
    pub digits: usize,
}

/// What a shown quantity measures (SI unit in brackets).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A depth or a distance along the hole (m).
    Depth,
    /// A pipe or hole diameter (m).
    Diameter,
    /// A force: WOB, hook load, amplitude (N).
    Force,
    /// A torque (N·m).
    Torque,
    /// A pressure (Pa).
    Pressure,
    /// A volumetric flow rate (m³/s).
    FlowRate,
    /// A density (kg/m³).
    Density,
    /// A power (W).
    Power,
    /// A velocity (m/s).
    Velocity,
    /// A rate of penetration (m/s), shown per hour.
    Rop,
    /// A force per length of string, e.g. a normal contact force (N/m).
    ForcePerLength,
}

/// How `kind` is shown in `system`.
pub fn shown(kind: Kind, system: UnitSystem) -> Shown {
    use Kind as K;
    let s = |unit, per_si, digits| Shown {
        unit,
        per_si,
        digits,
    };
    let oilfield = system == UnitSystem::Oilfield;
    match (kind, oilfield) {
        (K::Diameter, false) => s("mm", 1e3, 1),
        (K::Diameter, true) => s("in", 1.0 / INCH_M, 2),
        (K::Depth, false) => s("m", 1.0, 0),
        (K::Depth, true) => s("ft", 1.0 / FOOT_M, 0),
        (K::Force, false) => s("kN", 1e-3, 1),
        (K::Force, true) => s("klbf", 1.0 / KILOPOUND_FORCE_N, 2),
        (K::Torque, false) => s("kN·m", 1e-3, 2),
        (K::Torque, true) => s("kft·lbf", 1.0 / KILOFOOT_POUND_FORCE_NM, 2),
        (K::Pressure, false) => s("MPa", 1e-6, 2),
        (K::Pressure, true) => s("psi", 1.0 / PSI_PA, 0),
        (K::FlowRate, false) => s("L/s", 1e3, 1),
        (K::FlowRate, true) => s("gpm", 60.0 / US_GALLON_M3, 0),
        (K::Density, false) => s("kg/m³", 1.0, 0),
        (K::Density, true) => s("ppg", 1.0 / PPG_KG_M3, 2),
        (K::Power, false) => s("kW", 1e-3, 0),
        (K::Power, true) => s("hp", 1.0 / HORSEPOWER_W, 0),
        (K::Velocity, false) => s("m/s", 1.0, 2),
        (K::Velocity, true) => s("ft/min", 60.0 / FOOT_M, 0),
        (K::Rop, false) => s("m/h", 3600.0, 1),
        (K::Rop, true) => s("ft/h", 3600.0 / FOOT_M, 0),
        (K::ForcePerLength, false) => s("N/m", 1.0, 0),
        (K::ForcePerLength, true) => s("lbf/ft", FOOT_M / POUND_FORCE_N, 1),
    }
}

/// The other unit system: the one shown in brackets.
fn other(system: UnitSystem) -> UnitSystem {
    match system {
        UnitSystem::Si => UnitSystem::Oilfield,
        UnitSystem::Oilfield => UnitSystem::Si,
    }
}

/// `si_value` in `system` alone, e.g. `17.98 klbf`.
pub fn one(si_value: f64, kind: Kind, system: UnitSystem) -> String {
    let s = shown(kind, system);
    format!("{:.*} {}", s.digits, si_value * s.per_si, s.unit)
}

/// `si_value` in `system`, the other system beside it in brackets: `17.98 klbf (80.0 kN)`.
pub fn both(si_value: f64, kind: Kind, system: UnitSystem) -> String {
    format!(
        "{} ({})",
        one(si_value, kind, system),
        one(si_value, kind, other(system))
    )
}

/// A chart axis of `kind` in `system`: its unit and the factor from SI to it.
pub fn axis(kind: Kind, system: UnitSystem) -> (&'static str, f64) {
    let s = shown(kind, system);
    (s.unit, s.per_si)
}

/// A force (N): `80.0 kN (17.98 klbf)`.
pub fn force(newtons: f64, system: UnitSystem) -> String {
    both(newtons, Kind::Force, system)
}

/// A length or depth (m), whole metres and feet: `270 m (886 ft)`.
pub fn length(metres: f64, system: UnitSystem) -> String {
    both(metres, Kind::Depth, system)
}

/// A flow rate (m³/s): `26.0 L/s (412 gpm)`.
pub fn flow_rate(m3_per_s: f64, system: UnitSystem) -> String {
    both(m3_per_s, Kind::FlowRate, system)
}

/// A pressure (Pa): `8.06 MPa (1169 psi)`.
pub fn pressure(pascals: f64, system: UnitSystem) -> String {
    both(pascals, Kind::Pressure, system)
}

/// A torque (N·m): `12.30 kN·m (9.07 kft·lbf)`.
pub fn torque(newton_metres: f64, system: UnitSystem) -> String {
    both(newton_metres, Kind::Torque, system)
}

/// A chart axis's force unit and the factor from newtons to it: kN or klbf.
pub fn force_axis(system: UnitSystem) -> (&'static str, f64) {
    axis(Kind::Force, system)
}

/// A chart axis's depth unit and the factor from metres to it: m or ft.
pub fn depth_axis(system: UnitSystem) -> (&'static str, f64) {
    axis(Kind::Depth, system)
}

/// A chart axis's torque unit and the factor from N·m to it: kN·m or kft·lbf.
pub fn torque_axis(system: UnitSystem) -> (&'static str, f64) {
    axis(Kind::Torque, system)
}

/// A chart axis's pressure unit and the factor from pascals to it: MPa or psi.
pub fn pressure_axis(system: UnitSystem) -> (&'static str, f64) {
    axis(Kind::Pressure, system)
}

/// A chart axis's flow-rate unit and the factor from m³/s to it: L/s or gpm.
pub fn flow_axis(system: UnitSystem) -> (&'static str, f64) {
    axis(Kind::FlowRate, system)
}

/// The kind of a quantity from the SI unit its JSON names it by (`Pa`, `m3/s`, `kg/m3`,
/// `W`, `m/s`, `N`, `m`), for the constraint tables (MODEL.md Section 14).
pub fn kind_of_si_unit(unit: &str) -> Option<Kind> {
    use Kind as K;
    Some(match unit {
        "Pa" => K::Pressure,
        "m3/s" => K::FlowRate,
        "kg/m3" => K::Density,
        "W" => K::Power,
        "m/s" => K::Velocity,
        "N" => K::Force,
        "m" => K::Depth,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_display_system_comes_first() {
        assert_eq!(force(80e3, UnitSystem::Si), "80.0 kN (17.98 klbf)");
        assert_eq!(force(80e3, UnitSystem::Oilfield), "17.98 klbf (80.0 kN)");
        // 26 L/s = 0.026 / 3.785411784e-3 · 60 = 412.1 gpm.
        assert_eq!(flow_rate(0.026, UnitSystem::Oilfield), "412 gpm (26.0 L/s)");
        assert_eq!(length(270.0, UnitSystem::Si), "270 m (886 ft)");
        // 5000 psi = 34.47 MPa.
        assert_eq!(
            pressure(5000.0 * PSI_PA, UnitSystem::Si),
            "34.47 MPa (5000 psi)"
        );
    }

    #[test]
    fn every_shown_unit_is_its_hand_factor() {
        let of = UnitSystem::Oilfield;
        // 10 ppg = 10 · 0.45359237 kg / 3.785411784e-3 m³ = 1198.26 kg/m³.
        assert_eq!(one(1198.264, Kind::Density, of), "10.00 ppg");
        // 1 hp = 550 ft·lbf/s = 550 · 0.3048 · 4.4482216 W = 745.7 W.
        assert_eq!(one(745.7e3, Kind::Power, of), "1000 hp");
        // 1 ft/min = 0.3048/60 m/s.
        assert_eq!(one(0.3048, Kind::Velocity, of), "60 ft/min");
        assert_eq!(one(0.2159, Kind::Diameter, of), "8.50 in");
        assert_eq!(one(0.2159, Kind::Diameter, UnitSystem::Si), "215.9 mm");
        // 10 kft·lbf = 13 558.18 N·m.
        assert_eq!(torque(13_558.18, of), "10.00 kft·lbf (13.56 kN·m)");
        assert_eq!(flow_axis(of).0, "gpm");
        // 1 lbf/ft = 4.4482216 N / 0.3048 m = 14.594 N/m.
        assert_eq!(one(14.594, Kind::ForcePerLength, of), "1.0 lbf/ft");
        assert_eq!(kind_of_si_unit("kg/m3"), Some(Kind::Density));
        assert_eq!(kind_of_si_unit("rad"), None);
    }
}
