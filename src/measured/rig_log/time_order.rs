//! The time-order rule of the CSV and LAS rig logs: rows in increasing time, a repeated time
//! dropped and counted, a time going back refused with its line.

use super::RigLog;
use crate::measured::error::MeasuredError;

/// Whether a row at `time_s` (written `raw`, on 1-based `line`) is taken into `out`: a time
/// going back from the previous row's (the last in `out`, else `before`) is an error naming
/// the line; a repeated time is dropped and counted.
pub(super) fn accept_time(
    out: &mut RigLog,
    before: Option<f64>,
    time_s: f64,
    raw: &str,
    line: usize,
) -> Result<bool, MeasuredError> {
    let Some(last) = out.time_s.last().copied().or(before) else {
        return Ok(true);
    };
    if time_s < last {
        return Err(MeasuredError::Row {
            place: format!("{}, line {line}", out.files[0]),
            message: format!(
                "time `{}` goes back from the previous row's; expected rows in increasing time",
                crate::table::shorten(raw)
            ),
        });
    }
    if time_s == last {
        out.repeated_rows_dropped += 1;
        return Ok(false);
    }
    Ok(true)
}
