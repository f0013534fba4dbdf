//! End to end: `hotadvisor calibrate dr|empirical|dahl|friction-factor` and `hotadvisor
//! validate`, run in a temporary folder so the reports land there.

mod common;

use common::{failure, hotadvisor, json_stdout};

use std::path::{Path, PathBuf};

use hotadvisor::calibrate::{predict_hook_load_n, HookLoadOperation};
use hotadvisor::scenario::Scenario;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Shared lab data: beside the repository (`/work/main`), else `/work/shared/data/`.
fn lab_file(file: &str) -> PathBuf {
    let beside = repo("../shared/data").join(file);
    if beside.exists() {
        beside
    } else {
        PathBuf::from("/work/shared/data").join(file)
    }
}

/// Runs with `--json -` and returns the parsed JSON on stdout.
fn json_of(dir: &Path, args: &[&str]) -> serde_json::Value {
    json_stdout(hotadvisor(dir).args(args).args(["--json", "-"]))
}

fn assert_svg(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

fn float(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("key `{key}` missing in {v}"))
}

#[test]
fn calibrate_dr_beats_the_paper_parameters() {
    let dir = tempfile::tempdir().unwrap();
    let data = lab_file("lab-sliding-friction.csv");
    let v = json_of(dir.path(), &["calibrate", "dr", data.to_str().unwrap()]);
    for key in [
        "mu_star",
        "a",
        "b",
        "c",
        "v_star_mm_s",
        "eps_mm_s",
        "r_squared",
    ] {
        float(&v, key);
    }
    let (rmse, paper) = (float(&v, "rmse"), float(&v, "paper_rmse"));
    assert!((paper - 0.0115).abs() < 1e-3, "paper RMSE {paper}");
    assert!(rmse <= paper, "fit RMSE {rmse} > paper {paper}");
    let report = dir.path().join("reports/lab-sliding-friction");
    assert_svg(&report.join("calibrate-dr.svg"));
    let fragment: toml::Value =
        toml::from_str(&std::fs::read_to_string(report.join("calibrate-dr.toml")).unwrap())
            .unwrap();
    assert!(
        (fragment["friction"]["dr"]["mu_star"].as_float().unwrap() - float(&v, "mu_star")).abs()
            < 1e-5
    );
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(report.join("calibrate-dr.json")).unwrap())
            .unwrap();
    assert_eq!(saved, v);
}

#[test]
fn calibrate_empirical_and_dahl() {
    let dir = tempfile::tempdir().unwrap();
    let data = lab_file("lab-vibration-friction.csv");
    let v = json_of(
        dir.path(),
        &["calibrate", "empirical", data.to_str().unwrap()],
    );
    assert!(
        (float(&v, "k") - 0.083).abs() < 1e-3 && (float(&v, "c") + 0.062).abs() < 1e-3,
        "{v}"
    );
    assert!((float(&v["readings"][1], "k") - 0.110).abs() < 1e-3, "{v}");
    float(&v, "rmse");
    let d = json_of(
        dir.path(),
        &[
            "calibrate",
            "dahl",
            data.to_str().unwrap(),
            "--fit-mu0",
            "--steps-per-cycle",
            "200",
        ],
    );
    assert!(
        float(&d, "delta0_mm") > 0.0 && float(&d, "mu0") > 0.0 && float(&d, "rmse") > 0.0,
        "{d}"
    );
    let report = dir.path().join("reports/lab-vibration-friction");
    for f in ["calibrate-empirical.svg", "calibrate-dahl.svg"] {
        assert_svg(&report.join(f));
    }
    assert!(report.join("calibrate-dahl.toml").exists());
}

#[test]
fn bad_lab_data_fails_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let fixture = |f: &str| repo("tests/data/calibrate").join(f).display().to_string();
    let err = failure(
        dir.path(),
        &["calibrate", "dr", &fixture("sliding-too-few.csv")],
    );
    assert!(
        err.contains("sliding-too-few.csv") && err.contains("too few points"),
        "{err}"
    );
    let err = failure(
        dir.path(),
        &["calibrate", "dr", &fixture("sliding-negative-velocity.csv")],
    );
    assert!(
        err.contains("sliding-negative-velocity.csv, line") && err.contains("velocity_mm_s"),
        "{err}"
    );
    let err = failure(
        dir.path(),
        &[
            "calibrate",
            "empirical",
            &fixture("sliding-missing-column.csv"),
        ],
    );
    assert!(err.contains("no column"), "{err}");
}

/// A synthetic slack-off log of the reference well with factor `mu`, as CSV in `dir`.
fn synthetic_log(dir: &Path, mu: f64) -> PathBuf {
    let scenario = Scenario::from_path(&repo("scenarios/well-xx1.toml")).unwrap();
    let mut text = String::from("md_m,hook_load_kN\n");
    for i in 0..6 {
        let d = 3000.0 + 150.0 * i as f64;
        let mesh = scenario.mesh_at_bit_depth(d).unwrap();
        let h = predict_hook_load_n(&scenario, &mesh, HookLoadOperation::SlackOff, mu, mu);
        text.push_str(&format!("{d},{:.6}\n", h * 1e-3));
    }
    let path = dir.join("slackoff.csv");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn calibrate_friction_factor_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let log = synthetic_log(dir.path(), 0.23);
    let scenario = repo("scenarios/well-xx1.toml");
    let args = [
        "calibrate",
        "friction-factor",
        scenario.to_str().unwrap(),
        "--measured",
        log.to_str().unwrap(),
        "--operation",
        "slackoff",
    ];
    let v = json_of(dir.path(), &args);
    assert!((float(&v, "friction_factor") - 0.23).abs() < 1e-3, "{v}");
    assert!(float(&v, "rmse") < 1.0 && float(&v, "rmse_N") < 1.0, "{v}");
    let report = dir.path().join("reports/well-xx1");
    assert_svg(&report.join("calibrate-friction-factor.svg"));
    let fragment: toml::Value = toml::from_str(
        &std::fs::read_to_string(report.join("calibrate-friction-factor.toml")).unwrap(),
    )
    .unwrap();
    assert!(
        (fragment["wellbore"]["friction_factor_open_hole"]
            .as_float()
            .unwrap()
            - 0.23)
            .abs()
            < 1e-3
    );
}

#[test]
fn friction_factor_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = repo("scenarios/well-xx1.toml").display().to_string();
    let missing = repo("tests/data/measured/missing-hook-load.csv")
        .display()
        .to_string();
    let err = failure(
        dir.path(),
        &[
            "calibrate",
            "friction-factor",
            &scenario,
            "--measured",
            &missing,
            "--operation",
            "pickup",
        ],
    );
    assert!(
        err.contains("missing-hook-load.csv, line 1: no hook-load column"),
        "{err}"
    );
    let out = hotadvisor(dir.path())
        .args([
            "calibrate",
            "friction-factor",
            &scenario,
            "--measured",
            &missing,
            "--operation",
            "tripping",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "usage error");
    let log = synthetic_log(dir.path(), 0.25);
    let err = failure(
        dir.path(),
        &[
            "calibrate",
            "friction-factor",
            &scenario,
            "--measured",
            log.to_str().unwrap(),
            "--operation",
            "slackoff",
            "--separate",
        ],
    );
    assert!(
        err.contains("cased friction factor cannot be fitted"),
        "{err}"
    );
}

#[test]
fn validate_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let log = synthetic_log(dir.path(), 0.25);
    let scenario = repo("scenarios/well-xx1.toml");
    let v = json_of(
        dir.path(),
        &[
            "validate",
            scenario.to_str().unwrap(),
            "--measured",
            log.to_str().unwrap(),
            "--max-points",
            "2",
            "--schemes",
            "coulomb,dr+dahl",
        ],
    );
    assert_eq!(v["compared_points"], 2);
    for scheme in ["coulomb", "dr+dahl"] {
        let s = &v["schemes"][scheme];
        assert!(
            float(s, "mre") >= 0.0 && float(s, "rmse_N") >= 0.0,
            "{scheme}: {s}"
        );
    }
    assert_svg(&dir.path().join("reports/well-xx1/validate.svg"));
    let fresh = tempfile::tempdir().unwrap();
    let err = failure(
        fresh.path(),
        &[
            "validate",
            scenario.to_str().unwrap(),
            "--measured",
            log.to_str().unwrap(),
            "--schemes",
            "coulomb,bogus",
        ],
    );
    assert!(err.contains("unknown friction scheme `bogus`"), "{err}");
}
