//! The axial dynamics against physics (MODEL.md Sections 5–8): equilibrium, wave speed,
//! natural frequency, Coulomb mean friction under vibration, energy balance, monotonicity,
//! determinism, and the fast kernels against the clear reference stepper.

mod common;

use common::*;
use hotadvisor::dynamics::*;
use hotadvisor::scenario::Scenario;
use std::f64::consts::PI;

fn short(spec: RunSpec, duration_s: f64, averaging_s: f64) -> RunSpec {
    RunSpec {
        duration_s,
        averaging_s,
        record_series: false,
        ..spec
    }
}

/// A full-model run of `duration_s` (means over the last `averaging_s`, no series) with the
/// HOT force `amplitude_n` at `frequency_hz`, friction `scheme` and bit `bit`.
fn driven_run(
    scenario: &Scenario,
    (duration_s, averaging_s): (f64, f64),
    (amplitude_n, frequency_hz): (f64, f64),
    scheme: FrictionScheme,
    bit: BitMode,
) -> RunSpec {
    let mut spec =
        short(RunSpec::full(scenario), duration_s, averaging_s).with_hot(amplitude_n, frequency_hz);
    spec.friction.scheme = scheme;
    spec.bit = bit;
    spec
}

/// `measured` is within 1 % of the closed form `expected` (`formula`); both are printed in
/// `unit` with the relative error.
fn assert_within_one_percent(what: &str, measured: f64, formula: &str, expected: f64, unit: &str) {
    let error = measured / expected - 1.0;
    println!(
        "{what} {measured:.5} {unit}, {formula} {expected:.5} {unit}, error {:+.3} %",
        100.0 * error
    );
    assert!(
        ((measured - expected) / expected).abs() < 0.01,
        "{what} {measured} {unit}, {formula} {expected} {unit}"
    );
}

/// Each of `schemes` with a rock bit and with a force bit.
fn with_both_bits(schemes: &[FrictionScheme]) -> Vec<(FrictionScheme, BitMode)> {
    schemes
        .iter()
        .flat_map(|&scheme| [(scheme, BitMode::Rock), (scheme, BitMode::Force)])
        .collect()
}

#[test]
fn equilibrium_without_excitation_for_every_scheme_but_dr() {
    use FrictionScheme::{Coulomb, Dahl, DrDahl, DrEmpirical};
    let scenario = well_xx1();
    let model = model_of(&scenario);
    for (scheme, bit) in with_both_bits(&[Coulomb, Dahl, DrDahl, DrEmpirical]) {
        let spec = driven_run(&scenario, (6.0, 2.0), (0.0, 15.0), scheme, bit);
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

#[test]
fn a_wave_front_crosses_the_bar_at_the_bar_speed() {
    // 2000 m bar, fixed at the hook, driven at the free end; the front reaches the hook at L/c.
    let length = 2000.0;
    let model = uniform_bar(length, 1000, 0.0);
    let scenario = well_xx1();
    let coulomb = FrictionScheme::Coulomb;
    let mut spec = driven_run(&scenario, (0.6, 0.05), (1e3, 20.0), coulomb, BitMode::Force);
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
    assert_within_one_percent("wave front arrival", arrival, "L/c", expected, "s");
}

#[test]
fn a_fixed_free_bar_resonates_at_c_over_4l() {
    let length = 1000.0;
    let model = uniform_bar(length, 200, 0.0);
    let scenario = well_xx1();
    let response = |f: f64| {
        let coulomb = FrictionScheme::Coulomb;
        let mut spec = driven_run(&scenario, (30.0, 10.0), (100.0, f), coulomb, BitMode::Force);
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
    assert_within_one_percent("fixed-free resonance", peak, "c/4L", expected, "Hz");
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
        node_dr_normal_force_n: vec![0.0, friction_n / 0.25],
        node_sliding_friction_n: vec![0.0, friction_n],
        initial_displacement_m: vec![0.0, -friction_n / k],
        hot_nodes: vec![(1, 1)],
        sliding_velocity_m_per_s: vs,
        wob_set_point_n: 0.0,
        static_top_element_tension_n: -friction_n,
        static_hook_load_n: -friction_n,
        static_element_tension_n: vec![-friction_n],
    }
}

/// A run of `driven_node` sliding at `vs` under `scheme` (force bit, fixed 0.1 ms step), the
/// HOT at `f` with the force that gives a free-mass response va = Fa/(m·ω) of `ratio`·vs.
fn driven_node_run(
    scenario: &Scenario,
    scheme: FrictionScheme,
    durations_s: (f64, f64),
    (vs, ratio, f): (f64, f64, f64),
) -> RunSpec {
    let amplitude = ratio * vs * 1000.0 * 2.0 * PI * f;
    let mut spec = driven_run(
        scenario,
        durations_s,
        (amplitude, f),
        scheme,
        BitMode::Force,
    );
    spec.time_step = TimeStep::Fixed(1e-4);
    spec
}

#[test]
fn coulomb_mean_friction_under_vibration_follows_the_arcsine_law() {
    let (vs, friction, f) = (0.01, 25.0, 10.0);
    let model = driven_node(vs, friction);
    let scenario = well_xx1();
    for ratio in [0.5, 0.9, 1.5, 2.0, 4.0, 8.0] {
        let coulomb = FrictionScheme::Coulomb;
        let spec = driven_node_run(&scenario, coulomb, (60.0, 20.0), (vs, ratio, f));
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

/// MODEL.md Section 6 (v5): in the empirical zone the mean force opposes the commanded
/// sliding direction sgn(vs), fixed for the run, so a node driven at `vs + va·cos ωt` feels a
/// cycle-mean friction of μdf(ξ)·N for any ξ = va/vs, also far above the ξ ≈ 6.4 where a
/// low-passed velocity would change sign within each cycle. Both steppers.
#[test]
fn empirical_zone_cycle_mean_friction_is_the_lab_mean_for_any_velocity_ratio() {
    let (vs, friction, f) = (0.01, 25.0, 10.0);
    let model = driven_node(vs, friction);
    let scenario = well_xx1();
    for ratio in [2.0, 5.0, 10.0, 30.0, 100.0] {
        let empirical = FrictionScheme::DrEmpirical;
        let spec = driven_node_run(&scenario, empirical, (30.0, 10.0), (vs, ratio, f));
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

/// MODEL.md Section 6 (v5): with no slide the empirical law has no direction, so the run is
/// refused with that reason (both steppers), before any step.
#[test]
fn empirical_zone_without_a_slide_is_refused() {
    let model = driven_node(0.0, 25.0);
    let scenario = well_xx1();
    let spec = driven_node_run(
        &scenario,
        FrictionScheme::DrEmpirical,
        (1.0, 0.5),
        (0.0, 0.0, 10.0),
    );
    for stepper in [Stepper::Fast, Stepper::Reference] {
        let error = run(&model, &spec, stepper).unwrap_err();
        assert!(
            matches!(error, DynamicsError::EmpiricalWithoutSlide { .. }),
            "{error}"
        );
        assert!(error.to_string().contains("sgn(vs)"), "{error}");
    }
}

/// MODEL.md Section 6 (v5), on the reference well's base case (20 kN, 15 Hz, 400 m): in the
/// settled run every empirical-zone node's mean friction points uphole (negative, the string
/// sliding downhole) and carries the lab mean μdf(ξ)·N to within 2 % (the damping term
/// `ceq·(v − v̄)` averages out; under v4 a block 414–838 m above the bit carried 1/3 of it).
#[test]
fn settled_empirical_zone_never_pushes_downhole() {
    let mut scenario = well_xx1();
    scenario.friction.scheme = FrictionScheme::DrEmpirical;
    let (_, model) = hotadvisor::analysis::model_at(&scenario, 400.0).unwrap();
    let spec = driven_run(
        &scenario,
        (25.0, 5.0),
        (20e3, 15.0),
        FrictionScheme::DrEmpirical,
        BitMode::Rock,
    );
    let raw = run(&model, &spec, Stepper::Fast).unwrap();
    let vs = model.sliding_velocity_m_per_s;
    let sliding_mu = spec.friction.dieterich_ruina.mu(vs);
    let mut zone_nodes = 0;
    let mut worst: f64 = 0.0;
    for j in 1..model.nodes() {
        let xi = raw.mean_va_m_per_s[j] / vs;
        if xi < 1.5 {
            continue;
        }
        zone_nodes += 1;
        let friction = raw.mean_friction_n[j];
        let lab = spec.friction.empirical.mean_coefficient(xi, sliding_mu) / sliding_mu
            * model.node_sliding_friction_n[j];
        assert!(
            friction < 0.0,
            "node {j} ({:.0} m MD), ξ {xi:.1}: mean friction {friction} N points downhole",
            model.node_md_m[j]
        );
        worst = worst.max((-friction / lab - 1.0).abs());
    }
    println!("{zone_nodes} zone nodes, worst |mean friction / μdf·N − 1| = {worst:.4}");
    assert!(zone_nodes > 20, "only {zone_nodes} zone nodes");
    assert!(worst < 0.02, "worst departure from μdf·N {worst:.4}");
}

#[test]
fn energy_balances_over_a_run() {
    use FrictionScheme::{Coulomb, DrDahl, DrEmpirical};
    let scenario = well_xx1();
    let model = model_of(&scenario);
    for (scheme, bit) in with_both_bits(&[Coulomb, DrDahl, DrEmpirical]) {
        let spec = driven_run(&scenario, (4.0, 1.0), (30e3, 15.0), scheme, bit);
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

#[test]
fn fast_kernels_match_the_clear_reference_to_round_off() {
    let scenario = well_xx1();
    let model = model_of(&scenario);
    for scheme in FrictionScheme::ALL {
        // D-R sliding is unstable (MODEL.md 6: N·|dμ/dv|/m ≈ 40 s⁻¹) wherever a scheme uses it,
        // so a round-off difference of the two steppers grows ×100–300 per simulated second
        // (`dr`: va 5e-13 relative at 1 s, 7e-11 at 2 s, 2e-8 at 3 s, 8e-6 at 4 s; `dr+dahl`
        // 2e-9 at 3 s): the steppers are compared over 1.5 s (22 HOT periods, the zone formed),
        // where round-off is still round-off.
        let (duration_s, averaging_s) = (1.5, 0.5);
        let mut spec =
            short(RunSpec::full(&scenario), duration_s, averaging_s).with_hot(25e3, 15.0);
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
                hotadvisor::scenario::HotSetting {
                    amplitude_n: amplitude,
                    frequency_hz: 15.0,
                    placement_m: 400.0,
                    further_placements_m: Default::default(),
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
