//! Survey CSV header recognition: column aliases and unit suffixes (MODEL.md Sections 1–2).
//!
//! Names are compared case-insensitively with spaces, underscores, hyphens and dots removed.
//! A unit is taken from brackets (`MD (ft)`, `Inc [deg]`) or from a last `_`/space-separated
//! word (`md_ft`, `inc_rad`). Angles default to degrees; MD to the caller's default unit.

use super::error::{Location, SurveyError};
use super::units::LengthUnit;

/// The three quantities a survey file must give.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Quantity {
    Md,
    Inclination,
    Azimuth,
}

impl Quantity {
    const ALL: [Quantity; 3] = [Quantity::Md, Quantity::Inclination, Quantity::Azimuth];

    /// Name for messages.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Quantity::Md => "measured depth",
            Quantity::Inclination => "inclination",
            Quantity::Azimuth => "azimuth",
        }
    }

    /// Accepted column names (after normalisation), for matching and for messages.
    fn aliases(self) -> &'static [&'static str] {
        match self {
            Quantity::Md => &["md", "measureddepth", "depth", "dmea"],
            Quantity::Inclination => &["inc", "incl", "inclination"],
            Quantity::Azimuth => &["azi", "az", "azim", "azimuth"],
        }
    }

    /// Accepted names and units, for a missing-column message.
    fn accepted(self) -> &'static str {
        match self {
            Quantity::Md => {
                "`md`, `md_m`, `md_ft`, `measured_depth`, `depth`, `dmea`, `MD (m)`, `MD (ft)`"
            }
            Quantity::Inclination => {
                "`inc`, `inc_deg`, `inc_rad`, `incl`, `inclination`, `Inclination (deg)`"
            }
            Quantity::Azimuth => "`azi`, `azi_deg`, `azi_rad`, `az`, `azim`, `azimuth`",
        }
    }

    /// Accepted units, for a bad-unit message.
    fn accepted_units(self) -> &'static str {
        match self {
            Quantity::Md => "m or ft",
            Quantity::Inclination | Quantity::Azimuth => "deg or rad",
        }
    }
}

/// A recognised column: where it is and how to convert it to SI.
#[derive(Debug, Clone)]
pub(crate) struct Column {
    /// 0-based field index.
    pub index: usize,
    /// The header text as written (trimmed).
    pub name: String,
    /// SI units (m or rad) per file unit.
    pub scale: f64,
    /// The file unit, for messages: `metres`, `feet`, `degrees`, `radians`.
    pub unit: &'static str,
}

/// The three required columns of a survey file.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub md: Column,
    pub inclination: Column,
    pub azimuth: Column,
}

/// A unit word, if `word` is one.
fn unit_of(word: &str) -> Option<Unit> {
    match word {
        "m" | "metre" | "metres" | "meter" | "meters" => Some(Unit::Length(LengthUnit::Metre)),
        "ft" | "feet" | "foot" => Some(Unit::Length(LengthUnit::Foot)),
        "deg" | "degree" | "degrees" | "°" => Some(Unit::Degree),
        "rad" | "radian" | "radians" => Some(Unit::Radian),
        _ => None,
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Unit {
    Length(LengthUnit),
    Degree,
    Radian,
}

/// What a header cell names: a required quantity and its unit text (if any).
fn classify(header: &str) -> Option<(Quantity, Option<String>)> {
    let lower = header.trim().to_lowercase();
    let (base, mut unit) = match lower.find(['(', '[']) {
        Some(p) => {
            let inside = lower[p + 1..].trim().trim_end_matches([')', ']']).trim();
            (&lower[..p], Some(inside.to_string()))
        }
        None => (lower.as_str(), None),
    };
    let mut words: Vec<&str> = base
        .split(['_', ' ', '-', '.', '\t'])
        .filter(|w| !w.is_empty())
        .collect();
    if unit.is_none() && words.len() > 1 {
        if let Some(last) = words.last() {
            if unit_of(last).is_some() {
                unit = Some(last.to_string());
                words.pop();
            }
        }
    }
    let joined: String = words.concat();
    Quantity::ALL
        .into_iter()
        .find(|q| q.aliases().contains(&joined.as_str()))
        .map(|q| (q, unit))
}

/// Build a column for `quantity` at `index`, converting its unit text.
fn column(
    quantity: Quantity,
    index: usize,
    name: &str,
    unit_text: Option<&str>,
    default_md_unit: LengthUnit,
    at: &Location,
) -> Result<Column, SurveyError> {
    let unit = match unit_text {
        None => match quantity {
            Quantity::Md => Some(Unit::Length(default_md_unit)),
            Quantity::Inclination | Quantity::Azimuth => Some(Unit::Degree),
        },
        Some(text) => unit_of(text),
    };
    let (scale, unit_name) = match (quantity, unit) {
        (Quantity::Md, Some(Unit::Length(u))) => (u.metres(), u.name()),
        (Quantity::Inclination | Quantity::Azimuth, Some(Unit::Degree)) => {
            (1f64.to_radians(), "degrees")
        }
        (Quantity::Inclination | Quantity::Azimuth, Some(Unit::Radian)) => (1.0, "radians"),
        _ => {
            return Err(SurveyError::BadUnit {
                at: Box::new(at.clone().with_column(name)),
                quantity: quantity.name(),
                unit: unit_text.unwrap_or_default().to_string(),
                accepted: quantity.accepted_units(),
            })
        }
    };
    Ok(Column {
        index,
        name: name.to_string(),
        scale,
        unit: unit_name,
    })
}

/// Recognise the required columns of a header row. `at` is the file and the header's line.
pub(crate) fn layout(
    header: &[&str],
    at: &Location,
    default_md_unit: LengthUnit,
) -> Result<Layout, SurveyError> {
    let mut found: [Option<Column>; 3] = [None, None, None];
    for (index, raw) in header.iter().enumerate() {
        let name = raw.trim();
        let Some((quantity, unit)) = classify(name) else {
            continue;
        };
        let slot = quantity as usize;
        if let Some(first) = &found[slot] {
            return Err(SurveyError::DuplicateColumn {
                at: Box::new(at.clone()),
                quantity: quantity.name(),
                first: first.name.clone(),
                second: name.to_string(),
            });
        }
        found[slot] = Some(column(
            quantity,
            index,
            name,
            unit.as_deref(),
            default_md_unit,
            at,
        )?);
    }
    match found {
        [Some(md), Some(inclination), Some(azimuth)] => Ok(Layout {
            md,
            inclination,
            azimuth,
        }),
        [md, inc, azi] => {
            let missing: Vec<String> = [
                (Quantity::Md, md),
                (Quantity::Inclination, inc),
                (Quantity::Azimuth, azi),
            ]
            .into_iter()
            .filter(|(_, c)| c.is_none())
            .map(|(q, _)| format!("{} (accepted, any case: {})", q.name(), q.accepted()))
            .collect();
            let found: Vec<String> = header.iter().map(|h| format!("`{}`", h.trim())).collect();
            Err(SurveyError::MissingColumns {
                at: Box::new(at.clone()),
                missing: missing.join("; "),
                found: found.join(", "),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aliases_and_units() {
        let cases = [
            ("md", Quantity::Md, None),
            ("MD (ft)", Quantity::Md, Some("ft")),
            ("md_m", Quantity::Md, Some("m")),
            ("Measured_Depth", Quantity::Md, None),
            ("measured depth m", Quantity::Md, Some("m")),
            ("DMEA", Quantity::Md, None),
            ("Inclination (deg)", Quantity::Inclination, Some("deg")),
            ("inc_rad", Quantity::Inclination, Some("rad")),
            ("AZIM", Quantity::Azimuth, None),
            ("Azimuth [°]", Quantity::Azimuth, Some("°")),
        ];
        for (h, q, u) in cases {
            assert_eq!(classify(h), Some((q, u.map(str::to_string))), "{h}");
        }
        for h in ["tvd", "dls", "ns", "ew", "tvd_m", "", "m"] {
            assert_eq!(classify(h), None, "{h}");
        }
    }
}
