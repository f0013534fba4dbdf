//! `hotadvisor calibrate`: fit friction parameters to lab tables (MODEL.md Section 12) or the
//! Coulomb friction factor to measured hook loads (MODEL.md Section 4), print them, write a
//! chart, a JSON summary and a scenario fragment to paste; or the tool's effect from the slides
//! of a rig log (MODEL.md 16.1).

mod friction_factor;
mod hot;
mod lab;
pub(super) mod trips;

use super::common;
use anyhow::Result;
use clap::{Args, Subcommand};
use std::path::{Path, PathBuf};

/// Calibrate friction: D-R, empirical or Dahl law from lab data; friction factor from hook loads.
#[derive(Debug, Args)]
#[command(
    after_help = "Examples:\n  hotadvisor calibrate dr ../shared/data/lab-sliding-friction.csv\n  hotadvisor calibrate empirical ../shared/data/lab-vibration-friction.csv --json -\n  hotadvisor calibrate friction-factor scenarios/well-xx1.toml --measured slackoff.las --operation slackoff\n  hotadvisor calibrate hot scenarios/well-xx1.toml --measured slides.csv"
)]
pub struct CalibrateArgs {
    /// Which calibration to run.
    #[command(subcommand)]
    pub command: CalibrateCommand,
}

/// The calibrations.
#[derive(Debug, Subcommand)]
pub enum CalibrateCommand {
    /// Fit μ*, a, b, c of the Dieterich-Ruina law to a steady-sliding lab table.
    Dr(lab::DrArgs),
    /// Fit k and c of the empirical law k·ξ^c to a vibration lab table (both velocity readings).
    Empirical(lab::EmpiricalArgs),
    /// Fit the Dahl pre-sliding distance δ0 (and optionally μ0) by simulating each lab test.
    Dahl(lab::DahlArgs),
    /// Fit the Coulomb friction factor to measured hook loads against bit depth.
    FrictionFactor(friction_factor::FrictionFactorArgs),
    /// Learn the tool's effect (δ0, or a factor on its force) from the slides of a rig log.
    Hot(hot::HotArgs),
}

/// Options every lab calibration shares.
#[derive(Debug, Args)]
pub struct LabOutput {
    /// Write a JSON summary to PATH (`-` = stdout; then nothing else goes to stdout).
    #[arg(long, value_name = "PATH")]
    pub json: Option<String>,
    /// Report folder [default: reports/<data file stem>/].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Run `calibrate`.
pub fn run(args: CalibrateArgs) -> Result<()> {
    match args.command {
        CalibrateCommand::Dr(a) => lab::run_dr(a),
        CalibrateCommand::Empirical(a) => lab::run_empirical(a),
        CalibrateCommand::Dahl(a) => lab::run_dahl(a),
        CalibrateCommand::FrictionFactor(a) => friction_factor::run(a),
        CalibrateCommand::Hot(a) => hot::run(a),
    }
}

/// The report folder of a lab calibration (`--out DIR`, or `reports/<data file stem>/`) and
/// `--json`, checked against the lab table `data` before the fit.
fn lab_targets(output: &LabOutput, data: &Path) -> Result<common::ReportTargets> {
    let stem = data.file_stem().map_or_else(
        || "calibration".into(),
        |s| s.to_string_lossy().into_owned(),
    );
    let dir = output
        .out
        .clone()
        .unwrap_or_else(|| Path::new("reports").join(stem));
    common::ReportTargets::check(&[data], dir, &output.json)
}

/// Write the report files and `--json` together, and print where they went.
fn finish_outputs(
    targets: &common::ReportTargets,
    files: &hotadvisor::output::OutputSet,
    console: &common::Console,
    value: &serde_json::Value,
) -> Result<()> {
    let shown = format!(" ({})", files.names().join(", "));
    targets.commit(files, &shown, console, || value.clone())
}
