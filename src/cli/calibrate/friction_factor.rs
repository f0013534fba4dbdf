//! `calibrate friction-factor`: the Coulomb friction factor that best matches measured hook
//! loads against bit depth (MODEL.md Section 4), over `hotadvisor::calibrate::fit_friction_factor`.

use super::super::common;
use super::finish_outputs;
use anyhow::Result;
use clap::{Args, ValueEnum};
use hotadvisor::calibrate::hook_load_fit::HookLoadFitOptions;
use hotadvisor::calibrate::{fit_friction_factor, HookLoadOperation};
use hotadvisor::measured::{is_witsml, read_measured_files};
use hotadvisor::pages::calibrate::friction_factor as ff_page;
use hotadvisor::report::text_table;
use hotadvisor::units::{parse_quantity, Dimension, UnitSystem};
use std::path::PathBuf;

/// The operation the hook loads were measured in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OperationArg {
    /// Running in off bottom (friction uphole, no WOB).
    Slackoff,
    /// Pulling out off bottom (friction downhole, no WOB).
    Pickup,
    /// Sliding on bottom with the scenario's WOB.
    Sliding,
}

impl From<OperationArg> for HookLoadOperation {
    fn from(o: OperationArg) -> Self {
        match o {
            OperationArg::Slackoff => HookLoadOperation::SlackOff,
            OperationArg::Pickup => HookLoadOperation::PickUp,
            OperationArg::Sliding => HookLoadOperation::Sliding,
        }
    }
}

/// Fit the Coulomb friction factor (one, or cased and open hole) to measured hook loads.
#[derive(Debug, Args)]
#[command(
    after_help = "At each measured bit depth the scenario's string is shortened or lengthened at its top section and the soft-string statics give the hook load (axial force at the surface plus the block weight).\nMeasured data: CSV with a depth column (md_m or md_ft) and a hook-load column (hook_load_N, hook_load_kN or hook_load_klbf), or LAS 2.0 with curves HKLD and DEPT/DMEA/DBTM.\nWrites reports/<scenario>/calibrate-friction-factor.svg, .json and .toml (a [wellbore] + [friction] fragment, and [optimize.unknowns] with each factor's interval: +-2 standard errors, widened to each direction's own fit on a tripping log; a fit that is not sound is commented out, never a range).\nJSON keys: friction_factor, friction_factor_cased, friction_factor_open_hole, rmse (N), rmse_N, mre, model_solves, intervals[] {name, value, low, high, standard_error, soundness}.\nSamples are binned by bit depth (1 m bins for CSV/LAS, --bin-width for WITSML; the median of each bin, weighted by its count), so the model is solved once per bin and trial parameter set, not per sample.\nWITSML time logs (several files = the parts of one log): the trips are found from the bit-depth rate (rows with flow, rotation above 5 rpm, in slips or a stationary bit dropped) and listed; --segments picks some. Joint fit of both directions plus per-direction friction factors, parameter correlation, RMS per segment, leave-one-segment-out; also writes calibrate-friction-factor.html. JSON adds block_weight_N, rms_N, by_direction.trip_out/trip_in, segments, leave_one_out, correlation.\n\nExamples:\n  hotadvisor calibrate friction-factor scenarios/well-xx1.toml --measured slackoff.csv --operation slackoff --json -\n  hotadvisor calibrate friction-factor scenarios/volve-f4-tubing-on-dp.toml --measured ../shared/data/volve-witsml/f4/log-gwdtime-*.xml --segments 2,3,4,5,6 --fit-block-weight"
)]
pub struct FrictionFactorArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    #[command(flatten)]
    pub statics: super::super::overrides::StaticsFlag,
    /// Measured hook loads: one CSV or LAS 2.0 file against bit depth, or WITSML log files
    /// (the parts of one log, any order).
    #[arg(long, value_name = "FILE", num_args = 1.., required = true)]
    pub measured: Vec<PathBuf>,
    /// What the string was doing while the hook loads were measured (CSV and LAS; a WITSML
    /// time log is cut into trips and each trip's direction comes from the bit-depth rate).
    #[arg(long, value_enum)]
    pub operation: Option<OperationArg>,
    /// WITSML: the trip segments to fit, by number as listed (comma-separated) [default: all].
    #[arg(long, value_delimiter = ',', value_name = "N,...")]
    pub segments: Vec<usize>,
    /// WITSML: fit the block weight too (else it is held).
    #[arg(long)]
    pub fit_block_weight: bool,
    /// WITSML: block weight held (or the fit's start): a quantity, or `log` for the log's
    /// empty-hook reading [default: the scenario's].
    #[arg(long, value_name = "QTY|log", allow_hyphen_values = true)]
    pub block_weight: Option<String>,
    /// WITSML: hook-load factor per direction (deadline sensor and sheave efficiency):
    /// `none`, `fit`, or `OUT,IN` [default: none].
    #[arg(long, value_name = "none|fit|OUT,IN", default_value = "none")]
    pub efficiency: String,
    /// WITSML: depth bin width (m).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 20.0,
        allow_negative_numbers = true
    )]
    pub bin_width: f64,
    /// Fit the cased-hole and open-hole factors separately (needs casing in [wellbore]).
    #[arg(long)]
    pub separate: bool,
    #[command(flatten)]
    pub output: common::ReportOutput,
}

fn usage(message: String) -> anyhow::Error {
    super::super::common::Exit { code: 2, message }.into()
}

/// Run `calibrate friction-factor`.
pub fn run(args: FrictionFactorArgs) -> Result<()> {
    if !(args.bin_width.is_finite() && args.bin_width > 0.0 && args.bin_width <= 1000.0) {
        return Err(usage(format!(
            "--bin-width: expected more than 0 and at most 1000 m, found {}",
            args.bin_width
        )));
    }
    let efficiency =
        super::trips::parse_efficiency(&args.efficiency).map_err(|e| usage(e.to_string()))?;
    let witsml = args.measured.iter().any(|p| is_witsml(p));
    let measured: Vec<&std::path::Path> = args.measured.iter().map(PathBuf::as_path).collect();
    let operation = match (args.operation, witsml) {
        (Some(op), false) => op,
        (None, false) => {
            return Err(usage(
                "--operation is required for a CSV or LAS log (slackoff, pickup or sliding)".into(),
            ))
        }
        (Some(_), true) => return Err(usage("--operation is not used with a WITSML log: each trip's direction comes from the bit-depth rate (pick segments with --segments)".into())),
        (None, true) => {
            let mut scenario = common::load_scenario(&args.scenario)?;
            args.statics.apply(&mut scenario)?;
            let targets = args.output.targets(&scenario, &measured)?;
            let (block_weight_n, from_log) = match args.block_weight.as_deref() {
                None => (scenario.operation.block_weight_n, false),
                Some("log") => (0.0, true),
                Some(q) => {
                    let n = parse_quantity(q, Dimension::Force, UnitSystem::Si)
                        .map_err(|e| usage(format!("--block-weight: {e} (or `log`)")))?;
                    hotadvisor::limits::BLOCK_WEIGHT_N
                        .check_shown(n, &format!("`{q}`"))
                        .map_err(|e| usage(format!("--block-weight: {e}")))?;
                    (n, false)
                }
            };
            return super::trips::run(super::trips::TripArgs {
                scenario: &scenario,
                measured: &args.measured,
                segments: &args.segments,
                bin_width_m: args.bin_width,
                options: HookLoadFitOptions {
                    separate: args.separate,
                    block_weight_n,
                    fit_block_weight: args.fit_block_weight,
                    efficiency,
                },
                block_weight_from_log: from_log,
                json: &args.output.json,
                targets: &targets,
            });
        }
    };
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.statics.apply(&mut scenario)?;
    let targets = args.output.targets(&scenario, &measured)?;
    let console = args.output.console();
    let log = read_measured_files(&args.measured)?;
    if log.skipped_rows > 0 {
        console.warn(format!(
            "{}: {} row(s) skipped (NULL or empty hook load or depth)",
            log.source, log.skipped_rows
        ));
    }
    let fit = fit_friction_factor(&scenario, &log, operation.into(), args.separate)?;
    console.line(format!(
        "Friction factor fitted to {} hook loads ({}) from {} on {}",
        fit.points.len(),
        fit.operation.name(),
        fit.source,
        scenario.name
    ));
    console.line(text_table(
        &["quantity", "value"],
        &ff_page::result_rows(&fit, scenario.display_units),
    ));
    console.line(text_table(
        &ff_page::POINT_HEADERS,
        &ff_page::point_rows(&fit, scenario.display_units),
    ));
    let page = ff_page::fit_page(&fit, &scenario)?;
    console.line(format!("scenario fragment:\n{}", fit.scenario_fragment()));
    finish_outputs(&targets, &page.files, &console, &page.json)
}
