//! Header recognition: which header cell gives which of the caller's columns, and in which
//! unit. Names are compared case-insensitively with spaces, underscores, hyphens and dots
//! removed. A unit comes from brackets (`MD (ft)`, `Inc [deg]`) or from the last one or two
//! `_`/space-separated words (`md_ft`, `hook_load_klbf`, `velocity_mm_s` = mm/s), looked up
//! in the one unit catalogue ([`crate::units::catalog`]).

use super::error::TableError;
use crate::units::{QuantityKind, Unit};

/// One column a caller wants, given as data.
#[derive(Debug, Clone, Copy)]
pub struct ColumnSpec {
    /// Canonical name, for messages (`normal_load_N`, `measured depth`).
    pub name: &'static str,
    /// Accepted header names without their unit (`md`, `measured_depth`, `hook_load`).
    pub aliases: &'static [&'static str],
    /// What the values measure; `None` for a dimensionless column, which takes no unit.
    pub kind: Option<QuantityKind>,
    /// The unit values are returned in (a symbol of `kind`); `None` for SI.
    pub unit: Option<&'static str>,
    /// The unit of a header that gives none; `None` when a header without a unit does not
    /// name this column (`md` alone is not a measured-log depth: m or ft?).
    pub default_unit: Option<&'static str>,
}

/// A header cell recognised as one of the caller's columns.
#[derive(Debug, Clone)]
pub struct Located {
    /// The header text as written (trimmed).
    pub name: String,
    /// 0-based field index.
    pub position: usize,
    /// Returned value per file value (1 exactly when the file unit is the wanted unit).
    pub factor: f64,
    /// The file's unit, when the column has a kind.
    pub unit: Option<&'static Unit>,
}

/// `text` normalised for comparing names: lower case, separators dropped.
fn normalised(text: &str) -> String {
    text.chars()
        .filter(|c| !matches!(c, ' ' | '_' | '-' | '.' | '\t'))
        .flat_map(char::to_lowercase)
        .collect()
}

/// The ways a header cell splits into (name words, unit text): brackets, else the whole cell
/// without a unit, then the last word, then the last two words as `a/b`.
fn readings(header: &str) -> Vec<(String, Option<String>, bool)> {
    let header = header.trim();
    if let Some(p) = header.find(['(', '[']) {
        let inside = header[p + 1..].trim().trim_end_matches([')', ']']).trim();
        return vec![(normalised(&header[..p]), Some(inside.to_string()), true)];
    }
    let words: Vec<&str> = header
        .split(['_', ' ', '-', '.', '\t'])
        .filter(|w| !w.is_empty())
        .collect();
    let n = words.len();
    let mut out = vec![(normalised(&words.concat()), None, false)];
    if n > 1 {
        out.push((
            normalised(&words[..n - 1].concat()),
            Some(words[n - 1].to_string()),
            false,
        ));
    }
    if n > 2 {
        let unit = format!("{}/{}", words[n - 2], words[n - 1]);
        out.push((normalised(&words[..n - 2].concat()), Some(unit), false));
    }
    out
}

/// Whether `header` names `spec`, and in which unit: `Ok(None)` when it does not, an error
/// when its name matches but its unit is not one of the column's kind.
pub(crate) fn recognise(
    spec: &ColumnSpec,
    header: &str,
    position: usize,
    at: (&str, usize),
) -> Result<Option<Located>, TableError> {
    let aliases: Vec<String> = spec.aliases.iter().map(|a| normalised(a)).collect();
    let located = |factor: f64, unit: Option<&'static Unit>| Located {
        name: header.trim().to_string(),
        position,
        factor,
        unit,
    };
    let mut bad_unit = None;
    for (name, unit_text, bracketed) in readings(header) {
        if !aliases.contains(&name) {
            continue;
        }
        let Some(kind) = spec.kind else {
            if unit_text.is_none() {
                return Ok(Some(located(1.0, None)));
            }
            continue;
        };
        let Some(text) = unit_text.as_deref().or(spec.default_unit) else {
            continue;
        };
        match (kind.unit(text), wanted(spec, kind)) {
            (Some(file), Some(target)) => {
                let factor = if std::ptr::eq(file, target) {
                    1.0
                } else {
                    file.factor_to_si / target.factor_to_si
                };
                return Ok(Some(located(factor, Some(file))));
            }
            _ if bracketed || bad_unit.is_none() => bad_unit = Some(text.to_string()),
            _ => {}
        }
    }
    match bad_unit {
        None => Ok(None),
        Some(unit) => Err(TableError::BadUnit {
            source_name: at.0.to_string(),
            line: at.1,
            column: header.trim().to_string(),
            unit,
            quantity: format!("the {}", spec.name),
            accepted: spec.kind.map(QuantityKind::accepted).unwrap_or_default(),
        }),
    }
}

/// The unit values of `spec` are returned in.
fn wanted(spec: &ColumnSpec, kind: QuantityKind) -> Option<&'static Unit> {
    match spec.unit {
        Some(symbol) => kind.unit(symbol),
        None => Some(kind.si_unit()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD: ColumnSpec = ColumnSpec {
        name: "measured depth",
        aliases: &["md", "measured_depth"],
        kind: Some(QuantityKind::Length),
        unit: None,
        default_unit: None,
    };
    const SPEED: ColumnSpec = ColumnSpec {
        name: "velocity_mm_s",
        aliases: &["velocity"],
        kind: Some(QuantityKind::Velocity),
        unit: Some("mm/s"),
        default_unit: None,
    };

    fn factor(spec: &ColumnSpec, header: &str) -> Option<f64> {
        recognise(spec, header, 0, ("t", 1))
            .unwrap()
            .map(|l| l.factor)
    }

    #[test]
    fn suffixes_brackets_and_two_word_units() {
        assert_eq!(factor(&MD, "md_ft"), Some(0.3048));
        assert_eq!(factor(&MD, "MD (ft)"), Some(0.3048));
        assert_eq!(factor(&MD, "Measured Depth [m]"), Some(1.0));
        assert_eq!(factor(&MD, "md"), None);
        assert_eq!(factor(&MD, "tvd_m"), None);
        assert_eq!(factor(&SPEED, "velocity_mm_s"), Some(1.0));
        assert_eq!(factor(&SPEED, "velocity_m_s"), Some(1e3));
        assert!(recognise(&MD, "md_deg", 0, ("t", 1)).is_err());
    }
}
