//! `hotadvisor validate`: predicted against measured hook load for every friction scheme
//! (MODEL.md Sections 6, 8 and 11), the paper's MRE and RMSE, and a chart.

use super::common::{self, Console};
use anyhow::{anyhow, Result};
use clap::Args;
use hotadvisor::dynamics::FrictionScheme;
use hotadvisor::measured::{is_witsml, read_measured_files, LogKind};
use hotadvisor::pages::{validate as validate_page, Page};
use hotadvisor::report::text_table;
use hotadvisor::units::format_force;
use hotadvisor::validate::{validate, ValidateOptions};
use std::path::PathBuf;

/// Predicted against measured hook load, per friction scheme: MRE, RMSE and a chart.
#[derive(Debug, Args)]
#[command(
    after_help = "Against depth (the log has bit depths): at each compared depth the string is rebuilt with the bit there; coulomb is the static sliding state, the other schemes the mean hook load of a reduced-time dynamic run at the scenario's HOT setting. At most --max-points samples, evenly spaced, are compared.\nTime series (times, no depths): at the scenario's bit depth, each sample is compared with the simulated mean hook load.\nMRE = mean |pred - meas| / meas; RMSE in N. Writes reports/<scenario>/validate.svg and validate.json.\nJSON: schemes.<name>.mre and schemes.<name>.rmse_N.\n\nExample:\n  hotadvisor validate scenarios/well-xx1.toml --measured hookload.las --json -"
)]
pub struct ValidateArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    #[command(flatten)]
    pub statics: super::overrides::StaticsFlag,
    /// Measured hook loads against bit depth or time (CSV or LAS 2.0), or WITSML log files
    /// (the parts of one log; a time log's trip samples are compared against bit depth).
    #[arg(long, value_name = "FILE", num_args = 1.., required = true)]
    pub measured: Vec<PathBuf>,
    /// WITSML time log: the trip segments to compare, by number as `calibrate
    /// friction-factor` lists them (comma-separated) [default: all].
    #[arg(long, value_delimiter = ',', value_name = "N,...")]
    pub segments: Vec<usize>,
    /// Most samples compared against depth (one dynamic run per scheme and sample).
    #[arg(
        long,
        default_value_t = 10,
        value_name = "N",
        value_parser = hotadvisor::limits::VALIDATE_SAMPLES.parser(),
        help = hotadvisor::limits::VALIDATE_SAMPLES.help("Most samples compared against depth (one dynamic run per scheme and sample)")
    )]
    pub max_points: usize,
    /// Friction schemes, comma-separated [default: coulomb,dr,dahl,dr+dahl,dr+empirical].
    #[arg(long, value_delimiter = ',', value_name = "NAME,...")]
    pub schemes: Vec<String>,
    #[command(flatten)]
    pub output: common::ReportOutput,
}

/// Run `validate`.
pub fn run(args: ValidateArgs) -> Result<()> {
    let schemes = if args.schemes.is_empty() {
        FrictionScheme::ALL.to_vec()
    } else {
        args.schemes
            .iter()
            .map(|s| {
                FrictionScheme::parse(s).ok_or_else(|| {
                    anyhow!(
                        "--schemes: unknown friction scheme `{s}`; expected {}",
                        FrictionScheme::NAMES
                    )
                })
            })
            .collect::<Result<Vec<_>>>()?
    };
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.statics.apply(&mut scenario)?;
    let measured: Vec<&std::path::Path> = args.measured.iter().map(PathBuf::as_path).collect();
    let targets = args.output.targets(&scenario, &measured)?;
    let console = args.output.console();
    if args.measured.iter().all(|p| is_witsml(p)) {
        let witsml = hotadvisor::witsml::read_log_files(&args.measured)?;
        if witsml.index_kind == hotadvisor::witsml::IndexKind::Time {
            return run_trips(&args, &scenario, &console, &witsml, &targets);
        }
    }
    if !args.segments.is_empty() {
        anyhow::bail!("--segments: only a WITSML time log is cut into trip segments");
    }
    let log = read_measured_files(&args.measured)?;
    if log.skipped_rows > 0 {
        console.warn(format!(
            "{}: {} row(s) skipped (NULL or empty hook load or index)",
            log.source, log.skipped_rows
        ));
    }
    let options = ValidateOptions {
        max_points: args.max_points,
        schemes,
    };
    let v = common::run_job(0, "validating", |ctx| {
        validate(&scenario, &log, &options, ctx)
    })??;
    if v.termination.is_interrupted() {
        return Err(common::Exit::interrupted_unwritten(
            "validation",
            targets.dir(),
        ));
    }
    let against = match v.kind {
        LogKind::Depth => format!(
            "{} of {} samples against bit depth",
            v.compared_points, v.measured_points
        ),
        LogKind::Time => format!(
            "{} samples of a time series at bit depth {:.1} m",
            v.compared_points, scenario.operation.bit_md_m
        ),
    };
    console.line(format!(
        "Validation of {} against {} ({against})",
        scenario.name, v.source
    ));
    console.line(text_table(
        &validate_page::SCHEME_HEADERS,
        &validate_page::scheme_rows(&v, scenario.display_units),
    ));
    // Each distinct warning once, with the schemes it came from.
    let mut warnings: Vec<(&str, Vec<String>)> = Vec::new();
    for s in &v.schemes {
        for w in &s.warnings {
            match warnings.iter_mut().find(|(text, _)| text == w) {
                Some((_, schemes)) => schemes.push(s.scheme.to_string()),
                None => warnings.push((w, vec![s.scheme.to_string()])),
            }
        }
    }
    for (text, schemes) in warnings {
        console.warn(format!("{text} ({})", schemes.join(", ")));
    }
    let mut page = validate_page::validation_page(&v, &log, &scenario)?;
    common::record_log_warnings(&console, &log.warnings, &mut page.json);
    write_report(&targets, &console, page)
}

/// Writes validate.svg, validate.json and `--json`, all or nothing.
fn write_report(targets: &common::ReportTargets, console: &Console, page: Page) -> Result<()> {
    targets.commit(
        &page.files,
        " (validate.svg, validate.json)",
        console,
        || page.json,
    )
}

/// `validate` on a WITSML time log: the static soft-string pick-up (trip-out bins) and
/// slack-off (trip-in bins) hook loads at the scenario's friction factors and block weight,
/// against the binned trip segments. The dynamic schemes model sliding with the HOT, not
/// tripping, so they are not run.
fn run_trips(
    args: &ValidateArgs,
    scenario: &hotadvisor::scenario::Scenario,
    console: &Console,
    log: &hotadvisor::witsml::WitsmlLog,
    targets: &common::ReportTargets,
) -> Result<()> {
    use super::calibrate::trips::choose_segments;
    use hotadvisor::pages::calibrate::trips::segment_row;
    let trips = hotadvisor::measured::witsml::trip_log(
        log,
        hotadvisor::measured::trips::TripOptions::with_block_weight(0.0),
    )?;
    let chosen = choose_segments(
        &trips.segmentation.segments,
        &args.segments,
        scenario.operation.string_in_hole_s,
        console,
    )?;
    if chosen.is_empty() {
        anyhow::bail!("{}: no trip segment found in the log", trips.source);
    }
    let params = hotadvisor::calibrate::hook_load_fit::HookLoadParams {
        mu_cased: scenario.field_factor(true).mu,
        mu_open: scenario.field_factor(false).mu,
        block_weight_n: scenario.operation.block_weight_n,
        efficiency_out: 1.0,
        efficiency_in: 1.0,
    };
    let p = hotadvisor::calibrate::trip_calibration::predict_trips(
        scenario,
        &chosen,
        TRIP_BIN_WIDTH_M,
        &params,
    );
    if p.points == 0 {
        anyhow::bail!(
            "{}: the scenario's string cannot reach any bit depth of the chosen segments",
            trips.source
        );
    }
    console.line(format!(
        "Validation of {} against the trips of {} ({} samples in {} segment(s), {} m bins): static pick-up (trip out) and slack-off (trip in) at μ cased {:.4}, open hole {:.4}, block weight {}",
        scenario.name, trips.source, p.points, chosen.len(), TRIP_BIN_WIDTH_M, params.mu_cased, params.mu_open, format_force(params.block_weight_n)
    ));
    if !p.unreachable_bins.is_empty() {
        console.warn(format!(
            "{} bin(s) left out: the scenario's string cannot put the bit there",
            p.unreachable_bins.len()
        ));
    }
    let rows: Vec<Vec<String>> = p
        .segments
        .iter()
        .map(|s| segment_row(s, scenario.display_units))
        .collect();
    console.line(text_table(
        &["segment", "direction", "points", "RMS", "mean error"],
        &rows,
    ));
    console.line(format!(
        "coulomb (static trip model): MRE {:.4}, RMSE {}",
        p.mre,
        format_force(p.rms_n)
    ));
    let mut page = validate_page::trips_page(&p, scenario, &trips.source)?;
    common::record_log_warnings(console, &trips.warnings, &mut page.json);
    write_report(targets, console, page)
}

/// Depth bin width of `validate` on trips (m), as `calibrate friction-factor`'s default.
const TRIP_BIN_WIDTH_M: f64 = 20.0;
