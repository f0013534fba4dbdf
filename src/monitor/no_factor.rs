//! Why a reading gives no friction factor (MODEL.md Section 16), worded with the quantities
//! of any [`Quantities`]: the recorded reason of the JSON, or the page's in its units.

use super::readings::Operation;
use super::words::{reading_value, Quantities};

/// Why a reading has no friction factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NoFactor {
    /// Made outside the scenario's `string_in_hole` window (s since the epoch).
    OtherString {
        /// The window's start (s).
        start_s: f64,
        /// The window's end (s).
        end_s: f64,
    },
    /// The scenario's string cannot put the bit at this depth (m MD).
    CannotPlace {
        /// The reading's bit depth (m MD).
        bit_md_m: f64,
    },
    /// A free-rotating weight: it checks the block weight and buoyancy against the model (N).
    FreeRotating {
        /// The model pumps off (N).
        model_n: f64,
    },
    /// A slide: no factor without the bit's WOB.
    Slide,
    /// No factor in [0, 1] explains the reading.
    Unexplained {
        /// The reading's operation.
        operation: Operation,
        /// The reading (N or N·m).
        value: f64,
        /// A pumps-on reading: its value pumps off and the correction added (N).
        pumps_off: Option<(f64, f64)>,
        /// The model at factor 0 (N or N·m).
        at_zero: f64,
        /// The model at factor 1 (N or N·m).
        at_one: f64,
    },
}

impl NoFactor {
    /// The reason in words, with the quantities shown by `q`.
    pub fn describe(&self, q: &dyn Quantities) -> String {
        match *self {
            NoFactor::OtherString { start_s, end_s } => format!(
                "made with another string: outside the scenario's {} window {} to {}",
                q.key("string_in_hole"),
                crate::time::format_iso8601(start_s),
                crate::time::format_iso8601(end_s)
            ),
            NoFactor::CannotPlace { bit_md_m } => format!(
                "the scenario's string cannot put the bit at {}",
                q.depth(bit_md_m)
            ),
            NoFactor::FreeRotating { model_n } => format!(
                "a free-rotating weight has no friction in it: it checks the block weight and buoyancy (model {})",
                q.force(model_n)
            ),
            NoFactor::Slide => "a slide reading gives no factor without the bit's WOB (a downhole WOB or the motor's differential pressure); with the surface WOB it gives the slide drag against the model".into(),
            NoFactor::Unexplained {
                operation,
                value,
                pumps_off,
                at_zero,
                at_one,
            } => format!(
                "the reading {}{} is outside what a factor in [0, 1] explains ({} at 0, {} at 1)",
                reading_value(q, operation, value),
                pumps_off.map_or(String::new(), |(target, correction_n)| format!(
                    " ({} pumps off: the reading + the pumps-on correction {})",
                    reading_value(q, operation, target),
                    q.force(correction_n)
                )),
                reading_value(q, operation, at_zero),
                reading_value(q, operation, at_one)
            ),
        }
    }
}
