//! The plan's placement search (MODEL.md Section 13): over a coarse subset of the bit depths
//! (both ends and evenly between), each evaluation a reduced run at every depth of the subset,
//! scored by the worst (or mean) penalised per-depth score.

use super::objective::over_depths;
use super::section_plan::PlanOptions;
use crate::job::JobContext;
use crate::optimize::{Candidate, HotProblem};
use crate::scenario::PlanObjective;
use crate::solve::{search, Objective, SearchLog, SearchSettings};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The search's objective: every depth of the subset per evaluation.
struct SectionObjective<'a> {
    problems: Vec<&'a HotProblem<'a>>,
    objective: PlanObjective,
    runs: &'a AtomicUsize,
}

impl Objective for SectionObjective<'_> {
    type Output = Vec<Candidate>;

    fn dims(&self) -> usize {
        self.problems[0].dims()
    }

    fn snap(&self, x: &[f64]) -> Vec<f64> {
        self.problems[0].snap(x)
    }

    fn evaluate(&self, snapped: &[f64]) -> (Vec<Candidate>, f64, bool) {
        let results: Vec<(Candidate, f64, bool)> =
            self.problems.iter().map(|p| p.evaluate(snapped)).collect();
        self.runs.fetch_add(results.len(), Ordering::Relaxed);
        let score = over_depths(self.objective, results.iter().map(|r| r.1));
        let feasible = results.iter().all(|r| r.2);
        (results.into_iter().map(|r| r.0).collect(), score, feasible)
    }
}

/// `count` indices spread evenly over `0..n`, both ends included.
pub(super) fn spread(n: usize, count: usize) -> Vec<usize> {
    let count = count.clamp(2, n);
    let mut out: Vec<usize> = (0..count)
        .map(|i| ((n - 1) as f64 * i as f64 / (count - 1) as f64).round() as usize)
        .collect();
    out.dedup();
    out
}

/// The search on the problems at `subset` (indices into `problems`): `options.budget`
/// evaluations (at least 8), three tenths space-filling start and two refinements, seeded by
/// `seed`; `options.start_from` evaluated first where given (a warm start, else a cold one).
/// Each evaluation's runs are added to `runs`.
pub(super) fn search_subset(
    problems: &[HotProblem],
    subset: &[usize],
    options: PlanOptions,
    seed: u64,
    ctx: &JobContext,
    runs: &AtomicUsize,
) -> SearchLog<Vec<Candidate>> {
    let objective = SectionObjective {
        problems: subset.iter().map(|&i| &problems[i]).collect(),
        objective: options.objective,
        runs,
    };
    let budget = options.budget.max(8);
    let initial = (budget * 3 / 10).max(6);
    let settings = SearchSettings {
        seed,
        initial_points: initial,
        refinements: 2,
        refinement_iterations: ((budget - initial) / 2 / 2).max(2) as u64,
        simplex_size: 0.12,
    };
    let warm: Vec<Vec<f64>> = (options.start_from.iter())
        .map(|start| problems[subset[0]].point_of(start))
        .collect();
    search(&objective, settings, &warm, ctx.stop_flag(), &|done| {
        ctx.report("searching", done, budget)
    })
}
