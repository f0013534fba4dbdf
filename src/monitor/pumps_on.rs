//! Pumps-on hook loads corrected by the hydraulics (MODEL.md 16.1, with the circulating
//! system of Section 14): the forces the flow puts on the string, so that a pumps-on pick-up,
//! slack-off or free-rotating weight gives a factor like a pumps-off one.
//!
//! **Force balance** (MODEL.md gives only the words; the derivation is ours, also in
//! docs/decisions.md). Take as control volume the string's steel *and* the mud inside it, from
//! the swivel to the nozzle exits; axial components along the string, uphole positive.
//!
//! - The mud inside the string enters at the swivel sideways (no axial momentum) and leaves
//!   the nozzles downhole at `vj = Q/At` (the nozzle velocity of Section 14's bit formula, the
//!   discharge coefficient included: `ΔPbit = ρ·vj²/(2·Cd²)`). The momentum balance of the
//!   volume gives a reaction uphole on the string, the jet impact force `Fj = ρ·Q·vj` (a rocket's
//!   thrust; the inside pressure of a vessel open only at its nozzles has no other net axial
//!   force: the pressure drop below the string's lowest open area, the nozzles, acts on the
//!   string through this term and nowhere else).
//! - Outside, the annulus pressure is the hydrostatic one (the buoyancy of Section 4, already
//!   in the model) plus the frictional one, which grows downhole at `dp/dL` (Section 14's
//!   annular gradient of each interval). A pressure field acting on a closed envelope gives
//!   `−∫∇p dV`: per metre, `dp/dL·Ao` uphole (`Ao = π·OD²/4`, the whole envelope, steel and
//!   inside mud), summed over the annulus intervals: `Fp = Σ dp/dL·Ao·L`.
//! - The annular flow runs uphole and drags the string with it: the wall shear stress on the
//!   pipe wall times its outer surface, `Fτ = Σ τw·π·OD·L`. With the annular momentum balance
//!   `dp/dL·A_annulus = τw·(wetted perimeter π·(Dhole + OD))`, `τw = dp/dL·(Dhole − OD)/4`
//!   (the slot value; Section 14's laminar `dP/dL = 4·τw/Dh`).
//!
//! All three act uphole whatever the string's motion, so the pumps-on hook load is lower than
//! the pumps-off one at the same friction: `H_on = H_off − (Fj + Fp + Fτ)`. The reading's
//! pumps-off equivalent is `H + (Fj + Fp + Fτ)`; that is what the factor is found from.
//!
//! **Decisions** (MODEL.md is silent):
//! - The forces are applied at the hook, not along the string through the normal forces of
//!   Section 4: the jet and the annular forces change the tension below a bend and so its
//!   friction by about `μ·(the bend's angle)·F`, a second-order term left out (said in
//!   docs/monitor.md "Not done").
//! - The surface lines' pressure (the hose at the gooseneck) acts on the rig's top drive, not
//!   on the string: out of the correction, like the rig's other equipment.
//! - Slide readings are not corrected: on bottom the jet's momentum returns onto the bit face
//!   (the pump-off force), which the surface WOB already carries.
//! - The flow rate is the median of the reading's logged flow; without a flow curve, or where
//!   the scenario has no circulating system, the reading stays pumps-on and uncorrected.

use crate::analysis::hydraulics::circulating_system;
use crate::hydraulics::Conduit;
use crate::scenario::Scenario;
use std::f64::consts::PI;

/// The hydraulic forces on the string at one flow rate, each uphole (N), and their sum: the
/// amount added to a pumps-on hook load to give its pumps-off equivalent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PumpsOnCorrection {
    /// The flow rate of the reading (m³/s).
    pub flow_m3_s: f64,
    /// Jet impact force of the bit's nozzles `ρ·Q·vj` (N).
    pub jet_impact_n: f64,
    /// The annulus's frictional pressure on the string's envelope `Σ dp/dL·Ao·L` (N).
    pub annulus_pressure_n: f64,
    /// The annular flow's wall shear on the string's outer surface `Σ τw·π·OD·L` (N).
    pub annulus_shear_n: f64,
    /// The sum of the three (N): pumps-off equivalent = reading + this.
    pub total_n: f64,
}

/// The correction for a pumps-on hook load with the bit at `bit_md_m` and the flow
/// `flow_m3_s`, or why there is none (no circulating system, no flow, no string there).
pub fn pumps_on_correction(
    scenario: &Scenario,
    bit_md_m: f64,
    flow_m3_s: Option<f64>,
) -> Result<PumpsOnCorrection, String> {
    let Some(inputs) = scenario.hydraulics.as_ref() else {
        return Err("not corrected: the scenario has no circulating system (add [fluid] rheology and [bit] nozzles, MODEL.md Section 14)".into());
    };
    let Some(q) = flow_m3_s.filter(|q| q.is_finite() && *q > 0.0) else {
        return Err("not corrected: the log gives no flow rate for the reading".into());
    };
    let at = scenario.at_bit_depth(bit_md_m).ok_or_else(|| {
        format!("not corrected: the string cannot put the bit at {bit_md_m:.1} m MD")
    })?;
    let system = circulating_system(&at, inputs, None);
    let rho = system.density_kg_m3;
    let jet_impact_n = rho * q * system.bit.item.nozzle_velocity_m_s(q);
    let (mut annulus_pressure_n, mut annulus_shear_n) = (0.0, 0.0);
    for interval in &system.annulus {
        let Conduit::Annulus {
            hole_diameter_m,
            pipe_outer_diameter_m: od,
        } = interval.conduit
        else {
            continue;
        };
        let gradient = interval
            .conduit
            .flow(&system.rheology.annulus, rho, q)
            .pressure_gradient_pa_per_m;
        let length_m = interval.span.length_m();
        annulus_pressure_n += gradient * PI / 4.0 * od * od * length_m;
        annulus_shear_n += gradient * (hole_diameter_m - od) / 4.0 * PI * od * length_m;
    }
    Ok(PumpsOnCorrection {
        flow_m3_s: q,
        jet_impact_n,
        annulus_pressure_n,
        annulus_shear_n,
        total_n: jet_impact_n + annulus_pressure_n + annulus_shear_n,
    })
}
