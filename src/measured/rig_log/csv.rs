//! A CSV rig time log through the one table reader ([`crate::table`]): the header read once
//! ([`CsvLayout`]), then rows, from the whole text or from lines appended to a growing file.

use super::time_order::accept_row;
use super::{RigCurve, RigLog};
use crate::measured::error::MeasuredError;
use crate::table::{self, ColumnSpec, Located, Row, Table};
use crate::units::QuantityKind;

/// A CSV rig log's header: which column is which curve, in which unit.
pub(super) struct CsvLayout {
    /// The table read (its rows taken out).
    table: Table,
    /// The time column.
    time: Located,
}

/// The CSV columns: time, then every curve.
fn csv_columns() -> Vec<ColumnSpec> {
    let mut specs = vec![ColumnSpec {
        name: "time",
        aliases: &["time", "date_time", "datetime"],
        kind: Some(QuantityKind::Time),
        unit: None,
        default_unit: Some("s"),
    }];
    specs.extend(RigCurve::ALL.iter().map(|&c| ColumnSpec {
        name: c.name(),
        aliases: c.aliases(),
        kind: c.kind(),
        unit: None,
        default_unit: c.default_unit(),
    }));
    specs
}

impl CsvLayout {
    /// The layout of a CSV text and its data rows.
    pub(super) fn read(
        text: &str,
        source_name: &str,
    ) -> Result<(CsvLayout, Vec<Row>), MeasuredError> {
        let mut table = table::read(text, source_name, &csv_columns())?;
        let time = table
            .require(0, "time column `time` (ISO 8601, or seconds: `time_s`)")?
            .clone();
        let rows = std::mem::take(&mut table.rows);
        Ok((CsvLayout { table, time }, rows))
    }

    /// A log of this layout's curves without rows.
    pub(super) fn empty_log(&self) -> RigLog {
        let mut out = RigLog {
            files: vec![self.table.source_name.clone()],
            ..RigLog::default()
        };
        for (k, curve) in RigCurve::ALL.iter().enumerate() {
            if let Some(col) = &self.table.columns[k + 1] {
                out.sources.push((*curve, col.name.clone()));
                out.curves[k] = Some(Vec::new());
            }
        }
        out
    }

    /// The rows of `more`, lines appended to the file from 1-based line `first_line` on, after
    /// a row at `before` s.
    pub(super) fn more(
        &self,
        more: &str,
        first_line: usize,
        before: Option<f64>,
    ) -> Result<RigLog, MeasuredError> {
        let rows = self.table.more_rows(more, first_line)?;
        let mut out = self.empty_log();
        self.push_rows(&rows, before, &mut out)?;
        Ok(out)
    }

    /// Appends `rows` to `out` (a log of this layout), the first after a row at `before` s.
    pub(super) fn push_rows(
        &self,
        rows: &[Row],
        before: Option<f64>,
        out: &mut RigLog,
    ) -> Result<(), MeasuredError> {
        let table = &self.table;
        for row in rows {
            let raw = row.fields.get(self.time.position).unwrap_or_default();
            let time = match raw.parse::<f64>() {
                Ok(v) if v.is_finite() => v * self.time.factor,
                _ => crate::time::parse_iso8601_s(raw).ok_or_else(|| {
                    table.invalid(row, &self.time, "an ISO 8601 date-time or a number")
                })?,
            };
            let mut values = Vec::new();
            for k in 0..RigCurve::ALL.len() {
                if let (Some(_), Some(col)) = (&out.curves[k], &table.columns[k + 1]) {
                    values.push((k, table.number(row, col)?.unwrap_or(f64::NAN)));
                }
            }
            if !accept_row(out, before, (time, raw), row.line, &values)? {
                continue;
            }
            out.time_s.push(time);
            out.row_origin.push((0, row.line as u32));
            for (k, v) in values {
                if let Some(c) = out.curves[k].as_mut() {
                    c.push(v);
                }
            }
        }
        Ok(())
    }
}
