//! What a candidate changes from the base case: every effective parameter that differs, section
//! by section for the string, as `base → candidate` in units a drilling engineer reads.
//!
//! The comparison runs on the resolved scenarios (after `replace`, `string` or `hot` of a
//! `[[variant]]`, or between separate files), so a length the `rest` top section absorbs shows
//! up as the change it is.

use crate::scenario::Scenario;
use serde_json::Value;

/// One changed field.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Difference {
    /// The string section's 0-based index (bit first, as in the scenario file), if it is one.
    pub section: Option<usize>,
    /// Where: `section 7 (HWDP)` for a string section (0-based index, bit first, as in the
    /// scenario file), else the table, e.g. `hot` or `operation`.
    pub place: String,
    /// The field, with its SI unit in the name (`length_m`, `outer_diameter_m`).
    pub field: String,
    /// The base case's value, formatted with units.
    pub base: String,
    /// The candidate's value, formatted with units.
    pub candidate: String,
    /// The base case's value as the effective parameters hold it (SI, as `field` names).
    pub base_value: Value,
    /// The candidate's value as the effective parameters hold it (SI, as `field` names).
    pub candidate_value: Value,
}

/// Keys that identify a case rather than describe the job.
const IDENTITY_KEYS: [&str; 4] = ["name", "description", "file", "sha256"];

/// Every difference of `candidate` from `base`: the string section by section (sections only
/// one of them has appear as added or removed), then every other table, key by key.
pub fn differences(base: &Scenario, candidate: &Scenario) -> Vec<Difference> {
    let (Ok(Value::Object(b)), Ok(Value::Object(c))) =
        (serde_json::to_value(base), serde_json::to_value(candidate))
    else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let empty = Vec::new();
    let sections = |v: &serde_json::Map<String, Value>| match v.get("sections") {
        Some(Value::Array(a)) => a.clone(),
        _ => empty.clone(),
    };
    let (bs, cs) = (sections(&b), sections(&c));
    for i in 0..bs.len().max(cs.len()) {
        let label = |s: Option<&Value>| {
            s.and_then(|s| s.get("name"))
                .and_then(Value::as_str)
                .unwrap_or("")
                .to_string()
        };
        let name = match (bs.get(i), cs.get(i)) {
            (Some(x), Some(y)) if label(Some(x)) != label(Some(y)) => {
                format!("{} → {}", label(Some(x)), label(Some(y)))
            }
            (x, y) => label(x.or(y)),
        };
        let place = format!("section {i} ({name})");
        match (bs.get(i), cs.get(i)) {
            (Some(x), Some(y)) => {
                let from = out.len();
                compare_values(&place, "", x, y, &mut out);
                out[from..].iter_mut().for_each(|d| d.section = Some(i));
            }
            (Some(x), None) => out.push(Difference {
                section: Some(i),
                place,
                field: "section".into(),
                base: section_summary(x),
                candidate: "removed".into(),
                base_value: x.clone(),
                candidate_value: Value::Null,
            }),
            (None, Some(y)) => out.push(Difference {
                section: Some(i),
                place,
                field: "section".into(),
                base: "–".into(),
                candidate: section_summary(y),
                base_value: Value::Null,
                candidate_value: y.clone(),
            }),
            (None, None) => {}
        }
    }
    let mut keys: Vec<&String> = b.keys().chain(c.keys()).collect();
    keys.sort();
    keys.dedup();
    for key in keys {
        if key == "sections" || IDENTITY_KEYS.contains(&key.as_str()) {
            continue;
        }
        let (x, y) = (
            b.get(key).unwrap_or(&Value::Null),
            c.get(key).unwrap_or(&Value::Null),
        );
        compare_values(key, "", x, y, &mut out);
    }
    out
}

/// Differences between `x` and `y` under `place`, objects key by key (`a.b`), anything
/// else as a whole.
fn compare_values(place: &str, path: &str, x: &Value, y: &Value, out: &mut Vec<Difference>) {
    if x == y {
        return;
    }
    match (x, y) {
        (Value::Object(a), Value::Object(b)) => {
            let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let sub = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                compare_values(
                    place,
                    &sub,
                    a.get(k).unwrap_or(&Value::Null),
                    b.get(k).unwrap_or(&Value::Null),
                    out,
                );
            }
        }
        _ => {
            let field = if path.is_empty() { place } else { path };
            out.push(Difference {
                section: None,
                place: place.to_string(),
                field: field.to_string(),
                base: format_value(field, x),
                candidate: format_value(field, y),
                base_value: x.clone(),
                candidate_value: y.clone(),
            });
        }
    }
}

/// A section in one line: kind, length, OD, linear mass.
fn section_summary(s: &Value) -> String {
    let get = |k: &str| s.get(k).unwrap_or(&Value::Null);
    format!(
        "{} {}, OD {}, {}",
        get("kind").as_str().unwrap_or("?"),
        format_value("length_m", get("length_m")),
        format_value("outer_diameter_m", get("outer_diameter_m")),
        format_value("linear_mass_kg_per_m", get("linear_mass_kg_per_m"))
    )
}

/// A value with the unit its key names, in the units a drilling engineer reads: lengths in
/// m, diameters in mm and in, forces in kN and klbf, masses per length in kg/m.
pub fn format_value(key: &str, v: &Value) -> String {
    let Some(x) = v.as_f64() else {
        return match v {
            Value::Null => "–".into(),
            Value::String(s) => s.clone(),
            Value::Array(a) => format!("{} values", a.len()),
            other => other.to_string(),
        };
    };
    let leaf = key.rsplit('.').next().unwrap_or(key);
    if leaf.ends_with("diameter_m") || leaf.ends_with("_od_m") {
        format!("{:.1} mm ({:.3} in)", x * 1e3, x / 0.0254)
    } else if leaf.ends_with("_n_per_m") {
        format!("{:.3} MN/m", x / 1e6)
    } else if leaf.ends_with("_kg_per_m") {
        format!("{x:.1} kg/m")
    } else if leaf.ends_with("_m_per_s") {
        format!("{:.2} m/h", x * 3600.0)
    } else if leaf.ends_with("_m") {
        format!("{x:.1} m ({:.0} ft)", x / 0.3048)
    } else if leaf.ends_with("_n") {
        crate::units::format_force(x)
    } else if leaf.ends_with("_hz") {
        format!("{x} Hz")
    } else {
        format!("{x}")
    }
}
