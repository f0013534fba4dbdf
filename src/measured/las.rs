//! Measured hook-load logs from LAS 1.2/2.0 (Log ASCII Standard) files.
//!
//! A small reader written for this job rather than the `las_rs` crate: `las_rs` 0.2 builds
//! here, but it turns an unparsable value into NaN exactly like a NULL, accepts data rows
//! whose value count does not match the `~Curve` section (silently adding `UNKNOWN_n`
//! curves or shifting columns), and reports errors without line numbers; this project's
//! rule is a clear error naming the file, the line and the curve.
//!
//! What is read: `~V` (`VERS` 1.2 or 2.0, `WRAP` YES/NO), `~W` (`NULL`, and `STRT`'s unit as
//! a fallback unit of the index curve), `~C` (mnemonics and units), `~A` (the data, to the end
//! of the file, whitespace separated; wrapped rows when `WRAP = YES`). `~P`, `~O` and other
//! sections are skipped. Header lines are `MNEM.UNIT  DATA : DESCRIPTION` (first dot, then the
//! unit up to the first blank, then the data up to the last colon). `#` lines are comments.
//! Only the depth, time and hook-load curves' values are parsed; a row whose hook load or
//! index (depth, else time) equals `NULL` is skipped.

use super::error::MeasuredError;
use super::units::Quantity;
use super::{valid_hook_load, LogFormat, MeasuredLog, MeasuredPoint};
use crate::table::TableError;

/// Hook-load curve mnemonics, in order of preference.
const HOOK_LOAD_CURVES: &[&str] = &["HKLD", "HKLA"];
/// Depth curve mnemonics, in order of preference (bit depth first).
const DEPTH_CURVES: &[&str] = &["DBTM", "DMEA", "DEPT", "DEPTH", "MD"];
/// Time curve mnemonics, in order of preference.
const TIME_CURVES: &[&str] = &["TIME", "ETIM", "ETIME", "TIM"];

/// One `~Curve` entry.
struct Curve {
    mnemonic: String,
    unit: String,
    line: u64,
}

/// A chosen curve: its position in a row, its mnemonic and SI factor.
struct Chosen {
    position: usize,
    mnemonic: String,
    factor: f64,
}

/// What the header sections say.
#[derive(Default)]
struct Header {
    wrapped: bool,
    null: Option<f64>,
    start_unit: Option<String>,
    curves: Vec<Curve>,
    curve_section_line: u64,
}

/// Parses a measured hook-load log from LAS 1.2/2.0 text; `source_name` names it in
/// messages. See the module documentation for what is read.
pub fn parse_las(text: &str, source_name: &str) -> Result<MeasuredLog, MeasuredError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let las_error = |line: u64, message: String| MeasuredError::Las {
        source_name: source_name.to_string(),
        line,
        message,
    };
    let mut header = Header::default();
    let mut section: Option<char> = None;
    let mut data: Option<(u64, Vec<(u64, &str)>)> = None;
    for (index, raw) in text.lines().enumerate() {
        let line = index as u64 + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        if let Some((_, tokens)) = data.as_mut() {
            if trimmed.starts_with('~') {
                return Err(las_error(line, "a section after ~A: the ~A (data) section must be the last one in a LAS 2.0 file".to_string()));
            }
            tokens.extend(trimmed.split_whitespace().map(|t| (line, t)));
            continue;
        }
        if let Some(name) = trimmed.strip_prefix('~') {
            let letter = name.chars().next().map(|c| c.to_ascii_uppercase());
            section = letter;
            match letter {
                Some('A') => data = Some((line, Vec::new())),
                Some('C') => header.curve_section_line = line,
                _ => {}
            }
            continue;
        }
        match section {
            None => return Err(las_error(line, format!("expected a LAS section line starting with `~` (e.g. `~VERSION INFORMATION`), found `{trimmed}`: is this a LAS 2.0 file?"))),
            Some(letter @ ('V' | 'W' | 'C')) => {
                let item = header_line(trimmed).ok_or_else(|| las_error(line, format!("malformed ~{letter} line `{trimmed}`: expected `MNEM.UNIT  VALUE : DESCRIPTION`")))?;
                read_item(&mut header, letter, item, line, &las_error)?;
            }
            Some(_) => {}
        }
    }
    let Some((data_line, tokens)) = data else {
        return Err(las_error(text.lines().count().max(1) as u64, "no ~A (data) section: expected a LAS 2.0 file with ~VERSION, ~WELL, ~CURVE and ~A sections".to_string()));
    };
    read_data(&header, data_line, &tokens, source_name)
}

/// Splits `MNEM.UNIT  DATA : DESCRIPTION` into (mnemonic, unit, data); `None` without a dot
/// or a colon after it.
fn header_line(line: &str) -> Option<(&str, &str, &str)> {
    let dot = line.find('.')?;
    let mnemonic = line[..dot].trim();
    let rest = &line[dot + 1..];
    let unit_end = rest.find(char::is_whitespace).unwrap_or(rest.len());
    let unit = &rest[..unit_end];
    let after = &rest[unit_end..];
    let colon = after
        .rfind(':')
        .or_else(|| unit.ends_with(':').then_some(0))?;
    let unit = unit.strip_suffix(':').unwrap_or(unit);
    (!mnemonic.is_empty()).then(|| (mnemonic, unit, after[..colon].trim()))
}

/// Takes what matters from one header item of section `letter`.
fn read_item(
    header: &mut Header,
    letter: char,
    (mnemonic, unit, value): (&str, &str, &str),
    line: u64,
    las_error: &dyn Fn(u64, String) -> MeasuredError,
) -> Result<(), MeasuredError> {
    let key = mnemonic.to_ascii_uppercase();
    match (letter, key.as_str()) {
        ('V', "VERS") => match value.parse::<f64>() {
            Ok(v) if v == 1.2 || v == 2.0 => {}
            Ok(v) if v >= 3.0 => return Err(las_error(line, format!("LAS version {value} is not supported: export the log as LAS 2.0 (found VERS {v})"))),
            _ => return Err(las_error(line, format!("expected VERS 1.2 or 2.0, found `{value}`"))),
        },
        ('V', "WRAP") => {
            header.wrapped = match value.to_ascii_uppercase().as_str() {
                "YES" => true,
                "NO" => false,
                _ => return Err(las_error(line, format!("expected WRAP YES or NO, found `{value}`"))),
            }
        }
        ('W', "NULL") => {
            let null = value.parse::<f64>().ok().filter(|v| v.is_finite());
            header.null = Some(null.ok_or_else(|| las_error(line, format!("expected a number for NULL, found `{value}`")))?);
        }
        ('W', "STRT") => header.start_unit = Some(unit.to_string()),
        ('C', _) => header.curves.push(Curve { mnemonic: key, unit: unit.to_string(), line }),
        _ => {}
    }
    Ok(())
}

/// Groups the ~A tokens into rows and reads the chosen curves.
fn read_data(
    header: &Header,
    data_line: u64,
    tokens: &[(u64, &str)],
    source_name: &str,
) -> Result<MeasuredLog, MeasuredError> {
    let n = header.curves.len();
    let las_error = |line: u64, message: String| MeasuredError::Las {
        source_name: source_name.to_string(),
        line,
        message,
    };
    if n == 0 {
        return Err(las_error(data_line, "no curves defined: the ~CURVE section must come before ~A and list one curve per data column".to_string()));
    }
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
    let rows = split_rows(header, tokens, source_name)?;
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
            let is_null = header
                .null
                .is_some_and(|null| (v - null).abs() <= 1e-9 * null.abs().max(1.0));
            Ok((!is_null).then_some(v * c.factor))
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
                format!("the ~A section on line {data_line} holds no values")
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

/// Rows of `(line, token)`: one line per row, or wrapped across lines with `WRAP = YES`.
fn split_rows<'a>(
    header: &Header,
    tokens: &[(u64, &'a str)],
    source_name: &str,
) -> Result<Vec<Vec<(u64, &'a str)>>, MeasuredError> {
    let n = header.curves.len();
    let names = || {
        header
            .curves
            .iter()
            .map(|c| c.mnemonic.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let count_error = |line: u64, found: usize| MeasuredError::Las {
        source_name: source_name.to_string(),
        line,
        message: format!(
            "expected {n} values per row (one per ~CURVE entry: {}), found {found}",
            names()
        ),
    };
    if header.wrapped {
        // A wrapped row spans whole lines and starts with the index alone on its line (LAS
        // 2.0), so a missing or extra value is caught at the row it belongs to instead of
        // shifting every later value.
        let mut rows = Vec::new();
        let mut row: Vec<(u64, &str)> = Vec::with_capacity(n);
        for (i, &(line, token)) in tokens.iter().enumerate() {
            let same_line = |t: &&(u64, &str)| t.0 == line;
            if row.is_empty() && tokens[i + 1..].iter().take_while(same_line).count() > 0 {
                return Err(MeasuredError::Las {
                    source_name: source_name.to_string(),
                    line,
                    message: format!(
                        "with WRAP YES each row starts with its index value alone on a line, found {} values here: is a value missing from the row above?",
                        1 + tokens[i + 1..].iter().take_while(same_line).count()
                    ),
                });
            }
            row.push((line, token));
            if row.len() == n {
                let rest_of_line = tokens[i + 1..].iter().take_while(same_line).count();
                if rest_of_line > 0 {
                    return Err(count_error(row[0].0, n + rest_of_line));
                }
                rows.push(std::mem::replace(&mut row, Vec::with_capacity(n)));
            }
        }
        if let Some(&(line, _)) = row.first() {
            return Err(count_error(line, row.len()));
        }
        return Ok(rows);
    }
    let mut rows: Vec<Vec<(u64, &str)>> = Vec::new();
    for &(line, token) in tokens {
        match rows.last_mut() {
            Some(row) if row[0].0 == line => row.push((line, token)),
            _ => rows.push(vec![(line, token)]),
        }
    }
    if let Some(row) = rows.iter().find(|r| r.len() != n) {
        return Err(count_error(row[0].0, row.len()));
    }
    Ok(rows)
}

/// The first curve of `mnemonics` present, with its unit's SI factor.
fn choose(
    header: &Header,
    mnemonics: &[&str],
    quantity: Quantity,
    source_name: &str,
) -> Result<Option<Chosen>, MeasuredError> {
    let Some((position, curve)) = mnemonics.iter().find_map(|m| {
        header
            .curves
            .iter()
            .enumerate()
            .find(|(_, c)| c.mnemonic == *m)
    }) else {
        return Ok(None);
    };
    // The index curve may leave its unit to STRT in ~WELL.
    let unit = match (&header.start_unit, curve.unit.is_empty() && position == 0) {
        (Some(start), true) => start.as_str(),
        _ => curve.unit.as_str(),
    };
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

fn missing(header: &Header, source_name: &str, what: &str) -> MeasuredError {
    TableError::MissingColumn {
        source_name: source_name.to_string(),
        line: header.curve_section_line as usize,
        what: what.to_string(),
        found: header
            .curves
            .iter()
            .map(|c| c.mnemonic.as_str())
            .collect::<Vec<_>>()
            .join(", "),
    }
    .into()
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "~VERSION INFORMATION\n VERS.   2.0 : CWLS LAS 2.0\n WRAP.   NO  : one line per step\n~WELL INFORMATION\n STRT.M  3000.0 : start\n NULL.   -999.25 : null\n~CURVE INFORMATION\n DEPT.M        : depth\n HKLD.KLBF     : hook load\n ROP .M/H      : rop\n~PARAMETER\n MUD . WBM : mud\n~A  DEPT HKLD ROP\n";

    #[test]
    fn header_lines_split_at_first_dot_and_last_colon() {
        assert_eq!(
            header_line(" STRT.M  3000.0 : start"),
            Some(("STRT", "M", "3000.0"))
        );
        assert_eq!(
            header_line(" ROP .M/H : rop: avg"),
            Some(("ROP", "M/H", ": rop"))
        );
        assert_eq!(header_line(" DEPT.M: depth"), Some(("DEPT", "M", "")));
        assert_eq!(header_line("no dot here : x"), None);
    }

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
