//! WITSML unit-of-measure (`uom`) conversion to SI. Units come from the one unit catalogue
//! ([`crate::units::catalog`]); this file holds only the spellings of the Energistics unit
//! dictionary (WITSML 1.4.1.1) that differ from the table's (`dega`, `galUS/min`,
//! `lbm/galUS`, `tonf[metric]`, `1000 lbf`), each mapped onto the table's symbol.

/// What a WITSML value measures: a kind of the one unit catalogue.
pub use crate::units::QuantityKind as UomQuantity;

/// WITSML spellings that the unit catalogue spells otherwise: `(WITSML uom, table symbol)`.
const WITSML_SPELLINGS: &[(&str, &str)] = &[
    ("dega", "deg"),
    ("dega/m", "deg/m"),
    ("dega/30m", "deg/30m"),
    ("dega/100ft", "deg/100ft"),
    ("dega/30ft", "deg/30ft"),
    ("dega/ft", "deg/ft"),
    ("tonf[metric]", "tf"),
    ("1000 lbf", "klbf"),
    ("lbm/galUS", "ppg"),
    ("galUS/min", "gpm"),
];

/// Factor from `uom` to SI for `quantity` (WITSML spelling first, then the unit catalogue), or
/// `None` for a unit not accepted for this quantity.
pub fn factor(quantity: UomQuantity, uom: &str) -> Option<f64> {
    let uom = uom.trim();
    let symbol = WITSML_SPELLINGS
        .iter()
        .find(|(witsml, _)| *witsml == uom)
        .map_or(uom, |&(_, symbol)| symbol);
    quantity.factor(symbol)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_against_definitions() {
        assert_eq!(factor(UomQuantity::Length, "ft"), Some(0.3048));
        assert_eq!(factor(UomQuantity::Force, "kgf"), Some(9.80665));
        let dls = factor(UomQuantity::AnglePerLength, "dega/30m").unwrap();
        assert!((dls * 30.0 - 1f64.to_radians()).abs() < 1e-15);
        let ppg = factor(UomQuantity::Density, "lbm/galUS").unwrap();
        assert!((ppg - 119.826_427).abs() < 1e-5);
        assert_eq!(factor(UomQuantity::Frequency, "rpm"), Some(1.0 / 60.0));
        assert_eq!(factor(UomQuantity::Frequency, "c/s"), Some(1.0));
        assert_eq!(factor(UomQuantity::Force, "furlong"), None);
        // Every WITSML spelling maps onto a unit the table knows.
        for (witsml, symbol) in WITSML_SPELLINGS {
            let known = UomQuantity::ALL.iter().any(|k| k.factor(symbol).is_some());
            assert!(known, "{witsml} -> {symbol}");
        }
    }
}
