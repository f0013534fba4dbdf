//! CSV text for numeric tables.

use std::fmt::Write;

/// CSV text: one header line, then one line per row, `\n` line endings.
///
/// Numbers use Rust's shortest round-trip `{}` formatting, so parsing them back with
/// `str::parse::<f64>` gives the identical value (`NaN`, `inf` and `-inf` included).
/// Header fields containing `,`, `"` or line breaks are quoted. Rows shorter than the header
/// are padded with empty fields; longer rows are written in full.
pub fn csv_text(headers: &[&str], rows: &[Vec<f64>]) -> String {
    let mut out = String::new();
    let header: Vec<String> = headers.iter().map(|h| csv_field(h)).collect();
    out.push_str(&header.join(","));
    out.push('\n');
    for row in rows {
        let n = row.len().max(headers.len());
        for i in 0..n {
            if i > 0 {
                out.push(',');
            }
            if let Some(v) = row.get(i) {
                // Writing to a String cannot fail.
                let _ = write!(out, "{v}");
            }
        }
        out.push('\n');
    }
    out
}

/// Quote a CSV field if it needs it (RFC 4180).
pub fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_quoting_and_padding() {
        let t = csv_text(&["a", "b,c", "q\""], &[vec![1.5], vec![]]);
        assert_eq!(t, "a,\"b,c\",\"q\"\"\"\n1.5,,\n,,\n");
    }

    #[test]
    fn special_values_round_trip() {
        let t = csv_text(&["x"], &[vec![f64::NAN], vec![f64::INFINITY], vec![-0.0]]);
        let vals: Vec<f64> = t.lines().skip(1).map(|l| l.parse().unwrap()).collect();
        assert!(vals[0].is_nan());
        assert_eq!(vals[1], f64::INFINITY);
        assert!(vals[2] == 0.0 && vals[2].is_sign_negative());
    }
}
