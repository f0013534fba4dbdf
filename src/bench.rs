//! The solver benchmark behind `hotadvisor bench`: nanoseconds per node-step for each
//! friction scheme on a scenario, the wall time of the paper's full run (120 s at
//! dt = 1e-4 s, h = 5 m), the wall time of one static solve, soft and stiff string (MODEL.md
//! Sections 4, 4.2), and the wall time of the section plan (MODEL.md Section 13).

use crate::analysis::{with_origin, EvaluationError};
use crate::dynamics::{run, DynamicModel, FrictionScheme, RunSpec, Stepper, TimeStep};
use crate::job::JobContext;
use crate::plan::{bit_depths, plan_section, DepthRequest, PlanOptions, SearchMode, StageWalls};
use crate::scenario::Scenario;
use crate::statics::{solve, TripMode};
use crate::string::Mesh;
use serde::Serialize;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// Why the benchmark could not run.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// A solver run failed.
    #[error(transparent)]
    Run(#[from] EvaluationError),
    /// The section plan or the optimization could not be set up or run.
    #[error("the section plan or optimization: {0}")]
    Plan(String),
}

/// One scheme's figure.
#[derive(Debug, Clone, Serialize)]
pub struct SchemeTiming {
    /// Scheme.
    pub scheme: FrictionScheme,
    /// Best of the repeats: nanoseconds per node-step.
    pub ns_per_node_step: f64,
    /// Node-steps per repeat.
    pub node_steps: f64,
    /// Mean vibrating-zone size (nodes) during the run.
    pub zone_nodes_mean: f64,
}

/// The benchmark's results.
#[derive(Debug, Clone, Serialize)]
pub struct BenchReport {
    /// Scenario name.
    pub scenario: String,
    /// Nodes in the mesh.
    pub nodes: usize,
    /// Simulated seconds per repeat, as run (whole excitation periods, so at least the
    /// requested time).
    pub simulated_s: f64,
    /// Repeats per scheme (the best is kept), as run.
    pub repeats: usize,
    /// Per-scheme timings.
    pub schemes: Vec<SchemeTiming>,
    /// The paper's full run (120 s at 1e-4 s), `dr+dahl`, wall seconds; `None` when skipped.
    pub paper_full_run_wall_s: Option<f64>,
    /// Node-steps of that run.
    pub paper_full_run_node_steps: Option<f64>,
    /// Whether the AVX2 code path was used.
    pub simd: &'static str,
    /// The section plan's timing, both searches; `None` when skipped.
    pub plan: Option<PlanBench>,
    /// The optimization's timing; `None` when skipped.
    pub optimize: Option<OptimizeTiming>,
    /// The static solve's timing, soft and stiff string.
    pub statics: StaticsTiming,
}

/// Wall time of one static solve of the sliding state on the scenario's mesh (MODEL.md
/// Sections 4 and 4.2), best of the repeats.
#[derive(Debug, Clone, Serialize)]
pub struct StaticsTiming {
    /// Solves per timed batch.
    pub solves_per_batch: usize,
    /// Soft string, microseconds per solve.
    pub soft_us: f64,
    /// Stiff string (its soft-string pass for the bending length included), microseconds
    /// per solve.
    pub stiff_us: f64,
    /// `stiff_us / soft_us`.
    pub stiff_over_soft: f64,
}

/// The section plan timed with both searches on the same machine (issue 33).
#[derive(Debug, Clone, Serialize)]
pub struct PlanBench {
    /// `hotadvisor plan --search fast`.
    pub fast: PlanTiming,
    /// `hotadvisor plan --search full`.
    pub full: PlanTiming,
    /// The full search's best wall time over the fast one's.
    pub full_over_fast: f64,
}

/// Each stage's wall time in the best repeat of a plan (s).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PlanStages {
    /// The placement search (s).
    pub search_s: f64,
    /// The verification at every depth (s).
    pub verification_s: f64,
    /// The uncertainty band and sensitivity (s).
    pub band_s: f64,
    /// Everything else: the roadmap, the modes, the force-bit check, the pages' data (s).
    pub other_s: f64,
}

/// Wall time of the section plan (MODEL.md Section 13) as `hotadvisor plan` runs it.
#[derive(Debug, Clone, Serialize)]
pub struct PlanTiming {
    /// The search it ran.
    pub search: SearchMode,
    /// Bit depths planned.
    pub depths: usize,
    /// Reduced-time runs made (search, verification, band, force-bit check).
    pub runs: usize,
    /// Worker threads of the pool it ran on.
    pub threads: usize,
    /// Best wall time over the repeats (s).
    pub wall_s: f64,
    /// Every repeat's wall time (s), in order.
    pub wall_s_each: Vec<f64>,
    /// The best repeat's stages.
    pub stages: PlanStages,
}

/// Benchmark options.
#[derive(Debug, Clone, Copy)]
pub struct BenchOptions {
    /// Simulated seconds per scheme run.
    pub simulated_s: f64,
    /// Repeats (best kept).
    pub repeats: usize,
    /// Also time the paper's full 120 s run at dt = 1e-4 s.
    pub paper_run: bool,
    /// Also time the section plan (`hotadvisor plan` at the scenario's `[plan]` depths and the
    /// standard search, band included) on the caller's thread pool.
    pub plan: bool,
    /// Also time the optimization (`hotadvisor optimize` with the scenario's budget, report
    /// extras included) on the caller's thread pool.
    pub optimize: bool,
    /// HOTs in the string for the plan and optimization timings (MODEL.md Section 15); with
    /// more than one the one-tool optimization is timed too, for the ratio.
    pub tools: usize,
}

/// Wall time of the optimization as `hotadvisor optimize` runs it, with `tools` HOTs and, for
/// several, with one.
#[derive(Debug, Clone, Serialize)]
pub struct OptimizeTiming {
    /// HOTs in the string.
    pub tools: usize,
    /// Search evaluations (each runs every relative phase).
    pub evaluations: usize,
    /// Worker threads of the pool it ran on.
    pub threads: usize,
    /// Best wall time over the repeats (s).
    pub wall_s: f64,
    /// The one-tool optimization's best wall time (s), when `tools` > 1.
    pub single_tool_wall_s: Option<f64>,
}

/// Run the benchmark on one core (the caller decides the thread pool; this is serial).
pub fn bench(scenario: &Scenario, options: BenchOptions) -> Result<BenchReport, BenchError> {
    let (mesh, model): (_, DynamicModel) =
        crate::analysis::model_at(scenario, scenario.hot.setting.placement_m)?;
    let base = RunSpec {
        duration_s: options.simulated_s,
        averaging_s: options.simulated_s.min(1.0),
        record_series: false,
        ..RunSpec::full(scenario)
    };
    // At least one timed run; the report says how many were made.
    let repeats = options.repeats.max(1);
    let mut simulated_s = options.simulated_s;
    let mut schemes = Vec::new();
    for scheme in FrictionScheme::ALL {
        let mut spec = base;
        spec.friction.scheme = scheme;
        let mut best = f64::INFINITY;
        let mut node_steps = 0.0;
        let mut zone = 0.0;
        for _ in 0..repeats {
            let start = Instant::now();
            let raw = run(&model, &spec, Stepper::Fast).map_err(|e| with_origin(scenario, e))?;
            let wall = start.elapsed().as_secs_f64();
            // The run covers whole excitation periods: report the time it simulated.
            simulated_s = raw.steps as f64 * raw.dt_s;
            node_steps = raw.steps as f64 * (model.nodes() - 1) as f64;
            best = best.min(wall * 1e9 / node_steps);
            zone = raw
                .zone_nodes_per_period
                .iter()
                .map(|&z| z as f64)
                .sum::<f64>()
                / raw.zone_nodes_per_period.len() as f64;
        }
        schemes.push(SchemeTiming {
            scheme,
            ns_per_node_step: best,
            node_steps,
            zone_nodes_mean: zone,
        });
    }
    let (paper_full_run_wall_s, paper_full_run_node_steps) = if options.paper_run {
        let mut spec = RunSpec {
            duration_s: 120.0,
            averaging_s: 20.0,
            time_step: TimeStep::Fixed(1e-4),
            ..base
        };
        spec.friction.scheme = FrictionScheme::DrDahl;
        let start = Instant::now();
        let raw = run(&model, &spec, Stepper::Fast).map_err(EvaluationError::from)?;
        (
            Some(start.elapsed().as_secs_f64()),
            Some(raw.steps as f64 * (model.nodes() - 1) as f64),
        )
    } else {
        (None, None)
    };
    let with_tools = scenario
        .with_tool_count(options.tools)
        .map_err(BenchError::Plan)?;
    let plan = if options.plan {
        let fast = time_plan(&with_tools, repeats, SearchMode::Fast)?;
        let full = time_plan(&with_tools, repeats, SearchMode::Full)?;
        Some(PlanBench {
            full_over_fast: full.wall_s / fast.wall_s,
            fast,
            full,
        })
    } else {
        None
    };
    let optimize = if options.optimize {
        let (evaluations, wall_s) = time_optimize(&with_tools, repeats)?;
        Some(OptimizeTiming {
            tools: options.tools,
            evaluations,
            threads: rayon::current_num_threads(),
            wall_s,
            single_tool_wall_s: match options.tools {
                1 => None,
                _ => Some(time_optimize(scenario, repeats)?.1),
            },
        })
    } else {
        None
    };
    Ok(BenchReport {
        plan,
        optimize,
        statics: time_statics(scenario, &mesh, repeats),
        scenario: scenario.name.clone(),
        nodes: mesh.node_md_m.len(),
        simulated_s,
        repeats,
        schemes,
        paper_full_run_wall_s,
        paper_full_run_node_steps,
        simd: crate::dynamics::simd_level(),
    })
}

/// Times the sliding static solve on `mesh`, soft and stiff string: the best of `repeats`
/// batches (at least 5) of 200 solves each.
fn time_statics(scenario: &Scenario, mesh: &Mesh, repeats: usize) -> StaticsTiming {
    const BATCH: usize = 200;
    let soft = mesh.clone().with_stiff_path(None);
    let stiff = soft.clone().with_stiff_path(Some(scenario.survey.clone()));
    let mu = scenario.element_mu(&soft);
    let mode = TripMode::Sliding {
        wob_n: scenario.operation.wob_n,
    };
    let best_us = |m: &Mesh| {
        (0..repeats.max(5))
            .map(|_| {
                let start = Instant::now();
                for _ in 0..BATCH {
                    std::hint::black_box(solve(std::hint::black_box(m), &mu, mode, None));
                }
                start.elapsed().as_secs_f64() * 1e6 / BATCH as f64
            })
            .fold(f64::INFINITY, f64::min)
    };
    let (soft_us, stiff_us) = (best_us(&soft), best_us(&stiff));
    StaticsTiming {
        solves_per_batch: BATCH,
        soft_us,
        stiff_us,
        stiff_over_soft: stiff_us / soft_us,
    }
}

/// Times the optimization of `scenario` `repeats` times as `hotadvisor optimize` runs it:
/// (search evaluations, best wall time in s).
fn time_optimize(scenario: &Scenario, repeats: usize) -> Result<(usize, f64), BenchError> {
    let stop = AtomicBool::new(false);
    let options = crate::optimize::OptimizeOptions {
        budget: scenario.optimize.budget.unwrap_or(120),
        robust: false,
        report_extras: true,
        search: crate::optimize::SearchMode::default(),
    };
    let mut best = f64::INFINITY;
    let mut evaluations = 0;
    for _ in 0..repeats {
        let start = Instant::now();
        let result = crate::optimize::optimize(scenario, options, &JobContext::quiet(&stop))
            .map_err(|e| BenchError::Plan(e.to_string()))?;
        best = best.min(start.elapsed().as_secs_f64());
        evaluations = result.evaluations;
    }
    Ok((evaluations, best))
}

/// Times the section plan of `scenario` `repeats` times (its `[plan]` depths, the standard
/// plan of [`PlanOptions::of`] with `search`); the plan's own errors come back as the
/// message.
fn time_plan(
    scenario: &Scenario,
    repeats: usize,
    search: SearchMode,
) -> Result<PlanTiming, BenchError> {
    let failed = BenchError::Plan;
    let depths =
        bit_depths(scenario, DepthRequest::default()).map_err(|e| failed(e.to_string()))?;
    let options = PlanOptions::of(scenario.plan.objective, search);
    let stop = AtomicBool::new(false);
    let mut wall_s_each = Vec::with_capacity(repeats);
    let mut best: Option<(f64, StageWalls)> = None;
    let mut runs = 0;
    for _ in 0..repeats {
        let start = Instant::now();
        let plan = plan_section(
            scenario,
            &depths,
            &scenario.plan.friction_factors,
            scenario.plan.h_min_n,
            options,
            &JobContext::quiet(&stop),
        )
        .map_err(|e| failed(e.to_string()))?;
        let wall = start.elapsed().as_secs_f64();
        wall_s_each.push(wall);
        if best.is_none_or(|(w, _)| wall < w) {
            best = Some((wall, plan.stage_wall_s));
        }
        runs = plan.runs;
    }
    let (wall_s, st) = best.unwrap_or_default();
    Ok(PlanTiming {
        search,
        depths: depths.len(),
        runs,
        threads: rayon::current_num_threads(),
        wall_s,
        wall_s_each,
        stages: PlanStages {
            search_s: st.search_s,
            verification_s: st.verification_s,
            band_s: st.band_s,
            other_s: wall_s - st.search_s - st.verification_s - st.band_s,
        },
    })
}
