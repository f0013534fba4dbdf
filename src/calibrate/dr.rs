//! Dieterich–Ruina steady-state law fitted to the steady-sliding lab table (MODEL.md Section 6
//! law 2, Section 12).
//!
//! Least squares on μ. The law is linear in μ*, a and b, so for given (c, V*, ε) those three
//! are solved exactly (variable projection; with the sign constraint, by trying every active
//! set of a ≥ 0, b ≥ 0); Nelder–Mead searches the nonlinear parameters from a deterministic
//! grid of starts, then a Nelder–Mead polish over all free parameters with restarts.
//! Constraints by reparameterising: `c = exp(θ)` within [1e-4, 1e4], `V* = exp(θ)`,
//! `ε = θ²`, and `a = α²`, `b = β²` when sign-constrained.
//!
//! **What the lab table determines.** On 0.3–2.1 mm/s the steady-sliding table fixes little
//! more than a level and a log-slope: the RMSE changes by under 1 % as c goes from 1e-4 to
//! 1e4, and any function of velocity alone leaves RMSE 0.0053 (the scatter between loads at
//! one velocity). Unconstrained least squares slides along a valley to c → 0 with a, b → −∞
//! (their difference and b·c finite), a log-plus-linear curve that turns negative above
//! about 30 mm/s. **Decision**: by default a ≥ 0 and b ≥ 0 (the rate-and-state direct and
//! evolution effects) and c is searched in [1e-4, 1e4]; on the lab table that gives a = 0,
//! b ≈ 0.033 and c at its lower bound (a pure log law, `DrFit::c_at_bound` is set), RMSE
//! 0.00565 against the paper's 0.01145. The paper's a and b cannot be recovered from this table.

use super::error::{check_positive_fields, CalibrationError};
use super::fit_quality::{abscissae, r_squared, rmse, sum_squared_error};
use super::lab_data::SlidingPoint;
use super::toml_fragment::toml_float;
use crate::friction::DieterichRuina;
use crate::solve::{linear_least_squares, minimize, MinimizeOptions};

/// Search range of c (dimensionless).
const C_RANGE: (f64, f64) = (1e-4, 1e4);
/// Search range of V* (mm/s) when it is free.
const V_STAR_RANGE_MM_S: (f64, f64) = (1e-6, 1e6);

/// Options of [`fit_dieterich_ruina`] (MODEL.md Section 6, law 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrFitOptions {
    /// Fit V* (mm/s) too. By default it stays at `start.v_star_mm_s`. Note that V* is not
    /// identifiable on its own: `μ*`, `c` and `V*` enter only through `μ* + (b − a)·ln V*`
    /// and `c/V*`, so freeing V* never lowers the RMSE; it returns one of a family of
    /// equivalent parameter sets.
    pub free_v_star: bool,
    /// Fit ε (mm/s) too (kept ≥ 0). By default it stays at `start.eps_mm_s`.
    pub free_eps: bool,
    /// Starting law, and the fixed values of V* and ε when they are not free.
    pub start: DieterichRuina,
    /// Keep a ≥ 0 and b ≥ 0 (default `true`, see the module documentation: without it the lab
    /// table drives a and b to large negative values and the law negative at high speed).
    pub sign_constrained: bool,
}

impl Default for DrFitOptions {
    /// V* = 0.3 mm/s and ε = 0.1 mm/s fixed, a, b ≥ 0, starting from the paper's law.
    fn default() -> Self {
        DrFitOptions {
            free_v_star: false,
            free_eps: false,
            start: DieterichRuina::PAPER,
            sign_constrained: true,
        }
    }
}

/// A Dieterich–Ruina law fitted to steady-sliding lab data (MODEL.md Section 12).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DrFit {
    /// The fitted law (velocities in mm/s).
    #[serde(serialize_with = "super::serde_laws::dieterich_ruina")]
    pub law: DieterichRuina,
    /// Root-mean-square error of the fitted μ against the lab μ (dimensionless).
    pub rmse: f64,
    /// Coefficient of determination of the fit (dimensionless).
    pub r_squared: f64,
    /// Number of lab points fitted.
    pub n_points: usize,
    /// RMSE of [`DieterichRuina::PAPER`] on the same points (dimensionless), for comparison.
    pub paper_rmse: f64,
    /// Whether V* was fitted.
    pub free_v_star: bool,
    /// Whether ε was fitted.
    pub free_eps: bool,
    /// Whether a ≥ 0 and b ≥ 0 were imposed.
    pub sign_constrained: bool,
    /// Whether c ended at an edge of its search range [1e-4, 1e4]: the data would pull it
    /// further (on the lab table, towards 0: a pure log law).
    pub c_at_bound: bool,
    /// The points fitted.
    pub points: Vec<SlidingPoint>,
}

impl DrFit {
    /// A TOML `[friction.dr]` table with the fitted parameters, to paste into a scenario
    /// (MODEL.md Section 6 names; velocities in mm/s).
    pub fn scenario_fragment(&self) -> String {
        let l = &self.law;
        format!(
            "# Dieterich-Ruina law fitted to {} lab points: RMSE {} (paper parameters: {})\n\
             [friction.dr]\nmu_star = {}\nv_star_mm_s = {}\na = {}\nb = {}\nc = {}\neps_mm_s = {}\n",
            self.n_points,
            toml_float(self.rmse, 4),
            toml_float(self.paper_rmse, 4),
            toml_float(l.mu_star, 6),
            toml_float(l.v_star_mm_s, 6),
            toml_float(l.a, 6),
            toml_float(l.b, 6),
            toml_float(l.c, 6),
            toml_float(l.eps_mm_s, 6),
        )
    }

    /// `n` points `(velocity mm/s, μ)` of the fitted law, evenly spaced over the lab
    /// velocities' range.
    pub fn curve(&self, n: usize) -> Vec<(f64, f64)> {
        let (lo, hi) = range(self.points.iter().map(|p| p.velocity_mm_s));
        abscissae(lo, hi, n, false)
            .into_iter()
            .map(|v| (v, self.law.mu_mm_s(v)))
            .collect()
    }

    /// The lab points as `(velocity mm/s, μ)`.
    pub fn data_points(&self) -> Vec<(f64, f64)> {
        self.points
            .iter()
            .map(|p| (p.velocity_mm_s, p.mu))
            .collect()
    }
}

/// RMSE (dimensionless) of a Dieterich–Ruina law's μ against lab points (MODEL.md Section 12).
pub fn dieterich_ruina_rmse(law: &DieterichRuina, points: &[SlidingPoint]) -> f64 {
    let (predicted, measured) = predictions(law, points);
    rmse(&predicted, &measured)
}

/// Fits μ*, a, b, c (and V*, ε on request) of the Dieterich–Ruina steady-state law to
/// steady-sliding lab points by least squares on μ (MODEL.md Section 6 law 2, Section 12).
///
/// Errors on non-finite or non-positive velocities, loads or μ, an invalid starting law, or
/// fewer distinct velocities than free parameters.
pub fn fit_dieterich_ruina(
    points: &[SlidingPoint],
    options: DrFitOptions,
) -> Result<DrFit, CalibrationError> {
    validate_points(points)?;
    validate_start(&options.start)?;
    let free = 4 + usize::from(options.free_v_star) + usize::from(options.free_eps);
    let distinct = distinct_count(points.iter().map(|p| p.velocity_mm_s));
    if distinct < free {
        return Err(CalibrationError::TooFewPoints {
            law: "the Dieterich-Ruina law",
            parameters: free,
            needed: free,
            got: distinct,
            abscissa: "velocities",
        });
    }
    let layout = Layout {
        start: options.start,
        free_v_star: options.free_v_star,
        free_eps: options.free_eps,
        sign_constrained: options.sign_constrained,
    };

    // Stage 1: variable projection over the nonlinear parameters from a grid of starts.
    let projected = |theta: &[f64]| {
        let (c, v_star, eps) = layout.nonlinear(theta);
        project(points, c, v_star, eps, layout.sign_constrained)
            .map_or(f64::INFINITY, |(_, sse)| sse)
    };
    let starts = layout.nonlinear_starts();
    let stage1 = minimize(
        &projected,
        &starts,
        &layout.nonlinear_step(),
        MinimizeOptions::default(),
    )?;
    let (c, v_star, eps) = layout.nonlinear(&stage1.params);
    let (linear, _) = project(points, c, v_star, eps, layout.sign_constrained)
        .ok_or_else(|| optimizer("singular fit"))?;

    // Stage 2: polish over all free parameters at once.
    let full_cost = |p: &[f64]| {
        let (predicted, measured) = predictions(&layout.full(p), points);
        sum_squared_error(&predicted, &measured)
    };
    let mut full_start = layout.linear_to_search(linear);
    full_start.extend_from_slice(&stage1.params);
    let mut step = vec![0.01, 0.01, 0.01];
    step.extend(layout.nonlinear_step());
    let stage2 = minimize(&full_cost, &[full_start], &step, MinimizeOptions::default())?;
    // The polish starts at the projected optimum, so it can only improve on it.
    let law = layout.full(&stage2.params);
    let c_at_bound = [C_RANGE.0, C_RANGE.1]
        .iter()
        .any(|bound| (law.c / bound).ln().abs() < 1e-3);

    let (predicted, measured) = predictions(&law, points);
    if predicted.iter().any(|p| !p.is_finite()) {
        return Err(optimizer("the fitted law is not finite on the data"));
    }
    Ok(DrFit {
        law,
        rmse: rmse(&predicted, &measured),
        r_squared: r_squared(&predicted, &measured),
        n_points: points.len(),
        paper_rmse: dieterich_ruina_rmse(&DieterichRuina::PAPER, points),
        free_v_star: options.free_v_star,
        free_eps: options.free_eps,
        sign_constrained: options.sign_constrained,
        c_at_bound,
        points: points.to_vec(),
    })
}

/// Which parameters are free and how the search vectors map to a law.
///
/// Nonlinear vector: `[ln c, (ln V*), (√ε)]`; full vector: `[μ*, a, b, ln c, (ln V*), (√ε)]`
/// with `a`, `b` as `√a`, `√b` when sign-constrained.
struct Layout {
    start: DieterichRuina,
    free_v_star: bool,
    free_eps: bool,
    sign_constrained: bool,
}

impl Layout {
    fn nonlinear(&self, theta: &[f64]) -> (f64, f64, f64) {
        let mut it = theta.iter().copied();
        let c = bounded_exp(it.next().unwrap_or(0.0), C_RANGE);
        let v_star = if self.free_v_star {
            bounded_exp(it.next().unwrap_or(0.0), V_STAR_RANGE_MM_S)
        } else {
            self.start.v_star_mm_s
        };
        let eps = if self.free_eps {
            it.next().map_or(0.0, |s| s * s)
        } else {
            self.start.eps_mm_s
        };
        (c, v_star, eps)
    }

    fn full(&self, p: &[f64]) -> DieterichRuina {
        let (c, v_star_mm_s, eps_mm_s) = self.nonlinear(p.get(3..).unwrap_or(&[]));
        let coefficient = |x: f64| if self.sign_constrained { x * x } else { x };
        DieterichRuina {
            mu_star: p.first().copied().unwrap_or(f64::NAN),
            a: coefficient(p.get(1).copied().unwrap_or(f64::NAN)),
            b: coefficient(p.get(2).copied().unwrap_or(f64::NAN)),
            c,
            v_star_mm_s,
            eps_mm_s,
        }
    }

    /// `[μ*, a, b]` from the projection, in the full search vector's parameterisation.
    fn linear_to_search(&self, linear: [f64; 3]) -> Vec<f64> {
        if self.sign_constrained {
            vec![
                linear[0],
                linear[1].max(0.0).sqrt(),
                linear[2].max(0.0).sqrt(),
            ]
        } else {
            linear.to_vec()
        }
    }

    fn nonlinear_step(&self) -> Vec<f64> {
        let mut step = vec![1.0];
        if self.free_v_star {
            step.push(0.5);
        }
        if self.free_eps {
            step.push(0.1);
        }
        step
    }

    /// Deterministic grid: c over its eight decades (and the start's c), ε at the start and at
    /// 1 mm/s.
    fn nonlinear_starts(&self) -> Vec<Vec<f64>> {
        let mut cs = vec![self.start.c.clamp(C_RANGE.0, C_RANGE.1)];
        cs.extend([1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0, 1e2, 1e3, 1e4]);
        let eps_starts = if self.free_eps {
            vec![self.start.eps_mm_s.sqrt(), 1.0]
        } else {
            vec![f64::NAN]
        };
        let mut starts = Vec::new();
        for c in &cs {
            for s in &eps_starts {
                let mut theta = vec![c.ln()];
                if self.free_v_star {
                    theta.push(self.start.v_star_mm_s.ln());
                }
                if self.free_eps {
                    theta.push(*s);
                }
                starts.push(theta);
            }
        }
        starts
    }
}

fn bounded_exp(x: f64, range: (f64, f64)) -> f64 {
    x.clamp(range.0.ln(), range.1.ln()).exp()
}

/// For fixed c, V*, ε, the exact least-squares μ*, a, b (with `sign_constrained`, subject to
/// a ≥ 0, b ≥ 0) and the resulting sum of squares. The law is linear in (μ*, a, b), so its
/// design columns are the law itself evaluated with unit coefficients. The constrained
/// optimum is the best feasible unconstrained solution over the four active sets.
fn project(
    points: &[SlidingPoint],
    c: f64,
    v_star: f64,
    eps: f64,
    sign_constrained: bool,
) -> Option<([f64; 3], f64)> {
    let unit = |mu_star, a, b| DieterichRuina {
        mu_star,
        a,
        b,
        c,
        v_star_mm_s: v_star,
        eps_mm_s: eps,
    };
    let basis = [
        unit(1.0, 0.0, 0.0),
        unit(0.0, 1.0, 0.0),
        unit(0.0, 0.0, 1.0),
    ];
    let design: Vec<Vec<f64>> = points
        .iter()
        .map(|p| basis.iter().map(|l| l.mu_mm_s(p.velocity_mm_s)).collect())
        .collect();
    if design.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    let y: Vec<f64> = points.iter().map(|p| p.mu).collect();
    // Which of a, b are free in each active set.
    let active_sets: &[[bool; 2]] = if sign_constrained {
        &[[true, true], [false, true], [true, false], [false, false]]
    } else {
        &[[true, true]]
    };
    let mut best: Option<([f64; 3], f64)> = None;
    for free in active_sets {
        let keep = [true, free[0], free[1]];
        let sub: Vec<Vec<f64>> = design
            .iter()
            .map(|row| {
                row.iter()
                    .zip(keep)
                    .filter(|(_, k)| *k)
                    .map(|(x, _)| *x)
                    .collect()
            })
            .collect();
        let Some(x) = linear_least_squares(&sub, &y) else {
            continue;
        };
        let mut values = x.into_iter();
        let mut coefficients = [0.0; 3];
        for (slot, k) in coefficients.iter_mut().zip(keep) {
            if k {
                *slot = values.next().unwrap_or(f64::NAN);
            }
        }
        if sign_constrained && (coefficients[1] < 0.0 || coefficients[2] < 0.0) {
            continue;
        }
        let law = unit(coefficients[0], coefficients[1], coefficients[2]);
        let (predicted, measured) = predictions(&law, points);
        let sse = sum_squared_error(&predicted, &measured);
        if sse.is_finite() && best.as_ref().is_none_or(|(_, b)| sse < *b) {
            best = Some((coefficients, sse));
        }
    }
    best
}

fn predictions(law: &DieterichRuina, points: &[SlidingPoint]) -> (Vec<f64>, Vec<f64>) {
    points
        .iter()
        .map(|p| (law.mu_mm_s(p.velocity_mm_s), p.mu))
        .unzip()
}

fn validate_points(points: &[SlidingPoint]) -> Result<(), CalibrationError> {
    for (index, p) in points.iter().enumerate() {
        check_positive_fields(
            index,
            &[
                ("velocity_mm_s", p.velocity_mm_s),
                ("normal_load_n", p.normal_load_n),
                ("mu", p.mu),
            ],
        )?;
    }
    Ok(())
}

fn validate_start(start: &DieterichRuina) -> Result<(), CalibrationError> {
    let positive = [
        ("start.v_star_mm_s", start.v_star_mm_s),
        ("start.c", start.c),
    ];
    for (option, value) in positive {
        if !(value.is_finite() && value > 0.0) {
            return Err(CalibrationError::InvalidOption {
                option,
                expected: "a positive finite number",
                value,
            });
        }
    }
    if !(start.eps_mm_s.is_finite() && start.eps_mm_s >= 0.0) {
        return Err(CalibrationError::InvalidOption {
            option: "start.eps_mm_s",
            expected: "a finite number >= 0",
            value: start.eps_mm_s,
        });
    }
    Ok(())
}

/// Number of distinct values (exact comparison) in a sequence of finite numbers.
pub(crate) fn distinct_count(values: impl Iterator<Item = f64>) -> usize {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v.len()
}

/// (min, max) of a sequence; (0, 0) when empty.
pub(crate) fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values
        .fold(None, |acc: Option<(f64, f64)>, x| {
            Some(acc.map_or((x, x), |(lo, hi)| (lo.min(x), hi.max(x))))
        })
        .unwrap_or((0.0, 0.0))
}

fn optimizer(message: &str) -> CalibrationError {
    CalibrationError::Optimizer {
        law: "Dieterich-Ruina",
        message: message.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn synthetic(law: &DieterichRuina) -> Vec<SlidingPoint> {
        abscissae(0.05, 20.0, 25, true)
            .into_iter()
            .map(|v| SlidingPoint {
                normal_load_n: 30.0,
                velocity_mm_s: v,
                mu: law.mu_mm_s(v),
            })
            .collect()
    }

    #[test]
    fn projection_is_exact_at_the_true_nonlinear_parameters() {
        let law = DieterichRuina {
            mu_star: 0.3,
            a: 0.02,
            b: 0.05,
            c: 0.2,
            ..DieterichRuina::PAPER
        };
        let (x, sse) = project(&synthetic(&law), 0.2, 0.3, 0.1, true).unwrap();
        assert!(sse < 1e-28, "{sse}");
        assert!((x[0] - 0.3).abs() < 1e-12 && (x[1] - 0.02).abs() < 1e-12);
    }

    #[test]
    fn too_few_distinct_velocities() {
        let p = SlidingPoint {
            normal_load_n: 20.0,
            velocity_mm_s: 1.0,
            mu: 0.3,
        };
        let err = fit_dieterich_ruina(&[p; 10], DrFitOptions::default()).unwrap_err();
        assert!(matches!(err, CalibrationError::TooFewPoints { got: 1, .. }));
    }
}
