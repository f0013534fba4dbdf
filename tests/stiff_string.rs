//! The stiff string (MODEL.md Section 4.2) against closed forms: `EI = 0` is the soft string,
//! the weightless constant-curvature arc (capstan), the helix under compression, the
//! sinusoidal-curvature path with its second-order convergence, and the curvature step under
//! tension; then the bad input of `statics.model` and `--statics`.

mod common;

use common::{drill_pipe, refused, repo, well_xx1, write_file};
use hotadvisor::scenario::Scenario;
use hotadvisor::statics::{solve, solve_stiff, StaticsModel, StiffSolution, TripMode};
use hotadvisor::string::{Mesh, Section};
use hotadvisor::survey::{Station, Survey};
use std::f64::consts::PI;
use std::sync::Arc;

/// Mud as dense as steel: the buoyed weight is zero (the weightless string of the tests).
const WEIGHTLESS_MUD: f64 = 7850.0;

/// A single-section weightless string of `pipe` ending at the survey's `bit_md_m`, element
/// length about `h`, solved as a stiff string on `survey`.
fn stiff_mesh(pipe: Section, survey: &Survey, bit_md_m: f64, h: f64) -> Mesh {
    Mesh::build(&[pipe], bit_md_m, survey, h, &[2e6], WEIGHTLESS_MUD)
        .unwrap()
        .with_stiff_path(Some(Arc::new(survey.clone())))
}

fn stiff(mesh: &Mesh, mu: f64, mode: TripMode) -> StiffSolution {
    let path = mesh.stiff_path.clone().expect("a stiff mesh");
    solve_stiff(mesh, &path, &vec![mu; mesh.elements()], mode, None)
}

/// The soft string (an `EI = 0` run) on the same mesh.
fn soft(mesh: &Mesh, mu: f64, mode: TripMode) -> hotadvisor::statics::StaticState {
    let soft_mesh = mesh.clone().with_stiff_path(None);
    solve(&soft_mesh, &vec![mu; mesh.elements()], mode, None)
}

fn bending_stiffness(pipe: &Section) -> f64 {
    pipe.bending_stiffness_n_m2()
}

/// Stations every `step_m` from 0 to `length_m` along a planar path (azimuth 0) of
/// inclination `inclination(s)` (rad).
fn planar_survey(length_m: f64, step_m: f64, inclination: impl Fn(f64) -> f64) -> Survey {
    let count = (length_m / step_m).round() as usize;
    let stations = (0..=count)
        .map(|i| {
            let md_m = length_m * i as f64 / count as f64;
            Station {
                md_m,
                inclination_rad: inclination(md_m),
                azimuth_rad: 0.0,
            }
        })
        .collect();
    Survey::new(stations).unwrap()
}

const ALL_MODES: [TripMode; 5] = [
    TripMode::Sliding { wob_n: 80e3 },
    TripMode::SlackOff,
    TripMode::PickUp,
    TripMode::FreeHanging,
    TripMode::RotatingOnBottom { wob_n: 80e3 },
];

/// Test 1: with `EI = 0` every element takes the soft-string branch, so every operation on the
/// reference well and on Volve F-5 (a 3-D path) equals the soft string exactly.
#[test]
fn zero_bending_stiffness_is_the_soft_string_to_round_off() {
    let volve = Scenario::from_path(&repo("scenarios/volve-f5.toml")).unwrap();
    for mut scenario in [well_xx1(), volve] {
        scenario
            .sections
            .iter_mut()
            .for_each(|s| s.youngs_modulus_pa = 0.0);
        let soft_mesh = scenario.mesh().unwrap();
        scenario.statics_model = StaticsModel::Stiff;
        let stiff_mesh = scenario.mesh().unwrap();
        assert!(stiff_mesh.stiff_path.is_some() && soft_mesh.stiff_path.is_none());
        let mu = scenario.element_mu(&soft_mesh);
        for mode in ALL_MODES {
            let a = solve(&soft_mesh, &mu, mode, None);
            let b = solve(&stiff_mesh, &mu, mode, None);
            assert_eq!(a.node_tension_n, b.node_tension_n, "{mode:?}");
            assert_eq!(
                a.element_normal_force_n, b.element_normal_force_n,
                "{mode:?}"
            );
        }
    }
}

/// A weightless DP string on a survey: straight at 30° for `straight_m`, a constant-curvature
/// arc of radius `radius_m` to 90°, straight again for `straight_m`; (survey, bit MD, arc angle).
fn straight_arc_straight(straight_m: f64, radius_m: f64) -> (Survey, f64, f64) {
    let (a, b) = (30f64.to_radians(), 90f64.to_radians());
    let arc = radius_m * (b - a);
    let station = |md_m: f64, inclination_rad: f64| Station {
        md_m,
        inclination_rad,
        azimuth_rad: 0.0,
    };
    let survey = Survey::new(vec![
        station(0.0, a),
        station(straight_m, a),
        station(straight_m + arc, b),
        station(2.0 * straight_m + arc, b),
    ])
    .unwrap();
    (survey, 2.0 * straight_m + arc, b - a)
}

/// Test 2, inside the arc: the bending terms cancel (`|wc| = |T|·κ`), so the stiff string
/// follows the capstan law `T_out = T_in·e^(−μθ)` (sliding downhole, pulled at the bit) exactly
/// as the soft string does.
#[test]
fn inside_a_constant_curvature_arc_the_stiff_string_follows_the_capstan_law() {
    let (from, to, radius) = (30f64.to_radians(), 90f64.to_radians(), 300.0);
    let arc = radius * (to - from);
    let survey = planar_survey(arc, arc, |s| from + s / radius);
    let pipe = drill_pipe(arc, None);
    let (mu, t_in) = (0.3, 100e3);
    let mode = TripMode::Sliding { wob_n: -t_in };
    let mesh = stiff_mesh(pipe, &survey, arc, 1.0);
    let stiff_top = stiff(&mesh, mu, mode).state.node_tension_n[0];
    let soft_top = soft(&mesh, mu, mode).node_tension_n[0];
    let capstan = t_in * (-mu * (to - from)).exp();
    println!("capstan {capstan} N, stiff {stiff_top} N, soft {soft_top} N");
    // Not to round-off: the windows clipped at the string's ends leave κ̄ = κ·sin(x)/x a little
    // larger there, and its second difference a force of order EI·κ·x²/h².
    assert!(((stiff_top - soft_top) / soft_top).abs() < 1e-6);
    assert!(((stiff_top - capstan) / capstan).abs() < 1e-3);
}

/// Test 2, from straight to straight: `T + ½·EI·κ²` is continuous, so without friction the
/// axial force drops by `½·EI·κ²` inside the arc and comes back after it. With friction,
/// `T_out = (T_in − ½EIκ²)·e^(−μθ) + ½EIκ²` plus the friction of the concentrated forces at
/// the two ends of each smoothed curvature ramp (`≈ Δκ·sqrt(EI·T)` each, MODEL.md 4.2 test 5),
/// which MODEL.md's form leaves out though they are larger than its `½EIκ²` terms whenever
/// ℓ is shorter than the arc (their ratio is `8R/(ℓθ)`): within 5 % with them.
#[test]
fn from_straight_to_straight_the_arc_costs_half_ei_kappa_squared() {
    let collar = Section {
        outer_diameter_m: 0.2032,
        inner_diameter_m: 0.0714,
        ..drill_pipe(1.0, None)
    };
    let ei = bending_stiffness(&collar);
    let radius = 60.0;
    let kappa = 1.0 / radius;
    let (survey, bit, angle) = straight_arc_straight(150.0, radius);
    let pipe = Section {
        length_m: bit,
        ..collar
    };
    let t_in = 60e3;
    let mode = TripMode::Sliding { wob_n: -t_in };
    let mesh = stiff_mesh(pipe, &survey, bit, 0.5);
    // Without friction.
    let solution = stiff(&mesh, 0.0, mode);
    let state = solution.state;
    let mid_arc = mesh
        .node_md_m
        .iter()
        .position(|&md| md >= 150.0 + 0.5 * radius * angle)
        .unwrap();
    // The pipe's curvature in the arc: κ̄ = κ·sin(x)/x, x = κ·Ls/2 (the smoothing window).
    let x = 0.5 * kappa * solution.curvature.node_window_m[mid_arc];
    let kappa_bar = kappa * x.sin() / x;
    let half_ei_k2 = 0.5 * ei * kappa_bar * kappa_bar;
    let inside = state.node_tension_n[mid_arc];
    println!(
        "½EIκ̄² = {half_ei_k2} N; T inside the arc {inside} N, at the top {} N",
        state.node_tension_n[0]
    );
    assert!((inside - (t_in - half_ei_k2)).abs() < 1e-3 * half_ei_k2);
    assert!((state.node_tension_n[0] - t_in).abs() < 1e-9 * t_in);
    // With friction.
    let mu = 0.3;
    let top = stiff(&mesh, mu, mode).state.node_tension_n[0];
    let closed = (t_in - half_ei_k2) * (-mu * angle).exp() + half_ei_k2;
    // The MODEL.md form plus the friction of the ramp-end forces, two per transition, each
    // `κ̄·sqrt(EI·T)` at the local tension (test 5), taken as concentrated.
    let ramp_ends = |t: f64| 2.0 * mu * kappa_bar * (ei * t).sqrt();
    let below = t_in - ramp_ends(t_in);
    let above = (below - half_ei_k2) * (-mu * angle).exp() + half_ei_k2;
    let with_ramps = above - ramp_ends(above);
    let soft_top = soft(&mesh, mu, mode).node_tension_n[0];
    println!("closed form {closed} N, with the ramp-end forces {with_ramps} N, stiff {top} N, soft {soft_top} N");
    assert!(
        ((top - with_ramps) / with_ramps).abs() < 0.05,
        "{top} vs {with_ramps}"
    );
}

/// Test 3: a helix of radius r and pitch p under constant compression F, stations every p/40
/// and elements of p/30. The closed form of this model (the tension term on the path, the
/// bending terms from the smoothed field, docs/stiff-string.md Decisions) is
/// `|wc| = κ·F − EI·κ̄·(τ² + κ² − κ̄²)`, `κ̄ = κ·sin(x)/x`, `x = ω·Ls/2`, `ω² = κ² + τ²`; at
/// Mitchell's pitch `β² = F/(2EI)` it lies between MODEL.md's `κ̄·(F − EI·τ²)` and Mitchell's
/// `r·F²/(4·EI)` above them, both within 2.5 %.
#[test]
fn a_helix_under_compression_has_the_helical_contact_force() {
    let pipe = drill_pipe(1.0, None);
    let ei = bending_stiffness(&pipe);
    let force = 100e3;
    let beta = (force / (2.0 * ei)).sqrt();
    let r = 0.5 * (0.2159 - 0.127);
    let pitch = 2.0 * PI / beta;
    let stretch = (1.0 + r * r * beta * beta).sqrt();
    let (kappa, tau) = (r * beta * beta / stretch.powi(2), beta / stretch.powi(2));
    let omega = beta / stretch;
    let length = 12.0 * pitch;
    // Axis along east; z the axial coordinate, s = z·stretch.
    let tangent = |s: f64| {
        let z = s / stretch;
        let t = [
            r * beta * (beta * z).cos(),
            1.0,
            r * beta * (beta * z).sin(),
        ];
        let n = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        [t[0] / n, t[1] / n, t[2] / n]
    };
    let count = (length / (pitch / 40.0)).ceil() as usize;
    let stations = (0..=count)
        .map(|i| {
            let md_m = length * i as f64 / count as f64;
            let t = tangent(md_m);
            Station {
                md_m,
                inclination_rad: t[2].clamp(-1.0, 1.0).acos(),
                azimuth_rad: t[1].atan2(t[0]),
            }
        })
        .collect();
    let survey = Survey::new(stations).unwrap();
    let mesh = stiff_mesh(
        Section {
            length_m: length,
            ..pipe
        },
        &survey,
        length,
        pitch / 30.0,
    );
    let solution = stiff(&mesh, 0.0, TripMode::Sliding { wob_n: force });
    let window = solution.curvature.node_window_m[mesh.node_md_m.len() / 2];
    let x = 0.5 * omega * window;
    let kappa_bar = kappa * x.sin() / x;
    let expected =
        kappa * force - ei * kappa_bar * (tau * tau + kappa * kappa - kappa_bar * kappa_bar);
    let model_v5 = kappa_bar * (force - ei * tau * tau);
    let mitchell = r * force * force / (4.0 * ei);
    // Mean over whole pitches in the middle, away from the clipped windows at the ends.
    let h = mesh.element_length_m[0];
    let inner: Vec<f64> = mesh
        .node_md_m
        .iter()
        .zip(&solution.state.node_normal_force_n)
        .filter(|(md, _)| **md > 3.0 * pitch && **md <= 9.0 * pitch)
        .map(|(_, n)| n / h)
        .collect();
    let mean = inner.iter().sum::<f64>() / inner.len() as f64;
    let spread = inner.iter().fold(0.0f64, |m, v| m.max((v - mean).abs()));
    println!(
        "helix: Ls {window:.3} m (ℓ {:.3} m), |wc| {mean:.3} N/m (±{spread:.3}); this model {expected:.3}, MODEL v5 κ̄(F−EIτ²) {model_v5:.3}, Mitchell {mitchell:.3}",
        (ei / force).sqrt()
    );
    assert!(((mean - expected) / expected).abs() < 0.01);
    assert!(
        spread / mean < 0.02,
        "the contact force is uniform along the helix"
    );
    assert!(((expected - mitchell) / mitchell).abs() < 0.025);
    assert!(((expected - model_v5) / model_v5).abs() < 0.05);
}

/// Test 4: a planar path of curvature `κ0 + κa·sin(2πs/λ)` under a tension large enough that
/// `Ls = h`. Against an `EI = 0` run on the same mesh the contact force per length changes by
/// `−EI·(κ″ + ½κ³ − ½κ_bit²·κ)` (its sign: the tension term `−T·κ` points the other way; the
/// last term because `T + ½EIκ²` is fixed by the bit), with second-order convergence in h.
#[test]
fn a_sinusoidal_curvature_path_converges_at_second_order() {
    let (theta0, k0, ka, lambda, length) = (1.0f64, 0.002, 0.0015, 100.0, 300.0);
    let q = 2.0 * PI / lambda;
    let theta = |s: f64| theta0 + k0 * s + ka / q * (1.0 - (q * s).cos());
    let kappa = |s: f64| k0 + ka * (q * s).sin();
    let kappa_pp = |s: f64| -ka * q * q * (q * s).sin();
    let survey = planar_survey(length, 0.125, theta);
    let pipe = drill_pipe(length, None);
    let ei = bending_stiffness(&pipe);
    let t0 = 2.5e6;
    assert!((ei / t0).sqrt() < 1.0, "ℓ below every h");
    let mode = TripMode::Sliding { wob_n: -t0 };
    let k_bit = kappa(length);
    let mut errors = Vec::new();
    for h in [4.0, 2.0, 1.0] {
        let mesh = stiff_mesh(pipe.clone(), &survey, length, h);
        let stiff_state = stiff(&mesh, 0.0, mode).state;
        let soft_state = soft(&mesh, 0.0, mode);
        let mut worst = 0.0f64;
        for (j, &md) in mesh.node_md_m.iter().enumerate() {
            if !(40.0..=length - 40.0).contains(&md) {
                continue;
            }
            let change =
                (stiff_state.node_normal_force_n[j] - soft_state.node_normal_force_n[j]) / h;
            let k = kappa(md);
            let expected = -ei * (kappa_pp(md) + 0.5 * k.powi(3) - 0.5 * k_bit * k_bit * k);
            worst = worst.max((change - expected).abs() / (ei * ka * q * q));
        }
        errors.push(worst);
    }
    let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("sinusoidal path: max relative errors {errors:?}, observed orders {orders:?}");
    assert!(errors[2] < 0.01, "{errors:?}");
    for order in orders {
        assert!((order - 2.0).abs() < 0.3, "convergence order {order}");
    }
}

/// Test 5: straight at 60° into a constant build Δκ under tension T. The smoothed step is a
/// ramp of length ℓ = sqrt(EI/T); the added contact force over the neighbourhood of its upper
/// end is `≈ Δκ·sqrt(EI·T)` within 20 %, the same within 5 % for every h ≤ ℓ/2.
#[test]
fn a_curvature_step_under_tension_adds_delta_kappa_sqrt_ei_t() {
    let (step_md, build, length) = (150.0, 0.003, 300.0);
    let survey = Survey::new(vec![
        Station::from_degrees(0.0, 60.0, 0.0),
        Station::from_degrees(step_md, 60.0, 0.0),
        Station::from_degrees(
            length,
            60.0 + (build * (length - step_md)).to_degrees(),
            0.0,
        ),
    ])
    .unwrap();
    let pipe = drill_pipe(length, None);
    let ei = bending_stiffness(&pipe);
    let t = 50e3;
    let ell = (ei / t).sqrt();
    let expected = build * (ei * t).sqrt();
    let mode = TripMode::Sliding { wob_n: -t };
    let mut added = Vec::new();
    for h in [ell / 2.0, ell / 4.0, ell / 8.0] {
        let mesh = stiff_mesh(pipe.clone(), &survey, length, h);
        let stiff_state = stiff(&mesh, 0.0, mode).state;
        let soft_state = soft(&mesh, 0.0, mode);
        // The ramp's upper end is at step − ℓ/2; its neighbourhood reaches ℓ/2 either side
        // (by element midpoints, so a node's share of its two elements stays together).
        let sum: f64 = (0..mesh.elements())
            .filter(|&e| {
                let mid = mesh.element_mid_md_m(e);
                mid >= step_md - ell && mid < step_md
            })
            .map(|e| stiff_state.element_normal_force_n[e] - soft_state.element_normal_force_n[e])
            .sum();
        added.push(sum);
    }
    println!("curvature step: ℓ {ell:.3} m, Δκ·sqrt(EI·T) {expected:.3} N, added {added:?} N");
    for a in &added {
        assert!(((a - expected) / expected).abs() < 0.2, "{a} vs {expected}");
        assert!(((a - added[0]) / added[0]).abs() < 0.05, "{added:?}");
    }
}

/// The reference well's scenario text (stations inline) with `extra` appended.
fn well_with(extra: &str) -> String {
    std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap() + extra
}

#[test]
fn an_unknown_static_model_is_refused_with_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let text = well_with("\n[statics]\nmodel = \"bendy\"\n");
    let line = text.lines().count();
    let path = write_file(dir.path(), "bendy.toml", &text);
    let stderr = refused(dir.path(), &["static", path.to_str().unwrap()], 2);
    for needle in [
        "bendy.toml",
        &format!(":{line}:"),
        "statics.model",
        "\"soft\" or \"stiff\"",
        "bendy",
    ] {
        assert!(stderr.contains(needle), "`{needle}` not in {stderr}");
    }
    let stderr = refused(
        dir.path(),
        &["static", common::WELL_XX1_TOML, "--statics", "rigid"],
        2,
    );
    assert!(
        stderr.contains("--statics") && stderr.contains("soft or stiff"),
        "{stderr}"
    );
}

#[test]
fn a_section_without_bending_stiffness_is_refused_for_the_stiff_string() {
    let dir = tempfile::tempdir().unwrap();
    let text = well_with("\n[statics]\nmodel = \"stiff\"\n");
    // The first [[string]] section with its ID equal to its OD: EI = 0 cannot be formed.
    let first_id = text.find("\nid = ").expect("an id key");
    let end = first_id + 1 + text[first_id + 1..].find('\n').unwrap();
    let od_line = text[..first_id]
        .rfind("\nod = ")
        .map(|i| text[i + 6..].lines().next().unwrap().to_string())
        .expect("an od key");
    let text = format!("{}\nid = {od_line}{}", &text[..first_id], &text[end..]);
    let line = text[..first_id + 1].lines().count() + 1;
    let path = write_file(dir.path(), "hollow.toml", &text);
    let stderr = refused(dir.path(), &["static", path.to_str().unwrap()], 2);
    for needle in [
        "hollow.toml",
        &format!(":{line}:"),
        "string[0].id",
        "smaller than the outer diameter",
    ] {
        assert!(stderr.contains(needle), "`{needle}` not in {stderr}");
    }
}
