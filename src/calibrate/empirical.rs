//! Empirical vibrating-friction power law fitted to the vibration lab table (MODEL.md
//! Section 6 law 4, Section 12).
//!
//! **Criterion**: least squares in log μ, i.e. the linear regression
//! `ln μdf = ln k + c·ln ξ` (closed form). That is the criterion that reproduces MODEL.md's
//! k ≈ 0.083, c ≈ −0.062 (as printed) and k ≈ 0.110 (scaled): on the lab table it gives
//! k = 0.0830, c = −0.0617 and k = 0.1103. Least squares in μ itself would give k = 0.0826,
//! c = −0.0577 (scaled k = 0.1078). The exponent c does not depend on the reading, and
//! `k_scaled = k_printed·100^(−c)`, since scaling vs scales every ξ by the same factor.

use super::dr::{distinct_count, range};
use super::error::{check_positive_fields, CalibrationError};
use super::fit_quality::{abscissae, r_squared, rmse};
use super::lab_data::VibrationPoint;
use super::toml_fragment::toml_float;
use crate::friction::{Empirical, EmpiricalReading};
use crate::solve::linear_least_squares;

/// The empirical law `μdf = k·ξ^c` fitted to the vibration lab table (MODEL.md Section 12).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EmpiricalFit {
    /// The fitted law (k and c dimensionless).
    #[serde(serialize_with = "super::serde_laws::empirical")]
    pub law: Empirical,
    /// Which reading of the sliding-velocity column defined ξ.
    pub reading: EmpiricalReading,
    /// RMSE of `k·ξ^c` against the lab μdf (dimensionless).
    pub rmse: f64,
    /// Coefficient of determination in μ (dimensionless).
    pub r_squared: f64,
    /// RMSE in ln μ, the quantity minimised (dimensionless).
    pub rmse_log: f64,
    /// Number of lab tests fitted.
    pub n_points: usize,
    /// The tests fitted.
    pub points: Vec<VibrationPoint>,
}

impl EmpiricalFit {
    /// A TOML `[friction.empirical]` table (k, c, reading) to paste into a scenario.
    pub fn scenario_fragment(&self) -> String {
        let reading = match self.reading {
            EmpiricalReading::AsPrinted => "as-printed",
            EmpiricalReading::Scaled => "scaled",
        };
        format!(
            "# empirical law k*xi^c fitted (least squares in ln mu) to {} lab tests: RMSE {}\n\
             [friction.empirical]\nk = {}\nc = {}\nreading = \"{reading}\"\n",
            self.n_points,
            toml_float(self.rmse, 4),
            toml_float(self.law.k, 6),
            toml_float(self.law.c, 6),
        )
    }

    /// `n` points `(ξ, k·ξ^c)` of the fitted law, geometrically spaced over the lab ξ range.
    pub fn curve(&self, n: usize) -> Vec<(f64, f64)> {
        let (lo, hi) = range(self.points.iter().map(|p| p.velocity_ratio(self.reading)));
        abscissae(lo, hi, n, true)
            .into_iter()
            .map(|xi| (xi, self.law.power_law(xi)))
            .collect()
    }

    /// The lab tests as `(ξ, μdf)` under the fit's reading.
    pub fn data_points(&self) -> Vec<(f64, f64)> {
        VibrationPoint::xi_mu_points(&self.points, self.reading)
    }
}

/// Fits k and c of `μdf = k·ξ^c`, `ξ = 2π·f·Ua/vs`, to the vibration lab tests by least
/// squares in ln μ (MODEL.md Section 6 law 4, Section 12), with vs read as printed or divided
/// by 100 (`reading`).
///
/// Errors on invalid points or fewer than two distinct ξ.
pub fn fit_empirical(
    points: &[VibrationPoint],
    reading: EmpiricalReading,
) -> Result<EmpiricalFit, CalibrationError> {
    validate_vibration_points(points)?;
    let xi: Vec<f64> = points.iter().map(|p| p.velocity_ratio(reading)).collect();
    let distinct = distinct_count(xi.iter().copied());
    if distinct < 2 {
        return Err(CalibrationError::TooFewPoints {
            law: "the empirical law",
            parameters: 2,
            needed: 2,
            got: distinct,
            abscissa: "velocity ratios",
        });
    }
    let design: Vec<Vec<f64>> = xi.iter().map(|x| vec![1.0, x.ln()]).collect();
    let log_mu: Vec<f64> = points.iter().map(|p| p.mu_df.ln()).collect();
    let x = linear_least_squares(&design, &log_mu).ok_or_else(|| CalibrationError::Optimizer {
        law: "empirical",
        message: "the log-linear regression is singular".to_string(),
    })?;
    let law = Empirical {
        k: x[0].exp(),
        c: x[1],
    };
    let predicted: Vec<f64> = xi.iter().map(|&x| law.power_law(x)).collect();
    let measured: Vec<f64> = points.iter().map(|p| p.mu_df).collect();
    let log_predicted: Vec<f64> = predicted.iter().map(|p| p.ln()).collect();
    Ok(EmpiricalFit {
        law,
        reading,
        rmse: rmse(&predicted, &measured),
        r_squared: r_squared(&predicted, &measured),
        rmse_log: rmse(&log_predicted, &log_mu),
        n_points: points.len(),
        points: points.to_vec(),
    })
}

/// Checks every field of every vibration point is finite and positive.
pub(crate) fn validate_vibration_points(points: &[VibrationPoint]) -> Result<(), CalibrationError> {
    for (index, p) in points.iter().enumerate() {
        check_positive_fields(
            index,
            &[
                ("amplitude_mm", p.amplitude_mm),
                ("frequency_hz", p.frequency_hz),
                ("sliding_velocity_mm_s", p.sliding_velocity_mm_s),
                ("normal_load_n", p.normal_load_n),
                ("sliding_friction_n", p.sliding_friction_n),
                ("mu_df", p.mu_df),
            ],
        )?;
    }
    Ok(())
}
