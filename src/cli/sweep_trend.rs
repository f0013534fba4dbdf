//! `hotadvisor sweep-trend`: the DR trend across sweeps from `merge --history` files.

use super::common::{self, Console};
use anyhow::Result;
use clap::Args;
use hotadvisor::pages::trend as trend_page;
use hotadvisor::report::text_table;
use hotadvisor::sweep::trend;
use std::path::{Path, PathBuf};

/// Chart best and mean DR per scheme across sweeps, in date order.
#[derive(Debug, Args)]
#[command(
    after_help = "Draws the entries of the newest entry's scenario and grid (others are counted in a note).\n\nExample:\n  hotadvisor sweep-trend reports/nightly/history.jsonl --output reports/nightly/trend.svg"
)]
pub struct SweepTrendArgs {
    /// History files written by `hotadvisor merge --history`.
    #[arg(required = true, value_name = "FILE")]
    pub history: Vec<PathBuf>,
    /// Chart file [default: trend.svg next to the first history file].
    #[arg(long, short = 'o', value_name = "FILE.svg")]
    pub output: Option<PathBuf>,
    /// Print nothing but errors and warnings.
    #[arg(long, short)]
    pub quiet: bool,
}

/// Run `sweep-trend`.
pub fn run(args: SweepTrendArgs) -> Result<()> {
    let console = Console::new(&None, args.quiet);
    let output = args
        .output
        .clone()
        .unwrap_or_else(|| args.history[0].with_file_name("trend.svg"));
    let inputs: Vec<&Path> = args.history.iter().map(PathBuf::as_path).collect();
    let targets = common::file_targets(&inputs, &[("--output", &output)])?;
    let mut entries = Vec::new();
    for path in &args.history {
        entries.extend(trend::read_history(path)?);
    }
    if entries.is_empty() {
        anyhow::bail!(
            "{}: no history entries yet (append one with `hotadvisor merge --history`)",
            args.history[0].display()
        );
    }
    let (chart, note) = trend_page::trend_chart(&entries);
    if let Some(note) = note {
        console.warn(note);
    }
    let svg = chart.to_svg()?;
    common::commit(&targets, &[("--output", output.clone(), svg.as_bytes())])?;
    console.line(text_table(
        &trend_page::HISTORY_HEADERS,
        &trend_page::history_rows(&entries),
    ));
    console.line(format!("trend chart: {}", output.display()));
    Ok(())
}
