//! The imported scenario's mud density and block weight: the caller's value, else one read
//! from the folder's logs (the median non-zero `MWIN`; the empty-hook reading of the time log
//! with the most hook-load readings), else an assumed one, each with the note saying which.

use super::ImportOptions;
use crate::measured::bins::median;
use crate::measured::trips::empty_hook_reading_n;
use crate::measured::witsml::hook_load_curve;
use crate::scenario::defaults::{IMPORTED_BLOCK_WEIGHT_N, SEAWATER_DENSITY_KG_PER_M3};
use crate::witsml::uom::UomQuantity;
use crate::witsml::{IndexKind, WellObjects};

/// A value of the imported scenario (SI) and the note saying where it came from.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Sourced {
    /// The value (SI).
    pub value: f64,
    /// Where it came from, for the file's header.
    pub note: String,
}

/// The mud density (kg/m³).
pub(super) fn mud_density(objects: &WellObjects, options: &ImportOptions) -> Sourced {
    let flag = options.names.mud_density;
    let (value, note) = match options.mud_density_kg_per_m3 {
        Some(m) => (m, format!("mud density {m:.1} kg/m3: from {flag}")),
        None => match log_mud_density(objects) {
            Some((m, file)) => (
                m,
                format!("mud density {m:.1} kg/m3: median non-zero MWIN of {file}"),
            ),
            None => (
                SEAWATER_DENSITY_KG_PER_M3,
                format!("mud density {SEAWATER_DENSITY_KG_PER_M3} kg/m3: ASSUMED (seawater); no {flag} and no non-zero MWIN in the logs"),
            ),
        },
    };
    Sourced { value, note }
}

/// The travelling-block weight (N).
pub(super) fn block_weight(objects: &WellObjects, options: &ImportOptions) -> Sourced {
    let flag = options.names.block_weight;
    let (value, note) = match options.block_weight_n {
        Some(b) => (b, format!("block weight {:.1} kN: from {flag}", b * 1e-3)),
        None => match log_block_weight(objects) {
            Some((b, file)) => (b, format!("block weight {:.1} kN: the empty-hook reading (most common hook load) of {file}", b * 1e-3)),
            None => (
                IMPORTED_BLOCK_WEIGHT_N,
                format!("block weight {}: ASSUMED; no {flag} and no time log with a hook load", crate::units::compact_number(IMPORTED_BLOCK_WEIGHT_N)),
            ),
        },
    };
    Sourced { value, note }
}

/// The median non-zero `MWIN` of the first log that has one (kg/m³) and that log's files.
fn log_mud_density(objects: &WellObjects) -> Option<(f64, String)> {
    objects.logs.iter().find_map(|l| {
        let (_, values) = l.curve_si(&["MWIN"], UomQuantity::Density).ok()??;
        let mut nonzero: Vec<f64> = values
            .into_iter()
            .filter(|v| v.is_finite() && *v > 0.0)
            .collect();
        (!nonzero.is_empty()).then(|| (median(&mut nonzero), l.files.join(", ")))
    })
}

/// The empty-hook reading (N) of the time log with the most hook-load readings, and that log.
fn log_block_weight(objects: &WellObjects) -> Option<(f64, String)> {
    objects
        .logs
        .iter()
        .filter(|l| l.index_kind == IndexKind::Time)
        .filter_map(|l| {
            let (_, hook) = hook_load_curve(l).ok()?;
            let n = hook.iter().filter(|h| h.is_finite()).count();
            Some((
                n,
                empty_hook_reading_n(&hook)?,
                format!("log `{}` ({})", l.name, l.files.join(", ")),
            ))
        })
        .max_by_key(|(n, _, _)| *n)
        .map(|(_, b, f)| (b, f))
}
