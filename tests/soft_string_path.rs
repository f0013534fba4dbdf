//! The soft string (MODEL.md Sections 4 and 4.1) on tortuous 3-D wells, against an independent
//! continuous integration of the soft-string equations along the exact minimum-curvature
//! path (issue 18 item 4), and the two-plane dogleg against its closed form.
//!
//! The reference integration below shares nothing with the mesh code: it takes the survey
//! stations, forms the circular arcs of minimum curvature itself (unit tangents, spherical
//! interpolation and its exact derivative), and integrates, from the bit up,
//! `−dT/ds = w·cos θ + σ·μ·N`, `−dM/ds = μr·N·r`, `N = |T·dt/ds + w·g⊥|` (`g⊥` the component
//! of the unit downward vector normal to the path, σ = −1 moving down, +1 moving up, 0
//! rotating) with classic RK4 at steps of at most 2 cm, every station and section end a step
//! boundary.

mod common;

use hotadvisor::scenario::Scenario;
use hotadvisor::statics::{solve, OperationLoads, TripMode};
use hotadvisor::string::{Mesh, Section};
use hotadvisor::survey::{Station, Survey};

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

fn combine(wa: f64, a: V3, wb: f64, b: V3) -> V3 {
    [
        wa * a[0] + wb * b[0],
        wa * a[1] + wb * b[1],
        wa * a[2] + wb * b[2],
    ]
}

/// The exact minimum-curvature path of a list of stations: arcs between stations, straight
/// beyond the last.
struct ArcPath {
    md_m: Vec<f64>,
    tangent: Vec<V3>,
    dogleg_rad: Vec<f64>,
}

impl ArcPath {
    fn new(stations: &[Station]) -> ArcPath {
        let tangent: Vec<V3> = stations
            .iter()
            .map(|s| {
                let (si, ci) = s.inclination_rad.sin_cos();
                let (sa, ca) = s.azimuth_rad.sin_cos();
                [si * ca, si * sa, ci]
            })
            .collect();
        let dogleg_rad = tangent
            .windows(2)
            .map(|w| {
                let c = [
                    w[0][1] * w[1][2] - w[0][2] * w[1][1],
                    w[0][2] * w[1][0] - w[0][0] * w[1][2],
                    w[0][0] * w[1][1] - w[0][1] * w[1][0],
                ];
                norm(c).atan2(dot(w[0], w[1]))
            })
            .collect();
        ArcPath {
            md_m: stations.iter().map(|s| s.md_m).collect(),
            tangent,
            dogleg_rad,
        }
    }

    /// Unit tangent and its derivative d t/ds (1/m) at `md`, inside interval `i`.
    fn direction(&self, i: usize, md: f64) -> (V3, V3) {
        if i + 1 >= self.md_m.len() {
            return (self.tangent[self.md_m.len() - 1], [0.0; 3]);
        }
        let (t1, t2) = (self.tangent[i], self.tangent[i + 1]);
        let length = self.md_m[i + 1] - self.md_m[i];
        let x = (md - self.md_m[i]) / length;
        let beta = self.dogleg_rad[i];
        if beta < 1e-12 {
            return (t1, [0.0; 3]);
        }
        let s = beta.sin();
        let t = combine(((1.0 - x) * beta).sin() / s, t1, (x * beta).sin() / s, t2);
        let dt_dx = combine(
            -beta * ((1.0 - x) * beta).cos() / s,
            t1,
            beta * (x * beta).cos() / s,
            t2,
        );
        (t, [dt_dx[0] / length, dt_dx[1] / length, dt_dx[2] / length])
    }

    /// The interval holding `md` (the one below a station at a station).
    fn interval(&self, md: f64) -> usize {
        self.md_m.partition_point(|&m| m <= md).saturating_sub(1)
    }
}

/// The string along MD: buoyed weight (N/m) and contact radius (m) of each section, bit first.
struct StringLine {
    /// (top MD, bottom MD, w, r) per section.
    pieces: Vec<(f64, f64, f64, f64)>,
}

impl StringLine {
    fn new(sections: &[Section], bit_md_m: f64, mud_density: f64) -> StringLine {
        let mut bottom = bit_md_m;
        let pieces = sections
            .iter()
            .map(|s| {
                let top = bottom - s.length_m;
                let piece = (
                    top,
                    bottom,
                    s.buoyed_weight_n_per_m(mud_density),
                    s.contact_radius_m(),
                );
                bottom = top;
                piece
            })
            .collect();
        StringLine { pieces }
    }
}

/// One continuous solve from the bit up: (hook tension T(top) in N, surface torque in N·m).
fn integrate(
    scenario: &Scenario,
    path: &ArcPath,
    line: &StringLine,
    bit_tension_n: f64,
    sigma: f64,
    bit_torque_n_m: f64,
    max_step_m: f64,
) -> (f64, f64) {
    let [cased, open] = scenario.field_factors();
    let rotating = scenario.rotating_friction_factor;
    let mut breaks: Vec<f64> = line.pieces.iter().flat_map(|p| [p.0, p.1]).collect();
    let (top, bit) = (line.pieces.last().unwrap().0, line.pieces[0].1);
    breaks.extend(path.md_m.iter().copied().filter(|&m| m > top && m < bit));
    breaks.sort_by(f64::total_cmp);
    breaks.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let (mut tension, mut torque) = (bit_tension_n, bit_torque_n_m);
    for w in breaks.windows(2).rev() {
        let (upper, lower) = (w[0], w[1]);
        let mid = 0.5 * (upper + lower);
        let interval = path.interval(mid);
        let &(_, _, weight, radius) = line
            .pieces
            .iter()
            .find(|p| p.0 <= mid && mid <= p.1)
            .unwrap();
        let mu = if scenario.wellbore.is_cased_at(mid) {
            cased.mu
        } else {
            open.mu
        };
        let mu_r = rotating.unwrap_or(mu);
        // y = (T, M) as functions of the MD s; returns d y / d(−s).
        let rate = |s: f64, t_n: f64| -> (f64, f64) {
            let (t, dt) = path.direction(interval, s);
            let g_perp = combine(1.0, [0.0, 0.0, 1.0], -t[2], t);
            let normal = norm(combine(t_n, dt, weight, g_perp));
            (weight * t[2] + sigma * mu * normal, mu_r * normal * radius)
        };
        let steps = ((lower - upper) / max_step_m).ceil().max(1.0) as usize;
        let h = (lower - upper) / steps as f64;
        for k in 0..steps {
            let s = lower - k as f64 * h;
            let k1 = rate(s, tension);
            let k2 = rate(s - 0.5 * h, tension + 0.5 * h * k1.0);
            let k3 = rate(s - 0.5 * h, tension + 0.5 * h * k2.0);
            let k4 = rate(s - h, tension + h * k3.0);
            tension += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            torque += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
    }
    (tension, torque)
}

/// The five operations of Section 4.1 by the continuous integration.
fn continuous_loads(scenario: &Scenario, max_step_m: f64) -> OperationLoads {
    let path = ArcPath::new(scenario.survey.stations());
    let line = StringLine::new(
        &scenario.sections,
        scenario.operation.bit_md_m,
        scenario.fluid.mud_density_kg_per_m3,
    );
    let op = &scenario.operation;
    let block = op.block_weight_n;
    let run = |bit_t: f64, sigma: f64, bit_m: f64| {
        integrate(scenario, &path, &line, bit_t, sigma, bit_m, max_step_m)
    };
    let off = run(0.0, 0.0, 0.0);
    let on = run(-op.wob_n, 0.0, op.bit_torque_n_m);
    OperationLoads {
        trip_out_n: run(0.0, 1.0, 0.0).0 + block,
        trip_in_n: run(0.0, -1.0, 0.0).0 + block,
        sliding_n: run(-op.wob_n, -1.0, 0.0).0 + block,
        rotating_off_n: off.0 + block,
        rotating_on_n: on.0 + block,
        torque_off_n_m: off.1,
        torque_on_n_m: on.1,
    }
}

/// The seven figures of the operations, in the order of [`rows`].
const NAMES: [&str; 7] = [
    "trip out",
    "trip in",
    "sliding",
    "rotating off bottom",
    "rotating on bottom",
    "torque off bottom",
    "torque on bottom",
];

fn rows(l: &OperationLoads) -> [(&'static str, f64); 7] {
    let values = [
        l.trip_out_n,
        l.trip_in_n,
        l.sliding_n,
        l.rotating_off_n,
        l.rotating_on_n,
        l.torque_off_n_m,
        l.torque_on_n_m,
    ];
    std::array::from_fn(|i| (NAMES[i], values[i]))
}

/// The mesh's hook loads and torques of `scenario` at element length `h` against the
/// continuous answer (whose own step error is checked by halving the step): the relative
/// errors, in the order of [`rows`].
fn errors_against_the_continuous_integration(scenario: &Scenario, h: f64) -> Vec<f64> {
    let mesh = scenario.mesh_with_element_length(h).unwrap();
    let mesh_loads = scenario.operation_loads(
        &mesh,
        &scenario.element_mu(&mesh),
        &scenario.rotating_mu(&mesh),
    );
    let exact = continuous_loads(scenario, 0.02);
    let coarse = continuous_loads(scenario, 0.04);
    rows(&mesh_loads)
        .into_iter()
        .zip(rows(&exact))
        .zip(rows(&coarse))
        .map(|(((what, got), (_, want)), (_, rough))| {
            let error = got / want - 1.0;
            println!(
                "{} at h = {h} m: {what}: mesh {got:.1}, continuous {want:.1} (step 4 cm: {rough:.1}), error {:+.3} %",
                scenario.name,
                100.0 * error
            );
            assert!((rough / want - 1.0).abs() < 1e-6, "{what}: the continuous integration has not converged");
            error
        })
        .collect()
}

/// Volve 15/9-F-5 (3-D, stations inside elements where the hole turns): every hook load and
/// torque at the default 5 m within 0.1 % of the continuous answer (the issue measured the
/// torques 0.89 % and 0.86 % low, pick-up 0.44 %, before the elements were pieced).
#[test]
fn volve_f5_soft_string_matches_the_continuous_integration() {
    let scenario = Scenario::from_path(&common::repo("scenarios/volve-f5.toml")).unwrap();
    for (error, what) in errors_against_the_continuous_integration(&scenario, 5.0)
        .into_iter()
        .zip(NAMES)
    {
        assert!(
            error.abs() < 1e-3,
            "volve-f5: {what} {:+.3} % off the continuous answer",
            100.0 * error
        );
    }
}

/// The planar reference well: the elements over the stations where a hold meets a build
/// (322, 622, 2630, 2880 m) are pieced, because the contact force flips side there; every
/// hook load and torque at 5 m within 0.1 % (before the pieces the torques were 0.127 % and
/// 0.120 % low, the 0.12 %).
#[test]
fn reference_well_soft_string_matches_the_continuous_integration() {
    let scenario = common::well_xx1();
    let pieced = scenario
        .mesh()
        .unwrap()
        .element_arc_pieces
        .iter()
        .filter(|p| !p.is_empty())
        .count();
    assert!((1..=8).contains(&pieced), "{pieced} pieced elements");
    for (error, what) in errors_against_the_continuous_integration(&scenario, 5.0)
        .into_iter()
        .zip(NAMES)
    {
        assert!(
            error.abs() < 1e-3,
            "well-xx1: {what} {:+.3} % off the continuous answer",
            100.0 * error
        );
    }
}

/// Build then turn: 60° → 90° inclination over 100 m in the vertical plane, then a 30° turn
/// in the horizontal plane over the next 100 m, the station between them inside a 5 m element
/// (and inside an element at every h below). Weightless (mud density = steel density), under
/// tension F at the bit while sliding, so the capstan law is exact:
/// `T(top) = F·exp(−μ·(β1 + β2))`, `β1 + β2 = 60°`, and the element spanning the station
/// presses with `Fn = T·(its dogleg pieces' sum)` to first order, not with `T·` the angle
/// between its end tangents (√2·2.5°·… below the sum where the planes are perpendicular).
#[test]
fn two_plane_dogleg_with_a_station_inside_an_element() {
    let station_md = 101.1;
    let survey = Survey::new(vec![
        Station::from_degrees(0.0, 60.0, 0.0),
        Station::from_degrees(station_md, 90.0, 0.0),
        Station::from_degrees(station_md + 100.0, 90.0, 30.0),
    ])
    .unwrap();
    let length = station_md + 100.0;
    let (mu, force) = (0.3, 100e3);
    let closed = force * (-mu * 60f64.to_radians()).exp();
    let mut last_error = f64::NAN;
    for h in [5.0, 2.5, 1.25] {
        let pipe = common::drill_pipe(length, None);
        let mesh = Mesh::build(&[pipe], length, &survey, h, &[2e6], 7850.0).unwrap();
        let state = solve(
            &mesh,
            &vec![mu; mesh.elements()],
            TripMode::Sliding { wob_n: -force },
            None,
        );
        let top = state.node_tension_n[0];
        let error = top / closed - 1.0;
        let e = mesh.node_md_m.partition_point(|&m| m <= station_md) - 1;
        let lower = state.node_tension_n[e + 1];
        let dogleg = |a: f64, b: f64| {
            let (p, q) = (survey.at(a), survey.at(b));
            hotadvisor::survey::dogleg_angle_rad(
                &Station {
                    md_m: a,
                    inclination_rad: p.inclination_rad,
                    azimuth_rad: p.azimuth_rad,
                },
                &Station {
                    md_m: b,
                    inclination_rad: q.inclination_rad,
                    azimuth_rad: q.azimuth_rad,
                },
            )
        };
        let (up, down) = (mesh.node_md_m[e], mesh.node_md_m[e + 1]);
        let pieces = dogleg(up, station_md) + dogleg(station_md, down);
        let ends = dogleg(up, down);
        let ratio = state.element_normal_force_n[e] / (lower * pieces);
        println!(
            "h {h} m: T(top) {top:.1} N, closed form {closed:.1} N, error {:+.4} %; element {e} over the station: Fn / (T·Σβ) = {ratio:.5} (end tangents {:.3}° of {:.3}°)",
            100.0 * error,
            ends.to_degrees(),
            pieces.to_degrees()
        );
        assert!(
            ends < pieces * (1.0 - 1e-3),
            "the element should straddle a change of plane"
        );
        assert!((ratio - 1.0).abs() < 0.01, "h {h}: Fn / (T·Σβ) = {ratio}");
        // First order in h (the explicit element balance), and small at the default length.
        assert!(
            error.abs() < 0.01 * h / 5.0,
            "h {h}: {:+.4} %",
            100.0 * error
        );
        if last_error.is_finite() {
            assert!(
                error.abs() < 0.6 * last_error.abs(),
                "no convergence at h {h}"
            );
        }
        last_error = error;
    }
}
