//! What does not change during one run (the problem, in diffsol's terms): the frozen model
//! and the run's spec, the time step (MODEL.md Section 7), the node constants scaled by it,
//! the step scalars, the lock-in and excitation tables of one period, and the run's length
//! in periods.

use super::layout::{NodeConsts, StepScalars};
use super::lockin::LockIn;
use super::{DynamicModel, DynamicsError, FrictionScheme, RunSpec, TimeStep};
use crate::friction::DieterichRuina;
use std::f64::consts::PI;

/// The constants of one run, built once from the model and the spec.
pub(crate) struct RunConstants<'m> {
    /// The frozen model.
    pub model: &'m DynamicModel,
    /// What the run does.
    pub spec: RunSpec,
    /// Node constants already scaled by the time step.
    pub nodes: NodeConsts,
    /// Step scalars; the lock-in phases are set per step by [`RunConstants::step_scalars`].
    pub scalars: StepScalars,
    /// Effective time step (s).
    pub dt_s: f64,
    /// Stability bound of the step (s).
    pub dt_bound_s: f64,
    /// Steps per excitation period.
    pub steps_per_period: usize,
    /// Whole excitation periods in the run.
    pub total_periods: usize,
    /// Whole periods in the final averaging window.
    pub averaging_periods: usize,
    /// The sliding coefficient μs the statics used (the node capacities carry it).
    pub sliding_mu: f64,
    /// Initial Dahl state δ (m): the steady state at the sliding coefficient.
    pub dahl_initial_m: f64,
    /// Lock-in phase tables of one period.
    pub lock_in: LockIn,
    /// The excitation sources: tool 1's, then the spec's extra ones (MODEL.md Sections 5, 15).
    pub sources: Vec<SourceForce>,
    /// Rock-face position at t = 0 (m): where the bit spring carries the WOB set point.
    pub rock_face_initial_m: f64,
}

impl<'m> RunConstants<'m> {
    /// Check the spec, choose the time step and scale the node constants by it.
    pub fn new(model: &'m DynamicModel, spec: &RunSpec) -> Result<Self, DynamicsError> {
        spec_check(spec)?;
        let n = model.bit_node();
        let vs = model.sliding_velocity_m_per_s;
        if spec.friction.scheme == FrictionScheme::DrEmpirical && !(vs != 0.0 && vs.is_finite()) {
            return Err(DynamicsError::EmpiricalWithoutSlide {
                sliding_velocity_m_per_s: vs,
            });
        }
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
        let nodes = NodeConsts {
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
                .zip(&model.node_dr_normal_force_n)
                .map(|(&mj, &nj)| dt / mj * nj)
                .collect(),
        };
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
            dr: StepScalars::dr_form(&f.dieterich_ruina),
        };
        let omega = 2.0 * PI * spec.frequency_hz;
        Ok(RunConstants {
            model,
            spec: *spec,
            nodes,
            scalars,
            dt_s: dt,
            dt_bound_s: dt_bound,
            steps_per_period,
            total_periods,
            averaging_periods,
            sliding_mu,
            dahl_initial_m: delta0 / mu0_ratio,
            lock_in: LockIn::new(spec.frequency_hz, dt, steps_per_period),
            sources: sources(model, spec, omega, dt, steps_per_period)?,
            rock_face_initial_m: model.initial_displacement_m[n]
                - model.wob_set_point_n / spec.bit_stiffness_n_per_m,
        })
    }

    /// Total steps of the run.
    pub fn total_steps(&self) -> u64 {
        (self.total_periods * self.steps_per_period) as u64
    }

    /// Whether `period` lies in the final averaging window (friction, loads and amplitudes
    /// are accumulated there).
    #[inline(always)]
    pub fn in_averaging_window(&self, period: usize) -> bool {
        period >= self.total_periods - self.averaging_periods
    }

    /// The step scalars at step `k_in_period` of a period (its lock-in phases).
    #[inline(always)]
    pub fn step_scalars(&self, k_in_period: usize) -> StepScalars {
        StepScalars {
            cos_phase: self.lock_in.cos[k_in_period],
            sin_phase: self.lock_in.sin[k_in_period],
            ..self.scalars
        }
    }
}

impl StepScalars {
    /// The D-R parameters in the division-free form [`super::kernel::dr_mu`] evaluates:
    /// `[μ* − a·ln V*, a − b, b, c, V* (mm/s), ε (mm/s)]` (MODEL.md Eq. 11–12).
    pub(crate) fn dr_form(law: &DieterichRuina) -> [f64; 6] {
        [
            law.mu_star - law.a * law.v_star_mm_s.ln(),
            law.a - law.b,
            law.b,
            law.c,
            law.v_star_mm_s,
            law.eps_mm_s,
        ]
    }
}

/// One excitation source of a run: the nodes it acts on and its force.
pub(crate) struct SourceForce {
    /// The tool's upper node (where the `external` force acts).
    pub upper_node: usize,
    /// The tool's lower node.
    pub lower_node: usize,
    /// Force at each step of a period (N) for a source at the run's frequency; empty for
    /// one at another frequency, whose force is formed at each step.
    per_step_n: Vec<f64>,
    /// Amplitude (N), angular frequency (rad/s) and phase (rad) of the latter.
    drifting: (f64, f64, f64),
}

impl SourceForce {
    /// The force at step `k_in_period` of a period, time `t_s` (N).
    #[inline(always)]
    pub fn at(&self, k_in_period: usize, t_s: f64) -> f64 {
        match self.per_step_n.get(k_in_period) {
            Some(&f) => f,
            None => {
                let (amplitude, omega, phase) = self.drifting;
                amplitude * (omega * t_s + phase).sin()
            }
        }
    }
}

/// Tool 1's source `Fa·sin(ωt)` and the spec's extra sources `Fa·sin(r·ω·t + φ)`, each on its
/// tool's nodes (MODEL.md Section 15).
fn sources(
    model: &DynamicModel,
    spec: &RunSpec,
    omega: f64,
    dt: f64,
    steps_per_period: usize,
) -> Result<Vec<SourceForce>, DynamicsError> {
    let first = super::Source {
        tool: 0,
        amplitude_n: spec.amplitude_n,
        relative_phase_rad: 0.0,
        frequency_ratio: 1.0,
    };
    std::iter::once(&first)
        .chain(spec.extra_sources.iter())
        .map(|s| {
            let &(upper_node, lower_node) =
                model
                    .hot_nodes
                    .get(s.tool)
                    .ok_or(DynamicsError::NoSuchTool {
                        tool: s.tool + 1,
                        tools: model.hot_nodes.len(),
                    })?;
            if !(s.amplitude_n.is_finite() && s.amplitude_n >= 0.0)
                || !s.relative_phase_rad.is_finite()
                || !(s.frequency_ratio.is_finite() && s.frequency_ratio > 0.0)
            {
                return Err(DynamicsError::BadInput {
                    what: "an extra source needs a finite amplitude ≥ 0, a finite phase and a frequency ratio > 0: amplitude (N)".into(),
                    value: s.amplitude_n,
                });
            }
            let locked = s.frequency_ratio == 1.0;
            Ok(SourceForce {
                upper_node,
                lower_node,
                per_step_n: if locked {
                    (0..steps_per_period)
                        .map(|k| s.amplitude_n * (omega * k as f64 * dt + s.relative_phase_rad).sin())
                        .collect()
                } else {
                    Vec::new()
                },
                drifting: (s.amplitude_n, omega * s.frequency_ratio, s.relative_phase_rad),
            })
        })
        .collect()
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
