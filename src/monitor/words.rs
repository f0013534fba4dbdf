//! How the monitor's sentences show their quantities: the one wording of each sentence
//! (alarm reasons, the advice, how far it moved, the HOT recommendation, the samples dropped)
//! takes a [`Quantities`], so the JSON and journals keep their SI text ([`Recorded`]) while
//! the page and the console show the display units (`pages::monitor`'s own `Quantities`).
//!
//! **Decision** (issue 30, MODEL.md is silent): `readings.jsonl`, `alarms.jsonl` and
//! `monitor.json` keep SI-first sentences whatever `--units` says, so a resumed run's lines
//! match the written ones and machines read one system; only the page and the console follow
//! the display units.

use super::readings::Operation;
use crate::units::{format_force, FOOT_M, US_GALLON_M3};

/// A quantity in a monitor sentence, in some unit system.
pub trait Quantities {
    /// A force (N), e.g. `80.0 kN (17.98 klbf)`.
    fn force(&self, newtons: f64) -> String;
    /// A torque (N·m).
    fn torque(&self, newton_metres: f64) -> String;
    /// A bit depth (m MD), e.g. `2616.0 m MD`.
    fn depth(&self, metres: f64) -> String;
    /// A distance along the string (m), e.g. `285 m (935 ft)`.
    fn length(&self, metres: f64) -> String;
    /// A flow rate (m³/s), e.g. `31.0 L/s (491 gpm)`.
    fn flow(&self, m3_per_s: f64) -> String;
    /// A scenario key, e.g. `friction_factor_cased` (in words on a page).
    fn key(&self, key: &str) -> String;
    /// A command to run, e.g. `` `hotadvisor plan` ``.
    fn command(&self, command: &str) -> String;
}

/// The recorded sentences (JSON, journals): SI first, oilfield beside where it always was.
pub struct Recorded;

impl Quantities for Recorded {
    fn force(&self, newtons: f64) -> String {
        format_force(newtons)
    }
    fn torque(&self, newton_metres: f64) -> String {
        format!("{:.2} kN.m", newton_metres / 1e3)
    }
    fn depth(&self, metres: f64) -> String {
        format!("{metres:.1} m MD")
    }
    fn length(&self, metres: f64) -> String {
        format!("{metres:.0} m ({:.0} ft)", metres / FOOT_M)
    }
    fn flow(&self, m3_per_s: f64) -> String {
        format!(
            "{:.1} L/s ({:.0} gpm)",
            m3_per_s * 1e3,
            m3_per_s * 60.0 / US_GALLON_M3
        )
    }
    fn key(&self, key: &str) -> String {
        key.to_string()
    }
    fn command(&self, command: &str) -> String {
        format!("`{command}`")
    }
}

/// A signed distance (m): `+210 m (+689 ft)` in [`Recorded`], the sign before the shown
/// length in any other.
pub fn signed_length(q: &dyn Quantities, metres: f64) -> String {
    let sign = if metres < 0.0 { "-" } else { "+" };
    format!(
        "{sign}{}",
        q.length(metres.abs()).replace('(', &format!("({sign}"))
    )
}

/// A signed flow (m³/s): `+1.2 L/s (+19 gpm)`.
pub fn signed_flow(q: &dyn Quantities, m3_per_s: f64) -> String {
    let sign = if m3_per_s < 0.0 { "-" } else { "+" };
    format!(
        "{sign}{}",
        q.flow(m3_per_s.abs()).replace('(', &format!("({sign}"))
    )
}

/// A reading's value (N, or N·m for the off-bottom torque).
pub fn reading_value(q: &dyn Quantities, operation: Operation, value: f64) -> String {
    match operation {
        Operation::OffBottomTorque => q.torque(value),
        _ => q.force(value),
    }
}
