//! The imported string: one `[[string]]` per tubular component from the bit up (`sequence` 1
//! = bottom), the top one `"rest"`, under a 1 m placeholder `hot` section at the bit end (the
//! scenario needs a HOT; the imported string has none), with the notes on what was assumed.

use crate::scenario::defaults::PLACEHOLDER_HOT_LENGTH_M;
use crate::scenario::writer::{fixed, quantity, text, ScenarioWriter, WriteError};
use crate::string::Section;
use crate::units::compact_number;
use crate::witsml::{Tubular, TubularComponent};

/// The shortest component (m) the placeholder's metre may be taken from; below it the top
/// ("rest") section gives it, so no short BHA component changes length.
const SHORTENED_ABOVE_M: f64 = 10.0;

/// Writes the `[[string]]` tables, bit end first; returns the notes on what was assumed.
pub(super) fn write_string(
    writer: &mut ScenarioWriter,
    tubular: &Tubular,
) -> Result<Vec<String>, WriteError> {
    let mut notes = Vec::new();
    let hot_m = compact_number(PLACEHOLDER_HOT_LENGTH_M);
    let first = &tubular.components[0];
    let (first_mass, _) = linear_mass(first);
    writer
        .array_table("", "string")?
        .comment_above("String from the bit up (tubular components by sequence).")
        .key("name", text("HOT placeholder (none in the string)"))
        .key("kind", text("hot"))
        .key("length", fixed(PLACEHOLDER_HOT_LENGTH_M, 1))
        .key("od", quantity(first.od_m, 6, "m"))
        .key("id", quantity(first.id_m.unwrap_or(0.0), 6, "m"))
        .key("linear_mass", fixed(first_mass, 3));
    let last = tubular.components.len() - 1;
    // The placeholder's length comes out of the longest component below the top one when that
    // is longer than SHORTENED_ABOVE_M, else out of the top ("rest") section.
    let shortened = (0..last)
        .filter(|&k| tubular.components[k].len_m > SHORTENED_ABOVE_M)
        .max_by(|&a, &b| {
            tubular.components[a]
                .len_m
                .total_cmp(&tubular.components[b].len_m)
        });
    notes.push(format!(
        "HOT: none in the string; a {hot_m} m placeholder `hot` section of the bottom component's size and mass at the bit end, amplitude 0 (no effect on static hook loads), its metre taken from {}",
        match shortened {
            Some(k) => format!("{} (sequence {})", tubular.components[k].kind, tubular.components[k].sequence),
            None => "the top section".into(),
        }
    ));
    for (k, c) in tubular.components.iter().enumerate() {
        let (mass, assumed) = linear_mass(c);
        if assumed {
            notes.push(format!("{} (sequence {}): no wtPerLen; linear mass {mass:.2} kg/m ASSUMED from OD/ID at {} kg/m3 (plain pipe: no tool joints or couplings)", c.kind, c.sequence, Section::DEFAULT_STEEL_DENSITY_KG_PER_M3));
        }
        let kind = section_kind(&c.kind);
        if kind == "other" {
            notes.push(format!("{} (sequence {}): written as kind \"other\" (its OD, ID, length and mass are kept; the kind only labels it)", c.kind, c.sequence));
        }
        let mut table = writer.array_table("", "string")?;
        table
            .key(
                "name",
                text(&format!("{} (sequence {})", c.kind, c.sequence)),
            )
            .key("kind", text(kind));
        if k == last {
            let note = format!("{:.3} m in the tubular", c.len_m);
            table.key_noted("length", text("rest"), &note, 0);
        } else if Some(k) == shortened {
            let note = format!("{:.3} m less the {hot_m} m placeholder", c.len_m);
            let length = fixed(c.len_m - PLACEHOLDER_HOT_LENGTH_M, 3);
            table.key_noted("length", length, &note, 0);
        } else {
            table.key("length", fixed(c.len_m, 3));
        }
        table
            .key("od", quantity(c.od_m, 6, "m"))
            .key("id", quantity(c.id_m.unwrap_or(0.0), 6, "m"))
            .key("linear_mass", fixed(mass, 3));
        if let Some(j) = c.joint_length_m {
            table.key("joint_length", fixed(j, 3));
        }
    }
    Ok(notes)
}

/// The scenario's section kind for a WITSML `typeTubularComp`.
fn section_kind(witsml: &str) -> &'static str {
    match witsml.to_ascii_lowercase().as_str() {
        "drill pipe" => "dp",
        "heavy weight drill pipe" | "hwdp" => "hwdp",
        "drill collar" | "non-magnetic drill collar" => "dc",
        "bit" => "bit",
        "jar" => "jar",
        "stabilizer" | "near bit stabilizer" => "stabilizer",
        "mwd tool" | "lwd tool" | "mwd" | "lwd" => "mwd",
        "mud motor" | "motor" => "motor",
        _ => "other",
    }
}

/// The component's linear mass (kg/m) and whether it was assumed from OD/ID at the section's
/// default steel density (the reader checked the ID is below the OD).
fn linear_mass(c: &TubularComponent) -> (f64, bool) {
    if let Some(w) = c.wt_per_len_kg_per_m.filter(|w| *w > 0.0) {
        return (w, false);
    }
    let id = c.id_m.unwrap_or(0.0);
    let area = std::f64::consts::PI / 4.0 * (c.od_m * c.od_m - id * id);
    (Section::DEFAULT_STEEL_DENSITY_KG_PER_M3 * area, true)
}
