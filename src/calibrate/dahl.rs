//! Dahl pre-sliding distance δ0 (and optionally μ0) fitted to the vibration lab table by
//! simulating each lab test (MODEL.md Section 6 law 3, Section 12).
//!
//! Each test is one contact under the imposed motion `x(t) = vs·t + Ua·sin(2πft)`
//! (`v = vs + 2πf·Ua·cos 2πft`) with normal load FN. The Dahl state advances with the exact
//! update [`Dahl::update_state`] over each step's slip `x(t+dt) − x(t)`; friction is
//! `−Kt·δ = −μ0·FN·δ/δ0`. The transient is passed exactly: the one-cycle map of the exact
//! update is affine in δ, so the periodic state that the cycles converge to is its fixed
//! point, found from two trial cycles; one settling cycle then one measured cycle follow
//! from there. The simulated value is the measured cycle's mean friction coefficient
//! `−mean(F)/FN` (trapezoidal in time).

use super::dr::range;
use super::empirical::validate_vibration_points;
use super::error::CalibrationError;
use super::fit_quality::{abscissae, r_squared, rmse, sum_squared_error};
use super::lab_data::VibrationPoint;
use super::soundness::Soundness;
use super::toml_fragment::toml_float;
use crate::friction::{Dahl, EmpiricalReading};
use crate::solve::{minimize, MinimizeOptions};

/// Search range of δ0 (mm): from far inside the Coulomb limit (δ0 much below the per-step
/// slip) to far beyond the vibration amplitudes.
const DELTA0_RANGE_MM: (f64, f64) = (1e-4, 1e3);

/// Options of [`fit_dahl`] (MODEL.md Section 12).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DahlFitOptions {
    /// Reading of the lab table's sliding-velocity column.
    pub reading: EmpiricalReading,
    /// Fit one common μ0 for all tests. **Decision**: by default (`false`) each test's μ0 is
    /// its own measured pure-sliding coefficient `sliding_friction_n / normal_load_n`, the lab
    /// counterpart of MODEL.md's "μ0 defaults to μs", so only δ0 is fitted.
    pub fit_mu0: bool,
    /// δ0 (mm) added to the deterministic grid of starting values; default 0.1 mm.
    pub start_delta0_mm: f64,
    /// Time steps per excitation period of the simulation; default 2000.
    pub steps_per_cycle: usize,
}

impl Default for DahlFitOptions {
    /// As-printed velocities, μ0 per test from the pure-sliding force, 2000 steps per cycle.
    fn default() -> Self {
        DahlFitOptions {
            reading: EmpiricalReading::AsPrinted,
            fit_mu0: false,
            start_delta0_mm: 0.1,
            steps_per_cycle: 2000,
        }
    }
}

/// One lab test: measured against simulated mean vibrating friction coefficient.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DahlTestResult {
    /// 0-based index of the test in the points fitted.
    pub index: usize,
    /// Velocity ratio ξ = va/vs under the fit's reading (dimensionless).
    pub velocity_ratio: f64,
    /// μ0 used for this test (dimensionless).
    pub mu0: f64,
    /// Measured μdf (dimensionless).
    pub measured_mu_df: f64,
    /// Simulated cycle-mean coefficient (dimensionless).
    pub simulated_mu_df: f64,
}

/// The Dahl law calibrated on the vibration lab table (MODEL.md Section 12).
///
/// How well Dahl reproduces the table (lab file, 2000 steps per cycle): **it does not**, for
/// either reading. The simulated cycle mean rises monotonically with δ0, from the Coulomb
/// limit `μ0·(2/π)·asin(1/ξ)` (δ0 ≪ Ua) to a plateau near `μ0·π/(2ξ)` (δ0 ≳ 30 mm ≫ Ua, where
/// the state hardly moves from its cycle average), so the best fit runs to the top of the δ0
/// range (`at_search_bound` is set; any δ0 above ~30 mm gives the same result):
/// - **as printed** (ξ = 3–25), μ0 per test: RMSE 0.0444 (0.050 in the Coulomb limit); the
///   two tests at ξ ≈ 3–4 come out at 0.10–0.13 against 0.069–0.084, the three at ξ = 15–25
///   at 0.018–0.030 against 0.061–0.077. A common fitted μ0 (0.215) gives RMSE 0.0424.
/// - **scaled** (ξ = 300–2500), μ0 per test: simulated 0.0002–0.0014 against 0.061–0.084,
///   RMSE 0.0724; a common μ0 would have to be 20.4 (RMSE 0.0431), not a friction
///   coefficient.
///
/// The lab μdf falls far more slowly with ξ (the empirical `k·ξ^c`, c ≈ −0.06, RMSE 0.0069)
/// than any rate-independent hysteretic law like Dahl can, so the lab table cannot calibrate
/// δ0; keep the default δ0 (0.1 mm) or calibrate it from field data (MODEL.md Section 6).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DahlFit {
    /// The fitted law: δ0 in m; `mu0` is `None` when each test used its own sliding μ0.
    #[serde(serialize_with = "super::serde_laws::dahl")]
    pub law: Dahl,
    /// Fitted pre-sliding distance δ0 (mm).
    pub delta0_mm: f64,
    /// Fitted common μ0 (dimensionless), `None` unless `fit_mu0`.
    pub mu0: Option<f64>,
    /// Reading of the sliding-velocity column used.
    pub reading: EmpiricalReading,
    /// RMSE of the simulated against the measured μdf (dimensionless).
    pub rmse: f64,
    /// Coefficient of determination (dimensionless).
    pub r_squared: f64,
    /// Number of lab tests fitted.
    pub n_points: usize,
    /// Whether δ0 ended at the edge of its search range (1e-4 to 1e3 mm): the data would
    /// pull it further, i.e. Dahl cannot match the table.
    pub at_search_bound: bool,
    /// Whether δ0 is a result (inside its search range, R² ≥ 0), and why not: an unsound fit
    /// is never a value nor a range of δ0 (MODEL.md 10.1).
    pub soundness: Soundness,
    /// Time steps per excitation period used.
    pub steps_per_cycle: usize,
    /// Per test, measured against simulated.
    pub tests: Vec<DahlTestResult>,
    /// The tests fitted.
    pub points: Vec<VibrationPoint>,
}

impl DahlFit {
    /// A TOML `[friction.dahl]` table (`delta0_mm`, and `mu0` when fitted) for a scenario.
    /// **Decision**: the table of a fit that is not sound is written commented out under its
    /// verdict, so a merge never takes it as a value.
    pub fn scenario_fragment(&self) -> String {
        let mut table = format!(
            "[friction.dahl]\ndelta0_mm = {}\n",
            toml_float(self.delta0_mm, 6)
        );
        if let Some(mu0) = self.mu0 {
            table.push_str(&format!("mu0 = {}\n", toml_float(mu0, 6)));
        }
        let head = format!(
            "# Dahl law fitted to {} lab tests (reading: {}): RMSE {}\n",
            self.n_points,
            reading_name(self.reading),
            toml_float(self.rmse, 4),
        );
        if self.soundness.sound {
            return head + &table;
        }
        let commented: String = table.lines().map(|l| format!("# {l}\n")).collect();
        format!("{head}# {}\n{commented}", self.soundness.verdict())
    }

    /// `n` points `(ξ, simulated μdf)` of the fitted law over the lab ξ range, for a
    /// representative test: the tests' mean amplitude, frequency and load, and μ0 the fitted
    /// one or else the tests' mean sliding coefficient; ξ geometrically spaced.
    pub fn curve(&self, n: usize) -> Vec<(f64, f64)> {
        let count = self.points.len().max(1) as f64;
        let mean = |f: fn(&VibrationPoint) -> f64| self.points.iter().map(f).sum::<f64>() / count;
        let mu0 = self.mu0.unwrap_or_else(|| mean(VibrationPoint::sliding_mu));
        let normal_load_n = mean(|p| p.normal_load_n);
        let template = VibrationPoint {
            amplitude_mm: mean(|p| p.amplitude_mm),
            frequency_hz: mean(|p| p.frequency_hz),
            sliding_velocity_mm_s: 1.0,
            normal_load_n,
            sliding_friction_n: mu0 * normal_load_n,
            mu_df: 0.0,
        };
        let per_printed_unit = template.sliding_velocity_for(self.reading);
        let (lo, hi) = range(self.points.iter().map(|p| p.velocity_ratio(self.reading)));
        abscissae(lo, hi, n, true)
            .into_iter()
            .map(|xi| {
                let test = VibrationPoint {
                    sliding_velocity_mm_s: template.vibration_velocity_mm_s()
                        / xi
                        / per_printed_unit,
                    ..template
                };
                let mu = dahl_cycle_mean_coefficient(
                    &test,
                    self.reading,
                    self.delta0_mm,
                    mu0,
                    self.steps_per_cycle,
                );
                (xi, mu)
            })
            .collect()
    }

    /// The lab tests as `(ξ, measured μdf)` under the fit's reading.
    pub fn data_points(&self) -> Vec<(f64, f64)> {
        VibrationPoint::xi_mu_points(&self.points, self.reading)
    }
}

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

/// Fits the Dahl pre-sliding distance δ0 (mm), and with `options.fit_mu0` one common μ0, so
/// that the simulated cycle-mean friction of each lab test matches its measured μdf in the
/// least-squares sense (MODEL.md Section 12).
///
/// δ0 is searched as ln δ0 over 1e-4 to 1e3 mm: a grid of 8 values per decade (plus
/// `options.start_delta0_mm`), then a Nelder–Mead polish from every local minimum of the grid. The simulated mean is proportional
/// to μ0 (the state δ does not depend on it), so the common μ0, when fitted, is solved exactly
/// for each δ0. See [`DahlFit`] for how well the law reproduces the lab table.
///
/// Errors on invalid points or options, or fewer tests than free parameters.
pub fn fit_dahl(
    points: &[VibrationPoint],
    options: DahlFitOptions,
) -> Result<DahlFit, CalibrationError> {
    validate_vibration_points(points)?;
    let start = options.start_delta0_mm;
    if !(start.is_finite() && start > 0.0) {
        return Err(CalibrationError::InvalidOption {
            option: "start_delta0_mm",
            expected: "a positive finite number (mm)",
            value: start,
        });
    }
    let parameters = 1 + usize::from(options.fit_mu0);
    if points.len() < parameters {
        return Err(CalibrationError::TooFewPoints {
            law: "the Dahl law",
            parameters,
            needed: parameters,
            got: points.len(),
            abscissa: "lab tests",
        });
    }
    let reading = options.reading;
    let limit = crate::limits::DAHL_STEPS_PER_CYCLE;
    let steps = options.steps_per_cycle;
    if limit.check(steps).is_err() {
        return Err(CalibrationError::InvalidOption {
            option: "steps_per_cycle",
            expected: "16 to 100000 time steps per cycle (limits::DAHL_STEPS_PER_CYCLE)",
            value: steps as f64,
        });
    }
    let measured: Vec<f64> = points.iter().map(|p| p.mu_df).collect();

    // Per test, the simulated mean divided by μ0, and the μ0 that goes with it.
    let shapes = |delta0_mm: f64| -> Vec<f64> {
        points
            .iter()
            .map(|p| dahl_cycle_mean_coefficient(p, reading, delta0_mm, 1.0, steps))
            .collect()
    };
    let mu0s = |shape: &[f64]| -> Vec<f64> {
        if options.fit_mu0 {
            let num: f64 = shape.iter().zip(&measured).map(|(g, m)| g * m).sum();
            let den: f64 = shape.iter().map(|g| g * g).sum();
            vec![num / den; shape.len()]
        } else {
            points.iter().map(VibrationPoint::sliding_mu).collect()
        }
    };
    let simulate = |delta0_mm: f64| -> Vec<f64> {
        let shape = shapes(delta0_mm);
        shape.iter().zip(mu0s(&shape)).map(|(g, m)| g * m).collect()
    };
    let delta_of = |theta: f64| {
        theta
            .clamp(DELTA0_RANGE_MM.0.ln(), DELTA0_RANGE_MM.1.ln())
            .exp()
    };
    let cost = |theta: &[f64]| {
        let delta0 = delta_of(theta.first().copied().unwrap_or(f64::NAN));
        sum_squared_error(&simulate(delta0), &measured)
    };

    let mut grid: Vec<f64> = abscissae(DELTA0_RANGE_MM.0, DELTA0_RANGE_MM.1, 57, true);
    grid.push(start.clamp(DELTA0_RANGE_MM.0, DELTA0_RANGE_MM.1));
    grid.sort_by(f64::total_cmp);
    let costs: Vec<f64> = grid.iter().map(|d| cost(&[d.ln()])).collect();
    // Polish from every local minimum of the grid (the cost can have several).
    let starts: Vec<Vec<f64>> = (0..grid.len())
        .filter(|&i| {
            let left = i.checked_sub(1).map_or(f64::INFINITY, |j| costs[j]);
            let right = costs.get(i + 1).copied().unwrap_or(f64::INFINITY);
            costs[i].is_finite() && costs[i] <= left && costs[i] <= right
        })
        .map(|i| vec![grid[i].ln()])
        .collect();
    if starts.is_empty() {
        return Err(CalibrationError::Optimizer {
            law: "Dahl",
            message: "no finite simulated friction on the δ0 grid".to_string(),
        });
    }
    let polished = minimize(
        &cost,
        &starts,
        &[0.1],
        MinimizeOptions {
            sd_tolerance: 1e-24,
            max_restarts: 3,
            ..MinimizeOptions::default()
        },
    )?;
    let theta = polished.params[0];
    let delta0_mm = delta_of(theta);
    let at_search_bound = (delta0_mm.ln() - DELTA0_RANGE_MM.0.ln()).abs() < 1e-3
        || (delta0_mm.ln() - DELTA0_RANGE_MM.1.ln()).abs() < 1e-3;

    let shape = shapes(delta0_mm);
    let mu0_used = mu0s(&shape);
    let simulated: Vec<f64> = shape.iter().zip(&mu0_used).map(|(g, m)| g * m).collect();
    let mu0 = options.fit_mu0.then(|| mu0_used.first().copied()).flatten();
    let r_squared = r_squared(&simulated, &measured);
    let bound = at_search_bound.then(|| {
        let (low, high) = DELTA0_RANGE_MM;
        let end = if delta0_mm < (low * high).sqrt() { "bottom" } else { "top" };
        format!(
            "δ0 ended at {} mm, the {end} of its search range ({low:e} to {high:e} mm): the data pull it further, the Dahl law cannot match them",
            toml_float(delta0_mm, 4)
        )
    });
    let tests = points
        .iter()
        .enumerate()
        .map(|(index, p)| DahlTestResult {
            index,
            velocity_ratio: p.velocity_ratio(reading),
            mu0: mu0_used[index],
            measured_mu_df: p.mu_df,
            simulated_mu_df: simulated[index],
        })
        .collect();
    Ok(DahlFit {
        law: Dahl {
            presliding_distance_m: delta0_mm * 1e-3,
            mu0,
        },
        delta0_mm,
        mu0,
        reading,
        rmse: rmse(&simulated, &measured),
        r_squared,
        n_points: points.len(),
        at_search_bound,
        soundness: Soundness::of(bound, r_squared),
        steps_per_cycle: steps,
        tests,
        points: points.to_vec(),
    })
}

fn reading_name(reading: EmpiricalReading) -> &'static str {
    match reading {
        EmpiricalReading::AsPrinted => "as-printed",
        EmpiricalReading::Scaled => "scaled",
    }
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
