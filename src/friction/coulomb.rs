//! Coulomb friction (MODEL.md Section 6, law 1) and its mean under sinusoidal vibration.

use std::f64::consts::PI;

/// Coulomb friction: a constant coefficient `mu` (dimensionless) opposing motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coulomb {
    /// Friction coefficient (dimensionless), default 0.25.
    pub mu: f64,
}

impl Default for Coulomb {
    fn default() -> Self {
        Coulomb { mu: 0.25 }
    }
}

/// Ratio of the cycle-mean Coulomb friction to the full friction `μN` for a contact
/// moving at `v(t) = vs + va·cos(ωt)` (dimensionless, 0..=1).
///
/// For `va > vs` friction reverses during part of each cycle and the mean is
/// `(2/π)·arcsin(vs/va)`; for `va ≤ vs` it never reverses and the ratio is 1.
/// Velocities in any consistent unit; `vs` must be positive.
pub fn coulomb_mean_friction_ratio(sliding_velocity: f64, vibration_amplitude: f64) -> f64 {
    if vibration_amplitude <= sliding_velocity {
        1.0
    } else {
        2.0 / PI * (sliding_velocity / vibration_amplitude).asin()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_ratio_is_one_without_reversal_and_falls_with_amplitude() {
        assert_eq!(coulomb_mean_friction_ratio(1.0, 0.5), 1.0);
        assert_eq!(coulomb_mean_friction_ratio(1.0, 1.0), 1.0);
        // vs/va = 1/2: (2/π)·(π/6) = 1/3.
        assert!((coulomb_mean_friction_ratio(1.0, 2.0) - 1.0 / 3.0).abs() < 1e-15);
    }
}
