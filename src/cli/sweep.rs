//! `hotadvisor sweep`: a full-factorial or listed parameter sweep, sharded and resumable,
//! one JSON-lines row per point (see `hotadvisor::sweep` and the README section "Sweeps, CI and HPC").

use super::common::{self, Console, Exit};
use crate::interrupt;
use anyhow::Result;
use clap::Args;
use hotadvisor::report::text_table;
use hotadvisor::sweep::{
    self, trend, Grid, RunLength, Shard, SweepError, SweepFile, SweepInput, SweepPlan, SweepRow,
};
use std::path::{Path, PathBuf};

/// Parameter sweep over HOT amplitude, frequency, placement and friction scheme.
#[derive(Debug, Args)]
#[command(
    after_help = "Each point is a reduced-time run (as inside the optimizer). Rows are appended in point order and flushed as they finish, so a killed sweep keeps them: run it again with --resume. Ctrl-C or SIGTERM stops cleanly (exit code 130). Results do not depend on --threads.\n\nExamples:\n  hotadvisor sweep scenarios/well-xx1.toml --grid 'amplitude=10kN:40kN:4,frequency=10:25:4,placement=100:800:8'\n  hotadvisor sweep scenarios/well-xx1.toml --grid 'placement=100:800:8,scheme=dr+dahl;coulomb' --shard 2/4 --output shard-2.jsonl\n  hotadvisor merge shard-*.jsonl --output sweep.jsonl --csv sweep.csv"
)]
pub struct SweepArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    #[command(flatten)]
    pub statics: super::overrides::StaticsFlag,
    /// Full-factorial grid spec (the `help` text, with the limits of `hotadvisor::limits`).
    #[arg(
        long,
        value_name = "SPEC",
        conflicts_with = "points",
        help = format!(
            "Full-factorial grid: comma-separated NAME=start:stop:count (inclusive, evenly spaced, count {} to {}; at most {} points in all) or NAME=a;b;c, for amplitude (N or with units, e.g. 20kN), frequency (Hz, at most {}), placement (m from the bit, or e.g. 1300ft) and scheme (coulomb, dr, dahl, dr+dahl, dr+empirical). Unset dimensions take the scenario's value [default: the scenario's setting, one point]. Order: scheme outermost, placement innermost",
            hotadvisor::limits::GRID_RANGE_VALUES.min,
            hotadvisor::limits::GRID_RANGE_VALUES.max,
            hotadvisor::limits::SWEEP_POINTS.max,
            hotadvisor::limits::FREQUENCY_HZ.max
        )
    )]
    pub grid: Option<String>,
    /// Listed sweep: a CSV file with a header and any of the columns amplitude_N,
    /// frequency_Hz, placement_m, scheme (missing columns take the scenario's value).
    #[arg(long, value_name = "FILE.csv")]
    pub points: Option<PathBuf>,
    /// Run only shard K of N (1-based): the points whose index mod N is K-1. N must divide
    /// the number of points (the error lists the divisors) [default: all points].
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// JSON-lines output [default: reports/<scenario>/sweep.jsonl, or
    /// sweep-shard-K-of-N.jsonl with --shard].
    #[arg(long, short = 'o', value_name = "FILE.jsonl")]
    pub output: Option<PathBuf>,
    /// Also write the rows as CSV, rewritten atomically from the JSON-lines file when the
    /// sweep stops [default: no CSV].
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    /// Continue the sweep in --output: check it is the same sweep (scenario hash, grid,
    /// shard, run length), drop a partial last line, skip the points it has. A missing file
    /// starts afresh.
    #[arg(long)]
    pub resume: bool,
    /// Run length per point: reduced (the optimizer's run for the scheme, MODEL.md
    /// Section 8) or full (the scenario's [dynamics] duration).
    #[arg(long, default_value = "reduced", value_name = "reduced|full")]
    pub run: String,
    /// Settle time per point in s, overriding --run; needs --averaging [default: from --run].
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub settle: Option<f64>,
    /// Averaging window per point in s (whole periods are used), overriding --run; needs
    /// --settle [default: from --run].
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub averaging: Option<f64>,
    /// Print nothing but errors [default: print progress and a summary].
    #[arg(long, short)]
    pub quiet: bool,
}

/// A sweep error as a CLI error: usage errors name the flag of the input and exit with code 2;
/// an existing sweep file names the flag that resumes it.
pub(super) fn cli_error(e: SweepError) -> anyhow::Error {
    match e {
        SweepError::Usage { input, message } => anyhow::Error::new(Exit {
            code: 2,
            message: format!("{}: {message}", flag_of(input)),
        }),
        SweepError::Exists(path) => anyhow::anyhow!(
            "{}: the file already exists: pass --resume to continue that sweep, or remove the file to start again",
            path.display()
        ),
        e => anyhow::Error::new(e),
    }
}

/// The flag that gives a sweep input.
fn flag_of(input: SweepInput) -> &'static str {
    match input {
        SweepInput::Grid => "--grid",
        SweepInput::Run => "--run",
        SweepInput::Settle => "--settle",
        SweepInput::Averaging => "--averaging",
        SweepInput::Shard => "--shard",
    }
}

/// Run `sweep`.
pub fn run(args: SweepArgs) -> Result<()> {
    let run_length =
        RunLength::from_flags(&args.run, args.settle, args.averaging).map_err(cli_error)?;
    let shard = args
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(cli_error)?;
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.statics.apply(&mut scenario)?;
    let grid = match &args.points {
        // A points file that cannot be read is bad input (exit code 2, issue 32).
        Some(path) => Grid::listed(path, &scenario).map_err(common::exit_2),
        None => Grid::factorial(args.grid.as_deref().unwrap_or(""), &scenario).map_err(cli_error),
    }?;
    let plan = SweepPlan::new(scenario, grid, shard, run_length).map_err(cli_error)?;
    let output = args.output.clone().unwrap_or_else(|| {
        let name = shard.map_or("sweep.jsonl".to_string(), |s| {
            format!("sweep-shard-{}-of-{}.jsonl", s.k, s.n)
        });
        Path::new("reports").join(&plan.scenario.name).join(name)
    });
    let mut outputs: Vec<(&str, &Path)> = vec![("--output", &output)];
    outputs.extend(args.csv.as_deref().map(|p| ("--csv", p)));
    let mut inputs = plan.scenario.input_files();
    inputs.extend(args.points.as_deref());
    let targets = common::file_targets(&inputs, &outputs)?;
    let console = Console::new(&None, args.quiet);
    if let Err(e) = interrupt::install() {
        console.warn(format!(
            "{e}; Ctrl-C will kill the sweep (rows already written are kept)"
        ));
    }
    let todo = plan.shard_points().len();
    console.line(format!(
        "Sweep {}: {} of {} points{} ({}, run {}) → {}",
        plan.scenario.name,
        todo,
        plan.grid.len(),
        shard.map_or(String::new(), |s| format!(" in shard {s}")),
        plan.grid.description,
        plan.run.describe(),
        output.display()
    ));
    let bar = common::ProgressBar::new(todo, "sweep");
    let started = std::time::Instant::now();
    let outcome = sweep::run_sweep(&plan, &output, args.resume, &bar.context());
    bar.finish();
    let outcome = outcome.map_err(cli_error)?;
    if let Some(line) = outcome.dropped_partial_line {
        console.warn(format!(
            "{}: dropped the partial last line {line} left by a killed sweep",
            output.display()
        ));
    }
    let rows: Vec<SweepRow> = {
        let mut rows: Vec<SweepRow> = SweepFile::read(&output)?
            .rows
            .into_iter()
            .map(|l| l.row)
            .collect();
        rows.sort_by_key(|r| r.index);
        rows
    };
    if let Some(csv) = &args.csv {
        let text = sweep::csv_text(&rows);
        common::commit(&targets, &[("--csv", csv.clone(), text.as_bytes())])?;
    }
    if outcome.termination.is_interrupted() {
        return Err(Exit::interrupted(format!(
            "{} of {} points written to {}; run again with --resume",
            outcome.rows_in_file(),
            todo,
            output.display()
        )));
    }
    console.line(format!(
        "{} points already present, {} computed in {}",
        outcome.already_present,
        outcome.written,
        throughput(outcome.written, started.elapsed().as_secs_f64())
    ));
    console.line(summary_table(&rows));
    Ok(())
}

/// The sweep's throughput (issue 33 item 5): `12.4 s, 3.9 runs per second on 2 threads` for
/// `runs` runs computed in `wall_s` seconds of wall time.
fn throughput(runs: usize, wall_s: f64) -> String {
    let per_s = if wall_s > 0.0 {
        runs as f64 / wall_s
    } else {
        0.0
    };
    format!(
        "{wall_s:.1} s, {per_s:.2} runs per second on {} threads",
        rayon::current_num_threads()
    )
}

/// Best and mean DR per scheme, with failed points.
pub(super) fn summary_table(rows: &[SweepRow]) -> String {
    let table: Vec<Vec<String>> = trend::scheme_summaries(rows)
        .iter()
        .map(|s| {
            vec![
                s.scheme.clone(),
                s.evaluated.to_string(),
                s.failed.to_string(),
                format!("{:.2}", 100.0 * s.best_dr),
                format!("{:.2}", 100.0 * s.mean_dr),
                format!(
                    "{:.1} kN, {:.2} Hz, {:.0} m",
                    s.best_setting[0] / 1e3,
                    s.best_setting[1],
                    s.best_setting[2]
                ),
            ]
        })
        .collect();
    text_table(
        &[
            "scheme",
            "points",
            "failed",
            "best DR %",
            "mean DR %",
            "best setting",
        ],
        &table,
    )
}
