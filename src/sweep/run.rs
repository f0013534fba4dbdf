//! Running a sweep: evaluate a shard's points on the rayon pool and append their rows to the
//! output in point order.
//!
//! Workers take points in order from a shared counter and a stop flag is polled before each
//! new point, so the finished points are always a prefix of the outstanding list (in-flight
//! points finish). The main thread buffers finished rows and writes the longest finished
//! prefix, one complete line per `write`, fsyncing at least every two seconds. The file
//! content is therefore the same for any thread count, and an interrupted sweep resumed with
//! `resume = true` ends byte-identical to an uninterrupted one.

use super::header::FORMAT_VERSION;
use super::{
    Grid, RunLength, Shard, SweepError, SweepFile, SweepHeader, SweepInput, SweepPoint, SweepRow,
};
use crate::analysis::evaluate;
use crate::dynamics::{FrictionScheme, RunSpec};
use crate::job::{JobContext, Termination};
use crate::scenario::Scenario;
use std::collections::{BTreeMap, HashSet};
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// A sweep ready to run: the scenario per scheme, the grid, the shard and the run length.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    /// The scenario as loaded.
    pub scenario: Scenario,
    /// All points of the sweep.
    pub grid: Grid,
    /// This run's share, if sharded.
    pub shard: Option<Shard>,
    /// Run length of each point.
    pub run: RunLength,
    cases: Vec<(FrictionScheme, Scenario, RunSpec)>,
}

/// What a call of [`run_sweep`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOutcome {
    /// Points of this shard.
    pub shard_points: usize,
    /// Rows already in the file before this run (resume).
    pub already_present: usize,
    /// Rows written by this run.
    pub written: usize,
    /// Whether every point of the shard is in the file, or the stop flag ended the run early.
    pub termination: Termination,
    /// Line number of a partial last line dropped on resume.
    pub dropped_partial_line: Option<usize>,
}

impl SweepOutcome {
    /// Rows in the file now.
    pub fn rows_in_file(&self) -> usize {
        self.already_present + self.written
    }
}

impl SweepPlan {
    /// Check the shard against the grid and prepare one scenario and run spec per scheme
    /// (the scheme changes the static state and the reduced run length).
    pub fn new(
        scenario: Scenario,
        grid: Grid,
        shard: Option<Shard>,
        run: RunLength,
    ) -> Result<SweepPlan, SweepError> {
        if grid.is_empty() {
            return Err(SweepError::usage(
                SweepInput::Grid,
                "the grid has no points",
            ));
        }
        if let Some(s) = &shard {
            s.check_divides(grid.len())?;
        }
        let mut cases = Vec::new();
        for p in &grid.points {
            if cases.iter().any(|(s, _, _)| *s == p.scheme) {
                continue;
            }
            let mut sc = scenario.clone();
            sc.friction.scheme = p.scheme;
            let reduced = RunSpec::reduced(&sc);
            let spec = match run {
                RunLength::Reduced => reduced,
                RunLength::Full => RunSpec {
                    record_series: false,
                    ..RunSpec::full(&sc)
                },
                RunLength::Custom {
                    settle_s,
                    averaging_s,
                } => RunSpec {
                    duration_s: settle_s + averaging_s,
                    averaging_s,
                    ..reduced
                },
            };
            cases.push((p.scheme, sc, spec));
        }
        Ok(SweepPlan {
            scenario,
            grid,
            shard,
            run,
            cases,
        })
    }

    /// The header line this plan writes.
    pub fn header(&self) -> SweepHeader {
        SweepHeader {
            hotadvisor_sweep: FORMAT_VERSION,
            tool_version: env!("CARGO_PKG_VERSION").to_string(),
            scenario: self.scenario.name.clone(),
            scenario_sha256: self.scenario.sha256.clone(),
            grid: self.grid.description.clone(),
            grid_id: self.grid.id.clone(),
            points: self.grid.len(),
            shard: self.shard.map(|s| s.to_string()),
            run: self.run.describe(),
        }
    }

    /// The points of this plan's shard, in order.
    pub fn shard_points(&self) -> Vec<&SweepPoint> {
        self.grid
            .points
            .iter()
            .filter(|p| self.shard.is_none_or(|s| s.contains(p.index)))
            .collect()
    }

    /// Evaluate one point (a failed run, or a panic, gives a row with the error).
    pub fn evaluate(&self, point: &SweepPoint) -> SweepRow {
        let Some((_, scenario, spec)) = self.cases.iter().find(|(s, _, _)| *s == point.scheme)
        else {
            return SweepRow::new(
                point,
                Err(format!("scheme {} is not part of this plan", point.scheme)),
            );
        };
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            evaluate(scenario, point.setting, spec)
        }))
        .map_err(|_| "internal error: the run panicked (please report it)".to_string())
        .and_then(|r| r.map_err(|e| e.to_string()));
        SweepRow::new(point, outcome)
    }
}

/// Run `plan`'s shard into the JSON-lines file `path`.
///
/// Without `resume` the file must not exist. With `resume`, an existing file must have been
/// written by the same sweep (scenario hash, grid, shard, run length, version) and its rows
/// are kept; a partial last line is cut off first; a missing file starts afresh. `ctx`'s stop
/// flag is polled before each new point and after each row written: once it is set no further
/// row is written, and points already running are dropped (a resume runs them again). `ctx` is
/// told after each row is written (stage "sweep", rows written of the points to run). The
/// rows themselves are the file's: whoever wants them reads it ([`super::SweepFile`]).
pub fn run_sweep(
    plan: &SweepPlan,
    path: &Path,
    resume: bool,
    ctx: &JobContext,
) -> Result<SweepOutcome, SweepError> {
    let (mut file, done, dropped_partial_line) = open_output(plan, path, resume)?;
    let todo: Vec<&SweepPoint> = plan
        .shard_points()
        .into_iter()
        .filter(|p| !done.contains(&p.index))
        .collect();
    let mut outcome = SweepOutcome {
        shard_points: plan.shard_points().len(),
        already_present: done.len(),
        written: 0,
        termination: Termination::Completed,
        dropped_partial_line,
    };
    let next = AtomicUsize::new(0);
    let abort = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<(usize, SweepRow)>();
    let mut failure = None;
    std::thread::scope(|scope| {
        let (todo, next, abort) = (&todo, &next, &abort);
        scope.spawn(move || {
            rayon::broadcast(|_| loop {
                if ctx.stopped() || abort.load(Ordering::SeqCst) {
                    break;
                }
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some(point) = todo.get(i) else { break };
                if tx.send((i, plan.evaluate(point))).is_err() {
                    break;
                }
            });
            drop(tx);
        });
        let mut pending = BTreeMap::new();
        let mut last_sync = Instant::now();
        for (i, row) in rx.iter() {
            pending.insert(i, row);
            while let Some(row) = pending.remove(&outcome.written) {
                let mut line = row.to_line();
                line.push('\n');
                let result = file.write_all(line.as_bytes()).and_then(|_| {
                    if last_sync.elapsed() > Duration::from_secs(2) {
                        last_sync = Instant::now();
                        file.sync_data()
                    } else {
                        Ok(())
                    }
                });
                if let Err(e) = result {
                    failure = Some(SweepError::io("append to", path, e));
                    abort.store(true, Ordering::SeqCst);
                    break;
                }
                outcome.written += 1;
                ctx.report("sweep", outcome.written, todo.len());
                if ctx.stopped() {
                    break;
                }
            }
            // A stop writes nothing more: rows finished out of order or still running are
            // dropped (resume runs them again), so a stop after n rows leaves exactly n.
            if failure.is_some() || ctx.stopped() {
                break;
            }
        }
        drop(rx);
    });
    if let Some(e) = failure {
        return Err(e);
    }
    file.sync_data()
        .map_err(|e| SweepError::io("sync", path, e))?;
    outcome.termination = Termination::from_stopped(outcome.written < todo.len());
    Ok(outcome)
}

/// Open the output for appending: a new file with the header, or (resume) the existing file
/// checked against the plan and cut after its last complete line. Returns the indices done.
fn open_output(
    plan: &SweepPlan,
    path: &Path,
    resume: bool,
) -> Result<(File, HashSet<usize>, Option<usize>), SweepError> {
    let header = plan.header();
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| SweepError::io("create the directory for", path, e))?;
    }
    let exists = path.exists();
    if exists && !resume {
        return Err(SweepError::Exists(path.to_path_buf()));
    }
    let mut done = HashSet::new();
    let mut dropped = None;
    let mut keep = 0;
    if exists {
        let old = SweepFile::read(path)?;
        dropped = old.dropped_partial_line;
        if let Some(h) = &old.header {
            if let Some(diff) = header.difference(h, false) {
                return Err(SweepError::file(path, Some(1), format!("cannot resume: the file is from a different sweep ({diff}, this sweep first, the file second)")));
            }
            keep = old.complete_len;
            for l in &old.rows {
                let not_ours = |why: String| {
                    SweepError::file(path, Some(l.line), format!("cannot resume: {why}"))
                };
                plan.grid.check_row(&l.row).map_err(not_ours)?;
                if let Some(s) = plan.shard.filter(|s| !s.contains(l.row.index)) {
                    return Err(not_ours(format!(
                        "point {} (id {}) does not belong to shard {s}",
                        l.row.index, l.row.point_id
                    )));
                }
                if !done.insert(l.row.index) {
                    return Err(SweepError::file(
                        path,
                        Some(l.line),
                        format!("point {} appears twice", l.row.index),
                    ));
                }
            }
        }
    }
    let mut file = OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| SweepError::io("open", path, e))?;
    if exists {
        file.set_len(keep)
            .map_err(|e| SweepError::io("cut the partial last line of", path, e))?;
    }
    if keep == 0 {
        let line = serde_json::to_string(&header).unwrap_or_default() + "\n";
        file.write_all(line.as_bytes())
            .map_err(|e| SweepError::io("write the header of", path, e))?;
    }
    Ok((file, done, dropped))
}
