//! The optimizer: a known optimum of an analytic function through the same search code,
//! search quality against a dense grid on the reference well, feasibility of every
//! recommendation when re-simulated, determinism, and the HTML report.

mod common;

use common::*;
use hotadvisor::dynamics::RunSpec;
use hotadvisor::job::JobContext;
use hotadvisor::optimize::{
    optimize, HotProblem, OptimizeOptions, Unknown, UnknownAt, UnknownValue, Variant,
};
use hotadvisor::scenario::HotSetting;
use hotadvisor::solve::{search, Objective, SearchSettings};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// A smooth 3-D function with its maximum 1 at (0.7, 0.3, 0.55), a second lower bump, and a
/// constraint (x0 + x1 ≤ 1.2) that excludes part of the cube.
struct Analytic;

impl Objective for Analytic {
    type Output = f64;
    fn dims(&self) -> usize {
        3
    }
    fn snap(&self, x: &[f64]) -> Vec<f64> {
        x.iter().map(|v| (v * 1000.0).round() / 1000.0).collect()
    }
    fn evaluate(&self, x: &[f64]) -> (f64, f64, bool) {
        let bump = |c: [f64; 3], w: f64| {
            (-x.iter().zip(c).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / w).exp()
        };
        let value = bump([0.7, 0.3, 0.55], 0.08) + 0.6 * bump([0.2, 0.8, 0.2], 0.02);
        let feasible = x[0] + x[1] <= 1.2;
        (value, if feasible { value } else { value - 1.0 }, feasible)
    }
}

#[test]
fn the_search_finds_the_known_optimum_of_an_analytic_function() {
    let settings = SearchSettings {
        seed: 3,
        initial_points: 30,
        refinements: 3,
        refinement_iterations: 40,
        simplex_size: 0.12,
    };
    let log = search(&Analytic, settings, &[], &AtomicBool::new(false), &|_| {});
    let best = log.best_feasible().unwrap();
    assert!(
        (best.output - 1.0).abs() < 1e-3,
        "best value {}",
        best.output
    );
    for (x, target) in best.x.iter().zip([0.7, 0.3, 0.55]) {
        assert!((x - target).abs() < 0.02, "best point {:?}", best.x);
    }
}

#[test]
fn the_search_is_reproducible_for_a_seed() {
    let settings = SearchSettings {
        seed: 11,
        initial_points: 12,
        refinements: 2,
        refinement_iterations: 10,
        simplex_size: 0.1,
    };
    let a = search(&Analytic, settings, &[], &AtomicBool::new(false), &|_| {});
    let b = search(&Analytic, settings, &[], &AtomicBool::new(false), &|_| {});
    let xs = |l: &hotadvisor::solve::SearchLog<f64>| {
        l.trials.iter().map(|t| t.x.clone()).collect::<Vec<_>>()
    };
    assert_eq!(xs(&a), xs(&b));
}

#[test]
fn a_warm_start_is_evaluated_first_and_once() {
    // A start design too small to find the optimum: the warm point (the optimum) is the
    // first trial, the best one, and is not evaluated twice.
    let settings = SearchSettings {
        seed: 5,
        initial_points: 4,
        refinements: 1,
        refinement_iterations: 5,
        simplex_size: 0.1,
    };
    let warm = vec![vec![0.7, 0.3, 0.55]];
    let log = search(&Analytic, settings, &warm, &AtomicBool::new(false), &|_| {});
    assert_eq!(log.trials[0].x, warm[0]);
    let best = log.best_feasible().unwrap();
    assert_eq!(best.x, warm[0]);
    assert!((best.output - 1.0).abs() < 1e-12);
    let at_warm = log.trials.iter().filter(|t| t.x == warm[0]).count();
    assert_eq!(at_warm, 1);
}

#[test]
fn a_varied_spring_gets_its_own_modes_in_the_resonance_check() {
    // The band varies κ in the scenario: the varied candidate's resonance check must use the
    // modes of the varied string (as a problem built on that scenario finds them), not the
    // nominal modes cached at the same placement.
    let scenario = well_xx1();
    let spec = RunSpec::reduced(&scenario);
    let problem = HotProblem::new(&scenario, spec).unwrap();
    let setting = HotSetting::single(20e3, 15.0, problem.snap_placement(400.0));
    let soft = UnknownAt {
        unknown: Unknown::HotSpring,
        value: UnknownValue::Number(0.05 * scenario.hot.stiffness_n_per_m),
    };
    let nominal = problem.evaluate_setting(setting, &spec);
    let varied = problem.evaluate_variant(setting, &Variant { values: vec![soft] });
    let mut soft_scenario = scenario.clone();
    soft.apply_to_scenario(&mut soft_scenario);
    let fresh = HotProblem::new(&soft_scenario, spec).unwrap();
    let independent = fresh.evaluate_setting(setting, &spec);
    assert_eq!(varied.resonance.margin, independent.resonance.margin);
    assert_eq!(
        varied.resonance.nearest_mode_hz,
        independent.resonance.nearest_mode_hz
    );
    assert_eq!(
        varied.metrics.drag_reduction,
        independent.metrics.drag_reduction
    );
    // And the check is meaningful: the soft spring moves the modes.
    assert_ne!(nominal.resonance.margin, varied.resonance.margin);
}

#[test]
fn the_optimizer_comes_within_half_a_point_of_a_dense_grid_with_a_fifth_of_its_evaluations() {
    // The free (Fa, f, D) box against a dense grid of it: the tool catalogue set aside.
    let mut scenario = well_xx1();
    if let Some(h) = scenario.hydraulics.as_mut() {
        h.tools.clear();
    }
    let spec = RunSpec::reduced(&scenario);
    let problem = HotProblem::new(&scenario, spec).unwrap();
    let o = &scenario.optimize;
    let levels = |(lo, hi): (f64, f64), n: usize| {
        (0..n).map(move |i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
    };
    let mut grid = Vec::new();
    for a in levels(o.amplitude_n, 7) {
        for f in levels(o.frequency_hz, 7) {
            for d in levels(o.placement_m, 15) {
                grid.push(HotSetting {
                    amplitude_n: a,
                    frequency_hz: f,
                    placement_m: problem.snap_placement(d),
                    further_placements_m: Default::default(),
                });
            }
        }
    }
    use rayon::prelude::*;
    let started = Instant::now();
    let grid_best = grid
        .par_iter()
        .map(|s| problem.evaluate_setting(*s, &spec))
        .filter(|c| c.feasible)
        .map(|c| c.metrics.drag_reduction)
        .fold(|| f64::NEG_INFINITY, f64::max)
        .reduce(|| f64::NEG_INFINITY, f64::max);
    let grid_wall = started.elapsed().as_secs_f64();
    let started = Instant::now();
    let result = optimize(
        &scenario,
        OptimizeOptions {
            budget: 120,
            robust: false,
            report_extras: false,
            search: hotadvisor::optimize::SearchMode::Full,
        },
        &JobContext::quiet(&AtomicBool::new(false)),
    )
    .unwrap();
    let wall = started.elapsed().as_secs_f64();
    let found = result.recommendations[0].candidate.metrics.drag_reduction;
    println!(
        "dense grid: {} evaluations, {grid_wall:.1} s, best feasible DR {:.2} %",
        grid.len(),
        100.0 * grid_best
    );
    println!("optimizer: {} evaluations, {wall:.1} s (incl. uncertainty re-evaluation), best feasible DR {:.2} %", result.evaluations, 100.0 * found);
    assert!(
        result.evaluations * 5 <= grid.len(),
        "{} evaluations is more than a fifth of {}",
        result.evaluations,
        grid.len()
    );
    assert!(
        found >= grid_best - 0.005,
        "optimizer {found} vs grid {grid_best}"
    );
    // Every recommendation reported as feasible satisfies every constraint when re-simulated.
    for rec in &result.recommendations {
        let again = problem.evaluate_setting(rec.candidate.setting, &spec);
        assert!(
            again.feasible,
            "rank {} re-simulated infeasible: {:?}",
            rec.rank, again.rejections
        );
        assert!(again.metrics.wob_fluctuation_ratio <= o.wob_fluctuation_limit);
        assert!(!again.resonance.violates && again.resonance.margin >= o.resonance_margin);
        assert_eq!(
            again.metrics.drag_reduction,
            rec.candidate.metrics.drag_reduction
        );
    }
}
