//! The plan's parallel stages: jobs run in parallel with progress by stage, and the count of
//! dynamic runs the plan made.

use crate::job::JobContext;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Run `job` on every item of `jobs` in parallel (results in the jobs' order), reporting
/// `stage` progress and counting `runs_per_job` dynamic runs for each.
pub(super) fn parallel_runs<J: Sync, T: Send>(
    jobs: &[J],
    stage: &str,
    ctx: &JobContext,
    (runs, runs_per_job): (&AtomicUsize, usize),
    job: impl Fn(&J) -> T + Sync,
) -> Vec<T> {
    let done = AtomicUsize::new(0);
    let out = jobs
        .par_iter()
        .map(|j| {
            let result = job(j);
            ctx.report(stage, done.fetch_add(1, Ordering::Relaxed) + 1, jobs.len());
            result
        })
        .collect();
    runs.fetch_add(jobs.len() * runs_per_job, Ordering::Relaxed);
    out
}
