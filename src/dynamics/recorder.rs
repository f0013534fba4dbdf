//! The recorder: it observes the state after each step and each period and keeps what the
//! metrics are made of (MODEL.md Section 8): load statistics over the averaging window, the
//! per-node friction and amplitude sums, the zone history, the decimated time series and,
//! for the reference stepper, the energy ledger (Section 7 check). It produces the
//! [`RawRun`].

use super::constants::RunConstants;
use super::state::RunState;

/// Decimated time series of a run (for charts and CSV).
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct TimeSeries {
    /// Time (s).
    pub time_s: Vec<f64>,
    /// Hook load: tension of the top element (N).
    pub hook_load_n: Vec<f64>,
    /// Weight on bit (N).
    pub wob_n: Vec<f64>,
    /// HOT excitation force Fe(t) (N).
    pub hot_force_n: Vec<f64>,
}

/// Running statistics of a scalar over the averaging window.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Stats {
    /// Mean.
    pub mean: f64,
    /// Minimum.
    pub min: f64,
    /// Maximum.
    pub max: f64,
    /// Standard deviation.
    pub std: f64,
}

#[derive(Debug, Clone, Copy)]
struct Accumulator {
    n: f64,
    sum: f64,
    sum_sq: f64,
    min: f64,
    max: f64,
}

impl Accumulator {
    fn new() -> Self {
        Accumulator {
            n: 0.0,
            sum: 0.0,
            sum_sq: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }
    fn push(&mut self, x: f64) {
        self.n += 1.0;
        self.sum += x;
        self.sum_sq += x * x;
        self.min = self.min.min(x);
        self.max = self.max.max(x);
    }
    fn stats(&self) -> Stats {
        let mean = self.sum / self.n;
        Stats {
            mean,
            min: self.min,
            max: self.max,
            std: (self.sum_sq / self.n - mean * mean).max(0.0).sqrt(),
        }
    }
}

/// Energy bookkeeping of a run (J), from the reference stepper (MODEL.md Section 7 check).
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct EnergyLedger {
    /// Work of the HOT force.
    pub hot_work_j: f64,
    /// Work of gravity (axial buoyed weight).
    pub gravity_work_j: f64,
    /// Work of the hook on the string (negative: the hook holds the string back).
    pub hook_work_j: f64,
    /// Work of the bit force.
    pub bit_work_j: f64,
    /// Energy taken out by friction (positive = dissipated).
    pub friction_dissipation_j: f64,
    /// Energy taken out by the damping (positive = dissipated).
    pub damping_dissipation_j: f64,
    /// Kinetic energy change.
    pub kinetic_change_j: f64,
    /// Elastic (spring) energy change, the bit–rock spring excluded (its work is bit work).
    pub elastic_change_j: f64,
}

impl EnergyLedger {
    /// Input minus output minus storage (J); zero for a perfect balance.
    pub fn residual_j(&self) -> f64 {
        self.hot_work_j + self.gravity_work_j + self.hook_work_j + self.bit_work_j
            - self.friction_dissipation_j
            - self.damping_dissipation_j
            - self.kinetic_change_j
            - self.elastic_change_j
    }
}

/// What a run returns before metrics are formed.
#[derive(Debug, Clone)]
pub struct RawRun {
    /// Effective time step (s).
    pub dt_s: f64,
    /// Stability bound (s).
    pub dt_bound_s: f64,
    /// Steps per excitation period.
    pub steps_per_period: usize,
    /// Total steps.
    pub steps: u64,
    /// Whole periods in the averaging window.
    pub averaging_periods: usize,
    /// Hook load over the averaging window.
    pub hook_load: Stats,
    /// WOB over the averaging window.
    pub wob: Stats,
    /// Mean per-period vibration amplitude of each node over the averaging window (m/s).
    pub mean_va_m_per_s: Vec<f64>,
    /// Mean friction force on each node over the averaging window (N, signed: negative = uphole).
    pub mean_friction_n: Vec<f64>,
    /// Number of nodes in the vibrating zone at the end of each period.
    pub zone_nodes_per_period: Vec<u32>,
    /// Largest |v − vs| at period ends in the averaging window (m/s): large with Fa = 0 means stick-slip.
    pub max_velocity_departure_m_per_s: f64,
    /// Fraction of period-end snapshots in the averaging window with a node at rest.
    pub stuck_fraction: f64,
    /// Node displacements u at the end of the run (m), hook to bit.
    pub final_displacement_m: Vec<f64>,
    /// Node velocities v at the end of the run (m/s), hook to bit.
    pub final_velocity_m_per_s: Vec<f64>,
    /// Decimated series when asked for.
    pub series: Option<TimeSeries>,
    /// Energy ledger (reference stepper only).
    pub energy: Option<EnergyLedger>,
}

/// What a run keeps while it runs.
pub(crate) struct Recorder {
    hook: Accumulator,
    wob: Accumulator,
    /// Σ friction force over the averaging steps per node (N·steps), summed by the kernels.
    pub friction_sum_n: Vec<f64>,
    va_sum: Vec<f64>,
    zone_history: Vec<u32>,
    max_departure: f64,
    stuck_snapshots: usize,
    series: Option<TimeSeries>,
    series_stride: u64,
    /// The energy ledger, kept by the reference stepper only.
    pub energy: Option<EnergyLedger>,
}

impl Recorder {
    /// An empty recorder for the run `c` (the reference stepper adds the energy ledger).
    pub fn new(c: &RunConstants) -> Recorder {
        let nodes = c.model.nodes();
        Recorder {
            hook: Accumulator::new(),
            wob: Accumulator::new(),
            friction_sum_n: vec![0.0; nodes],
            va_sum: vec![0.0; nodes],
            zone_history: Vec::with_capacity(c.total_periods),
            max_departure: 0.0,
            stuck_snapshots: 0,
            series: c.spec.record_series.then(TimeSeries::default),
            series_stride: (c.total_steps() / 20_000).max(1),
            energy: None,
        }
    }

    /// After a step, before the clock moves on: hook load and WOB, and every
    /// `series_stride`-th step a sample of the series.
    #[inline(always)]
    pub fn observe_step(&mut self, c: &RunConstants, x: &RunState, accumulate: bool) {
        let hook_load = c.model.element_stiffness_n_per_m[0] * (x.vars.u[1] - x.vars.u[0]);
        if accumulate {
            self.hook.push(hook_load);
            self.wob.push(x.wob_n);
        }
        if let Some(series) = &mut self.series {
            if x.step_index % self.series_stride == 0 {
                series.time_s.push(x.step_index as f64 * c.dt_s);
                series.hook_load_n.push(hook_load);
                series.wob_n.push(x.wob_n);
                series.hot_force_n.push(x.hot_force_n);
            }
        }
    }

    /// After a period has been closed ([`RunState::close_period`], `zone_nodes` in the
    /// zone): the amplitude sums, the departure from steady sliding and the zone history.
    pub fn observe_period(
        &mut self,
        c: &RunConstants,
        x: &RunState,
        zone_nodes: u32,
        accumulate: bool,
    ) {
        if accumulate {
            let vs = c.model.sliding_velocity_m_per_s;
            let mut departure: f64 = 0.0;
            let mut stuck = false;
            for j in 1..=c.model.bit_node() {
                let v = x.vars.v[j];
                departure = departure.max((v - vs).abs());
                stuck |= v == 0.0;
                self.va_sum[j] += x.zone.period_va_m_per_s[j];
            }
            self.max_departure = self.max_departure.max(departure);
            self.stuck_snapshots += stuck as usize;
        }
        self.zone_history.push(zone_nodes);
    }

    /// The run's raw results.
    pub fn finish(self, c: &RunConstants, x: &RunState) -> RawRun {
        let averaging = c.averaging_periods as f64;
        let avg_steps = (c.averaging_periods * c.steps_per_period) as f64;
        RawRun {
            dt_s: c.dt_s,
            dt_bound_s: c.dt_bound_s,
            steps_per_period: c.steps_per_period,
            steps: x.step_index,
            averaging_periods: c.averaging_periods,
            hook_load: self.hook.stats(),
            wob: self.wob.stats(),
            mean_va_m_per_s: self.va_sum.iter().map(|s| s / averaging).collect(),
            mean_friction_n: self.friction_sum_n.iter().map(|s| s / avg_steps).collect(),
            zone_nodes_per_period: self.zone_history,
            max_velocity_departure_m_per_s: self.max_departure,
            stuck_fraction: self.stuck_snapshots as f64 / averaging,
            final_displacement_m: x.vars.u[..c.model.nodes()].to_vec(),
            final_velocity_m_per_s: x.vars.v[..c.model.nodes()].to_vec(),
            series: self.series,
            energy: self.energy,
        }
    }
}
