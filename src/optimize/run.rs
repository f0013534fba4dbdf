//! The whole optimization job behind `hotadvisor optimize`: search, rank, re-evaluate the
//! top recommendations over the model's unknowns, and gather what the report shows.

use super::dr_map::{even, DrMap, MapGrid};
use super::problem::{Candidate, HotProblem};
use super::{OptimizeError, Rejection, RejectionKind};
use crate::analysis::model_with_tools_at;
use crate::dynamics::{simulate, ExcitationMode, FrictionScheme, RunSpec, SimulationResult};
use crate::friction::{Empirical, EmpiricalReading};
use crate::job::{JobContext, Termination};
use crate::modal::Mode;
use crate::scenario::HotSetting;
use crate::scenario::Scenario;
use crate::solve::{search, SearchSettings};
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
}

/// The spread of one recommendation's DR over what the model does not know.
#[derive(Debug, Clone, Serialize)]
pub struct UncertaintyRange {
    /// Lowest DR over the variants.
    pub drag_reduction_min: f64,
    /// Highest DR over the variants.
    pub drag_reduction_max: f64,
    /// Each variant: label and DR.
    pub variants: Vec<(String, f64)>,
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
    /// Whether the HOT placement sits in a buckled interval (and which); `None` when the
    /// placement's string could not be meshed.
    pub buckling: Option<crate::buckling::PlacementBuckling>,
    /// The pressure budget at the recommended flow, tool and placement (flow search only).
    #[serde(skip)]
    pub hydraulics: Option<crate::analysis::HydraulicsAnalysis>,
}

/// DR of the best candidate against one variable.
#[derive(Debug, Clone, Serialize)]
pub struct Sensitivity {
    /// Variable name.
    pub variable: String,
    /// Step applied (SI units of the variable).
    pub step: f64,
    /// DR change for a step down and up (fractions).
    pub drag_reduction_change: (f64, f64),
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

/// The variants of the model's unknowns for a scheme (MODEL.md Sections 6 and 12):
/// (label, run spec).
pub(crate) fn unknowns(scenario: &Scenario, spec: &RunSpec) -> Vec<(String, RunSpec)> {
    let u = &scenario.optimize.uncertainty;
    let mut out = Vec::new();
    for &excitation in &u.excitation {
        let base = RunSpec {
            excitation,
            ..*spec
        };
        match spec.friction.scheme {
            FrictionScheme::Dahl | FrictionScheme::DrDahl => {
                for &d in &u.presliding_distance_m {
                    let mut s = base;
                    s.friction.dahl.presliding_distance_m = d;
                    out.push((format!("δ0 {:.2} mm, {}", d * 1e3, excitation.name()), s));
                }
            }
            FrictionScheme::DrEmpirical => {
                for &reading in &u.empirical_reading {
                    let mut s = base;
                    s.friction.empirical = Empirical::for_reading(reading);
                    s.friction.empirical_reading = reading;
                    let name = if reading == EmpiricalReading::AsPrinted {
                        "as printed"
                    } else {
                        "scaled"
                    };
                    out.push((format!("empirical {name}, {}", excitation.name()), s));
                }
            }
            _ => out.push((excitation.name().to_string(), base)),
        }
    }
    if !out
        .iter()
        .any(|(_, s)| s.excitation == ExcitationMode::External)
    {
        out.push(("nominal".into(), *spec));
    }
    out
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
    let budget = options.budget.max(8);
    let initial = (budget * 3 / 10).max(6);
    let refinements = 3;
    let settings = SearchSettings {
        seed: scenario.optimize.seed,
        initial_points: initial,
        refinements,
        refinement_iterations: ((budget - initial) / refinements / 2).max(2) as u64,
        simplex_size: 0.12,
    };
    let log = search(&problem, settings, ctx.stop_flag(), &|done| {
        ctx.report("optimizing", done, budget)
    });
    let convergence = log.convergence();
    let candidates: Vec<Candidate> = log.trials.iter().map(|t| t.output.clone()).collect();
    let evaluations = candidates.len();
    let mut extra = 0usize;
    // Distinct feasible candidates, best nominal DR first.
    let mut feasible: Vec<&Candidate> = candidates.iter().filter(|c| c.feasible).collect();
    feasible.sort_by(|a, b| {
        b.metrics
            .drag_reduction
            .total_cmp(&a.metrics.drag_reduction)
    });
    let spacing = 2.0 * scenario.dynamics.element_length_m;
    let mut distinct: Vec<Candidate> = Vec::new();
    let pool = if options.robust {
        2 * scenario.optimize.top
    } else {
        scenario.optimize.top
    };
    for c in feasible {
        if distinct.iter().all(|d| {
            (d.setting.placement_m - c.setting.placement_m).abs() >= spacing
                || (d.setting.frequency_hz - c.setting.frequency_hz).abs() > 1.0
        }) {
            distinct.push(c.clone());
        }
        if distinct.len() == pool {
            break;
        }
    }
    // Re-evaluate over the model's unknowns.
    let variants = unknowns(scenario, &spec);
    let re_count = scenario
        .optimize
        .uncertainty
        .recommendations
        .max(if options.robust { pool } else { 0 });
    let ranges: Vec<Option<UncertaintyRange>> = distinct
        .par_iter()
        .enumerate()
        .map(|(i, c)| {
            if i >= re_count || ctx.stopped() {
                return None;
            }
            let mut values: Vec<(String, f64)> = variants
                .iter()
                .map(|(label, s)| {
                    (
                        label.clone(),
                        problem
                            .evaluate_setting(c.setting, s)
                            .metrics
                            .drag_reduction,
                    )
                })
                .collect();
            values.push(("nominal".into(), c.metrics.drag_reduction));
            let finite = values.iter().map(|v| v.1).filter(|v| v.is_finite());
            let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
            Some(UncertaintyRange {
                drag_reduction_min: lo,
                drag_reduction_max: hi,
                variants: values,
            })
        })
        .collect();
    extra += ranges.iter().flatten().count() * variants.len();
    let mut ranked: Vec<(Candidate, Option<UncertaintyRange>)> =
        distinct.into_iter().zip(ranges).collect();
    if options.robust {
        ranked.sort_by(|a, b| {
            let worst = |x: &(Candidate, Option<UncertaintyRange>)| {
                x.1.as_ref()
                    .map_or(x.0.metrics.drag_reduction, |u| u.drag_reduction_min)
            };
            worst(b).total_cmp(&worst(a))
        });
    }
    ranked.truncate(scenario.optimize.top);
    let recommendations: Vec<Recommendation> = ranked
        .into_iter()
        .enumerate()
        .map(|(i, (candidate, uncertainty))| {
            let buckling =
                crate::analysis::placement_buckling(scenario, &candidate.setting.placements_m());
            let hydraulics = candidate.flow.as_ref().and_then(|f| {
                crate::analysis::hydraulics::at_placement(
                    scenario,
                    &candidate.setting.placements_m(),
                    f.flow_rate_m3_s,
                    &f.tool,
                )
                .ok()
            });
            let versus_single = (problem.tools() > 1 && i < VERSUS_SINGLE_COUNT && !ctx.stopped())
                .then(|| versus_single(scenario, &spec, &candidate))
                .flatten();
            Recommendation {
                rank: i + 1,
                versus_single,
                candidate,
                uncertainty,
                buckling,
                hydraulics,
            }
        })
        .collect();
    let mut result = OptimizeResult {
        rejections: tally(&candidates),
        recommendations,
        candidates,
        evaluations,
        total_evaluations: evaluations,
        convergence,
        spec,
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
        wall_s: 0.0,
    };
    if let (Some(best), true) = (
        result.recommendations.first().map(|r| r.candidate.setting),
        options.report_extras && !ctx.stopped(),
    ) {
        extra += report_extras(scenario, &problem, &spec, best, &mut result);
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

/// Sensitivity, DR map, DR-vs-frequency sweep, modes and the best run's series.
fn report_extras(
    scenario: &Scenario,
    problem: &HotProblem,
    spec: &RunSpec,
    best: HotSetting,
    result: &mut OptimizeResult,
) -> usize {
    if problem.tools() > 1 {
        // The maps, the frequency sweep and the sensitivity vary one tool's setting: with
        // several tools only the best run and the modes are formed.
        best_run_and_modes(scenario, problem, spec, best, result);
        return 1;
    }
    let o = &scenario.optimize;
    let fixed = problem.fixed_hot().is_some();
    // The maps vary the amplitude: none when the tool curve fixes it.
    let snap = |d: f64| problem.snap_placement(d);
    let maps = (!fixed).then(|| {
        [
            MapGrid::whole_box(o.placement_m, o.amplitude_n, &best, &snap),
            MapGrid::near_best(o.placement_m, o.amplitude_n, &best, &snap),
        ]
    });
    let frequencies = if fixed {
        vec![best.frequency_hz]
    } else {
        even(o.frequency_hz.0, o.frequency_hz.1, 13)
    };
    let h = scenario.dynamics.element_length_m;
    let mut settings: Vec<HotSetting> = Vec::new();
    for grid in maps.iter().flatten() {
        settings.extend(grid.settings(best.frequency_hz));
    }
    let map_len = settings.len();
    for &f in &frequencies {
        settings.push(HotSetting {
            frequency_hz: f,
            ..best
        });
    }
    let freq_len = frequencies.len();
    let clamp = |v: f64, (lo, hi): (f64, f64)| v.clamp(lo, hi);
    let steps = [
        ("amplitude_N", 0.1 * best.amplitude_n),
        ("frequency_Hz", 1.0),
        ("placement_m", 4.0 * h),
    ];
    for (name, step) in steps {
        for sign in [-1.0, 1.0] {
            let mut s = best;
            match name {
                "amplitude_N" => {
                    s.amplitude_n = clamp(best.amplitude_n + sign * step, o.amplitude_n)
                }
                "frequency_Hz" => {
                    s.frequency_hz = clamp(best.frequency_hz + sign * step, o.frequency_hz)
                }
                _ => s.placement_m = problem.snap_placement(best.placement_m + sign * step),
            }
            settings.push(s);
        }
    }
    let evaluated: Vec<Candidate> = settings
        .par_iter()
        .map(|s| problem.evaluate_setting(*s, spec))
        .collect();
    let best_dr = result.recommendations[0].candidate.metrics.drag_reduction;
    if let Some([whole, near]) = &maps {
        let whole_len = whole.placements_m.len() * whole.amplitudes_n.len();
        result.dr_map = Some(whole.map(&evaluated[..whole_len]));
        result.dr_map_near_best = Some(near.map(&evaluated[whole_len..map_len]));
    }
    result.dr_vs_frequency = evaluated[map_len..map_len + freq_len]
        .iter()
        .map(|c| (c.setting.frequency_hz, c.metrics.drag_reduction, c.feasible))
        .collect();
    result.sensitivity = steps
        .iter()
        .enumerate()
        .map(|(i, (name, step))| {
            let down = &evaluated[map_len + freq_len + 2 * i];
            let up = &evaluated[map_len + freq_len + 2 * i + 1];
            Sensitivity {
                variable: name.to_string(),
                step: *step,
                drag_reduction_change: (
                    down.metrics.drag_reduction - best_dr,
                    up.metrics.drag_reduction - best_dr,
                ),
            }
        })
        .collect();
    best_run_and_modes(scenario, problem, spec, best, result);
    settings.len() + 1
}

/// The best candidate's modes and its run with series (with several tools, at relative
/// phase 0).
fn best_run_and_modes(
    scenario: &Scenario,
    problem: &HotProblem,
    spec: &RunSpec,
    best: HotSetting,
    result: &mut OptimizeResult,
) {
    let placements = best.placements_m();
    if let Ok((mesh, model)) = model_with_tools_at(scenario, &placements) {
        let modes: std::sync::Arc<Vec<Mode>> = problem.modes_at(&model, &placements);
        result.modes_at_best = modes
            .iter()
            .map(|m| {
                (
                    m.frequency_hz,
                    m.bit_tools_coupling(&model.hot_force_nodes()),
                )
            })
            .collect();
        let phase_0 = vec![0.0; placements.len() - 1];
        let series_spec = RunSpec {
            record_series: true,
            extra_sources: super::phases::extra_sources(best.amplitude_n, &phase_0, 1.0),
            ..spec.with_hot(best.amplitude_n, best.frequency_hz)
        };
        let warnings = crate::analysis::guards::run_warnings(scenario, &mesh, &series_spec);
        result.best_run = simulate(&model, &series_spec, best.placement_m, warnings).ok();
    }
}
