//! The hook-load fit engine behind `calibrate friction-factor`: Levenberg–Marquardt on depth
//! bins (MODEL.md Section 4), with the model solved once per bin and parameter set, never
//! per sample, so the cost does not grow with the number of samples (issue 14 item 6).
//!
//! Model of bin i (operation `op_i`, bit at `md_i`, `n_i` samples):
//! `H_i = e(op_i) · (T₀(μ_cased, μ_open; md_i, op_i) + W_block)`, with `T₀` the soft-string
//! surface tension (MODEL.md Section 4) and `e` a per-direction hook-load factor (1 unless
//! fitted or given: the deadline sensor reads the line tension, lower than the hook load
//! while hoisting and higher while lowering, by the sheave efficiency). The residual is
//! `sqrt(n_i)·(H_i − median_i)`: a bin counts as many times as it has samples.
//!
//! Free parameters: μ_cased (or one μ), μ_open (with `separate`), W_block (with
//! `fit_block_weight`), e_out and e_in (with [`Efficiency::Fitted`]), each only when the bins
//! can determine it (an e of a direction without bins stays fixed). μ ∈ [0, 2], e ∈ [0.5, 1.5],
//! W_block ≥ 0. Derivatives in μ by forward differences (one extra solve per bin and μ), in
//! W_block and e exactly. Starting point μ = 0.25, then at most 60 damped Gauss–Newton steps.
//! The parameter correlation comes from `(JᵀJ)⁻¹` at the optimum, scaled by the residual
//! variance `SSR/(n − p)` for the standard errors.

use super::hook_load_operation::HookLoadOperation;
use crate::measured::bins::{bin_by_depth, DepthBin};
use crate::scenario::Scenario;
use crate::statics::solve;
use crate::string::Mesh;
use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// One bin to fit: the model is evaluated at its depth.
#[derive(Debug, Clone)]
pub struct FitBin {
    /// Group (segment) number, for per-group figures and leave-one-out.
    pub group: usize,
    /// What the string was doing.
    pub operation: HookLoadOperation,
    /// Bit depth (m MD).
    pub md_m: f64,
    /// Median measured hook load (N).
    pub measured_n: f64,
    /// Samples in the bin (its weight).
    pub count: usize,
    /// 1-based line (or row) of the bin's first sample, for messages.
    pub line: u64,
    /// The string with the bit at `md_m`.
    pub mesh: Mesh,
    /// Per element: inside casing?
    pub cased: Vec<bool>,
}

/// The per-direction hook-load factor `e`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Efficiency {
    /// Given factors (trip out / pick-up, trip in / slack-off and sliding); `(1, 1)` = none.
    Fixed {
        /// Factor while pulling out.
        trip_out: f64,
        /// Factor while running in.
        trip_in: f64,
    },
    /// Both fitted (where bins of that direction exist).
    Fitted,
}

/// What to fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HookLoadFitOptions {
    /// Separate cased and open-hole factors (else one μ everywhere).
    pub separate: bool,
    /// Block weight (N): fixed, or the start of the fit.
    pub block_weight_n: f64,
    /// Fit the block weight.
    pub fit_block_weight: bool,
    /// The hook-load factor per direction.
    pub efficiency: Efficiency,
}

/// A parameter set (SI).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct HookLoadParams {
    /// Friction factor inside casing (or everywhere without `separate`).
    pub mu_cased: f64,
    /// Friction factor in open hole.
    pub mu_open: f64,
    /// Block weight (N).
    pub block_weight_n: f64,
    /// Hook-load factor pulling out.
    pub efficiency_out: f64,
    /// Hook-load factor running in.
    pub efficiency_in: f64,
}

/// A fitted parameter set and how well the bins determine it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct HookLoadFit {
    /// The parameters at the optimum.
    pub params: HookLoadParams,
    /// Names of the free parameters (e.g. `friction_factor`, `block_weight_N`).
    pub free: Vec<&'static str>,
    /// Standard error of each free parameter (its unit).
    pub std_errors: Vec<f64>,
    /// Correlation matrix of the free parameters (row-major, `free.len()`²).
    pub correlation: Vec<Vec<f64>>,
    /// Sample-weighted RMS error of the bin medians (N).
    pub rms_n: f64,
    /// Samples (sum of bin counts).
    pub points: usize,
    /// Gauss–Newton iterations taken.
    pub iterations: usize,
}

/// Counts soft-string solves (the fit's cost).
#[derive(Debug, Default)]
pub struct SolveCounter(AtomicUsize);

impl SolveCounter {
    /// Solves so far.
    pub fn get(&self) -> usize {
        self.0.load(Ordering::Relaxed)
    }
}

/// Model hook load of `bin` at `p` (N); counts one solve.
pub fn bin_hook_load_n(
    bin: &FitBin,
    p: &HookLoadParams,
    wob_n: f64,
    counter: &SolveCounter,
) -> f64 {
    counter.0.fetch_add(1, Ordering::Relaxed);
    let mu: Vec<f64> = bin
        .cased
        .iter()
        .map(|&c| if c { p.mu_cased } else { p.mu_open })
        .collect();
    let t0 = solve(&bin.mesh, &mu, bin.operation.trip_mode(wob_n), None).node_tension_n[0];
    efficiency_of(p, bin.operation) * (t0 + p.block_weight_n)
}

fn efficiency_of(p: &HookLoadParams, op: HookLoadOperation) -> f64 {
    match op {
        HookLoadOperation::PickUp => p.efficiency_out,
        _ => p.efficiency_in,
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Param {
    MuCased,
    MuOpen,
    Block,
    EffOut,
    EffIn,
}

impl Param {
    fn name(self, separate: bool) -> &'static str {
        match self {
            Param::MuCased if separate => "friction_factor_cased",
            Param::MuCased => "friction_factor",
            Param::MuOpen => "friction_factor_open_hole",
            Param::Block => "block_weight_N",
            Param::EffOut => "efficiency_trip_out",
            Param::EffIn => "efficiency_trip_in",
        }
    }
    fn get(self, p: &HookLoadParams) -> f64 {
        match self {
            Param::MuCased => p.mu_cased,
            Param::MuOpen => p.mu_open,
            Param::Block => p.block_weight_n,
            Param::EffOut => p.efficiency_out,
            Param::EffIn => p.efficiency_in,
        }
    }
    fn set(self, p: &mut HookLoadParams, v: f64) {
        let (lo, hi) = match self {
            Param::MuCased | Param::MuOpen => (0.0, 2.0),
            Param::Block => (0.0, f64::INFINITY),
            Param::EffOut | Param::EffIn => (0.5, 1.5),
        };
        let v = v.clamp(lo, hi);
        match self {
            Param::MuCased => p.mu_cased = v,
            Param::MuOpen => p.mu_open = v,
            Param::Block => p.block_weight_n = v,
            Param::EffOut => p.efficiency_out = v,
            Param::EffIn => p.efficiency_in = v,
        }
    }
}

/// The starting parameters of `options` (μ 0.25; e as given, or 1 when fitted).
pub fn start_params(options: &HookLoadFitOptions) -> HookLoadParams {
    let (efficiency_out, efficiency_in) = match options.efficiency {
        Efficiency::Fixed { trip_out, trip_in } => (trip_out, trip_in),
        Efficiency::Fitted => (1.0, 1.0),
    };
    HookLoadParams {
        mu_cased: 0.25,
        mu_open: 0.25,
        block_weight_n: options.block_weight_n,
        efficiency_out,
        efficiency_in,
    }
}

/// Fits the free parameters of `options` to `bins`, starting from `start` (its fixed values
/// are kept). `wob_n` is the WOB of sliding bins.
pub fn fit_hook_loads(
    bins: &[FitBin],
    options: &HookLoadFitOptions,
    start: HookLoadParams,
    wob_n: f64,
    counter: &SolveCounter,
) -> HookLoadFit {
    let problem = Problem {
        bins,
        weights: bins.iter().map(|b| (b.count as f64).sqrt()).collect(),
        free: free_params(bins, options),
        separate: options.separate,
        wob_n,
        counter,
    };
    let mut p = start;
    problem.sync(&mut p);
    let (p, r, cost, iterations) = problem.minimise(p);
    let j = problem.jacobian(&p, &r);
    let (std_errors, correlation) = covariance(&j, cost, bins);
    let points: usize = bins.iter().map(|b| b.count).sum();
    HookLoadFit {
        params: p,
        free: problem
            .free
            .iter()
            .map(|f| f.name(options.separate))
            .collect(),
        std_errors,
        correlation,
        rms_n: (cost / points.max(1) as f64).sqrt(),
        points,
        iterations,
    }
}

/// The free parameters of `options`, in Jacobian column order: μ_cased, μ_open (with
/// `separate`), W_block (with `fit_block_weight`), then each fitted e whose direction has bins.
fn free_params(bins: &[FitBin], options: &HookLoadFitOptions) -> Vec<Param> {
    let has = |f: &dyn Fn(&FitBin) -> bool| bins.iter().any(f);
    let mut free = vec![Param::MuCased];
    if options.separate {
        free.push(Param::MuOpen);
    }
    if options.fit_block_weight {
        free.push(Param::Block);
    }
    if options.efficiency == Efficiency::Fitted {
        if has(&|b| b.operation == HookLoadOperation::PickUp) {
            free.push(Param::EffOut);
        }
        if has(&|b| b.operation != HookLoadOperation::PickUp) {
            free.push(Param::EffIn);
        }
    }
    free
}

/// Sum of squared residuals (N²).
fn ssr(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum::<f64>()
}

/// The least-squares problem of one fit: the bins, their weights `sqrt(n_i)` and the free
/// parameters.
struct Problem<'a> {
    /// The bins fitted.
    bins: &'a [FitBin],
    /// Per bin: `sqrt(count)`.
    weights: Vec<f64>,
    /// The free parameters, in Jacobian column order.
    free: Vec<Param>,
    /// Separate cased and open-hole factors (else μ_open follows μ_cased).
    separate: bool,
    /// WOB of sliding bins (N).
    wob_n: f64,
    /// Counts the solves.
    counter: &'a SolveCounter,
}

impl Problem<'_> {
    /// Without `separate`, sets μ_open to μ_cased (one μ everywhere).
    fn sync(&self, p: &mut HookLoadParams) {
        if !self.separate {
            p.mu_open = p.mu_cased;
        }
    }

    /// Weighted residuals `sqrt(n_i)·(H_i − median_i)` at `p` (N); one solve per bin.
    fn residuals(&self, p: &HookLoadParams) -> Vec<f64> {
        self.bins
            .par_iter()
            .zip(&self.weights)
            .map(|(b, w)| w * (bin_hook_load_n(b, p, self.wob_n, self.counter) - b.measured_n))
            .collect()
    }

    /// Levenberg–Marquardt from `p`: at most 60 damped Gauss–Newton steps, each trying up to
    /// 12 dampings. Returns the optimum, its residuals, their SSR and the iterations taken.
    fn minimise(&self, mut p: HookLoadParams) -> (HookLoadParams, Vec<f64>, f64, usize) {
        let mut r = self.residuals(&p);
        let mut cost = ssr(&r);
        let mut lambda = 1e-3;
        let mut iterations = 0;
        let mut j = self.jacobian(&p, &r);
        for _ in 0..60 {
            iterations += 1;
            let jtj = j.transpose() * &j;
            let g = j.transpose() * DVector::from_column_slice(&r);
            let mut improved = false;
            for _ in 0..12 {
                let Some(q) = self.damped_step(&p, &jtj, &g, lambda) else {
                    lambda *= 10.0;
                    continue;
                };
                let rq = self.residuals(&q);
                let cq = ssr(&rq);
                if cq < cost {
                    let converged = cost - cq <= 1e-12 * cost.max(1e-30);
                    p = q;
                    r = rq;
                    cost = cq;
                    lambda = (lambda * 0.3).max(1e-9);
                    improved = !converged;
                    break;
                }
                lambda *= 10.0;
            }
            if !improved {
                break;
            }
            j = self.jacobian(&p, &r);
        }
        (p, r, cost, iterations)
    }

    /// The parameters one step from `p` with damping `lambda`: solves
    /// `(JᵀJ + λ·diag(JᵀJ))·δ = −g` and clamps each parameter to its range; `None` when singular.
    fn damped_step(
        &self,
        p: &HookLoadParams,
        jtj: &DMatrix<f64>,
        g: &DVector<f64>,
        lambda: f64,
    ) -> Option<HookLoadParams> {
        let mut a = jtj.clone();
        for k in 0..self.free.len() {
            a[(k, k)] += lambda * jtj[(k, k)].max(1e-30);
        }
        let step = a.lu().solve(&(-g))?;
        let mut q = *p;
        for (k, &param) in self.free.iter().enumerate() {
            param.set(&mut q, param.get(p) + step[k]);
        }
        self.sync(&mut q);
        Some(q)
    }

    /// Jacobian of the weighted residuals `r` at `p`, columns in `free` order.
    fn jacobian(&self, p: &HookLoadParams, r: &[f64]) -> DMatrix<f64> {
        let mut j = DMatrix::zeros(self.bins.len(), self.free.len());
        for (c, &param) in self.free.iter().enumerate() {
            let column: Vec<f64> = match param {
                Param::MuCased | Param::MuOpen => self.mu_column(param, p, r),
                Param::Block => self
                    .bins
                    .iter()
                    .zip(&self.weights)
                    .map(|(b, w)| w * efficiency_of(p, b.operation))
                    .collect(),
                Param::EffOut | Param::EffIn => self.efficiency_column(param, p, r),
            };
            for (i, v) in column.into_iter().enumerate() {
                j[(i, c)] = v;
            }
        }
        j
    }

    /// Derivative of the residuals in a friction factor by a forward difference of 1e-4
    /// (backward where the bound stops the forward step); one solve per bin.
    fn mu_column(&self, param: Param, p: &HookLoadParams, r: &[f64]) -> Vec<f64> {
        let h = 1e-4;
        let mut q = *p;
        param.set(&mut q, param.get(p) + h);
        self.sync(&mut q);
        let step = param.get(&q) - param.get(p);
        let (q, step) = if step.abs() < 0.5 * h {
            param.set(&mut q, param.get(p) - h);
            self.sync(&mut q);
            (q, param.get(&q) - param.get(p))
        } else {
            (q, step)
        };
        self.residuals(&q)
            .iter()
            .zip(r)
            .map(|(a, b)| (a - b) / step)
            .collect()
    }

    /// Exact derivative of the residuals in the hook-load factor `param` of one direction:
    /// `H_i / e` (weighted) for bins of that direction, 0 for the others.
    fn efficiency_column(&self, param: Param, p: &HookLoadParams, r: &[f64]) -> Vec<f64> {
        self.bins
            .iter()
            .zip(&self.weights)
            .zip(r)
            .map(|((b, w), ri)| {
                let e = efficiency_of(p, b.operation);
                let matches =
                    (b.operation == HookLoadOperation::PickUp) == (param == Param::EffOut);
                if matches {
                    (ri / w + b.measured_n) / e * w
                } else {
                    0.0
                }
            })
            .collect()
    }
}

/// Standard errors and the correlation matrix from `JᵀJ` (NaN where singular).
fn covariance(j: &DMatrix<f64>, cost: f64, bins: &[FitBin]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let p = j.ncols();
    let points: usize = bins.iter().map(|b| b.count).sum();
    let dof = points.saturating_sub(p).max(1) as f64;
    let sigma2 = cost / dof;
    match (j.transpose() * j).try_inverse() {
        Some(inv) => {
            let se: Vec<f64> = (0..p).map(|k| (inv[(k, k)] * sigma2).sqrt()).collect();
            let corr = (0..p)
                .map(|a| {
                    (0..p)
                        .map(|b| inv[(a, b)] / (inv[(a, a)] * inv[(b, b)]).sqrt())
                        .collect()
                })
                .collect();
            (se, corr)
        }
        None => (vec![f64::NAN; p], vec![vec![f64::NAN; p]; p]),
    }
}

/// Bins of one group of (md, hook load, line) samples with their meshes; depths the string
/// cannot reach come back separately.
pub fn fit_bins(
    scenario: &Scenario,
    group: usize,
    operation: HookLoadOperation,
    samples: &[(f64, f64, u64)],
    bin_width_m: f64,
) -> (Vec<FitBin>, Vec<(f64, u64)>) {
    let bins = bin_by_depth(samples, bin_width_m);
    let built: Vec<(DepthBin, Option<Mesh>)> = bins
        .into_par_iter()
        .map(|b| {
            let mesh = scenario.mesh_at_bit_depth(b.md_m);
            (b, mesh)
        })
        .collect();
    let mut fit = Vec::new();
    let mut unreachable = Vec::new();
    for (b, mesh) in built {
        match mesh {
            Some(mesh) => {
                let cased = cased_mask(scenario, &mesh);
                fit.push(FitBin {
                    group,
                    operation,
                    md_m: b.md_m,
                    measured_n: b.hook_load_n,
                    count: b.count,
                    line: b.line,
                    mesh,
                    cased,
                });
            }
            None => unreachable.push((b.md_m, b.line)),
        }
    }
    (fit, unreachable)
}

/// Per element: inside casing (by its mid-depth)?
pub(super) fn cased_mask(scenario: &Scenario, mesh: &Mesh) -> Vec<bool> {
    (0..mesh.elements())
        .map(|e| scenario.wellbore.is_cased_at(mesh.element_mid_md_m(e)))
        .collect()
}
