//! Units of measured logs (MODEL.md Section 1): the spellings CSV column suffixes and LAS
//! curve units use for depth, time and hook load, with their SI factors.

/// SI value = number × factor.
type Table = &'static [(&'static str, f64)];

/// Depth units (to m). `F` is the usual LAS abbreviation of feet.
const DEPTH: Table = &[
    ("m", 1.0),
    ("meter", 1.0),
    ("meters", 1.0),
    ("metre", 1.0),
    ("metres", 1.0),
    ("ft", 0.3048),
    ("f", 0.3048),
    ("feet", 0.3048),
];

/// Time units (to s).
const TIME: Table = &[
    ("s", 1.0),
    ("sec", 1.0),
    ("ms", 1e-3),
    ("min", 60.0),
    ("h", 3600.0),
    ("hr", 3600.0),
];

/// Force units (to N). **Decision**: `tonne`, `tf`, `mt` and `kkgf` are the metric
/// tonne-force (9806.65 N); a bare `ton` is rejected as ambiguous (short ton or tonne).
const FORCE: Table = &[
    ("n", 1.0),
    ("dan", 10.0),
    ("kn", 1e3),
    ("kdan", 1e4),
    ("mn", 1e6),
    ("lbf", 4.448_221_615_260_5),
    ("klbf", 4_448.221_615_260_5),
    ("klb", 4_448.221_615_260_5),
    ("kip", 4_448.221_615_260_5),
    ("kips", 4_448.221_615_260_5),
    ("kgf", 9.806_65),
    ("kkgf", 9_806.65),
    ("tf", 9_806.65),
    ("tonne", 9_806.65),
    ("mt", 9_806.65),
];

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
    fn table(self) -> Table {
        match self {
            Quantity::Depth => DEPTH,
            Quantity::Time => TIME,
            Quantity::HookLoad => FORCE,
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

    /// SI factor of a unit spelling (case-insensitive), `None` if unknown.
    pub(crate) fn factor(self, unit: &str) -> Option<f64> {
        let unit = unit.trim();
        self.table()
            .iter()
            .find(|(name, _)| name.eq_ignore_ascii_case(unit))
            .map(|&(_, f)| f)
    }

    /// The accepted spellings, upper case as LAS files write them, comma separated.
    pub(crate) fn accepted(self) -> String {
        self.table()
            .iter()
            .map(|(name, _)| name.to_ascii_uppercase())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_are_case_insensitive_and_ton_is_rejected() {
        assert_eq!(Quantity::Depth.factor("FT"), Some(0.3048));
        assert_eq!(Quantity::HookLoad.factor("KLBF"), Some(4_448.221_615_260_5));
        assert_eq!(Quantity::HookLoad.factor("kN"), Some(1e3));
        assert_eq!(Quantity::HookLoad.factor("TON"), None);
        assert_eq!(Quantity::Time.factor("min"), Some(60.0));
    }
}
