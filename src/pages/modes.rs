//! The report of `hotadvisor modes` (MODEL.md Section 9): the table of axial modes in a band
//! with their bit participation and bit·HOT coupling, `modes.svg` and `modes.json`.

use super::Page;
use crate::modal::Mode;
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::report::{LineChart, Marker, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use serde_json::{json, Value};

/// The axial modes of the string with the HOT at one placement, as `modes` reports them.
#[derive(Debug, Clone, Copy)]
pub struct ModesInBand<'a> {
    /// The modes in the band, lowest first.
    pub modes: &'a [Mode],
    /// Distance from the bit to the HOT's lower end (m).
    pub placement_m: f64,
    /// The band searched, (low, high) in Hz.
    pub band_hz: (f64, f64),
    /// Node of each HOT's upper end, bit first (the bit·HOT coupling is the largest over the
    /// tools, MODEL.md Section 15).
    pub hot_nodes: &'a [usize],
    /// Coupling at or above which a mode counts as strong.
    pub coupling_threshold: f64,
}

/// Column headers of [`mode_rows`].
pub const HEADERS: [&str; 5] = [
    "mode",
    "frequency (Hz)",
    "bit participation",
    "bit·HOT coupling",
    "",
];

/// One row per mode: number, frequency, bit participation, coupling, `strong` when it is.
pub fn mode_rows(m: &ModesInBand) -> Vec<Vec<String>> {
    m.modes
        .iter()
        .enumerate()
        .map(|(i, mode)| {
            let c = mode.bit_tools_coupling(m.hot_nodes);
            vec![
                (i + 1).to_string(),
                format!("{:.3}", mode.frequency_hz),
                format!("{:.3}", mode.bit_participation()),
                format!("{c:.3}"),
                if c >= m.coupling_threshold {
                    "strong".into()
                } else {
                    String::new()
                },
            ]
        })
        .collect()
}

/// `modes.json` (and `--json`).
pub fn modes_json(scenario: &Scenario, m: &ModesInBand) -> Value {
    let hot = m.hot_nodes;
    json!({
        "scenario": scenario.name,
        "placement_m": m.placement_m,
        "band_Hz": [m.band_hz.0, m.band_hz.1],
        "coupling_threshold": m.coupling_threshold,
        "modes": m.modes.iter().map(|m| json!({"frequency_Hz": m.frequency_hz, "bit_participation": m.bit_participation(), "bit_hot_coupling": m.bit_tools_coupling(hot)})).collect::<Vec<_>>(),
        "provenance": provenance::provenance(scenario),
    })
}

/// Bit participation and bit·HOT coupling against frequency, with the coupling threshold
/// and the scenario's HOT frequency.
pub fn modes_chart(scenario: &Scenario, m: &ModesInBand) -> LineChart {
    let mut chart = LineChart::new(
        &format!(
            "Axial modes: {} (HOT {} from bit)",
            scenario.name,
            super::quantity::length(m.placement_m, scenario.display_units)
        ),
        "Frequency (Hz)",
        "Participation (max |φ| = 1)",
    );
    chart.series.push(Series::new(
        "bit participation",
        m.modes
            .iter()
            .map(|m| (m.frequency_hz, m.bit_participation()))
            .collect(),
        SeriesStyle::Points,
    ));
    chart.series.push(Series::new(
        "bit·HOT coupling",
        m.modes
            .iter()
            .map(|mode| (mode.frequency_hz, mode.bit_tools_coupling(m.hot_nodes)))
            .collect(),
        SeriesStyle::Points,
    ));
    chart.horizontal_markers.push(Marker::new(
        m.coupling_threshold,
        "resonance coupling threshold",
    ));
    chart.vertical_markers.push(Marker::new(
        scenario.hot.setting.frequency_hz,
        "HOT frequency",
    ));
    chart
}

/// `modes.svg` and `modes.json`.
pub fn modes_page(scenario: &Scenario, m: &ModesInBand) -> Result<Page, ReportError> {
    let json = modes_json(scenario, m);
    let mut files = OutputSet::new();
    files.add("modes.svg", modes_chart(scenario, m).to_svg()?.into_bytes());
    files.add("modes.json", super::json_bytes(&json));
    Ok(Page { files, json })
}
