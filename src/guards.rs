//! Physical and numerical sanity guards: warn when inputs leave the calibrated or sensible
//! range instead of silently computing.

use crate::dynamics::{FrictionScheme, RunSpec, TimeStep};
use crate::friction::DieterichRuina;
use crate::scenario::Scenario;
use crate::string::Mesh;

/// Warnings for one run: D-R calibration range, Courant factor, element length against the
/// wavelength at the excitation frequency.
pub fn run_warnings(scenario: &Scenario, mesh: &Mesh, spec: &RunSpec) -> Vec<String> {
    let mut warnings = Vec::new();
    let vs = scenario.sliding_velocity_m_per_s();
    if spec.friction.scheme != FrictionScheme::Coulomb && !spec.friction.dieterich_ruina.is_calibrated_at(vs) {
        warnings.push(format!(
            "the D-R law is used at {:.2} mm/s, outside its lab calibration range {}–{} mm/s: μs = {:.4} is an extrapolation",
            vs * 1e3,
            DieterichRuina::CALIBRATED_MIN_MM_S,
            DieterichRuina::CALIBRATED_MAX_MM_S,
            spec.friction.dieterich_ruina.mu(vs)
        ));
    }
    if spec.time_step == TimeStep::Auto && spec.courant > 0.95 {
        warnings.push(format!("Courant factor {} is close to the stability limit 1; 0.9 is the default", spec.courant));
    }
    let shortest_wavelength = mesh
        .sections
        .iter()
        .map(|s| s.wave_speed_m_per_s() / spec.frequency_hz)
        .fold(f64::INFINITY, f64::min);
    let longest_element = mesh.element_length_m.iter().cloned().fold(0.0, f64::max);
    if shortest_wavelength / longest_element < 10.0 {
        warnings.push(format!(
            "elements up to {longest_element:.1} m long resolve the {:.0} m wavelength at {} Hz with fewer than 10 elements: reduce --element-length",
            shortest_wavelength, spec.frequency_hz
        ));
    }
    warnings
}
