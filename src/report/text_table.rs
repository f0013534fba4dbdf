//! Plain-text tables for the terminal.

/// An aligned plain-text table (hyperfine-like): a header line, a rule of `-`, then the rows,
/// columns separated by two spaces, no trailing spaces.
///
/// A column is right-aligned when every non-empty cell starts with a number (e.g. `12.5`,
/// `-3`, `1.2e3 kN`); other columns are left-aligned. Widths count characters, not bytes.
/// Ragged rows are fine: missing cells are blank.
pub fn text_table(headers: &[&str], rows: &[Vec<String>]) -> String {
    let ncols = rows
        .iter()
        .map(|r| r.len())
        .chain(std::iter::once(headers.len()))
        .max()
        .unwrap_or(0);
    if ncols == 0 {
        return String::new();
    }
    let cell = |r: &Vec<String>, c: usize| clean(r.get(c).map(String::as_str).unwrap_or(""));
    let header: Vec<String> = (0..ncols)
        .map(|c| clean(headers.get(c).copied().unwrap_or("")))
        .collect();
    let body: Vec<Vec<String>> = rows
        .iter()
        .map(|r| (0..ncols).map(|c| cell(r, c)).collect())
        .collect();
    let width: Vec<usize> = (0..ncols)
        .map(|c| {
            body.iter()
                .map(|r| r[c].chars().count())
                .chain(std::iter::once(header[c].chars().count()))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let right: Vec<bool> = (0..ncols)
        .map(|c| {
            let mut cells = body.iter().map(|r| r[c].as_str()).filter(|s| !s.is_empty());
            let mut any = false;
            let all = cells.all(|s| {
                any = true;
                is_numeric(s)
            });
            any && all
        })
        .collect();
    let mut out = String::new();
    let mut push_line = |cells: &[String]| {
        let mut line = String::new();
        for (c, text) in cells.iter().enumerate() {
            if c > 0 {
                line.push_str("  ");
            }
            let pad = width[c].saturating_sub(text.chars().count());
            if right[c] {
                line.extend(std::iter::repeat_n(' ', pad));
                line.push_str(text);
            } else {
                line.push_str(text);
                line.extend(std::iter::repeat_n(' ', pad));
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
    };
    push_line(&header);
    let rule: Vec<String> = width.iter().map(|&w| "-".repeat(w)).collect();
    push_line(&rule);
    for r in &body {
        push_line(r);
    }
    out
}

/// Whether the first whitespace-separated token parses as a number (`±` prefix allowed).
pub(crate) fn is_numeric(s: &str) -> bool {
    let first = s.split_whitespace().next().unwrap_or("");
    let first = first.trim_start_matches('±').trim_end_matches('%');
    first.parse::<f64>().is_ok()
}

/// Replace line breaks and other control characters, which would break the alignment.
fn clean(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aligns_numbers_right_text_left() {
        let t = text_table(
            &["BHA", "DR", "note"],
            &[
                vec!["A".into(), "1.5".into(), "ok".into()],
                vec!["long name".into(), "12.25".into(), "".into()],
            ],
        );
        let expected = "\
BHA           DR  note
---------  -----  ----
A            1.5  ok
long name  12.25
";
        assert_eq!(t, expected);
    }

    #[test]
    fn ragged_and_empty() {
        assert_eq!(text_table(&[], &[]), "");
        let t = text_table(&["a"], &[vec!["x".into(), "2".into()]]);
        assert_eq!(t, "a\n-  -\nx  2\n");
    }
}
