//! Buckling (issue 6): critical loads against hand calculations, the helical contact force
//! against its closed form, no buckling in tension, buckling where a hand calculation says
//! so, degenerate inputs, and the figures on the reference well (`scenarios/well-xx1.toml`).

use hotadvisor::buckling::{
    assess, critical, drag_chart_onsets, hot_placement_buckling, onsets, solve_with_buckling,
    Assessment, BucklingKind, BucklingLimits, ContactOptions, ContactSolution, ContactTension,
    LockUpRisk,
};
use hotadvisor::scenario::Scenario;
use hotadvisor::statics::{solve, StaticState, TripMode};
use hotadvisor::string::{Mesh, Section, SectionKind, GRAVITY_M_PER_S2};
use hotadvisor::survey::{Station, Survey};
use hotadvisor::wellbore::Wellbore;
use std::f64::consts::PI;
use std::path::Path;

const MUD: f64 = 1200.0;
const HOLE: f64 = 0.1715;

/// 4-in drill pipe of the reference well: 101.6 × 84.8 mm, 23.4 kg/m, 206 GPa, 7850 kg/m³.
fn dp(length_m: f64) -> Section {
    Section {
        name: "DP".into(),
        kind: SectionKind::Dp,
        length_m,
        outer_diameter_m: 0.1016,
        inner_diameter_m: 0.0848,
        linear_mass_kg_per_m: 23.4,
        youngs_modulus_pa: 206e9,
        steel_density_kg_per_m3: 7850.0,
        joint_length_m: None,
        tool_joint_od_m: None,
    }
}

/// Hand values for that pipe: E·I, buoyed weight per metre, clearance in the 171.5 mm hole.
fn hand_pipe() -> (f64, f64, f64) {
    let ei = 206e9 * PI / 64.0 * (0.1016f64.powi(4) - 0.0848f64.powi(4));
    let w = 23.4 * 9.80665 * (1.0 - 1200.0 / 7850.0);
    let r = (0.1715 - 0.1016) / 2.0;
    (ei, w, r)
}

fn open_hole(diameter_m: f64, mu: f64) -> Wellbore {
    Wellbore {
        casings: vec![],
        open_hole_diameter_m: diameter_m,
        friction_factor_cased: mu,
        friction_factor_open_hole: mu,
        friction_factor_cased_given: true,
        friction_factor_open_hole_given: true,
    }
}

/// A straight hole at constant inclination from the surface down, and one DP section.
fn straight_mesh(inclination_deg: f64, string_length_m: f64) -> Mesh {
    let survey = Survey::new(vec![
        Station::from_degrees(0.0, inclination_deg, 0.0),
        Station::from_degrees(string_length_m + 100.0, inclination_deg, 0.0),
    ])
    .expect("survey");
    Mesh::build(
        &[dp(string_length_m)],
        string_length_m,
        &survey,
        5.0,
        &[2e6],
        MUD,
    )
    .expect("mesh")
}

/// The buckling limits of `mesh` in an open hole of `diameter_m` with friction factor `mu`.
fn limits_in(mesh: &Mesh, diameter_m: f64, mu: f64) -> BucklingLimits {
    BucklingLimits::new(mesh, &open_hole(diameter_m, mu), MUD)
}

/// The soft-string state of `mesh` in `mode` with friction factor `mu` on every element.
fn solve_uniform(mesh: &Mesh, mu: f64, mode: TripMode) -> StaticState {
    solve(mesh, &vec![mu; mesh.elements()], mode, None)
}

/// The buckling assessment of `mesh` sliding with `wob_n` (friction factor `mu` on every
/// element, no contact solve).
fn assess_sliding(mesh: &Mesh, limits: &BucklingLimits, mu: f64, wob_n: f64) -> Assessment {
    let state = solve_uniform(mesh, mu, TripMode::Sliding { wob_n });
    assess(mesh, limits, &state, false)
}

/// The contact solve of `mesh` sliding with `wob_n`, friction factor `mu` on every element.
fn contact_sliding(
    mesh: &Mesh,
    limits: &BucklingLimits,
    mu: f64,
    wob_n: f64,
    options: &ContactOptions,
) -> ContactSolution {
    let element_mu = vec![mu; mesh.elements()];
    solve_with_buckling(
        mesh,
        &element_mu,
        TripMode::Sliding { wob_n },
        limits,
        options,
    )
}

fn reference() -> Scenario {
    Scenario::from_path(Path::new("scenarios/well-xx1.toml")).expect("reference scenario loads")
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn dawson_paslay_matches_hand_calculation_for_straight_inclined_pipe() {
    let (ei, w, r) = hand_pipe();
    // By hand: E·I = 5.546e5 N·m², w = 194.4 N/m, r = 34.95 mm.
    assert!(close(ei, 5.5458e5, 0.0005e5), "EI {ei}");
    assert!(close(w, 194.40, 0.01), "w {w}");
    let section = dp(100.0);
    assert!(close(section.bending_stiffness_n_m2(), ei, 1e-6 * ei));
    assert!(close(section.buoyed_weight_n_per_m(MUD), w, 1e-9 * w));
    assert!(close(
        section.buoyed_weight_n_per_m(MUD),
        23.4 * GRAVITY_M_PER_S2 * (1.0 - MUD / 7850.0),
        1e-9
    ));
    // 2·sqrt(EI·w·sinθ/r): 111.08 kN horizontal, 78.55 kN at 30°, 103.37 kN at 60°.
    for (deg, hand_kn) in [(90.0, 111.08), (30.0, 78.55), (60.0, 103.37)] {
        let theta = f64::to_radians(deg);
        let f = critical::dawson_paslay_n(ei, w, theta, r);
        assert!(close(f / 1e3, hand_kn, 0.01), "{deg}°: {f}");
        assert!(close(f, 2.0 * (ei * w * theta.sin() / r).sqrt(), 1e-9 * f));
        // The full criterion (straight hole, floored by Lubinski) is the same number.
        let loads = critical::critical_loads(&critical::PipeInHole {
            ei_n_m2: ei,
            buoyed_weight_n_per_m: w,
            inclination_rad: theta,
            build_rate_rad_per_m: 0.0,
            radial_clearance_m: r,
        });
        assert!(close(loads.sinusoidal_n, f, 1e-9 * f));
        assert!(
            close(loads.helical_n, 2f64.sqrt() * f, 1e-9 * f),
            "Chen–Cheatham helical = √2 × Dawson–Paslay"
        );
    }
    // Vertical: Lubinski 1.94·(EI·w²)^(1/3) = 5.35 kN, not 0.
    let vertical = critical::critical_loads(&critical::PipeInHole {
        ei_n_m2: ei,
        buoyed_weight_n_per_m: w,
        inclination_rad: 0.0,
        build_rate_rad_per_m: 0.0,
        radial_clearance_m: r,
    });
    assert!(
        close(vertical.sinusoidal_n / 1e3, 5.35, 0.01),
        "{}",
        vertical.sinusoidal_n
    );
    // Limits on a mesh of a straight 60° hole: every node at the hand value.
    let mesh = straight_mesh(60.0, 1000.0);
    let limits = limits_in(&mesh, HOLE, 0.25);
    for &f in &limits.node_sinusoidal_n {
        assert!(close(f / 1e3, 103.37, 0.01), "{f}");
    }
    let curves = limits.tension_curves();
    assert!(curves
        .sinusoidal_tension_n
        .iter()
        .all(|&t| close(t / 1e3, -103.37, 0.01)));
}

#[test]
fn curved_hole_limit_is_he_kyllingstad_in_the_build() {
    let (ei, w, r) = hand_pipe();
    let (theta, kappa) = (f64::to_radians(60.0), f64::to_radians(0.24)); // 0.24°/m build
    let a = 4.0 * ei * kappa / r;
    let hand = a * (1.0 + (1.0 + r * w * theta.sin() / (4.0 * ei * kappa * kappa)).sqrt());
    let got = critical::curved_sinusoidal_n(ei, w, theta, kappa, r);
    assert!(close(got, hand, 1e-9 * hand));
    assert!(
        got > critical::dawson_paslay_n(ei, w, theta, r),
        "a build stabilises"
    );
    assert!(
        critical::curved_sinusoidal_n(ei, w, theta, -kappa, r)
            < critical::dawson_paslay_n(ei, w, theta, r),
        "a drop destabilises"
    );
}

#[test]
fn helical_contact_force_matches_closed_form_for_constant_compression() {
    let (ei, _, r) = hand_pipe();
    // wc = r·F²/(4·EI): 388.3 N/m at 157 kN.
    assert!(close(
        critical::helical_contact_force_n_per_m(r, ei, 157e3),
        r * 157e3 * 157e3 / (4.0 * ei),
        1e-9
    ));
    assert!(close(
        critical::helical_contact_force_n_per_m(r, ei, 157e3),
        388.35,
        0.01
    ));
    // Horizontal straight hole, no friction: the compression is the WOB everywhere along the
    // string, so each helically buckled element gets exactly r·F²/(4EI)·L on top of w·L.
    let mesh = straight_mesh(90.0, 500.0);
    let limits = limits_in(&mesh, HOLE, 0.0);
    let f = 200e3; // above the 157.1 kN helical limit
    for tension in [ContactTension::LowerEnd, ContactTension::Mean] {
        let options = ContactOptions {
            tension,
            ..ContactOptions::default()
        };
        let solution = contact_sliding(&mesh, &limits, 0.0, f, &options);
        assert!(solution.converged && solution.finite);
        let plain = solve_uniform(&mesh, 0.0, TripMode::Sliding { wob_n: f });
        let per_m = r * f * f / (4.0 * ei);
        let mut total_length = 0.0;
        for e in 0..mesh.elements() {
            let extra = solution.state.element_normal_force_n[e] - plain.element_normal_force_n[e];
            let expected = per_m * mesh.element_length_m[e];
            assert!(
                close(extra, expected, 1e-6 * expected),
                "element {e}: {extra} vs {expected}"
            );
            total_length += mesh.element_length_m[e];
        }
        assert!(close(
            solution.helical_contact_n,
            per_m * total_length,
            1e-6 * per_m * total_length
        ));
        // No friction, so the tensions do not change.
        assert!(close(
            solution.state.node_tension_n[0],
            plain.node_tension_n[0],
            1e-6
        ));
    }
    // Below the helical limit nothing is added.
    let below = contact_sliding(&mesh, &limits, 0.0, 150e3, &ContactOptions::default());
    assert_eq!(below.helical_contact_n, 0.0);
}

#[test]
fn no_buckling_reported_for_a_string_in_tension() {
    let sc = reference();
    let mesh = sc.mesh().expect("mesh");
    let limits = hotadvisor::analysis::limits(&sc, &mesh);
    // (Free hanging is not all tension here: the lateral climbs to 95°, so its own weight
    // pushes the pipe below it into compression.)
    {
        let mode = TripMode::PickUp;
        let state = solve(&mesh, &sc.element_mu(&mesh), mode, None);
        assert!(
            state.node_tension_n.iter().all(|&t| t >= 0.0),
            "{mode:?} is in tension"
        );
        let a = assess(&mesh, &limits, &state, false);
        assert!(!a.is_buckled() && a.helical.is_empty());
        assert!(a
            .nodes
            .iter()
            .all(|n| n.kind == BucklingKind::None && n.compression_n == 0.0));
        assert_eq!(a.lock_up.risk, LockUpRisk::None);
        assert!(a.warnings().is_empty(), "{:?}", a.warnings());
        assert!(a.max_compression.0 == 0.0 && a.max_compression.1.is_nan());
    }
    // A vertical string hanging off bottom: tension everywhere, nothing reported.
    let mesh = straight_mesh(0.0, 1500.0);
    let limits = limits_in(&mesh, HOLE, 0.25);
    let state = solve_uniform(&mesh, 0.25, TripMode::SlackOff);
    let a = assess(&mesh, &limits, &state, false);
    assert!(!a.is_buckled() && a.warnings().is_empty());
}

#[test]
fn buckling_reported_where_a_hand_calculation_says_so() {
    // Straight 60° hole, 3000 m of DP, no friction, WOB 130 kN. By hand: compression at x m
    // above the bit is 130 kN − w·cos60°·x; the Dawson–Paslay limit is 103.37 kN, so the pipe
    // is sinusoidally buckled from the bit up to x = (130 − 103.37) kN / (194.4·0.5 N/m) =
    // 274.0 m, i.e. 2726.0–3000 m MD; Chen's helical limit 146.19 kN is never reached.
    let mesh = straight_mesh(60.0, 3000.0);
    let limits = limits_in(&mesh, HOLE, 0.0);
    let a = assess_sliding(&mesh, &limits, 0.0, 130e3);
    let (_, w, _) = hand_pipe();
    let hand_top = 3000.0 - (130e3 - 103_371.27) / (w * 0.5);
    assert!(close(hand_top, 2726.0, 0.1));
    assert_eq!(a.sinusoidal.len(), 1, "{:?}", a.sinusoidal);
    let i = a.sinusoidal[0];
    assert!(
        close(i.top_md_m, hand_top, 5.0),
        "top {} vs hand {hand_top}",
        i.top_md_m
    );
    assert!(close(i.bottom_md_m, 3000.0, 1e-6));
    assert!(close(i.max_compression_n, 130e3, 1.0) && close(i.limit_at_max_n, 103_371.27, 1.0));
    assert!(close(i.excess_ratio(), 130.0 / 103.37127 - 1.0, 1e-4));
    assert!(a.helical.is_empty());
    assert_eq!(a.lock_up.risk, LockUpRisk::None);
    let text = a.warnings();
    assert_eq!(text.len(), 1);
    assert!(
        text[0].contains("sinusoidal buckling")
            && text[0].contains("–3000 m MD")
            && text[0].contains("+26 %"),
        "{}",
        text[0]
    );
    // At 160 kN: helical from the bit up to x = (160 − 146.19) kN / 97.2 N/m = 142.1 m.
    let a = assess_sliding(&mesh, &limits, 0.0, 160e3);
    assert_eq!(a.helical.len(), 1);
    let hand_helical_top = 3000.0 - (160e3 - 146_189.05) / (w * 0.5);
    assert!(
        close(a.helical[0].top_md_m, hand_helical_top, 5.0),
        "{} vs {hand_helical_top}",
        a.helical[0].top_md_m
    );
    // No friction, so the helix adds no drag: no lock-up risk.
    assert_eq!(a.lock_up.risk, LockUpRisk::None);
    assert_eq!(a.lock_up.helical_drag_n, 0.0);
    // Onset: the compression is largest at the bit, so sinusoidal buckling starts at WOB = F_sin.
    let o = onsets(&mesh, &limits, &vec![0.0; mesh.elements()], 0.0);
    let s = o.sinusoidal.expect("sinusoidal onset");
    assert!(
        close(s.wob_n, 103_371.27, 2.0) && close(s.md_m, 3000.0, 1e-6),
        "{s:?}"
    );
    assert!(close(
        o.helical.expect("helical onset").wob_n,
        146_189.05,
        2.0
    ));
}

#[test]
fn horizontal_straight_hole_hand_limits() {
    // Horizontal, no friction: compression = WOB all along; 111.08 kN sinusoidal, 157.09 kN helical.
    let mesh = straight_mesh(90.0, 300.0);
    let limits = limits_in(&mesh, HOLE, 0.0);
    let at = |wob_n: f64| assess_sliding(&mesh, &limits, 0.0, wob_n);
    assert!(!at(110e3).is_buckled());
    let a = at(112e3);
    assert!(a.is_buckled() && a.helical.is_empty());
    assert!(
        close(a.sinusoidal[0].top_md_m, 0.0, 1e-6)
            && close(a.sinusoidal[0].bottom_md_m, 300.0, 1e-6)
    );
    assert!(at(158e3).helical.len() == 1 && at(156e3).helical.is_empty());
}

#[test]
fn zero_clearance_and_degenerate_inputs_do_not_panic() {
    // Pipe OD equal to the hole: no clearance, nothing buckles, a note says so.
    let mesh = straight_mesh(90.0, 200.0);
    let limits = limits_in(&mesh, 0.1016, 0.25);
    assert!(limits.node_sinusoidal_n.iter().all(|f| f.is_infinite()));
    assert!(limits
        .tension_curves()
        .sinusoidal_tension_n
        .iter()
        .all(|t| t.is_nan()));
    let a = assess_sliding(&mesh, &limits, 0.25, 500e3);
    assert!(!a.is_buckled());
    assert_eq!(a.no_clearance.len(), 1);
    assert!(
        a.warnings().iter().any(|w| w.contains("fills the hole")),
        "{:?}",
        a.warnings()
    );
    let c = contact_sliding(&mesh, &limits, 0.25, 500e3, &ContactOptions::default());
    assert_eq!(c.helical_contact_n, 0.0);
    // Pipe bigger than the hole, and an empty-ish zero-length options run.
    let limits = limits_in(&mesh, 0.05, 0.25);
    assert!(limits.element_helical_n.iter().all(|f| f.is_infinite()));
    let no_iterations = ContactOptions {
        max_iterations: 0,
        ..ContactOptions::default()
    };
    let c = contact_sliding(&mesh, &limits, 0.25, 1e9, &no_iterations);
    assert!(c.iterations >= 1);
    // Zero E·I: limits 0, reported, no contact force (no division by zero).
    let mut soft = dp(200.0);
    soft.youngs_modulus_pa = 0.0;
    let survey = Survey::new(vec![
        Station::from_degrees(0.0, 90.0, 0.0),
        Station::from_degrees(400.0, 90.0, 0.0),
    ])
    .expect("survey");
    let soft_mesh = Mesh::build(&[soft], 200.0, &survey, 5.0, &[2e6], MUD);
    if let Ok(soft_mesh) = soft_mesh {
        let limits = limits_in(&soft_mesh, HOLE, 0.25);
        let a = assess_sliding(&soft_mesh, &limits, 0.25, 10e3);
        assert!(a
            .warnings()
            .iter()
            .any(|w| w.contains("no bending stiffness")));
        assert!(critical::helical_contact_force_n_per_m(0.03, 0.0, 1e5) == 0.0);
    }
    // Lock-up: a runaway contact state (huge WOB, friction) is finite or flagged, never a panic.
    let mesh = straight_mesh(90.0, 2000.0);
    let limits = limits_in(&mesh, HOLE, 0.3);
    let c = contact_sliding(&mesh, &limits, 0.3, 400e3, &ContactOptions::default());
    let a = assess(&mesh, &limits, &c.state, true);
    assert_eq!(a.lock_up.risk, LockUpRisk::LockUp, "{:?}", a.lock_up);
    assert!(a.warnings().iter().any(|w| w.contains("LOCK-UP")));
}

#[test]
fn reference_well_sliding_and_slack_off() {
    let sc = reference();
    let mesh = sc.mesh().expect("mesh");
    let picture = hotadvisor::analysis::check(&sc, &mesh);
    let a = &picture.sliding;
    let (fmax, md) = a.max_compression;
    println!("max compression {:.1} kN at {md:.1} m MD", fmax / 1e3);
    assert!(
        close(fmax / 1e3, 157.0, 3.0) && close(md, 2630.0, 10.0),
        "{fmax} at {md}"
    );
    // The foot of the 30° hold: the deepest node still at 30°, just above the 0.24°/m build.
    let j = a
        .nodes
        .iter()
        .rposition(|n| n.md_m <= 2630.0)
        .expect("hold node");
    let node = a.nodes[j];
    println!(
        "foot of hold {:.1} m: compression {:.1} kN, sinusoidal {:.1} kN, helical {:.1} kN (θ = {:.2}°)",
        node.md_m,
        node.compression_n / 1e3,
        node.sinusoidal_limit_n / 1e3,
        node.helical_limit_n / 1e3,
        mesh.node_inclination_rad[j].to_degrees()
    );
    assert!(close(node.compression_n / 1e3, 157.0, 3.0));
    assert!(
        close(node.sinusoidal_limit_n / 1e3, 78.55, 0.5),
        "{}",
        node.sinusoidal_limit_n
    );
    assert!(
        close(node.helical_limit_n / 1e3, 111.08, 0.5),
        "{}",
        node.helical_limit_n
    );
    assert_eq!(
        node.kind,
        BucklingKind::Helical,
        "157 kN is above the 111 kN helical limit at 30°"
    );
    let m = a.nodes.iter().position(|n| n.md_m == md).expect("node");
    println!(
        "at the maximum ({:.1} m, θ = {:.2}°, in the 0.24°/m build): sinusoidal {:.1} kN, helical {:.1} kN",
        md,
        mesh.node_inclination_rad[m].to_degrees(),
        a.nodes[m].sinusoidal_limit_n / 1e3,
        a.nodes[m].helical_limit_n / 1e3
    );
    assert!(a.sinusoidal.iter().any(|i| i.contains(node.md_m)));
    assert!(a.helical.iter().any(|i| i.contains(node.md_m)));
    for i in a.sinusoidal.iter().chain(&a.helical) {
        println!(
            "sliding {:?} {:.1}–{:.1} m, max {:.1} kN at {:.1} (limit {:.1} kN, {:+.0} %)",
            i.kind,
            i.top_md_m,
            i.bottom_md_m,
            i.max_compression_n / 1e3,
            i.max_compression_md_m,
            i.limit_at_max_n / 1e3,
            100.0 * i.excess_ratio()
        );
    }
    println!("sliding lock-up {:?}", a.lock_up);
    for w in picture.warnings() {
        println!("warning: {w}");
    }
    let s = &picture.slack_off;
    println!(
        "slack-off max compression {:.1} kN at {:.1} m",
        s.max_compression.0 / 1e3,
        s.max_compression.1
    );
    for i in s.sinusoidal.iter().chain(&s.helical) {
        println!(
            "slack-off {:?} {:.1}–{:.1} m",
            i.kind, i.top_md_m, i.bottom_md_m
        );
    }
    // In the lateral the inclination still rises 5.1° over 1670 m: He–Kyllingstad with that
    // build rate, 114.5 kN instead of Dawson–Paslay's 111.1 kN at 90°.
    let k = a
        .nodes
        .iter()
        .position(|n| n.md_m > 3300.0)
        .expect("lateral node");
    let (ei, w, r) = hand_pipe();
    let kappa = f64::to_radians(95.1 - 90.0) / (4550.0 - 2880.0);
    let a0 = 4.0 * ei * kappa / r;
    let theta = mesh.node_inclination_rad[k];
    let hand = a0 * (1.0 + (1.0 + r * w * theta.sin() / (4.0 * ei * kappa * kappa)).sqrt());
    assert!(
        close(a.nodes[k].sinusoidal_limit_n, hand, 20.0),
        "{} vs {hand}",
        a.nodes[k].sinusoidal_limit_n
    );
    assert!(close(hand / 1e3, 114.5, 0.2));
    assert!(
        s.sinusoidal.is_empty(),
        "slack-off: 59 kN at most, in the build"
    );
    let onset = onsets(
        &mesh,
        &picture.limits,
        &sc.element_mu(&mesh),
        sc.operation.block_weight_n,
    );
    println!("onset {onset:?}");
    for p in hot_placement_buckling(a, &mesh) {
        println!("{}", p.describe("HOT"));
    }
}

#[test]
fn reference_well_contact_option() {
    let sc = reference();
    let mesh = sc.mesh().expect("mesh");
    let plain = sc.sliding_state(&mesh);
    let c = hotadvisor::analysis::sliding_state_with_buckling(&sc, &mesh);
    assert!(
        c.converged && c.finite,
        "{} passes, last change {}",
        c.iterations,
        c.last_change_n
    );
    let lower = solve_with_buckling(
        &mesh,
        &sc.element_mu(&mesh),
        TripMode::Sliding {
            wob_n: sc.operation.wob_n,
        },
        &hotadvisor::analysis::limits(&sc, &mesh),
        &ContactOptions {
            tension: ContactTension::LowerEnd,
            ..ContactOptions::default()
        },
    );
    println!(
        "hook load plain {:.2} kN, contact (mean T, {} passes) {:.2} kN, contact (lower-end T) {:.2} kN; helical contact {:.2} kN; drag {:.2} → {:.2} kN",
        plain.hook_load_n(0.0) / 1e3,
        c.iterations,
        c.state.hook_load_n(0.0) / 1e3,
        lower.state.hook_load_n(0.0) / 1e3,
        c.helical_contact_n / 1e3,
        plain.drag_n() / 1e3,
        c.state.drag_n() / 1e3
    );
    assert!(
        c.state.hook_load_n(0.0) < plain.hook_load_n(0.0),
        "the helical contact adds drag"
    );
    assert!(c.state.drag_n() > plain.drag_n());
    assert!(c.helical_contact_n > 0.0);
    // Node normal forces (what the dynamic friction uses) include the contact.
    let extra: f64 = c.state.node_normal_force_n.iter().sum::<f64>()
        - plain.node_normal_force_n.iter().sum::<f64>();
    assert!(extra > 0.0);
    let a = assess(
        &mesh,
        &hotadvisor::analysis::limits(&sc, &mesh),
        &c.state,
        true,
    );
    println!("contact lock-up {:?}", a.lock_up);
    for w in a.warnings() {
        println!("contact warning: {w}");
    }
}

#[test]
fn drag_chart_onset_curve_is_defined_on_the_reference_well() {
    let sc = reference();
    let depths = [3000.0, 3778.1];
    let curves = drag_chart_onsets(
        &depths,
        0.25,
        0.0,
        &sc.wellbore,
        sc.fluid.mud_density_kg_per_m3,
        &|d| sc.mesh_at_bit_depth(d),
    );
    println!("{curves:?}");
    assert_eq!(curves.sinusoidal_hook_load_n.len(), 2);
    for (k, depth) in depths.iter().enumerate() {
        let (s, h) = (
            curves.sinusoidal_hook_load_n[k],
            curves.helical_hook_load_n[k],
        );
        assert!(s.is_finite(), "sinusoidal onset at {depth}");
        // Helical starts later, at more WOB and so less hook load.
        assert!(!h.is_finite() || h <= s + 1.0);
        assert!(curves.sinusoidal_wob_n[k] >= 0.0);
    }
}

/// Each tool of a recommendation is checked against the buckled intervals of its own
/// string: one tool, then two (the second 400 m above the first), each where it was put.
#[test]
fn placement_check_for_recommendations() {
    let sc = reference();
    let spec = hotadvisor::dynamics::RunSpec::reduced(&sc);
    let checks = |sc: &Scenario, placements: &[f64]| {
        let mut setting = hotadvisor::scenario::HotSetting::single(20e3, 15.0, placements[0]);
        setting.further_placements_m =
            hotadvisor::scenario::FurtherPlacements::new(&placements[1..]).unwrap();
        hotadvisor::analysis::tool_checks(sc, &spec, &setting, None)
    };
    for placement in [100.0, 206.3, 400.0, 800.0] {
        let c = checks(&sc, &[placement]).expect("placement");
        assert_eq!(c.tools.len(), 1);
        let p = &c.tools[0].buckling;
        println!("{}", p.describe("HOT"));
        assert!(close(p.placement_from_bit_m, placement, 5.0));
        assert_eq!(p.kind == BucklingKind::None, p.interval.is_none());
    }
    assert!(checks(&sc, &[1e6]).is_none());
    let two = sc.with_tool_count(2).expect("two tools");
    let c = checks(&two, &[206.3, 606.3]).expect("two placements");
    assert_eq!(c.tools.len(), 2);
    for (t, placement) in c.tools.iter().zip([206.3, 606.3]) {
        assert!(close(t.buckling.placement_from_bit_m, placement, 5.0));
        // The tool's span lies where it was put: its lower end `placement` above the bit.
        assert!(close(t.buckling.bottom_md_m, c.bit_md_m - placement, 5.0));
        // In an interval exactly when one of the sliding string's intervals overlaps it.
        let overlaps = c
            .sinusoidal
            .iter()
            .chain(&c.helical)
            .any(|i| i.overlaps(t.buckling.top_md_m, t.buckling.bottom_md_m));
        assert_eq!(overlaps, t.buckling.interval.is_some());
    }
}

/// Measurement (run with `--ignored --nocapture`): drag reduction with and without the
/// helical contact over the optimizer's placement range, reduced runs at the scenario's HOT.
#[test]
#[ignore]
fn measure_drag_reduction_with_contact() {
    use hotadvisor::dynamics::{simulate, DynamicModel, RunSpec};
    let sc = reference();
    let spec = RunSpec::reduced(&sc);
    for placement in [100.0, 206.3, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0] {
        let mesh = sc.mesh_with_hot_at(placement).expect("mesh");
        let plain = sc.sliding_state(&mesh);
        let contact = hotadvisor::analysis::sliding_state_with_buckling(&sc, &mesh).state;
        let mut row = format!("D = {placement:6.1} m");
        for state in [&plain, &contact] {
            let model = DynamicModel::new(
                &mesh,
                state,
                sc.operation.wob_n,
                sc.sliding_velocity_m_per_s(),
            );
            match simulate(&model, &spec, placement, vec![]) {
                Ok(r) => {
                    row += &format!(
                        " | HL static {:.1} kN, mean {:.1} kN, drag {:.1} → {:.1} kN, DR {:.2} %",
                        r.hook_load_static_n / 1e3,
                        r.hook_load.mean / 1e3,
                        r.drag_without_hot_n / 1e3,
                        r.drag_with_hot_n / 1e3,
                        100.0 * r.drag_reduction
                    )
                }
                Err(e) => row += &format!(" | error {e}"),
            }
        }
        println!("{row}");
    }
}
