//! Measured data (issue 5 items 3–5): reading hook-load logs from CSV and LAS 2.0, the
//! friction-factor calibration against synthetic hook-load logs with a known μ, and the
//! validation of each friction scheme against a log.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use hotadvisor::calibrate::{
    fit_friction_factor, predict_hook_load_n, FrictionFactorError, HookLoadOperation,
};
use hotadvisor::dynamics::FrictionScheme;
use hotadvisor::job::{JobContext, Progress, Termination};
use hotadvisor::measured::{parse_measured, read_measured, LogFormat, LogKind, MeasuredError};
use hotadvisor::scenario::Scenario;
use hotadvisor::validate::{validate, ValidateOptions, NOT_RUN};

const KLBF: f64 = 4_448.221_615_260_5;
const FT: f64 = 0.3048;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn fixture(name: &str) -> PathBuf {
    repo("tests/data/measured").join(name)
}

fn well_xx1() -> Scenario {
    Scenario::from_path(&repo("scenarios/well-xx1.toml")).expect("well-xx1 loads")
}

/// The reference well with a 9 5/8 in casing to `shoe_m`.
fn cased_well(shoe_m: f64) -> Scenario {
    let text = std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap();
    let casing = format!(
        "open_hole_diameter = \"171.5 mm\"\n\n[[wellbore.casing]]\nname = \"9 5/8 in\"\nshoe_md = {shoe_m}\nid = \"8.681 in\"\n"
    );
    let text = text.replacen("open_hole_diameter = \"171.5 mm\"\n", &casing, 1);
    Scenario::from_text(&text, &repo("scenarios/cased.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// Bit depths of the synthetic logs (m): 8 depths from 2800 m to the scenario's 3778.1 m.
fn depths() -> Vec<f64> {
    (0..8)
        .map(|i| 2800.0 + (3778.1 - 2800.0) * i as f64 / 7.0)
        .collect()
}

/// Hook loads (N) of the statics at each depth with factors (cased, open hole).
fn synthetic(scenario: &Scenario, op: HookLoadOperation, cased: f64, open: f64) -> Vec<(f64, f64)> {
    depths()
        .into_iter()
        .map(|d| {
            let mesh = scenario.mesh_at_bit_depth(d).expect("mesh at depth");
            (d, predict_hook_load_n(scenario, &mesh, op, cased, open))
        })
        .collect()
}

fn write_csv(dir: &Path, log: &[(f64, f64)]) -> PathBuf {
    let mut text = String::from("md_m,hook_load_kN\n");
    for (d, h) in log {
        text.push_str(&format!("{d:.4},{:.6}\n", h * 1e-3));
    }
    let path = dir.join("synthetic.csv");
    std::fs::write(&path, text).unwrap();
    path
}

fn write_las(dir: &Path, log: &[(f64, f64)]) -> PathBuf {
    let mut text = String::from(
        "~VERSION\n VERS. 2.0 : LAS 2.0\n WRAP. NO : one line\n~WELL\n NULL. -999.25 : null\n~CURVE\n DMEA.FT : depth\n HKLD.KLBF : hook load\n~A\n",
    );
    for (d, h) in log {
        text.push_str(&format!("{:.6} {:.8}\n", d / FT, h / KLBF));
    }
    text.push_str(&format!("{:.6} -999.25\n", 3800.0 / FT));
    let path = dir.join("synthetic.las");
    std::fs::write(&path, text).unwrap();
    path
}

// ---------------------------------------------------------------- readers

#[test]
fn las_fixture_units_nulls_and_lines() {
    let log = read_measured(fixture("slackoff.las")).unwrap();
    assert_eq!(log.format, LogFormat::Las);
    assert_eq!(log.kind(), LogKind::Depth);
    assert_eq!(log.points.len(), 3);
    assert_eq!(log.skipped_rows, 1, "the NULL hook load at 10200 ft");
    let p = log.points[2];
    assert!((p.md_m.unwrap() - 10400.0 * FT).abs() < 1e-9);
    assert!((p.hook_load_n - 107.9 * KLBF).abs() < 1e-6);
    assert_eq!(p.line, 28);
}

#[test]
fn wrapped_las_time_series() {
    let log = read_measured(fixture("wrapped-time.las")).unwrap();
    assert_eq!(log.kind(), LogKind::Time);
    assert_eq!(log.points.len(), 2);
    assert_eq!(log.points[1].time_s, Some(2.0));
    assert_eq!(log.points[1].hook_load_n, 398.5e3);
    assert_eq!(log.points[1].md_m, None, "BDEP is not a depth mnemonic");
}

#[test]
fn csv_fixtures_against_depth_and_time() {
    let log = read_measured(fixture("hookload.csv")).unwrap();
    assert_eq!((log.points.len(), log.skipped_rows), (3, 1));
    assert!((log.points[0].md_m.unwrap() - 9800.0 * FT).abs() < 1e-9);
    assert!((log.points[2].hook_load_n - 107.9 * KLBF).abs() < 1e-6);
    let series = read_measured(fixture("time-series.csv")).unwrap();
    assert_eq!(series.kind(), LogKind::Time);
    assert_eq!(series.points.len(), 4);
}

#[test]
fn same_log_from_csv_and_las() {
    let csv = "md_ft,hook_load_klbf\n10000,110.85\n";
    let las =
        "~V\n VERS. 2.0 :\n~W\n NULL. -999.25 :\n~C\n DEPT.F :\n HKLD.KLBF :\n~A\n10000 110.85\n";
    let a = parse_measured(csv, "a.csv", LogFormat::Csv).unwrap();
    let b = parse_measured(las, "b.las", LogFormat::Las).unwrap();
    assert_eq!(a.points[0].md_m, b.points[0].md_m);
    assert_eq!(a.points[0].hook_load_n, b.points[0].hook_load_n);
}

#[test]
fn bad_files_give_clear_errors() {
    let cases = [
        ("missing-hook-load.csv", "line 1: no hook-load column"),
        (
            "missing-depth.csv",
            "line 1: no depth column (`md_m` or `md_ft`)",
        ),
        (
            "not-a-number.csv",
            "line 3, column `hook_load_kN`: expected a number (kilonewtons), found `4O1`",
        ),
        (
            "short-row.csv",
            "line 3: the row has 1 field but the header (line 1) has 2",
        ),
        ("empty.csv", "the file is empty"),
        (
            "ton-unit.las",
            "line 17, curve `HKLA`: unit `TON` is not accepted for hook load",
        ),
    ];
    for (file, expected) in cases {
        let err = read_measured(fixture(file)).unwrap_err().to_string();
        assert!(err.contains(file), "{file}: {err}");
        assert!(err.contains(expected), "{file}: {err}");
    }
    let err = read_measured(fixture("no-such-file.csv")).unwrap_err();
    assert!(matches!(err, MeasuredError::Io { .. }));
}

// ---------------------------------------------------------------- friction factor

#[test]
fn friction_factor_recovers_mu_of_a_synthetic_log() {
    let scenario = well_xx1();
    let dir = tempfile::tempdir().unwrap();
    for (op, mu) in [
        (HookLoadOperation::SlackOff, 0.27),
        (HookLoadOperation::PickUp, 0.18),
        (HookLoadOperation::Sliding, 0.31),
    ] {
        let truth = synthetic(&scenario, op, mu, mu);
        for path in [write_csv(dir.path(), &truth), write_las(dir.path(), &truth)] {
            let log = read_measured(&path).unwrap();
            let fit = fit_friction_factor(&scenario, &log, op, false).unwrap();
            assert!(
                (fit.friction_factor - mu).abs() < 1e-3,
                "{op:?} {}: {fit:?}",
                path.display()
            );
            assert_eq!(
                (fit.cased, fit.open_hole),
                (fit.friction_factor, fit.friction_factor)
            );
            assert!(
                fit.rmse_n < 1.0 && fit.mre < 1e-5,
                "{op:?}: rmse {} N",
                fit.rmse_n
            );
            assert_eq!(fit.points.len(), 8);
        }
    }
}

#[test]
fn separate_factors_recover_cased_and_open_hole_mu() {
    let scenario = cased_well(2600.0);
    let truth = synthetic(&scenario, HookLoadOperation::PickUp, 0.2, 0.35);
    let dir = tempfile::tempdir().unwrap();
    let log = read_measured(write_csv(dir.path(), &truth)).unwrap();
    let fit = fit_friction_factor(&scenario, &log, HookLoadOperation::PickUp, true).unwrap();
    assert!((fit.cased - 0.2).abs() < 1e-3, "{fit:?}");
    assert!((fit.open_hole - 0.35).abs() < 1e-3, "{fit:?}");
    assert!(
        fit.single_rmse_n > 10.0 * fit.rmse_n.max(1.0),
        "one factor cannot fit both"
    );
    let fragment: toml::Value = toml::from_str(&fit.scenario_fragment()).unwrap();
    let cased = fragment["wellbore"]["friction_factor_cased"]
        .as_float()
        .unwrap();
    assert!((cased - 0.2).abs() < 1e-3);
    assert!(fragment["friction"]["coulomb_mu"].as_float().is_some());
}

#[test]
fn friction_factor_refuses_what_it_cannot_fit() {
    let scenario = well_xx1();
    let dir = tempfile::tempdir().unwrap();
    let log = read_measured(write_csv(
        dir.path(),
        &synthetic(&scenario, HookLoadOperation::SlackOff, 0.25, 0.25),
    ))
    .unwrap();
    let err = fit_friction_factor(&scenario, &log, HookLoadOperation::SlackOff, true).unwrap_err();
    assert!(
        matches!(
            err,
            FrictionFactorError::NotIdentifiable { which: "cased", .. }
        ),
        "{err}"
    );
    let deep = parse_measured(
        "md_m,hook_load_kN\n3000,400\n4700,380\n",
        "deep.csv",
        LogFormat::Csv,
    )
    .unwrap();
    let err = fit_friction_factor(&scenario, &deep, HookLoadOperation::SlackOff, false)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("deep.csv, line 3: cannot place the bit at 4700.0 m MD"),
        "{err}"
    );
    let series = read_measured(fixture("time-series.csv")).unwrap();
    let err =
        fit_friction_factor(&scenario, &series, HookLoadOperation::SlackOff, false).unwrap_err();
    assert!(matches!(err, FrictionFactorError::NoDepth { .. }), "{err}");
    let one = parse_measured(
        "md_m,hook_load_kN\n3000,400\n3000,401\n",
        "one.csv",
        LogFormat::Csv,
    )
    .unwrap();
    let err = fit_friction_factor(&cased_well(2600.0), &one, HookLoadOperation::SlackOff, true)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("need at least 2 distinct measured depths, found 1"),
        "{err}"
    );
}

// ---------------------------------------------------------------- validate

/// A job context that is never stopped and reports to nobody.
fn quiet() -> JobContext<'static> {
    static NEVER: AtomicBool = AtomicBool::new(false);
    JobContext::quiet(&NEVER)
}

/// The reference well, its own static sliding log at the open-hole factor (8 depths), and
/// options comparing 3 of them with coulomb and dr+dahl.
fn sliding_validation() -> (Scenario, hotadvisor::measured::MeasuredLog, ValidateOptions) {
    let scenario = well_xx1();
    let mu = scenario.wellbore.friction_factor_open_hole;
    let truth = synthetic(&scenario, HookLoadOperation::Sliding, mu, mu);
    let dir = tempfile::tempdir().unwrap();
    let log = read_measured(write_csv(dir.path(), &truth)).unwrap();
    let options = ValidateOptions {
        max_points: 3,
        schemes: vec![FrictionScheme::Coulomb, FrictionScheme::DrDahl],
    };
    (scenario, log, options)
}

#[test]
fn a_stopped_validation_runs_nothing_more_and_says_it_was_interrupted() {
    let (scenario, log, options) = sliding_validation();
    // The observer sets the stop flag once the first run is reported (Ctrl-C mid-job).
    let stop = AtomicBool::new(false);
    let reported = std::sync::atomic::AtomicUsize::new(0);
    let stop_after_one = |p: Progress<'_>| {
        assert_eq!((p.stage, p.total), ("validating", 6));
        reported.fetch_add(1, Ordering::SeqCst);
        stop.store(true, Ordering::SeqCst);
    };
    let v = validate(
        &scenario,
        &log,
        &options,
        &JobContext::new(&stop, &stop_after_one),
    )
    .unwrap();
    assert_eq!(v.termination, Termination::Interrupted);
    // At most one run per worker was in flight when the flag was set; the rest never started.
    let ran = reported.load(Ordering::SeqCst);
    assert!((1..6).contains(&ran), "{ran} runs");
    assert!(
        v.schemes
            .iter()
            .any(|s| s.error.as_deref() == Some(NOT_RUN)),
        "{:?}",
        v.schemes
    );
    let whole = validate(&scenario, &log, &options, &quiet()).unwrap();
    assert_eq!(whole.termination, Termination::Completed);
    assert!(whole.schemes.iter().all(|s| s.error.is_none()));
}

#[test]
fn validate_coulomb_reproduces_its_own_static_log() {
    let (scenario, log, options) = sliding_validation();
    let v = validate(&scenario, &log, &options, &quiet()).unwrap();
    assert_eq!(
        (v.kind, v.compared_points, v.measured_points),
        (LogKind::Depth, 3, 8)
    );
    let depths: Vec<f64> = v.schemes[0]
        .points
        .iter()
        .map(|p| p.md_m.unwrap())
        .collect();
    assert!(
        (depths[0] - 2800.0).abs() < 1e-3 && (depths[2] - 3778.1).abs() < 1e-3,
        "{depths:?}"
    );
    let coulomb = &v.schemes[0];
    assert!(
        coulomb.mre.unwrap() < 1e-8 && coulomb.rmse_n.unwrap() < 0.01,
        "{coulomb:?}"
    );
    let dynamic = &v.schemes[1];
    assert_eq!(dynamic.scheme, FrictionScheme::DrDahl);
    assert!(dynamic.error.is_none(), "{:?}", dynamic.error);
    let (mre, rmse) = (dynamic.mre.unwrap(), dynamic.rmse_n.unwrap());
    assert!(
        mre > 0.0 && mre < 0.3 && rmse > 0.0,
        "dr+dahl: mre {mre}, rmse {rmse}"
    );
    let again = validate(&scenario, &log, &options, &quiet()).unwrap();
    assert_eq!(again, v, "deterministic");
}

#[test]
fn validate_time_series_compares_with_the_simulated_mean() {
    let scenario = well_xx1();
    let log = read_measured(fixture("wrapped-time.las")).unwrap();
    let options = ValidateOptions {
        max_points: 1,
        schemes: vec![FrictionScheme::Coulomb, FrictionScheme::Dahl],
    };
    let v = validate(&scenario, &log, &options, &quiet()).unwrap();
    assert_eq!(
        (v.kind, v.compared_points),
        (LogKind::Time, 2),
        "every sample of a series"
    );
    assert_eq!(v.bit_md_m, Some(scenario.operation.bit_md_m));
    for s in &v.schemes {
        assert_eq!(s.points[0].predicted_n, s.points[1].predicted_n);
        assert!(s.predicted_std_n.is_some());
        let expected_mre = s
            .points
            .iter()
            .map(|p| (p.predicted_n - p.measured_n).abs() / p.measured_n)
            .sum::<f64>()
            / 2.0;
        assert!((s.mre.unwrap() - expected_mre).abs() < 1e-12);
    }
}
