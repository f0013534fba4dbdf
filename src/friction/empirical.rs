//! Empirical vibrating-friction law (MODEL.md Section 6, law 4, paper Eq. 14).

use super::coulomb_mean_friction_ratio;

/// Which reading of the lab table's sliding-velocity column the fit used
/// (MODEL.md Section 12: the printed 20–120 mm/s disagree with the text's 0.2–1.2 mm/s).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EmpiricalReading {
    /// Velocities as printed (k ≈ 0.083, c ≈ −0.062).
    AsPrinted,
    /// Velocities read as 100× too large (k ≈ 0.110, c ≈ −0.062).
    Scaled,
}

/// Empirical mean vibrating friction `k·ξ^c`, `ξ = va/vs` (MODEL.md Section 6, Eq. 14).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Empirical {
    /// Prefactor k (dimensionless).
    pub k: f64,
    /// Exponent c (dimensionless).
    pub c: f64,
}

impl Empirical {
    /// The fit to the lab table with velocities as printed.
    pub const AS_PRINTED: Empirical = Empirical {
        k: 0.083,
        c: -0.062,
    };
    /// The fit to the lab table with velocities read 100× smaller.
    pub const SCALED: Empirical = Empirical {
        k: 0.110,
        c: -0.062,
    };

    /// The fit for one reading of the lab table.
    pub fn for_reading(reading: EmpiricalReading) -> Empirical {
        match reading {
            EmpiricalReading::AsPrinted => Self::AS_PRINTED,
            EmpiricalReading::Scaled => Self::SCALED,
        }
    }

    /// The lab power law `k·ξ^c` alone (dimensionless).
    #[inline]
    pub fn power_law(&self, velocity_ratio: f64) -> f64 {
        self.k * velocity_ratio.powf(self.c)
    }

    /// Mean coefficient used in the vibrating zone (MODEL.md Section 6):
    /// `μdf(ξ) = min(μs, max(μs·(2/π)·arcsin(1/ξ), k·ξ^c))`, dimensionless.
    #[inline]
    pub fn mean_coefficient(&self, velocity_ratio: f64, sliding_mu: f64) -> f64 {
        let coulomb = sliding_mu * coulomb_mean_friction_ratio(1.0, velocity_ratio);
        sliding_mu.min(coulomb.max(self.power_law(velocity_ratio)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_coefficient_starts_at_mu_s_and_tends_to_lab_law() {
        let law = Empirical::AS_PRINTED;
        assert_eq!(law.mean_coefficient(1.0, 0.2432), 0.2432);
        assert_eq!(law.mean_coefficient(0.5, 0.2432), 0.2432);
        let far = law.mean_coefficient(1e3, 0.2432);
        assert!((far - law.power_law(1e3)).abs() < 1e-15);
    }
}
