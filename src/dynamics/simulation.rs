//! One run: set-up from the static state, the step loop (fast kernels or the clear
//! reference), the per-period lock-in and zoning (MODEL.md Section 6), and the raw
//! accumulations the metrics are made of (Section 8).

use super::kernel::{
    CoulombScheme, DahlScheme, DrDahlScheme, DrEmpiricalScheme, DrScheme, EmpiricalZone, Kernels,
    NodeConsts, NodeVars, SchemeKernel, StepScalars,
};
use super::lockin::LockIn;
use super::{
    BitMode, DynamicModel, DynamicsError, ExcitationMode, FrictionScheme, RunSpec, TimeStep,
};
use std::f64::consts::PI;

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

/// Which step implementation runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stepper {
    /// The fused, monomorphised kernels (production).
    Fast,
    /// A clear per-node loop with an energy ledger (verification).
    Reference,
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
    /// Decimated series when asked for.
    pub series: Option<TimeSeries>,
    /// Energy ledger (reference stepper only).
    pub energy: Option<EnergyLedger>,
}

/// Run one simulation of `model` as `spec` asks, with the fast kernels or the reference.
pub fn run(
    model: &DynamicModel,
    spec: &RunSpec,
    stepper: Stepper,
) -> Result<RawRun, DynamicsError> {
    let mut sim = Setup::new(model, spec)?;
    match (stepper, spec.friction.scheme) {
        (Stepper::Reference, _) => sim.drive_reference(),
        (Stepper::Fast, FrictionScheme::Coulomb) => sim.drive_fast::<CoulombScheme>(),
        (Stepper::Fast, FrictionScheme::Dahl) => sim.drive_fast::<DahlScheme>(),
        (Stepper::Fast, FrictionScheme::DrDahl) => sim.drive_fast::<DrDahlScheme>(),
        (Stepper::Fast, FrictionScheme::DrEmpirical) => sim.drive_fast::<DrEmpiricalScheme>(),
        (Stepper::Fast, FrictionScheme::DieterichRuina) => sim.drive_fast::<DrScheme>(),
    }
}

/// Which instruction set the fast kernels run with, detected at run time: `"avx512"`
/// (AVX-512 F/DQ/VL with AVX2 and FMA), `"avx2"` (AVX2 and FMA), else `"baseline"`.
/// `HOTADVISOR_SIMD=avx2` or `HOTADVISOR_SIMD=baseline` narrows the choice. The two AVX paths
/// give the same results bit for bit; the baseline (no fused multiply-add) agrees to round-off.
pub fn simd_level() -> &'static str {
    #[cfg(target_arch = "x86_64")]
    {
        let forced = std::env::var("HOTADVISOR_SIMD").ok();
        let allow = |level: &str| match forced.as_deref() {
            Some("baseline") => false,
            Some("avx2") => level == "avx2",
            _ => true,
        };
        let avx2 = std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma");
        if allow("avx512")
            && avx2
            && std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512dq")
            && std::arch::is_x86_feature_detected!("avx512vl")
        {
            return "avx512";
        }
        if allow("avx2") && avx2 {
            return "avx2";
        }
    }
    "baseline"
}

/// Choose the time step (MODEL.md Section 7): returns (dt, bound, steps per period).
pub fn choose_time_step(
    model: &DynamicModel,
    spec: &RunSpec,
    dahl_kt: &[f64],
) -> Result<(f64, f64, usize), DynamicsError> {
    let kb = spec.bit_spring_n_per_m();
    let uses_dahl = matches!(
        spec.friction.scheme,
        FrictionScheme::Dahl | FrictionScheme::DrDahl
    );
    let kt = |j: usize| dahl_kt[j];
    let bound = model.stable_time_step_s(kb, if uses_dahl { Some(&kt) } else { None });
    let period = 1.0 / spec.frequency_hz;
    let wanted = match spec.time_step {
        TimeStep::Auto => spec.courant * bound,
        TimeStep::Fixed(dt) => {
            if dt > bound {
                return Err(DynamicsError::UnstableTimeStep {
                    dt_s: dt,
                    bound_s: bound,
                });
            }
            dt
        }
    };
    let steps = (period / wanted - 1e-9).ceil().max(2.0);
    if !(steps.is_finite() && steps < 1e9) {
        return Err(DynamicsError::TooManySteps {
            dt_s: wanted,
            period_s: period,
        });
    }
    Ok((period / steps, bound, steps as usize))
}

struct Setup<'m> {
    model: &'m DynamicModel,
    spec: RunSpec,
    consts: NodeConsts,
    vars: NodeVars,
    emp: EmpiricalZone,
    scalars: StepScalars,
    dt: f64,
    dt_bound: f64,
    steps_per_period: usize,
    total_periods: usize,
    averaging_periods: usize,
    sliding_mu: f64,
    lock_in: LockIn,
    excitation_table: Vec<f64>,
    runs: Vec<(usize, usize, bool)>,
    in_zone: Vec<bool>,
    va_sum: Vec<f64>,
    rock_face0: f64,
    step_index: u64,
    hook: Accumulator,
    wob: Accumulator,
    series: Option<TimeSeries>,
    series_stride: u64,
    zone_history: Vec<u32>,
    max_departure: f64,
    stuck_snapshots: usize,
    energy: Option<EnergyLedger>,
    period_start_v: Vec<f64>,
    /// Displacement at the start of the current period (m): its change over the period is
    /// the DC term of the lock-in window, the empirical zone's mean-force direction.
    period_start_u: Vec<f64>,
    wob_now: f64,
    hot_force_now: f64,
}

impl<'m> Setup<'m> {
    fn new(model: &'m DynamicModel, spec: &RunSpec) -> Result<Self, DynamicsError> {
        spec_check(spec)?;
        let nodes = model.nodes();
        let n = model.bit_node();
        let vs = model.sliding_velocity_m_per_s;
        let f = &spec.friction;
        // μs: the sliding coefficient the statics used (the node capacities carry it).
        let sliding_mu = f.sliding_mu(vs);
        let mu0_ratio = f.dahl.mu0.map_or(1.0, |mu0| mu0 / sliding_mu);
        let delta0 = f.dahl.presliding_distance_m;
        let dahl_kt: Vec<f64> = model
            .node_sliding_friction_n
            .iter()
            .map(|&cap| mu0_ratio * cap / delta0)
            .collect();
        let periods = spec.whole_periods();
        let limit = crate::limits::RUN_PERIODS;
        if periods > limit.max as f64 {
            return Err(DynamicsError::TooManyPeriods {
                duration_s: spec.duration_s,
                frequency_hz: spec.frequency_hz,
                periods,
                max: limit.max,
            });
        }
        let (dt, dt_bound, steps_per_period) = choose_time_step(model, spec, &dahl_kt)?;
        let period = 1.0 / spec.frequency_hz;
        let total_periods = periods as usize;
        let averaging_periods =
            ((spec.averaging_s / period).round() as usize).clamp(1, total_periods);
        let m = &model.node_mass_kg;
        let consts = NodeConsts {
            k: model.element_stiffness_n_per_m.clone(),
            dt_over_m: m.iter().map(|&mj| dt / mj).collect(),
            m_over_dt: m.iter().map(|&mj| mj / dt).collect(),
            stick_cap: m
                .iter()
                .zip(&model.node_sliding_friction_n)
                .map(|(&mj, &cap)| dt / mj * cap)
                .collect(),
            dahl_kt,
            normal_dt_over_m: m
                .iter()
                .zip(&model.node_normal_force_n)
                .map(|(&mj, &nj)| dt / mj * nj)
                .collect(),
        };
        let mut u = model.initial_displacement_m.clone();
        u.push(0.0);
        let delta_init = delta0 / mu0_ratio;
        let vars = NodeVars {
            u_next: u.clone(),
            u,
            v: vec![vs; nodes],
            delta: vec![delta_init; nodes],
            dahl_slip: vec![0.0; nodes],
            vbar: vec![vs; nodes],
            lock_re: vec![0.0; nodes],
            lock_im: vec![0.0; nodes],
            friction_sum: vec![0.0; nodes],
            applied: model.node_axial_weight_n.clone(),
        };
        let emp = EmpiricalZone {
            mean_force: vec![0.0; nodes],
            ceq: vec![0.0; nodes],
            ceq_dt_over_m: vec![0.0; nodes],
            inv_one_plus: vec![1.0; nodes],
        };
        let dr = &f.dieterich_ruina;
        let alpha = spec.damping_alpha_per_s;
        let scalars = StepScalars {
            dt,
            keep: 1.0 - alpha * dt,
            drift: alpha * dt * vs,
            cos_phase: 1.0,
            sin_phase: 0.0,
            dt_over_delta0: dt / delta0,
            delta0,
            lowpass: 1.0 - (-dt * spec.frequency_hz).exp(),
            dr: [
                dr.mu_star - dr.a * dr.v_star_mm_s.ln(),
                dr.a - dr.b,
                dr.b,
                dr.c,
                dr.v_star_mm_s,
                dr.eps_mm_s,
            ],
        };
        let omega = 2.0 * PI * spec.frequency_hz;
        let lock_in = LockIn::new(spec.frequency_hz, dt, steps_per_period);
        let excitation_table = (0..steps_per_period)
            .map(|k| spec.amplitude_n * (omega * k as f64 * dt).sin())
            .collect();
        let total_steps = (total_periods * steps_per_period) as u64;
        let series_stride = (total_steps / 20_000).max(1);
        let rock_face0 =
            model.initial_displacement_m[n] - model.wob_set_point_n / spec.bit_stiffness_n_per_m;

        Ok(Setup {
            model,
            spec: *spec,
            consts,
            vars,
            emp,
            scalars,
            dt,
            dt_bound,
            steps_per_period,
            total_periods,
            averaging_periods,
            sliding_mu,
            lock_in,
            excitation_table,
            runs: vec![(1, n + 1, false)],
            in_zone: vec![false; nodes],
            va_sum: vec![0.0; nodes],
            rock_face0,
            step_index: 0,
            hook: Accumulator::new(),
            wob: Accumulator::new(),
            series: spec.record_series.then(TimeSeries::default),
            series_stride,
            zone_history: Vec::with_capacity(total_periods),
            max_departure: 0.0,
            stuck_snapshots: 0,
            energy: None,
            period_start_v: vec![vs; nodes],
            period_start_u: model.initial_displacement_m.clone(),
            wob_now: model.wob_set_point_n,
            hot_force_now: 0.0,
        })
    }

    /// Forces that change every step: HOT excitation and the bit (MODEL.md Section 5).
    #[inline(always)]
    fn apply_boundary_forces(&mut self, k_in_period: usize) {
        let m = self.model;
        let (hu, hl, n) = (m.hot_upper_node, m.hot_lower_node, m.bit_node());
        let g = &m.node_axial_weight_n;
        let fe = self.excitation_table[k_in_period];
        let t = self.step_index as f64 * self.dt;
        let wob = match self.spec.bit {
            BitMode::Force => m.wob_set_point_n,
            BitMode::Rock => {
                let face = self.rock_face0 + m.sliding_velocity_m_per_s * t;
                let u_bit = self.vars.u[n];
                let v_bit = self.vars.v[n];
                (self.spec.bit_stiffness_n_per_m * (u_bit - face)
                    + self.spec.bit_damping_n_s_per_m * (v_bit - m.sliding_velocity_m_per_s))
                    .max(0.0)
            }
        };
        let applied = &mut self.vars.applied;
        applied[hu] = g[hu];
        applied[hl] = g[hl];
        applied[n] = g[n];
        match self.spec.excitation {
            ExcitationMode::External => applied[hu] += fe,
            ExcitationMode::Pair => {
                applied[hu] -= fe;
                applied[hl] += fe;
            }
        }
        applied[n] -= wob;
        self.wob_now = wob;
        self.hot_force_now = fe;
    }

    #[inline(always)]
    fn finish_step(&mut self, accumulate: bool) {
        let m = self.model;
        let hook_load = m.element_stiffness_n_per_m[0] * (self.vars.u[1] - self.vars.u[0]);
        if accumulate {
            self.hook.push(hook_load);
            self.wob.push(self.wob_now);
        }
        if let Some(series) = &mut self.series {
            if self.step_index % self.series_stride == 0 {
                series.time_s.push(self.step_index as f64 * self.dt);
                series.hook_load_n.push(hook_load);
                series.wob_n.push(self.wob_now);
                series.hot_force_n.push(self.hot_force_now);
            }
        }
        self.step_index += 1;
        self.vars.u_next[0] = m.initial_displacement_m[0]
            + m.sliding_velocity_m_per_s * (self.step_index as f64 * self.dt);
        std::mem::swap(&mut self.vars.u, &mut self.vars.u_next);
    }

    /// One step with the fused kernels of scheme `S`.
    #[inline(always)]
    fn step_fast<S: SchemeKernel, const FMA: bool>(&mut self, accumulate: bool) {
        let k_in_period = (self.step_index % self.steps_per_period as u64) as usize;
        self.apply_boundary_forces(k_in_period);
        self.scalars.cos_phase = self.lock_in.cos[k_in_period];
        self.scalars.sin_phase = self.lock_in.sin[k_in_period];
        let kernels = Kernels {
            c: &self.consts,
            emp: &self.emp,
        };
        let s = self.scalars;
        for &(lo, hi, inside) in &self.runs {
            match (inside, accumulate) {
                (false, false) => S::outside::<false, FMA>(&kernels, &mut self.vars, lo, hi, &s),
                (false, true) => S::outside::<true, FMA>(&kernels, &mut self.vars, lo, hi, &s),
                (true, false) => S::inside::<false, FMA>(&kernels, &mut self.vars, lo, hi, &s),
                (true, true) => S::inside::<true, FMA>(&kernels, &mut self.vars, lo, hi, &s),
            }
        }
        self.finish_step(accumulate);
    }

    /// One step of the clear reference: a plain loop over nodes, one friction law chosen per
    /// node by a `match`, and the energy ledger. Same arithmetic as the kernels.
    fn step_reference(&mut self, accumulate: bool) {
        use super::kernel::{clamp_symmetric, dahl_update, dr_mu};
        let k_in_period = (self.step_index % self.steps_per_period as u64) as usize;
        self.apply_boundary_forces(k_in_period);
        let s = StepScalars {
            cos_phase: self.lock_in.cos[k_in_period],
            sin_phase: self.lock_in.sin[k_in_period],
            ..self.scalars
        };
        let model = self.model;
        let c = &self.consts;
        let x = &mut self.vars;
        let scheme = self.spec.friction.scheme;
        let vs = model.sliding_velocity_m_per_s;
        let n = model.bit_node();
        let ledger = self.energy.get_or_insert_with(EnergyLedger::default);
        let elastic_before: f64 = (0..n)
            .map(|e| 0.5 * c.k[e] * (x.u[e + 1] - x.u[e]).powi(2))
            .sum();
        for j in 1..=n {
            let k_above = c.k[j - 1];
            let k_below = c.k[j];
            let internal = k_below * (x.u[j + 1] - x.u[j]) - k_above * (x.u[j] - x.u[j - 1]);
            let force = internal + x.applied[j];
            let v_old = x.v[j];
            let trial = (v_old * s.keep + s.drift) + c.dt_over_m[j] * force;
            let inside = self.in_zone[j];
            let (v_new, friction) = match (scheme, inside) {
                (FrictionScheme::Dahl, _) | (FrictionScheme::DrDahl, true) => {
                    let friction = -c.dahl_kt[j] * x.delta[j];
                    let v_new = trial + c.dt_over_m[j] * friction;
                    x.delta[j] = dahl_update::<false>(x.delta[j], v_new, &s);
                    (v_new, friction)
                }
                (FrictionScheme::DrEmpirical, true) => {
                    let mean = self.emp.mean_force[j];
                    let trial = trial + c.dt_over_m[j] * mean;
                    let v_new =
                        (trial + self.emp.ceq_dt_over_m[j] * x.vbar[j]) * self.emp.inv_one_plus[j];
                    let friction = mean - self.emp.ceq[j] * (v_new - x.vbar[j]);
                    x.vbar[j] += s.lowpass * (v_new - x.vbar[j]);
                    (v_new, friction)
                }
                (FrictionScheme::DieterichRuina, _) => {
                    let cap = dr_mu::<false>(trial, &s) * c.normal_dt_over_m[j];
                    let held = clamp_symmetric(trial, cap);
                    (trial - held, -held * c.m_over_dt[j])
                }
                (
                    FrictionScheme::Coulomb | FrictionScheme::DrDahl | FrictionScheme::DrEmpirical,
                    _,
                ) => {
                    let cap = c.stick_cap[j];
                    let held = clamp_symmetric(trial, cap);
                    let v_new = trial - held;
                    match scheme {
                        FrictionScheme::DrDahl => {
                            x.delta[j] = dahl_update::<false>(x.delta[j], v_new, &s)
                        }
                        FrictionScheme::DrEmpirical => x.vbar[j] += s.lowpass * (v_new - x.vbar[j]),
                        _ => {}
                    }
                    (v_new, -held * c.m_over_dt[j])
                }
            };
            x.v[j] = v_new;
            x.u_next[j] = x.u[j] + s.dt * v_new;
            x.lock_re[j] += v_new * s.cos_phase;
            x.lock_im[j] += v_new * s.sin_phase;
            if accumulate {
                x.friction_sum[j] += friction;
            }
            // Work over the step with the mid-step velocity; forces at t_n.
            let mass = model.node_mass_kg[j];
            let v_mid = 0.5 * (v_old + v_new);
            let work = |f: f64| f * v_mid * s.dt;
            ledger.gravity_work_j += work(model.node_axial_weight_n[j]);
            ledger.friction_dissipation_j -= work(friction);
            ledger.damping_dissipation_j -=
                work(-self.spec.damping_alpha_per_s * mass * (v_old - vs));
            ledger.kinetic_change_j += 0.5 * mass * (v_new * v_new - v_old * v_old);
            let excitation = x.applied[j] - model.node_axial_weight_n[j]
                + if j == n { self.wob_now } else { 0.0 };
            ledger.hot_work_j += work(excitation);
            if j == n {
                ledger.bit_work_j += work(-self.wob_now);
            }
        }
        ledger.hook_work_j -= c.k[0] * (x.u[1] - x.u[0]) * vs * s.dt;
        let mut elastic_after = 0.0;
        let u_top_next =
            model.initial_displacement_m[0] + vs * ((self.step_index + 1) as f64 * self.dt);
        for e in 0..n {
            let upper = if e == 0 { u_top_next } else { x.u_next[e] };
            elastic_after += 0.5 * c.k[e] * (x.u_next[e + 1] - upper).powi(2);
        }
        ledger.elastic_change_j += elastic_after - elastic_before;
        self.finish_step(accumulate);
    }

    /// Drive the whole run with the fused kernels of scheme `S`, on the widest instruction
    /// set the processor offers.
    fn drive_fast<S: SchemeKernel>(&mut self) -> Result<RawRun, DynamicsError> {
        #[cfg(target_arch = "x86_64")]
        match simd_level() {
            // SAFETY: the processor supports these instructions (checked by `simd_level`).
            "avx512" => return unsafe { self.drive_fast_avx512::<S>() },
            "avx2" => return unsafe { self.drive_fast_avx2::<S>() },
            _ => {}
        }
        self.drive_fast_body::<S, false>()
    }

    /// The same loop compiled with AVX2 (vector width 4), with fused multiply-adds in `exp`
    /// and `ln`: results agree with the baseline path to round-off, not bit for bit (each path
    /// is deterministic on its own).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn drive_fast_avx2<S: SchemeKernel>(&mut self) -> Result<RawRun, DynamicsError> {
        self.drive_fast_body::<S, true>()
    }

    /// The same loop compiled with AVX-512 (vector width 8); the same arithmetic as the AVX2
    /// path node by node, so the same results bit for bit.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,fma")]
    unsafe fn drive_fast_avx512<S: SchemeKernel>(&mut self) -> Result<RawRun, DynamicsError> {
        self.drive_fast_body::<S, true>()
    }

    /// The run loop; `FMA` selects fused multiply-adds in the friction laws' `exp` and `ln`.
    #[inline(always)]
    fn drive_fast_body<S: SchemeKernel, const FMA: bool>(
        &mut self,
    ) -> Result<RawRun, DynamicsError> {
        for period in 0..self.total_periods {
            let accumulate = self.begin_period(period);
            for _ in 0..self.steps_per_period {
                self.step_fast::<S, FMA>(accumulate);
            }
            self.end_period(period)?;
        }
        Ok(self.finish())
    }

    /// Drive the whole run with the clear reference stepper.
    fn drive_reference(&mut self) -> Result<RawRun, DynamicsError> {
        for period in 0..self.total_periods {
            let accumulate = self.begin_period(period);
            for _ in 0..self.steps_per_period {
                self.step_reference(accumulate);
            }
            self.end_period(period)?;
        }
        Ok(self.finish())
    }

    /// Whether friction is accumulated in `period`: the final averaging window.
    fn begin_period(&self, period: usize) -> bool {
        period >= self.total_periods - self.averaging_periods
    }

    fn finish(&mut self) -> RawRun {
        let nodes = self.model.nodes();
        let avg_steps = (self.averaging_periods * self.steps_per_period) as f64;
        RawRun {
            dt_s: self.dt,
            dt_bound_s: self.dt_bound,
            steps_per_period: self.steps_per_period,
            steps: self.step_index,
            averaging_periods: self.averaging_periods,
            hook_load: self.hook.stats(),
            wob: self.wob.stats(),
            mean_va_m_per_s: self
                .va_sum
                .iter()
                .map(|s| s / self.averaging_periods as f64)
                .collect(),
            mean_friction_n: (0..nodes)
                .map(|j| self.vars.friction_sum[j] / avg_steps)
                .collect(),
            zone_nodes_per_period: std::mem::take(&mut self.zone_history),
            max_velocity_departure_m_per_s: self.max_departure,
            stuck_fraction: self.stuck_snapshots as f64 / self.averaging_periods as f64,
            series: self.series.take(),
            energy: self.energy,
        }
    }

    /// End of an excitation period: lock-in amplitudes, zone membership for the next period,
    /// empirical zone coefficients, divergence guard (MODEL.md Sections 6 and 7).
    fn end_period(&mut self, period: usize) -> Result<(), DynamicsError> {
        let accumulate = period >= self.total_periods - self.averaging_periods;
        let n = self.model.bit_node();
        let vs = self.model.sliding_velocity_m_per_s;
        let zonal = matches!(
            self.spec.friction.scheme,
            FrictionScheme::DrDahl | FrictionScheme::DrEmpirical
        );
        let mut zone_count = 0u32;
        let mut departure: f64 = 0.0;
        let mut stuck = false;
        for j in 1..=n {
            let va = self.lock_in.amplitude(
                self.vars.lock_re[j],
                self.vars.lock_im[j],
                self.vars.v[j] - self.period_start_v[j],
            );
            self.period_start_v[j] = self.vars.v[j];
            let period_mean_v = (self.vars.u[j] - self.period_start_u[j]) * self.spec.frequency_hz;
            self.period_start_u[j] = self.vars.u[j];
            self.vars.lock_re[j] = 0.0;
            self.vars.lock_im[j] = 0.0;
            if !va.is_finite() || !self.vars.v[j].is_finite() || !self.vars.u[j].is_finite() {
                return Err(DynamicsError::Diverged {
                    time_s: self.step_index as f64 * self.dt,
                    node: j,
                    md_m: self.model.node_md_m[j],
                });
            }
            let dv = (self.vars.v[j] - vs).abs();
            if dv > 1e3 * vs.max(1e-3) + 10.0 {
                return Err(DynamicsError::Runaway {
                    time_s: self.step_index as f64 * self.dt,
                    node: j,
                    md_m: self.model.node_md_m[j],
                    velocity_m_per_s: self.vars.v[j],
                });
            }
            departure = departure.max(dv);
            stuck |= self.vars.v[j] == 0.0;
            if accumulate {
                self.va_sum[j] += va;
            }
            let inside = zonal && va > vs;
            if inside && !self.in_zone[j] {
                self.form_dahl_state(j);
            }
            self.in_zone[j] = inside;
            zone_count += inside as u32;
            if inside && self.spec.friction.scheme == FrictionScheme::DrEmpirical {
                self.set_empirical_coefficients(j, va, period_mean_v);
            }
        }
        if accumulate {
            self.max_departure = self.max_departure.max(departure);
            self.stuck_snapshots += stuck as usize;
        }
        self.zone_history.push(zone_count);
        if zonal {
            self.rebuild_runs();
        }
        Ok(())
    }

    /// Node j enters the zone at this period end: inside, its Dahl state is integrated every
    /// step, so form it from its lazy segment (see [`super::kernel::dahl_materialise`]). A node
    /// leaving the zone needs nothing: its slip is zero, so its lazy segment starts from its
    /// current state.
    fn form_dahl_state(&mut self, j: usize) {
        let x = &mut self.vars;
        if x.dahl_slip[j] != 0.0 {
            x.delta[j] = super::kernel::dahl_materialise::<false>(
                x.delta[j],
                x.dahl_slip[j],
                self.scalars.delta0,
            );
            x.dahl_slip[j] = 0.0;
        }
    }

    /// Mean force and equivalent damping of an empirical-zone node for the next period
    /// (MODEL.md Section 6): the mean force opposes `period_mean_v`, the node's mean velocity
    /// over the period just ended (v4; at zone entry, the period that put it in the zone).
    fn set_empirical_coefficients(&mut self, j: usize, va: f64, period_mean_v: f64) {
        let vs = self.model.sliding_velocity_m_per_s;
        let xi = va / vs;
        let cap = self.model.node_sliding_friction_n[j];
        let mu_df = self
            .spec
            .friction
            .empirical
            .mean_coefficient(xi, self.sliding_mu);
        let ceq = 4.0 * cap * (1.0 - 1.0 / (xi * xi)).max(0.0).sqrt() / (PI * va);
        let a = self.consts.dt_over_m[j] * ceq;
        self.emp.mean_force[j] = -(cap * mu_df / self.sliding_mu).copysign(period_mean_v);
        self.emp.ceq[j] = ceq;
        self.emp.ceq_dt_over_m[j] = a;
        self.emp.inv_one_plus[j] = 1.0 / (1.0 + a);
    }

    /// Contiguous runs of nodes inside / outside the zone, covering 1..=N.
    fn rebuild_runs(&mut self) {
        let n = self.model.bit_node();
        self.runs.clear();
        let mut start = 1;
        for j in 2..=n + 1 {
            if j == n + 1 || self.in_zone[j] != self.in_zone[start] {
                self.runs.push((start, j, self.in_zone[start]));
                start = j;
            }
        }
    }
}

fn spec_check(spec: &RunSpec) -> Result<(), DynamicsError> {
    let bad = |what: &str, value: f64| {
        Err(DynamicsError::BadInput {
            what: what.to_string(),
            value,
        })
    };
    if !(spec.frequency_hz.is_finite() && spec.frequency_hz > 0.0) {
        return bad("frequency (Hz) must be positive", spec.frequency_hz);
    }
    if !(spec.amplitude_n.is_finite() && spec.amplitude_n >= 0.0) {
        return bad("amplitude (N) must be non-negative", spec.amplitude_n);
    }
    if !(spec.duration_s.is_finite() && spec.duration_s > 0.0) {
        return bad("duration (s) must be positive", spec.duration_s);
    }
    if !(spec.averaging_s.is_finite() && spec.averaging_s > 0.0) {
        return bad("averaging window (s) must be positive", spec.averaging_s);
    }
    if !(spec.bit_stiffness_n_per_m.is_finite() && spec.bit_stiffness_n_per_m > 0.0) {
        return bad(
            "bit stiffness (N/m) must be positive",
            spec.bit_stiffness_n_per_m,
        );
    }
    if !(spec.friction.dahl.presliding_distance_m.is_finite()
        && spec.friction.dahl.presliding_distance_m > 0.0)
    {
        return bad(
            "Dahl pre-sliding distance (m) must be positive",
            spec.friction.dahl.presliding_distance_m,
        );
    }
    Ok(())
}
