//! Ctrl-C (here SIGTERM, the same handler) stops `calibrate friction-factor` and `validate`
//! cleanly: the job checks the stop flag between its units of work (a fit, a run), the
//! command exits with code 130 and says it was interrupted, and no report file, whole or half,
//! is left behind (an interrupted fit or validation is not a result to write).

mod common;

use common::{shared_data_dir, write_file, WELL_XX1_TOML};
use hotadvisor::calibrate::{predict_hook_load_n, HookLoadOperation};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

/// Runs `hotadvisor --threads 1 ARGS` in `dir`, sends SIGTERM after two seconds (the job is
/// well under way: it runs for several seconds on one thread) and checks the clean stop:
/// exit code 130, the message, and nothing in the report folder `report`.
fn stops_cleanly_without_a_report(dir: &Path, args: &[&str], report: &Path) {
    let child = Command::new(assert_cmd::cargo::cargo_bin("hotadvisor"))
        .current_dir(dir)
        .args(["--threads", "1"])
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(2));
    let stderr = common::interrupted(child);
    assert!(stderr.contains("nothing was written"), "{stderr}");
    let left: Vec<String> = std::fs::read_dir(report)
        .map(|entries| {
            entries
                .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
                .collect()
        })
        .unwrap_or_default();
    assert!(
        left.is_empty(),
        "left behind in {}: {left:?}",
        report.display()
    );
}

#[test]
fn an_interrupted_trip_calibration_exits_130_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let f4 = shared_data_dir().join("volve-witsml/f4");
    let parts: Vec<String> = (1..=4)
        .map(|i| {
            f4.join(format!("log-gwdtime-{i}.xml"))
                .display()
                .to_string()
        })
        .collect();
    let scenario = common::repo("scenarios/volve-f4-tubing-on-dp.toml");
    let mut args = vec![
        "calibrate",
        "friction-factor",
        scenario.to_str().unwrap(),
        "--statics",
        "stiff",
        "--bin-width",
        "1",
        "--efficiency",
        "fit",
        "--fit-block-weight",
        "--out",
        "report",
        "--measured",
    ];
    args.extend(parts.iter().map(String::as_str));
    stops_cleanly_without_a_report(dir.path(), &args, &dir.path().join("report"));
}

#[test]
fn an_interrupted_validation_exits_130_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    // 60 depths, each one dynamic run per dynamic scheme: minutes of work on one thread.
    let scenario = common::well_xx1();
    let mut text = String::from("md_m,hook_load_kN\n");
    for i in 0..60 {
        let d = 2900.0 + 14.0 * i as f64;
        let mesh = scenario.mesh_at_bit_depth(d).unwrap();
        let h = predict_hook_load_n(&scenario, &mesh, HookLoadOperation::SlackOff, 0.25, 0.25);
        text.push_str(&format!("{d},{:.6}\n", h * 1e-3));
    }
    let log = write_file(dir.path(), "slackoff.csv", &text);
    let args = [
        "validate",
        WELL_XX1_TOML,
        "--measured",
        log.to_str().unwrap(),
        "--max-points",
        "60",
        "--out",
        "report",
    ];
    stops_cleanly_without_a_report(dir.path(), &args, &dir.path().join("report"));
}
