//! Lab friction tables (MODEL.md Section 12, paper Tables 1 and 2) read from CSV.
//!
//! Read by the one table reader ([`crate::table`]): lines starting with `#` and blank lines
//! are skipped; the first other line is the header; columns are found by name
//! (case-insensitive, any order, extra columns ignored) with the unit in the suffix
//! (`normal_load_N`, `normal_load_kN`, `velocity_mm_s`, `amplitude_mm`, `frequency_Hz`) and
//! converted to the unit the fits use. Every data row has as many fields as the header
//! ([`crate::table::row_width`]). Every value must be a finite positive number; errors name the
//! source, the 1-based line and the column.

use std::path::Path;

use super::error::CalibrationError;
use crate::friction::EmpiricalReading;
use crate::table::{self, ColumnSpec};
use crate::units::QuantityKind;

/// One steady-sliding lab test (MODEL.md Section 12, `lab-sliding-friction.csv`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SlidingPoint {
    /// Normal load P (N). Column `normal_load_N`.
    pub normal_load_n: f64,
    /// Sliding velocity (mm/s). Column `velocity_mm_s`.
    pub velocity_mm_s: f64,
    /// Average steady sliding friction coefficient (dimensionless). Column `cosf` or `mu`.
    pub mu: f64,
}

/// One vibration + sliding lab test (MODEL.md Section 12, `lab-vibration-friction.csv`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VibrationPoint {
    /// Vibration displacement amplitude Ua (mm). Column `amplitude_mm`.
    pub amplitude_mm: f64,
    /// Vibration frequency f (Hz). Column `frequency_Hz`.
    pub frequency_hz: f64,
    /// Sliding velocity vs as printed in the table (mm/s). Column `sliding_velocity_mm_s`.
    pub sliding_velocity_mm_s: f64,
    /// Normal load FN (N). Column `normal_load_N`.
    pub normal_load_n: f64,
    /// Pure-sliding friction force Fsf (N). Column `sliding_friction_N`.
    pub sliding_friction_n: f64,
    /// Average vibrating friction coefficient μdf (dimensionless). Column `mu_df`.
    pub mu_df: f64,
}

impl VibrationPoint {
    /// Vibration velocity amplitude `va = 2π·f·Ua` (mm/s) (MODEL.md Section 6, law 4).
    pub fn vibration_velocity_mm_s(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.frequency_hz * self.amplitude_mm
    }

    /// Sliding velocity vs (mm/s) under one reading of the printed column (MODEL.md
    /// Section 12): as printed, or divided by 100.
    pub fn sliding_velocity_for(&self, reading: EmpiricalReading) -> f64 {
        match reading {
            EmpiricalReading::AsPrinted => self.sliding_velocity_mm_s,
            EmpiricalReading::Scaled => self.sliding_velocity_mm_s / 100.0,
        }
    }

    /// Velocity ratio `ξ = va/vs` (dimensionless) under one reading (MODEL.md Section 6, law 4).
    pub fn velocity_ratio(&self, reading: EmpiricalReading) -> f64 {
        self.vibration_velocity_mm_s() / self.sliding_velocity_for(reading)
    }

    /// Measured pure-sliding coefficient `Fsf/FN` (dimensionless).
    pub fn sliding_mu(&self) -> f64 {
        self.sliding_friction_n / self.normal_load_n
    }

    /// The tests as `(ξ, measured μdf)` under one reading: the data points of every vibration
    /// fit's chart.
    pub fn xi_mu_points(points: &[VibrationPoint], reading: EmpiricalReading) -> Vec<(f64, f64)> {
        points
            .iter()
            .map(|p| (p.velocity_ratio(reading), p.mu_df))
            .collect()
    }
}

/// A column of a lab table, in the unit the fits use (`unit`).
const fn column(
    name: &'static str,
    aliases: &'static [&'static str],
    kind: Option<QuantityKind>,
    unit: Option<&'static str>,
) -> ColumnSpec {
    ColumnSpec {
        name,
        aliases,
        kind,
        unit,
        default_unit: None,
    }
}

const NORMAL_LOAD: ColumnSpec = column(
    "normal_load_N",
    &["normal_load"],
    Some(QuantityKind::Force),
    Some("N"),
);

const SLIDING_COLUMNS: [ColumnSpec; 3] = [
    NORMAL_LOAD,
    column(
        "velocity_mm_s",
        &["velocity"],
        Some(QuantityKind::Velocity),
        Some("mm/s"),
    ),
    column("cosf", &["cosf", "mu"], None, None),
];

const VIBRATION_COLUMNS: [ColumnSpec; 6] = [
    column(
        "amplitude_mm",
        &["amplitude"],
        Some(QuantityKind::Length),
        Some("mm"),
    ),
    column(
        "frequency_Hz",
        &["frequency"],
        Some(QuantityKind::Frequency),
        Some("Hz"),
    ),
    column(
        "sliding_velocity_mm_s",
        &["sliding_velocity"],
        Some(QuantityKind::Velocity),
        Some("mm/s"),
    ),
    NORMAL_LOAD,
    column(
        "sliding_friction_N",
        &["sliding_friction"],
        Some(QuantityKind::Force),
        Some("N"),
    ),
    column("mu_df", &["mu_df"], None, None),
];

/// Reads the steady-sliding table (MODEL.md Section 12) from a CSV file.
///
/// Required columns: `normal_load_N` (N), `velocity_mm_s` (mm/s), `cosf` or `mu`.
pub fn read_sliding_lab(path: impl AsRef<Path>) -> Result<Vec<SlidingPoint>, CalibrationError> {
    read_lab(path.as_ref(), parse_sliding_lab)
}

/// Parses the steady-sliding table (MODEL.md Section 12) from CSV text; `source_name` names
/// the text in error messages.
pub fn parse_sliding_lab(
    text: &str,
    source_name: &str,
) -> Result<Vec<SlidingPoint>, CalibrationError> {
    parse_table(text, source_name, &SLIDING_COLUMNS, |r| SlidingPoint {
        normal_load_n: r[0],
        velocity_mm_s: r[1],
        mu: r[2],
    })
}

/// Reads the vibration + sliding table (MODEL.md Section 12) from a CSV file.
///
/// Required columns: `amplitude_mm`, `frequency_Hz`, `sliding_velocity_mm_s` (as printed),
/// `normal_load_N`, `sliding_friction_N`, `mu_df`.
pub fn read_vibration_lab(path: impl AsRef<Path>) -> Result<Vec<VibrationPoint>, CalibrationError> {
    read_lab(path.as_ref(), parse_vibration_lab)
}

/// Parses the vibration + sliding table (MODEL.md Section 12) from CSV text; `source_name`
/// names the text in error messages.
pub fn parse_vibration_lab(
    text: &str,
    source_name: &str,
) -> Result<Vec<VibrationPoint>, CalibrationError> {
    parse_table(text, source_name, &VIBRATION_COLUMNS, |r| VibrationPoint {
        amplitude_mm: r[0],
        frequency_hz: r[1],
        sliding_velocity_mm_s: r[2],
        normal_load_n: r[3],
        sliding_friction_n: r[4],
        mu_df: r[5],
    })
}

/// Reads a lab file and parses it with `parse`, naming it as the path was given.
fn read_lab<T>(
    path: &Path,
    parse: fn(&str, &str) -> Result<T, CalibrationError>,
) -> Result<T, CalibrationError> {
    let text = crate::input_file::read_input_text(path).map_err(|source| CalibrationError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse(&text, &path.display().to_string())
}

/// Reads `text` with the one table reader and builds one point per data row from the
/// columns' values (in their `unit`, in the order of `columns`); every value must be
/// positive and finite.
fn parse_table<T>(
    text: &str,
    source_name: &str,
    columns: &[ColumnSpec],
    point: impl Fn(&[f64]) -> T,
) -> Result<Vec<T>, CalibrationError> {
    let table = table::read(text, source_name, columns)?;
    let located = columns
        .iter()
        .enumerate()
        .map(|(i, c)| table.require(i, &format!("column `{}`", c.name)))
        .collect::<Result<Vec<_>, _>>()?;
    let mut rows = Vec::with_capacity(table.rows.len());
    for row in &table.rows {
        let values = located
            .iter()
            .map(|column| match table.number(row, column) {
                Ok(Some(value)) if value > 0.0 => Ok(value),
                _ => Err(table.invalid(row, column, "a positive finite number")),
            })
            .collect::<Result<Vec<f64>, _>>()?;
        rows.push(point(&values));
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_numbers_count_comments_and_blank_lines() {
        let text = "# c1\n\n  # c2\nvelocity_mm_s,cosf,normal_load_N\n0.3,0.3,20\n\n0.6,x,20\n";
        let err = parse_sliding_lab(text, "t.csv").unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("t.csv, line 7, column `cosf`"), "{msg}");
    }

    #[test]
    fn columns_in_any_order_and_mu_alias() {
        let text = "mu,extra,velocity_mm_s,Normal_Load_N\n0.25,9,1.5,30\n";
        let pts = parse_sliding_lab(text, "t").unwrap();
        assert_eq!(
            pts,
            vec![SlidingPoint {
                normal_load_n: 30.0,
                velocity_mm_s: 1.5,
                mu: 0.25
            }]
        );
    }
}
