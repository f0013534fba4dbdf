//! The state of a running simulation: the node variables (displacements, velocities, the
//! friction laws' internal variables, lock-in sums), the vibrating zone (MODEL.md Section 6)
//! and the clock. It changes every step; the recorder only reads it.

use super::constants::RunConstants;
use super::kernel::dahl_materialise;
use super::layout::{EmpiricalZone, NodeVars};
use super::{BitMode, DynamicsError, ExcitationMode, FrictionScheme};
use std::f64::consts::PI;

/// Which nodes vibrate, as MODEL.md Section 6 decides at each period end.
pub(crate) struct Zone {
    /// Node j is inside the vibrating zone this period.
    pub inside: Vec<bool>,
    /// Contiguous runs `(lo, hi, inside)` of nodes covering 1..=N, for the fused kernels.
    pub runs: Vec<(usize, usize, bool)>,
    /// Lock-in amplitude va of each node over the period just ended (m/s).
    pub period_va_m_per_s: Vec<f64>,
    /// Velocity at the end of the previous period (m/s): its change over the period is the
    /// trend the lock-in removes.
    period_start_v: Vec<f64>,
}

/// The state of one run.
pub(crate) struct RunState {
    /// Node variables (struct of arrays).
    pub vars: NodeVars,
    /// Empirical-zone coefficients, refreshed each period.
    pub emp: EmpiricalZone,
    /// The vibrating zone.
    pub zone: Zone,
    /// Steps taken.
    pub step_index: u64,
    /// Periods completed (the simulation counts them once the recorder has seen each).
    pub period: usize,
    /// WOB of the current step (N).
    pub wob_n: f64,
    /// Tool 1's HOT force Fe of the current step (N).
    pub hot_force_n: f64,
}

impl RunState {
    /// The static state at t = 0, sliding at vs, nobody in the zone.
    pub fn new(c: &RunConstants) -> RunState {
        let model = c.model;
        let nodes = model.nodes();
        let n = model.bit_node();
        let vs = model.sliding_velocity_m_per_s;
        let mut u = model.initial_displacement_m.clone();
        u.push(0.0);
        RunState {
            vars: NodeVars {
                u_next: u.clone(),
                u,
                v: vec![vs; nodes],
                delta: vec![c.dahl_initial_m; nodes],
                dahl_slip: vec![0.0; nodes],
                vbar: vec![vs; nodes],
                lock_re: vec![0.0; nodes],
                lock_im: vec![0.0; nodes],
                applied: model.node_axial_weight_n.clone(),
            },
            emp: EmpiricalZone {
                mean_force: vec![0.0; nodes],
                ceq: vec![0.0; nodes],
                ceq_dt_over_m: vec![0.0; nodes],
                inv_one_plus: vec![1.0; nodes],
            },
            zone: Zone {
                inside: vec![false; nodes],
                runs: vec![(1, n + 1, false)],
                period_va_m_per_s: vec![0.0; nodes],
                period_start_v: vec![vs; nodes],
            },
            step_index: 0,
            period: 0,
            wob_n: model.wob_set_point_n,
            hot_force_n: 0.0,
        }
    }

    /// Index of the current step within its period.
    #[inline(always)]
    pub fn step_in_period(&self, c: &RunConstants) -> usize {
        (self.step_index % c.steps_per_period as u64) as usize
    }

    /// Forces that change every step: the HOT excitation of every source and the bit
    /// (MODEL.md Sections 5 and 15).
    #[inline(always)]
    pub fn apply_boundary_forces(&mut self, c: &RunConstants, k_in_period: usize) {
        let m = c.model;
        let spec = &c.spec;
        let n = m.bit_node();
        let g = &m.node_axial_weight_n;
        let t = self.step_index as f64 * c.dt_s;
        let wob = match spec.bit {
            BitMode::Force => m.wob_set_point_n,
            BitMode::Rock => {
                let face = c.rock_face_initial_m + m.sliding_velocity_m_per_s * t;
                let u_bit = self.vars.u[n];
                let v_bit = self.vars.v[n];
                (spec.bit_stiffness_n_per_m * (u_bit - face)
                    + spec.bit_damping_n_s_per_m * (v_bit - m.sliding_velocity_m_per_s))
                    .max(0.0)
            }
        };
        let applied = &mut self.vars.applied;
        for s in &c.sources {
            applied[s.upper_node] = g[s.upper_node];
            applied[s.lower_node] = g[s.lower_node];
        }
        applied[n] = g[n];
        let mut tool_1_force = 0.0;
        for (i, s) in c.sources.iter().enumerate() {
            let fe = s.at(k_in_period, t);
            if i == 0 {
                tool_1_force = fe;
            }
            match spec.excitation {
                ExcitationMode::External => applied[s.upper_node] += fe,
                ExcitationMode::Pair => {
                    applied[s.upper_node] -= fe;
                    applied[s.lower_node] += fe;
                }
            }
        }
        applied[n] -= wob;
        self.wob_n = wob;
        self.hot_force_n = tool_1_force;
    }

    /// After the nodes are stepped: the clock moves on, the hook moves at vs and the new
    /// displacements become the current ones.
    #[inline(always)]
    pub fn advance(&mut self, c: &RunConstants) {
        let m = c.model;
        self.step_index += 1;
        self.vars.u_next[0] = m.initial_displacement_m[0]
            + m.sliding_velocity_m_per_s * (self.step_index as f64 * c.dt_s);
        std::mem::swap(&mut self.vars.u, &mut self.vars.u_next);
    }

    /// End of an excitation period: lock-in amplitudes, divergence guard (MODEL.md Section
    /// 7), zone membership for the next period and the empirical zone's coefficients
    /// (Section 6). Returns the number of nodes in the zone.
    pub fn close_period(&mut self, c: &RunConstants) -> Result<u32, DynamicsError> {
        let model = c.model;
        let n = model.bit_node();
        let vs = model.sliding_velocity_m_per_s;
        let scheme = c.spec.friction.scheme;
        let zonal = matches!(scheme, FrictionScheme::DrDahl | FrictionScheme::DrEmpirical);
        let mut zone_count = 0u32;
        for j in 1..=n {
            let x = &mut self.vars;
            let zone = &mut self.zone;
            let va =
                c.lock_in
                    .amplitude(x.lock_re[j], x.lock_im[j], x.v[j] - zone.period_start_v[j]);
            zone.period_start_v[j] = x.v[j];
            zone.period_va_m_per_s[j] = va;
            x.lock_re[j] = 0.0;
            x.lock_im[j] = 0.0;
            let time_s = self.step_index as f64 * c.dt_s;
            if !va.is_finite() || !x.v[j].is_finite() || !x.u[j].is_finite() {
                return Err(DynamicsError::Diverged {
                    time_s,
                    node: j,
                    md_m: model.node_md_m[j],
                });
            }
            if (x.v[j] - vs).abs() > 1e3 * vs.max(1e-3) + 10.0 {
                return Err(DynamicsError::Runaway {
                    time_s,
                    node: j,
                    md_m: model.node_md_m[j],
                    velocity_m_per_s: x.v[j],
                });
            }
            let inside = zonal && va > vs;
            if inside && !zone.inside[j] {
                self.form_dahl_state(c, j);
            }
            self.zone.inside[j] = inside;
            zone_count += inside as u32;
            if inside && scheme == FrictionScheme::DrEmpirical {
                self.set_empirical_coefficients(c, j, va);
            }
        }
        if zonal {
            self.rebuild_runs(n);
        }
        Ok(zone_count)
    }

    /// Node j enters the zone at this period end: inside, its Dahl state is integrated every
    /// step, so form it from its lazy segment (see [`dahl_materialise`]). A node leaving the
    /// zone needs nothing: its slip is zero, so its lazy segment starts from its current
    /// state.
    fn form_dahl_state(&mut self, c: &RunConstants, j: usize) {
        let x = &mut self.vars;
        if x.dahl_slip[j] != 0.0 {
            x.delta[j] = dahl_materialise::<false>(x.delta[j], x.dahl_slip[j], c.scalars.delta0);
            x.dahl_slip[j] = 0.0;
        }
    }

    /// Mean force and equivalent damping of an empirical-zone node for the next period
    /// (MODEL.md Section 6, "Direction of the mean force", v5): the mean force
    /// `−μdf(ξ)·N·sgn(vs)` opposes the commanded sliding direction, fixed for the run (the
    /// run refuses vs = 0, see [`super::constants`]); only its size follows the node's ξ.
    fn set_empirical_coefficients(&mut self, c: &RunConstants, j: usize, va: f64) {
        let vs = c.model.sliding_velocity_m_per_s;
        let xi = va / vs;
        let cap = c.model.node_sliding_friction_n[j];
        let mu_df = c.spec.friction.empirical.mean_coefficient(xi, c.sliding_mu);
        let ceq = 4.0 * cap * (1.0 - 1.0 / (xi * xi)).max(0.0).sqrt() / (PI * va);
        let a = c.nodes.dt_over_m[j] * ceq;
        self.emp.mean_force[j] = -(cap * mu_df / c.sliding_mu).copysign(vs);
        self.emp.ceq[j] = ceq;
        self.emp.ceq_dt_over_m[j] = a;
        self.emp.inv_one_plus[j] = 1.0 / (1.0 + a);
    }

    /// Contiguous runs of nodes inside / outside the zone, covering 1..=N.
    fn rebuild_runs(&mut self, n: usize) {
        let zone = &mut self.zone;
        zone.runs.clear();
        let mut start = 1;
        for j in 2..=n + 1 {
            if j == n + 1 || zone.inside[j] != zone.inside[start] {
                zone.runs.push((start, j, zone.inside[start]));
                start = j;
            }
        }
    }
}
