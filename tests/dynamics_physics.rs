//! The axial dynamics against physics (MODEL.md Sections 5–8): equilibrium, wave speed,
//! natural frequency, Coulomb mean friction under vibration, energy balance, monotonicity,
//! determinism, and the fast kernels against the clear reference stepper.

mod common;

use common::*;
use hotadvisor::dynamics::*;
use std::f64::consts::PI;

fn short(spec: RunSpec, duration_s: f64, averaging_s: f64) -> RunSpec {
    RunSpec {
        duration_s,
        averaging_s,
        record_series: false,
        ..spec
    }
}

#[test]
fn equilibrium_without_excitation_for_every_scheme_but_dr() {
    let scenario = well_xx1();
    let model = model_of(&scenario);
    for scheme in [
        FrictionScheme::Coulomb,
        FrictionScheme::Dahl,
        FrictionScheme::DrDahl,
        FrictionScheme::DrEmpirical,
    ] {
        for bit in [BitMode::Rock, BitMode::Force] {
            let mut spec = short(RunSpec::full(&scenario), 6.0, 2.0).with_hot(0.0, 15.0);
            spec.friction.scheme = scheme;
            spec.bit = bit;
            let r = simulate(&model, &spec, 206.3, vec![]).unwrap();
            let hook = (r.hook_load.mean - r.hook_load_static_n) / r.hook_load_static_n;
            let wob = (r.wob.mean - scenario.operation.wob_n) / scenario.operation.wob_n;
            assert!(
                hook.abs() < 1e-3,
                "{scheme} {bit:?}: hook load moved by {:.3e}",
                hook
            );
            assert!(
                wob.abs() < 1e-3,
                "{scheme} {bit:?}: WOB moved by {:.3e}",
                wob
            );
            assert!(
                r.drag_reduction.abs() < 1e-3,
                "{scheme} {bit:?}: DR {}",
                r.drag_reduction
            );
            assert_eq!(r.propagation.length_m, 0.0);
        }
    }
}

#[test]
fn a_wave_front_crosses_the_bar_at_the_bar_speed() {
    // 2000 m bar, fixed at the hook, driven at the free end; the front reaches the hook at L/c.
    let length = 2000.0;
    let model = uniform_bar(length, 1000, 0.0);
    let scenario = well_xx1();
    let mut spec = short(RunSpec::full(&scenario), 0.6, 0.05).with_hot(1e3, 20.0);
    spec.friction.scheme = FrictionScheme::Coulomb;
    spec.bit = BitMode::Force;
    spec.damping_alpha_per_s = 0.0;
    spec.record_series = true;
    let raw = run(&model, &spec, Stepper::Fast).unwrap();
    let series = raw.series.unwrap();
    // The fixed end doubles the stress: hook load = −2·Fa·sin(ω(t − L/c)) after arrival.
    let threshold = 0.02 * 2.0 * 1e3;
    let arrival = series
        .time_s
        .iter()
        .zip(&series.hook_load_n)
        .find(|(_, h)| h.abs() > threshold)
        .map(|(t, _)| *t)
        .unwrap();
    let expected = length / uniform_bar_wave_speed();
    println!(
        "wave front arrival {arrival:.5} s, L/c {expected:.5} s, error {:+.3} %",
        100.0 * (arrival / expected - 1.0)
    );
    assert!(
        ((arrival - expected) / expected).abs() < 0.01,
        "arrival {arrival} s, L/c {expected} s"
    );
}

#[test]
fn a_fixed_free_bar_resonates_at_c_over_4l() {
    let length = 1000.0;
    let model = uniform_bar(length, 200, 0.0);
    let scenario = well_xx1();
    let response = |f: f64| {
        let mut spec = short(RunSpec::full(&scenario), 30.0, 10.0).with_hot(100.0, f);
        spec.friction.scheme = FrictionScheme::Coulomb;
        spec.bit = BitMode::Force;
        spec.damping_alpha_per_s = 0.3;
        run(&model, &spec, Stepper::Fast).unwrap().mean_va_m_per_s[200]
    };
    // Golden-section search for the velocity-amplitude peak near the first mode.
    let expected = uniform_bar_wave_speed() / (4.0 * length);
    let (mut a, mut b) = (0.8 * expected, 1.2 * expected);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (response(c), response(d));
    while b - a > 1e-3 * expected {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = response(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = response(d);
        }
    }
    let peak = 0.5 * (a + b);
    println!(
        "fixed-free resonance {peak:.5} Hz, c/4L {expected:.5} Hz, error {:+.3} %",
        100.0 * (peak / expected - 1.0)
    );
    assert!(
        ((peak - expected) / expected).abs() < 0.01,
        "peak {peak} Hz, c/4L {expected} Hz"
    );
}

/// One heavy node on a soft spring from the hook, sliding at vs with Coulomb friction μN and
/// driven by the HOT force so its velocity is vs + va·cos(ωt).
fn driven_node(vs: f64, friction_n: f64) -> DynamicModel {
    let (mass, k) = (1000.0, 1e3);
    DynamicModel {
        node_md_m: vec![0.0, 10.0],
        node_mass_kg: vec![mass, mass],
        element_stiffness_n_per_m: vec![k, 0.0],
        node_axial_weight_n: vec![0.0, 0.0],
        node_normal_force_n: vec![0.0, friction_n / 0.25],
        node_sliding_friction_n: vec![0.0, friction_n],
        initial_displacement_m: vec![0.0, -friction_n / k],
        hot_upper_node: 1,
        hot_lower_node: 1,
        sliding_velocity_m_per_s: vs,
        wob_set_point_n: 0.0,
        static_top_element_tension_n: -friction_n,
        static_hook_load_n: -friction_n,
        static_element_tension_n: vec![-friction_n],
    }
}

#[test]
fn coulomb_mean_friction_under_vibration_follows_the_arcsine_law() {
    let (vs, friction, f) = (0.01, 25.0, 10.0);
    let model = driven_node(vs, friction);
    let scenario = well_xx1();
    for ratio in [0.5, 0.9, 1.5, 2.0, 4.0, 8.0] {
        // Free-mass response va = Fa/(m·ω).
        let amplitude = ratio * vs * 1000.0 * 2.0 * PI * f;
        let mut spec = short(RunSpec::full(&scenario), 60.0, 20.0).with_hot(amplitude, f);
        spec.friction.scheme = FrictionScheme::Coulomb;
        spec.bit = BitMode::Force;
        spec.time_step = TimeStep::Fixed(1e-4);
        let raw = run(&model, &spec, Stepper::Fast).unwrap();
        let va = raw.mean_va_m_per_s[1];
        let measured = -raw.mean_friction_n[1] / friction;
        let expected = hotadvisor::friction::coulomb_mean_friction_ratio(vs, va);
        println!(
            "va/vs {:.3}: mean friction / μN {measured:.5}, (2/π)·asin(vs/va) {expected:.5}",
            va / vs
        );
        assert!(
            (measured - expected).abs() < 0.01,
            "va/vs {:.3}: mean friction ratio {measured:.4}, (2/π)·asin(vs/va) = {expected:.4}",
            va / vs
        );
    }
}

/// MODEL.md Section 6 (v4): in the empirical zone the mean force follows the sign of the
/// node's mean velocity over the last whole period, so a node driven at `vs + va·cos ωt`
/// feels a cycle-mean friction of μdf(ξ)·N for any ξ = va/vs, also far above the ξ ≈ 6.4 where
/// a low-passed velocity would change sign within each cycle. Both steppers.
#[test]
fn empirical_zone_cycle_mean_friction_is_the_lab_mean_for_any_velocity_ratio() {
    let (vs, friction, f) = (0.01, 25.0, 10.0);
    let model = driven_node(vs, friction);
    let scenario = well_xx1();
    for ratio in [2.0, 5.0, 10.0, 30.0, 100.0] {
        let amplitude = ratio * vs * 1000.0 * 2.0 * PI * f;
        let mut spec = short(RunSpec::full(&scenario), 30.0, 10.0).with_hot(amplitude, f);
        spec.friction.scheme = FrictionScheme::DrEmpirical;
        spec.bit = BitMode::Force;
        spec.time_step = TimeStep::Fixed(1e-4);
        let sliding_mu = spec.friction.dieterich_ruina.mu(vs);
        for stepper in [Stepper::Fast, Stepper::Reference] {
            let raw = run(&model, &spec, stepper).unwrap();
            let xi = raw.mean_va_m_per_s[1] / vs;
            let expected = spec.friction.empirical.mean_coefficient(xi, sliding_mu) / sliding_mu;
            let measured = -raw.mean_friction_n[1] / friction;
            println!(
                "{stepper:?} ξ {xi:.2}: mean friction / μdf·N {:.5}",
                measured / expected
            );
            assert!(
                (measured / expected - 1.0).abs() < 0.01,
                "{stepper:?} ξ {xi:.2}: cycle-mean friction {measured:.5}·μs·N, μdf·N = {expected:.5}·μs·N"
            );
        }
    }
}

#[test]
fn energy_balances_over_a_run() {
    let scenario = well_xx1();
    let model = model_of(&scenario);
    for scheme in [
        FrictionScheme::Coulomb,
        FrictionScheme::DrDahl,
        FrictionScheme::DrEmpirical,
    ] {
        for bit in [BitMode::Rock, BitMode::Force] {
            let mut spec = short(RunSpec::full(&scenario), 4.0, 1.0).with_hot(30e3, 15.0);
            spec.friction.scheme = scheme;
            spec.bit = bit;
            let raw = run(&model, &spec, Stepper::Reference).unwrap();
            let e = raw.energy.unwrap();
            let scale = e.hot_work_j.abs() + e.gravity_work_j.abs();
            println!(
                "{scheme} {bit:?}: energy residual {:.2e} of {:.3e} J",
                e.residual_j() / scale,
                scale
            );
            assert!(
                e.residual_j().abs() < 0.01 * scale,
                "{scheme} {bit:?}: residual {:.3e} J of {:.3e} J ({e:?})",
                e.residual_j(),
                scale
            );
        }
    }
}

#[test]
fn fast_kernels_match_the_clear_reference_to_round_off() {
    let scenario = well_xx1();
    let model = model_of(&scenario);
    for scheme in FrictionScheme::ALL {
        let mut spec = short(RunSpec::full(&scenario), 3.0, 1.0).with_hot(25e3, 15.0);
        spec.friction.scheme = scheme;
        let fast = run(&model, &spec, Stepper::Fast).unwrap();
        let reference = run(&model, &spec, Stepper::Reference).unwrap();
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (a.abs() + b.abs()) + 1e-12;
        let worst = (0..model.nodes())
            .map(|j| {
                let (a, b) = (fast.mean_friction_n[j], reference.mean_friction_n[j]);
                (a - b).abs() / (a.abs() + b.abs()).max(1e-300)
            })
            .fold(0.0, f64::max);
        println!("{scheme}: worst relative friction difference {worst:.1e}");
        assert!(
            close(fast.hook_load.mean, reference.hook_load.mean),
            "{scheme}: hook load"
        );
        assert!(close(fast.wob.mean, reference.wob.mean), "{scheme}: WOB");
        for j in 0..model.nodes() {
            assert!(
                close(fast.mean_va_m_per_s[j], reference.mean_va_m_per_s[j]),
                "{scheme}: va at node {j}"
            );
            assert!(
                close(fast.mean_friction_n[j], reference.mean_friction_n[j]),
                "{scheme}: friction at node {j}"
            );
        }
    }
}

#[test]
fn zonal_schemes_gain_monotonically_with_amplitude_and_stay_inside_the_string() {
    let scenario = well_xx1();
    let string_length = scenario.operation.bit_md_m;
    for scheme in [FrictionScheme::DrDahl, FrictionScheme::DrEmpirical] {
        let mut spec = RunSpec::reduced(&scenario);
        spec.friction.scheme = scheme;
        let spec = RunSpec { ..spec };
        let mut last = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        for amplitude in [5e3, 10e3, 20e3, 30e3, 40e3] {
            let r = hotadvisor::analysis::evaluate(
                &scenario,
                hotadvisor::analysis::HotSetting {
                    amplitude_n: amplitude,
                    frequency_hz: 15.0,
                    placement_m: 400.0,
                },
                &spec,
            )
            .unwrap();
            assert!(
                r.drag_reduction >= last.0 - 1e-4,
                "{scheme}: DR fell to {} at {amplitude} N",
                r.drag_reduction
            );
            assert!(
                r.propagation.length_m >= last.1 - 5.0,
                "{scheme}: propagation fell to {} at {amplitude} N",
                r.propagation.length_m
            );
            assert!(
                r.propagation.length_m < 0.6 * string_length,
                "{scheme}: zone ran away ({} m)",
                r.propagation.length_m
            );
            last = (r.drag_reduction, r.propagation.length_m);
        }
    }
}

#[test]
fn the_same_inputs_give_bit_identical_results() {
    let scenario = well_xx1();
    let model = model_of(&scenario);
    let spec = short(RunSpec::full(&scenario), 3.0, 1.0);
    let a = simulate(&model, &spec, 206.3, vec![]).unwrap();
    let b = simulate(&model, &spec, 206.3, vec![]).unwrap();
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&b).unwrap()
    );
    assert_eq!(a.profile.va_m_per_s, b.profile.va_m_per_s);
}

#[test]
fn dr_alone_stick_slips_at_the_planned_rop() {
    let scenario = well_xx1();
    let model = model_of(&scenario);
    let mut spec = short(RunSpec::full(&scenario), 6.0, 2.0);
    spec.friction.scheme = FrictionScheme::DieterichRuina;
    let r = simulate(&model, &spec, 206.3, vec![]).unwrap();
    assert!(
        r.stick_slip,
        "steady sliding with the velocity-weakening D-R law should be unstable"
    );
}

#[test]
fn a_step_above_the_stability_bound_is_refused_with_the_bound() {
    let scenario = well_xx1();
    let model = model_of(&scenario);
    let mut spec = short(RunSpec::full(&scenario), 1.0, 0.5);
    spec.time_step = TimeStep::Fixed(2e-3);
    let err = run(&model, &spec, Stepper::Fast).unwrap_err();
    let text = err.to_string();
    assert!(
        matches!(err, DynamicsError::UnstableTimeStep { .. })
            && text.contains("stability bound 7.8"),
        "{text}"
    );
}
