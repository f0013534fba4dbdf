//! `log` objects: time- or depth-indexed curves from `<logData>` (`mnemonicList`,
//! `unitList`, comma-separated `<data>` rows), and the joining of a log split over several
//! files on its index.
//!
//! - this file: [`WitsmlLog`] and its curves, and the reading of one `log` object;
//! - `columns`: its header (the columns, the index curve, each curve's `nullValue`);
//! - `rows`: its `<data>` rows, and the values read as missing ([`SENTINELS`]);
//! - `join`: [`join_logs`], the parts of a log split over several files joined on the index.
//!
//! Values equal to the log's `nullValue` (or a curve's own), the sentinels −999.25 and 32767,
//! and empty fields are missing (NaN). Units stay as written until a curve is asked for in a
//! quantity ([`WitsmlLog::curve_si`]), so curves hotadvisor does not use never fail on a unit.

mod columns;
mod join;
mod rows;

pub use join::join_logs;
pub use rows::SENTINELS;

use super::error::WitsmlError;
use super::source::ObjectSource;
use super::uom::UomQuantity;
use super::xml::{child, children, Ctx};
use columns::Columns;
use rows::{LineCounter, Rows};

/// What a log is indexed by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum IndexKind {
    /// Date-time: the index is in s since the Unix epoch.
    Time,
    /// Measured depth: the index is in m.
    Depth,
}

/// One curve, values as written (unit `unit`), NaN where missing.
#[derive(Debug, Clone, PartialEq)]
pub struct LogCurve {
    /// The mnemonic.
    pub mnemonic: String,
    /// The unit as written in `unitList`.
    pub unit: String,
    /// One value per row (NaN = missing).
    pub values: Vec<f64>,
}

/// A log (possibly joined from several files), rows in increasing index.
#[derive(Debug, Clone, PartialEq)]
pub struct WitsmlLog {
    /// The file(s) it came from, in index order.
    pub files: Vec<String>,
    /// `uid` of the log.
    pub uid: String,
    /// `<name>` (e.g. "GwdTime").
    pub name: String,
    /// `uidWell` attribute.
    pub well_uid: String,
    /// Time or depth index.
    pub index_kind: IndexKind,
    /// The index curve's mnemonic.
    pub index_mnemonic: String,
    /// Index of each row: s since the Unix epoch (time) or m (depth).
    pub index: Vec<f64>,
    /// Curves other than the index.
    pub curves: Vec<LogCurve>,
    /// Per row: (position in `files`, 1-based line of its `<data>` element).
    pub row_origin: Vec<(usize, u32)>,
    /// Rows dropped because their index repeated another row's with no value differing (the
    /// last row of one part is repeated as the first row of the next).
    pub repeated_rows_dropped: usize,
    /// What was read as missing or merged, each with its count, for the user to see (printed
    /// and recorded in the JSON of the commands that use the log).
    pub warnings: Vec<String>,
}

impl WitsmlLog {
    /// The curve called `mnemonic`.
    pub fn curve(&self, mnemonic: &str) -> Option<&LogCurve> {
        self.curves.iter().find(|c| c.mnemonic == mnemonic)
    }

    /// The first of `names` the log holds, converted to SI as `quantity`; `None` if the log
    /// has none of them; an error for a unit not known for the quantity.
    pub fn curve_si(
        &self,
        names: &[&str],
        quantity: UomQuantity,
    ) -> Result<Option<(String, Vec<f64>)>, WitsmlError> {
        let Some(curve) = names.iter().find_map(|n| self.curve(n)) else {
            return Ok(None);
        };
        let factor =
            super::uom::factor(quantity, &curve.unit).ok_or_else(|| WitsmlError::File {
                file: self.files.join(", "),
                message: format!(
                    "log `{}`, curve {}: unit `{}` is not known for {}; expected one of {}",
                    self.name,
                    curve.mnemonic,
                    curve.unit,
                    quantity.name(),
                    quantity.accepted()
                ),
            })?;
        let values = curve.values.iter().map(|v| v * factor).collect();
        Ok(Some((curve.mnemonic.clone(), values)))
    }

    /// "file:line" of row `row`, for messages.
    pub fn row_place(&self, row: usize) -> String {
        let (file, line) = self.row_origin[row];
        format!("{}:{line}", self.files[file])
    }

    /// The mnemonics of every curve, comma separated.
    pub fn mnemonics(&self) -> String {
        self.curves
            .iter()
            .map(|c| c.mnemonic.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// Reads the `log` object `node` of a document (`text`, for row line numbers).
pub fn read_log(ctx: &Ctx, node: roxmltree::Node, text: &str) -> Result<WitsmlLog, WitsmlError> {
    let index_kind = read_index_kind(ctx, node)?;
    let index_mnemonic = ctx
        .text(node, "indexCurve")
        .ok_or_else(|| ctx.err(node, "missing <indexCurve>"))?
        .to_string();
    let data = ctx.required(node, "logData")?;
    let columns = Columns::read(ctx, node, data, index_kind, index_mnemonic)?;
    let mut rows = Rows::new(columns.mnemonics.len());
    let mut lines = LineCounter::new(text);
    for row in children(data, "data") {
        let line = lines.line_at(row.range().start);
        rows.check_order(ctx, &columns, row)?;
        rows.push(ctx, &columns, row, line)?;
    }
    let ObjectSource { file, uid } = ctx.source(node);
    let warnings = rows.non_finite_warnings(&file, &columns.mnemonics);
    let Rows {
        index,
        columns: values,
        row_origin,
        ..
    } = rows;
    let Columns {
        index_kind,
        index_mnemonic,
        index_col,
        mnemonics,
        units,
        ..
    } = columns;
    let curves = mnemonics
        .into_iter()
        .zip(units)
        .zip(values)
        .enumerate()
        .filter(|(col, _)| *col != index_col)
        .map(|(_, ((mnemonic, unit), values))| LogCurve {
            mnemonic,
            unit,
            values,
        })
        .collect();
    Ok(WitsmlLog {
        files: vec![file],
        uid,
        name: ctx.object_name(node),
        well_uid: node.attribute("uidWell").unwrap_or("").to_string(),
        index_kind,
        index_mnemonic,
        index,
        curves,
        row_origin,
        repeated_rows_dropped: 0,
        warnings,
    })
}

/// What the log `node` is indexed by, from its `indexType`; an error for a type not read.
fn read_index_kind(ctx: &Ctx, node: roxmltree::Node) -> Result<IndexKind, WitsmlError> {
    match ctx.text(node, "indexType").unwrap_or("") {
        "date time" => Ok(IndexKind::Time),
        "measured depth" | "vertical depth" | "length" => Ok(IndexKind::Depth),
        other => {
            let at = child(node, "indexType").unwrap_or(node);
            Err(ctx.err(
                at,
                format!(
                    "indexType `{other}` is not read; expected `date time` or `measured depth`"
                ),
            ))
        }
    }
}

/// An index value as a user reads it: the date-time, or the depth in m.
fn index_text(kind: IndexKind, value: f64) -> String {
    match kind {
        IndexKind::Time => crate::time::format_iso8601(value),
        IndexKind::Depth => format!("{value} m"),
    }
}
