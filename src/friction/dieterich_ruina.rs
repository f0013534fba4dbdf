//! Dieterich–Ruina steady-state rate-dependent friction (MODEL.md Section 6, law 2,
//! paper Eq. 11–12).

/// Dieterich–Ruina steady-state friction law
/// `μ(v) = μ* + a·ln((|v|+ε)/V*) + b·ln(c + V*/(|v|+ε))`, velocities in mm/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DieterichRuina {
    /// Reference coefficient μ* (dimensionless).
    pub mu_star: f64,
    /// Reference velocity V* (mm/s).
    pub v_star_mm_s: f64,
    /// Direct-effect coefficient a (dimensionless).
    pub a: f64,
    /// Evolution-effect coefficient b (dimensionless).
    pub b: f64,
    /// Regularising constant c (dimensionless).
    pub c: f64,
    /// Velocity regularisation ε (mm/s), keeps the law finite at v = 0.
    pub eps_mm_s: f64,
}

impl DieterichRuina {
    /// The paper's parameters, fitted to `lab-sliding-friction.csv` (MODEL.md Section 6).
    pub const PAPER: DieterichRuina = DieterichRuina {
        mu_star: 0.2988,
        v_star_mm_s: 0.3,
        a: 0.0821,
        b: 0.1098,
        c: 0.01,
        eps_mm_s: 0.1,
    };

    /// Lowest sliding velocity of the lab calibration (mm/s).
    pub const CALIBRATED_MIN_MM_S: f64 = 0.3;
    /// Highest sliding velocity of the lab calibration (mm/s).
    pub const CALIBRATED_MAX_MM_S: f64 = 2.1;

    /// Friction coefficient at a velocity given in mm/s (MODEL.md Eq. 11–12).
    #[inline]
    pub fn mu_mm_s(&self, velocity_mm_s: f64) -> f64 {
        let x = velocity_mm_s.abs() + self.eps_mm_s;
        self.mu_star
            + self.a * (x / self.v_star_mm_s).ln()
            + self.b * (self.c + self.v_star_mm_s / x).ln()
    }

    /// Friction coefficient at a velocity given in m/s.
    #[inline]
    pub fn mu(&self, velocity_m_per_s: f64) -> f64 {
        self.mu_mm_s(velocity_m_per_s * 1e3)
    }

    /// Slope dμ/dv at a velocity in m/s (per m/s); negative where friction weakens with speed.
    pub fn dmu_dv(&self, velocity_m_per_s: f64) -> f64 {
        let x = velocity_m_per_s.abs() * 1e3 + self.eps_mm_s;
        let dmu_dx =
            self.a / x - self.b * self.v_star_mm_s / (x * x * (self.c + self.v_star_mm_s / x));
        dmu_dx * 1e3 * velocity_m_per_s.signum()
    }

    /// True when `velocity_m_per_s` lies inside the lab calibration range (0.3–2.1 mm/s).
    pub fn is_calibrated_at(&self, velocity_m_per_s: f64) -> bool {
        let v = velocity_m_per_s.abs() * 1e3;
        (Self::CALIBRATED_MIN_MM_S..=Self::CALIBRATED_MAX_MM_S).contains(&v)
    }
}

impl Default for DieterichRuina {
    fn default() -> Self {
        Self::PAPER
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sliding_coefficient_on_reference_well() {
        // MODEL.md Section 6: μs = μ(12 m/h) = 0.2432.
        let mu = DieterichRuina::PAPER.mu(12.0 / 3600.0);
        assert!((mu - 0.2432).abs() < 5e-5, "μs = {mu}");
    }

    #[test]
    fn slope_matches_finite_difference() {
        let law = DieterichRuina::PAPER;
        let v = 12.0 / 3600.0;
        let h = 1e-7;
        let fd = (law.mu(v + h) - law.mu(v - h)) / (2.0 * h);
        assert!((law.dmu_dv(v) - fd).abs() < 1e-6 * fd.abs());
        // MODEL.md: about −0.0048 per mm/s at 3.33 mm/s.
        assert!((law.dmu_dv(v) * 1e-3 + 0.0048).abs() < 3e-4);
    }
}
