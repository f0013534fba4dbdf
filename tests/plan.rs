//! The section plan (MODEL.md Section 13): the slide margin and slide limit against the
//! closed-form soft string of a straight inclined hole, every recommendation's constraints
//! re-simulated at every depth, the JSON keys, determinism over thread counts, and bad input.

mod common;

use common::*;
use hotadvisor::analysis::evaluate;
use hotadvisor::dynamics::RunSpec;
use hotadvisor::job::JobContext;
use hotadvisor::plan::{bit_depths, plan_section, DepthRequest, PlanOptions, SearchMode};
use hotadvisor::scenario::PlanObjective;
use hotadvisor::string::GRAVITY_M_PER_S2;
use std::sync::atomic::AtomicBool;

const OPTIONS: PlanOptions = PlanOptions {
    objective: PlanObjective::Worst,
    budget: 8,
    search_depths: 2,
    recommendations: 2,
    uncertainty: false,
    search: SearchMode::Full,
    start_from: None,
};

/// A straight hole at 80° (μ 0.6 Coulomb), one 127 mm pipe; a heavy block and a small H_min
/// so the slide margin falls with depth and crosses 0 inside the plan.
fn straight_hole() -> String {
    common::straight_hole(
        80.0,
        300.0,
        "",
        r#"[operation]
bit_md = 2000
wob = "20 kN"
rop = "10 m/h"
block_weight = "150 kN"
[hot]
amplitude = "10 kN"
frequency = 15
[friction]
scheme = "coulomb"
coulomb_mu = 0.6
[optimize]
placement = [50, 250]
[plan]
h_min = "10 kN"
"#,
    )
}

#[test]
fn slide_margin_and_limit_follow_the_inclined_plane_closed_form() {
    let scenario = scenario_from(&straight_hole());
    let depths = [800.0, 1400.0, 2000.0];
    let plan = plan_section(
        &scenario,
        &depths,
        &[0.3],
        scenario.plan.h_min_n,
        OPTIONS,
        &JobContext::quiet(&AtomicBool::new(false)),
    )
    .unwrap();
    let w = 29.0 * GRAVITY_M_PER_S2 * (1.0 - 1200.0 / 7850.0);
    let (c, s) = (80f64.to_radians().cos(), 80f64.to_radians().sin());
    let margin = |l: f64| 150e3 + w * l * (c - 0.6 * s) - 20e3 - 10e3;
    for row in &plan.roadmap {
        let l = row.bit_md_m;
        assert!((row.loads.sliding_n - 10e3 - margin(l)).abs() < 1e-6 * w * l);
        assert!((row.loads.trip_out_n - 150e3 - w * l * (c + 0.6 * s)).abs() < 1e-6 * w * l);
        assert!((row.loads.rotating_off_n - 150e3 - w * l * c).abs() < 1e-6 * w * l);
    }
    let exact = (150e3 - 20e3 - 10e3) / (w * (0.6 * s - c));
    let limit = plan
        .slide_limit_md_without_hot
        .expect("the margin crosses 0");
    println!("slide limit {limit:.2} m, closed form {exact:.2} m");
    assert!((limit - exact).abs() < 1e-6 * exact, "{limit} vs {exact}");
    for rec in &plan.recommendations {
        for p in &rec.per_depth {
            let row = plan
                .roadmap
                .iter()
                .find(|r| r.bit_md_m == p.bit_md_m)
                .unwrap();
            assert!((p.slide_margin_without_hot_n - (row.loads.sliding_n - 10e3)).abs() < 1e-6);
        }
    }
}

#[test]
fn every_recommendation_holds_its_constraints_at_every_depth_when_re_simulated() {
    let scenario = well_xx1();
    let three_from_2900 = DepthRequest {
        from_md_m: Some(2900.0),
        depths: Some(3),
        ..Default::default()
    };
    let depths = bit_depths(&scenario, three_from_2900).unwrap();
    assert_eq!(depths, vec![2900.0, 3339.05, 3778.1]);
    let plan = plan_section(
        &scenario,
        &depths,
        &scenario.plan.friction_factors,
        None,
        OPTIONS,
        &JobContext::quiet(&AtomicBool::new(false)),
    )
    .unwrap();
    assert!(!plan.recommendations.is_empty());
    let limit = scenario.optimize.wob_fluctuation_limit;
    for rec in &plan.recommendations {
        let worst = rec
            .per_depth
            .iter()
            .map(|p| p.drag_reduction)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(worst, rec.worst_drag_reduction);
        for p in &rec.per_depth {
            let at = scenario.at_bit_depth(p.bit_md_m).unwrap();
            let run = evaluate(&at, rec.setting, &RunSpec::reduced(&at)).unwrap();
            assert_eq!(
                run.drag_reduction, p.drag_reduction,
                "DR at {} m",
                p.bit_md_m
            );
            assert!(
                run.wob_fluctuation_ratio <= limit,
                "WOB fluctuation at {} m",
                p.bit_md_m
            );
            assert!(p.feasible && p.rejections.is_empty());
            assert!(p.resonance_margin >= scenario.optimize.resonance_margin);
        }
    }
    // The rock-bit equivalent hook load agrees with a force-bit run at TD.
    let (rock, force) = plan.force_bit_check_n.unwrap();
    println!(
        "hook load with the HOT at TD: rock-bit equivalent {rock:.0} N, force bit {force:.0} N"
    );
    assert!((rock / force - 1.0).abs() < 0.02);
}

fn plan_args(threads: &str) -> Vec<String> {
    [
        "--threads",
        threads,
        "plan",
        WELL_XX1_TOML,
        "--from",
        "2900",
        "--depths",
        "3",
        "--budget",
        "8",
        "--no-band",
        "--out",
        "out",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

#[test]
fn plan_json_has_the_keys_and_is_the_same_for_any_thread_count() {
    let mut files = Vec::new();
    for threads in ["1", "2"] {
        let dir = tempfile::tempdir().unwrap();
        succeed(hotadvisor(dir.path()).args(plan_args(threads)));
        files.push(std::fs::read(dir.path().join("out/plan.json")).unwrap());
        assert!(dir.path().join("out/plan.html").exists());
    }
    assert!(
        files[0] == files[1],
        "plan.json differs between 1 and 2 threads"
    );
    let json: serde_json::Value = serde_json::from_slice(&files[0]).unwrap();
    for key in [
        "depths_m",
        "roadmap",
        "slide_limit_md_without_hot",
        "slide_limit_md_with_hot",
        "recommendations",
    ] {
        assert!(json.get(key).is_some(), "plan.json lacks {key}");
    }
    assert_numbers(
        &json["roadmap"][0],
        &[
            "trip_out_N",
            "trip_in_N",
            "sliding_N",
            "rotating_off_N",
            "rotating_on_N",
            "torque_off_Nm",
            "torque_on_Nm",
        ],
        "roadmap row",
    );
    let rec = &json["recommendations"][0];
    assert_numbers(
        rec,
        &[
            "placement_m",
            "frequency_Hz",
            "amplitude_N",
            "worst_drag_reduction",
            "mean_drag_reduction",
        ],
        "recommendation",
    );
    assert_eq!(rec["per_depth"].as_array().unwrap().len(), 3);
}

#[test]
fn bad_plan_input_names_the_flag_or_file_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let s = WELL_XX1_TOML;
    for (args, needle) in [
        (vec!["plan", s, "--from", "0"], "--from"),
        (vec!["plan", s, "--from=-5"], "--from"),
        (vec!["plan", s, "--from", "-5"], "below the surface"),
        (
            vec!["plan", s, "--to", "1e308"],
            "1e308 m is beyond the survey",
        ),
        (vec!["plan", s, "--h-min", "1e30N"], "at most 2e7 N"),
        (vec!["plan", s, "--h-min", "-1kN"], "--h-min"),
        (vec!["plan", s, "--from", "3500", "--to", "3000"], "--from"),
        (vec!["plan", s, "--to", "4600"], "survey"),
        (vec!["plan", s, "--from", "1500"], "does not fit"),
        (
            vec!["plan", s, "--from", "2900", "--depths", "1"],
            "expected 2 to 1000 bit depths",
        ),
        (vec!["plan", s, "--from", "2900", "--step", "0"], "--step"),
        (vec!["plan", s, "--objective", "best"], "--objective"),
        (vec!["plan", s, "--from", "deep"], "--from"),
    ] {
        let stderr = refused(dir.path(), &args, 2);
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
    }
    let text = std::fs::read_to_string(WELL_XX1_TOML)
        .unwrap()
        .replace("depths = 10", "depths = 1");
    let table = write_file(dir.path(), "one-depth.toml", &text);
    fails_with(
        dir.path(),
        &["plan", table.to_str().unwrap()],
        &["plan.depths", "expected 2 to 1000 bit depths"],
    );
    let log = write_file(
        dir.path(),
        "shallow.csv",
        "md_m,hook_load_kN\n100,50\n200,60\n",
    );
    fails_with(
        dir.path(),
        &[
            "plan",
            s,
            "--from",
            "2900",
            "--measured",
            log.to_str().unwrap(),
        ],
        &["shallow.csv", "overlap"],
    );
}

#[test]
fn bench_plan_times_what_plan_runs() {
    let dir = tempfile::tempdir().unwrap();
    let bench = json_run(
        dir.path(),
        &[
            "bench",
            WELL_XX1_TOML,
            "--plan",
            "--repeats",
            "1",
            "--seconds",
            "0.5",
        ],
    );
    // Both searches, each the plan's standard one on the reference well's [plan] table: 10
    // depths, band included; the fast one is what `plan` runs by default.
    let (fast, full) = (&bench["plan"]["fast"], &bench["plan"]["full"]);
    for plan in [fast, full] {
        assert_eq!(plan["depths"], 10, "{bench}");
        assert_eq!(plan["wall_s_each"].as_array().unwrap().len(), 1);
        assert!(plan["wall_s"].as_f64().unwrap() > 0.0);
    }
    assert_eq!(
        (fast["search"].as_str(), full["search"].as_str()),
        (Some("fast"), Some("full"))
    );
    let ratio = full["wall_s"].as_f64().unwrap() / fast["wall_s"].as_f64().unwrap();
    assert_eq!(bench["plan"]["full_over_fast"].as_f64(), Some(ratio));
    assert!(full["runs"].as_u64() > fast["runs"].as_u64(), "{bench}");
    let runs = fast["runs"].as_u64().unwrap();
    let planned = json_run(
        dir.path(),
        &[
            "plan",
            WELL_XX1_TOML,
            "--out",
            dir.path().join("p").to_str().unwrap(),
        ],
    );
    assert_eq!(
        planned["runs"].as_u64(),
        Some(runs),
        "bench runs the plan's search"
    );
}
