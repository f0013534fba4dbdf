//! Validation of the model against a measured hook-load log, for every friction scheme
//! (MODEL.md Sections 6, 8 and 11): the predicted hook load at the measured depths (or
//! over the measured time series), and the paper's metrics.
//!
//! **Predictions.** Hook load means the axial force at node 0 (the surface) plus the block
//! weight, as in `static` and `calibrate friction-factor`.
//! - `coulomb`: the static soft-string state sliding with the scenario's WOB and the
//!   wellbore's cased/open-hole factors (the classic torque-and-drag prediction).
//! - the dynamic schemes: the mean hook load of a reduced-time run (MODEL.md Section 8) at
//!   the scenario's HOT setting. The run's hook load is the top element's tension; the static
//!   difference between node 0 and the top element (half its buoyed weight, ~0.5 kN) is
//!   added so every scheme predicts the same quantity.
//!
//! **Against depth** (every sample has a bit depth): at each compared depth the string is
//! rebuilt with the bit there (the top section shortened or lengthened, the HOT at its
//! distance from the bit). Dynamic runs are slow, so at most `max_points` samples are
//! compared, evenly spaced in file order (first and last included); all schemes use the same
//! samples. Runs go in parallel (rayon) and are collected in a fixed order, so the result
//! does not depend on the thread count.
//!
//! **Time series** (times and no depths, at the scenario's bit depth): the rig samples hook
//! load at ~1 Hz, far below the HOT frequency, so a sample is compared with the model's mean
//! hook load: every measured sample's prediction is the simulated mean. MRE and RMSE then
//! include the measured scatter; the measured and simulated standard deviations are reported
//! side by side.
//!
//! **Metrics** (the paper's, MODEL.md Section 11): `MRE = (1/n)·Σ|pred − meas|/meas`,
//! `RMSE = sqrt((1/n)·Σ(pred − meas)²)` (N).

use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::{evaluate, BitDepthOutOfRange};
use crate::calibrate::{mean_relative_error, rmse};
use crate::dynamics::{FrictionScheme, RunSpec};
use crate::job::{JobContext, Termination};
use crate::measured::{LogKind, MeasuredLog, MeasuredPoint};
use crate::scenario::Scenario;
use crate::statics::{solve, TripMode};

/// Options of [`validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct ValidateOptions {
    /// Most samples compared against depth (≥ 1); default 10.
    pub max_points: usize,
    /// Schemes to evaluate, in report order; default [`FrictionScheme::ALL`].
    pub schemes: Vec<FrictionScheme>,
}

impl Default for ValidateOptions {
    fn default() -> Self {
        ValidateOptions {
            max_points: 10,
            schemes: FrictionScheme::ALL.to_vec(),
        }
    }
}

/// One compared sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ValidationPoint {
    /// Bit depth (m MD), for a log against depth.
    pub md_m: Option<f64>,
    /// Time (s), for a time series.
    pub time_s: Option<f64>,
    /// Measured hook load (N).
    pub measured_n: f64,
    /// Predicted hook load (N).
    pub predicted_n: f64,
}

/// One scheme's predictions and metrics.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SchemeValidation {
    /// The friction scheme.
    pub scheme: FrictionScheme,
    /// How the prediction was made.
    pub method: &'static str,
    /// Mean relative error (dimensionless); `None` when a run failed.
    pub mre: Option<f64>,
    /// Root-mean-square error (N); `None` when a run failed.
    pub rmse_n: Option<f64>,
    /// Simulated hook-load standard deviation in the averaging window (N), time series only.
    pub predicted_std_n: Option<f64>,
    /// The compared samples (empty when a run failed).
    pub points: Vec<ValidationPoint>,
    /// Why a run failed, if one did.
    pub error: Option<String>,
    /// Distinct warnings of the runs (calibration range, numerics).
    pub warnings: Vec<String>,
}

/// The validation of a scenario against a measured log.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Validation {
    /// The measured file.
    pub source: String,
    /// Against depth or a time series.
    pub kind: LogKind,
    /// Samples in the log.
    pub measured_points: usize,
    /// Samples compared per scheme.
    pub compared_points: usize,
    /// Bit depth of a time series (m MD): the scenario's.
    pub bit_md_m: Option<f64>,
    /// Mean of the compared measured hook loads (N).
    pub measured_mean_n: f64,
    /// Standard deviation of the compared measured hook loads (N).
    pub measured_std_n: f64,
    /// What "hook load" means here.
    pub hook_load_definition: &'static str,
    /// Per scheme, in the order asked.
    pub schemes: Vec<SchemeValidation>,
    /// Whether every run ran, or the stop flag ended the validation (a scheme with a run not
    /// made has the error [`NOT_RUN`]).
    #[serde(rename = "interrupted")]
    pub termination: Termination,
}

/// The error of a scheme whose runs the stop flag cut short.
pub const NOT_RUN: &str = "not run: interrupted";

/// Why a validation could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ValidateError {
    /// `max_points` is 0 or no scheme was asked for.
    #[error("invalid validation option: {0}")]
    BadOption(String),
    /// The string cannot be built with the bit at a measured depth.
    #[error(transparent)]
    DepthOutOfRange(#[from] crate::analysis::BitDepthOutOfRange),
}

/// Definition of the hook load in every prediction.
pub const HOOK_LOAD_DEFINITION: &str = "axial force at node 0 (the surface) plus the block weight; dynamic schemes: mean over the averaging window of a reduced-time run at the scenario's HOT setting";

/// Indices of at most `max` samples out of `n`, evenly spaced, first and last included.
pub fn subset_indices(n: usize, max: usize) -> Vec<usize> {
    match max {
        _ if n <= max => (0..n).collect(),
        0 => Vec::new(),
        1 => vec![0],
        _ => {
            let mut v: Vec<usize> = (0..max)
                .map(|i| ((i * (n - 1)) as f64 / (max - 1) as f64).round() as usize)
                .collect();
            v.dedup();
            v
        }
    }
}

/// Validates `scenario` against `log` for each scheme of `options` (see the module
/// documentation for the rules). `ctx` is told after each run (stage "validating", runs of
/// schemes × depths) and its stop flag is polled before each: once set, no new run starts
/// and the validation is `Termination::Interrupted`.
pub fn validate(
    scenario: &Scenario,
    log: &MeasuredLog,
    options: &ValidateOptions,
    ctx: &JobContext,
) -> Result<Validation, ValidateError> {
    if options.max_points == 0 {
        return Err(ValidateError::BadOption(
            "at least one sample must be compared".to_string(),
        ));
    }
    if options.schemes.is_empty() {
        return Err(ValidateError::BadOption(
            "no friction scheme to validate".to_string(),
        ));
    }
    let kind = log.kind();
    let samples: Vec<MeasuredPoint> = match kind {
        LogKind::Depth => subset_indices(log.points.len(), options.max_points)
            .into_iter()
            .map(|i| log.points[i])
            .collect(),
        LogKind::Time => log.points.clone(),
    };
    // The bit depth of each run: one per sample against depth, the scenario's for a series.
    let depths: Vec<(f64, u64)> = match kind {
        LogKind::Depth => samples
            .iter()
            .map(|p| (p.md_m.unwrap_or(f64::NAN), p.line))
            .collect(),
        LogKind::Time => vec![(scenario.operation.bit_md_m, 0)],
    };
    let scenarios = depths
        .iter()
        .map(|&(md, line)| scenario_at_depth(scenario, md, line, &log.source))
        .collect::<Result<Vec<_>, _>>()?;
    let jobs: Vec<(FrictionScheme, usize)> = options
        .schemes
        .iter()
        .flat_map(|&s| (0..scenarios.len()).map(move |i| (s, i)))
        .collect();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let outcomes: Vec<Result<Prediction, String>> = jobs
        .par_iter()
        .map(|&(scheme, i)| {
            if ctx.stopped() {
                return Err(NOT_RUN.to_string());
            }
            let outcome = predict(&scenarios[i], scheme);
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            ctx.report("validating", n, jobs.len());
            outcome
        })
        .collect();
    let measured: Vec<f64> = samples.iter().map(|p| p.hook_load_n).collect();
    let schemes = options
        .schemes
        .iter()
        .enumerate()
        .map(|(k, &scheme)| {
            let runs = &outcomes[k * scenarios.len()..(k + 1) * scenarios.len()];
            scheme_validation(scheme, runs, &samples, &measured, kind)
        })
        .collect();
    let (mean, std) = mean_std(&measured);
    Ok(Validation {
        source: log.source.clone(),
        kind,
        measured_points: log.points.len(),
        compared_points: samples.len(),
        bit_md_m: (kind == LogKind::Time).then_some(scenario.operation.bit_md_m),
        measured_mean_n: mean,
        measured_std_n: std,
        hook_load_definition: HOOK_LOAD_DEFINITION,
        schemes,
        termination: ctx.termination(),
    })
}

/// One run's prediction.
struct Prediction {
    mean_n: f64,
    std_n: Option<f64>,
    warnings: Vec<String>,
}

fn scheme_validation(
    scheme: FrictionScheme,
    runs: &[Result<Prediction, String>],
    samples: &[MeasuredPoint],
    measured: &[f64],
    kind: LogKind,
) -> SchemeValidation {
    let method = if scheme == FrictionScheme::Coulomb {
        "static soft-string, sliding with WOB"
    } else {
        "mean hook load of a reduced-time dynamic run"
    };
    let mut warnings: Vec<String> = Vec::new();
    for w in runs.iter().flatten().flat_map(|r| &r.warnings) {
        if !warnings.contains(w) {
            warnings.push(w.clone());
        }
    }
    let empty = |error: String| SchemeValidation {
        scheme,
        method,
        mre: None,
        rmse_n: None,
        predicted_std_n: None,
        points: Vec::new(),
        error: Some(error),
        warnings: warnings.clone(),
    };
    let predictions: Vec<&Prediction> = match runs
        .iter()
        .map(Result::as_ref)
        .collect::<Result<Vec<_>, _>>()
    {
        Ok(p) => p,
        Err(e) => return empty(e.to_string()),
    };
    let predicted: Vec<f64> = match kind {
        LogKind::Depth => predictions.iter().map(|p| p.mean_n).collect(),
        LogKind::Time => vec![predictions[0].mean_n; samples.len()],
    };
    let points = samples
        .iter()
        .zip(&predicted)
        .map(|(s, &predicted_n)| ValidationPoint {
            md_m: s.md_m,
            time_s: s.time_s,
            measured_n: s.hook_load_n,
            predicted_n,
        })
        .collect();
    SchemeValidation {
        scheme,
        method,
        mre: Some(mean_relative_error(&predicted, measured)),
        rmse_n: Some(rmse(&predicted, measured)),
        predicted_std_n: (kind == LogKind::Time).then(|| predictions[0].std_n.unwrap_or(0.0)),
        points,
        error: None,
        warnings,
    }
}

/// The scenario with the bit at `md_m`: the top section shortened or lengthened (the rule of
/// [`Scenario::mesh_at_bit_depth`]), the HOT at its distance from the bit.
fn scenario_at_depth(
    scenario: &Scenario,
    md_m: f64,
    line: u64,
    source: &str,
) -> Result<Scenario, ValidateError> {
    let out_of_range = || BitDepthOutOfRange::new(scenario, source, line, md_m).into();
    if scenario.mesh_at_bit_depth(md_m).is_none() {
        return Err(out_of_range());
    }
    scenario.at_bit_depth(md_m).ok_or_else(out_of_range)
}

/// The predicted hook load of one scheme on a scenario (see the module documentation).
fn predict(scenario: &Scenario, scheme: FrictionScheme) -> Result<Prediction, String> {
    let mut s = scenario.clone();
    s.friction.scheme = scheme;
    let block = s.operation.block_weight_n;
    let mesh = s.mesh().map_err(|e| e.to_string())?;
    let state = solve(
        &mesh,
        &s.element_mu(&mesh),
        TripMode::Sliding {
            wob_n: s.operation.wob_n,
        },
        None,
    );
    if scheme == FrictionScheme::Coulomb {
        return Ok(Prediction {
            mean_n: state.hook_load_n(block),
            std_n: None,
            warnings: Vec::new(),
        });
    }
    let result = evaluate(&s, s.hot.setting, &RunSpec::reduced(&s))
        .map_err(|e| format!("{scheme} at bit depth {:.1} m: {e}", s.operation.bit_md_m))?;
    let node0_offset = state.hook_load_n(0.0) - state.top_element_tension_n();
    Ok(Prediction {
        mean_n: result.hook_load.mean + node0_offset + block,
        std_n: Some(result.hook_load.std),
        warnings: result.warnings,
    })
}

fn mean_std(values: &[f64]) -> (f64, f64) {
    let n = values.len().max(1) as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
    (mean, var.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subsets_are_even_and_include_both_ends() {
        assert_eq!(subset_indices(5, 10), vec![0, 1, 2, 3, 4]);
        assert_eq!(subset_indices(11, 3), vec![0, 5, 10]);
        assert_eq!(subset_indices(100, 1), vec![0]);
        let s = subset_indices(1000, 10);
        assert_eq!((s.len(), s[0], s[9]), (10, 0, 999));
    }
}
