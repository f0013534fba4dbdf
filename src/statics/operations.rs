//! Every operation of a drag chart and the surface torque (MODEL.md Section 4.1): trip out,
//! trip in and sliding from the soft-string balance with their axial friction; rotating off
//! and on bottom with the friction turned sideways (no axial drag) and the torque
//! `M_upper = M + μr·Fn·r` summed from the bit up.

use super::{solve, StaticState, TripMode};
use crate::string::Mesh;
use serde::Serialize;

/// Surface torque (N·m) of a rotating state (MODEL.md Section 4.1): `M(bit) = bit_torque_n_m`,
/// then `M_upper = M + μr·Fn·r` element by element, with `rotating_mu[e]` and the contact
/// radius `contact_radius_m[e]` (m) of each element.
pub fn surface_torque_n_m(
    state: &StaticState,
    rotating_mu: &[f64],
    contact_radius_m: &[f64],
    bit_torque_n_m: f64,
) -> f64 {
    state
        .element_normal_force_n
        .iter()
        .zip(rotating_mu)
        .zip(contact_radius_m)
        .fold(bit_torque_n_m, |m, ((fn_e, mu), r)| m + mu * fn_e * r)
}

/// What the operations need besides the mesh (SI).
#[derive(Debug, Clone, Copy)]
pub struct OperationInputs<'a> {
    /// Sliding (axial) friction factor per element.
    pub sliding_mu: &'a [f64],
    /// Rotating friction factor μr per element.
    pub rotating_mu: &'a [f64],
    /// Weight on bit on bottom (N).
    pub wob_n: f64,
    /// Bit torque on bottom (N·m).
    pub bit_torque_n_m: f64,
    /// Travelling-block weight added to every hook load (N).
    pub block_weight_n: f64,
}

/// The hook loads (block weight included) and surface torques of the five operations at one
/// bit depth: one row of the roadmap (MODEL.md Sections 4.1 and 13).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OperationLoads {
    /// Trip out / pick-up, off bottom (N).
    #[serde(rename = "trip_out_N")]
    pub trip_out_n: f64,
    /// Trip in / slack-off, off bottom (N).
    #[serde(rename = "trip_in_N")]
    pub trip_in_n: f64,
    /// Sliding on bottom at the WOB (N).
    #[serde(rename = "sliding_N")]
    pub sliding_n: f64,
    /// Rotating off bottom (N): the free-rotating weight.
    #[serde(rename = "rotating_off_N")]
    pub rotating_off_n: f64,
    /// Rotating on bottom at the WOB (N).
    #[serde(rename = "rotating_on_N")]
    pub rotating_on_n: f64,
    /// Surface torque rotating off bottom (N·m).
    #[serde(rename = "torque_off_Nm")]
    pub torque_off_n_m: f64,
    /// Surface torque rotating on bottom, bit torque included (N·m).
    #[serde(rename = "torque_on_Nm")]
    pub torque_on_n_m: f64,
}

/// The five operations on `mesh` (plain soft string, no buckling contact force).
pub fn operation_loads(mesh: &Mesh, inputs: OperationInputs) -> OperationLoads {
    let radius: Vec<f64> = mesh
        .element_section
        .iter()
        .map(|&s| mesh.sections[s].contact_radius_m())
        .collect();
    let hook = |mode: TripMode| solve(mesh, inputs.sliding_mu, mode, None);
    let off = hook(TripMode::FreeHanging);
    let on = hook(TripMode::RotatingOnBottom {
        wob_n: inputs.wob_n,
    });
    let block = inputs.block_weight_n;
    OperationLoads {
        trip_out_n: hook(TripMode::PickUp).hook_load_n(block),
        trip_in_n: hook(TripMode::SlackOff).hook_load_n(block),
        sliding_n: hook(TripMode::Sliding {
            wob_n: inputs.wob_n,
        })
        .hook_load_n(block),
        rotating_off_n: off.hook_load_n(block),
        rotating_on_n: on.hook_load_n(block),
        torque_off_n_m: surface_torque_n_m(&off, inputs.rotating_mu, &radius, 0.0),
        torque_on_n_m: surface_torque_n_m(&on, inputs.rotating_mu, &radius, inputs.bit_torque_n_m),
    }
}
