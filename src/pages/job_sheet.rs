//! `job-sheet.html`, written by `plan`: one printed A4 page for the rig floor with the
//! advice (first screen), the string with the tool(s) drawn at scale, the flow and pressure
//! window, the expected SPP and the tools' frequency and pressure drop at TD, the expected
//! sliding hook load per stand with and without the tool (so the driller can tell whether
//! it works), the alarm thresholds `monitor` uses, and the scenario's hash and the date.

use super::bha_strip::string_as_run;
use super::first_screen::plan_advice;
use super::quantity::{flow_rate, force, length, pressure};
use crate::monitor::MonitorOptions;
use crate::plan::{PlanRecommendation, SectionPlan};
use crate::report::{HtmlReport, ReportError};
use crate::scenario::Scenario;
use crate::units::UnitSystem;

/// The one-page print layout: small type, no page break before a heading, the strip and
/// the tables kept on the sheet.
const SHEET_CSS: &str = "
main { max-width: 60rem; }
h1 { font-size: 1.3rem; }
h2 { font-size: 1rem; margin-top: 0.8rem; }
table { font-size: 0.8rem; margin: 0.3rem 0; }
section.first-screen table.kv { font-size: 0.85rem; }
@media print {
  @page { size: A4; margin: 8mm 8mm 8mm 8mm; }
  body { font-size: 7pt; line-height: 1.2; }
  h1 { font-size: 11pt; margin: 0.1rem 0 0.2rem; padding-bottom: 0.1rem; }
  h2, h2:first-of-type { font-size: 8.5pt; break-before: auto; margin: 0.25rem 0 0.1rem; }
  table, section.first-screen table.kv { font-size: 6.5pt; margin: 0.15rem 0; }
  th, td { padding: 0.05rem 0.25rem; }
  section.first-screen { padding: 0 0.4rem 0.1rem; margin: 0.2rem 0; }
  figure { margin: 0.2rem 0; }
  figure .chart svg { max-height: 3.6cm; }
  figcaption, p { font-size: 6.5pt; margin: 0.1rem 0; }
  footer { display: none; }
}
";

/// `y(x)` on the polyline through `(xs[i], ys[i])` (`xs` increasing), held flat past the
/// ends.
fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    if xs.len() < 2 {
        return ys.first().copied().unwrap_or(f64::NAN);
    }
    let i = xs.partition_point(|&v| v < x).clamp(1, xs.len() - 1);
    let (x0, x1, y0, y1) = (xs[i - 1], xs[i], ys[i - 1], ys[i]);
    let t = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
    y0 + t * (y1 - y0)
}

/// The bit depths of the stands, from the plan's first depth to TD every `stand_m`, TD last.
fn stand_depths(plan: &SectionPlan, stand_m: f64) -> Vec<f64> {
    let (from, to) = (plan.depths_m[0], plan.depths_m[plan.depths_m.len() - 1]);
    let mut out: Vec<f64> = (0..)
        .map(|k| from + k as f64 * stand_m)
        .take_while(|&d| d < to - 0.5 * stand_m)
        .collect();
    out.push(to);
    out
}

/// The expected sliding hook load at each stand with and without the tool, two stands to a
/// row so the table fits the sheet (MODEL.md Section 13: the sliding hook load of the
/// roadmap without the tool, the run's with it; linear between the planned depths).
fn stand_rows(plan: &SectionPlan, rec: &PlanRecommendation, units: UnitSystem) -> Vec<Vec<String>> {
    let stand_m = MonitorOptions::default().stand_length_m;
    let without: Vec<f64> = plan.roadmap.iter().map(|r| r.loads.sliding_n).collect();
    let md: Vec<f64> = rec.per_depth.iter().map(|p| p.bit_md_m).collect();
    let with: Vec<f64> = rec
        .per_depth
        .iter()
        .map(|p| p.hook_load_with_hot_n)
        .collect();
    let cells = |d: f64| {
        vec![
            length(d, units),
            force(interpolate(&md, &with, d), units),
            force(interpolate(&plan.depths_m, &without, d), units),
        ]
    };
    let depths = stand_depths(plan, stand_m);
    let half = depths.len().div_ceil(2);
    (0..half)
        .map(|i| {
            let mut row = cells(depths[i]);
            row.extend(
                depths
                    .get(i + half)
                    .map_or(vec![String::new(); 3], |&d| cells(d)),
            );
            row
        })
        .collect()
}

/// The alarms `monitor` raises with its default thresholds (MODEL.md Section 16).
fn alarm_rows(plan: &SectionPlan, units: UnitSystem) -> Vec<Vec<String>> {
    let o = MonitorOptions::default();
    vec![
        vec![
            "slide hook load below the lowest to slide with".into(),
            force(plan.h_min_n, units),
        ],
        vec![
            "slide drag nearer the model without the tool than with it (the tool not working)"
                .into(),
            format!(
                "checked where the drag reduction is at least {:.0} %, once per {} stand",
                100.0 * o.hot_check_min_drag_reduction,
                length(o.stand_length_m, units)
            ),
        ],
        vec![
            "trip or rotating hook load outside the band of the planned friction factor".into(),
            format!("friction factor ± {}", o.band_half_width),
        ],
        vec![
            "free-rotating weight off the model".into(),
            format!("by more than {}", force(o.free_rotating_tolerance_n, units)),
        ],
        vec![
            "friction factor trend rising".into(),
            format!(
                "by more than {} over {} readings",
                o.trend_rise, o.trend_readings
            ),
        ],
    ]
}

/// The flow window, the pressure limit, and the SPP and each tool at TD.
fn hydraulics_rows(rec: &PlanRecommendation, units: UnitSystem) -> Vec<Vec<String>> {
    let Some(at_td) = rec.hydraulics.last() else {
        return vec![vec![
            "hydraulics".into(),
            "not planned: a study without catalogue tools".into(),
        ]];
    };
    let w = &at_td.window;
    let limits = &at_td.limits;
    let mut rows = vec![
        vec![
            "flow window at TD".into(),
            format!(
                "{} to {}",
                flow_rate(w.q_min_m3_s, units),
                flow_rate(w.q_max_m3_s, units)
            ),
        ],
        vec![
            "pressure limit".into(),
            limits.max_pressure_pa.map_or("none given".into(), |p| {
                pressure(p * limits.pressure_safety_factor, units)
            }),
        ],
        vec![
            "expected standpipe pressure at TD".into(),
            pressure(at_td.budget.spp_pa, units),
        ],
    ];
    for t in &at_td.budget.tools {
        rows.push(vec![
            format!("tool {}", t.name),
            format!(
                "{:.2} Hz, pressure drop {}, force amplitude {}",
                t.frequency_hz,
                pressure(t.pressure_drop_pa, units),
                force(t.amplitude_n, units)
            ),
        ]);
    }
    rows
}

/// `job-sheet.html` of `plan` (its first recommendation), in the scenario's units.
pub fn job_sheet(scenario: &Scenario, plan: &SectionPlan) -> Result<String, ReportError> {
    let units = scenario.display_units;
    let date = crate::time::today_utc();
    let mut page = HtmlReport::for_job(
        &format!("Job sheet: {}", scenario.name),
        &scenario.name,
        &date,
    );
    page.style(SHEET_CSS);
    page.first_screen("The advice", &plan_advice(plan, units));
    let Some(rec) = plan.recommendations.first() else {
        page.paragraph(&format!("scenario sha256 {} · {date}", scenario.sha256));
        return Ok(page.to_html());
    };
    let placements = rec.setting.placements_m();
    let detail_m = placements.iter().fold(0.0, |a: f64, &b| a.max(b)) * 1.5 + 30.0;
    page.svg(
        "The string as run, bit on the left; below, the lower string at a larger scale with the tool(s).",
        &super::bha_strip_svg(
            "The string with the tool",
            &string_as_run(scenario, &placements),
            detail_m,
            units,
        ),
    );
    page.heading(2, "Flow and pressure");
    page.table(&["", "value"], &hydraulics_rows(rec, units));
    page.heading(2, "Expected sliding hook load per stand");
    let header = ["bit depth", "with the tool", "without it"];
    let headers: Vec<&str> = header.iter().chain(header.iter()).copied().collect();
    page.table(&headers, &stand_rows(plan, rec, units));
    page.heading(2, "Alarms the monitor raises (its default thresholds)");
    page.table(&["alarm", "threshold"], &alarm_rows(plan, units));
    page.paragraph(&format!(
        "{} · made {date}",
        super::provenance::provenance_line(scenario)
    ));
    Ok(page.to_html())
}

#[cfg(test)]
mod tests {
    use super::interpolate;

    #[test]
    fn interpolates_between_depths_and_holds_past_the_ends() {
        let (x, y) = ([0.0, 10.0, 20.0], [1.0, 3.0, 7.0]);
        assert_eq!(interpolate(&x, &y, 5.0), 2.0);
        assert_eq!(interpolate(&x, &y, 15.0), 5.0);
        assert_eq!(interpolate(&x, &y, -3.0), 1.0);
        assert_eq!(interpolate(&x, &y, 25.0), 7.0);
        assert_eq!(interpolate(&x, &y, 10.0), 3.0);
    }
}
