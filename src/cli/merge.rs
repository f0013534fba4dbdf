//! `hotadvisor merge`: join sweep shard outputs into one sweep in point order, reporting
//! missing and duplicate points; optionally append its summary to a trend history.

use super::common::{self, Console, Exit};
use super::sweep::summary_table;
use anyhow::Result;
use clap::Args;
use hotadvisor::sweep::{self, index_ranges, trend};
use std::path::{Path, PathBuf};

/// Join sweep shards (or any sweep files of the same sweep) into one file.
#[derive(Debug, Args)]
#[command(
    after_help = "Inputs must come from the same sweep: same scenario hash, grid, run length and hotadvisor version (the error names the first file that differs). Rows are written in point order; duplicate rows with identical results are dropped with a note, conflicting ones are an error; every row must be the point of the grid its header claims. Missing points are an error unless --allow-missing. --output, --csv and --history are written all or none: nothing is written on error.\n\nExample:\n  hotadvisor merge reports/well-xx1/sweep-shard-*-of-4.jsonl --output sweep.jsonl --csv sweep.csv --history nightly/history.jsonl"
)]
pub struct MergeArgs {
    /// Sweep files (JSON lines) to join, e.g. every shard's output.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Merged JSON-lines output (written atomically; may be one of the inputs).
    #[arg(long, short = 'o', value_name = "FILE.jsonl")]
    pub output: PathBuf,
    /// Also write the merged rows as CSV (atomically) [default: no CSV].
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    /// Write the merge even when points are missing (a warning lists them).
    #[arg(long)]
    pub allow_missing: bool,
    /// Append the merged sweep's summary (best and mean DR per scheme) to this history
    /// file, for `hotadvisor sweep-trend` [default: no history].
    #[arg(long, value_name = "FILE.jsonl")]
    pub history: Option<PathBuf>,
    /// Date of the history entry, YYYY-MM-DD [default: today, UTC].
    #[arg(long, value_name = "DATE", requires = "history")]
    pub date: Option<String>,
    /// Label of the history entry, e.g. the commit hash [default: none].
    #[arg(long, value_name = "TEXT", requires = "history")]
    pub label: Option<String>,
    /// Print nothing but errors and warnings.
    #[arg(long, short)]
    pub quiet: bool,
}

/// Run `merge`.
pub fn run(args: MergeArgs) -> Result<()> {
    let date = match &args.date {
        Some(d) if hotadvisor::time::days_of(d).is_none() => {
            return Err(Exit {
                code: 2,
                message: format!("--date: expected YYYY-MM-DD, found `{d}`"),
            }
            .into());
        }
        Some(d) => d.clone(),
        None => hotadvisor::time::today_utc(),
    };
    let console = Console::new(&None, args.quiet);
    let mut outputs: Vec<(&str, &Path)> = vec![("--output", &args.output)];
    outputs.extend(args.csv.as_deref().map(|p| ("--csv", p)));
    outputs.extend(args.history.as_deref().map(|p| ("--history", p)));
    let inputs: Vec<&Path> = args.files.iter().map(PathBuf::as_path).collect();
    let targets = common::file_targets(&inputs, &outputs)?;
    let merged = sweep::merge(&args.files)?;
    for note in &merged.notes {
        console.warn(note);
    }
    let total = merged.header.points;
    if !merged.missing.is_empty() {
        let what = format!(
            "{} of {} points are missing: {}",
            merged.missing.len(),
            total,
            index_ranges(&merged.missing)
        );
        if !args.allow_missing {
            anyhow::bail!(
                "{what}; run the shards that hold them (with --resume), or pass --allow-missing"
            );
        }
        console.warn(what);
    }
    // Every output is prepared first and written all or none (one temp file each, renamed
    // only when all are written).
    let csv_text = args.csv.as_ref().map(|_| sweep::csv_text(&merged.rows));
    let history_text = match &args.history {
        Some(history) => {
            let entry = trend::summarise(&merged.header, &merged.rows, &date, args.label.clone());
            Some(trend::history_with(history, &entry)?)
        }
        None => None,
    };
    let merged_text = merged.text();
    let mut files = vec![("--output", args.output.clone(), merged_text.as_bytes())];
    if let (Some(path), Some(text)) = (&args.csv, &csv_text) {
        files.push(("--csv", path.clone(), text.as_bytes()));
    }
    if let (Some(path), Some(text)) = (&args.history, &history_text) {
        files.push(("--history", path.clone(), text.as_bytes()));
    }
    common::commit(&targets, &files)?;
    console.line(format!(
        "Merged {} file(s): {} of {} points of {} ({}) → {}",
        args.files.len(),
        merged.rows.len(),
        total,
        merged.header.scenario,
        merged.header.grid,
        args.output.display()
    ));
    console.line(summary_table(&merged.rows));
    Ok(())
}
