//! Dahl pre-sliding distance δ0 (and optionally μ0) fitted to the vibration lab table by
//! simulating each lab test (MODEL.md Section 6 law 3, Section 12): the options are checked,
//! δ0 is searched (a grid of ln δ0, then a polish), and the result is assembled with its
//! quality and soundness. One test's simulation is [`dahl_cycle_mean_coefficient`].

use super::dahl_cycle::dahl_cycle_mean_coefficient;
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
    validate_options(points.len(), options)?;
    let lab = LabSimulation {
        points,
        options,
        measured: points.iter().map(|p| p.mu_df).collect(),
    };
    let delta0_mm = search_delta0_mm(&lab)?;
    Ok(lab.fit_at(delta0_mm))
}

/// Errors when the options of [`fit_dahl`] are invalid or the `n_points` lab tests are fewer
/// than the free parameters.
fn validate_options(n_points: usize, options: DahlFitOptions) -> Result<(), CalibrationError> {
    let start = options.start_delta0_mm;
    if !(start.is_finite() && start > 0.0) {
        return Err(CalibrationError::InvalidOption {
            option: "start_delta0_mm",
            expected: "a positive finite number (mm)",
            value: start,
        });
    }
    let parameters = 1 + usize::from(options.fit_mu0);
    if n_points < parameters {
        return Err(CalibrationError::TooFewPoints {
            law: "the Dahl law",
            parameters,
            needed: parameters,
            got: n_points,
            abscissa: "lab tests",
        });
    }
    let steps = options.steps_per_cycle;
    if crate::limits::DAHL_STEPS_PER_CYCLE.check(steps).is_err() {
        return Err(CalibrationError::InvalidOption {
            option: "steps_per_cycle",
            expected: "16 to 100000 time steps per cycle (limits::DAHL_STEPS_PER_CYCLE)",
            value: steps as f64,
        });
    }
    Ok(())
}

/// The lab tests simulated under the Dahl law at a trial δ0 (MODEL.md Section 12).
struct LabSimulation<'a> {
    /// The tests fitted.
    points: &'a [VibrationPoint],
    /// The fit's options (validated).
    options: DahlFitOptions,
    /// Measured μdf of each test (dimensionless).
    measured: Vec<f64>,
}

impl LabSimulation<'_> {
    /// Per test, the simulated cycle-mean coefficient divided by μ0 at `delta0_mm` (mm).
    fn shapes(&self, delta0_mm: f64) -> Vec<f64> {
        let (reading, steps) = (self.options.reading, self.options.steps_per_cycle);
        self.points
            .iter()
            .map(|p| dahl_cycle_mean_coefficient(p, reading, delta0_mm, 1.0, steps))
            .collect()
    }

    /// The μ0 of each test for these shapes: the least-squares common μ0 when fitted, else
    /// each test's own pure-sliding coefficient.
    fn mu0s(&self, shape: &[f64]) -> Vec<f64> {
        if self.options.fit_mu0 {
            let num: f64 = shape.iter().zip(&self.measured).map(|(g, m)| g * m).sum();
            let den: f64 = shape.iter().map(|g| g * g).sum();
            vec![num / den; shape.len()]
        } else {
            self.points.iter().map(VibrationPoint::sliding_mu).collect()
        }
    }

    /// Per test, the μ0 used and the simulated μdf at `delta0_mm` (mm).
    fn simulate(&self, delta0_mm: f64) -> (Vec<f64>, Vec<f64>) {
        let shape = self.shapes(delta0_mm);
        let mu0s = self.mu0s(&shape);
        let simulated = shape.iter().zip(&mu0s).map(|(g, m)| g * m).collect();
        (mu0s, simulated)
    }

    /// Sum of squared errors of the simulated against the measured μdf at `delta0_mm` (mm).
    fn cost(&self, delta0_mm: f64) -> f64 {
        sum_squared_error(&self.simulate(delta0_mm).1, &self.measured)
    }

    /// The fit result with δ0 = `delta0_mm` (mm): the law, its quality, its soundness and
    /// each test measured against simulated.
    fn fit_at(&self, delta0_mm: f64) -> DahlFit {
        let reading = self.options.reading;
        let (mu0_used, simulated) = self.simulate(delta0_mm);
        let mu0 = self
            .options
            .fit_mu0
            .then(|| mu0_used.first().copied())
            .flatten();
        let r_squared = r_squared(&simulated, &self.measured);
        let bound = search_bound_note(delta0_mm);
        let tests = self
            .points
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
        DahlFit {
            law: Dahl {
                presliding_distance_m: delta0_mm * 1e-3,
                mu0,
            },
            delta0_mm,
            mu0,
            reading,
            rmse: rmse(&simulated, &self.measured),
            r_squared,
            n_points: self.points.len(),
            at_search_bound: bound.is_some(),
            soundness: Soundness::of(bound, r_squared),
            steps_per_cycle: self.options.steps_per_cycle,
            tests,
            points: self.points.to_vec(),
        }
    }
}

/// δ0 (mm) of a trial `ln δ0` (δ0 in mm), clamped to its search range [`DELTA0_RANGE_MM`].
fn delta0_of_ln_mm(theta: f64) -> f64 {
    theta
        .clamp(DELTA0_RANGE_MM.0.ln(), DELTA0_RANGE_MM.1.ln())
        .exp()
}

/// The least-squares δ0 (mm): the cost on a grid of ln δ0 (8 values per decade plus the
/// option's start), then a Nelder–Mead polish from every local minimum of the grid (the cost
/// can have several). Errors when no grid value gives a finite cost.
fn search_delta0_mm(lab: &LabSimulation) -> Result<f64, CalibrationError> {
    let cost =
        |theta: &[f64]| lab.cost(delta0_of_ln_mm(theta.first().copied().unwrap_or(f64::NAN)));
    let (low, high) = DELTA0_RANGE_MM;
    let mut grid: Vec<f64> = abscissae(low, high, 57, true);
    grid.push(lab.options.start_delta0_mm.clamp(low, high));
    grid.sort_by(f64::total_cmp);
    let costs: Vec<f64> = grid.iter().map(|d| cost(&[d.ln()])).collect();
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
    Ok(delta0_of_ln_mm(polished.params[0]))
}

/// Why a δ0 (mm) at the edge of its search range (within 0.1 % in ln δ0) is not a result,
/// `None` inside it.
fn search_bound_note(delta0_mm: f64) -> Option<String> {
    let (low, high) = DELTA0_RANGE_MM;
    let at_bound =
        (delta0_mm.ln() - low.ln()).abs() < 1e-3 || (delta0_mm.ln() - high.ln()).abs() < 1e-3;
    at_bound.then(|| {
        let end = if delta0_mm < (low * high).sqrt() { "bottom" } else { "top" };
        format!(
            "δ0 ended at {} mm, the {end} of its search range ({low:e} to {high:e} mm): the data pull it further, the Dahl law cannot match them",
            toml_float(delta0_mm, 4)
        )
    })
}

fn reading_name(reading: EmpiricalReading) -> &'static str {
    match reading {
        EmpiricalReading::AsPrinted => "as-printed",
        EmpiricalReading::Scaled => "scaled",
    }
}
