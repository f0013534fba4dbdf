//! A LAS 1.2/2.0 rig time log (MODEL.md Section 16), its structure read by
//! [`crate::measured::las_text`] as the hook-load LAS reader reads it: the index curve `TIME`
//! (or `ETIM`, `ETIME`, `TIM`), a number in its `~C` unit (none = seconds) or an ISO 8601
//! date-time; the rig curves by the WITSML mnemonics ([`RigCurve`]), each in its `~C` unit
//! through the one unit catalogue; a `NULL` value is a missing sample of that curve only (a
//! `NULL` time is an error: the row cannot be placed).

use super::time_order::accept_row;
use super::{RigCurve, RigLog};
use crate::measured::error::MeasuredError;
use crate::measured::las_text::{data_tokens, parse_las_text, LasHeader, TIME_CURVES};
use crate::table::{shorten, TableError};
use crate::units::QuantityKind;

/// A chosen curve: its position in a row, its mnemonic, its SI factor (`None` for a unit the
/// table does not know: only ISO 8601 times can then be read) and its definition's line.
struct Chosen {
    position: usize,
    mnemonic: String,
    factor: Option<f64>,
    unit: String,
    line: u64,
}

/// A LAS rig log's header: which curve is which, in which unit.
pub(super) struct LasLayout {
    header: LasHeader,
    source_name: String,
    time: Chosen,
    /// The rig curves the file has, each with its column.
    curves: Vec<(RigCurve, Chosen)>,
}

impl LasLayout {
    /// The layout of a LAS text and its rows.
    pub(super) fn read(
        text: &str,
        source_name: &str,
    ) -> Result<(LasLayout, RigLog), MeasuredError> {
        let las = parse_las_text(text, source_name)?;
        let header = las.header;
        let choose = |mnemonics: &[&str]| {
            header.find(mnemonics).map(|(position, c)| Chosen {
                position,
                mnemonic: c.mnemonic.clone(),
                factor: None,
                unit: header.unit(position).to_string(),
                line: c.line,
            })
        };
        let mut time = choose(TIME_CURVES).ok_or_else(|| -> MeasuredError {
            TableError::MissingColumn {
                source_name: source_name.to_string(),
                line: header.curve_section_line as usize,
                what: "time curve `TIME` (or `ETIM`, `ETIME`, `TIM`) in the ~CURVE section"
                    .to_string(),
                found: header.names(),
            }
            .into()
        })?;
        time.factor = match time.unit.as_str() {
            "" => Some(1.0),
            unit => QuantityKind::Time.factor(unit),
        };
        let mut curves = Vec::new();
        for curve in RigCurve::ALL {
            let Some(mut chosen) = choose(curve.mnemonics()) else {
                continue;
            };
            chosen.factor = match curve.kind() {
                None => Some(1.0),
                Some(kind) => {
                    let unit = match chosen.unit.as_str() {
                        "" => curve.default_unit().unwrap_or(""),
                        unit => unit,
                    };
                    Some(
                        kind.factor(unit)
                            .ok_or_else(|| MeasuredError::UnknownUnit {
                                source_name: source_name.to_string(),
                                line: chosen.line,
                                mnemonic: chosen.mnemonic.clone(),
                                unit: chosen.unit.clone(),
                                quantity: kind.name(),
                                expected: kind.accepted(),
                            })?,
                    )
                }
            };
            curves.push((curve, chosen));
        }
        let layout = LasLayout {
            header,
            source_name: source_name.to_string(),
            time,
            curves,
        };
        let mut log = layout.empty_log();
        layout.push_rows(&las.tokens, None, &mut log)?;
        if log.is_empty() {
            return Err(TableError::NoRows {
                source_name: source_name.to_string(),
                header_line: layout.header.data_line as usize,
            }
            .into());
        }
        Ok((layout, log))
    }

    /// Whether a row may span lines (`WRAP = YES`).
    pub(super) fn wrapped(&self) -> bool {
        self.header.wrapped
    }

    /// A log of this layout's curves without rows.
    fn empty_log(&self) -> RigLog {
        let mut out = RigLog {
            files: vec![self.source_name.clone()],
            ..RigLog::default()
        };
        for (curve, chosen) in &self.curves {
            out.sources.push((*curve, chosen.mnemonic.clone()));
            out.curves[*curve as usize] = Some(Vec::new());
        }
        out
    }

    /// The rows of `more`, `~A` lines appended to the file from 1-based line `first_line` on,
    /// after a row at `before` s.
    pub(super) fn more(
        &self,
        more: &str,
        first_line: u64,
        before: Option<f64>,
    ) -> Result<RigLog, MeasuredError> {
        let mut tokens = Vec::new();
        data_tokens(more, first_line, &self.source_name, &mut tokens)?;
        let mut out = self.empty_log();
        self.push_rows(&tokens, before, &mut out)?;
        Ok(out)
    }

    /// Appends the rows of the `~A` values `tokens` to `out`, the first after a row at
    /// `before` s.
    fn push_rows(
        &self,
        tokens: &[(u64, &str)],
        before: Option<f64>,
        out: &mut RigLog,
    ) -> Result<(), MeasuredError> {
        for row in self.header.rows(tokens, &self.source_name)? {
            let line = row[0].0;
            let raw = row[self.time.position].1;
            let time = self.time_of(row[self.time.position])?;
            let mut values = Vec::with_capacity(self.curves.len());
            for (curve, chosen) in &self.curves {
                values.push((*curve as usize, self.value(row[chosen.position], chosen)?));
            }
            if !accept_row(out, before, (time, raw), line as usize, &values)? {
                continue;
            }
            out.time_s.push(time);
            out.row_origin.push((0, line as u32));
            for (k, v) in values {
                if let Some(c) = out.curves[k].as_mut() {
                    c.push(v);
                }
            }
        }
        Ok(())
    }

    /// The SI value of curve `c` written `text` on `line`; NaN for `NULL`.
    fn value(&self, (line, text): (u64, &str), c: &Chosen) -> Result<f64, MeasuredError> {
        let v = text
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| self.invalid((line, text), c, "a finite number or the NULL value"))?;
        Ok(if self.header.is_null(v) {
            f64::NAN
        } else {
            v * c.factor.unwrap_or(1.0)
        })
    }

    /// The time (s) written `text` on `line`: a number in the curve's unit, or ISO 8601.
    fn time_of(&self, (line, text): (u64, &str)) -> Result<f64, MeasuredError> {
        let c = &self.time;
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() && self.header.is_null(v) => {
                Err(self.invalid((line, text), c, "a time (the index curve may not be NULL)"))
            }
            Ok(v) if v.is_finite() => match c.factor {
                Some(factor) => Ok(v * factor),
                None => Err(MeasuredError::UnknownUnit {
                    source_name: self.source_name.clone(),
                    line: c.line,
                    mnemonic: c.mnemonic.clone(),
                    unit: c.unit.clone(),
                    quantity: QuantityKind::Time.name(),
                    expected: QuantityKind::Time.accepted(),
                }),
            },
            _ => crate::time::parse_iso8601_s(text)
                .ok_or_else(|| self.invalid((line, text), c, "an ISO 8601 date-time or a number")),
        }
    }

    /// The error for a value of curve `c` that is not `expected`.
    fn invalid(&self, (line, text): (u64, &str), c: &Chosen, expected: &str) -> MeasuredError {
        TableError::InvalidField {
            source_name: self.source_name.clone(),
            line: line as usize,
            column: c.mnemonic.clone(),
            expected: expected.to_string(),
            found: shorten(text),
        }
        .into()
    }
}
