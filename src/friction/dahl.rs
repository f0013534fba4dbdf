//! Dahl pre-sliding friction (MODEL.md Section 6, law 3, paper Eq. 13).

/// Dahl friction `F = −Kt·δ`, `dδ/dt = v·(1 − (Kt·δ/(μ0·N))·sgn(v))`, parameterised by the
/// pre-sliding distance `δ0 = μ0·N/Kt`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dahl {
    /// Pre-sliding distance δ0 (m); default 0.1 mm.
    pub presliding_distance_m: f64,
    /// Asymptotic coefficient μ0 (dimensionless); `None` means "use the sliding coefficient μs".
    pub mu0: Option<f64>,
}

impl Default for Dahl {
    fn default() -> Self {
        Dahl {
            presliding_distance_m: 1e-4,
            mu0: None,
        }
    }
}

impl Dahl {
    /// Exact update of the Dahl state δ (m) over a slip `Δx = v·dt` at constant velocity
    /// (MODEL.md Section 6): `δ ← δss + (δ − δss)·exp(−|Δx|/δ0)`, `δss = δ0·sgn(v)`.
    #[inline]
    pub fn update_state(&self, state_m: f64, slip_m: f64) -> f64 {
        let steady = self.presliding_distance_m * sign(slip_m);
        steady + (state_m - steady) * (-slip_m.abs() / self.presliding_distance_m).exp()
    }

    /// Tangential stiffness `Kt = μ0·N/δ0` (N/m) for a contact of normal force `N` (N).
    #[inline]
    pub fn stiffness(&self, mu0: f64, normal_force_n: f64) -> f64 {
        mu0 * normal_force_n / self.presliding_distance_m
    }
}

/// Sign with `sign(0) = 0`.
#[inline]
pub(crate) fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_sliding_reaches_presliding_distance() {
        let law = Dahl::default();
        let mut d = 0.0;
        for _ in 0..1000 {
            d = law.update_state(d, 1e-5);
        }
        assert!((d - 1e-4).abs() < 1e-15);
    }

    #[test]
    fn exact_update_composes() {
        // Two half slips equal one whole slip (the update is the exact ODE flow).
        let law = Dahl::default();
        let one = law.update_state(-3e-5, 4e-5);
        let two = law.update_state(law.update_state(-3e-5, 2e-5), 2e-5);
        assert!((one - two).abs() < 1e-18);
    }
}
