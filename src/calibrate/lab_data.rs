//! Lab friction tables (MODEL.md Section 12, paper Tables 1 and 2) read from CSV.
//!
//! Lines starting with `#` (after optional blanks) and blank lines are skipped. The first other
//! line is the header; columns are found by name (case-insensitive, any order, extra columns
//! ignored). Every data row has as many fields as the header ([`crate::row_width`]). Every value must be a finite positive number; errors name the source, the 1-based
//! line and the column.

use std::path::Path;

use super::error::CalibrationError;
use crate::friction::EmpiricalReading;
use crate::row_width::RowWidth;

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
}

/// A required column: its canonical name, accepted header spellings and what it holds.
struct Column {
    name: &'static str,
    aliases: &'static [&'static str],
    expected: &'static str,
}

const SLIDING_COLUMNS: [Column; 3] = [
    Column {
        name: "normal_load_N",
        aliases: &["normal_load_n"],
        expected: "a positive finite number (normal load, N)",
    },
    Column {
        name: "velocity_mm_s",
        aliases: &["velocity_mm_s"],
        expected: "a positive finite number (sliding velocity, mm/s)",
    },
    Column {
        name: "cosf",
        aliases: &["cosf", "mu"],
        expected: "a positive finite number (friction coefficient)",
    },
];

const VIBRATION_COLUMNS: [Column; 6] = [
    Column {
        name: "amplitude_mm",
        aliases: &["amplitude_mm"],
        expected: "a positive finite number (vibration amplitude, mm)",
    },
    Column {
        name: "frequency_Hz",
        aliases: &["frequency_hz"],
        expected: "a positive finite number (vibration frequency, Hz)",
    },
    Column {
        name: "sliding_velocity_mm_s",
        aliases: &["sliding_velocity_mm_s"],
        expected: "a positive finite number (sliding velocity, mm/s)",
    },
    Column {
        name: "normal_load_N",
        aliases: &["normal_load_n"],
        expected: "a positive finite number (normal load, N)",
    },
    Column {
        name: "sliding_friction_N",
        aliases: &["sliding_friction_n"],
        expected: "a positive finite number (pure-sliding friction force, N)",
    },
    Column {
        name: "mu_df",
        aliases: &["mu_df"],
        expected: "a positive finite number (vibrating friction coefficient)",
    },
];

/// Reads the steady-sliding table (MODEL.md Section 12) from a CSV file.
///
/// Required columns: `normal_load_N` (N), `velocity_mm_s` (mm/s), `cosf` or `mu`.
pub fn read_sliding_lab(path: impl AsRef<Path>) -> Result<Vec<SlidingPoint>, CalibrationError> {
    let path = path.as_ref();
    parse_sliding_lab(&read_text(path)?, &path.display().to_string())
}

/// Parses the steady-sliding table (MODEL.md Section 12) from CSV text; `source_name` names
/// the text in error messages.
pub fn parse_sliding_lab(
    text: &str,
    source_name: &str,
) -> Result<Vec<SlidingPoint>, CalibrationError> {
    let rows = parse_table(text, source_name, &SLIDING_COLUMNS)?;
    Ok(rows
        .iter()
        .map(|r| SlidingPoint {
            normal_load_n: r[0],
            velocity_mm_s: r[1],
            mu: r[2],
        })
        .collect())
}

/// Reads the vibration + sliding table (MODEL.md Section 12) from a CSV file.
///
/// Required columns: `amplitude_mm`, `frequency_Hz`, `sliding_velocity_mm_s` (as printed),
/// `normal_load_N`, `sliding_friction_N`, `mu_df`.
pub fn read_vibration_lab(path: impl AsRef<Path>) -> Result<Vec<VibrationPoint>, CalibrationError> {
    let path = path.as_ref();
    parse_vibration_lab(&read_text(path)?, &path.display().to_string())
}

/// Parses the vibration + sliding table (MODEL.md Section 12) from CSV text; `source_name`
/// names the text in error messages.
pub fn parse_vibration_lab(
    text: &str,
    source_name: &str,
) -> Result<Vec<VibrationPoint>, CalibrationError> {
    let rows = parse_table(text, source_name, &VIBRATION_COLUMNS)?;
    Ok(rows
        .iter()
        .map(|r| VibrationPoint {
            amplitude_mm: r[0],
            frequency_hz: r[1],
            sliding_velocity_mm_s: r[2],
            normal_load_n: r[3],
            sliding_friction_n: r[4],
            mu_df: r[5],
        })
        .collect())
}

fn read_text(path: &Path) -> Result<String, CalibrationError> {
    std::fs::read_to_string(path).map_err(|source| CalibrationError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Splits `text` into records and returns, per data row, the required columns' values in the
/// order of `columns`.
fn parse_table(
    text: &str,
    source_name: &str,
    columns: &[Column],
) -> Result<Vec<Vec<f64>>, CalibrationError> {
    // (1-based line of the header, its field count, position of each required column)
    let mut header: Option<(u64, usize, Vec<usize>)> = None;
    let mut rows = Vec::new();
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    for (index, text_line) in text.lines().enumerate() {
        let line = index as u64 + 1;
        let trimmed = text_line.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let record = split_line(trimmed, line, source_name)?;
        match &header {
            None => {
                let positions = locate_columns(&record, line, source_name, columns)?;
                header = Some((line, record.len(), positions));
            }
            Some((header_line, header_fields, positions)) => {
                RowWidth::check(record.len(), *header_fields, *header_line).map_err(|width| {
                    CalibrationError::RowWidth {
                        source_name: source_name.to_string(),
                        line,
                        width,
                    }
                })?;
                rows.push(read_row(&record, line, source_name, columns, positions)?)
            }
        }
    }
    match header {
        None => Err(CalibrationError::Empty {
            source_name: source_name.to_string(),
            expected: columns
                .iter()
                .map(|c| c.name)
                .collect::<Vec<_>>()
                .join(", "),
        }),
        Some((header_line, ..)) if rows.is_empty() => Err(CalibrationError::NoData {
            source_name: source_name.to_string(),
            header_line,
        }),
        Some(_) => Ok(rows),
    }
}

/// Splits one line into trimmed fields (CSV quoting allowed within the line).
fn split_line(
    text_line: &str,
    line: u64,
    source_name: &str,
) -> Result<csv::StringRecord, CalibrationError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text_line.as_bytes());
    let mut record = csv::StringRecord::new();
    match reader.read_record(&mut record) {
        Ok(_) => Ok(record),
        Err(e) => Err(CalibrationError::Csv {
            source_name: source_name.to_string(),
            line,
            message: e.to_string(),
        }),
    }
}

fn locate_columns(
    record: &csv::StringRecord,
    line: u64,
    source_name: &str,
    columns: &[Column],
) -> Result<Vec<usize>, CalibrationError> {
    columns
        .iter()
        .map(|column| {
            record
                .iter()
                .position(|h| column.aliases.iter().any(|a| h.eq_ignore_ascii_case(a)))
                .ok_or_else(|| CalibrationError::MissingColumn {
                    source_name: source_name.to_string(),
                    line,
                    column: column.name.to_string(),
                    found: record.iter().collect::<Vec<_>>().join(", "),
                })
        })
        .collect()
}

fn read_row(
    record: &csv::StringRecord,
    line: u64,
    source_name: &str,
    columns: &[Column],
    positions: &[usize],
) -> Result<Vec<f64>, CalibrationError> {
    columns
        .iter()
        .zip(positions)
        .map(|(column, &position)| {
            // The row has the header's width (checked by the caller), so the field is there.
            let field = record.get(position).unwrap_or_default();
            match field.parse::<f64>() {
                Ok(value) if value.is_finite() && value > 0.0 => Ok(value),
                _ => Err(CalibrationError::InvalidField {
                    source_name: source_name.to_string(),
                    line,
                    column: column.name.to_string(),
                    expected: column.expected.to_string(),
                    found: field.to_string(),
                }),
            }
        })
        .collect()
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
