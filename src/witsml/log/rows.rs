//! The rows of a WITSML `log`: each `<data>` element read into the columns, in the declared
//! direction, with the values that mean "no reading" (the log's or the curve's `nullValue`, the
//! sentinels −999.25 and 32767, empty fields) and NaN/INF read as missing (NaN).

use super::columns::Columns;
use super::index_text;
use crate::witsml::error::WitsmlError;
use crate::witsml::xml::Ctx;

/// Values that mean "no reading" in rig data stores, besides the log's `nullValue`.
pub const SENTINELS: [f64; 2] = [-999.25, 32767.0];

/// The rows of a log read so far, column by column.
pub(super) struct Rows {
    /// Index of each row: s since the Unix epoch (time) or m (depth).
    pub(super) index: Vec<f64>,
    /// Every column's values (the index column too), NaN where missing.
    pub(super) columns: Vec<Vec<f64>>,
    /// Per column: how many NaN/INF values were read as missing, and the line of the first.
    non_finite: Vec<(usize, u32)>,
    /// Per row: (0, the 1-based line of its `<data>` element).
    pub(super) row_origin: Vec<(usize, u32)>,
}

impl Rows {
    /// No rows yet, of `width` columns.
    pub(super) fn new(width: usize) -> Self {
        Self {
            index: Vec::new(),
            columns: vec![Vec::new(); width],
            non_finite: vec![(0, 0); width],
            row_origin: Vec::new(),
        }
    }

    /// Refuses `row` when its index goes against the declared direction after the previous
    /// row's: a row out of order is never re-sorted silently.
    pub(super) fn check_order(
        &self,
        ctx: &Ctx,
        cols: &Columns,
        row: roxmltree::Node,
    ) -> Result<(), WitsmlError> {
        let (Some(&before), Some(&(_, before_line))) = (self.index.last(), self.row_origin.last())
        else {
            return Ok(());
        };
        let field = row
            .text()
            .unwrap_or("")
            .split(',')
            .nth(cols.index_col)
            .unwrap_or("")
            .trim();
        let out_of_order = cols.index_value(field).is_some_and(|v| {
            if cols.decreasing {
                v > before
            } else {
                v < before
            }
        });
        if !out_of_order {
            return Ok(());
        }
        let direction = if cols.decreasing {
            "decreasing"
        } else {
            "increasing"
        };
        Err(ctx.err(
            row,
            format!(
                "rows out of order in a log whose direction is {direction}: this row's {} `{field}` comes after line {before_line}'s {}; sort the rows or fix the direction",
                cols.index_mnemonic,
                index_text(cols.index_kind, before)
            ),
        ))
    }

    /// Reads the `<data>` element `row` (at 1-based `line`) into the columns; an error for a
    /// field count that is not the column count, an index not read, a curve value not a number.
    pub(super) fn push(
        &mut self,
        ctx: &Ctx,
        cols: &Columns,
        row: roxmltree::Node,
        line: u32,
    ) -> Result<(), WitsmlError> {
        let fields: Vec<&str> = row.text().unwrap_or("").split(',').collect();
        if fields.len() != cols.mnemonics.len() {
            return Err(ctx.err(
                row,
                format!(
                    "{} values on a row of a log with {} curves in mnemonicList",
                    fields.len(),
                    cols.mnemonics.len()
                ),
            ));
        }
        for (col, field) in fields.iter().enumerate() {
            let field = field.trim();
            let value = if col == cols.index_col {
                let value = cols.finite_index(ctx, row, field)?;
                self.index.push(value);
                value
            } else {
                self.curve_value(ctx, cols, row, col, field, line)?
            };
            self.columns[col].push(value);
        }
        self.row_origin.push((0, line));
        Ok(())
    }

    /// The value of `field`, in curve column `col` of `row` (at `line`): NaN when empty,
    /// missing (null or sentinel), NaN/INF (counted for the warning) or text in a curve that
    /// is not numeric; an error for text in a numeric curve.
    fn curve_value(
        &mut self,
        ctx: &Ctx,
        cols: &Columns,
        row: roxmltree::Node,
        col: usize,
        field: &str,
        line: u32,
    ) -> Result<f64, WitsmlError> {
        if field.is_empty() {
            return Ok(f64::NAN);
        }
        let (curve_null, numeric) = cols.nulls[col];
        match field.parse::<f64>() {
            Ok(v) if !v.is_finite() => {
                let (count, first_line) = &mut self.non_finite[col];
                if *count == 0 {
                    *first_line = line;
                }
                *count += 1;
                Ok(f64::NAN)
            }
            Ok(v) if is_missing(v, cols.log_null, curve_null) => Ok(f64::NAN),
            Ok(v) => Ok(v),
            Err(_) if !numeric => Ok(f64::NAN),
            Err(_) => Err(ctx.err(
                row,
                format!(
                    "curve {}: expected a number, found `{field}`",
                    cols.mnemonics[col]
                ),
            )),
        }
    }

    /// One warning per curve of `mnemonics` that had NaN/INF values read as missing, naming
    /// `file`, the count and the first line.
    pub(super) fn non_finite_warnings(&self, file: &str, mnemonics: &[String]) -> Vec<String> {
        self.non_finite
            .iter()
            .zip(mnemonics)
            .filter(|((count, _), _)| *count > 0)
            .map(|((count, first_line), m)| {
                format!("{file}: {count} NaN/INF value(s) of curve {m} (the first at line {first_line}) read as missing")
            })
            .collect()
    }
}

/// Whether `v` means "no reading": a sentinel, the log's `nullValue` or the curve's own.
fn is_missing(v: f64, log_null: Option<f64>, curve_null: Option<f64>) -> bool {
    SENTINELS.contains(&v) || Some(v) == log_null || Some(v) == curve_null
}

/// 1-based line numbers of byte offsets visited in increasing order (one pass over the text).
pub(super) struct LineCounter<'a> {
    /// The text, as bytes.
    bytes: &'a [u8],
    /// Bytes counted so far.
    offset: usize,
    /// The line at `offset`.
    line: u32,
}

impl<'a> LineCounter<'a> {
    /// A counter at the start of `text` (line 1).
    pub(super) fn new(text: &'a str) -> Self {
        Self {
            bytes: text.as_bytes(),
            offset: 0,
            line: 1,
        }
    }

    /// The 1-based line of byte `offset` (at or after the previous one asked for).
    pub(super) fn line_at(&mut self, offset: usize) -> u32 {
        let end = offset.min(self.bytes.len());
        if end > self.offset {
            self.line += self.bytes[self.offset..end]
                .iter()
                .filter(|&&b| b == b'\n')
                .count() as u32;
            self.offset = end;
        }
        self.line
    }
}
