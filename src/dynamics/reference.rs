//! The clear reference stepper (verification): a plain loop over nodes, one friction law
//! chosen per node by a `match`, the same arithmetic as the fused kernels, and the energy
//! ledger (MODEL.md Section 7 check).

use super::constants::RunConstants;
use super::kernel::{clamp_symmetric, dahl_update, dr_mu};
use super::recorder::{EnergyLedger, Recorder};
use super::state::RunState;
use super::step_method::StepMethod;
use super::FrictionScheme;

/// The reference step method.
pub(crate) struct Reference;

impl StepMethod for Reference {
    fn step(c: &RunConstants, state: &mut RunState, rec: &mut Recorder, accumulate: bool) {
        let k_in_period = state.step_in_period(c);
        state.apply_boundary_forces(c, k_in_period);
        let s = c.step_scalars(k_in_period);
        let model = c.model;
        let k = &c.nodes;
        let wob_now = state.wob_n;
        let (x, zone, emp) = (&mut state.vars, &state.zone, &state.emp);
        let scheme = c.spec.friction.scheme;
        let vs = model.sliding_velocity_m_per_s;
        let n = model.bit_node();
        let ledger = rec.energy.get_or_insert_with(EnergyLedger::default);
        let elastic_before: f64 = (0..n)
            .map(|e| 0.5 * k.k[e] * (x.u[e + 1] - x.u[e]).powi(2))
            .sum();
        for j in 1..=n {
            let k_above = k.k[j - 1];
            let k_below = k.k[j];
            let internal = k_below * (x.u[j + 1] - x.u[j]) - k_above * (x.u[j] - x.u[j - 1]);
            let force = internal + x.applied[j];
            let v_old = x.v[j];
            let trial = (v_old * s.keep + s.drift) + k.dt_over_m[j] * force;
            let inside = zone.inside[j];
            let (v_new, friction) = match (scheme, inside) {
                (FrictionScheme::Dahl, _) | (FrictionScheme::DrDahl, true) => {
                    let friction = -k.dahl_kt[j] * x.delta[j];
                    let v_new = trial + k.dt_over_m[j] * friction;
                    x.delta[j] = dahl_update::<false>(x.delta[j], v_new, &s);
                    (v_new, friction)
                }
                (FrictionScheme::DrEmpirical, true) => {
                    let mean = emp.mean_force[j];
                    let trial = trial + k.dt_over_m[j] * mean;
                    let v_new = (trial + emp.ceq_dt_over_m[j] * x.vbar[j]) * emp.inv_one_plus[j];
                    let friction = mean - emp.ceq[j] * (v_new - x.vbar[j]);
                    x.vbar[j] += s.lowpass * (v_new - x.vbar[j]);
                    (v_new, friction)
                }
                (FrictionScheme::DieterichRuina, _) => {
                    let cap = dr_mu::<false>(trial, &s) * k.normal_dt_over_m[j];
                    let held = clamp_symmetric(trial, cap);
                    (trial - held, -held * k.m_over_dt[j])
                }
                (
                    FrictionScheme::Coulomb | FrictionScheme::DrDahl | FrictionScheme::DrEmpirical,
                    _,
                ) => {
                    let cap = k.stick_cap[j];
                    let held = clamp_symmetric(trial, cap);
                    let v_new = trial - held;
                    match scheme {
                        FrictionScheme::DrDahl => {
                            x.delta[j] = dahl_update::<false>(x.delta[j], v_new, &s)
                        }
                        FrictionScheme::DrEmpirical => x.vbar[j] += s.lowpass * (v_new - x.vbar[j]),
                        _ => {}
                    }
                    (v_new, -held * k.m_over_dt[j])
                }
            };
            x.v[j] = v_new;
            x.u_next[j] = x.u[j] + s.dt * v_new;
            x.lock_re[j] += v_new * s.cos_phase;
            x.lock_im[j] += v_new * s.sin_phase;
            if accumulate {
                rec.friction_sum_n[j] += friction;
            }
            // Work over the step with the mid-step velocity; forces at t_n.
            let mass = model.node_mass_kg[j];
            let v_mid = 0.5 * (v_old + v_new);
            let work = |f: f64| f * v_mid * s.dt;
            ledger.gravity_work_j += work(model.node_axial_weight_n[j]);
            ledger.friction_dissipation_j -= work(friction);
            ledger.damping_dissipation_j -= work(-c.spec.damping_alpha_per_s * mass * (v_old - vs));
            ledger.kinetic_change_j += 0.5 * mass * (v_new * v_new - v_old * v_old);
            let excitation =
                x.applied[j] - model.node_axial_weight_n[j] + if j == n { wob_now } else { 0.0 };
            ledger.hot_work_j += work(excitation);
            if j == n {
                ledger.bit_work_j += work(-wob_now);
            }
        }
        ledger.hook_work_j -= k.k[0] * (x.u[1] - x.u[0]) * vs * s.dt;
        let mut elastic_after = 0.0;
        let u_top_next =
            model.initial_displacement_m[0] + vs * ((state.step_index + 1) as f64 * c.dt_s);
        for e in 0..n {
            let upper = if e == 0 { u_top_next } else { x.u_next[e] };
            elastic_after += 0.5 * k.k[e] * (x.u_next[e + 1] - upper).powi(2);
        }
        ledger.elastic_change_j += elastic_after - elastic_before;
        rec.observe_step(c, state, accumulate);
        state.advance(c);
    }
}
