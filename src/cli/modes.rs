//! `hotadvisor modes`: axial natural frequencies of the string with the HOT spring and the
//! bit boundary (MODEL.md Section 9).

use super::common;
use super::overrides::{self, ModelOverrides};
use crate::analysis::{axial_chain, model_at, resonance_rule};
use crate::dynamics::RunSpec;
use crate::report::{provenance, text_table, LineChart, Marker, OutputSet, Series, SeriesStyle};
use anyhow::Result;
use clap::Args;
use serde_json::json;
use std::path::PathBuf;

/// Axial natural frequencies and their bit participation.
#[derive(Debug, Args)]
#[command(
    after_help = "Writes reports/<scenario>/modes.svg and modes.json.\n\nExample:\n  hotadvisor modes scenarios/well-xx1.toml --band 0-40"
)]
pub struct ModesArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// Frequency band in Hz, `LO-HI`.
    #[arg(long, default_value = "0-40", value_name = "LO-HI")]
    pub band: String,
    /// HOT placement (distance from the bit to its lower end): m or with a unit [default: the scenario's].
    #[arg(long, value_name = "LENGTH")]
    pub placement: Option<String>,
    #[command(flatten)]
    pub model: ModelOverrides,
    #[command(flatten)]
    pub output: common::ReportOutput,
}

fn band(text: &str) -> Result<(f64, f64)> {
    let (lo, hi) = text.split_once('-').ok_or_else(|| {
        super::common::usage(
            "--band",
            format!("expected LO-HI in Hz, e.g. 0-40, found `{text}`"),
        )
    })?;
    let parse = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| super::common::usage("--band", format!("`{s}` is not a frequency in Hz")))
    };
    let (lo, hi) = (parse(lo)?, parse(hi)?);
    if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && hi > lo && hi <= 1e4) {
        return Err(super::common::usage(
            "--band",
            format!("expected 0 ≤ LO < HI ≤ 10000 Hz, found {lo}-{hi}"),
        ));
    }
    Ok((lo, hi))
}

/// Run `modes`.
pub fn run(args: ModesArgs) -> Result<()> {
    let (lo, hi) = band(&args.band)?;
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.model.apply(&mut scenario)?;
    let placement = match &args.placement {
        Some(p) => overrides::length("--placement", p)?,
        None => scenario.hot.placement_from_bit_m,
    };
    let console = args.output.console();
    let (_, model) = model_at(&scenario, placement)?;
    let modes = axial_chain(&model, &RunSpec::full(&scenario)).modes_in_band(lo, hi)?;
    let threshold = resonance_rule(&scenario).coupling_threshold;
    let hot = model.hot_upper_node;
    console.line(format!(
        "Axial modes: {} ({} nodes, HOT {:.0} m from the bit, bit {:?}, {} modes in {lo}–{hi} Hz)",
        scenario.name,
        model.nodes(),
        placement,
        scenario.dynamics.bit,
        modes.len()
    ));
    let rows: Vec<Vec<String>> = modes
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let c = m.bit_hot_coupling(hot);
            vec![
                (i + 1).to_string(),
                format!("{:.3}", m.frequency_hz),
                format!("{:.3}", m.bit_participation()),
                format!("{c:.3}"),
                if c >= threshold {
                    "strong".into()
                } else {
                    String::new()
                },
            ]
        })
        .collect();
    console.line(text_table(
        &[
            "mode",
            "frequency (Hz)",
            "bit participation",
            "bit·HOT coupling",
            "",
        ],
        &rows,
    ));
    let mut chart = LineChart::new(
        &format!(
            "Axial modes: {} (HOT {:.0} m from bit)",
            scenario.name, placement
        ),
        "Frequency (Hz)",
        "Participation (max |φ| = 1)",
    );
    chart.series.push(Series::new(
        "bit participation",
        modes
            .iter()
            .map(|m| (m.frequency_hz, m.bit_participation()))
            .collect(),
        SeriesStyle::Points,
    ));
    chart.series.push(Series::new(
        "bit·HOT coupling",
        modes
            .iter()
            .map(|m| (m.frequency_hz, m.bit_hot_coupling(hot)))
            .collect(),
        SeriesStyle::Points,
    ));
    chart
        .horizontal_markers
        .push(Marker::new(threshold, "resonance coupling threshold"));
    chart
        .vertical_markers
        .push(Marker::new(scenario.hot.frequency_hz, "HOT frequency"));
    let value = json!({
        "scenario": scenario.name,
        "placement_m": placement,
        "band_Hz": [lo, hi],
        "coupling_threshold": threshold,
        "modes": modes.iter().map(|m| json!({"frequency_Hz": m.frequency_hz, "bit_participation": m.bit_participation(), "bit_hot_coupling": m.bit_hot_coupling(hot)})).collect::<Vec<_>>(),
        "provenance": provenance::provenance(&scenario),
    });
    let mut files = OutputSet::new();
    files.add("modes.svg", chart.to_svg()?.into_bytes());
    files.add("modes.json", serde_json::to_vec_pretty(&value)?);
    args.output
        .commit(&files, &scenario, "modes.svg, modes.json", &console, || {
            value
        })?;
    Ok(())
}
