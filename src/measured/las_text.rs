//! The structure of a LAS 1.2/2.0 (Log ASCII Standard) file, shared by the hook-load reader
//! ([`super::las`]) and the rig time-log reader ([`super::rig_log`]): the header sections and
//! the `~A` data as rows of `(line, token)`.
//!
//! What is read: `~V` (`VERS` 1.2 or 2.0, `WRAP` YES/NO), `~W` (`NULL`, and `STRT`'s unit as
//! a fallback unit of the index curve), `~C` (mnemonics and units), `~A` (the data, to the end
//! of the file, whitespace separated; wrapped rows when `WRAP = YES`). `~P`, `~O` and other
//! sections are skipped. Header lines are `MNEM.UNIT  DATA : DESCRIPTION` (first dot, then the
//! unit up to the first blank, then the data up to the last colon). `#` lines are comments.
//! What a curve means and how its values are read is the caller's business.

use super::error::MeasuredError;
use crate::table::shorten;

/// Time curve mnemonics, in order of preference.
pub(crate) const TIME_CURVES: &[&str] = &["TIME", "ETIM", "ETIME", "TIM"];

/// One `~Curve` entry.
pub(crate) struct LasCurve {
    /// Mnemonic, upper case.
    pub(crate) mnemonic: String,
    /// Unit as written (empty when none).
    pub(crate) unit: String,
    /// 1-based line of its definition.
    pub(crate) line: u64,
}

/// What the header sections say.
#[derive(Default)]
pub(crate) struct LasHeader {
    /// `WRAP = YES`: a row may span lines.
    pub(crate) wrapped: bool,
    /// The `NULL` value of `~W`.
    pub(crate) null: Option<f64>,
    start_unit: Option<String>,
    /// The `~C` entries, one per data column.
    pub(crate) curves: Vec<LasCurve>,
    /// 1-based line of the `~C` section line.
    pub(crate) curve_section_line: u64,
    /// 1-based line of the `~A` section line.
    pub(crate) data_line: u64,
}

/// A LAS text: its header and the `~A` values with their lines.
pub(crate) struct LasText<'a> {
    /// The header sections.
    pub(crate) header: LasHeader,
    /// `(line, value text)` of every `~A` value, in file order.
    pub(crate) tokens: Vec<(u64, &'a str)>,
}

/// The error at `line` of `source_name`.
pub(crate) fn las_error(source_name: &str, line: u64, message: String) -> MeasuredError {
    MeasuredError::Las {
        source_name: source_name.to_string(),
        line,
        message,
    }
}

/// Splits a LAS text into its header and its `~A` values; `source_name` names it in messages.
/// A text without a `~A` section is an error.
pub(crate) fn parse_las_text<'a>(
    text: &'a str,
    source_name: &str,
) -> Result<LasText<'a>, MeasuredError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut header = LasHeader::default();
    let mut section: Option<char> = None;
    let mut tokens: Option<Vec<(u64, &str)>> = None;
    for (index, raw) in text.lines().enumerate() {
        let line = index as u64 + 1;
        if let Some(tokens) = tokens.as_mut() {
            data_line_tokens(raw, line, source_name, tokens)?;
            continue;
        }
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        if let Some(name) = trimmed.strip_prefix('~') {
            let letter = name.chars().next().map(|c| c.to_ascii_uppercase());
            section = letter;
            match letter {
                Some('A') => {
                    header.data_line = line;
                    tokens = Some(Vec::new());
                }
                Some('C') => header.curve_section_line = line,
                _ => {}
            }
            continue;
        }
        match section {
            None => return Err(las_error(source_name, line, format!("expected a LAS section line starting with `~` (e.g. `~VERSION INFORMATION`), found `{}`: is this a LAS 2.0 file?", shorten(trimmed)))),
            Some(letter @ ('V' | 'W' | 'C')) => {
                let item = header_line(trimmed).ok_or_else(|| las_error(source_name, line, format!("malformed ~{letter} line `{}`: expected `MNEM.UNIT  VALUE : DESCRIPTION`", shorten(trimmed))))?;
                read_item(&mut header, letter, item, line, source_name)?;
            }
            Some(_) => {}
        }
    }
    let Some(tokens) = tokens else {
        return Err(las_error(source_name, text.lines().count().max(1) as u64, "no ~A (data) section: expected a LAS 2.0 file with ~VERSION, ~WELL, ~CURVE and ~A sections".to_string()));
    };
    if header.curves.is_empty() {
        return Err(las_error(source_name, header.data_line, "no curves defined: the ~CURVE section must come before ~A and list one curve per data column".to_string()));
    }
    Ok(LasText { header, tokens })
}

/// Appends the values of `more`, `~A` text that follows a file's earlier text from 1-based
/// line `first_line` on (a growing file's appended lines).
pub(crate) fn data_tokens<'a>(
    more: &'a str,
    first_line: u64,
    source_name: &str,
    tokens: &mut Vec<(u64, &'a str)>,
) -> Result<(), MeasuredError> {
    for (index, raw) in more.lines().enumerate() {
        data_line_tokens(raw, first_line + index as u64, source_name, tokens)?;
    }
    Ok(())
}

/// The values of one `~A` line (none for a blank or `#` line).
fn data_line_tokens<'a>(
    raw: &'a str,
    line: u64,
    source_name: &str,
    tokens: &mut Vec<(u64, &'a str)>,
) -> Result<(), MeasuredError> {
    let trimmed = raw.trim();
    if trimmed.starts_with('~') {
        return Err(las_error(
            source_name,
            line,
            "a section after ~A: the ~A (data) section must be the last one in a LAS 2.0 file"
                .to_string(),
        ));
    }
    if !trimmed.starts_with('#') {
        tokens.extend(trimmed.split_whitespace().map(|t| (line, t)));
    }
    Ok(())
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
    header: &mut LasHeader,
    letter: char,
    (mnemonic, unit, value): (&str, &str, &str),
    line: u64,
    source_name: &str,
) -> Result<(), MeasuredError> {
    let key = mnemonic.to_ascii_uppercase();
    let fail = |message: String| Err(las_error(source_name, line, message));
    let value_text = shorten(value);
    match (letter, key.as_str()) {
        ('V', "VERS") => match value.parse::<f64>() {
            Ok(v) if v == 1.2 || v == 2.0 => {}
            Ok(v) if v >= 3.0 => return fail(format!("LAS version {value_text} is not supported: export the log as LAS 2.0 (found VERS {v})")),
            _ => return fail(format!("expected VERS 1.2 or 2.0, found `{value_text}`")),
        },
        ('V', "WRAP") => {
            header.wrapped = match value.to_ascii_uppercase().as_str() {
                "YES" => true,
                "NO" => false,
                _ => return fail(format!("expected WRAP YES or NO, found `{value_text}`")),
            }
        }
        ('W', "NULL") => match value.parse::<f64>().ok().filter(|v| v.is_finite()) {
            Some(null) => header.null = Some(null),
            None => return fail(format!("expected a number for NULL, found `{value_text}`")),
        },
        ('W', "STRT") => header.start_unit = Some(unit.to_string()),
        ('C', _) => header.curves.push(LasCurve {
            mnemonic: key,
            unit: unit.to_string(),
            line,
        }),
        _ => {}
    }
    Ok(())
}

impl LasHeader {
    /// The first curve of `mnemonics` present (upper case), with its position in a row.
    pub(crate) fn find(&self, mnemonics: &[&str]) -> Option<(usize, &LasCurve)> {
        mnemonics.iter().find_map(|m| {
            self.curves
                .iter()
                .enumerate()
                .find(|(_, c)| c.mnemonic.eq_ignore_ascii_case(m))
        })
    }

    /// The unit of the curve at `position`: its own, or for the index curve (the first)
    /// without one, `STRT`'s in `~WELL`.
    pub(crate) fn unit(&self, position: usize) -> &str {
        let own = self.curves[position].unit.as_str();
        match &self.start_unit {
            Some(start) if own.is_empty() && position == 0 => start,
            _ => own,
        }
    }

    /// Whether `value` is the file's `NULL`.
    pub(crate) fn is_null(&self, value: f64) -> bool {
        self.null
            .is_some_and(|null| (value - null).abs() <= 1e-9 * null.abs().max(1.0))
    }

    /// The curve mnemonics, comma separated, for messages.
    pub(crate) fn names(&self) -> String {
        self.curves
            .iter()
            .map(|c| c.mnemonic.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Rows of `(line, token)`: one line per row, or wrapped across lines with `WRAP = YES`;
    /// a row with another value count than the `~C` curves is an error naming its line.
    pub(crate) fn rows<'a>(
        &self,
        tokens: &[(u64, &'a str)],
        source_name: &str,
    ) -> Result<Vec<Vec<(u64, &'a str)>>, MeasuredError> {
        let n = self.curves.len();
        let count_error = |line: u64, found: usize| {
            las_error(
                source_name,
                line,
                format!(
                    "expected {n} values per row (one per ~CURVE entry: {}), found {found}",
                    self.names()
                ),
            )
        };
        if self.wrapped {
            // A wrapped row spans whole lines and starts with the index alone on its line
            // (LAS 2.0), so a missing or extra value is caught at the row it belongs to
            // instead of shifting every later value.
            let mut rows = Vec::new();
            let mut row: Vec<(u64, &str)> = Vec::with_capacity(n);
            for (i, &(line, token)) in tokens.iter().enumerate() {
                let rest_of_line = || tokens[i + 1..].iter().take_while(|t| t.0 == line).count();
                if row.is_empty() && rest_of_line() > 0 {
                    return Err(las_error(source_name, line, format!(
                        "with WRAP YES each row starts with its index value alone on a line, found {} values here: is a value missing from the row above?",
                        1 + rest_of_line()
                    )));
                }
                row.push((line, token));
                if row.len() == n {
                    let rest = rest_of_line();
                    if rest > 0 {
                        return Err(count_error(row[0].0, n + rest));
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
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
