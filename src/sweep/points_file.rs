//! Listed sweeps: `--points FILE.csv` with a header naming any of the columns `amplitude_N`,
//! `frequency_Hz`, `placement_m` and `scheme` (missing columns take the scenario's value;
//! values may carry units). Points keep the file's order; every row has one field per header
//! column ([`crate::row_width`]).

use super::grid::{short_hash, Grid, SweepPoint};
use super::SweepError;
use crate::analysis::HotSetting;
use crate::dynamics::FrictionScheme;
use crate::limits::{FREQUENCY_HZ, SWEEP_POINTS};
use crate::row_width::RowWidth;
use crate::scenario::Scenario;
use crate::table_lines::KeptLines;
use crate::units::{parse_quantity, Dimension, UnitSystem};
use std::collections::HashMap;
use std::path::Path;

const COLUMNS: [&str; 4] = ["amplitude_N", "frequency_Hz", "placement_m", "scheme"];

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
        let kept = KeptLines::new(text.strip_prefix('\u{feff}').unwrap_or(text));
        let header_line = kept.line_in_file(1);
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_reader(kept.body.as_bytes());
        let headers = reader
            .headers()
            .map_err(|e| at(header_line, format!("cannot read the header: {e}")))?
            .clone();
        let mut column = [None; 4];
        for (i, h) in headers.iter().enumerate() {
            let k = COLUMNS
                .iter()
                .position(|c| c.eq_ignore_ascii_case(h))
                .ok_or_else(|| {
                    at(
                        header_line,
                        format!("unknown column `{h}` (columns: {})", COLUMNS.join(", ")),
                    )
                })?;
            if column[k].replace(i).is_some() {
                return Err(at(header_line, format!("column `{h}` appears twice")));
            }
        }
        let mut points = Vec::new();
        let mut seen: HashMap<String, usize> = HashMap::new();
        for record in reader.records() {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, |p| kept.line_in_file(p.line()));
                match e.kind() {
                    csv::ErrorKind::UnequalLengths {
                        expected_len, len, ..
                    } => {
                        let width = RowWidth::check(
                            *len as usize,
                            *expected_len as usize,
                            header_line as u64,
                        );
                        at(line, width.err().map_or(e.to_string(), |w| w.to_string()))
                    }
                    _ => at(line, format!("not valid CSV: {e}")),
                }
            })?;
            let line = record.position().map_or(0, |p| kept.line_in_file(p.line()));
            let cell = |k: usize| column[k].and_then(|i| record.get(i));
            let number =
                |k: usize, dimension: Dimension, default: f64| -> Result<f64, SweepError> {
                    match cell(k) {
                        None => Ok(default),
                        Some(text) => {
                            let v = parse_quantity(text, dimension, UnitSystem::Si)
                                .map_err(|e| at(line, format!("column {}: {e}", COLUMNS[k])))?;
                            let ok = if k == 1 {
                                FREQUENCY_HZ.accepts(v)
                            } else {
                                v >= 0.0
                            };
                            if !ok {
                                return Err(at(
                                    line,
                                    format!(
                                        "column {}: the value must be {}, found `{text}`",
                                        COLUMNS[k],
                                        if k == 1 {
                                            FREQUENCY_HZ.range_text()
                                        } else {
                                            "at least 0".to_string()
                                        }
                                    ),
                                ));
                            }
                            Ok(v)
                        }
                    }
                };
            let setting = HotSetting {
                amplitude_n: number(0, Dimension::Force, scenario.hot.amplitude_n)?,
                frequency_hz: number(1, Dimension::Frequency, scenario.hot.frequency_hz)?,
                placement_m: number(2, Dimension::Length, scenario.hot.placement_from_bit_m)?,
                further_placements_m: Default::default(),
            };
            let scheme = match cell(3) {
                None => scenario.friction.scheme,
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
        if points.is_empty() {
            return Err(SweepError::file(
                path,
                None,
                "no points: add one line per point under the header",
            ));
        }
        let description = format!(
            "listed: {} points, sha256 {}",
            points.len(),
            short_hash(&bytes)
        );
        Ok(Grid::from_points(points, description))
    }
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
        assert_eq!(
            g.points[0].setting,
            HotSetting {
                amplitude_n: 20e3,
                frequency_hz: 16.0,
                placement_m: 400.0,
                further_placements_m: Default::default()
            }
        );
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
                "line 2: column frequency_Hz: the value must be above 0",
            ),
            ("placement_m\n", "no points"),
        ] {
            std::fs::write(&path, text).unwrap();
            let e = Grid::listed(&path, &scenario()).unwrap_err().to_string();
            assert!(e.contains("p.csv") && e.contains(needle), "{text:?}: {e}");
        }
    }
}
