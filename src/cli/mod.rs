//! The command line: parse flags, build a scenario, call one library function per
//! subcommand and print what comes back. Exit codes: 0 ok, 1 failed run, 2 usage error,
//! 130 interrupted.

mod bench;
mod calibrate;
mod common;
mod compare;
mod hydraulics;
mod import;
mod init;
mod merge;
mod modes;
mod monitor;
mod monitor_follow;
mod monitor_replay;
mod monitor_serve;
mod optimize;
mod overrides;
mod plan;
mod simulate;
mod static_cmd;
mod sweep;
mod sweep_trend;
mod tools;
mod tortuosity_flag;
mod validate;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Hydraulic oscillator (agitator) placement and tuning for slide drilling.
///
/// hotadvisor models the axial dynamics of the drillstring in a horizontal well with a
/// hybrid friction law and recommends where to put the HOT and how to run it.
#[derive(Debug, Parser)]
#[command(name = "hotadvisor", version, about, long_about = None, propagate_version = true)]
#[command(
    after_help = "Examples:\n  hotadvisor optimize scenarios/well-xx1.toml\n  hotadvisor static scenarios/volve-f5.toml --json -\n  hotadvisor simulate scenarios/well-xx1.toml --amplitude 25kN --frequency 15 --placement 400"
)]
pub struct Cli {
    /// Worker threads for parallel work (default: all cores). Results do not depend on it.
    #[arg(
        long,
        global = true,
        value_name = "N",
        value_parser = hotadvisor::limits::THREADS.parser(),
        help = hotadvisor::limits::THREADS.help("Worker threads for parallel work (default: all cores). Results do not depend on it")
    )]
    threads: Option<usize>,
    /// Units of the pages, charts and console summaries: si or oilfield [default: the
    /// scenario's `units`]. Input files are read in their own units whatever this says.
    #[arg(long, global = true, value_name = "si|oilfield", value_parser = ["si", "oilfield"])]
    units: Option<String>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Recommend HOT amplitude, frequency and placement (the main job).
    Optimize(optimize::OptimizeArgs),
    /// The section plan: one HOT placement from the shoe to TD, the roadmap and torque, the slide limit with and without the HOT.
    Plan(plan::PlanArgs),
    /// Simulate the string with the HOT: drag reduction, propagation, hook load, WOB.
    Simulate(simulate::SimulateArgs),
    /// Static torque and drag: hook loads, compression, drag chart.
    Static(static_cmd::StaticArgs),
    /// The pressure budget: SPP, ECD, constraints with margins, the operating window of flow rates.
    Hydraulics(hydraulics::HydraulicsArgs),
    /// Axial natural frequencies and bit participation of the string.
    Modes(modes::ModesArgs),
    /// Compare candidate BHAs side by side: DR, best placement, WOB fluctuation, hook load, propagation.
    Compare(compare::CompareArgs),
    /// Parameter sweep over amplitude, frequency, placement and scheme (sharded, resumable).
    Sweep(sweep::SweepArgs),
    /// Join sweep shard outputs, reporting missing and duplicate points.
    Merge(merge::MergeArgs),
    /// Chart drag reduction across sweeps from `merge --history` files.
    SweepTrend(sweep_trend::SweepTrendArgs),
    /// Calibrate friction: lab fits (dr, empirical, dahl) and the friction factor from hook loads.
    Calibrate(calibrate::CalibrateArgs),
    /// Watch a well's rig log against the roadmap: rig states, friction factor per stand, alarms, plan update.
    Monitor(monitor::MonitorArgs),
    /// Predicted against measured hook load for every friction scheme: MRE, RMSE, chart.
    Validate(validate::ValidateArgs),
    /// Solver speed: ns per node-step per friction scheme.
    Bench(bench::BenchArgs),
    /// Write a commented starter scenario to edit.
    Init(init::InitArgs),
    /// Import well data (WITSML 1.4.1.1) into an editable scenario.
    Import(import::ImportArgs),
}

/// Run the command line and return the process exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    if let Some(n) = cli.threads {
        if let Err(e) = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
        {
            eprintln!("error: cannot start {n} worker threads: {e}");
            return ExitCode::from(1);
        }
    }
    if let Some(units) = cli.units.as_deref() {
        common::set_display_units(if units == "oilfield" {
            hotadvisor::units::UnitSystem::Oilfield
        } else {
            hotadvisor::units::UnitSystem::Si
        });
    }
    let outcome = match cli.command {
        Command::Optimize(args) => optimize::run(args),
        Command::Plan(args) => plan::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Static(args) => static_cmd::run(args),
        Command::Hydraulics(args) => hydraulics::run(args),
        Command::Modes(args) => modes::run(args),
        Command::Compare(args) => compare::run(args),
        Command::Sweep(args) => sweep::run(args),
        Command::Merge(args) => merge::run(args),
        Command::SweepTrend(args) => sweep_trend::run(args),
        Command::Calibrate(args) => calibrate::run(args),
        Command::Validate(args) => validate::run(args),
        Command::Monitor(args) => monitor::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Init(args) => init::run(args),
        Command::Import(args) => import::run(args),
    };
    common::finish(outcome)
}
