//! The search over the unit cube, independent of drilling (argmin style: the problem is an
//! [`Objective`], the solver here, the executor argmin's): a Latin-hypercube start evaluated
//! in parallel, then Nelder–Mead refinements (argmin) from the best distinct starts, run in
//! parallel with each other. Every evaluation is recorded in a deterministic order, so the
//! result does not depend on the thread count.
//!
//! A stop flag ends the search early with the trials so far; whether it was stopped is the
//! caller's to tell from its flag (the jobs' `JobContext::termination`), so the log carries
//! no flag of its own.

use super::design::latin_hypercube;
use argmin::core::{CostFunction, Error, Executor};
use argmin::solver::neldermead::NelderMead;
use rayon::prelude::*;
use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// A problem over the unit cube `[0, 1]^dims`, maximised.
pub trait Objective: Sync {
    /// What one evaluation returns.
    type Output: Clone + Send + Sync;
    /// Number of decision variables.
    fn dims(&self) -> usize;
    /// The snapped point an `x` maps to (evaluations are cached by it).
    fn snap(&self, x: &[f64]) -> Vec<f64>;
    /// Evaluate a snapped point: the output, the penalised score to maximise (constraint
    /// violations subtract from it), and whether the point is feasible.
    fn evaluate(&self, snapped: &[f64]) -> (Self::Output, f64, bool);
}

/// One evaluated point.
#[derive(Debug, Clone)]
pub struct Trial<T> {
    /// Snapped point in the unit cube.
    pub x: Vec<f64>,
    /// The evaluation's output.
    pub output: T,
    /// Penalised score (maximised).
    pub score: f64,
    /// Whether the point satisfies every constraint.
    pub feasible: bool,
    /// Search phase: 0 = space-filling start, 1.. = refinement number.
    pub phase: usize,
}

/// Search settings.
#[derive(Debug, Clone, Copy)]
pub struct SearchSettings {
    /// Seed of the space-filling design.
    pub seed: u64,
    /// Points of the Latin-hypercube start.
    pub initial_points: usize,
    /// Nelder–Mead refinements from the best distinct starts.
    pub refinements: usize,
    /// Nelder–Mead iterations per refinement.
    pub refinement_iterations: u64,
    /// Initial simplex edge in the unit cube.
    pub simplex_size: f64,
}

/// Everything the search evaluated, in a deterministic order.
#[derive(Debug, Clone)]
pub struct SearchLog<T> {
    /// Trials: the start first, then each refinement's in turn.
    pub trials: Vec<Trial<T>>,
}

impl<T: Clone> SearchLog<T> {
    /// Best feasible trial, if any.
    pub fn best_feasible(&self) -> Option<&Trial<T>> {
        self.trials
            .iter()
            .filter(|t| t.feasible)
            .max_by(|a, b| a.score.total_cmp(&b.score))
    }

    /// Best feasible score after each evaluation (NaN until one is feasible).
    pub fn convergence(&self) -> Vec<f64> {
        let mut best = f64::NAN;
        self.trials
            .iter()
            .map(|t| {
                // Better, or the first feasible one (best is NaN until then).
                let not_worse_or_equal = !matches!(
                    t.score.partial_cmp(&best),
                    Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
                );
                if t.feasible && not_worse_or_equal {
                    best = t.score;
                }
                best
            })
            .collect()
    }
}

fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// One Nelder–Mead refinement as an argmin problem: cost = −score, points clamped into the
/// cube with a penalty for leaving it, evaluations cached by snapped point.
struct Refinement<'a, O: Objective> {
    objective: &'a O,
    phase: usize,
    known: &'a HashMap<Vec<u64>, (O::Output, f64, bool)>,
    log: RefCell<Vec<Trial<O::Output>>>,
    cache: RefCell<HashMap<Vec<u64>, f64>>,
    stop: &'a AtomicBool,
    done: &'a AtomicUsize,
}

impl<O: Objective> CostFunction for Refinement<'_, O> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, p: &Self::Param) -> Result<f64, Error> {
        let outside: f64 = p.iter().map(|v| (v - v.clamp(0.0, 1.0)).abs()).sum();
        let clamped: Vec<f64> = p.iter().map(|v| v.clamp(0.0, 1.0)).collect();
        let snapped = self.objective.snap(&clamped);
        let k = key(&snapped);
        if let Some(score) = self.cache.borrow().get(&k) {
            return Ok(-score + outside);
        }
        let score = match self.known.get(&k) {
            Some(hit) => hit.1,
            None => {
                if self.stop.load(Ordering::Relaxed) {
                    return Ok(f64::INFINITY);
                }
                let fresh = self.objective.evaluate(&snapped);
                self.done.fetch_add(1, Ordering::Relaxed);
                let score = fresh.1;
                self.log.borrow_mut().push(Trial {
                    x: snapped.clone(),
                    output: fresh.0,
                    score,
                    feasible: fresh.2,
                    phase: self.phase,
                });
                score
            }
        };
        self.cache.borrow_mut().insert(k, score);
        Ok(-score + outside)
    }
}

/// The refinement starts: the best scores first (equal scores in trial order), each at least
/// a fifth of the cube's unit edge from every start chosen before.
fn refinement_starts<T>(trials: &[Trial<T>], count: usize) -> Vec<Vec<f64>> {
    let mut order: Vec<usize> = (0..trials.len()).collect();
    order.sort_by(|&a, &b| trials[b].score.total_cmp(&trials[a].score).then(a.cmp(&b)));
    let mut chosen: Vec<Vec<f64>> = Vec::new();
    for i in order {
        let x = &trials[i].x;
        let apart = |c: &Vec<f64>| {
            let d2: f64 = c.iter().zip(x).map(|(a, b)| (a - b).powi(2)).sum();
            d2.sqrt() > 0.2
        };
        if chosen.iter().all(apart) {
            chosen.push(x.clone());
        }
        if chosen.len() == count {
            break;
        }
    }
    chosen
}

/// Run the search. `warm` are points of the unit cube to evaluate first, beside the
/// space-filling start (a warm start from an earlier search, e.g. the previous depth's best;
/// none for a cold start); a point already in the design is evaluated once. `progress` is
/// called with the number of evaluations done so far; `stop` is polled before each
/// evaluation (once set, no new point is evaluated).
pub fn search<O: Objective>(
    objective: &O,
    settings: SearchSettings,
    warm: &[Vec<f64>],
    stop: &AtomicBool,
    progress: &(dyn Fn(usize) + Sync),
) -> SearchLog<O::Output> {
    let dims = objective.dims();
    let done = AtomicUsize::new(0);
    let design = latin_hypercube(settings.initial_points, dims, settings.seed);
    let mut starts: Vec<Vec<f64>> = warm
        .iter()
        .chain(&design)
        .map(|x| objective.snap(x))
        .collect();
    let mut seen = std::collections::HashSet::new();
    starts.retain(|x| seen.insert(key(x)));
    let first: Vec<Option<Trial<O::Output>>> = starts
        .par_iter()
        .map(|x| {
            if stop.load(Ordering::Relaxed) {
                return None;
            }
            let (output, score, feasible) = objective.evaluate(x);
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            Some(Trial {
                x: x.clone(),
                output,
                score,
                feasible,
                phase: 0,
            })
        })
        .collect();
    let mut trials: Vec<Trial<O::Output>> = first.into_iter().flatten().collect();
    if stop.load(Ordering::Relaxed) || settings.refinements == 0 {
        return SearchLog { trials };
    }
    let chosen = refinement_starts(&trials, settings.refinements);
    let known: HashMap<Vec<u64>, (O::Output, f64, bool)> = trials
        .iter()
        .map(|t| (key(&t.x), (t.output.clone(), t.score, t.feasible)))
        .collect();
    let refined: Vec<Vec<Trial<O::Output>>> = chosen
        .par_iter()
        .enumerate()
        .map(|(i, start)| {
            let problem = Refinement {
                objective,
                phase: i + 1,
                known: &known,
                log: RefCell::new(Vec::new()),
                cache: RefCell::new(HashMap::new()),
                stop,
                done: &done,
            };
            let mut simplex = vec![start.clone()];
            for d in 0..dims {
                let mut vertex = start.clone();
                // Step inwards so the simplex stays in the cube.
                vertex[d] += if start[d] + settings.simplex_size <= 1.0 {
                    settings.simplex_size
                } else {
                    -settings.simplex_size
                };
                simplex.push(vertex);
            }
            let solver = NelderMead::new(simplex);
            let outcome = Executor::new(problem, solver)
                .configure(|state| state.max_iters(settings.refinement_iterations))
                .run();
            progress(done.load(Ordering::Relaxed));
            match outcome {
                Ok(result) => result
                    .problem
                    .problem
                    .map(|p| p.log.into_inner())
                    .unwrap_or_default(),
                Err(_) => Vec::new(),
            }
        })
        .collect();
    for log in refined {
        trials.extend(log);
    }
    SearchLog { trials }
}
