//! The cycle-mean friction of one vibration lab test under the Dahl law, simulated in its
//! periodic state (MODEL.md Section 6 law 3, Section 12).
//!
//! Each test is one contact under the imposed motion `x(t) = vs·t + Ua·sin(2πft)`
//! (`v = vs + 2πf·Ua·cos 2πft`) with normal load FN. The Dahl state advances with the exact
//! update [`Dahl::update_state`] over each step's slip `x(t+dt) − x(t)`; friction is
//! `−Kt·δ = −μ0·FN·δ/δ0`. The transient is passed exactly: the one-cycle map of the exact
//! update is affine in δ, so the periodic state that the cycles converge to is its fixed
//! point, found from two trial cycles; one settling cycle then one measured cycle follow
//! from there. The simulated value is the measured cycle's mean friction coefficient
//! `−mean(F)/FN` (trapezoidal in time).

use super::lab_data::VibrationPoint;
use crate::friction::{Dahl, EmpiricalReading};

/// Simulated cycle-mean friction coefficient (dimensionless) of one lab test under the Dahl
/// law with pre-sliding distance `delta0_mm` (mm) and coefficient `mu0`, in the periodic
/// state (MODEL.md Section 12; see the module documentation for the method).
///
/// Invalid inputs (non-positive or non-finite amplitude, frequency, velocity or δ0, or
/// `steps_per_cycle` outside [`crate::limits::DAHL_STEPS_PER_CYCLE`]) give NaN rather than a
/// panic or an unbounded allocation.
pub fn dahl_cycle_mean_coefficient(
    point: &VibrationPoint,
    reading: EmpiricalReading,
    delta0_mm: f64,
    mu0: f64,
    steps_per_cycle: usize,
) -> f64 {
    let vs = point.sliding_velocity_for(reading);
    let inputs = [
        vs,
        point.amplitude_mm,
        point.frequency_hz,
        point.normal_load_n,
        delta0_mm,
    ];
    if inputs.iter().any(|x| !(x.is_finite() && *x > 0.0))
        || !mu0.is_finite()
        || crate::limits::DAHL_STEPS_PER_CYCLE
            .check(steps_per_cycle)
            .is_err()
    {
        return f64::NAN;
    }
    let law = Dahl {
        presliding_distance_m: delta0_mm * 1e-3,
        mu0: Some(mu0),
    };
    let steps = steps_per_cycle;
    let omega = 2.0 * std::f64::consts::PI * point.frequency_hz;
    let dt = 1.0 / (point.frequency_hz * steps as f64);
    // Imposed displacement (m) at step k of a cycle.
    let position_m = |k: usize| {
        let t = k as f64 * dt;
        (vs * t + point.amplitude_mm * (omega * t).sin()) * 1e-3
    };
    let slips_m: Vec<f64> = (0..steps)
        .map(|k| position_m(k + 1) - position_m(k))
        .collect();
    let stiffness = law.stiffness(mu0, point.normal_load_n);
    let friction_n = |state_m: f64| -stiffness * state_m;

    // One cycle from `state`: the end state and the cycle-mean friction force (N).
    let cycle = |mut state: f64| {
        let mut sum = 0.5 * friction_n(state);
        for (k, &slip) in slips_m.iter().enumerate() {
            state = law.update_state(state, slip);
            sum += if k + 1 == steps {
                0.5 * friction_n(state)
            } else {
                friction_n(state)
            };
        }
        (state, sum / steps as f64)
    };

    // Periodic state: fixed point of the affine one-cycle map end = A·start + B.
    let d0 = law.presliding_distance_m;
    let b = cycle(0.0).0;
    let a = (cycle(d0).0 - b) / d0;
    let periodic = if 1.0 - a > 0.0 {
        (b / (1.0 - a)).clamp(-d0, d0)
    } else {
        b
    };
    let (settled, _) = cycle(periodic);
    let (_, mean_friction_n) = cycle(settled);
    -mean_friction_n / point.normal_load_n
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_point() -> VibrationPoint {
        VibrationPoint {
            amplitude_mm: 3.0,
            frequency_hz: 20.0,
            sliding_velocity_mm_s: 90.0,
            normal_load_n: 50.0,
            sliding_friction_n: 13.75,
            mu_df: 0.084,
        }
    }

    /// Brute force: many cycles from δ = 0, mean of the last one.
    fn brute_force(p: &VibrationPoint, delta0_mm: f64, mu0: f64, steps: usize) -> f64 {
        let law = Dahl {
            presliding_distance_m: delta0_mm * 1e-3,
            mu0: Some(mu0),
        };
        let omega = 2.0 * std::f64::consts::PI * p.frequency_hz;
        let dt = 1.0 / (p.frequency_hz * steps as f64);
        let x = |k: usize| {
            let t = k as f64 * dt;
            (p.sliding_velocity_mm_s * t + p.amplitude_mm * (omega * t).sin()) * 1e-3
        };
        let mut state = 0.0;
        let mut mean = 0.0;
        for _ in 0..400 {
            let mut sum = 0.5 * state;
            for k in 0..steps {
                state = law.update_state(state, x(k + 1) - x(k));
                sum += if k + 1 == steps { 0.5 * state } else { state };
            }
            mean = sum / steps as f64;
        }
        mu0 * mean / law.presliding_distance_m
    }

    #[test]
    fn periodic_state_matches_many_cycles() {
        for delta0 in [0.01, 0.5, 3.0, 20.0] {
            let fast = dahl_cycle_mean_coefficient(
                &test_point(),
                EmpiricalReading::AsPrinted,
                delta0,
                0.275,
                500,
            );
            let slow = brute_force(&test_point(), delta0, 0.275, 500);
            assert!((fast - slow).abs() < 1e-9, "δ0 {delta0}: {fast} vs {slow}");
        }
    }

    #[test]
    fn small_delta0_tends_to_coulomb_mean() {
        // δ0 ≪ Ua: Dahl behaves like Coulomb, mean ratio (2/π)·asin(vs/va).
        let p = test_point();
        let mu = dahl_cycle_mean_coefficient(&p, EmpiricalReading::AsPrinted, 1e-4, 0.275, 20000);
        let xi = p.velocity_ratio(EmpiricalReading::AsPrinted);
        let coulomb = 0.275 * crate::friction::coulomb_mean_friction_ratio(1.0, xi);
        assert!((mu - coulomb).abs() < 2e-4, "{mu} vs {coulomb}");
    }

    #[test]
    fn invalid_inputs_give_nan() {
        let p = VibrationPoint {
            amplitude_mm: -1.0,
            ..test_point()
        };
        assert!(dahl_cycle_mean_coefficient(&p, EmpiricalReading::Scaled, 0.1, 0.3, 100).is_nan());
    }
}
