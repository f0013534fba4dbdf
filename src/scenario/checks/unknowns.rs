//! `[optimize.unknowns]` checked (MODEL.md 10.1): each name one the scheme has, low ≤ high,
//! a stated base within the range; the file, line and key of the first fault.

use super::*;
use crate::dynamics::FrictionScheme;
use crate::scenario::unknown_entry::{unknown_exists_for, UnknownEntry, UNKNOWN_NAMES};
use std::collections::BTreeMap;

/// The entries of `[optimize.unknowns]` in SI, in name order; empty when the table is left out.
pub(super) fn unknowns_of(
    ctx: &Ctx,
    table: Option<&BTreeMap<String, file::UnknownTable>>,
    scheme: FrictionScheme,
) -> Result<Vec<UnknownEntry>> {
    let mut entries = Vec::new();
    for (name, t) in table.into_iter().flatten() {
        let key = format!("optimize.unknowns.{name}");
        let Some(&(_, unit, to_si)) = UNKNOWN_NAMES.iter().find(|n| n.0 == name) else {
            let names: Vec<&str> = UNKNOWN_NAMES.iter().map(|n| n.0).collect();
            return Err(ctx.err(
                &key,
                format!(
                    "no unknown \"{name}\"; expected one of {}",
                    names.join(", ")
                ),
            ));
        };
        if !unknown_exists_for(name, scheme) {
            return Err(ctx.err(
                &key,
                format!("the scheme {} has no unknown \"{name}\" (δ0 exists only with a Dahl law: dahl, dr+dahl)", scheme.name()),
            ));
        }
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        let values = [Some(t.low), Some(t.high), t.base];
        if values.iter().flatten().any(|v| !v.is_finite() || *v < 0.0) {
            return Err(ctx.err(&key, "expected finite values ≥ 0 for base, low and high"));
        }
        if t.low > t.high {
            return Err(ctx.err(
                &key,
                format!("low {}{unit} is above high {}{unit}", t.low, t.high),
            ));
        }
        if let Some(base) = t.base.filter(|b| *b < t.low || *b > t.high) {
            return Err(ctx.err(
                &key,
                format!(
                    "base {base}{unit} is outside its range {}–{}{unit}",
                    t.low, t.high
                ),
            ));
        }
        entries.push(UnknownEntry {
            name: name.clone(),
            base_si: t.base.map(|b| b * to_si),
            low_si: t.low * to_si,
            high_si: t.high * to_si,
            source: t
                .source
                .clone()
                .unwrap_or_else(|| "[optimize.unknowns]".to_string()),
        });
    }
    Ok(entries)
}
