//! `calibrate hot`: the tool's effect (δ0, or a factor on its force) learned from the slides
//! of a rig log (MODEL.md 16.1), over `hotadvisor::calibrate::fit_hot`. The slide readings
//! are the monitor's (`hotadvisor::monitor::monitor_log`), read on the scenario without its
//! tool: the readings do not depend on it, and the monitor's own HOT check (dynamic runs per
//! stand) is not needed here.

use super::super::common::{self, Exit};
use super::finish_outputs;
use anyhow::Result;
use clap::{Args, ValueEnum};
use hotadvisor::calibrate::{fit_hot, HotFitError, HotFitOptions, HotUnknown, SlideReading};
use hotadvisor::job::JobContext;
use hotadvisor::measured::rig_log::{read_rig_log, RigCurve, RigLog};
use hotadvisor::monitor::{monitor_log, MonitorOptions, Operation};
use hotadvisor::pages::calibrate_hot as hot_page;
use hotadvisor::report::text_table;
use hotadvisor::scenario::Scenario;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

/// What `calibrate hot` fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FitArg {
    /// The Dahl pre-sliding distance δ0 (mm), schemes dahl and dr+dahl.
    Delta0,
    /// A factor η on the tool's force, any scheme.
    Force,
}

/// Learn the tool's effect from the slides of a rig log (MODEL.md 16.1).
#[derive(Debug, Args)]
#[command(
    after_help = "Each slide reading (slide drilling: on bottom, pumping, not rotating) with hook load H and surface WOB W gives the measured drag Dm = Hfree(W) - H; the model without the tool D0 is the static sliding drag at the scenario's friction factors, with it D1 the mean friction of a reduced force-bit run with the tool at the slide's depth and WOB. The unknown (delta0 over 0.05-0.2 mm, or with --fit force a factor 0.1-1.5 on the tool's force) is fitted by bracketed least squares; its interval is +-2 standard errors from the residual scatter. Needs at least 3 slides at 2 bit depths 10 m apart. At the range's low end: the ALARM that the tool is not working as modelled.\nThe log: a rig log as `monitor` reads it (CSV, LAS or WITSML) with a surface WOB curve (`wob_kN`, WOB or SWOB).\nWrites reports/<scenario>/calibrate-hot.html, calibrate-hot-drag.svg, calibrate-hot-cost.svg, calibrate-hot.json and calibrate-hot.toml (the value under [optimize.unknowns], and for delta0 in [friction.dahl]).\nJSON keys: unknown, unit, value, low, high, range, standard_error, drag_reduction, rms_residual_N, at_low_end, alarm, n_slides, n_depths, runs, slides[].\n\nExample:\n  hotadvisor calibrate hot scenarios/well-xx1.toml --measured slides.csv --fit delta0"
)]
pub struct HotArgs {
    /// Scenario file (TOML), with the tool in its string.
    pub scenario: PathBuf,
    /// The rig log: one CSV or LAS file, the WITSML parts of one time log, or a folder.
    #[arg(long, value_name = "FILES|DIR", num_args = 1.., required = true)]
    pub measured: Vec<PathBuf>,
    /// The unknown fitted.
    #[arg(long, value_enum, default_value = "delta0")]
    pub fit: FitArg,
    /// The range searched, LOW,HIGH (mm for delta0) [default: 0.05,0.2 for delta0, 0.1,1.5 for force].
    #[arg(long, value_name = "LOW,HIGH")]
    pub range: Option<String>,
    #[command(flatten)]
    pub output: common::ReportOutput,
}

fn bad_input(message: impl std::fmt::Display) -> anyhow::Error {
    Exit {
        code: 2,
        message: message.to_string(),
    }
    .into()
}

/// `LOW,HIGH` as two numbers.
fn parse_range(text: &str) -> Result<(f64, f64)> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let number = |s: &str| s.parse::<f64>().ok();
    match parts.as_slice() {
        [lo, hi] => match (number(lo), number(hi)) {
            (Some(lo), Some(hi)) => Ok((lo, hi)),
            _ => Err(common::usage(
                "--range",
                format!("expected LOW,HIGH (two numbers), found `{text}`"),
            )),
        },
        _ => Err(common::usage(
            "--range",
            format!("expected LOW,HIGH (two numbers), found `{text}`"),
        )),
    }
}

/// The slide readings with a WOB that `monitor` takes from `log`, inside the string's time
/// window, each with the place of its last sample.
fn slide_readings(scenario: &Scenario, log: &RigLog) -> Vec<SlideReading> {
    let mut tool_less = scenario.clone();
    tool_less.hot.setting.amplitude_n = 0.0;
    let stop = AtomicBool::new(false);
    let m = monitor_log(
        &tool_less,
        log,
        MonitorOptions::default(),
        &JobContext::quiet(&stop),
    );
    m.readings
        .iter()
        .filter(|r| r.raw.operation == Operation::Slide)
        .filter(|r| {
            scenario
                .operation
                .outside_string_window(r.raw.time_s)
                .is_none()
        })
        .filter_map(|r| {
            let wob_n = r.raw.wob_n.filter(|w| w.is_finite())?;
            let row = log
                .time_s
                .partition_point(|&t| t < r.raw.time_s)
                .min(log.len() - 1);
            Some(SlideReading {
                time_s: r.raw.time_s,
                bit_md_m: r.raw.bit_md_m,
                hook_load_n: r.raw.value,
                wob_n,
                place: log.place(row),
            })
        })
        .collect()
}

/// Run `calibrate hot`.
pub fn run(args: HotArgs) -> Result<()> {
    let scenario = common::load_scenario(&args.scenario)?;
    let inputs: Vec<&std::path::Path> = args.measured.iter().map(PathBuf::as_path).collect();
    let targets = args.output.targets(&scenario, &inputs)?;
    let console = args.output.console();
    let unknown = match args.fit {
        FitArg::Delta0 => HotUnknown::Delta0,
        FitArg::Force => HotUnknown::Force,
    };
    let mut options = HotFitOptions::new(unknown);
    if let Some(text) = &args.range {
        options.range = parse_range(text)?;
    }
    let log = read_rig_log(&args.measured).map_err(bad_input)?;
    if log.curve(RigCurve::Wob).is_none() {
        return Err(bad_input(format!(
            "{}: no surface WOB curve (key `wob`: a CSV column `wob` or `surface_wob` with its unit, e.g. `wob_kN`; LAS or WITSML mnemonic WOB or SWOB); calibrate hot needs the WOB of every slide (--measured)",
            log.source()
        )));
    }
    let slides = slide_readings(&scenario, &log);
    let (fit, stopped) = common::run_job(0, "fitting", |ctx| {
        (fit_hot(&scenario, &slides, options, ctx), ctx.stopped())
    })?;
    let fit = match fit {
        Ok(fit) => fit,
        Err(HotFitError::Interrupted) => {
            return Err(Exit::interrupted_unwritten("calibration", targets.dir()));
        }
        Err(e @ HotFitError::Run { .. }) => return Err(anyhow::anyhow!(e)),
        Err(e) => return Err(bad_input(format!("{}: {e}", log.source()))),
    };
    if stopped {
        return Err(Exit::interrupted_unwritten("calibration", targets.dir()));
    }
    let source = log.source();
    console.line(format!(
        "The tool's effect fitted to {} slides of {} on {}",
        fit.n_slides, source, scenario.name
    ));
    console.line(text_table(
        &hot_page::SLIDE_HEADERS,
        &hot_page::slide_rows(&fit, scenario.display_units),
    ));
    console.line(hot_page::result_line(&fit, scenario.display_units));
    console.line(hot_page::verdict(&fit));
    let page = hot_page::hot_page(&fit, &scenario, &source)?;
    console.line(format!(
        "scenario fragment:\n{}",
        fit.scenario_fragment(&source)
    ));
    finish_outputs(&targets, &page.files, &console, &page.json)
}
