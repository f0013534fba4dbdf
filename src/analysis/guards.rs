//! Physical and numerical sanity guards: warn when inputs leave the calibrated or sensible
//! range instead of silently computing.

use super::modes::{axial_chain, resonance_rule};
use crate::dynamics::{DynamicModel, FrictionScheme, RunSpec, TimeStep};
use crate::friction::DieterichRuina;
use crate::scenario::Scenario;
use crate::string::Mesh;

/// Warnings for one run: D-R calibration range, Courant factor, element length against the
/// wavelength at the excitation frequency.
pub fn run_warnings(scenario: &Scenario, mesh: &Mesh, spec: &RunSpec) -> Vec<String> {
    let mut warnings = Vec::new();
    let vs = scenario.sliding_velocity_m_per_s();
    if spec.friction.scheme != FrictionScheme::Coulomb
        && !spec.friction.dieterich_ruina.is_calibrated_at(vs)
    {
        warnings.push(format!(
            "the D-R law is used at {:.2} mm/s, outside its lab calibration range {}–{} mm/s: μs = {:.4} is an extrapolation",
            vs * 1e3,
            DieterichRuina::CALIBRATED_MIN_MM_S,
            DieterichRuina::CALIBRATED_MAX_MM_S,
            spec.friction.sliding_mu(vs)
        ));
    }
    if spec.time_step == TimeStep::Auto && spec.courant > 0.95 {
        warnings.push(format!(
            "Courant factor {} is close to the stability limit 1; 0.9 is the default",
            spec.courant
        ));
    }
    let shortest_wavelength = mesh
        .sections
        .iter()
        .map(|s| s.wave_speed_m_per_s() / spec.frequency_hz)
        .fold(f64::INFINITY, f64::min);
    let longest_element = mesh.element_length_m.iter().cloned().fold(0.0, f64::max);
    if shortest_wavelength / longest_element < 10.0 {
        warnings.push(format!(
            "elements up to {longest_element:.1} m long resolve the {:.0} m wavelength at {} Hz with fewer than 10 elements: reduce the element length (`dynamics.element_length` or --element-length)",
            shortest_wavelength, spec.frequency_hz
        ));
    }
    warnings
}

/// A warning when the HOT frequency lies within the resonance margin of an axial mode that
/// couples the HOT to the bit (MODEL.md Section 9; the optimizer rejects such settings).
pub fn resonance_warning(
    scenario: &Scenario,
    model: &DynamicModel,
    spec: &RunSpec,
) -> Option<String> {
    let chain = axial_chain(model, spec);
    let rule = resonance_rule(scenario);
    let f = spec.frequency_hz;
    let modes = chain
        .modes_in_band(0.0, f * (1.0 + rule.relative_margin) + 1.0)
        .ok()?;
    let check = rule.check(f, &modes, &model.hot_force_nodes());
    check.violates.then(|| {
        format!(
            "the HOT frequency {f} Hz is within {:.0} % of the {:.2} Hz axial mode that couples the tool to the bit (coupling {:.2}): expect resonant WOB fluctuation; `hotadvisor modes` lists the modes",
            100.0 * rule.relative_margin,
            check.nearest_strong_mode_hz.unwrap_or(f64::NAN),
            check.nearest_strong_coupling
        )
    })
}
