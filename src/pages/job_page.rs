//! What the pages of a job on one scenario share: the opening (job header and description)
//! and, for the chart pages of `static` and `simulate`, the charts section that ends the page
//! and the standalone SVG files of the same charts.

use super::provenance;
use crate::output::OutputSet;
use crate::report::HtmlReport;
use crate::scenario::Scenario;

/// One chart of a page: its SVG file name, its caption on the page, and the SVG.
pub type PageChart = (&'static str, &'static str, String);

/// A report page of a job on `scenario`: titled `title`, with the job header (scenario name
/// and today's UTC date, on screen and on every printed page), the scenario's description and
/// the tortuosity added to its survey, if any.
pub fn job_page(title: &str, scenario: &Scenario) -> HtmlReport {
    let mut page = HtmlReport::for_job(title, &scenario.name, &crate::time::today_utc());
    if !scenario.description.is_empty() {
        page.paragraph(&scenario.description);
    }
    if let Some(line) = super::tortuosity::tortuosity_line(scenario) {
        page.paragraph(&line);
    }
    page
}

/// End `page` with a "Charts" section of `charts` and the provenance line, and add it as
/// `html_file` to `files`, with each chart also as its own SVG file.
pub fn add_chart_page(
    mut page: HtmlReport,
    charts: Vec<PageChart>,
    scenario: &Scenario,
    html_file: &str,
    files: &mut OutputSet,
) {
    page.heading(2, "Charts");
    for (_, caption, svg) in &charts {
        page.svg(caption, svg);
    }
    page.paragraph(&provenance::provenance_line(scenario));
    files.add(html_file, page.to_html().into_bytes());
    for (file, _, svg) in charts {
        files.add(file, svg.into_bytes());
    }
}
