//! The time-order rule of the CSV and LAS rig logs (MODEL.md 16.1): rows in increasing time;
//! a repeated time with the same values dropped and counted; a repeated time with other
//! values refused naming both lines (which row is right is not known, as for WITSML parts);
//! a time going back refused with its line.

use super::{RigCurve, RigLog};
use crate::measured::error::MeasuredError;

/// Whether a row at `time_s` (written `raw`, on 1-based `line`) with the SI values `values`
/// (curve index in [`RigCurve::ALL`], value; NaN = missing) is taken into `out`: a time going
/// back from the previous row's (the last in `out`, else `before`) is an error naming the
/// line; a repeated time is dropped and counted when the values agree with the previous
/// row's (or that row is not in `out`: a followed file's earlier poll), and an error naming
/// both lines when they disagree.
pub(super) fn accept_row(
    out: &mut RigLog,
    before: Option<f64>,
    (time_s, raw): (f64, &str),
    line: usize,
    values: &[(usize, f64)],
) -> Result<bool, MeasuredError> {
    let Some(last) = out.time_s.last().copied().or(before) else {
        return Ok(true);
    };
    let place = || format!("{}, line {line}", out.files[0]);
    if time_s < last {
        return Err(MeasuredError::Row {
            place: place(),
            message: format!(
                "time `{}` goes back from the previous row's; expected rows in increasing time",
                crate::table::shorten(raw)
            ),
        });
    }
    if time_s > last {
        return Ok(true);
    }
    if let Some(prev) = out.time_s.len().checked_sub(1) {
        for &(k, v) in values {
            let p = out.curves[k].as_ref().map_or(f64::NAN, |c| c[prev]);
            if p != v && !(p.is_nan() && v.is_nan()) {
                let curve = RigCurve::ALL[k];
                return Err(MeasuredError::Row {
                    place: place(),
                    message: format!(
                        "the row repeats the time `{}` of line {} with another {} ({} against {} there); which is right is not known: remove one of the rows",
                        crate::table::shorten(raw),
                        out.row_origin[prev].1,
                        curve.name(),
                        curve.si_text(v),
                        curve.si_text(p)
                    ),
                });
            }
        }
    }
    out.repeated_rows_dropped += 1;
    Ok(false)
}
