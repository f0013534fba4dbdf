//! One HOT placement for the whole section (MODEL.md Section 13): the placement search over
//! a coarse subset of the bit depths (the two ends and the middle), every candidate checked
//! against the resonance and WOB-fluctuation constraints at each of them; then the best
//! distinct candidates verified at every depth, ranked by the worst-case (or mean) DR, the
//! uncertainty band over the model's unknowns, and the slide margins and limits.

use super::error::PlanError;
use super::roadmap::{roadmap_at, RoadmapRow};
use super::slide_limit::{slide_limit_md, sliding_hook_load_with_hot_n};
use crate::analysis::hydraulics::{
    at_placement, common_windows, left_out_notes, tool_windows, ToolWindow,
};
use crate::analysis::HydraulicsAnalysis;
use crate::dynamics::{BitMode, RunSpec};
use crate::job::{JobContext, Termination};
use crate::optimize::{Candidate, FlowChoice, HotProblem, Rejection};
use crate::scenario::HotSetting;
use crate::scenario::{PlanObjective, Scenario};
use crate::solve::{search, Objective, SearchSettings};
use rayon::prelude::*;
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// How the plan searches.
#[derive(Debug, Clone, Copy)]
pub struct PlanOptions {
    /// Worst-case or mean DR over the depths.
    pub objective: PlanObjective,
    /// Search evaluations (each one reduced run at each search depth).
    pub budget: usize,
    /// How many depths the search itself runs at (both ends and evenly between; ≥ 2).
    pub search_depths: usize,
    /// Recommendations to verify at every depth and report.
    pub recommendations: usize,
    /// Re-evaluate the recommendations over the model's unknowns (the uncertainty band).
    pub uncertainty: bool,
}

impl PlanOptions {
    /// The search `hotadvisor plan` runs by default for `objective` (and `hotadvisor bench
    /// --plan` times): 48 evaluations at 3 search depths, 3 recommendations, band included.
    pub fn standard(objective: PlanObjective) -> Self {
        PlanOptions {
            objective,
            budget: 48,
            search_depths: 3,
            recommendations: 3,
            uncertainty: true,
        }
    }
}

/// One recommendation at one bit depth.
#[derive(Debug, Clone, Serialize)]
pub struct DepthResult {
    /// Bit depth (m MD).
    pub bit_md_m: f64,
    /// Drag reduction rate.
    pub drag_reduction: f64,
    /// Lowest and highest DR over the model's unknowns (when the band was computed).
    pub drag_reduction_band: Option<(f64, f64)>,
    /// Propagation length (m).
    #[serde(rename = "propagation_m")]
    pub propagation_m: f64,
    /// Mean surface hook load while sliding at the planned WOB with the HOT (N): the static
    /// sliding hook load plus the run's change of hook load, plus its WOB gain with the rock
    /// bit (the load the driller picks up to bring the WOB back to the set point).
    #[serde(rename = "hook_load_with_hot_N")]
    pub hook_load_with_hot_n: f64,
    /// WOB fluctuation ratio.
    pub wob_fluctuation_ratio: f64,
    /// Relative distance to the nearest strongly coupled mode (∞ when none in the band).
    pub resonance_margin: f64,
    /// Slide margin without the HOT, static sliding hook load − H_min (N).
    #[serde(rename = "slide_margin_without_hot_N")]
    pub slide_margin_without_hot_n: f64,
    /// Slide margin with the HOT (N).
    #[serde(rename = "slide_margin_with_hot_N")]
    pub slide_margin_with_hot_n: f64,
    /// Whether every constraint holds at this depth.
    pub feasible: bool,
    /// Each relative phase's outcome at this depth, with several tools (MODEL.md 15).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub phases: Vec<crate::optimize::phases::PhaseOutcome>,
    /// The constraints violated here (empty when feasible).
    pub rejections: Vec<Rejection>,
}

/// One recommended placement for the section.
#[derive(Debug, Clone, Serialize)]
pub struct PlanRecommendation {
    /// 1 = best.
    pub rank: usize,
    /// The setting.
    pub setting: HotSetting,
    /// The flow rate and tool, when the plan searched the flow (MODEL.md Section 14).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow: Option<FlowChoice>,
    /// The pressure budget at each depth at that flow (empty for the free box).
    #[serde(skip)]
    pub hydraulics: Vec<HydraulicsAnalysis>,
    /// Lowest DR over the depths.
    pub worst_drag_reduction: f64,
    /// Mean DR over the depths.
    pub mean_drag_reduction: f64,
    /// Lowest and highest worst-case DR over the model's unknowns.
    pub worst_drag_reduction_band: Option<(f64, f64)>,
    /// Per depth.
    pub per_depth: Vec<DepthResult>,
    /// The depth where the tightest constraint binds (m MD).
    pub binding_md_m: f64,
    /// Which constraint binds there, and how close it is.
    pub binding_constraint: String,
    /// The same in a few words (for tables), e.g. `resonance 5.0 %`.
    #[serde(skip)]
    pub binding_short: String,
    /// Slide limit depth with this placement (m MD), `None` = beyond TD.
    pub slide_limit_md_with_hot: Option<f64>,
    /// Slide margin gained at TD (N).
    pub margin_gained_at_td_n: f64,
    /// With several tools: against the best single tool at the same flow (MODEL.md 15).
    pub versus_single: Option<crate::optimize::versus_single::VersusSingle>,
}

/// The plan of a section.
#[derive(Debug, Clone, Serialize)]
pub struct SectionPlan {
    /// Bit depths (m MD).
    pub depths_m: Vec<f64>,
    /// What the search varied ([`crate::optimize::SearchBox::label`]).
    pub search_box: &'static str,
    /// The roadmap at each depth.
    pub roadmap: Vec<RoadmapRow>,
    /// Open-hole friction factors of the roadmap's lines.
    pub friction_factor_lines: Vec<f64>,
    /// Minimum surface hook load for sliding (N).
    pub h_min_n: f64,
    /// How `h_min_n` was set.
    pub h_min_basis: String,
    /// Slide limit without the HOT (m MD), `None` = beyond TD.
    pub slide_limit_md_without_hot: Option<f64>,
    /// Recommendations, best first (empty when nothing is feasible at every depth).
    pub recommendations: Vec<PlanRecommendation>,
    /// Depths the search ran at (m MD).
    pub search_depths_m: Vec<f64>,
    /// The objective.
    pub objective: PlanObjective,
    /// The run used at every depth (reduced-time run).
    pub spec: RunSpec,
    /// Which bit mode gives the hook load with the HOT, and how it agrees with the force bit.
    pub hook_load_basis: String,
    /// At TD for the first recommendation: (rock-bit equivalent, force-bit) hook load (N).
    pub force_bit_check_n: Option<(f64, f64)>,
    /// Search evaluations.
    pub evaluations: usize,
    /// Dynamic runs in all.
    pub runs: usize,
    /// Whether it ran to the end or the stop flag cut the search short.
    #[serde(rename = "interrupted")]
    pub termination: Termination,
    /// With several tools: the phase set, the objective, what is left out and the
    /// diagnostic at TD (MODEL.md Section 15).
    pub several: Option<crate::optimize::versus_single::SeveralTools>,
    /// Inputs the plan left out, each named with why (catalogue tools without a flow window
    /// at every depth; issue 32): printed, listed on the page and `notes[]` in the JSON.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    /// Wall time (s).
    pub wall_s: f64,
}

/// The placement search over a subset of depths: each evaluation runs every depth of the
/// subset; the score is the worst (or mean) penalised per-depth score.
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
        let scores = results.iter().map(|r| r.1);
        let score = match self.objective {
            PlanObjective::Worst => scores.fold(f64::INFINITY, f64::min),
            PlanObjective::Mean => scores.sum::<f64>() / results.len() as f64,
        };
        let feasible = results.iter().all(|r| r.2);
        (results.into_iter().map(|r| r.0).collect(), score, feasible)
    }
}

/// `count` indices spread evenly over `0..n`, both ends included.
fn spread(n: usize, count: usize) -> Vec<usize> {
    let count = count.clamp(2, n);
    let mut out: Vec<usize> = (0..count)
        .map(|i| ((n - 1) as f64 * i as f64 / (count - 1) as f64).round() as usize)
        .collect();
    out.dedup();
    out
}

/// The search of [`super::plan_section`] (see there) without the comparison of several tools
/// with the best single one, which runs this search again for one tool.
pub(super) fn search_section(
    scenario: &Scenario,
    depths_m: &[f64],
    line_factors: &[f64],
    h_min_n: Option<f64>,
    options: PlanOptions,
    ctx: &JobContext,
) -> Result<SectionPlan, PlanError> {
    let start = Instant::now();
    let cases: Vec<Scenario> = depths_m
        .iter()
        .map(|&d| {
            scenario
                .at_bit_depth(d)
                .ok_or(PlanError::StringNotBuilt { bit_md_m: d })
        })
        .collect::<Result<_, _>>()?;
    let roadmap: Vec<RoadmapRow> = cases
        .par_iter()
        .map(|at| roadmap_at(at, line_factors))
        .collect::<Option<Vec<_>>>()
        .ok_or(PlanError::RoadmapNotFormed)?;
    let last = roadmap.last().ok_or(PlanError::NoDepths)?;
    let block = scenario.operation.block_weight_n;
    let (h_min_n, h_min_basis) = match h_min_n {
        Some(h) => (h, "given".to_string()),
        None => (
            block + 0.1 * last.buoyed_weight_n,
            format!(
                "block weight {:.1} kN + 10 % of the string's buoyed weight at {:.1} m ({:.1} kN)",
                block / 1e3,
                last.bit_md_m,
                last.buoyed_weight_n / 1e3
            ),
        ),
    };
    let margin_without: Vec<f64> = roadmap
        .iter()
        .map(|r| r.limit_indicator_n(r.loads.sliding_n - h_min_n))
        .collect();
    let slide_limit_without = slide_limit_md(depths_m, &margin_without);

    let spec = RunSpec::reduced(scenario);
    let runs = AtomicUsize::new(0);
    // One problem per depth, shared by the search and the verification (its cache of modes
    // carries over).
    // With a tool catalogue the flow windows are the ones that hold at every depth (MODEL.md
    // Section 14: the hydraulics hold at every bit depth of a plan; TD usually binds).
    let per_depth_windows: Vec<Option<Vec<ToolWindow>>> = cases
        .iter()
        .map(|case| {
            tool_windows(case).map_err(|source| PlanError::Hydraulics {
                bit_md_m: case.operation.bit_md_m,
                source,
            })
        })
        .collect::<Result<_, _>>()?;
    let windows = match per_depth_windows
        .iter()
        .cloned()
        .collect::<Option<Vec<_>>>()
    {
        Some(per_depth) => {
            let common = common_windows(&per_depth);
            if common.is_empty() {
                return Err(PlanError::NoCommonFlowRate);
            }
            Some(common)
        }
        None => None,
    };
    let all: Vec<HotProblem> = cases
        .iter()
        .map(|case| HotProblem::with_windows(case, spec, windows.clone()))
        .collect::<Result<_, _>>()?;
    let subset = spread(depths_m.len(), options.search_depths);
    let objective = SectionObjective {
        problems: subset.iter().map(|&i| &all[i]).collect(),
        objective: options.objective,
        runs: &runs,
    };
    let budget = options.budget.max(8);
    let initial = (budget * 3 / 10).max(6);
    let settings = SearchSettings {
        seed: scenario.optimize.seed,
        initial_points: initial,
        refinements: 2,
        refinement_iterations: ((budget - initial) / 2 / 2).max(2) as u64,
        simplex_size: 0.12,
    };
    let log = search(&objective, settings, ctx.stop_flag(), &|done| {
        ctx.report("searching", done, budget)
    });
    let termination = ctx.termination();
    let evaluations = log.trials.len();

    // The best distinct candidates feasible on the subset, by their subset score.
    let mut order: Vec<usize> = (0..log.trials.len())
        .filter(|&i| log.trials[i].feasible)
        .collect();
    order.sort_by(|&a, &b| {
        log.trials[b]
            .score
            .total_cmp(&log.trials[a].score)
            .then(a.cmp(&b))
    });
    let spacing = 2.0 * scenario.dynamics.element_length_m;
    let mut settings_to_verify: Vec<HotSetting> = Vec::new();
    let mut flows_to_verify: Vec<Option<FlowChoice>> = Vec::new();
    for i in order {
        let s = log.trials[i].output[0].setting;
        let distinct = settings_to_verify.iter().all(|t| {
            (t.placement_m - s.placement_m).abs() >= spacing
                || (t.frequency_hz - s.frequency_hz).abs() > 0.5
                || (t.amplitude_n - s.amplitude_n).abs() > 2e3
        });
        if distinct {
            settings_to_verify.push(s);
            flows_to_verify.push(log.trials[i].output[0].flow.clone());
        }
        if settings_to_verify.len() >= 2 * options.recommendations.max(1) {
            break;
        }
    }

    // Verify at every depth (the subset's runs are recomputed: same inputs, same results).
    let pairs: Vec<(usize, usize)> = (0..settings_to_verify.len())
        .flat_map(|r| (0..depths_m.len()).map(move |d| (r, d)))
        .collect();
    let verified: Vec<Candidate> = parallel_runs(&pairs, "verifying", ctx, &runs, |&(r, d)| {
        all[d].evaluate_setting(settings_to_verify[r], &spec)
    });
    let n = depths_m.len();
    let rock = spec.bit == BitMode::Rock;
    let with_hot_hook = |row: &RoadmapRow, c: &Candidate| {
        sliding_hook_load_with_hot_n(row.loads.sliding_n, &c.metrics, c.wob_gain_n, spec.bit)
    };
    let objective_of = |per: &[DepthResult]| match options.objective {
        PlanObjective::Worst => per
            .iter()
            .map(|p| p.drag_reduction)
            .fold(f64::INFINITY, f64::min),
        PlanObjective::Mean => per.iter().map(|p| p.drag_reduction).sum::<f64>() / n as f64,
    };
    let mut recommendations: Vec<PlanRecommendation> = Vec::new();
    for (r, setting) in settings_to_verify.iter().enumerate() {
        let per_depth: Vec<DepthResult> = (0..n)
            .map(|d| {
                let c = &verified[r * n + d];
                let row = &roadmap[d];
                let hook = with_hot_hook(row, c);
                DepthResult {
                    bit_md_m: depths_m[d],
                    drag_reduction: c.metrics.drag_reduction,
                    drag_reduction_band: None,
                    propagation_m: c.metrics.propagation_m,
                    hook_load_with_hot_n: hook,
                    wob_fluctuation_ratio: c.metrics.wob_fluctuation_ratio,
                    resonance_margin: c.resonance.margin,
                    slide_margin_without_hot_n: row.loads.sliding_n - h_min_n,
                    slide_margin_with_hot_n: hook - h_min_n,
                    feasible: c.feasible,
                    phases: c.phases.clone(),
                    rejections: c.rejections.clone(),
                }
            })
            .collect();
        if !per_depth.iter().all(|p| p.feasible) {
            continue;
        }
        let (binding_md_m, binding_constraint, binding_short) = binding(
            &per_depth,
            scenario.optimize.wob_fluctuation_limit,
            scenario.optimize.resonance_margin,
        );
        let margin_with: Vec<f64> = per_depth
            .iter()
            .zip(&roadmap)
            .map(|(p, row)| row.limit_indicator_n(p.slide_margin_with_hot_n))
            .collect();
        let at_td = &per_depth[n - 1];
        let flow = flows_to_verify[r].clone();
        let hydraulics = match &flow {
            Some(f) => cases
                .iter()
                .map(|case| at_placement(case, &setting.placements_m(), f.flow_rate_m3_s, &f.tool))
                .collect::<Result<Vec<_>, _>>()
                .map_err(PlanError::RecommendedFlow)?,
            None => Vec::new(),
        };
        recommendations.push(PlanRecommendation {
            rank: 0,
            setting: *setting,
            flow,
            hydraulics,
            worst_drag_reduction: per_depth
                .iter()
                .map(|p| p.drag_reduction)
                .fold(f64::INFINITY, f64::min),
            mean_drag_reduction: per_depth.iter().map(|p| p.drag_reduction).sum::<f64>() / n as f64,
            worst_drag_reduction_band: None,
            binding_md_m,
            binding_constraint,
            binding_short,
            slide_limit_md_with_hot: slide_limit_md(depths_m, &margin_with),
            margin_gained_at_td_n: at_td.slide_margin_with_hot_n - at_td.slide_margin_without_hot_n,
            versus_single: None,
            per_depth,
        });
    }
    recommendations
        .sort_by(|a, b| objective_of(&b.per_depth).total_cmp(&objective_of(&a.per_depth)));
    recommendations.truncate(options.recommendations.max(1));
    for (i, rec) in recommendations.iter_mut().enumerate() {
        rec.rank = i + 1;
    }

    // The uncertainty band: every recommendation at every depth over the model's unknowns.
    if options.uncertainty && !termination.is_interrupted() && !recommendations.is_empty() {
        let variants = crate::optimize::unknowns(scenario, &spec);
        let m = variants.len();
        let jobs: Vec<(usize, usize, usize)> = (0..recommendations.len())
            .flat_map(|r| (0..n).flat_map(move |d| (0..m).map(move |v| (r, d, v))))
            .collect();
        let band: Vec<f64> = parallel_runs(&jobs, "uncertainty", ctx, &runs, |&(r, d, v)| {
            all[d]
                .evaluate_setting(recommendations[r].setting, &variants[v].1)
                .metrics
                .drag_reduction
        });
        for (r, rec) in recommendations.iter_mut().enumerate() {
            for (d, p) in rec.per_depth.iter_mut().enumerate() {
                let values = &band[(r * n + d) * m..(r * n + d + 1) * m];
                let lo = values.iter().copied().fold(p.drag_reduction, f64::min);
                let hi = values.iter().copied().fold(p.drag_reduction, f64::max);
                p.drag_reduction_band = Some((lo, hi));
            }
            // The worst case of each end of the band over the depths.
            rec.worst_drag_reduction_band = Some(
                rec.per_depth
                    .iter()
                    .filter_map(|p| p.drag_reduction_band)
                    .fold((f64::INFINITY, f64::INFINITY), |(lo, hi), b| {
                        (lo.min(b.0), hi.min(b.1))
                    }),
            );
        }
    }

    // The hook load with the HOT from the other bit mode, at TD, for the first recommendation.
    let force_bit_check_n = match (rock, recommendations.first()) {
        (true, Some(best)) => {
            let mut forced = cases[n - 1].clone();
            forced.dynamics.bit = BitMode::Force;
            let force_spec = RunSpec::reduced(&forced);
            let problem = HotProblem::new(&forced, force_spec)?;
            let c = problem.evaluate_setting(best.setting, &force_spec);
            runs.fetch_add(1, Ordering::Relaxed);
            Some((
                best.per_depth[n - 1].hook_load_with_hot_n,
                roadmap[n - 1].loads.sliding_n + c.metrics.hook_load_change_n(),
            ))
        }
        _ => None,
    };
    let hook_load_basis = if rock {
        "rock bit: the run's mean hook load plus its WOB gain (the face advances at ROP, so the drag saved shows up as WOB; the driller picks it up to hold the planned WOB)".to_string()
    } else {
        "force bit: the run's mean hook load at the planned WOB".to_string()
    };
    // The diagnostic at TD, beside the phases the verification ran there.
    let several = (all[0].tools() > 1).then(|| {
        let best = recommendations
            .first()
            .map(|b| (&b.setting, b.per_depth[n - 1].phases.as_slice()));
        crate::optimize::versus_single::several_tools(&cases[n - 1], &spec, best)
    });
    Ok(SectionPlan {
        search_box: all[0].search_box().label(),
        depths_m: depths_m.to_vec(),
        roadmap,
        friction_factor_lines: line_factors.to_vec(),
        h_min_n,
        h_min_basis,
        slide_limit_md_without_hot: slide_limit_without,
        recommendations,
        search_depths_m: subset.iter().map(|&i| depths_m[i]).collect(),
        objective: options.objective,
        spec,
        hook_load_basis,
        force_bit_check_n,
        evaluations,
        runs: runs.load(Ordering::Relaxed),
        termination,
        several,
        notes: windows
            .as_ref()
            .map_or_else(Vec::new, |kept| left_out_notes(&cases, kept)),
        wall_s: start.elapsed().as_secs_f64(),
    })
}

/// Run `job` on every item of `jobs` in parallel (results in the jobs' order), reporting
/// `stage` progress and counting the runs.
fn parallel_runs<J: Sync, T: Send>(
    jobs: &[J],
    stage: &str,
    ctx: &JobContext,
    runs: &AtomicUsize,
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
    runs.fetch_add(jobs.len(), Ordering::Relaxed);
    out
}

/// The depth and constraint with the least relative slack: WOB fluctuation `1 − ratio/limit`,
/// resonance `margin/required − 1`. Returns (MD, the constraint in full, in a few words).
fn binding(
    per_depth: &[DepthResult],
    wob_limit: f64,
    resonance_margin: f64,
) -> (f64, String, String) {
    let mut best = (
        f64::INFINITY,
        per_depth[0].bit_md_m,
        String::new(),
        String::new(),
    );
    for p in per_depth {
        let wob = 1.0 - p.wob_fluctuation_ratio / wob_limit;
        if wob < best.0 {
            best = (
                wob,
                p.bit_md_m,
                format!(
                    "WOB fluctuation {:.3} of the limit {wob_limit}",
                    p.wob_fluctuation_ratio
                ),
                format!("WOB fluct. {:.3}", p.wob_fluctuation_ratio),
            );
        }
        let resonance = p.resonance_margin / resonance_margin - 1.0;
        if resonance < best.0 {
            best = (
                resonance,
                p.bit_md_m,
                format!(
                    "resonance margin {:.1} % of the required {:.0} %",
                    100.0 * p.resonance_margin,
                    100.0 * resonance_margin
                ),
                format!("resonance {:.1} %", 100.0 * p.resonance_margin),
            );
        }
    }
    (best.1, best.2, best.3)
}
