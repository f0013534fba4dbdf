//! Goodness of fit (MODEL.md Section 12): root-mean-square error and coefficient of
//! determination of a fitted law against measured values.

/// Root-mean-square error `sqrt(Σ(pᵢ − mᵢ)²/n)` of predictions `p` against measurements `m`
/// (units of the measured quantity). 0 for empty input.
pub fn rmse(predicted: &[f64], measured: &[f64]) -> f64 {
    let n = predicted.len().min(measured.len());
    if n == 0 {
        return 0.0;
    }
    (sum_squared_error(predicted, measured) / n as f64).sqrt()
}

/// Sum of squared errors `Σ(pᵢ − mᵢ)²` (squared units of the measured quantity).
pub fn sum_squared_error(predicted: &[f64], measured: &[f64]) -> f64 {
    predicted
        .iter()
        .zip(measured)
        .map(|(p, m)| (p - m) * (p - m))
        .sum()
}

/// Coefficient of determination `R² = 1 − SSE/SST` (dimensionless; 1 is a perfect fit, may be
/// negative for a fit worse than the mean). 1 when the measurements have no spread and the
/// fit is exact, 0 when they have no spread and it is not.
pub fn r_squared(predicted: &[f64], measured: &[f64]) -> f64 {
    let n = predicted.len().min(measured.len());
    if n == 0 {
        return 0.0;
    }
    let mean = measured[..n].iter().sum::<f64>() / n as f64;
    let sst: f64 = measured[..n].iter().map(|m| (m - mean) * (m - mean)).sum();
    let sse = sum_squared_error(predicted, measured);
    if sst > 0.0 {
        1.0 - sse / sst
    } else if sse == 0.0 {
        1.0
    } else {
        0.0
    }
}

/// `n` abscissae from `lo` to `hi` inclusive, evenly spaced (or geometrically when
/// `geometric` and both ends are positive). Empty for `n = 0`, `[lo]` for `n = 1`.
pub(crate) fn abscissae(lo: f64, hi: f64, n: usize, geometric: bool) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![lo],
        _ => (0..n)
            .map(|i| {
                let t = i as f64 / (n - 1) as f64;
                if geometric && lo > 0.0 && hi > 0.0 {
                    lo * (hi / lo).powf(t)
                } else {
                    lo + (hi - lo) * t
                }
            })
            .collect(),
    }
}

/// Mean relative error `mean |pᵢ − mᵢ| / mᵢ` (dimensionless) of predictions against positive
/// measurements, the paper's hook-load MRE (MODEL.md Section 11). 0 for empty input.
pub fn mean_relative_error(predicted: &[f64], measured: &[f64]) -> f64 {
    let n = predicted.len().min(measured.len());
    if n == 0 {
        return 0.0;
    }
    predicted
        .iter()
        .zip(measured)
        .map(|(p, m)| (p - m).abs() / m)
        .sum::<f64>()
        / n as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_relative_error_of_simple_cases() {
        assert_eq!(mean_relative_error(&[110.0, 90.0], &[100.0, 100.0]), 0.1);
        assert_eq!(mean_relative_error(&[], &[]), 0.0);
    }

    #[test]
    fn rmse_and_r_squared_of_simple_cases() {
        assert_eq!(rmse(&[1.0, 3.0], &[2.0, 2.0]), 1.0);
        assert_eq!(r_squared(&[1.0, 2.0, 3.0], &[1.0, 2.0, 3.0]), 1.0);
        assert!((r_squared(&[2.0, 2.0, 2.0], &[1.0, 2.0, 3.0])).abs() < 1e-15);
        assert_eq!(rmse(&[], &[]), 0.0);
    }

    #[test]
    fn abscissae_ends_and_counts() {
        assert_eq!(abscissae(1.0, 3.0, 3, false), vec![1.0, 2.0, 3.0]);
        let g = abscissae(1.0, 100.0, 3, true);
        assert!((g[1] - 10.0).abs() < 1e-12);
        assert!(abscissae(1.0, 2.0, 0, false).is_empty());
    }
}
