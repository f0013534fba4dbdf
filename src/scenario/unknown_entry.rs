//! An `[optimize.unknowns]` entry (MODEL.md 10.1) checked: a range an input, a calibration's
//! interval or a stated choice, with where it came from.

use crate::dynamics::FrictionScheme;
use serde::Serialize;

/// The names `[optimize.unknowns]` takes, each with its table unit and the factor from that
/// unit to SI.
pub const UNKNOWN_NAMES: [(&str, &str, f64); 6] = [
    ("friction_factor_open_hole", "", 1.0),
    ("friction_factor_cased", "", 1.0),
    ("delta0", "mm", 1e-3),
    ("hot_spring", "N/m", 1.0),
    ("damping", "1/s", 1.0),
    ("hot_force_factor", "", 1.0),
];

/// Whether the unknown named `name` exists under `scheme`: δ0 only with a Dahl law
/// (MODEL.md Section 6), the others (the force factor η of `calibrate hot --fit force`
/// among them: every scheme runs the tool's force) under every scheme.
pub fn unknown_exists_for(name: &str, scheme: FrictionScheme) -> bool {
    match name {
        "delta0" => matches!(scheme, FrictionScheme::Dahl | FrictionScheme::DrDahl),
        _ => UNKNOWN_NAMES.iter().any(|n| n.0 == name),
    }
}

/// One checked `[optimize.unknowns]` entry in SI.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnknownEntry {
    /// The unknown's name (one of [`UNKNOWN_NAMES`]).
    pub name: String,
    /// The value the calibration found (SI), if stated.
    pub base_si: Option<f64>,
    /// The range's low end (SI).
    pub low_si: f64,
    /// The range's high end (SI).
    pub high_si: f64,
    /// Where the range came from (`[optimize.unknowns]` when the entry does not say).
    pub source: String,
}
