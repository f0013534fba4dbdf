//! A self-contained HTML report: inline CSS, inline SVG charts, no external resources.
//!
//! The page is also well-formed XML (XHTML syntax with `<!DOCTYPE html>`), so it can be
//! checked with an XML parser.

use super::svg_util::xml_escape;
use super::table::is_numeric;

/// Escape `&`, `<`, `>`, `"` and `'` for HTML text or attribute values (characters that XML
/// forbids, such as most control characters, become spaces).
pub fn html_escape(text: &str) -> String {
    xml_escape(text)
}

const CSS: &str = "
body { font-family: system-ui, -apple-system, 'Segoe UI', Roboto, Helvetica, Arial, sans-serif;
  color: #1b1b1b; background: #fff; margin: 0; line-height: 1.45; }
main { max-width: 1000px; margin: 0 auto; padding: 1.5rem 1.5rem 3rem; }
h1 { font-size: 1.7rem; border-bottom: 2px solid #1f77b4; padding-bottom: 0.3rem; }
h2 { font-size: 1.35rem; margin-top: 2rem; border-bottom: 1px solid #ddd; }
h3, h4, h5, h6 { margin-top: 1.4rem; }
table { border-collapse: collapse; margin: 0.8rem 0; font-size: 0.92rem; }
th, td { border: 1px solid #d0d0d0; padding: 0.25rem 0.6rem; text-align: left; vertical-align: top; }
thead th { background: #f0f3f7; }
tbody tr:nth-child(even) { background: #fafafa; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.kv th { background: #f6f6f6; font-weight: 600; white-space: nowrap; }
.note { border-left: 5px solid #e0a000; background: #fff6dc; padding: 0.6rem 0.9rem; margin: 1rem 0; }
.note p { margin: 0; }
figure { margin: 1.2rem 0; }
figure .chart svg { max-width: 100%; height: auto; display: block; }
figcaption { font-size: 0.9rem; color: #555; margin-top: 0.3rem; }
pre { background: #f5f5f5; padding: 0.6rem; overflow-x: auto; font-size: 0.85rem; }
footer { max-width: 1000px; margin: 0 auto; padding: 0 1.5rem 2rem; color: #777; font-size: 0.8rem; }
@media print { main { max-width: none; } figure { break-inside: avoid; } }
";

/// A report page built block by block, then rendered with [`HtmlReport::to_html`].
///
/// All text is HTML-escaped. SVGs passed to [`HtmlReport::svg`] are inserted as they are
/// (they must be trusted, e.g. from this module's charts) after removing any XML prolog.
#[derive(Debug, Clone, PartialEq)]
pub struct HtmlReport {
    title: String,
    body: String,
}

impl HtmlReport {
    /// A page whose `<title>` and top `<h1>` are `title`.
    pub fn new(title: &str) -> Self {
        HtmlReport {
            title: title.to_string(),
            body: format!("<h1>{}</h1>\n", html_escape(title)),
        }
    }

    /// A heading; `level` is clamped to 1..=6.
    pub fn heading(&mut self, level: u8, text: &str) {
        let l = level.clamp(1, 6);
        self.body
            .push_str(&format!("<h{l}>{}</h{l}>\n", html_escape(text)));
    }

    /// A paragraph of text.
    pub fn paragraph(&mut self, text: &str) {
        self.body
            .push_str(&format!("<p>{}</p>\n", html_escape(text)));
    }

    /// A highlighted warning box.
    pub fn note(&mut self, text: &str) {
        self.body.push_str(&format!(
            "<div class=\"note\" role=\"note\"><p>{}</p></div>\n",
            html_escape(text)
        ));
    }

    /// Preformatted text (e.g. a command line or a scenario file).
    pub fn preformatted(&mut self, text: &str) {
        self.body
            .push_str(&format!("<pre>{}</pre>\n", html_escape(text)));
    }

    /// A table with a header row; cells that start with a number are right-aligned.
    pub fn table(&mut self, headers: &[&str], rows: &[Vec<String>]) {
        let mut t = String::from("<table>\n<thead><tr>");
        for h in headers {
            t.push_str(&format!("<th scope=\"col\">{}</th>", html_escape(h)));
        }
        t.push_str("</tr></thead>\n<tbody>\n");
        for row in rows {
            t.push_str("<tr>");
            for cell in row {
                let class = if is_numeric(cell) {
                    " class=\"num\""
                } else {
                    ""
                };
                t.push_str(&format!("<td{class}>{}</td>", html_escape(cell)));
            }
            t.push_str("</tr>\n");
        }
        t.push_str("</tbody>\n</table>\n");
        self.body.push_str(&t);
    }

    /// An inline SVG figure with a caption. Any `<?xml ...?>` prolog or `<!DOCTYPE ...>`
    /// before the `<svg` element is removed.
    pub fn svg(&mut self, caption: &str, svg: &str) {
        self.body.push_str(&format!(
            "<figure>\n<div class=\"chart\">\n{}\n</div>\n<figcaption>{}</figcaption>\n</figure>\n",
            strip_prolog(svg).trim_end(),
            html_escape(caption)
        ));
    }

    /// A two-column table of names and values (e.g. scenario summary).
    pub fn key_values(&mut self, pairs: &[(String, String)]) {
        let mut t = String::from("<table class=\"kv\">\n<tbody>\n");
        for (k, v) in pairs {
            t.push_str(&format!(
                "<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n",
                html_escape(k),
                html_escape(v)
            ));
        }
        t.push_str("</tbody>\n</table>\n");
        self.body.push_str(&t);
    }

    /// The complete page.
    pub fn to_html(&self) -> String {
        format!(
            "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n\
             <meta charset=\"utf-8\"/>\n\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n\
             <meta name=\"generator\" content=\"hotadvisor {}\"/>\n\
             <title>{}</title>\n<style>{}</style>\n</head>\n<body>\n<main>\n{}</main>\n\
             <footer><p>Generated by hotadvisor {}.</p></footer>\n</body>\n</html>\n",
            env!("CARGO_PKG_VERSION"),
            html_escape(&self.title),
            CSS,
            self.body,
            env!("CARGO_PKG_VERSION"),
        )
    }
}

/// `svg` from its `<svg` element on (prolog, doctype and comments before it removed).
fn strip_prolog(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg.trim_start(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_strips() {
        assert_eq!(
            html_escape("a<b & \"c\"'"),
            "a&lt;b &amp; &quot;c&quot;&#39;"
        );
        assert_eq!(
            strip_prolog("<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg/>"),
            "<svg/>"
        );
        let mut r = HtmlReport::new("T");
        r.heading(9, "x");
        assert!(r.to_html().contains("<h6>x</h6>"));
    }
}
