//! Whether the string can carry the mud the hydraulics tables describe (MODEL.md Section 14,
//! issue 32 items 3 and 4): every section the mud flows through as pipe has a bore, and a
//! `[motor]` sheet has a motor section to sit in. Nothing the user wrote is dropped without
//! a word.

use super::{Ctx, Result};
use crate::scenario::file::ScenarioFile;
use crate::string::SectionKind;
use crate::units::Dimension;

/// Refuses, naming the key: a `[motor]` table with no `kind = "motor"` section (its drop and
/// flow range would vanish from the budget), and a solid section (`id` 0 or left out) that the
/// mud would have to pass as pipe.
///
/// **Decision**: the sections that are not pipe to the mud are exempt: the bit (its nozzles),
/// the first motor section with `[motor]` and the first MWD section with `[mwd]` (their drops
/// are the datum's), and the HOT sections when the `[[hot_tool]]` catalogue puts a tool there.
/// This is the rule of `analysis::hydraulics::circulating_system`.
pub(super) fn check(ctx: &Ctx, raw: &ScenarioFile) -> Result<()> {
    let kinds: Vec<Option<SectionKind>> = raw
        .string
        .iter()
        .map(|r| SectionKind::parse(&r.kind))
        .collect();
    if raw.motor.is_some() && !kinds.contains(&Some(SectionKind::Motor)) {
        return Err(ctx.err(
            "motor",
            "the string has no motor section (kind = \"motor\"), so this motor sheet would not be used: add the motor to the [[string]] sections or remove [motor]",
        ));
    }
    let (mut motor_placed, mut mwd_placed) = (false, false);
    for (i, (row, kind)) in raw.string.iter().zip(&kinds).enumerate() {
        let lumped = match kind {
            Some(SectionKind::Bit) => true,
            Some(SectionKind::Motor) if raw.motor.is_some() && !motor_placed => {
                motor_placed = true;
                true
            }
            Some(SectionKind::Mwd) if raw.mwd.is_some() && !mwd_placed => {
                mwd_placed = true;
                true
            }
            Some(SectionKind::Hot) => !raw.hot_tool.is_empty(),
            _ => false,
        };
        let key = format!("string[{i}].id");
        let id_m = match &row.id {
            Some(q) => ctx.qty(&key, q, Dimension::Diameter)?,
            None => 0.0,
        };
        if !lumped && id_m <= 0.0 {
            let given = if row.id.is_some() {
                "id = 0"
            } else {
                "no `id`"
            };
            return Err(ctx.err(
                &key,
                format!(
                    "string[{i}] (kind = \"{}\") is solid ({given}), but the hydraulics send the mud down through it to the bit: give its inner diameter `id`",
                    row.kind
                ),
            ));
        }
    }
    Ok(())
}
