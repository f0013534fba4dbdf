//! Measured hook-load logs from LAS 1.2/2.0 (Log ASCII Standard) files.
//!
//! A small reader written for this job rather than the `las_rs` crate: `las_rs` 0.2 builds
//! here, but it turns an unparsable value into NaN exactly like a NULL, accepts data rows
//! whose value count does not match the `~Curve` section (silently adding `UNKNOWN_n`
//! curves or shifting columns), and reports errors without line numbers; this project's
//! rule is a clear error naming the file, the line and the curve.
//!
//! The file's structure (sections, header lines, NULL, WRAP) is read by [`super::las_text`].
//! Only the depth, time and hook-load curves' values are parsed; a row whose hook load or
//! index (depth, else time) equals `NULL` is skipped.

use super::error::MeasuredError;
use super::las_text::{parse_las_text, LasHeader, TIME_CURVES};
use super::units::Quantity;
use super::{valid_hook_load, LogFormat, MeasuredLog, MeasuredPoint};
use crate::table::TableError;

/// Hook-load curve mnemonics, in order of preference.
const HOOK_LOAD_CURVES: &[&str] = &["HKLD", "HKLA"];
/// Depth curve mnemonics, in order of preference (bit depth first).
const DEPTH_CURVES: &[&str] = &["DBTM", "DMEA", "DEPT", "DEPTH", "MD"];

/// A chosen curve: its position in a row, its mnemonic and SI factor.
struct Chosen {
    position: usize,
    mnemonic: String,
    factor: f64,
}

/// Parses a measured hook-load log from LAS 1.2/2.0 text; `source_name` names it in
/// messages. See the module documentation for what is read.
pub fn parse_las(text: &str, source_name: &str) -> Result<MeasuredLog, MeasuredError> {
    let las = parse_las_text(text, source_name)?;
    read_data(&las.header, &las.tokens, source_name)
}

/// Groups the ~A tokens into rows and reads the chosen curves.
fn read_data(
    header: &LasHeader,
    tokens: &[(u64, &str)],
    source_name: &str,
) -> Result<MeasuredLog, MeasuredError> {
    let hook =
        choose(header, HOOK_LOAD_CURVES, Quantity::HookLoad, source_name)?.ok_or_else(|| {
            missing(
                header,
                source_name,
                "hook-load curve `HKLD` (or `HKLA`) in the ~CURVE section",
            )
        })?;
    let depth = choose(header, DEPTH_CURVES, Quantity::Depth, source_name)?;
    let time = choose(header, TIME_CURVES, Quantity::Time, source_name)?;
    if depth.is_none() && time.is_none() {
        return Err(missing(header, source_name, "depth curve (`DBTM`, `DMEA`, `DEPT`, `DEPTH` or `MD`) and no time curve (`TIME`, `ETIM`) in the ~CURVE section"));
    }
    let rows = header.rows(tokens, source_name)?;
    let mut points = Vec::new();
    let mut skipped_rows = 0;
    for row in &rows {
        let line = row[0].0;
        let value = |c: &Chosen| -> Result<Option<f64>, MeasuredError> {
            let text = row[c.position].1;
            let v = text
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| invalid(source_name, row[c.position], c, "a finite number"))?;
            Ok((!header.is_null(v)).then_some(v * c.factor))
        };
        let md_m = depth.as_ref().map(value).transpose()?.flatten();
        let time_s = time.as_ref().map(value).transpose()?.flatten();
        let index_missing = super::index_missing(depth.is_some(), md_m, time_s);
        let Some(hook_load_n) = value(&hook)?.filter(|_| !index_missing) else {
            skipped_rows += 1;
            continue;
        };
        let bad = |c: &Chosen, expected: &str| -> MeasuredError {
            invalid(source_name, row[c.position], c, expected).into()
        };
        if !valid_hook_load(hook_load_n) {
            return Err(bad(&hook, "a positive hook load"));
        }
        if let (Some(md), Some(c)) = (md_m, &depth) {
            if md < 0.0 {
                return Err(bad(c, "a depth >= 0"));
            }
        }
        points.push(MeasuredPoint {
            md_m,
            time_s,
            hook_load_n,
            line,
        });
    }
    if points.is_empty() {
        return Err(MeasuredError::NoData {
            source_name: source_name.to_string(),
            detail: if rows.is_empty() {
                format!(
                    "the ~A section on line {} holds no values",
                    header.data_line
                )
            } else {
                format!("all {} rows have a NULL hook load or index", rows.len())
            },
        });
    }
    Ok(MeasuredLog {
        source: source_name.to_string(),
        format: LogFormat::Las,
        points,
        skipped_rows,
        warnings: Vec::new(),
    })
}

/// The first curve of `mnemonics` present, with its unit's SI factor.
fn choose(
    header: &LasHeader,
    mnemonics: &[&str],
    quantity: Quantity,
    source_name: &str,
) -> Result<Option<Chosen>, MeasuredError> {
    let Some((position, curve)) = header.find(mnemonics) else {
        return Ok(None);
    };
    let unit = header.unit(position);
    let factor = quantity
        .factor(unit)
        .ok_or_else(|| MeasuredError::UnknownUnit {
            source_name: source_name.to_string(),
            line: curve.line,
            mnemonic: curve.mnemonic.clone(),
            unit: unit.to_string(),
            quantity: quantity.name(),
            expected: quantity.accepted(),
        })?;
    Ok(Some(Chosen {
        position,
        mnemonic: curve.mnemonic.clone(),
        factor,
    }))
}

/// The error for a value of curve `c` that is not `expected`, at its `(line, text)`.
fn invalid(source_name: &str, (line, text): (u64, &str), c: &Chosen, expected: &str) -> TableError {
    TableError::InvalidField {
        source_name: source_name.to_string(),
        line: line as usize,
        column: c.mnemonic.clone(),
        expected: expected.to_string(),
        found: crate::table::shorten(text),
    }
}

fn missing(header: &LasHeader, source_name: &str, what: &str) -> MeasuredError {
    TableError::MissingColumn {
        source_name: source_name.to_string(),
        line: header.curve_section_line as usize,
        what: what.to_string(),
        found: header.names(),
    }
    .into()
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "~VERSION INFORMATION\n VERS.   2.0 : CWLS LAS 2.0\n WRAP.   NO  : one line per step\n~WELL INFORMATION\n STRT.M  3000.0 : start\n NULL.   -999.25 : null\n~CURVE INFORMATION\n DEPT.M        : depth\n HKLD.KLBF     : hook load\n ROP .M/H      : rop\n~PARAMETER\n MUD . WBM : mud\n~A  DEPT HKLD ROP\n";

    #[test]
    fn reads_units_nulls_and_line_numbers() {
        let text = format!("{HEADER}3000.0 120.0 12\n3050.0 -999.25 12\n3100.0 118.0 -999.25\n");
        let log = parse_las(&text, "t.las").unwrap();
        assert_eq!(log.points.len(), 2);
        assert_eq!(log.skipped_rows, 1);
        assert_eq!(log.points[1].line, 16);
        assert!((log.points[1].hook_load_n - 118.0 * 4_448.221_615_260_5).abs() < 1e-6);
        assert_eq!(log.points[0].md_m, Some(3000.0));
    }

    #[test]
    fn wrapped_rows() {
        let text =
            HEADER.replace("WRAP.   NO", "WRAP.   YES") + "3000.0\n 120.0 12\n3050.0\n 119.0 12\n";
        let log = parse_las(&text, "t.las").unwrap();
        assert_eq!(log.points.len(), 2);
        assert_eq!(log.points[1].line, 16);
    }

    #[test]
    fn clear_errors() {
        let short = format!("{HEADER}3000.0 120.0\n");
        let err = parse_las(&short, "t.las").unwrap_err().to_string();
        assert!(err.contains("t.las, line 14: expected 3 values per row (one per ~CURVE entry: DEPT, HKLD, ROP), found 2"), "{err}");
        let garbage = format!("{HEADER}3000.0 abc 12\n");
        let err = parse_las(&garbage, "t.las").unwrap_err().to_string();
        assert!(
            err.contains("line 14, column `HKLD`: expected a finite number, found `abc`"),
            "{err}"
        );
        let ton = HEADER.replace("HKLD.KLBF", "HKLD.TON") + "3000 1 1\n";
        let err = parse_las(&ton, "t.las").unwrap_err().to_string();
        assert!(err.contains("line 9, curve `HKLD`: unit `TON`"), "{err}");
        let no_hook = HEADER.replace("HKLD.KLBF", "WOB.KLBF") + "3000 1 1\n";
        let err = parse_las(&no_hook, "t.las").unwrap_err().to_string();
        assert!(err.contains("line 7: no hook-load curve `HKLD`"), "{err}");
        let v3 = HEADER.replace("VERS.   2.0", "VERS.   3.0") + "3000 1 1\n";
        assert!(parse_las(&v3, "t.las")
            .unwrap_err()
            .to_string()
            .contains("not supported"));
        let err = parse_las("md_m,hook_load_N\n", "t.las")
            .unwrap_err()
            .to_string();
        assert!(err.contains("line 1: expected a LAS section line"), "{err}");
    }
}
