//! Listed sweeps: `--points FILE.csv`, read by the one table reader ([`crate::table`]), with a
//! header naming any of the columns `amplitude`, `frequency`, `placement` (each with its unit
//! as a suffix or in brackets, default N, Hz and m: `amplitude_N`, `placement_ft`) and
//! `scheme`; a missing column takes the scenario's value, a cell may carry its own unit
//! (`20 kN`). Points keep the file's order; every row has one field per header column.

use super::grid::{short_hash, Grid, SweepPoint};
use super::SweepError;
use crate::dynamics::FrictionScheme;
use crate::limits::SWEEP_POINTS;
use crate::scenario::HotSetting;
use crate::scenario::{Scenario, SETTING_VALUES};
use crate::table::{ColumnSpec, Located, Row, Table};
use crate::units::{parse_quantity, QuantityKind, UnitSystem};
use std::collections::HashMap;
use std::path::Path;

/// The columns of a points file: the setting's values in the order of [`SETTING_VALUES`], then
/// the scheme.
const COLUMNS: [ColumnSpec; 4] = [
    number_column(
        "amplitude_N",
        &["amplitude", "fa"],
        QuantityKind::Force,
        "N",
    ),
    number_column(
        "frequency_Hz",
        &["frequency", "f"],
        QuantityKind::Frequency,
        "Hz",
    ),
    number_column(
        "placement_m",
        &["placement", "d"],
        QuantityKind::Length,
        "m",
    ),
    ColumnSpec {
        name: "scheme",
        aliases: &["scheme"],
        kind: None,
        unit: None,
        default_unit: None,
    },
];

const fn number_column(
    name: &'static str,
    aliases: &'static [&'static str],
    kind: QuantityKind,
    default_unit: &'static str,
) -> ColumnSpec {
    ColumnSpec {
        name,
        aliases,
        kind: Some(kind),
        unit: None,
        default_unit: Some(default_unit),
    }
}

impl Grid {
    /// Read a listed sweep from a CSV file. Errors name the file, line and column.
    pub fn listed(path: &Path, scenario: &Scenario) -> Result<Grid, SweepError> {
        let bytes =
            crate::input_file::read_input(path).map_err(|e| SweepError::io("read", path, e))?;
        let at = |line: usize, message: String| SweepError::file(path, Some(line), message);
        let text = std::str::from_utf8(&bytes).map_err(|e| {
            let offset = e.valid_up_to();
            SweepError::file(
                path,
                None,
                format!("not UTF-8 text (invalid byte at offset {offset})"),
            )
        })?;
        let table = crate::table::read(text, &path.display().to_string(), &COLUMNS)?;
        let names = || COLUMNS.map(|c| c.name).join(", ");
        for (position, cell) in table.header.iter().enumerate() {
            let known = table
                .columns
                .iter()
                .flatten()
                .any(|c| c.position == position);
            if !known {
                return Err(at(
                    table.header_line,
                    format!("unknown column `{cell}` (columns: {})", names()),
                ));
            }
        }
        let scenario_values = [
            scenario.hot.setting.amplitude_n,
            scenario.hot.setting.frequency_hz,
            scenario.hot.setting.placement_m,
        ];
        let mut points = Vec::new();
        let mut seen: HashMap<String, usize> = HashMap::new();
        for row in &table.rows {
            let line = row.line;
            let mut values = scenario_values;
            for (k, value) in values.iter_mut().enumerate() {
                if let Some(column) = &table.columns[k] {
                    if let Some(v) = cell_value(&table, row, column, k).map_err(|m| at(line, m))? {
                        *value = v;
                    }
                }
            }
            let [amplitude_n, frequency_hz, placement_m] = values;
            let setting = HotSetting {
                amplitude_n,
                frequency_hz,
                placement_m,
                further_placements_m: Default::default(),
            };
            let scheme = match table.columns[3]
                .as_ref()
                .map(|c| row.fields.get(c.position).unwrap_or_default())
            {
                None | Some("") => scenario.friction.scheme,
                Some(name) => FrictionScheme::parse(name).ok_or_else(|| {
                    at(
                        line,
                        format!(
                            "column scheme: unknown friction scheme `{name}` (schemes: {})",
                            FrictionScheme::NAMES
                        ),
                    )
                })?,
            };
            if points.len() == SWEEP_POINTS.max {
                return Err(at(
                    line,
                    format!(
                        "more than {} points: a sweep may have {}",
                        SWEEP_POINTS.max,
                        SWEEP_POINTS.help(SWEEP_POINTS.what)
                    ),
                ));
            }
            let point = SweepPoint::new(points.len(), scheme, setting);
            if let Some(first) = seen.insert(point.id.clone(), line) {
                return Err(at(line, format!("the same point as line {first}")));
            }
            points.push(point);
        }
        let description = format!(
            "listed: {} points, sha256 {}",
            points.len(),
            short_hash(&bytes)
        );
        Ok(Grid::from_points(points, description))
    }
}

/// The SI value of number column `k` on `row` (`None` for an empty cell): a number in the
/// header's unit, or a number with its own unit, inside the value's limit
/// ([`SETTING_VALUES`]).
fn cell_value(table: &Table, row: &Row, column: &Located, k: usize) -> Result<Option<f64>, String> {
    let text = row.fields.get(column.position).unwrap_or_default();
    let (_, dimension, limit) = SETTING_VALUES[k];
    let value = match table.number(row, column) {
        Ok(v) => v,
        Err(_) => Some(
            parse_quantity(text, dimension, UnitSystem::Si)
                .map_err(|e| format!("column {}: {e}", COLUMNS[k].name))?,
        ),
    };
    value
        .map(|v| limit.check_shown(v, &format!("`{text}`")))
        .transpose()
        .map_err(|e| format!("column {}: {e}", COLUMNS[k].name))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario() -> Scenario {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/well-xx1.toml");
        Scenario::from_path(&path).expect("well-xx1 loads")
    }

    #[test]
    fn listed_points_keep_order_and_defaults() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.csv");
        std::fs::write(
            &path,
            "placement_m,amplitude_N,scheme\n400,20kN,coulomb\n# skip\n100, 10000 ,dr+dahl\n",
        )
        .unwrap();
        let g = Grid::listed(&path, &scenario()).unwrap();
        assert_eq!(g.len(), 2);
        assert_eq!(g.points[0].setting, HotSetting::single(20e3, 16.0, 400.0));
        assert_eq!(g.points[1].scheme, FrictionScheme::DrDahl);
        assert_eq!(g.points[1].index, 1);
    }

    #[test]
    fn listed_errors_name_file_and_line() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.csv");
        for (text, needle) in [
            ("placement_m,depth\n1,2\n", "line 1: unknown column `depth`"),
            ("placement_m\n100\nabc\n", "line 3: column placement_m"),
            (
                "placement_m\n100\n100\n",
                "line 3: the same point as line 2",
            ),
            (
                "frequency_Hz\n0\n",
                "line 2: column frequency_Hz: the HOT frequency must be above 0",
            ),
            ("placement_m\n", "no data rows after the header"),
        ] {
            std::fs::write(&path, text).unwrap();
            let e = Grid::listed(&path, &scenario()).unwrap_err().to_string();
            assert!(e.contains("p.csv") && e.contains(needle), "{text:?}: {e}");
        }
    }
}
