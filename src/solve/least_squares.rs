//! Least-squares tools of the fits (MODEL.md Section 12): a Nelder–Mead minimiser (argmin)
//! with deterministic restarts, and a dense linear least-squares solve (nalgebra).

use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;
use nalgebra::{DMatrix, DVector};

use super::SolveError;

/// Cost returned in place of a non-finite value, so the simplex moves away from it.
const NON_FINITE_COST: f64 = 1e12;

/// Settings of [`minimize`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinimizeOptions {
    /// Iteration cap of one Nelder–Mead run.
    pub max_iters: u64,
    /// Stop a run when the standard deviation of the simplex costs falls below this.
    pub sd_tolerance: f64,
    /// Maximum number of fresh-simplex restarts from the best point so far (polish steps).
    pub max_restarts: usize,
}

impl Default for MinimizeOptions {
    fn default() -> Self {
        MinimizeOptions {
            max_iters: 4000,
            sd_tolerance: 1e-16,
            max_restarts: 8,
        }
    }
}

/// The best point found by [`minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct Minimum {
    /// Parameter vector at the minimum (the caller's parameterisation).
    pub params: Vec<f64>,
    /// Cost at `params`.
    pub cost: f64,
}

/// Adapts a closure to argmin's [`CostFunction`]; non-finite costs become a large finite one.
struct ClosureCost<'a> {
    f: &'a dyn Fn(&[f64]) -> f64,
}

impl CostFunction for ClosureCost<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, param: &Self::Param) -> Result<f64, ArgminError> {
        let value = (self.f)(param);
        Ok(if value.is_finite() {
            value
        } else {
            NON_FINITE_COST
        })
    }
}

/// Minimises `f` with argmin's Nelder–Mead from each start in `starts` (an axis-aligned simplex
/// of size `step` around it), then restarts a fresh simplex at the best point until the cost
/// stops falling (at most `options.max_restarts` times). Deterministic.
///
/// `step` gives one simplex edge per parameter (same length as each start). Errors
/// ([`SolveError`]) when `starts` is empty, lengths disagree, or no finite cost is found.
pub fn minimize(
    f: &dyn Fn(&[f64]) -> f64,
    starts: &[Vec<f64>],
    step: &[f64],
    options: MinimizeOptions,
) -> Result<Minimum, SolveError> {
    if starts.is_empty() || step.is_empty() {
        return Err(SolveError::NoStart);
    }
    if starts.iter().any(|s| s.len() != step.len()) {
        return Err(SolveError::LengthMismatch);
    }
    let mut best: Option<Minimum> = None;
    for start in starts {
        let found = run_nelder_mead(f, start, step, options)?;
        if best.as_ref().is_none_or(|b| found.cost < b.cost) {
            best = Some(found);
        }
    }
    let mut best = best.ok_or(SolveError::NoStart)?;
    for _ in 0..options.max_restarts {
        let again = run_nelder_mead(f, &best.params, step, options)?;
        let improved = again.cost < best.cost;
        let relative = (best.cost - again.cost) / best.cost.abs().max(1e-300);
        if improved {
            best = again;
        }
        if !improved || relative < 1e-12 {
            break;
        }
    }
    if best.cost >= NON_FINITE_COST || !best.cost.is_finite() {
        return Err(SolveError::NoFiniteCost);
    }
    Ok(best)
}

fn run_nelder_mead(
    f: &dyn Fn(&[f64]) -> f64,
    start: &[f64],
    step: &[f64],
    options: MinimizeOptions,
) -> Result<Minimum, SolveError> {
    let mut simplex = vec![start.to_vec()];
    for (i, s) in step.iter().enumerate() {
        let mut vertex = start.to_vec();
        vertex[i] += s;
        simplex.push(vertex);
    }
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(options.sd_tolerance)
        .map_err(|e| SolveError::NelderMead(e.to_string()))?;
    let result = Executor::new(ClosureCost { f }, solver)
        .configure(|state| state.max_iters(options.max_iters))
        .run()
        .map_err(|e| SolveError::NelderMead(e.to_string()))?;
    let state = result.state();
    let params = state
        .get_best_param()
        .cloned()
        .ok_or_else(|| SolveError::NelderMead("Nelder-Mead returned no parameter".into()))?;
    Ok(Minimum {
        cost: state.get_best_cost(),
        params,
    })
}

/// Solves the linear least-squares problem `min ‖A·x − y‖²` (SVD, minimum-norm solution when
/// `A` is rank deficient). `design` is row-major, one row per observation. `None` when the
/// shapes disagree or the solve fails.
pub fn linear_least_squares(design: &[Vec<f64>], y: &[f64]) -> Option<Vec<f64>> {
    let rows = design.len();
    let cols = design.first()?.len();
    if rows != y.len() || cols == 0 || design.iter().any(|r| r.len() != cols) {
        return None;
    }
    let a = DMatrix::from_fn(rows, cols, |i, j| design[i][j]);
    let b = DVector::from_column_slice(y);
    let x = a.svd(true, true).solve(&b, 1e-14).ok()?;
    x.iter()
        .all(|v| v.is_finite())
        .then(|| x.iter().copied().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nelder_mead_finds_rosenbrock_minimum() {
        let rosenbrock = |p: &[f64]| (1.0 - p[0]).powi(2) + 100.0 * (p[1] - p[0] * p[0]).powi(2);
        let m = minimize(
            &rosenbrock,
            &[vec![-1.2, 1.0]],
            &[0.5, 0.5],
            MinimizeOptions::default(),
        )
        .unwrap();
        assert!((m.params[0] - 1.0).abs() < 1e-6, "{m:?}");
        assert!((m.params[1] - 1.0).abs() < 1e-6, "{m:?}");
        assert!(m.cost < 1e-12);
    }

    #[test]
    fn non_finite_costs_are_avoided() {
        let f = |p: &[f64]| {
            if p[0] < 0.0 {
                f64::NAN
            } else {
                (p[0] - 2.0).powi(2)
            }
        };
        let m = minimize(&f, &[vec![0.5]], &[1.0], MinimizeOptions::default()).unwrap();
        assert!((m.params[0] - 2.0).abs() < 1e-6);
    }

    #[test]
    fn linear_fit_of_a_line() {
        let design: Vec<Vec<f64>> = (0..5).map(|i| vec![1.0, i as f64]).collect();
        let y: Vec<f64> = (0..5).map(|i| 3.0 - 0.5 * i as f64).collect();
        let x = linear_least_squares(&design, &y).unwrap();
        assert!((x[0] - 3.0).abs() < 1e-12 && (x[1] + 0.5).abs() < 1e-12);
        assert!(linear_least_squares(&design, &y[..3]).is_none());
    }
}
