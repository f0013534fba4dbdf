//! A self-contained HTML report: inline CSS, inline SVG charts, no external resources.
//!
//! The page is also well-formed XML (XHTML syntax with `<!DOCTYPE html>`), so it can be
//! checked with an XML parser.

use super::svg_util::xml_escape;
use super::text_table::is_numeric;

/// Escape `&`, `<`, `>`, `"` and `'` for HTML text or attribute values (characters that XML
/// forbids, such as most control characters, become spaces).
pub fn html_escape(text: &str) -> String {
    xml_escape(text)
}

const CSS: &str = "
body { font-family: system-ui, -apple-system, 'Segoe UI', Roboto, Helvetica, Arial, sans-serif;
  color: #1b1b1b; background: #fff; margin: 0; line-height: 1.45; }
main { max-width: 1180px; margin: 0 auto; padding: 1.5rem 1.5rem 3rem; }
header.job { max-width: 1180px; margin: 0 auto; padding: 0.6rem 1.5rem 0; color: #666;
  font-size: 0.8rem; display: flex; justify-content: space-between; gap: 1rem; }
h1 { font-size: 1.7rem; border-bottom: 2px solid #1f77b4; padding-bottom: 0.3rem; }
h2 { font-size: 1.35rem; margin-top: 2rem; border-bottom: 1px solid #ddd; }
h3, h4, h5, h6 { margin-top: 1.4rem; }
p { max-width: 60rem; }
table { border-collapse: collapse; margin: 0.8rem 0; font-size: 0.9rem; }
th, td { border: 1px solid #d0d0d0; padding: 0.25rem 0.5rem; text-align: left; vertical-align: top; }
thead th { background: #f0f3f7; }
tbody tr:nth-child(even) { background: #fafafa; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.kv th { background: #f6f6f6; font-weight: 600; white-space: nowrap; }
ul.details { font-size: 0.9rem; color: #333; padding-left: 1.2rem; }
.note { border-left: 5px solid #e0a000; background: #fff6dc; padding: 0.6rem 0.9rem; margin: 1rem 0; }
.note p { margin: 0; }
figure { margin: 1.2rem 0; }
figure .chart svg { max-width: 100%; height: auto; display: block; }
figcaption { font-size: 0.9rem; color: #555; margin-top: 0.3rem; }
section.first-screen { border: 2px solid #1f77b4; border-radius: 6px; padding: 0.2rem 1rem 0.6rem; margin: 1rem 0; }
section.first-screen h2 { margin-top: 0.6rem; border-bottom: none; }
section.first-screen table.kv { font-size: 1rem; }
details { margin: 1rem 0; border-top: 1px solid #ddd; }
details > summary { cursor: pointer; font-weight: 600; font-size: 1.1rem; padding: 0.5rem 0; }
pre { background: #f5f5f5; padding: 0.6rem; overflow-x: auto; font-size: 0.85rem; }
footer { max-width: 1180px; margin: 0 auto; padding: 0 1.5rem 2rem; color: #777; font-size: 0.8rem; }
@media print {
  @page { size: A4; margin: 16mm 12mm 16mm 12mm;
    @bottom-right { content: 'page ' counter(page) ' of ' counter(pages); font-family: sans-serif; font-size: 8pt; color: #666; } }
  body { font-size: 9.5pt; line-height: 1.35; }
  main, header.job, footer { max-width: none; padding-left: 0; padding-right: 0; }
  main { padding-top: 0.3rem; padding-bottom: 0; }
  header.job { padding-top: 0; border-bottom: 1px solid #999; font-size: 8.5pt; color: #333; }
  h1 { font-size: 16pt; margin-top: 0.4rem; }
  h2 { font-size: 13pt; break-before: page; break-after: avoid; }
  h2:first-of-type { break-before: auto; }
  figcaption, ul.details, .note { font-size: 8.5pt; }
  h3, h4, h5, h6 { break-after: avoid; }
  table { font-size: 7.5pt; break-inside: auto; }
  thead { display: table-header-group; }
  tr, figure, .note, pre, table.kv { break-inside: avoid; }
  th, td { padding: 0.15rem 0.3rem; }
  td.num { white-space: normal; }
  tbody tr:nth-child(even), thead th, table.kv th { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
  figure .chart svg { max-width: 100%; max-height: 23cm; width: auto; }
  pre { white-space: pre-wrap; }
}
";

/// A report page built block by block, then rendered with [`HtmlReport::to_html`].
///
/// All text is HTML-escaped; the backticks a console message marks code with are dropped
/// from paragraphs, notes and lists (a page shows no markdown). SVGs passed to [`HtmlReport::svg`] are inserted as they are
/// (they must be trusted, e.g. from this module's charts) after removing any XML prolog.
#[derive(Debug, Clone, PartialEq)]
pub struct HtmlReport {
    title: String,
    body: String,
    job: Option<JobHeader>,
    css: String,
}

/// The header line of a job document: which scenario and when the report was made.
#[derive(Debug, Clone, PartialEq)]
struct JobHeader {
    scenario: String,
    date: String,
}

impl HtmlReport {
    /// A page whose `<title>` and top `<h1>` are `title`.
    pub fn new(title: &str) -> Self {
        HtmlReport {
            title: title.to_string(),
            body: format!("<h1>{}</h1>\n", html_escape(title)),
            job: None,
            css: String::new(),
        }
    }

    /// A page of a job document: like [`HtmlReport::new`], with a header naming the
    /// scenario (or comparison) and the date (`YYYY-MM-DD`) on screen and at the top of every
    /// printed page.
    pub fn for_job(title: &str, scenario: &str, date: &str) -> Self {
        HtmlReport {
            job: Some(JobHeader {
                scenario: scenario.to_string(),
                date: date.to_string(),
            }),
            ..HtmlReport::new(title)
        }
    }

    /// Style rules of this page alone, after the shared ones (a one-page print layout). The
    /// text must be trusted CSS without `<`.
    pub fn style(&mut self, css: &str) {
        self.css.push_str(&css.replace('<', " "));
        self.css.push('\n');
    }

    /// A heading; `level` is clamped to 1..=6.
    pub fn heading(&mut self, level: u8, text: &str) {
        let l = level.clamp(1, 6);
        self.body
            .push_str(&format!("<h{l}>{}</h{l}>\n", html_escape(text)));
    }

    /// A paragraph of text.
    pub fn paragraph(&mut self, text: &str) {
        self.body.push_str(&format!("<p>{}</p>\n", prose(text)));
    }

    /// A highlighted warning box.
    pub fn note(&mut self, text: &str) {
        self.body.push_str(&format!(
            "<div class=\"note\" role=\"note\"><p>{}</p></div>\n",
            prose(text)
        ));
    }

    /// Preformatted text (e.g. a command line or a scenario file).
    pub fn preformatted(&mut self, text: &str) {
        self.body
            .push_str(&format!("<pre>{}</pre>\n", html_escape(text)));
    }

    /// A table with a header row; cells that start with a number are right-aligned, and a
    /// line may break in them only between a value and the next (`480 m (1575 ft)` breaks
    /// before the parenthesis, never between a number and its unit).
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
                let text = if class.is_empty() {
                    html_escape(cell)
                } else {
                    keep_units_with_numbers(&html_escape(cell))
                };
                t.push_str(&format!("<td{class}>{text}</td>"));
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

    /// The first screen of a page: a framed section under a level-2 `heading` with `pairs`
    /// as a two-column table (the advice a reader needs before anything else).
    pub fn first_screen(&mut self, heading: &str, pairs: &[(String, String)]) {
        self.body.push_str(&format!(
            "<section class=\"first-screen\">\n<h2>{}</h2>\n",
            html_escape(heading)
        ));
        self.key_values(pairs);
        self.body.push_str("</section>\n");
    }

    /// Open a collapsed block under `summary` (closed on screen, its blocks shown once the
    /// reader opens it); end it with [`HtmlReport::end_details`].
    pub fn details(&mut self, summary: &str) {
        self.body.push_str(&format!(
            "<details>\n<summary>{}</summary>\n",
            html_escape(summary)
        ));
    }

    /// Close the block [`HtmlReport::details`] opened.
    pub fn end_details(&mut self) {
        self.body.push_str("</details>\n");
    }

    /// A bulleted list of details (e.g. the sentences behind a table's short cells).
    pub fn list(&mut self, items: &[String]) {
        let mut t = String::from("<ul class=\"details\">\n");
        for item in items {
            t.push_str(&format!("<li>{}</li>\n", prose(item)));
        }
        t.push_str("</ul>\n");
        self.body.push_str(&t);
    }

    /// The blocks added so far, without the title's `<h1>` (a part of a page that a live
    /// page replaces as it changes).
    pub fn blocks_html(&self) -> String {
        self.body
            .split_once("</h1>\n")
            .map_or_else(|| self.body.clone(), |(_, blocks)| blocks.to_string())
    }

    /// The complete page.
    pub fn to_html(&self) -> String {
        let version = env!("CARGO_PKG_VERSION");
        let (header, page_css) = match &self.job {
            Some(job) => (
                format!(
                    "<header class=\"job\"><span>hotadvisor {version} · {}</span><span>scenario {} · {}</span></header>\n",
                    html_escape(&self.title),
                    html_escape(&job.scenario),
                    html_escape(&job.date)
                ),
                format!(
                    "\n@media print {{ @page {{ @top-left {{ content: {}; font-family: sans-serif; font-size: 8pt; color: #666; }} \
                     @top-right {{ content: {}; font-family: sans-serif; font-size: 8pt; color: #666; }} }} }}\n",
                    css_string(&format!("hotadvisor · {}", self.title)),
                    css_string(&format!("scenario {} · {}", job.scenario, job.date))
                ),
            ),
            None => (String::new(), String::new()),
        };
        format!(
            "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n\
             <meta charset=\"utf-8\"/>\n\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n\
             <meta name=\"generator\" content=\"hotadvisor {version}\"/>\n\
             <title>{}</title>\n<style>{CSS}{page_css}{}</style>\n</head>\n<body>\n{header}<main>\n{}</main>\n\
             <footer><p>Generated by hotadvisor {version}.</p></footer>\n</body>\n</html>\n",
            html_escape(&self.title),
            self.css,
            self.body,
        )
    }
}

/// Running text for a page: escaped, without the backticks a console message marks code
/// with.
fn prose(text: &str) -> String {
    html_escape(&text.replace('`', ""))
}

/// `text` with each space that follows a digit or `%` and precedes a unit or `%` made a
/// no-break space, so a value never wraps away from its unit.
fn keep_units_with_numbers(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    for (i, &c) in chars.iter().enumerate() {
        let after_value = i > 0 && (chars[i - 1].is_ascii_digit() || chars[i - 1] == '%');
        let before_unit = chars
            .get(i + 1)
            .is_some_and(|n| n.is_alphabetic() || *n == '%');
        if c == ' ' && after_value && before_unit {
            out.push_str("&#160;");
        } else {
            out.push(c);
        }
    }
    out
}

/// `text` as a quoted CSS string that is also safe inside a `<style>` element of an XHTML
/// page (quotes, backslashes, `<`, `>` and `&` as CSS escapes; control characters as spaces).
fn css_string(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' | '\\' | '<' | '>' | '&' => out.push_str(&format!("\\{:x} ", c as u32)),
            c if c.is_control() => out.push(' '),
            c => out.push(c),
        }
    }
    out.push('"');
    out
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
        assert_eq!(css_string("a\"b</style>"), "\"a\\22 b\\3c /style\\3e \"");
        assert_eq!(
            keep_units_with_numbers("480 m (1575 ft) 51.5–94.1 % +3 kN a b"),
            "480&#160;m (1575&#160;ft) 51.5–94.1&#160;% +3&#160;kN a b"
        );
    }

    #[test]
    fn job_page_has_a_header_and_print_rules() {
        let html = HtmlReport::for_job("Plan", "well <x>", "2026-01-02").to_html();
        assert!(html.contains("<header class=\"job\">"));
        assert!(html.contains("scenario well &lt;x&gt; · 2026-01-02"));
        assert!(html.contains("@top-right { content: \"scenario well \\3c x\\3e  · 2026-01-02\""));
        assert!(html.contains("@media print") && html.contains("size: A4"));
        assert!(!HtmlReport::new("T").to_html().contains("<header"));
    }
}
