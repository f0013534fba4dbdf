//! Several HOTs in one string (MODEL.md Section 15): superposition with no friction and the
//! force bit, two sources in antiphase on one node, two half sources on one element, the
//! phase set and the objective, the jobs' outputs (per-phase results, the diagnostic, what
//! the extra tool buys), thread-count identity and the refusals of bad input.

mod common;

use common::*;
use hotadvisor::dynamics::*;
use hotadvisor::scenario::Scenario;
use std::f64::consts::PI;

/// The reference well with a second HOT 400 m above the first (tools at 206.3 and 610.3 m).
fn two_tool_text() -> String {
    let text = std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap();
    let dp = "[[string]]\nname = \"DP\"\nkind = \"dp\"\nlength = 1620.0\n";
    assert!(text.contains(dp));
    let text = text.replace(
        dp,
        "[[string]]\nname = \"DP\"\nkind = \"dp\"\nlength = 400.0\nod = \"101.6 mm\"\nid = \"84.8 mm\"\nlinear_mass = 23.4\n\n[[string]]\nname = \"HOT 2\"\nkind = \"hot\"\nlength = 4.0\nod = \"120.7 mm\"\nid = \"50.8 mm\"\nlinear_mass = 70\n\n[[string]]\nname = \"DP above\"\nkind = \"dp\"\nlength = 1216.0\n",
    );
    text.replace(
        "placement = 206.3      # distance from the bit to the tool's lower end (m)",
        "placement = [206.3, 610.3]",
    )
}

fn two_tools() -> Scenario {
    scenario_from(&two_tool_text())
}

/// A short run of `spec` with tool 1 at `a1`, tool 2 at `a2` and phase `phase` (rad).
fn drive(base: &RunSpec, a1: f64, a2: f64, phase: f64) -> RunSpec {
    let extra = [Source {
        tool: 1,
        amplitude_n: a2,
        relative_phase_rad: phase,
        frequency_ratio: 1.0,
    }];
    RunSpec {
        amplitude_n: a1,
        extra_sources: ExtraSources::new(&extra).unwrap(),
        ..*base
    }
}

fn final_state(model: &DynamicModel, spec: &RunSpec, stepper: Stepper) -> (Vec<f64>, Vec<f64>) {
    let raw = run(model, spec, stepper).expect("run");
    (raw.final_displacement_m, raw.final_velocity_m_per_s)
}

fn largest(v: impl Iterator<Item = f64>) -> f64 {
    v.map(f64::abs).fold(0.0, f64::max)
}

#[test]
fn the_scenario_places_each_tool_as_its_own_element() {
    let s = two_tools();
    assert_eq!(s.hot.tool_count(), 2);
    assert_eq!(s.hot.placements_m(), vec![206.3, 610.3]);
    let mesh = s.mesh().unwrap();
    let at = mesh.hot_placements_m();
    assert_eq!(mesh.hot_elements.len(), 2);
    assert!(
        (at[0] - 206.3).abs() < 1e-6 && (at[1] - 610.3).abs() < 1e-6,
        "{at:?}"
    );
    for &e in &mesh.hot_elements {
        assert!((mesh.element_stiffness_n_per_m[e] - 2e6).abs() < 1e-6);
    }
}

/// (a) With μ = 0, light damping and the force bit the string is linear (affine in the
/// forces): R12 = R1 + R2 − R0 on displacements and velocities, at any phase.
#[test]
fn superposition_without_friction_at_any_phase() {
    let s = two_tools();
    let mut model = model_of(&s);
    for f in [
        &mut model.node_sliding_friction_n,
        &mut model.node_normal_force_n,
        &mut model.node_dr_normal_force_n,
    ] {
        f.iter_mut().for_each(|x| *x = 0.0);
    }
    let mut base = RunSpec::full(&s);
    base.friction.scheme = FrictionScheme::Coulomb;
    base.bit = BitMode::Force;
    base.duration_s = 0.6;
    base.averaging_s = 0.2;
    base.record_series = false;
    let fa = 20e3;
    for (stepper, phase) in [
        (Stepper::Fast, 0.0),
        (Stepper::Fast, 0.5 * PI),
        (Stepper::Fast, 2.1),
        (Stepper::Reference, PI),
    ] {
        let r0 = final_state(&model, &drive(&base, 0.0, 0.0, phase), stepper);
        let r1 = final_state(&model, &drive(&base, fa, 0.0, phase), stepper);
        let r2 = final_state(&model, &drive(&base, 0.0, fa, phase), stepper);
        let r12 = final_state(&model, &drive(&base, fa, fa, phase), stepper);
        for (what, pick) in [("u", 0usize), ("v", 1)] {
            let get = |r: &(Vec<f64>, Vec<f64>)| if pick == 0 { r.0.clone() } else { r.1.clone() };
            let (a0, a1, a2, a12) = (get(&r0), get(&r1), get(&r2), get(&r12));
            let scale = largest(a1.iter().zip(&a0).map(|(x, y)| x - y))
                .max(largest(a2.iter().zip(&a0).map(|(x, y)| x - y)));
            assert!(scale > 0.0, "the tools move the string");
            let error = largest((0..a0.len()).map(|j| a12[j] - (a1[j] + a2[j] - a0[j])));
            assert!(
                error <= 1e-9 * scale,
                "{what} at phase {phase:.2} ({stepper:?}): |R12 − (R1 + R2 − R0)| = {error:.3e} against {scale:.3e}"
            );
        }
    }
}

/// (b) Two equal sources in antiphase on one node leave the string in equilibrium.
#[test]
fn two_equal_sources_in_antiphase_on_one_node_leave_the_string_at_rest() {
    let model = uniform_bar(500.0, 50, 0.0);
    let mut spec = RunSpec::full(&well_xx1());
    spec.friction.scheme = FrictionScheme::Coulomb;
    spec.bit = BitMode::Force;
    spec.duration_s = 1.0;
    spec.averaging_s = 0.5;
    spec.record_series = false;
    let on_tool_1 = |phase: f64| {
        ExtraSources::new(&[Source {
            tool: 0,
            amplitude_n: 20e3,
            relative_phase_rad: phase,
            frequency_ratio: 1.0,
        }])
        .unwrap()
    };
    let antiphase = RunSpec {
        amplitude_n: 20e3,
        extra_sources: on_tool_1(PI),
        ..spec
    };
    let alone = RunSpec {
        amplitude_n: 20e3,
        ..spec
    };
    let (u, v) = final_state(&model, &antiphase, Stepper::Fast);
    let (u1, _) = final_state(&model, &alone, Stepper::Fast);
    let moved = largest(u1.iter().copied());
    assert!(moved > 1e-6, "one source moves the bar ({moved:.3e} m)");
    assert!(
        largest(u.iter().copied()) < 1e-9 * moved.max(1.0),
        "u = {:.3e}",
        largest(u.iter().copied())
    );
    assert!(
        largest(v.iter().copied()) < 1e-9,
        "v = {:.3e}",
        largest(v.iter().copied())
    );
}

/// (c) Two sources of Fa/2 in phase on one element equal one source of Fa, with the full
/// friction scheme.
#[test]
fn two_half_sources_in_phase_on_one_element_equal_one_source() {
    let s = well_xx1();
    let model = model_of(&s);
    let mut spec = RunSpec::full(&s);
    spec.duration_s = 2.0;
    spec.averaging_s = 1.0;
    spec.record_series = false;
    let whole = RunSpec {
        amplitude_n: 20e3,
        ..spec
    };
    let halves = RunSpec {
        amplitude_n: 10e3,
        extra_sources: ExtraSources::new(&[Source {
            tool: 0,
            amplitude_n: 10e3,
            relative_phase_rad: 0.0,
            frequency_ratio: 1.0,
        }])
        .unwrap(),
        ..spec
    };
    let a = run(&model, &whole, Stepper::Fast).unwrap();
    let b = run(&model, &halves, Stepper::Fast).unwrap();
    let scale = largest(
        a.final_velocity_m_per_s
            .iter()
            .map(|v| v - model.sliding_velocity_m_per_s),
    );
    let error = largest(
        a.final_velocity_m_per_s
            .iter()
            .zip(&b.final_velocity_m_per_s)
            .map(|(x, y)| x - y),
    );
    assert!(
        error <= 1e-6 * scale,
        "velocity difference {error:.3e} against {scale:.3e}"
    );
    let du = largest(
        a.final_displacement_m
            .iter()
            .zip(&b.final_displacement_m)
            .map(|(x, y)| x - y),
    );
    assert!(du < 1e-9, "displacement difference {du:.3e} m");
}

/// A source on a tool the string does not have is refused.
#[test]
fn a_source_on_a_missing_tool_is_refused() {
    let s = well_xx1();
    let model = model_of(&s);
    let spec = drive(&RunSpec::reduced(&s), 20e3, 20e3, 0.0);
    assert!(matches!(
        run(&model, &spec, Stepper::Fast),
        Err(DynamicsError::NoSuchTool { tool: 2, tools: 1 })
    ));
}

fn optimize_json(dir: &std::path::Path, extra: &[&str], threads: &str) -> serde_json::Value {
    let mut args = vec![
        "optimize",
        WELL_XX1_TOML,
        "--tools",
        "2",
        "--budget",
        "8",
        "--no-extras",
        "--json",
        "-",
    ];
    args.extend_from_slice(extra);
    json_stdout(
        hotadvisor(dir)
            .args(&args)
            .env("RAYON_NUM_THREADS", threads),
    )
}

/// The job: per-phase results, the objective, what the extra tool buys, the diagnostic and
/// what is left out; the same output for one thread or two.
#[test]
fn optimize_with_two_tools_reports_every_phase_and_the_single_tool() {
    let dir = tempfile::tempdir().unwrap();
    let mut one = optimize_json(dir.path(), &[], "1");
    let mut two = optimize_json(dir.path(), &[], "2");
    let rec = &one["recommendations"][0];
    let placements = rec["placements_m"].as_array().expect("placements_m");
    assert_eq!(placements.len(), 2);
    let (d1, d2) = (
        placements[0].as_f64().unwrap(),
        placements[1].as_f64().unwrap(),
    );
    assert!(d2 - d1 >= 30.0 - 1e-9, "spacing {d1} {d2}");
    assert_eq!(rec["objective"], "mean");
    let phases = rec["phases"].as_array().unwrap();
    assert_eq!(phases.len(), 4);
    let dr: Vec<f64> = phases
        .iter()
        .map(|p| p["drag_reduction"].as_f64().unwrap())
        .collect();
    let mean = dr.iter().sum::<f64>() / 4.0;
    assert!((rec["drag_reduction"].as_f64().unwrap() - mean).abs() < 1e-12);
    for (p, want) in phases.iter().zip([0.0, 0.5 * PI, PI, 1.5 * PI]) {
        assert!((p["relative_phase_rad"].as_f64().unwrap() - want).abs() < 1e-12);
        assert!(p["wob_fluctuation"].as_f64().unwrap() <= 0.15);
        assert_eq!(p["zones"].as_array().unwrap().len(), 2);
    }
    let vs = &rec["versus_single"];
    assert_numbers(
        vs,
        &[
            "placement_m",
            "drag_reduction_single",
            "drag_reduction",
            "extra_pressure_drop_Pa",
        ],
        "versus_single",
    );
    assert!(vs["extra_pressure_drop_Pa"].as_f64().unwrap() > 1e6);
    let several = &one["several_tools"];
    assert!(several["left_out"]
        .as_str()
        .unwrap()
        .contains("pressure pulses"));
    let diag = &several["diagnostic"];
    assert_eq!(diag["frequency_ratio"], 1.02);
    assert!((diag["drag_reduction_phase_mean"].as_f64().unwrap() - mean).abs() < 1e-12);
    assert!(diag["drag_reduction"].as_f64().unwrap().is_finite());
    for v in [&mut one, &mut two] {
        v.as_object_mut().unwrap().remove("wall_s");
        v.as_object_mut().unwrap().remove("provenance");
    }
    assert_eq!(one, two, "one thread and two give the same output");
    let worst = optimize_json(dir.path(), &["--phase", "worst"], "2");
    let rec = &worst["recommendations"][0];
    assert_eq!(rec["objective"], "worst");
    let least = rec["phases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["drag_reduction"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(rec["drag_reduction"].as_f64().unwrap(), least);
}

/// Item 7: each refusal names the file, line and key or the flag, exits 2 and writes nothing.
#[test]
fn bad_several_tool_inputs_are_refused_with_their_key() {
    let dir = tempfile::tempdir().unwrap();
    let text = two_tool_text();
    let case = |name: &str, text: String, args: &[&str], needles: &[&str]| {
        let path = write_file(dir.path(), name, &text);
        let out = dir.path().join(format!("out-{name}"));
        let mut all = vec![
            "optimize",
            path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--budget",
            "8",
        ];
        all.extend_from_slice(args);
        let message = refused(dir.path(), &all, 2);
        for n in needles {
            assert!(message.contains(n), "{name}: `{n}` not in: {message}");
        }
        assert!(!out.exists(), "{name}: nothing is written");
    };
    let four = {
        let hot = "[[string]]\nname = \"HOT 2\"\nkind = \"hot\"\nlength = 4.0\nod = \"120.7 mm\"\nid = \"50.8 mm\"\nlinear_mass = 70\n";
        text.replace(
            hot,
            &format!(
                "{hot}\n{}\n{}",
                hot.replace("HOT 2", "HOT 3"),
                hot.replace("HOT 2", "HOT 4")
            ),
        )
        .replace("placement = [206.3, 610.3]", "")
    };
    let refusals: [(&str, String, &[&str]); 5] = [
        (
            "four.toml",
            four,
            &["four.toml:", "string", "one to 3", "found 4"],
        ),
        (
            "overlap.toml",
            text.replace("[206.3, 610.3]", "[206.3, 208.3]"),
            &["overlap.toml:", "hot.placement", "overlaps"],
        ),
        (
            "close.toml",
            text.replace("[206.3, 610.3]", "[206.3, 226.3]"),
            &[
                "close.toml:",
                "hot.placement",
                "20.0 m apart",
                "least spacing of 30.0 m",
            ],
        ),
        (
            "freq.toml",
            text.replace("\nfrequency = 16\n", "\nfrequency = [16, 17]\n"),
            &["freq.toml:", "hot.frequency", "different frequencies"],
        ),
        (
            "count.toml",
            text.replace("[206.3, 610.3]", "[206.3, 610.3, 900]"),
            &["count.toml:", "hot.placement", "3 values for 2 HOT"],
        ),
    ];
    for (name, text, needles) in refusals {
        case(name, text, &[], needles);
    }
    let base = std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap();
    case(
        "tools4.toml",
        base.clone(),
        &["--tools", "4"],
        &["--tools", "at most 3"],
    );
    case(
        "box.toml",
        base.replace("placement = [100, 800]", "placement = [100, 150]"),
        &["--tools", "3"],
        &["--tools", "60.0 m", "optimize.placement", "100.0–150.0 m"],
    );
}

/// `plan --tools 2`: placements, the phases at TD, and against the best single tool at the
/// same flow with slide limits and margins at TD; `compare --tools 2 --at` keeps every tool.
#[test]
fn plan_and_compare_with_two_tools() {
    let dir = tempfile::tempdir().unwrap();
    let plan = json_stdout(hotadvisor(dir.path()).args([
        "plan",
        WELL_XX1_TOML,
        "--tools",
        "2",
        "--depths",
        "2",
        "--budget",
        "8",
        "--no-band",
        "--json",
        "-",
    ]));
    let rec = &plan["recommendations"][0];
    assert_eq!(rec["placements_m"].as_array().unwrap().len(), 2);
    assert_eq!(rec["phases"].as_array().unwrap().len(), 4);
    let vs = &rec["versus_single"];
    assert_numbers(
        vs,
        &[
            "placement_m",
            "drag_reduction_single",
            "drag_reduction",
            "slide_margin_at_td_single_N",
            "slide_margin_at_td_N",
            "extra_pressure_drop_Pa",
        ],
        "plan versus_single",
    );
    for key in ["slide_limit_md_single", "slide_limit_md"] {
        assert!(vs.get(key).is_some(), "{key} present (null = beyond TD)");
    }
    assert!(plan["several_tools"]["left_out"]
        .as_str()
        .unwrap()
        .contains("pressure pulses"));
    let compare = json_stdout(hotadvisor(dir.path()).args([
        "compare",
        WELL_XX1_TOML,
        &repo("scenarios/well-xx1-bhas.toml").display().to_string(),
        "--tools",
        "2",
        "--at",
        "amplitude=20kN,frequency=16,placement=200",
        "--json",
        "-",
    ]));
    assert!(compare["left_out"]
        .as_str()
        .unwrap()
        .contains("pressure pulses"));
    for case in compare["cases"].as_array().unwrap() {
        let d = case["placements_m"].as_array().expect("placements_m");
        assert_eq!(d[0].as_f64(), Some(200.0));
        assert!(
            case["drag_reduction"].as_f64().unwrap().is_finite(),
            "{case}"
        );
    }
}

/// `simulate` on a scenario with two tools runs both (relative phase 0): each tool's zone in
/// the JSON, and tool 2's force changes the run.
#[test]
fn simulate_runs_every_tool_of_the_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_file(dir.path(), "two.toml", &two_tool_text());
    let args = |amplitude: &str| {
        json_stdout(hotadvisor(dir.path()).args([
            "simulate",
            path.to_str().unwrap(),
            "--duration",
            "3",
            "--amplitude",
            amplitude,
            "--json",
            "-",
        ]))
    };
    let both = args("20kN");
    let d: Vec<f64> = both["placements_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(
        (d[0] - 206.3).abs() < 1e-6 && (d[1] - 610.3).abs() < 1e-6,
        "{d:?}"
    );
    assert_eq!(both["tool_zones"].as_array().unwrap().len(), 2);
    assert_eq!(both["relative_phase_rad"], 0.0);
    // No force on either tool: the no-HOT drag is the drag.
    let none = args("0kN");
    assert!(none["drag_reduction"].as_f64().unwrap().abs() < 1e-9);
    assert!(both["drag_reduction"].as_f64().unwrap() > 0.05);
}
