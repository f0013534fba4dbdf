//! Every drag-chart operation and the surface torque against closed forms (MODEL.md Section
//! 4.1): a straight inclined pipe (hook loads of the five operations and `M = μr·W·sinθ·r`),
//! a vertical pipe (no torque), and a weighted build (the capstan-like arc).

mod common;

use common::{arc_survey, drill_pipe, scenario_from};
use hotadvisor::analysis::StaticAnalysis;
use hotadvisor::statics::{operation_loads, solve, surface_torque_n_m, OperationInputs, TripMode};
use hotadvisor::string::{Mesh, GRAVITY_M_PER_S2};

/// One pipe (body OD 127 mm, tool joints 165.1 mm) in a straight hole at `inclination_deg`,
/// bit at 2000 m, Coulomb μ 0.3 sliding and μr 0.2 rotating, bit torque 1500 N·m.
fn straight(inclination_deg: f64) -> String {
    common::straight_hole(
        inclination_deg,
        500.0,
        r#"tool_joint_od = "6.5 in""#,
        r#"[operation]
bit_md = 2000
wob = "50 kN"
rop = "10 m/h"
bit_torque_n_m = 1500
[hot]
amplitude = "10 kN"
frequency = 15
[friction]
scheme = "coulomb"
coulomb_mu = 0.3
rotating_friction_factor = 0.2
"#,
    )
}

const BUOYED_N_PER_M: f64 = 29.0 * GRAVITY_M_PER_S2 * (1.0 - 1200.0 / 7850.0);

#[test]
fn a_straight_inclined_pipe_gives_every_operation_and_the_torque_in_closed_form() {
    let radius = 0.5 * 6.5 * 0.0254;
    for inc in [30.0f64, 60.0, 89.0] {
        let scenario = scenario_from(&straight(inc));
        let s = StaticAnalysis::compute(&scenario, &[0.2]).unwrap().summary;
        let w = BUOYED_N_PER_M * 2000.0;
        let (c, sn) = (inc.to_radians().cos(), inc.to_radians().sin());
        let close = |a: f64, b: f64, what: &str| {
            assert!((a - b).abs() < 1e-9 * w, "θ {inc}°, {what}: {a} vs {b}")
        };
        close(s.pickup_hook_load_n, w * (c + 0.3 * sn), "trip out");
        close(s.slackoff_hook_load_n, w * (c - 0.3 * sn), "trip in");
        close(s.hook_load_n, -50e3 + w * (c - 0.3 * sn), "sliding");
        close(s.rotating_off_hook_load_n, w * c, "rotating off bottom");
        close(
            s.rotating_on_hook_load_n,
            w * c - 50e3,
            "rotating on bottom",
        );
        let torque = 0.2 * w * sn * radius;
        close(s.torque_off_n_m, torque, "torque off bottom");
        close(
            s.torque_on_n_m,
            torque + 1500.0,
            "torque on bottom (bit torque added)",
        );
    }
}

#[test]
fn a_vertical_pipe_needs_no_torque_but_the_bit_torque() {
    let scenario = scenario_from(&straight(0.0));
    let s = StaticAnalysis::compute(&scenario, &[0.2]).unwrap().summary;
    assert!(s.torque_off_n_m.abs() < 1e-9, "{}", s.torque_off_n_m);
    assert!(
        (s.torque_on_n_m - 1500.0).abs() < 1e-9,
        "{}",
        s.torque_on_n_m
    );
}

/// Rotating off bottom on a circular build from θ1 = 30° to θ2 = 60° (radius R, bit at the
/// arc's end): the tension is the weight below, `T = wR(sin θ2 − sin θ)`, so the contact force
/// per metre is `w·|sin θ − T/(wR)| = w·(2 sin θ − sin θ2)` and
/// `M = μr·r·w·R·[2(cos θ1 − cos θ2) − sin θ2·(θ2 − θ1)]`.
#[test]
fn a_build_rotated_off_bottom_gives_the_closed_form_torque() {
    let (radius_of_curvature, mu_r, r) = (1000.0, 0.25, 0.08);
    let (a, b) = (30f64.to_radians(), 60f64.to_radians());
    let (survey, arc) = arc_survey(a, b, radius_of_curvature);
    let pipe = drill_pipe(arc, Some(2.0 * r));
    let mesh = Mesh::build(&[pipe], arc, &survey, 1.0, &[2e6], 1200.0).unwrap();
    let mu = vec![mu_r; mesh.elements()];
    let w = BUOYED_N_PER_M;
    let exact =
        mu_r * r * w * radius_of_curvature * (2.0 * (a.cos() - b.cos()) - b.sin() * (b - a));
    let off = solve(&mesh, &mu, TripMode::FreeHanging, None);
    let radii = vec![r; mesh.elements()];
    let torque = surface_torque_n_m(&off, &mu, &radii, 0.0);
    println!("build torque {torque:.2} N·m, closed form {exact:.2} N·m");
    assert!((torque / exact - 1.0).abs() < 2e-3, "{torque} vs {exact}");
    let loads = operation_loads(
        &mesh,
        OperationInputs {
            sliding_mu: &mu,
            rotating_mu: &mu,
            wob_n: 0.0,
            bit_torque_n_m: 0.0,
            block_weight_n: 0.0,
        },
    );
    assert_eq!(loads.torque_off_n_m, torque);
    let hanging = w * radius_of_curvature * (b.sin() - a.sin());
    assert!((loads.rotating_off_n / hanging - 1.0).abs() < 1e-4);
    // Friction only adds to the pick-up and takes from the slack-off.
    assert!(loads.trip_out_n > loads.rotating_off_n && loads.trip_in_n < loads.rotating_off_n);
}

#[test]
fn static_json_reports_the_rotating_hook_loads_and_torques() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = common::repo("scenarios/well-xx1.toml");
    let json = common::json_stdout(common::hotadvisor(dir.path()).args([
        "static",
        scenario.to_str().unwrap(),
        "--json",
        "-",
    ]));
    for key in [
        "rotating_off_hook_load_N",
        "rotating_on_hook_load_N",
        "torque_off_Nm",
        "torque_on_Nm",
    ] {
        assert!(
            json[key].as_f64().is_some_and(|v| v > 0.0),
            "static --json lacks {key}"
        );
    }
    // On bottom the WOB is carried by the bit: the hook load falls by it.
    let off = json["rotating_off_hook_load_N"].as_f64().unwrap();
    let on = json["rotating_on_hook_load_N"].as_f64().unwrap();
    assert!((off - on - json["bit_force_N"].as_f64().unwrap()).abs() < 1e-6 * off);
}
