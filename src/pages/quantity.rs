//! Quantities as a page or the console shows them: in the display unit system first (the
//! scenario's `units`, or the `--units` flag), the other beside it in brackets, e.g.
//! `412 gpm (26.0 L/s)` on an oilfield well and `26.0 L/s (412 gpm)` on an SI one.

use crate::units::{UnitSystem, FOOT_M, KILOPOUND_FORCE_N, US_GALLON_M3};

/// Pascals per psi.
const PSI_PA: f64 = 6_894.757_293_168_36;

/// `si` then `oilfield` in brackets for SI, the other way round for oilfield.
fn ordered(system: UnitSystem, si: String, oilfield: String) -> String {
    match system {
        UnitSystem::Si => format!("{si} ({oilfield})"),
        UnitSystem::Oilfield => format!("{oilfield} ({si})"),
    }
}

/// A force (N): `80.0 kN (17.98 klbf)`.
pub fn force(newtons: f64, system: UnitSystem) -> String {
    ordered(
        system,
        format!("{:.1} kN", newtons / 1e3),
        format!("{:.2} klbf", newtons / KILOPOUND_FORCE_N),
    )
}

/// A length or depth (m), whole metres and feet: `270 m (886 ft)`.
pub fn length(metres: f64, system: UnitSystem) -> String {
    ordered(
        system,
        format!("{metres:.0} m"),
        format!("{:.0} ft", metres / FOOT_M),
    )
}

/// A flow rate (m³/s): `26.0 L/s (412 gpm)`.
pub fn flow_rate(m3_per_s: f64, system: UnitSystem) -> String {
    ordered(
        system,
        format!("{:.1} L/s", m3_per_s * 1e3),
        format!("{:.0} gpm", m3_per_s / US_GALLON_M3 * 60.0),
    )
}

/// A pressure (Pa): `8.06 MPa (1169 psi)`.
pub fn pressure(pascals: f64, system: UnitSystem) -> String {
    ordered(
        system,
        format!("{:.2} MPa", pascals / 1e6),
        format!("{:.0} psi", pascals / PSI_PA),
    )
}

/// A chart axis's force unit and the factor from newtons to it: kN or klbf.
pub fn force_axis(system: UnitSystem) -> (&'static str, f64) {
    match system {
        UnitSystem::Si => ("kN", 1e-3),
        UnitSystem::Oilfield => ("klbf", 1.0 / KILOPOUND_FORCE_N),
    }
}

/// A chart axis's depth unit and the factor from metres to it: m or ft.
pub fn depth_axis(system: UnitSystem) -> (&'static str, f64) {
    match system {
        UnitSystem::Si => ("m", 1.0),
        UnitSystem::Oilfield => ("ft", 1.0 / FOOT_M),
    }
}

/// A chart axis's torque unit and the factor from N·m to it: kN·m or kft·lbf.
pub fn torque_axis(system: UnitSystem) -> (&'static str, f64) {
    match system {
        UnitSystem::Si => ("kN·m", 1e-3),
        UnitSystem::Oilfield => ("kft·lbf", 1.0 / crate::units::KILOFOOT_POUND_FORCE_NM),
    }
}

/// A chart axis's pressure unit and the factor from pascals to it: MPa or psi.
pub fn pressure_axis(system: UnitSystem) -> (&'static str, f64) {
    match system {
        UnitSystem::Si => ("MPa", 1e-6),
        UnitSystem::Oilfield => ("psi", 1.0 / PSI_PA),
    }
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
}
