//! `log` objects: time- or depth-indexed curves from `<logData>` (`mnemonicList`,
//! `unitList`, comma-separated `<data>` rows), and the joining of a log split over several
//! files on its index.
//!
//! Values equal to the log's `nullValue` (or a curve's own), the sentinels −999.25 and 32767,
//! and empty fields are missing (NaN). Units stay as written until a curve is asked for in a
//! quantity ([`WitsmlLog::curve_si`]), so curves hotadvisor does not use never fail on a unit.

use super::error::WitsmlError;
use super::source::ObjectSource;
use super::uom::UomQuantity;
use super::xml::{child, children, Ctx};
use crate::time::parse_iso8601_s;
use std::collections::HashMap;

/// Values that mean "no reading" in rig data stores, besides the log's `nullValue`.
pub const SENTINELS: [f64; 2] = [-999.25, 32767.0];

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

/// The columns of a log's `<logData>` and how the fields of each are read (the log's header).
struct Columns {
    /// What the log is indexed by.
    index_kind: IndexKind,
    /// The index curve's mnemonic.
    index_mnemonic: String,
    /// The index curve's column.
    index_col: usize,
    /// m per unit of a depth index (1 for a time index, read in s since the Unix epoch).
    index_factor: f64,
    /// Whether the rows run in decreasing index (`direction`), else increasing.
    decreasing: bool,
    /// Every column's mnemonic, in `mnemonicList` order.
    mnemonics: Vec<String>,
    /// Every column's unit as written in `unitList`.
    units: Vec<String>,
    /// Per column: the curve's own `nullValue`, and whether its values are numbers (not
    /// `string` or `date time`).
    nulls: Vec<(Option<f64>, bool)>,
    /// The log's `nullValue`.
    log_null: Option<f64>,
}

impl Columns {
    /// Reads the columns of `data` (the `<logData>` of the log `node`) whose index is
    /// `index_mnemonic`, of kind `index_kind`: refuses a mnemonic listed twice, a unit count
    /// that is not the mnemonic count, an index curve not listed, a depth index unit not known.
    fn read(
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
    fn index_value(&self, field: &str) -> Option<f64> {
        match self.index_kind {
            IndexKind::Time => parse_iso8601_s(field),
            IndexKind::Depth => field.parse::<f64>().ok().map(|d| d * self.index_factor),
        }
    }

    /// The index value of the index field `field` of `row`, or an error naming what was
    /// expected when it is not a finite date-time or depth.
    fn finite_index(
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
    super::uom::factor(UomQuantity::Length, unit).ok_or_else(|| {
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

/// The rows of a log read so far, column by column.
struct Rows {
    /// Index of each row: s since the Unix epoch (time) or m (depth).
    index: Vec<f64>,
    /// Every column's values (the index column too), NaN where missing.
    columns: Vec<Vec<f64>>,
    /// Per column: how many NaN/INF values were read as missing, and the line of the first.
    non_finite: Vec<(usize, u32)>,
    /// Per row: (0, the 1-based line of its `<data>` element).
    row_origin: Vec<(usize, u32)>,
}

impl Rows {
    /// No rows yet, of `width` columns.
    fn new(width: usize) -> Self {
        Self {
            index: Vec::new(),
            columns: vec![Vec::new(); width],
            non_finite: vec![(0, 0); width],
            row_origin: Vec::new(),
        }
    }

    /// Refuses `row` when its index goes against the declared direction after the previous
    /// row's: a row out of order is never re-sorted silently.
    fn check_order(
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
    fn push(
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
    fn non_finite_warnings(&self, file: &str, mnemonics: &[String]) -> Vec<String> {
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

/// An index value as a user reads it: the date-time, or the depth in m.
fn index_text(kind: IndexKind, value: f64) -> String {
    match kind {
        IndexKind::Time => crate::time::format_iso8601(value),
        IndexKind::Depth => format!("{value} m"),
    }
}

/// 1-based line numbers of byte offsets visited in increasing order (one pass over the text).
struct LineCounter<'a> {
    bytes: &'a [u8],
    offset: usize,
    line: u32,
}

impl<'a> LineCounter<'a> {
    fn new(text: &'a str) -> Self {
        Self {
            bytes: text.as_bytes(),
            offset: 0,
            line: 1,
        }
    }

    fn line_at(&mut self, offset: usize) -> u32 {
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

/// Joins the parts of each log (same well and log `uid`) on the index: rows of all parts in
/// increasing index, a row whose index equals the previous row's dropped. Curves are matched
/// by mnemonic (the column order may differ between parts); a curve missing from a part is
/// missing (NaN) on its rows. Logs come back in the order of their first file.
pub fn join_logs(parts: Vec<WitsmlLog>) -> Result<Vec<WitsmlLog>, WitsmlError> {
    let mut groups: Vec<Vec<WitsmlLog>> = Vec::new();
    for part in parts {
        match groups
            .iter_mut()
            .find(|g| g[0].uid == part.uid && g[0].well_uid == part.well_uid)
        {
            Some(g) => g.push(part),
            None => groups.push(vec![part]),
        }
    }
    groups.into_iter().map(join_group).collect()
}

fn join_group(mut parts: Vec<WitsmlLog>) -> Result<WitsmlLog, WitsmlError> {
    parts.sort_by(|a, b| {
        let first = |l: &WitsmlLog| l.index.first().copied().unwrap_or(f64::INFINITY);
        first(a).total_cmp(&first(b))
    });
    let head = &parts[0];
    let files: Vec<String> = parts.iter().map(|p| p.files[0].clone()).collect();
    for p in &parts[1..] {
        if p.index_kind != head.index_kind || p.index_mnemonic != head.index_mnemonic {
            return Err(WitsmlError::File {
                file: files.join(", "),
                message: format!(
                    "parts of log `{}` (uid {}) have different indexes",
                    head.name, head.uid
                ),
            });
        }
    }
    let mut mnemonics: Vec<(String, String)> = Vec::new();
    for p in &parts {
        for c in &p.curves {
            match mnemonics.iter().find(|(m, _)| *m == c.mnemonic) {
                Some((_, unit)) if *unit != c.unit => {
                    return Err(WitsmlError::File {
                        file: files.join(", "),
                        message: format!(
                            "curve {} of log `{}` is in `{unit}` in one part and `{}` in another",
                            c.mnemonic, head.name, c.unit
                        ),
                    })
                }
                Some(_) => {}
                None => mnemonics.push((c.mnemonic.clone(), c.unit.clone())),
            }
        }
    }
    // (part, row) in increasing index, then the rows of one index value merged: a curve's
    // readings on those rows must agree (missing ones aside); values that differ are refused,
    // never resolved by file order.
    let mut order: Vec<(usize, usize)> = parts
        .iter()
        .enumerate()
        .flat_map(|(p, l)| (0..l.index.len()).map(move |r| (p, r)))
        .collect();
    order.sort_by(|a, b| parts[a.0].index[a.1].total_cmp(&parts[b.0].index[b.1]));
    let at = |&(p, r): &(usize, usize)| parts[p].index[r];
    let mut groups: Vec<&[(usize, usize)]> = Vec::new();
    let mut rest = order.as_slice();
    while let Some(first) = rest.first() {
        let n = rest.iter().take_while(|row| at(row) == at(first)).count();
        groups.push(&rest[..n]);
        rest = &rest[n..];
    }
    let dropped = order.len() - groups.len();
    let mut curves = Vec::with_capacity(mnemonics.len());
    for (mnemonic, unit) in mnemonics {
        let per_part: Vec<Option<&LogCurve>> = parts.iter().map(|p| p.curve(&mnemonic)).collect();
        let value = |&(p, r): &(usize, usize)| per_part[p].map_or(f64::NAN, |c| c.values[r]);
        let mut values = Vec::with_capacity(groups.len());
        for group in &groups {
            let readings: Vec<&(usize, usize)> =
                group.iter().filter(|row| !value(row).is_nan()).collect();
            if let Some(b) = readings.iter().find(|row| value(row) != value(readings[0])) {
                let a = readings[0];
                let place =
                    |&(p, r): &(usize, usize)| format!("{}:{}", files[p], parts[p].row_origin[r].1);
                return Err(WitsmlError::File {
                    file: files.join(", "),
                    message: format!(
                        "log `{}`: the rows at {} ({}) give curve {mnemonic} as {} at {} and {} at {}; which is right is not known: remove one of the rows",
                        head.name,
                        index_text(head.index_kind, at(a)),
                        head.index_mnemonic,
                        value(a),
                        place(a),
                        value(b),
                        place(b)
                    ),
                });
            }
            values.push(readings.first().map_or(f64::NAN, |row| value(row)));
        }
        curves.push(LogCurve {
            mnemonic,
            unit,
            values,
        });
    }
    let kept: Vec<(usize, usize)> = groups.iter().map(|g| g[0]).collect();
    Ok(WitsmlLog {
        files,
        uid: head.uid.clone(),
        name: head.name.clone(),
        well_uid: head.well_uid.clone(),
        index_kind: head.index_kind,
        index_mnemonic: head.index_mnemonic.clone(),
        index: kept.iter().map(|&(p, r)| parts[p].index[r]).collect(),
        curves,
        row_origin: kept
            .iter()
            .map(|&(p, r)| (p, parts[p].row_origin[r].1))
            .collect(),
        repeated_rows_dropped: dropped,
        warnings: parts
            .iter()
            .flat_map(|p| p.warnings.iter().cloned())
            .collect(),
    })
}
