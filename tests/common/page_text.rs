//! What a reader sees on a written HTML page, for the tests that check its words and units:
//! the text without tags (charts kept or removed), the `<a> <unit> (<b> <unit>)` pairs in
//! it, and the words that read as code.

/// Whether [`page_text`] keeps the text drawn in the inline SVG charts.
#[derive(Clone, Copy, PartialEq)]
pub enum Charts {
    /// Axis titles, ticks and labels kept.
    Kept,
    /// Only the page's own text (tables, sentences).
    Removed,
}

/// The page's visible text: scripts and styles removed, every tag a blank, the common
/// entities decoded (a no-break space as a blank).
pub fn page_text(html: &str, charts: Charts) -> String {
    let mut rest = html.to_string();
    let mut dropped = vec!["script", "style"];
    if charts == Charts::Removed {
        dropped.push("svg");
    }
    for tag in dropped {
        while let Some(a) = rest.find(&format!("<{tag}")) {
            let end = format!("</{tag}>");
            let b = rest[a..]
                .find(&end)
                .map_or(rest.len(), |b| a + b + end.len());
            rest.replace_range(a..b, " ");
        }
    }
    let mut out = String::new();
    let mut in_tag = false;
    for c in rest.chars() {
        match c {
            '<' => in_tag = true,
            '>' => {
                in_tag = false;
                out.push(' ');
            }
            _ if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.replace("&#160;", " ")
        .replace("&nbsp;", " ")
        .replace("&#39;", "'")
        .replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// Every `<a> <unit_a> (<b> <unit_b>)` in `text`, as `(a, b)`.
pub fn unit_pairs(text: &str, unit_a: &str, unit_b: &str) -> Vec<(f64, f64)> {
    let words: Vec<&str> = text.split_whitespace().collect();
    words
        .windows(4)
        .filter_map(|w| {
            let b = w[2].strip_prefix('(')?;
            let closed = w[3].strip_prefix(unit_b)?.starts_with(')');
            (w[1] == unit_a && closed)
                .then(|| Some((w[0].parse().ok()?, b.parse().ok()?)))
                .flatten()
        })
        .collect()
}

/// The words of `text` that read as code: a backtick, `NaN`, or a `snake_case` identifier
/// (letters or digits on both sides of an underscore). A key of the scenario file written as
/// its dotted path (`dynamics.element_length`, the key a note asks the reader to change) is
/// how the file names it, and is allowed.
pub fn code_in_text(text: &str) -> Vec<String> {
    let snake = |w: &str| w.split('_').count() > 1 && w.split('_').all(|part| !part.is_empty());
    let mut found: Vec<String> = text
        .split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '`' || c == '.'))
        .map(|w| w.trim_matches('.'))
        .filter(|w| {
            let key_path = w.contains('.')
                && w.split('.').all(|p| {
                    !p.is_empty()
                        && p.chars()
                            .all(|c| c.is_ascii_lowercase() || c == '_' || c.is_ascii_digit())
                });
            w.contains('`') || *w == "NaN" || !key_path && w.split('.').any(snake)
        })
        .map(String::from)
        .collect();
    found.dedup();
    found
}
