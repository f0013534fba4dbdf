//! End to end: `hotadvisor calibrate dr|empirical|dahl|friction-factor` and `hotadvisor
//! validate`, run in a temporary folder so the reports land there.

mod common;

use common::{fails_with, json_run, repo, shared_data_dir, write_file, WELL_XX1_TOML};

use std::path::Path;

use hotadvisor::calibrate::{predict_hook_load_n, HookLoadOperation};

fn assert_svg(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

fn float(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("key `{key}` missing in {v}"))
}

/// The number at `table.key` of the TOML fragment at `path`.
fn fragment_value(path: &Path, table: &[&str], key: &str) -> f64 {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let fragment: toml::Value = toml::from_str(&text).unwrap();
    let value = table.iter().fold(&fragment, |v, name| &v[name]);
    value[key]
        .as_float()
        .unwrap_or_else(|| panic!("{}: no number {key}", path.display()))
}

#[test]
fn calibrate_dr_beats_the_paper_parameters() {
    let dir = tempfile::tempdir().unwrap();
    let data = shared_data_dir().join("lab-sliding-friction.csv");
    let v = json_run(dir.path(), &["calibrate", "dr", data.to_str().unwrap()]);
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
    let mu_star = fragment_value(
        &report.join("calibrate-dr.toml"),
        &["friction", "dr"],
        "mu_star",
    );
    assert!((mu_star - float(&v, "mu_star")).abs() < 1e-5);
    assert_eq!(common::read_json(&report.join("calibrate-dr.json")), v);
}

#[test]
fn calibrate_empirical_and_dahl() {
    let dir = tempfile::tempdir().unwrap();
    let data = shared_data_dir().join("lab-vibration-friction.csv");
    let data = data.to_str().unwrap();
    let v = json_run(dir.path(), &["calibrate", "empirical", data]);
    assert!(
        (float(&v, "k") - 0.083).abs() < 1e-3 && (float(&v, "c") + 0.062).abs() < 1e-3,
        "{v}"
    );
    assert!((float(&v["readings"][1], "k") - 0.110).abs() < 1e-3, "{v}");
    float(&v, "rmse");
    let d = json_run(
        dir.path(),
        &[
            "calibrate",
            "dahl",
            data,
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
    for (fit, file, needles) in [
        (
            "dr",
            "sliding-too-few.csv",
            &["sliding-too-few.csv", "too few points"][..],
        ),
        (
            "dr",
            "sliding-negative-velocity.csv",
            &["sliding-negative-velocity.csv, line", "velocity_mm_s"],
        ),
        ("empirical", "sliding-missing-column.csv", &["no column"]),
    ] {
        fails_with(dir.path(), &["calibrate", fit, &fixture(file)], needles);
    }
}

/// A synthetic slack-off log of the reference well with factor `mu`, as CSV in `dir`: its
/// path, as a command-line argument.
fn synthetic_log(dir: &Path, mu: f64) -> String {
    let scenario = common::well_xx1();
    let mut text = String::from("md_m,hook_load_kN\n");
    for i in 0..6 {
        let d = 3000.0 + 150.0 * i as f64;
        let mesh = scenario.mesh_at_bit_depth(d).unwrap();
        let h = predict_hook_load_n(&scenario, &mesh, HookLoadOperation::SlackOff, mu, mu);
        text.push_str(&format!("{d},{:.6}\n", h * 1e-3));
    }
    write_file(dir, "slackoff.csv", &text).display().to_string()
}

/// `calibrate friction-factor` of well-xx1 on the slack-off log `log`.
fn slack_off_fit_args(log: &str) -> [&str; 7] {
    [
        "calibrate",
        "friction-factor",
        WELL_XX1_TOML,
        "--measured",
        log,
        "--operation",
        "slackoff",
    ]
}

#[test]
fn calibrate_friction_factor_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let log = synthetic_log(dir.path(), 0.23);
    let args = slack_off_fit_args(&log);
    let v = json_run(dir.path(), &args);
    assert!((float(&v, "friction_factor") - 0.23).abs() < 1e-3, "{v}");
    assert!(float(&v, "rmse") < 1.0 && float(&v, "rmse_N") < 1.0, "{v}");
    let report = dir.path().join("reports/well-xx1");
    assert_svg(&report.join("calibrate-friction-factor.svg"));
    let open_hole = fragment_value(
        &report.join("calibrate-friction-factor.toml"),
        &["wellbore"],
        "friction_factor_open_hole",
    );
    assert!((open_hole - 0.23).abs() < 1e-3);
    // Each factor's interval, in the JSON and as the fragment's `[optimize.unknowns]` entry
    // (one factor: the cased and the open-hole entry alike).
    let intervals = v["intervals"].as_array().expect("intervals");
    assert_eq!(intervals.len(), 2, "{v}");
    for i in intervals {
        assert_eq!(i["soundness"]["sound"], true, "{i}");
        let (low, high) = (float(i, "low"), float(i, "high"));
        assert!(
            low <= 0.23 + 1e-3 && 0.23 - 1e-3 <= high && high - low < 0.01,
            "{i}"
        );
    }
    let path = report.join("calibrate-friction-factor.toml");
    let high = fragment_value(
        &path,
        &["optimize", "unknowns", "friction_factor_open_hole"],
        "high",
    );
    assert!((high - float(&intervals[1], "high")).abs() < 1e-4, "{high}");
}

#[test]
fn friction_factor_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let missing = repo("tests/data/measured/missing-hook-load.csv")
        .display()
        .to_string();
    let fit = ["calibrate", "friction-factor", WELL_XX1_TOML, "--measured"];
    fails_with(
        dir.path(),
        &[&fit[..], &[&missing, "--operation", "pickup"]].concat(),
        &["missing-hook-load.csv, line 1: no hook-load column"],
    );
    // An unknown operation is a usage error.
    let tripping = [&fit[..], &[&missing, "--operation", "tripping"]].concat();
    common::refused(dir.path(), &tripping, 2);
    let log = synthetic_log(dir.path(), 0.25);
    let separate = [&log, "--operation", "slackoff", "--separate"];
    fails_with(
        dir.path(),
        &[&fit[..], &separate].concat(),
        &["cased friction factor cannot be fitted"],
    );
}

#[test]
fn validate_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let log = synthetic_log(dir.path(), 0.25);
    let validate = ["validate", WELL_XX1_TOML, "--measured", &log];
    let v = json_run(
        dir.path(),
        &[
            &validate[..],
            &["--max-points", "2", "--schemes", "coulomb,dr+dahl"],
        ]
        .concat(),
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
    fails_with(
        fresh.path(),
        &[&validate[..], &["--schemes", "coulomb,bogus"]].concat(),
        &["unknown friction scheme `bogus`"],
    );
}

/// MODEL.md Section 6 (v5): the fragment `calibrate friction-factor` writes, merged into the
/// scenario, reaches the HOT advice under the default `dr+dahl` (before v5 only `coulomb`
/// read the factors): the no-HOT drag scales with the fitted factor over μDR(vs) and the
/// advised setting's DR moves.
#[test]
fn calibrated_fragment_merged_into_the_scenario_moves_the_hot_advice() {
    use hotadvisor::analysis::evaluate;
    use hotadvisor::dynamics::RunSpec;
    use hotadvisor::scenario::HotSetting;
    let dir = tempfile::tempdir().unwrap();
    let log = synthetic_log(dir.path(), 0.32);
    let args = slack_off_fit_args(&log);
    json_run(dir.path(), &args);
    let fragment_path = dir
        .path()
        .join("reports/well-xx1/calibrate-friction-factor.toml");
    let fragment: toml::Table =
        toml::from_str(&std::fs::read_to_string(&fragment_path).unwrap()).unwrap();
    let base_text = std::fs::read_to_string(repo(WELL_XX1_TOML)).unwrap();
    let mut merged: toml::Table = toml::from_str(&base_text).unwrap();
    for (table, keys) in &fragment {
        let into = merged[table].as_table_mut().unwrap();
        for (key, value) in keys.as_table().unwrap() {
            into.insert(key.clone(), value.clone());
        }
    }
    let merged_text = toml::to_string(&merged).unwrap();
    let base = common::well_xx1();
    let calibrated =
        hotadvisor::scenario::Scenario::from_text(&merged_text, &repo("scenarios/merged.toml"))
            .unwrap_or_else(|e| panic!("{e}"));
    let open = calibrated.field_factor(false);
    assert!((open.mu - 0.32).abs() < 1e-3, "{open:?}");
    // The fragment's interval is the band's range of the open-hole factor, with its source.
    let spec = RunSpec::reduced(&calibrated);
    let ranges = hotadvisor::optimize::UnknownRange::of(&calibrated, &spec);
    let range = ranges
        .iter()
        .find(|r| r.unknown == hotadvisor::optimize::Unknown::FrictionFactorOpenHole)
        .unwrap();
    assert!(
        range
            .source
            .starts_with("calibrate friction-factor (slackoff hook loads of "),
        "{}",
        range.source
    );
    let json = serde_json::to_value(range).unwrap();
    let (low, high) = (float(&json, "low"), float(&json, "high"));
    assert!(
        low <= 0.32 + 1e-3 && 0.32 - 1e-3 <= high && high - low < 0.01,
        "{json}"
    );
    assert_eq!(open.source, hotadvisor::analysis::FactorSource::ScenarioKey);
    let setting = HotSetting {
        amplitude_n: 20e3,
        frequency_hz: 15.0,
        placement_m: 400.0,
        further_placements_m: Default::default(),
    };
    let run =
        |s: &hotadvisor::scenario::Scenario| evaluate(s, setting, &RunSpec::reduced(s)).unwrap();
    let (before, after) = (run(&base), run(&calibrated));
    let drag_ratio = after.drag_without_hot_n / before.drag_without_hot_n;
    let mu_ratio = open.mu / base.sliding_mu();
    println!(
        "no-HOT drag {:.1} → {:.1} kN (×{drag_ratio:.4}, μf/μDR(vs) = {mu_ratio:.4}); DR {:.2} % → {:.2} %; static hook load {:.1} → {:.1} kN",
        before.drag_without_hot_n / 1e3,
        after.drag_without_hot_n / 1e3,
        100.0 * before.drag_reduction,
        100.0 * after.drag_reduction,
        before.hook_load_static_n / 1e3,
        after.hook_load_static_n / 1e3
    );
    // The drag scales with μf (to 2 %: Fn itself moves a little with the friction-carried
    // tension in the builds).
    assert!(
        (drag_ratio / mu_ratio - 1.0).abs() < 0.02,
        "drag ×{drag_ratio}, μ ×{mu_ratio}"
    );
    assert!(
        (after.drag_reduction - before.drag_reduction).abs() > 0.005,
        "DR {} → {}",
        before.drag_reduction,
        after.drag_reduction
    );
}
