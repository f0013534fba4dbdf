//! Candidate BHAs side by side (`hotadvisor compare`): for each case, the optimizer's best
//! setting or one given HOT setting, with drag reduction, WOB fluctuation, hook load and
//! propagation. Cases are scenarios: several files, or a file's base case and its
//! `[[variant]]`s ([`crate::scenario::Scenario::cases`]).

pub mod diff;

use crate::analysis::{tool_checks, RunMetrics, ToolChecks};

use crate::dynamics::RunSpec;
use crate::job::{JobContext, Progress, Termination};
use crate::optimize::{optimize, Candidate, HotProblem, OptimizeOptions};
use crate::scenario::HotSetting;
use crate::scenario::Scenario;
use rayon::prelude::*;
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// A HOT setting for [`CompareMode::At`]; a value left out is each case's own `[hot]` value.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct AtSetting {
    /// Force amplitude Fa (N).
    pub amplitude_n: Option<f64>,
    /// Frequency f (Hz).
    pub frequency_hz: Option<f64>,
    /// Distance from the bit to the HOT's lower end D (m).
    pub placement_m: Option<f64>,
}

impl AtSetting {
    /// The setting on one case: the given values, the rest from its `[hot]`.
    pub fn resolve(&self, scenario: &Scenario) -> HotSetting {
        let hot = &scenario.hot;
        // With several tools the others move with tool 1, keeping the case's spacing.
        HotSetting::single(
            self.amplitude_n.unwrap_or(hot.setting.amplitude_n),
            self.frequency_hz.unwrap_or(hot.setting.frequency_hz),
            self.placement_m.unwrap_or(hot.setting.placement_m),
        )
        .with_scenario_tools(scenario)
    }
}

impl From<HotSetting> for AtSetting {
    fn from(s: HotSetting) -> Self {
        AtSetting {
            amplitude_n: Some(s.amplitude_n),
            frequency_hz: Some(s.frequency_hz),
            placement_m: Some(s.placement_m),
        }
    }
}

/// What each case is run with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CompareMode {
    /// The optimizer with this search budget (reduced-time runs, no uncertainty re-runs).
    Optimize {
        /// Search evaluations per case (at least 8).
        budget: usize,
    },
    /// One HOT setting per case, checked against the same constraints as the optimizer.
    At {
        /// The setting.
        setting: AtSetting,
        /// Use the scenario's full run (`[dynamics]` duration) instead of the reduced run.
        full_run: bool,
    },
}

impl CompareMode {
    /// Progress units of a comparison of `cases` cases (search evaluations or runs).
    pub fn work(&self, cases: usize) -> usize {
        match self {
            CompareMode::Optimize { budget } => cases * budget,
            CompareMode::At { .. } => cases,
        }
    }
}

/// One case's result.
#[derive(Debug, Clone, Serialize)]
pub struct ComparisonRow {
    /// Case name.
    pub name: String,
    /// SHA-256 of the scenario file text the case comes from.
    pub scenario_sha256: String,
    /// The HOT setting: the optimizer's best, or the one evaluated.
    pub setting: HotSetting,
    /// The run's metrics (NaN when the case could not be run); hook loads as the dynamic
    /// model sees them (no block weight).
    pub metrics: RunMetrics,
    /// Whether the setting meets the WOB-fluctuation and resonance constraints.
    pub feasible: bool,
    /// Every tool checked: buckled interval, resonance, pressure drop (`None` when the
    /// placement could not be assessed).
    #[serde(skip)]
    pub tool_checks: Option<crate::analysis::ToolChecks>,
    /// Why it is infeasible, failed or interrupted (empty if none).
    pub note: String,
    /// What the optimizer searched ([`crate::optimize::SearchBox::label`]); `None` for a
    /// given setting.
    pub search_box: Option<&'static str>,
    /// The flow rate and tool of a flow-searched best setting (MODEL.md Section 14).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow: Option<crate::optimize::FlowChoice>,
    /// Its pressure budget.
    #[serde(skip)]
    pub hydraulics: Option<crate::analysis::HydraulicsAnalysis>,
}

/// The comparison of all cases, in the order given.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// What each case was run with.
    pub mode: CompareMode,
    /// One row per case run.
    pub rows: Vec<ComparisonRow>,
    /// Whether every case ran, or the stop flag ended it (later cases are missing).
    #[serde(rename = "interrupted")]
    pub termination: Termination,
    /// Wall time (s).
    pub wall_s: f64,
}

/// Check, before running anything, that every case can be run in `mode`: the HOT fits where
/// `--at` puts it and the optimizer can be set up. The error names the case.
pub fn check(cases: &[(String, Scenario)], mode: CompareMode) -> Result<(), String> {
    for (name, scenario) in cases {
        let spec = RunSpec::reduced(scenario);
        HotProblem::new(scenario, spec).map_err(|e| format!("case `{name}`: {e}"))?;
        if let CompareMode::At { setting, .. } = mode {
            let s = setting.resolve(scenario);
            scenario
                .mesh_with_hots_at(&s.placements_m())
                .map_err(|e| format!("case `{name}`: {e}"))?;
        }
    }
    Ok(())
}

/// Run every case, in parallel (an optimization is parallel inside too). Deterministic: the
/// result does not depend on the thread count. `ctx` receives the work done so far (stage
/// "comparing", see [`CompareMode::work`]); its stop flag ends the comparison early.
pub fn compare(cases: &[(String, Scenario)], mode: CompareMode, ctx: &JobContext) -> Comparison {
    let start = Instant::now();
    let total = mode.work(cases.len());
    let progress = |done: usize| ctx.report("comparing", done, total);
    let rows: Vec<ComparisonRow> = match mode {
        CompareMode::Optimize { budget } => {
            // The cases side by side (issue 33 item 5): an optimization's own parallelism tails
            // off in its last refinements, so the cases fill each other's idle threads.
            let done: Vec<AtomicUsize> = cases.iter().map(|_| AtomicUsize::new(0)).collect();
            let report = || progress(done.iter().map(|d| d.load(Ordering::Relaxed)).sum());
            let rows: Vec<Option<ComparisonRow>> = cases
                .par_iter()
                .zip(&done)
                .map(|((name, scenario), done)| {
                    if ctx.stopped() {
                        return None;
                    }
                    let within = |p: Progress<'_>| {
                        done.store(p.done.min(budget), Ordering::Relaxed);
                        report();
                    };
                    let row = optimized_row(name, scenario, budget, &ctx.observed_by(&within));
                    done.store(budget, Ordering::Relaxed);
                    report();
                    Some(row)
                })
                .collect();
            rows.into_iter().flatten().collect()
        }
        CompareMode::At { setting, full_run } => {
            let done = AtomicUsize::new(0);
            let rows: Vec<Option<ComparisonRow>> = cases
                .par_iter()
                .map(|(name, scenario)| {
                    if ctx.stopped() {
                        return None;
                    }
                    let row = evaluated_row(name, scenario, setting.resolve(scenario), full_run);
                    progress(done.fetch_add(1, Ordering::Relaxed) + 1);
                    Some(row)
                })
                .collect();
            rows.into_iter().flatten().collect()
        }
    };
    let interrupted =
        rows.len() < cases.len() || (matches!(mode, CompareMode::Optimize { .. }) && ctx.stopped());
    Comparison {
        mode,
        rows,
        termination: Termination::from_stopped(interrupted),
        wall_s: start.elapsed().as_secs_f64(),
    }
}

/// The optimizer's best setting on one case.
fn optimized_row(
    name: &str,
    scenario: &Scenario,
    budget: usize,
    ctx: &JobContext,
) -> ComparisonRow {
    let mut quick = scenario.clone();
    quick.optimize.uncertainty.recommendations = 0;
    let result = match optimize(
        &quick,
        OptimizeOptions {
            budget,
            robust: false,
            report_extras: false,
            search: crate::optimize::SearchMode::default(),
        },
        ctx,
    ) {
        Ok(r) => r,
        Err(e) => {
            return failed_row(
                name,
                scenario,
                format!("the optimizer could not start: {e}"),
            )
        }
    };
    let mut notes = Vec::new();
    if result.termination.is_interrupted() {
        notes.push("interrupted: best so far".to_string());
    }
    let row = match result.recommendations.first() {
        Some(best) => ComparisonRow {
            hydraulics: best.hydraulics.clone(),
            ..row_of(
                name,
                scenario,
                &best.candidate,
                notes,
                best.tool_checks.clone(),
            )
        },
        None => {
            notes.push(
                "no feasible setting in the search box; the best infeasible one is shown".into(),
            );
            let best = result
                .candidates
                .iter()
                .filter(|c| c.metrics.drag_reduction.is_finite())
                .max_by(|a, b| {
                    a.metrics
                        .drag_reduction
                        .total_cmp(&b.metrics.drag_reduction)
                });
            match best {
                Some(c) => {
                    let checks = tool_checks(scenario, &result.spec, &c.setting, None);
                    row_of(name, scenario, c, notes, checks)
                }
                None => failed_row(name, scenario, notes.join("; ")),
            }
        }
    };
    ComparisonRow {
        search_box: Some(result.search_box),
        ..row
    }
}

/// One given setting on one case, with the optimizer's constraints.
fn evaluated_row(
    name: &str,
    scenario: &Scenario,
    setting: HotSetting,
    full_run: bool,
) -> ComparisonRow {
    let spec = if full_run {
        RunSpec::full(scenario)
    } else {
        RunSpec::reduced(scenario)
    };
    match HotProblem::new(scenario, spec) {
        Ok(problem) => {
            let candidate = problem.evaluate_setting(setting, &spec);
            let checks = tool_checks(scenario, &spec, &candidate.setting, None);
            row_of(name, scenario, &candidate, Vec::new(), checks)
        }
        Err(e) => failed_row(name, scenario, e.to_string()),
    }
}

/// The row of candidate `c` on one case, with its tools checked (`checks`).
fn row_of(
    name: &str,
    scenario: &Scenario,
    c: &Candidate,
    mut notes: Vec<String>,
    checks: Option<ToolChecks>,
) -> ComparisonRow {
    let mut all: Vec<String> = c.rejections.iter().map(ToString::to_string).collect();
    all.append(&mut notes);
    ComparisonRow {
        name: name.to_string(),
        scenario_sha256: scenario.sha256.clone(),
        setting: c.setting,
        metrics: c.metrics.clone(),
        feasible: c.feasible,
        tool_checks: checks,
        note: all.join("; "),
        search_box: None,
        flow: c.flow.clone(),
        hydraulics: None,
    }
}

fn failed_row(name: &str, scenario: &Scenario, note: String) -> ComparisonRow {
    ComparisonRow {
        name: name.to_string(),
        scenario_sha256: scenario.sha256.clone(),
        setting: AtSetting::default().resolve(scenario),
        metrics: RunMetrics::not_run(),
        feasible: false,
        tool_checks: None,
        note,
        search_box: None,
        flow: None,
        hydraulics: None,
    }
}
