//! The run tables of an imported scenario: `[fluid]`, `[operation]` (the tubular's length as
//! the bit depth, the block weight, the string's time in the hole), the placeholder `[hot]` and
//! the `coulomb` `[friction]`, every assumed value from [`crate::scenario::defaults`].

use super::logs::Sourced;
use crate::scenario::defaults::{
    default_of, COULOMB_MU, IMPORTED_ROP_M_PER_H, IMPORTED_WOB_N, PLACEHOLDER_HOT_AMPLITUDE_N,
    PLACEHOLDER_HOT_FREQUENCY_HZ, PLACEHOLDER_HOT_LENGTH_M,
};
use crate::scenario::writer::{compact, list, quantity, text, ScenarioWriter};
use crate::time::format_iso8601;
use crate::units::compact_number;
use crate::witsml::{string_window, Tubular, WellObjects};

/// The placeholder HOT's frequency (Hz).
const HOT_FREQUENCY_HZ: f64 = default_of(PLACEHOLDER_HOT_FREQUENCY_HZ);
/// The Coulomb coefficient of the imported scenario's `coulomb` scheme.
const COULOMB: f64 = default_of(COULOMB_MU);

/// Writes `[fluid]`, `[operation]`, `[hot]` and `[friction]`.
pub(super) fn write_run_tables(
    writer: &mut ScenarioWriter,
    objects: &WellObjects,
    tubular: &Tubular,
    mud: &Sourced,
    block: &Sourced,
) {
    writer
        .table("fluid")
        .key("mud_density", quantity(mud.value, 1, "kg/m3"));
    let mut operation = writer.table("operation");
    operation
        .key_noted(
            "bit_md",
            quantity(tubular.length_m(), 3, "m"),
            "the tubular's length",
            0,
        )
        .key("wob", compact(IMPORTED_WOB_N))
        .key("rop", quantity(IMPORTED_ROP_M_PER_H, 0, "m/h"))
        .key("block_weight", quantity(block.value * 1e-3, 1, "kN"));
    if let Some((start, end)) = string_window(&objects.bha_runs, &tubular.source.uid) {
        operation.key_noted(
            "string_in_hole",
            list([text(&format_iso8601(start)), text(&format_iso8601(end))]),
            "the bhaRun's time window: trips outside it were made with another string",
            0,
        );
    }
    writer
        .table("hot")
        .key_below(
            &format!("No HOT in the imported string: the {} m `hot` section at the bit end is a placeholder.", compact_number(PLACEHOLDER_HOT_LENGTH_M)),
            "amplitude",
            compact(PLACEHOLDER_HOT_AMPLITUDE_N),
        )
        .key("frequency", compact(HOT_FREQUENCY_HZ))
        .key("excitation", text("external"));
    writer
        .table("friction")
        .key("scheme", text("coulomb"))
        .key("coulomb_mu", compact(COULOMB));
}
