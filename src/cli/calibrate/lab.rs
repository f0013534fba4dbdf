//! `calibrate dr`, `calibrate empirical` and `calibrate dahl`: the lab fits of MODEL.md
//! Section 12 over the library in `hotadvisor::calibrate`.

use super::super::common::{self, Console};
use super::{finish_outputs, lab_targets, LabOutput};
use anyhow::{anyhow, Result};
use clap::{Args, ValueEnum};
use hotadvisor::calibrate::{
    fit_dahl, fit_dieterich_ruina, fit_empirical, read_sliding_lab, read_vibration_lab,
    CalibrationError, DahlFitOptions, DrFitOptions,
};
use hotadvisor::friction::EmpiricalReading;
use hotadvisor::pages::calibrate::lab as lab_page;
use hotadvisor::pages::Page;
use hotadvisor::report::text_table;
use std::path::{Path, PathBuf};

/// Fit the D-R steady-state law (MODEL.md Section 6 law 2) to a steady-sliding lab table.
#[derive(Debug, Args)]
#[command(
    after_help = "The table needs columns normal_load_N (N), velocity_mm_s (mm/s) and cosf or mu. V* = 0.3 mm/s and eps = 0.1 mm/s stay fixed unless freed; a, b >= 0 unless --unconstrained.\nWrites reports/<data file stem>/calibrate-dr.svg, calibrate-dr.json and calibrate-dr.toml (a [friction.dr] fragment).\nJSON keys: mu_star, v_star_mm_s, a, b, c, eps_mm_s, rmse, r_squared, paper_rmse.\n\nExample:\n  hotadvisor calibrate dr ../shared/data/lab-sliding-friction.csv --json -"
)]
pub struct DrArgs {
    /// Steady-sliding lab table (CSV).
    pub data: PathBuf,
    /// Fit V* (mm/s) too [default: fixed at 0.3 mm/s]; it is not identifiable on its own.
    #[arg(long)]
    pub free_v_star: bool,
    /// Fit ε (mm/s) too [default: fixed at 0.1 mm/s].
    #[arg(long)]
    pub free_eps: bool,
    /// Let a and b go negative [default: a >= 0, b >= 0].
    #[arg(long)]
    pub unconstrained: bool,
    /// `--json` and `--out`.
    #[command(flatten)]
    pub output: LabOutput,
}

/// Reading of the vibration table's sliding-velocity column (MODEL.md Section 12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReadingArg {
    /// Velocities as printed (20–120 mm/s).
    AsPrinted,
    /// Velocities read 100× smaller (0.2–1.2 mm/s, as the paper's text says).
    Scaled,
}

impl From<ReadingArg> for EmpiricalReading {
    fn from(r: ReadingArg) -> Self {
        match r {
            ReadingArg::AsPrinted => EmpiricalReading::AsPrinted,
            ReadingArg::Scaled => EmpiricalReading::Scaled,
        }
    }
}

/// Fit k and c of the empirical law μdf = k·ξ^c (MODEL.md Section 6 law 4), both readings.
#[derive(Debug, Args)]
#[command(
    after_help = "The table needs columns amplitude_mm, frequency_Hz, sliding_velocity_mm_s, normal_load_N, sliding_friction_N and mu_df. Both readings of the velocity column are fitted and printed; --reading picks the one for the chart, the fragment and the top-level JSON keys.\nWrites reports/<data file stem>/calibrate-empirical.svg, .json and .toml (a [friction.empirical] fragment).\nJSON keys: reading, k, c, rmse, r_squared, readings[].\n\nExample:\n  hotadvisor calibrate empirical ../shared/data/lab-vibration-friction.csv --reading scaled"
)]
pub struct EmpiricalArgs {
    /// Vibration lab table (CSV).
    pub data: PathBuf,
    /// Reading for the chart, the fragment and the top-level JSON keys.
    #[arg(long, value_enum, default_value = "as-printed")]
    pub reading: ReadingArg,
    /// `--json` and `--out`.
    #[command(flatten)]
    pub output: LabOutput,
}

/// Fit the Dahl pre-sliding distance δ0 (MODEL.md Section 6 law 3) by simulating each lab test.
#[derive(Debug, Args)]
#[command(
    after_help = "Each test is one contact under imposed motion vs + 2*pi*f*Ua*cos(2*pi*f*t) with normal load FN; δ0 (and with --fit-mu0 one common μ0) is fitted so the simulated cycle-mean friction matches mu_df. Without --fit-mu0 each test's μ0 is its own sliding_friction_N / normal_load_N.\nWrites reports/<data file stem>/calibrate-dahl.svg, .json and .toml (a [friction.dahl] fragment).\nJSON keys: delta0_mm, mu0, rmse, r_squared, at_search_bound, sound, not_sound_because[], tests[]. A fit at a search bound or with R² < 0 is NOT SOUND: said on the console, on the chart and in the JSON, and its fragment is commented out.\n\nExample:\n  hotadvisor calibrate dahl ../shared/data/lab-vibration-friction.csv --fit-mu0"
)]
pub struct DahlArgs {
    /// Vibration lab table (CSV).
    pub data: PathBuf,
    /// Reading of the sliding-velocity column.
    #[arg(long, value_enum, default_value = "as-printed")]
    pub reading: ReadingArg,
    /// Fit one common μ0 too [default: each test's own sliding coefficient].
    #[arg(long)]
    pub fit_mu0: bool,
    /// Time steps per excitation period of each simulated test.
    #[arg(
        long,
        default_value_t = 2000,
        value_name = "N",
        value_parser = hotadvisor::limits::DAHL_STEPS_PER_CYCLE.parser(),
        help = hotadvisor::limits::DAHL_STEPS_PER_CYCLE.help("Time steps per excitation period of each simulated test")
    )]
    pub steps_per_cycle: usize,
    /// `--json` and `--out`.
    #[command(flatten)]
    pub output: LabOutput,
}

/// Prefix a fit error with the data file it came from.
fn in_file(path: &Path) -> impl Fn(CalibrationError) -> anyhow::Error + '_ {
    move |e| match e {
        CalibrationError::Io { .. } | CalibrationError::Table(_) => anyhow!(e),
        _ => anyhow!("{}: {e}", path.display()),
    }
}

/// Runs a lab fit as a job: Ctrl-C (or SIGTERM) is caught, the fit under way finishes (each
/// is a unit of work: well under a second at the default settings), and an interrupted fit
/// writes nothing and exits 130, as `calibrate friction-factor` does.
fn fit_as_job<T>(
    targets: &common::ReportTargets,
    data: &Path,
    fit: impl FnOnce() -> Result<T, CalibrationError>,
) -> Result<T> {
    let (fit, stopped) = common::run_job(0, "fitting", |ctx| (fit(), ctx.stopped()))?;
    if stopped {
        return Err(common::Exit::interrupted_unwritten(
            "calibration",
            targets.dir(),
        ));
    }
    fit.map_err(in_file(data))
}

/// Run `calibrate dr`.
pub fn run_dr(args: DrArgs) -> Result<()> {
    let targets = lab_targets(&args.output, &args.data)?;
    let console = Console::new(&args.output.json, false);
    let points = read_sliding_lab(&args.data)?;
    let options = DrFitOptions {
        free_v_star: args.free_v_star,
        free_eps: args.free_eps,
        sign_constrained: !args.unconstrained,
        ..DrFitOptions::default()
    };
    let fit = fit_as_job(&targets, &args.data, || {
        fit_dieterich_ruina(&points, options)
    })?;
    console.line(format!(
        "Dieterich-Ruina law fitted to {} ({} points, velocities {}–{} mm/s)",
        args.data.display(),
        fit.n_points,
        fmt_range(&fit.data_points()).0,
        fmt_range(&fit.data_points()).1
    ));
    console.line(text_table(&lab_page::DR_HEADERS, &lab_page::dr_rows(&fit)));
    if fit.c_at_bound {
        console.line("note: c ended at the edge of its search range [1e-4, 1e4]: the table would pull it further (see MODEL.md Section 6: 0.3–2.1 mm/s fixes little more than a level and a log-slope)");
    }
    let page = lab_page::dr_page(&fit, &args.data)?;
    write_fit(&targets, page, &fit.scenario_fragment(), &console)
}

/// Run `calibrate empirical`.
pub fn run_empirical(args: EmpiricalArgs) -> Result<()> {
    let targets = lab_targets(&args.output, &args.data)?;
    let console = Console::new(&args.output.json, false);
    let points = read_vibration_lab(&args.data)?;
    let (printed, scaled) = fit_as_job(&targets, &args.data, || {
        Ok((
            fit_empirical(&points, EmpiricalReading::AsPrinted)?,
            fit_empirical(&points, EmpiricalReading::Scaled)?,
        ))
    })?;
    let primary = if EmpiricalReading::from(args.reading) == EmpiricalReading::Scaled {
        &scaled
    } else {
        &printed
    };
    console.line(format!(
        "Empirical law k·ξ^c fitted (least squares in ln μ) to {} ({} tests)",
        args.data.display(),
        primary.n_points
    ));
    console.line(text_table(
        &lab_page::EMPIRICAL_HEADERS,
        &lab_page::empirical_rows(&[&printed, &scaled]),
    ));
    let page = lab_page::empirical_page(primary, [&printed, &scaled], &args.data)?;
    write_fit(&targets, page, &primary.scenario_fragment(), &console)
}

/// Run `calibrate dahl`.
pub fn run_dahl(args: DahlArgs) -> Result<()> {
    let targets = lab_targets(&args.output, &args.data)?;
    let console = Console::new(&args.output.json, false);
    let points = read_vibration_lab(&args.data)?;
    let options = DahlFitOptions {
        reading: args.reading.into(),
        fit_mu0: args.fit_mu0,
        steps_per_cycle: args.steps_per_cycle,
        ..DahlFitOptions::default()
    };
    let fit = fit_as_job(&targets, &args.data, || fit_dahl(&points, options))?;
    console.line(format!(
        "Dahl law fitted to {} ({} tests, {} velocities)",
        args.data.display(),
        fit.n_points,
        lab_page::reading_name(fit.reading)
    ));
    console.line(text_table(
        &lab_page::DAHL_HEADERS,
        &lab_page::dahl_rows(&fit),
    ));
    console.line(text_table(
        &lab_page::DAHL_TEST_HEADERS,
        &lab_page::dahl_test_rows(&fit),
    ));
    if !fit.soundness.sound {
        console.line(format!(
            "δ0 is {}. The lab table cannot fix δ0: keep its range (0.05–0.2 mm, MODEL.md 10.1) or learn it from the job's own slides (hotadvisor calibrate hot)",
            fit.soundness.verdict()
        ));
    }
    let page = lab_page::dahl_page(&fit, &args.data)?;
    write_fit(&targets, page, &fit.scenario_fragment(), &console)
}

/// Write the fit's `calibrate-<law>.svg/.json/.toml` to the lab report folder (atomically),
/// print the scenario fragment, and honour `--json`.
fn write_fit(
    targets: &common::ReportTargets,
    page: Page,
    fragment: &str,
    console: &Console,
) -> Result<()> {
    console.line(format!("scenario fragment:\n{fragment}"));
    finish_outputs(targets, &page.files, console, &page.json)
}

/// (min, max) of the x values, formatted.
fn fmt_range(points: &[(f64, f64)]) -> (String, String) {
    let lo = points.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let hi = points.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    (format!("{lo}"), format!("{hi}"))
}
