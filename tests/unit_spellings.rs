//! Every spelling of every depth, time and force unit, read through every reader that reads
//! that kind (scenario quantity, survey CSV, measured CSV, LAS, WITSML `uom`), gives the one
//! table's factor, and that factor matches an independent definition.

use hotadvisor::measured::{parse_csv, parse_las};
use hotadvisor::survey::LengthUnit;
use hotadvisor::units::catalog::{QuantityKind, Unit};
use hotadvisor::units::{parse_quantity, Dimension, UnitSystem};

/// Independent definitions of the factors, SI per unit, written out here.
fn independent(unit: &Unit) -> f64 {
    let lbf = 4.4482216152605;
    match unit.symbols[0] {
        "m" | "N" | "s" => 1.0,
        "km" => 1000.0,
        "cm" => 0.01,
        "mm" => 0.001,
        "ft" => 0.3048,
        "ftUS" => 0.3048006096,
        "in" => 0.0254,
        "daN" => 10.0,
        "kN" => 1000.0,
        "kdaN" => 1e4,
        "MN" => 1e6,
        "lbf" => lbf,
        "klbf" => 1000.0 * lbf,
        "kgf" => 9.80665,
        "tf" => 9806.65,
        "ms" => 0.001,
        "min" => 60.0,
        "h" => 3600.0,
        other => panic!("no independent definition for `{other}`"),
    }
}

fn close(a: f64, b: f64) -> bool {
    ((a - b) / b).abs() < 1e-9
}

#[test]
fn every_spelling_reads_the_same_in_every_reader() {
    let kinds = [
        (QuantityKind::Length, Dimension::Length, "md", "DEPT"),
        (QuantityKind::Time, Dimension::Time, "time", "TIME"),
        (QuantityKind::Force, Dimension::Force, "hook_load", "HKLD"),
    ];
    for (kind, dimension, column, curve) in kinds {
        for unit in kind.units() {
            let si = independent(unit);
            assert!(close(unit.factor_to_si, si), "{}", unit.symbols[0]);
            for symbol in unit.symbols {
                let scenario = parse_quantity(&format!("2 {symbol}"), dimension, UnitSystem::Si);
                assert_eq!(scenario, Ok(2.0 * unit.factor_to_si), "scenario `{symbol}`");
                let witsml = hotadvisor::witsml::uom::factor(kind, symbol);
                assert_eq!(witsml, Some(unit.factor_to_si), "uom `{symbol}`");
                // Measured CSV and LAS: the unit on the column or curve, hook load 1 N.
                let (csv, las) = match kind {
                    QuantityKind::Force => (
                        format!("md_m,{column}_{symbol}\n1,2\n"),
                        format!("~C\n DEPT.M :\n {curve}.{symbol} :\n~A\n1 2\n"),
                    ),
                    _ => (
                        format!("{column}_{symbol},hook_load_N\n2,1\n"),
                        format!("~C\n {curve}.{symbol} :\n HKLD.N :\n~A\n2 1\n"),
                    ),
                };
                for log in [parse_csv(&csv, "u.csv"), parse_las(&las, "u.las")] {
                    let log = log.unwrap_or_else(|e| panic!("`{symbol}`: {e}"));
                    let p = log.points[0];
                    let read = match kind {
                        QuantityKind::Force => p.hook_load_n,
                        QuantityKind::Length => p.md_m.unwrap_or(f64::NAN),
                        _ => p.time_s.unwrap_or(f64::NAN),
                    };
                    assert_eq!(read, 2.0 * unit.factor_to_si, "log `{symbol}`");
                }
                if kind == QuantityKind::Length {
                    let text = format!("md_{symbol},inc,azi\n0,0,0\n2,1,0\n");
                    let stations = hotadvisor::survey::parse_csv(&text, "u.csv", LengthUnit::Metre)
                        .unwrap_or_else(|e| panic!("survey `{symbol}`: {e}"));
                    assert_eq!(
                        stations[1].md_m,
                        2.0 * unit.factor_to_si,
                        "survey `{symbol}`"
                    );
                }
            }
        }
    }
}
