//! What a measured log's columns and curves hold (MODEL.md Section 1), each mapped onto its
//! kind in the one unit catalogue ([`crate::units::catalog`]): depth (m), time (s), hook load (N).

use crate::units::QuantityKind;

/// What a measured column or curve holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Quantity {
    /// Measured depth (m).
    Depth,
    /// Time (s).
    Time,
    /// Hook load (N).
    HookLoad,
}

impl Quantity {
    /// The kind of quantity, which decides the accepted units.
    pub(crate) fn kind(self) -> QuantityKind {
        match self {
            Quantity::Depth => QuantityKind::Length,
            Quantity::Time => QuantityKind::Time,
            Quantity::HookLoad => QuantityKind::Force,
        }
    }

    /// Human name for messages.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Quantity::Depth => "depth",
            Quantity::Time => "time",
            Quantity::HookLoad => "hook load",
        }
    }

    /// SI factor of a unit spelling (exact, else case-insensitive), `None` if unknown.
    pub(crate) fn factor(self, unit: &str) -> Option<f64> {
        self.kind().factor(unit)
    }

    /// The accepted spellings, upper case as LAS files write them, comma separated.
    pub(crate) fn accepted(self) -> String {
        self.kind().accepted().to_ascii_uppercase()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_are_case_insensitive_and_ton_is_rejected() {
        assert_eq!(Quantity::Depth.factor("FT"), Some(0.3048));
        assert_eq!(Quantity::Depth.factor("F"), Some(0.3048));
        assert_eq!(Quantity::HookLoad.factor("KLBF"), Some(4_448.221_615_260_5));
        assert_eq!(Quantity::HookLoad.factor("kN"), Some(1e3));
        assert_eq!(Quantity::HookLoad.factor("DAN"), Some(10.0));
        assert_eq!(Quantity::HookLoad.factor("TON"), None);
        assert_eq!(Quantity::Time.factor("min"), Some(60.0));
    }
}
