//! The whole optimization job behind `hotadvisor optimize`: search, rank, re-evaluate the
//! top recommendations over the model's unknowns, and gather what the report shows.

use super::band::{Band, UncertaintyRange};
use super::candidate::Candidate;
use super::distinct::best_distinct;
use super::dr_map::DrMap;
use super::extras::{report_extras, Sensitivity};
use super::problem::HotProblem;
use super::slide_margin::h_min_at_bit_n;
use super::{OptimizeError, Rejection, RejectionKind};
use crate::dynamics::{RunSpec, SimulationResult};
use crate::job::{JobContext, Termination};
use crate::scenario::Scenario;
use crate::solve::{search, SearchLog, SearchSettings};
use rayon::prelude::*;
use serde::Serialize;
use std::time::Instant;

/// Options of one optimization.
#[derive(Debug, Clone, Copy)]
pub struct OptimizeOptions {
    /// Evaluation budget of the search (start + refinements).
    pub budget: usize,
    /// Rank by the worst case over the model's unknowns instead of the nominal DR.
    pub robust: bool,
    /// Compute the report's DR map, DR-vs-frequency sweep and best-run series.
    pub report_extras: bool,
    /// The fast search (the band on the first recommendation only, unless `robust`) or the
    /// full one (the band on `optimize.uncertainty.recommendations` of them).
    pub search: super::SearchMode,
}

/// One ranked recommendation.
#[derive(Debug, Clone, Serialize)]
pub struct Recommendation {
    /// Rank, 1 = best.
    pub rank: usize,
    /// The evaluated candidate.
    pub candidate: Candidate,
    /// DR range over the model's unknowns.
    pub uncertainty: Option<UncertaintyRange>,
    /// With several tools: against the best single tool at the same flow (MODEL.md 15).
    pub versus_single: Option<super::versus_single::VersusSingle>,
    /// Every tool checked: buckled interval, resonance, pressure drop; `None` when the
    /// placement's string could not be meshed.
    #[serde(skip)]
    pub tool_checks: Option<crate::analysis::ToolChecks>,
    /// The pressure budget at the recommended flow, tool and placement (flow search only).
    #[serde(skip)]
    pub hydraulics: Option<crate::analysis::HydraulicsAnalysis>,
}

/// Everything the optimizer found.
#[derive(Debug, Clone, Serialize)]
pub struct OptimizeResult {
    /// Ranked feasible recommendations, best first.
    pub recommendations: Vec<Recommendation>,
    /// Every evaluated candidate in evaluation order.
    pub candidates: Vec<Candidate>,
    /// Rejection kinds with counts, in order of first appearance.
    pub rejections: Vec<(RejectionKind, usize)>,
    /// Search evaluations.
    pub evaluations: usize,
    /// All evaluations including re-evaluations and report extras.
    pub total_evaluations: usize,
    /// Best feasible DR after each search evaluation.
    pub convergence: Vec<f64>,
    /// The reduced run every evaluation used.
    pub spec: RunSpec,
    /// The unknowns of MODEL.md 10.1 with their ranges and sources (the band's inputs).
    pub unknowns: Vec<super::UnknownRange>,
    /// Amplitude and frequency fixed by the tool curve, if any.
    pub tool_curve_setting: Option<(f64, f64)>,
    /// What the search varied ([`super::SearchBox::label`]).
    pub search_box: &'static str,
    /// Sensitivity of DR around the best point.
    pub sensitivity: Vec<Sensitivity>,
    /// DR map over the whole search box at the best frequency, the best a grid node.
    pub dr_map: Option<DrMap>,
    /// Finer DR map around the best point, at the best frequency.
    pub dr_map_near_best: Option<DrMap>,
    /// DR against frequency at the best amplitude and placement: (Hz, DR, feasible).
    pub dr_vs_frequency: Vec<(f64, f64, bool)>,
    /// Axial modes at the best placement: (Hz, coupling to the bit through the HOT).
    pub modes_at_best: Vec<(f64, f64)>,
    /// The best candidate's run with series and profile.
    #[serde(skip)]
    pub best_run: Option<SimulationResult>,
    /// With several tools: the phase set, the objective, what is left out and the
    /// diagnostic (MODEL.md Section 15).
    pub several: Option<super::versus_single::SeveralTools>,
    /// Whether it ran to the end or the stop flag ended it (the best so far).
    #[serde(rename = "interrupted")]
    pub termination: Termination,
    /// Inputs the search left out, each named with why (catalogue tools whose operating
    /// window is empty; issue 32): printed, listed on the page and `notes[]` in the JSON.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    /// The search it ran, `fast` or `full`.
    pub search: super::SearchMode,
    /// Wall time (s).
    pub wall_s: f64,
}

fn tally(candidates: &[Candidate]) -> Vec<(RejectionKind, usize)> {
    let mut counts: Vec<(RejectionKind, usize)> = Vec::new();
    for c in candidates.iter().filter(|c| !c.feasible) {
        for kind in c.rejections.iter().map(Rejection::kind) {
            match counts.iter_mut().find(|(k, _)| *k == kind) {
                Some(entry) => entry.1 += 1,
                None => counts.push((kind, 1)),
            }
        }
    }
    counts
}

/// Recommendations compared against the best single tool (each costs a placement sweep).
const VERSUS_SINGLE_COUNT: usize = 3;

/// A several-tools candidate against the best single tool at its flow and setting.
fn versus_single(
    scenario: &Scenario,
    spec: &RunSpec,
    candidate: &Candidate,
) -> Option<super::versus_single::VersusSingle> {
    let single = scenario.with_tool_count(1).ok()?;
    let best = super::versus_single::best_single(&single, spec, &candidate.setting)?;
    Some(super::versus_single::VersusSingle {
        placement_m: best.setting.placement_m,
        drag_reduction_single: best.metrics.drag_reduction,
        drag_reduction: candidate.metrics.drag_reduction,
        slide_limit_md_single: None,
        slide_limit_md: None,
        slide_margin_at_td_single_n: None,
        slide_margin_at_td_n: None,
        extra_pressure_drop_pa: super::versus_single::extra_pressure_drop_pa(
            scenario,
            &candidate.setting,
            candidate.flow.as_ref(),
        ),
    })
}

/// Run the optimization. `ctx` reports the search evaluations (stage "optimizing", of the
/// budget) and its stop flag ends the search early: the best so far is ranked and returned,
/// `Termination::Interrupted`, without the later re-evaluations.
pub fn optimize(
    scenario: &Scenario,
    options: OptimizeOptions,
    ctx: &JobContext,
) -> Result<OptimizeResult, OptimizeError> {
    let start = Instant::now();
    let spec = RunSpec::reduced(scenario);
    let problem = HotProblem::new(scenario, spec)?;
    let log = run_search(&problem, scenario.optimize.seed, options.budget, ctx);
    let convergence = log.convergence();
    let candidates: Vec<Candidate> = log.trials.into_iter().map(|t| t.output).collect();
    let evaluations = candidates.len();
    // Distinct feasible candidates, best nominal DR first.
    let pool = match options.robust {
        true => 2 * scenario.optimize.top,
        false => scenario.optimize.top,
    };
    let feasible = candidates.iter().filter(|c| c.feasible);
    let distinct = best_distinct(
        feasible
            .map(|c| (c.metrics.drag_reduction, c.clone()))
            .collect(),
        |c| &c.setting,
        pool,
        scenario.dynamics.element_length_m,
    );
    let (ranked, band_runs) = rank(scenario, &problem, distinct, options, ctx);
    let recommendations = recommend(scenario, &problem, ranked, ctx);
    let mut result = OptimizeResult {
        rejections: tally(&candidates),
        recommendations,
        candidates,
        evaluations,
        total_evaluations: evaluations,
        convergence,
        spec,
        unknowns: super::UnknownRange::of(scenario, &spec),
        tool_curve_setting: problem.fixed_hot(),
        search_box: problem.search_box().label(),
        sensitivity: Vec::new(),
        dr_map: None,
        dr_map_near_best: None,
        dr_vs_frequency: Vec::new(),
        modes_at_best: Vec::new(),
        best_run: None,
        several: None,
        termination: ctx.termination(),
        notes: match problem.search_box() {
            super::SearchBox::Flow(kept) => {
                crate::analysis::hydraulics::left_out_notes(std::slice::from_ref(scenario), kept)
            }
            _ => Vec::new(),
        },
        search: options.search,
        wall_s: 0.0,
    };
    let mut extra = band_runs;
    if let (Some(best), true) = (
        result.recommendations.first().map(|r| &r.candidate),
        options.report_extras && !ctx.stopped(),
    ) {
        let extras = report_extras(scenario, &problem, &spec, best);
        extra += extras.runs;
        result.sensitivity = extras.sensitivity;
        result.dr_map = extras.dr_map;
        result.dr_map_near_best = extras.dr_map_near_best;
        result.dr_vs_frequency = extras.dr_vs_frequency;
        result.modes_at_best = extras.modes_at_best;
        result.best_run = extras.best_run;
    }
    if problem.tools() > 1 {
        let best = result
            .recommendations
            .first()
            .map(|r| (&r.candidate.setting, r.candidate.phases.as_slice()));
        result.several = Some(super::versus_single::several_tools(scenario, &spec, best));
    }
    result.total_evaluations = evaluations + extra;
    result.termination = ctx.termination();
    result.wall_s = start.elapsed().as_secs_f64();
    Ok(result)
}

/// The search of `budget` evaluations (at least 8): three tenths space-filling start, then
/// three Nelder–Mead refinements.
fn run_search(
    problem: &HotProblem,
    seed: u64,
    budget: usize,
    ctx: &JobContext,
) -> SearchLog<Candidate> {
    let budget = budget.max(8);
    let initial = (budget * 3 / 10).max(6);
    let refinements = 3;
    let settings = SearchSettings {
        seed,
        initial_points: initial,
        refinements,
        refinement_iterations: ((budget - initial) / refinements / 2).max(2) as u64,
        simplex_size: 0.12,
    };
    search(problem, settings, &[], ctx.stop_flag(), &|done| {
        ctx.report("optimizing", done, budget)
    })
}

/// The distinct candidates with their band (the first `uncertainty.recommendations`, all
/// of them with `--robust`), ranked on the nominal DR or, robust, on the band's lowest DR;
/// the top `optimize.top` kept. Also the band's runs.
fn rank(
    scenario: &Scenario,
    problem: &HotProblem,
    distinct: Vec<Candidate>,
    options: OptimizeOptions,
    ctx: &JobContext,
) -> (Vec<(Candidate, Option<UncertaintyRange>)>, usize) {
    let band = Band::of(scenario, &problem.spec, h_min_at_bit_n(scenario));
    // The fast search bands only the advice, the first recommendation (issue 33).
    let asked = match options.search {
        super::SearchMode::Full => scenario.optimize.uncertainty.recommendations,
        super::SearchMode::Fast => scenario.optimize.uncertainty.recommendations.min(1),
    };
    let re_count = asked.max(if options.robust { distinct.len() } else { 0 });
    let ranges: Vec<Option<UncertaintyRange>> = distinct
        .par_iter()
        .enumerate()
        .map(|(i, c)| {
            (i < re_count && !ctx.stopped())
                .then(|| band.range(problem, c.setting, band.at_base(problem, c)))
        })
        .collect();
    let runs = ranges.iter().flatten().count() * band.len();
    let mut ranked: Vec<(Candidate, Option<UncertaintyRange>)> =
        distinct.into_iter().zip(ranges).collect();
    if options.robust {
        let worst = |x: &(Candidate, Option<UncertaintyRange>)| {
            x.1.as_ref()
                .map_or(x.0.metrics.drag_reduction, |u| u.drag_reduction_min)
        };
        ranked.sort_by(|a, b| worst(b).total_cmp(&worst(a)));
    }
    ranked.truncate(scenario.optimize.top);
    (ranked, runs)
}

/// The ranked candidates as recommendations: every tool checked at the placement, the pressure
/// budget at the flow, and with several tools the best single tool beside the first ones.
fn recommend(
    scenario: &Scenario,
    problem: &HotProblem,
    ranked: Vec<(Candidate, Option<UncertaintyRange>)>,
    ctx: &JobContext,
) -> Vec<Recommendation> {
    let spec = problem.spec;
    ranked
        .into_iter()
        .enumerate()
        .map(|(i, (candidate, uncertainty))| {
            let placements = candidate.setting.placements_m();
            let hydraulics = candidate.flow.as_ref().and_then(|f| {
                let at = crate::analysis::hydraulics::at_placement;
                at(scenario, &placements, f.flow_rate_m3_s, &f.tool).ok()
            });
            let checks = crate::analysis::tool_checks;
            let tool_checks = checks(scenario, &spec, &candidate.setting, hydraulics.as_ref());
            let versus_single = (problem.tools() > 1 && i < VERSUS_SINGLE_COUNT && !ctx.stopped())
                .then(|| versus_single(scenario, &spec, &candidate))
                .flatten();
            Recommendation {
                rank: i + 1,
                versus_single,
                candidate,
                uncertainty,
                tool_checks,
                hydraulics,
            }
        })
        .collect()
}
