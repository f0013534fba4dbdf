//! The command line end to end: JSON keys, report files, the HTML report and its SVGs,
//! determinism across thread counts.

mod common;

use common::{
    assert_numbers, fails_with, file_names, hotadvisor, json_run, parse_html, write_file,
    WELL_XX1_TOML,
};
use std::path::Path;

/// A copy of the reference well with a short reduced run and a small optimizer budget.
fn quick_scenario(dir: &Path) -> std::path::PathBuf {
    let text = std::fs::read_to_string(WELL_XX1_TOML).unwrap();
    let text = text
        .replace(
            "bit_stiffness = 5e7\n",
            "bit_stiffness = 5e7\n\n[dynamics.reduced]\nsettle = 1.0\naveraging = 0.5\n",
        )
        .replace(
            "seed = 1\n",
            "seed = 1\nbudget = 12\ntop = 3\n\n[optimize.uncertainty]\nrecommendations = 2\n",
        );
    write_file(dir, "quick.toml", &text)
}

#[test]
fn static_json_has_the_summary_keys_and_nothing_else_on_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_run(dir.path(), &["static", WELL_XX1_TOML]);
    assert_numbers(
        &v,
        &[
            "hook_load_N",
            "pickup_hook_load_N",
            "slackoff_hook_load_N",
            "max_compression_N",
            "nodes",
        ],
        "static JSON",
    );
    assert!((v["max_compression_N"].as_f64().unwrap() - 157.4e3).abs() < 1e3);
    for file in [
        "static.csv",
        "well-path.svg",
        "tension.svg",
        "normal-force.svg",
        "drag-chart.svg",
        "torque.svg",
        "static.json",
    ] {
        assert!(
            dir.path().join("reports/well-xx1").join(file).is_file(),
            "{file}"
        );
    }
}

#[test]
fn simulate_json_has_the_metric_keys_and_is_the_same_for_any_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let run = |threads: &str| {
        json_run(
            dir.path(),
            &[
                "--threads",
                threads,
                "simulate",
                WELL_XX1_TOML,
                "--duration",
                "3",
                "--amplitude",
                "4.5klbf",
                "--placement",
                "1300ft",
            ],
        )
    };
    let (a, b) = (run("1"), run("2"));
    assert_eq!(a, b);
    assert_numbers(
        &a,
        &[
            "drag_reduction",
            "propagation_length_m",
            "propagation_above_m",
            "propagation_below_m",
            "hook_load_static_N",
            "hook_load_mean_N",
            "wob_mean_N",
            "wob_amplitude_N",
            "wob_fluctuation_ratio",
            "dt_s",
            "duration_s",
            "nodes",
            "steps",
        ],
        "simulate JSON",
    );
    assert_eq!(a["scheme"], "dr+dahl");
    assert_eq!(a["stick_slip"], false);
    assert!((a["placement_m"].as_f64().unwrap() - 396.24).abs() < 1e-9);
    assert!((a["amplitude_N"].as_f64().unwrap() - 20017.0).abs() < 1.0);
}

#[test]
fn optimize_writes_a_report_that_parses_and_is_the_same_for_any_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = quick_scenario(dir.path());
    let run = |threads: &str| {
        let mut v = json_run(
            dir.path(),
            &["--threads", threads, "optimize", scenario.to_str().unwrap()],
        );
        v.as_object_mut().unwrap().remove("wall_s");
        v
    };
    let (a, b) = (run("1"), run("2"));
    assert_eq!(a, b, "optimize JSON differs between 1 and 2 threads");
    let recs = a["recommendations"].as_array().unwrap();
    assert!(!recs.is_empty());
    for r in recs {
        assert_numbers(
            r,
            &[
                "amplitude_N",
                "frequency_Hz",
                "placement_m",
                "drag_reduction",
                "propagation_length_m",
                "wob_fluctuation_ratio",
            ],
            "a recommendation",
        );
        assert_eq!(r["feasible"], true);
        assert!(r["resonance_margin"].is_number() || r["resonance_margin"].is_null());
    }
    assert!(a["evaluations"].as_u64().unwrap() > 0);
    // The HTML parses, and every inline SVG parses and carries its data series.
    let html = std::fs::read_to_string(dir.path().join("reports/well-xx1/index.html")).unwrap();
    let doc = parse_html(&html, "index.html");
    let svgs: Vec<_> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "svg")
        .collect();
    assert!(svgs.len() >= 6, "{} charts", svgs.len());
    for svg in svgs {
        let desc = svg
            .descendants()
            .find(|n| n.tag_name().name() == "desc")
            .and_then(|d| d.text())
            .unwrap_or("");
        assert!(
            desc.contains("series") || desc.contains("grid="),
            "a chart without data series: {desc}"
        );
        assert!(svg
            .descendants()
            .any(|n| matches!(n.tag_name().name(), "polyline" | "path" | "rect" | "circle")));
    }
    for needle in [
        "Recommendations",
        "Drag reduction map",
        "Frequency and the string",
        "Optimizer convergence",
        "The best candidate",
    ] {
        assert!(html.contains(needle), "report lacks `{needle}`");
    }
}

#[test]
fn modes_json_lists_frequencies_and_bit_participation() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_run(dir.path(), &["modes", WELL_XX1_TOML, "--band", "0-40"]);
    let modes = v["modes"].as_array().unwrap();
    assert!(modes.len() > 40);
    assert!(modes
        .windows(2)
        .all(|w| w[0]["frequency_Hz"].as_f64() < w[1]["frequency_Hz"].as_f64()));
    assert!(modes
        .iter()
        .all(|m| (0.0..=1.0).contains(&m["bit_participation"].as_f64().unwrap())));
}

#[test]
fn a_time_step_above_the_bound_is_refused_with_exit_1() {
    let dir = tempfile::tempdir().unwrap();
    fails_with(
        dir.path(),
        &[
            "simulate",
            WELL_XX1_TOML,
            "--dt",
            "0.002",
            "--duration",
            "1",
        ],
        &["stability bound"],
    );
}

#[test]
fn an_interrupted_optimize_stops_cleanly_with_complete_files() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = quick_scenario(dir.path());
    let child = std::process::Command::new(assert_cmd::cargo::cargo_bin("hotadvisor"))
        .current_dir(dir.path())
        .args([
            "--threads",
            "1",
            "optimize",
            scenario.to_str().unwrap(),
            "--budget",
            "2000",
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    common::interrupted(child);
    let report = dir.path().join("reports/well-xx1");
    let json = common::read_json(&report.join("optimize.json"));
    assert_eq!(json["interrupted"], true);
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    parse_html(&html, "index.html");
    let names = file_names(&report);
    assert!(!names.iter().any(|n| n.ends_with(".tmp")), "{names:?}");
}

#[test]
fn an_unwritable_report_folder_is_a_clear_error_and_leaves_nothing_behind() {
    let dir = tempfile::tempdir().unwrap();
    write_file(
        dir.path(),
        "not-a-dir",
        "a file where the report folder should be",
    );
    fails_with(
        dir.path(),
        &["static", WELL_XX1_TOML, "--out", "not-a-dir/reports"],
        &["not-a-dir", "--out"],
    );
    assert_eq!(file_names(dir.path()), vec!["not-a-dir".to_string()]);
}

#[test]
fn the_kernel_paths_agree_avx_bit_for_bit_and_baseline_to_round_off() {
    let dir = tempfile::tempdir().unwrap();
    let run = |simd: Option<&str>| {
        let mut cmd = hotadvisor(dir.path());
        if let Some(level) = simd {
            cmd.env("HOTADVISOR_SIMD", level);
        } else {
            cmd.env_remove("HOTADVISOR_SIMD");
        }
        common::json_stdout(cmd.args(["simulate", WELL_XX1_TOML, "--duration", "3", "--json", "-"]))
    };
    // The widest path this processor has (AVX-512 here), AVX2, and the baseline.
    let (widest, avx2, baseline) = (run(None), run(Some("avx2")), run(Some("baseline")));
    assert_eq!(widest, avx2);
    for key in ["drag_reduction", "hook_load_mean_N", "propagation_length_m"] {
        let (a, b) = (avx2[key].as_f64().unwrap(), baseline[key].as_f64().unwrap());
        assert!(
            (a - b).abs() <= 1e-8 * a.abs().max(1.0),
            "{key}: {a} vs {b}"
        );
    }
}
