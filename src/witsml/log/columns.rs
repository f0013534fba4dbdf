//! The header of a WITSML `log`: the columns of its `<logData>` (`mnemonicList`, `unitList`),
//! the index curve and its unit, and each curve's own `nullValue` and data type from
//! `logCurveInfo`.

use super::IndexKind;
use crate::time::parse_iso8601_s;
use crate::witsml::error::WitsmlError;
use crate::witsml::uom::{self, UomQuantity};
use crate::witsml::xml::{child, children, Ctx};
use std::collections::HashMap;

/// The columns of a log's `<logData>` and how the fields of each are read (the log's header).
pub(super) struct Columns {
    /// What the log is indexed by.
    pub(super) index_kind: IndexKind,
    /// The index curve's mnemonic.
    pub(super) index_mnemonic: String,
    /// The index curve's column.
    pub(super) index_col: usize,
    /// m per unit of a depth index (1 for a time index, read in s since the Unix epoch).
    index_factor: f64,
    /// Whether the rows run in decreasing index (`direction`), else increasing.
    pub(super) decreasing: bool,
    /// Every column's mnemonic, in `mnemonicList` order.
    pub(super) mnemonics: Vec<String>,
    /// Every column's unit as written in `unitList`.
    pub(super) units: Vec<String>,
    /// Per column: the curve's own `nullValue`, and whether its values are numbers (not
    /// `string` or `date time`).
    pub(super) nulls: Vec<(Option<f64>, bool)>,
    /// The log's `nullValue`.
    pub(super) log_null: Option<f64>,
}

impl Columns {
    /// Reads the columns of `data` (the `<logData>` of the log `node`) whose index is
    /// `index_mnemonic`, of kind `index_kind`: refuses a mnemonic listed twice, a unit count
    /// that is not the mnemonic count, an index curve not listed, a depth index unit not known.
    pub(super) fn read(
        ctx: &Ctx,
        node: roxmltree::Node,
        data: roxmltree::Node,
        index_kind: IndexKind,
        index_mnemonic: String,
    ) -> Result<Self, WitsmlError> {
        let mnemonics = column_list(ctx, data, "mnemonicList")?;
        refuse_repeated_mnemonics(ctx, data, &mnemonics)?;
        let units = column_list(ctx, data, "unitList")?;
        if units.len() != mnemonics.len() {
            let at = child(data, "unitList").unwrap_or(data);
            return Err(ctx.err(
                at,
                format!(
                    "{} units for {} mnemonics in mnemonicList",
                    units.len(),
                    mnemonics.len()
                ),
            ));
        }
        let index_col = mnemonics
            .iter()
            .position(|m| *m == index_mnemonic)
            .ok_or_else(|| {
                ctx.err(
                    data,
                    format!("the index curve `{index_mnemonic}` is not in mnemonicList"),
                )
            })?;
        let index_factor = match index_kind {
            IndexKind::Time => 1.0,
            IndexKind::Depth => depth_index_factor(ctx, data, &units[index_col])?,
        };
        let info = curve_info(ctx, node);
        let nulls = mnemonics
            .iter()
            .map(|m| info.get(m.as_str()).copied().unwrap_or((None, true)))
            .collect();
        Ok(Self {
            index_kind,
            index_mnemonic,
            index_col,
            index_factor,
            decreasing: ctx.text(node, "direction") == Some("decreasing"),
            mnemonics,
            units,
            nulls,
            log_null: ctx
                .text(node, "nullValue")
                .and_then(|t| t.parse::<f64>().ok()),
        })
    }

    /// The index value of the index field `field` (s since the Unix epoch, or m); `None` if it
    /// does not read as the index kind.
    pub(super) fn index_value(&self, field: &str) -> Option<f64> {
        match self.index_kind {
            IndexKind::Time => parse_iso8601_s(field),
            IndexKind::Depth => field.parse::<f64>().ok().map(|d| d * self.index_factor),
        }
    }

    /// The index value of the index field `field` of `row`, or an error naming what was
    /// expected when it is not a finite date-time or depth.
    pub(super) fn finite_index(
        &self,
        ctx: &Ctx,
        row: roxmltree::Node,
        field: &str,
    ) -> Result<f64, WitsmlError> {
        self.index_value(field)
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                ctx.err(
                    row,
                    format!(
                        "index `{}`: expected {}, found `{field}`",
                        self.index_mnemonic,
                        match self.index_kind {
                            IndexKind::Time => "an ISO 8601 date-time",
                            IndexKind::Depth => "a depth",
                        }
                    ),
                )
            })
    }
}

/// The comma-separated list `name` (`mnemonicList`, `unitList`) of `data`, each entry trimmed.
fn column_list(ctx: &Ctx, data: roxmltree::Node, name: &str) -> Result<Vec<String>, WitsmlError> {
    Ok(ctx
        .text(data, name)
        .ok_or_else(|| ctx.err(data, format!("missing <{name}>")))?
        .split(',')
        .map(|s| s.trim().to_string())
        .collect())
}

/// Refuses a mnemonic listed twice in the `mnemonicList` of `data` (which column is the curve
/// would be ambiguous).
fn refuse_repeated_mnemonics(
    ctx: &Ctx,
    data: roxmltree::Node,
    mnemonics: &[String],
) -> Result<(), WitsmlError> {
    for (k, m) in mnemonics.iter().enumerate() {
        if let Some(first) = mnemonics[..k].iter().position(|other| other == m) {
            let at = child(data, "mnemonicList").unwrap_or(data);
            return Err(ctx.err(
                at,
                format!(
                    "mnemonic {m} is listed twice (columns {} and {}): which column is the curve is ambiguous; remove one",
                    first + 1,
                    k + 1
                ),
            ));
        }
    }
    Ok(())
}

/// m per `unit` of a depth index; an error at `data` for a unit not known for a length.
fn depth_index_factor(ctx: &Ctx, data: roxmltree::Node, unit: &str) -> Result<f64, WitsmlError> {
    uom::factor(UomQuantity::Length, unit).ok_or_else(|| {
        ctx.err(
            data,
            format!(
                "index unit `{unit}` is not known for a depth; expected one of {}",
                UomQuantity::Length.accepted()
            ),
        )
    })
}

/// Per mnemonic of the log `node`'s `logCurveInfo`: the curve's own `nullValue` and whether
/// its values are numbers (`typeLogData` neither `string` nor `date time`).
fn curve_info<'a>(
    ctx: &Ctx<'a, '_>,
    node: roxmltree::Node<'a, '_>,
) -> HashMap<&'a str, (Option<f64>, bool)> {
    children(node, "logCurveInfo")
        .filter_map(|c| {
            let mnemonic = ctx.text(c, "mnemonic")?;
            let null = ctx.text(c, "nullValue").and_then(|t| t.parse::<f64>().ok());
            let numeric = !matches!(
                ctx.text(c, "typeLogData"),
                Some("string") | Some("date time")
            );
            Some((mnemonic, (null, numeric)))
        })
        .collect()
}
