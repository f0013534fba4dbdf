//! The plan's verification (MODEL.md Section 13): the best distinct candidates of the search
//! run at every depth, each kept when it is feasible at all of them, with its per-depth
//! results, binding constraint, slide limit with the HOT and pressure budget; ranked by the
//! plan's objective.

use super::error::PlanError;
use super::objective::over_depths;
use super::roadmap::RoadmapRow;
use super::runs::parallel_runs;
use super::section_plan::{DepthResult, PlanOptions, PlanRecommendation};
use super::slide_limit::{slide_limit_md, sliding_hook_load_with_hot_n};
use crate::analysis::hydraulics::at_placement;
use crate::dynamics::RunSpec;
use crate::job::JobContext;
use crate::optimize::{best_distinct, binding, Candidate, HotProblem};
use crate::scenario::{PlanObjective, Scenario};
use crate::solve::{SearchLog, Trial};
use std::sync::atomic::AtomicUsize;

/// What every depth's verification needs: the depths, their scenarios and problems, the
/// roadmap, `H_min` and the run.
pub(super) struct Depths<'a> {
    /// Bit depths (m MD).
    pub depths_m: &'a [f64],
    /// The scenario at each depth.
    pub cases: &'a [Scenario],
    /// The HOT problem at each depth.
    pub problems: &'a [HotProblem<'a>],
    /// The roadmap at each depth.
    pub roadmap: &'a [RoadmapRow],
    /// `H_min` (N).
    pub h_min_n: f64,
    /// The reduced run.
    pub spec: RunSpec,
}

/// The best distinct trials feasible on the search's subset, by their subset score: twice
/// as many as the recommendations asked for (each trial's output holds its candidate at
/// every depth of the subset, tool 1's first).
pub(super) fn select(
    log: &SearchLog<Vec<Candidate>>,
    recommendations: usize,
    element_length_m: f64,
) -> Vec<&Trial<Vec<Candidate>>> {
    let pool = log
        .trials
        .iter()
        .filter(|t| t.feasible)
        .map(|t| (t.score, t))
        .collect();
    best_distinct(
        pool,
        |t| &t.output[0].setting,
        2 * recommendations.max(1),
        element_length_m,
    )
}

/// The search's own run of `trial` at depth `d`, when `reuse` holds the search's depths
/// (the fast search) and the run there had the very setting and flow the verification
/// would run (same inputs, same result: the run is not made again).
fn search_run<'t>(
    trial: &'t Trial<Vec<Candidate>>,
    reuse: Option<&[usize]>,
    d: usize,
) -> Option<&'t Candidate> {
    let k = reuse?.iter().position(|&s| s == d)?;
    let (run, first) = (trial.output.get(k)?, &trial.output[0]);
    (run.setting == first.setting && run.flow == first.flow).then_some(run)
}

/// Each selected trial's candidate run at every depth (the full search recomputes the
/// subset's runs; with `reuse`, the search's depths, the fast one takes them from the
/// search); the feasible ones as recommendations, ranked by the objective, the first
/// `options.recommendations` kept.
///
/// The fast search with the worst-case objective verifies the best `options.recommendations`
/// trials first, then only those of the rest that can still rank: a trial whose lowest DR
/// at the search's depths is not above the last kept recommendation's worst case cannot
/// (its worst case over every depth is at most that DR, and the sort keeps the earlier of
/// equal values), so it is not run. The recommendations are the same as verifying all.
pub(super) fn verify(
    at: &Depths,
    selected: &[&Trial<Vec<Candidate>>],
    reuse: Option<&[usize]>,
    options: PlanOptions,
    ctx: &JobContext,
    runs: &AtomicUsize,
) -> Result<Vec<PlanRecommendation>, PlanError> {
    let keep = options.recommendations.max(1);
    let objective = options.objective;
    let bounded = reuse.is_some() && objective == PlanObjective::Worst;
    let first = if bounded {
        keep.min(selected.len())
    } else {
        selected.len()
    };
    let mut recommendations = verified(at, &selected[..first], reuse, ctx, runs)?;
    if first < selected.len() {
        let mut values: Vec<f64> = recommendations
            .iter()
            .map(|r| r.worst_drag_reduction)
            .collect();
        values.sort_by(|a, b| b.total_cmp(a));
        let last_kept = values.get(keep - 1).copied();
        let can_rank = |t: &&&Trial<Vec<Candidate>>| match (last_kept, reuse) {
            (Some(value), Some(depths)) => search_bound(t, depths) > value,
            _ => true,
        };
        let rest: Vec<&Trial<Vec<Candidate>>> =
            selected[first..].iter().filter(can_rank).copied().collect();
        recommendations.extend(verified(at, &rest, reuse, ctx, runs)?);
    }
    recommendations.sort_by(|a, b| {
        b.objective_value(objective)
            .total_cmp(&a.objective_value(objective))
    });
    recommendations.truncate(keep);
    for (i, rec) in recommendations.iter_mut().enumerate() {
        rec.rank = i + 1;
    }
    Ok(recommendations)
}

/// The lowest DR of `trial`'s own runs at the search's `depths` (those [`search_run`] takes):
/// its worst case over every depth is at most this; +∞ when none is the trial's setting.
fn search_bound(trial: &Trial<Vec<Candidate>>, depths: &[usize]) -> f64 {
    (depths.iter())
        .filter_map(|&d| search_run(trial, Some(depths), d))
        .map(|run| run.metrics.drag_reduction)
        .fold(f64::INFINITY, f64::min)
}

/// The feasible recommendations (unranked) among `selected`, each run at every depth (the
/// search's runs taken where `reuse` allows), in `selected`'s order.
fn verified(
    at: &Depths,
    selected: &[&Trial<Vec<Candidate>>],
    reuse: Option<&[usize]>,
    ctx: &JobContext,
    runs: &AtomicUsize,
) -> Result<Vec<PlanRecommendation>, PlanError> {
    let n = at.depths_m.len();
    let pairs: Vec<(usize, usize)> = (0..selected.len())
        .flat_map(|r| (0..n).map(move |d| (r, d)))
        .collect();
    let mut slots: Vec<Option<Candidate>> = pairs
        .iter()
        .map(|&(r, d)| search_run(selected[r], reuse, d).cloned())
        .collect();
    let missing: Vec<(usize, usize)> = pairs
        .iter()
        .zip(&slots)
        .filter(|(_, slot)| slot.is_none())
        .map(|(&pair, _)| pair)
        .collect();
    let fresh: Vec<Candidate> = parallel_runs(&missing, "verifying", ctx, (runs, 1), |&(r, d)| {
        at.problems[d].re_evaluate(&selected[r].output[0], &at.spec)
    });
    let empty = slots.iter_mut().filter(|slot| slot.is_none());
    for (slot, run) in empty.zip(fresh) {
        *slot = Some(run);
    }
    let verified: Vec<Candidate> = slots.into_iter().flatten().collect();
    let mut recommendations = Vec::new();
    for per_candidate in verified.chunks(n) {
        let per_depth = depth_results(at, per_candidate);
        if per_depth.iter().all(|p| p.feasible) {
            recommendations.push(recommendation(at, &per_candidate[0], per_depth)?);
        }
    }
    Ok(recommendations)
}

/// One candidate's result at every depth (`verified[d]` at depth `d`).
fn depth_results(at: &Depths, verified: &[Candidate]) -> Vec<DepthResult> {
    verified
        .iter()
        .zip(at.roadmap)
        .zip(at.depths_m)
        .map(|((c, row), &bit_md_m)| {
            let hook = sliding_hook_load_with_hot_n(
                row.loads.sliding_n,
                &c.metrics,
                c.wob_gain_n,
                at.spec.bit,
            );
            DepthResult {
                bit_md_m,
                drag_reduction: c.metrics.drag_reduction,
                drag_reduction_band: None,
                propagation_m: c.metrics.propagation_m,
                hook_load_with_hot_n: hook,
                wob_fluctuation_ratio: c.metrics.wob_fluctuation_ratio,
                resonance_margin: c.resonance.margin,
                slide_margin_without_hot_n: row.loads.sliding_n - at.h_min_n,
                slide_margin_with_hot_n: hook - at.h_min_n,
                feasible: c.feasible,
                phases: c.phases.clone(),
                rejections: c.rejections.clone(),
                constraints: c.constraints.clone(),
            }
        })
        .collect()
}

/// The recommendation of a candidate feasible at every depth (`first` its run at the first
/// depth, which carries its setting and flow).
fn recommendation(
    at: &Depths,
    first: &Candidate,
    per_depth: Vec<DepthResult>,
) -> Result<PlanRecommendation, PlanError> {
    let constraints = per_depth
        .iter()
        .flat_map(|p| p.constraints.iter().map(move |c| (p.bit_md_m, *c)));
    let (binding_md_m, binding) = match binding(constraints) {
        Some((md, c)) => (md, Some(c)),
        None => (per_depth[0].bit_md_m, None),
    };
    let margin_with: Vec<f64> = per_depth
        .iter()
        .zip(at.roadmap)
        .map(|(p, row)| row.limit_indicator_n(p.slide_margin_with_hot_n))
        .collect();
    let hydraulics = match &first.flow {
        Some(f) => at
            .cases
            .iter()
            .map(|case| {
                at_placement(
                    case,
                    &first.setting.placements_m(),
                    f.flow_rate_m3_s,
                    &f.tool,
                )
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(PlanError::RecommendedFlow)?,
        None => Vec::new(),
    };
    let dr = || per_depth.iter().map(|p| p.drag_reduction);
    let at_td = &per_depth[per_depth.len() - 1];
    let tool_checks_at_td = at.cases.last().and_then(|td| {
        crate::analysis::tool_checks(td, &at.spec, &first.setting, hydraulics.last())
    });
    Ok(PlanRecommendation {
        rank: 0,
        setting: first.setting,
        flow: first.flow.clone(),
        hydraulics,
        worst_drag_reduction: over_depths(PlanObjective::Worst, dr()),
        mean_drag_reduction: over_depths(PlanObjective::Mean, dr()),
        worst_drag_reduction_band: None,
        sensitivity: Vec::new(),
        binding_md_m,
        binding,
        slide_limit_md_with_hot: slide_limit_md(at.depths_m, &margin_with),
        margin_gained_at_td_n: at_td.slide_margin_with_hot_n - at_td.slide_margin_without_hot_n,
        versus_single: None,
        per_depth,
        tool_checks_at_td,
    })
}
