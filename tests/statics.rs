//! Soft-string statics against closed forms (MODEL.md Section 4): a vertical hanging string,
//! a straight inclined string sliding down, and the capstan law on a weightless arc.

mod common;

use common::{arc_survey, drill_pipe, scenario_from, straight_hole};
use hotadvisor::analysis::StaticAnalysis;
use hotadvisor::statics::{solve, TripMode};
use hotadvisor::string::{Mesh, GRAVITY_M_PER_S2};

/// A one-pipe string (with a HOT of the same pipe 500 m above the bit) in a straight hole at
/// `inclination_deg`, bit at 2000 m, Coulomb μ 0.3 under `scheme`.
fn straight_scenario(inclination_deg: f64, wob: &str, scheme: &str) -> String {
    straight_hole(
        inclination_deg,
        500.0,
        "",
        &format!(
            r#"[operation]
bit_md = 2000
wob = "{wob}"
rop = "10 m/h"
[hot]
amplitude = "10 kN"
frequency = 15
[friction]
scheme = "{scheme}"
coulomb_mu = 0.3
"#
        ),
    )
}

#[test]
fn a_vertical_hanging_string_carries_its_buoyed_weight_linearly() {
    let scenario = scenario_from(&straight_scenario(0.0, "0 N", "coulomb"));
    let analysis = StaticAnalysis::compute(&scenario, &[0.2]).unwrap();
    let w = 29.0 * GRAVITY_M_PER_S2 * (1.0 - 1200.0 / 7850.0);
    let buoyed = w * 2000.0;
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1.0);
    assert!(rel(analysis.summary.hook_load_n, buoyed) < 1e-12);
    assert!(
        rel(analysis.summary.pickup_hook_load_n, buoyed) < 1e-12,
        "no friction in a vertical hole"
    );
    assert!(rel(analysis.summary.slackoff_hook_load_n, buoyed) < 1e-12);
    for (md, t) in analysis
        .mesh
        .node_md_m
        .iter()
        .zip(&analysis.sliding.node_tension_n)
    {
        assert!(
            (t - w * (2000.0 - md)).abs() < 1e-6 * buoyed,
            "tension at {md} m"
        );
    }
}

#[test]
fn a_straight_inclined_string_sliding_down_follows_the_inclined_plane() {
    for inc in [30.0f64, 60.0, 89.0] {
        for wob in [0.0, 50e3] {
            let scenario = scenario_from(&straight_scenario(inc, &format!("{wob} N"), "coulomb"));
            let analysis = StaticAnalysis::compute(&scenario, &[0.2]).unwrap();
            let w_total = 29.0 * GRAVITY_M_PER_S2 * (1.0 - 1200.0 / 7850.0) * 2000.0;
            let theta = inc.to_radians();
            let expected = -wob + w_total * (theta.cos() - 0.3 * theta.sin());
            let top = analysis.sliding.node_tension_n[0];
            assert!(
                (top - expected).abs() < 1e-9 * w_total,
                "θ {inc}°, WOB {wob}: T_top {top}, expected {expected}"
            );
            // Picking up, friction flips sign.
            let pickup = w_total * (theta.cos() + 0.3 * theta.sin());
            assert!((analysis.summary.pickup_hook_load_n - pickup).abs() < 1e-9 * w_total);
        }
    }
}

/// T_top for a weightless string on a circular arc from 30° to 90°, pulled with T2 at the bit
/// while sliding downhole, with elements of about `h` metres.
fn capstan_top_tension(h: f64, mu: f64, t2: f64) -> (f64, f64) {
    let (a, b) = (30f64.to_radians(), 90f64.to_radians());
    let (survey, arc) = arc_survey(a, b, 1000.0);
    let pipe = drill_pipe(arc, None);
    // Mud as dense as steel: buoyed weight zero.
    let mesh = Mesh::build(&[pipe], arc, &survey, h, &[2e6], 7850.0).unwrap();
    let state = solve(
        &mesh,
        &vec![mu; mesh.elements()],
        TripMode::Sliding { wob_n: -t2 },
        None,
    );
    (state.node_tension_n[0], b - a)
}

#[test]
fn a_weightless_string_on_an_arc_converges_to_the_capstan_law_at_first_order() {
    let (mu, t2) = (0.3, 100e3);
    let mut errors = Vec::new();
    for h in [20.0, 10.0, 5.0, 2.5] {
        let (top, angle) = capstan_top_tension(h, mu, t2);
        let exact = t2 * (-mu * angle).exp();
        errors.push(((top - exact) / exact).abs());
    }
    let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("capstan relative errors {errors:?}, observed orders {orders:?}");
    assert!(errors[3] < 1e-3, "error at h = 2.5 m: {}", errors[3]);
    for order in orders {
        assert!((order - 1.0).abs() < 0.1, "convergence order {order}");
    }
}
