//! What every report says of the tortuosity (MODEL.md 2.1 v6): one line for the page's
//! opening, and the static page's chart of dogleg severity against MD with and without it.

use crate::report::{LineChart, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::survey::{deg_per_30m, Survey};

/// The page's line stating the tortuosity added to the survey (MODEL.md 2.1), `None` when
/// it is off.
pub fn tortuosity_line(scenario: &Scenario) -> Option<String> {
    let t = scenario.tortuosity?;
    if t.to_md_m <= t.from_md_m {
        return Some(format!("Tortuosity: none added: its interval is empty (the measured survey ends at {:.0} m; give survey.tortuosity.from to add it to measured stations).", t.to_md_m));
    }
    Some(format!(
        "Tortuosity (MODEL.md 2.1): a sine wave of {:.2}° in inclination and {:.2}° in azimuth, period {:.0} m, phase {:.0}°, from {:.0} to {:.0} m MD, added to the survey as given; every model sees the tortuous path.",
        t.amplitude_deg, t.azimuth_amplitude_deg, t.period_m, t.phase_deg, t.from_md_m, t.to_md_m
    ))
}

/// Dogleg severity (°/30 m) against MD of the survey as given and of the tortuous path the
/// models see (MODEL.md 2.1: "chart dogleg severity with and without"); `None` when the
/// tortuosity is off.
pub fn dogleg_chart(scenario: &Scenario) -> Option<LineChart> {
    scenario.tortuosity?;
    let mut chart = LineChart::new(
        &format!(
            "Dogleg severity with and without tortuosity: {}",
            scenario.name
        ),
        "MD (m)",
        "Dogleg severity (°/30 m)",
    );
    chart.series.push(Series::line(
        "with tortuosity (modelled)",
        steps(&scenario.survey),
    ));
    chart.series.push(Series::new(
        "survey as given",
        steps(&scenario.survey_as_given),
        SeriesStyle::Dashed,
    ));
    Some(chart)
}

/// Each survey interval's dogleg severity (°/30 m) as a step over its MD span.
fn steps(survey: &Survey) -> Vec<(f64, f64)> {
    survey
        .points()
        .windows(2)
        .flat_map(|w| {
            let dls = deg_per_30m(w[1].dogleg_severity_rad_per_m);
            [(w[0].md_m, dls), (w[1].md_m, dls)]
        })
        .collect()
}
