//! Coulomb friction factor fitted to measured hook loads against bit depth, as engineers
//! calibrate torque-and-drag models (MODEL.md Section 4).
//!
//! At each measured bit depth the scenario's string is shortened or lengthened at its top
//! section ([`Scenario::mesh_at_bit_depth`]) and the soft-string statics give the hook load
//! (`T` at node 0 plus the block weight) for the operation: slack-off or pick-up off bottom,
//! or sliding with the scenario's WOB. One factor μ on every element, or with `separate`
//! one factor inside casing and one in open hole (by each element's mid-depth and the
//! wellbore's casing programme). Least squares on the hook load: a deterministic grid on
//! [0, 1] (21 values, or 11 × 11 with `separate`), then argmin's Nelder–Mead from the best
//! grid point, with μ clamped to [0, 2] (the scenario's accepted range). The hook load is
//! monotone and smooth in each factor, so the grid brackets the minimum and the polish
//! converges to it.

use super::error::CalibrationError;
use super::factor_interval::{factor_intervals, unknowns_fragment, FactorInterval};
use super::fit_quality::{mean_relative_error, r_squared, rmse};
use super::hook_load_fit::{
    bin_hook_load_n, fit_hook_loads, start_params, Efficiency, HookLoadFitOptions, HookLoadParams,
    SolveCounter,
};
use super::hook_load_fit::{cased_mask, fit_bins};
use super::hook_load_operation::HookLoadOperation;
use super::toml_fragment::toml_float;
use crate::analysis::BitDepthOutOfRange;
use crate::measured::{LogKind, MeasuredLog};
use crate::scenario::Scenario;
use crate::statics::solve;
use crate::string::Mesh;
use crate::units::format_force;

/// Width of the depth bins of a CSV or LAS log (m): samples closer than this in bit depth
/// share one model solve (their median is fitted, weighted by their count).
pub const BIN_WIDTH_M: f64 = 1.0;

/// One measured depth: measured against predicted hook load at the fitted factors.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FrictionFactorPoint {
    /// Bit depth (m MD).
    pub md_m: f64,
    /// Measured hook load (N).
    pub measured_n: f64,
    /// Predicted hook load at the fitted factors (N).
    pub predicted_n: f64,
    /// Samples in the bin (the measured value is their median).
    pub count: usize,
    /// 1-based line of the bin's first sample in the measured file.
    pub line: u64,
}

/// The friction factors that best match a measured hook-load log (MODEL.md Section 4).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FrictionFactorFit {
    /// The measured file.
    pub source: String,
    /// The operation the hook loads were measured in.
    pub operation: HookLoadOperation,
    /// The one-factor fit: μ on every element (dimensionless). Fitted in both modes.
    pub friction_factor: f64,
    /// Whether cased and open-hole factors were fitted separately.
    pub separate: bool,
    /// Factor inside casing (dimensionless); `friction_factor` unless `separate`.
    pub cased: f64,
    /// Factor in open hole (dimensionless); `friction_factor` unless `separate`.
    pub open_hole: f64,
    /// RMSE of the predicted hook loads at (`cased`, `open_hole`) (N).
    pub rmse_n: f64,
    /// Mean relative error `mean |pred − meas| / meas` at (`cased`, `open_hole`).
    pub mre: f64,
    /// RMSE of the one-factor fit (N), equal to `rmse_n` unless `separate`.
    pub single_rmse_n: f64,
    /// Block weight included in every predicted hook load (N).
    pub block_weight_n: f64,
    /// Samples in the log.
    pub samples: usize,
    /// Soft-string solves the fit took (one per bin and trial parameter set, independent of
    /// the number of samples).
    pub model_solves: usize,
    /// Per depth bin, in increasing depth.
    pub points: Vec<FrictionFactorPoint>,
    /// Each factor's interval (the cased and the open-hole entry of `[optimize.unknowns]`).
    pub intervals: Vec<FactorInterval>,
}

impl FrictionFactorFit {
    /// TOML to merge into a scenario: `[wellbore]` `friction_factor_cased` and
    /// `friction_factor_open_hole`, `[friction] coulomb_mu` (the one-factor fit), and the
    /// factors' intervals in `[optimize.unknowns]` (a fit that is not sound commented out).
    pub fn scenario_fragment(&self) -> String {
        let mode = if self.separate {
            "cased and open hole separately"
        } else {
            "one factor"
        };
        format!(
            "# Field friction factor ({mode}) fitted to {} measured hook loads ({}) from {}: every\n\
             # friction scheme uses it (MODEL.md Section 6 v5).\n\
             # RMSE {}, MRE {}. Merge into the scenario's [wellbore] and [friction] tables.\n\
             [wellbore]\nfriction_factor_cased = {}\nfriction_factor_open_hole = {}\n\n\
             [friction]\ncoulomb_mu = {}\n{}",
            self.points.len(),
            self.operation.name(),
            self.source,
            format_force(self.rmse_n),
            toml_float(self.mre, 4),
            toml_float(self.cased, 4),
            toml_float(self.open_hole, 4),
            toml_float(self.friction_factor, 4),
            unknowns_fragment(
                &self.intervals,
                &format!("{} hook loads of {}", self.operation.name(), self.source)
            ),
        )
    }
}

/// Why a friction-factor fit failed.
#[derive(Debug, thiserror::Error)]
pub enum FrictionFactorError {
    /// The log has no depths (a time series).
    #[error("{source_name}: the log has no bit depths (a time series); the friction-factor fit needs hook load against depth (a `md_m`/`md_ft` column or a DEPT/DMEA/DBTM curve)")]
    NoDepth {
        /// The measured file.
        source_name: String,
    },
    /// Fewer distinct depths than free factors.
    #[error("{source_name}: {factors} friction factor(s) need at least {factors} distinct measured depths, found {got}")]
    TooFewPoints {
        /// The measured file.
        source_name: String,
        /// Number of free factors.
        factors: usize,
        /// Distinct depths found.
        got: usize,
    },
    /// The string cannot be built with the bit at a measured depth.
    #[error(transparent)]
    DepthOutOfRange(#[from] crate::analysis::BitDepthOutOfRange),
    /// A separate factor cannot be determined from these depths.
    #[error("{source_name}: the {which} friction factor cannot be fitted: {reason}; fit one factor for cased and open hole together")]
    NotIdentifiable {
        /// The measured file.
        source_name: String,
        /// "cased" or "open-hole".
        which: &'static str,
        /// Why.
        reason: String,
    },
    /// The optimizer failed.
    #[error(transparent)]
    Optimizer(#[from] CalibrationError),
}

/// Predicted hook load (N): `T` at node 0 plus the block weight, for `operation` on `mesh`
/// with factor `cased` on elements inside casing and `open_hole` elsewhere.
pub fn predict_hook_load_n(
    scenario: &Scenario,
    mesh: &Mesh,
    operation: HookLoadOperation,
    cased: f64,
    open_hole: f64,
) -> f64 {
    let mu: Vec<f64> = cased_mask(scenario, mesh)
        .into_iter()
        .map(|c| if c { cased } else { open_hole })
        .collect();
    let mode = operation.trip_mode(scenario.operation.wob_n);
    solve(mesh, &mu, mode, None).hook_load_n(scenario.operation.block_weight_n)
}

/// Fits the Coulomb friction factor(s) that best match the measured hook loads of `log`
/// against bit depth (see the module documentation).
///
/// Errors on a log without depths, too few distinct depths, a depth where the string cannot
/// be built, or (with `separate`) depths that never put pipe in casing or in open hole.
pub fn fit_friction_factor(
    scenario: &Scenario,
    log: &MeasuredLog,
    operation: HookLoadOperation,
    separate: bool,
) -> Result<FrictionFactorFit, FrictionFactorError> {
    let source_name = log.source.clone();
    if log.kind() != LogKind::Depth {
        return Err(FrictionFactorError::NoDepth { source_name });
    }
    let depths: Vec<f64> = log.points.iter().filter_map(|p| p.md_m).collect();
    let factors = 1 + usize::from(separate);
    let distinct = super::dr::distinct_count(depths.iter().copied());
    if distinct < factors {
        return Err(FrictionFactorError::TooFewPoints {
            source_name,
            factors,
            got: distinct,
        });
    }
    let samples: Vec<(f64, f64, u64)> = log
        .points
        .iter()
        .map(|p| (p.md_m.unwrap_or(f64::NAN), p.hook_load_n, p.line))
        .collect();
    let (bins, unreachable) = fit_bins(scenario, 0, operation, &samples, BIN_WIDTH_M);
    if let Some(&(md_m, line)) = unreachable.first() {
        return Err(BitDepthOutOfRange::new(scenario, &source_name, line, md_m).into());
    }
    if separate {
        let masks: Vec<Vec<bool>> = bins.iter().map(|b| b.cased.clone()).collect();
        identifiable(&masks, &source_name)?;
    }
    let counter = SolveCounter::default();
    let wob = scenario.operation.wob_n;
    let fit_with = |separate| {
        let o = HookLoadFitOptions {
            separate,
            block_weight_n: scenario.operation.block_weight_n,
            fit_block_weight: false,
            efficiency: Efficiency::Fixed {
                trip_out: 1.0,
                trip_in: 1.0,
            },
        };
        fit_hook_loads(&bins, &o, start_params(&o), wob, &counter)
    };
    let single = fit_with(false);
    let both = if separate {
        fit_with(true)
    } else {
        single.clone()
    };
    let predict = |params: &HookLoadParams| -> Vec<f64> {
        bins.iter()
            .map(|b| bin_hook_load_n(b, params, wob, &counter))
            .collect()
    };
    let predicted = predict(&both.params);
    let single_predicted = predict(&single.params);
    let measured: Vec<f64> = bins.iter().map(|b| b.measured_n).collect();
    let intervals = factor_intervals(&both, r_squared(&predicted, &measured), &[]);
    let points = bins
        .iter()
        .zip(&predicted)
        .map(|(b, &predicted_n)| FrictionFactorPoint {
            md_m: b.md_m,
            measured_n: b.measured_n,
            predicted_n,
            count: b.count,
            line: b.line,
        })
        .collect();
    Ok(FrictionFactorFit {
        source: source_name,
        operation,
        friction_factor: single.params.mu_cased,
        separate,
        cased: both.params.mu_cased,
        open_hole: both.params.mu_open,
        rmse_n: rmse(&predicted, &measured),
        mre: mean_relative_error(&predicted, &measured),
        single_rmse_n: rmse(&single_predicted, &measured),
        block_weight_n: scenario.operation.block_weight_n,
        samples: log.points.len(),
        model_solves: counter.get(),
        points,
        intervals,
    })
}

/// Both factors must act on some element at some depth.
pub(super) fn identifiable(
    masks: &[Vec<bool>],
    source_name: &str,
) -> Result<(), FrictionFactorError> {
    let any_cased = masks.iter().any(|m| m.iter().any(|&c| c));
    let any_open = masks.iter().any(|m| m.iter().any(|&c| !c));
    let fail = |which, reason: &str| FrictionFactorError::NotIdentifiable {
        source_name: source_name.to_string(),
        which,
        reason: reason.to_string(),
    };
    if !any_cased {
        return Err(fail("cased", "no element of the string is inside casing at any measured depth (does the scenario's [wellbore] list casings?)"));
    }
    if !any_open {
        return Err(fail(
            "open-hole",
            "every measured depth is inside casing, so no element is in open hole",
        ));
    }
    Ok(())
}
