//! `hotadvisor modes`: axial natural frequencies of the string with the HOT spring and the
//! bit boundary (MODEL.md Section 9).

use super::common;
use super::overrides::{self, ModelOverrides};
use anyhow::Result;
use clap::Args;
use hotadvisor::analysis::{axial_chain, model_at, resonance_rule};
use hotadvisor::dynamics::RunSpec;
use hotadvisor::pages::modes::{self as modes_page, ModesInBand};
use hotadvisor::report::text_table;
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
        None => scenario.hot.setting.placement_m,
    };
    let targets = args.output.targets(&scenario, &[])?;
    let console = args.output.console();
    let (_, model) = model_at(&scenario, placement)?;
    let modes = axial_chain(&model, &RunSpec::full(&scenario)).modes_in_band(lo, hi)?;
    let threshold = resonance_rule(&scenario).coupling_threshold;
    console.line(format!(
        "Axial modes: {} ({} nodes, HOT {:.0} m from the bit, bit {:?}, {} modes in {lo}–{hi} Hz)",
        scenario.name,
        model.nodes(),
        placement,
        scenario.dynamics.bit,
        modes.len()
    ));
    let table = ModesInBand {
        modes: &modes,
        placement_m: placement,
        band_hz: (lo, hi),
        hot_nodes: &model.hot_force_nodes(),
        coupling_threshold: threshold,
    };
    console.line(text_table(
        &modes_page::HEADERS,
        &modes_page::mode_rows(&table),
    ));
    let page = modes_page::modes_page(&scenario, &table)?;
    targets.commit(&page.files, "modes.svg, modes.json", &console, || page.json)?;
    Ok(())
}
