//! WITSML (issue 12): the reader and importer on the real Volve F-4 files (trajectory
//! positions against the file's own TVD/N/E, the trip windows of the data README found,
//! calibration repeatable), every bad-input path on small hand-made files, and the fit's
//! cost independent of the number of samples (issue 14 item 6).

mod common;

use common::{failure, hotadvisor, json_stdout, repo};
use hotadvisor::calibrate::hook_load_fit::{Efficiency, HookLoadFitOptions};
use hotadvisor::calibrate::trip_calibration::calibrate_trips;
use hotadvisor::calibrate::{fit_friction_factor, predict_hook_load_n, HookLoadOperation};
use hotadvisor::job::{JobContext, Progress, Termination};
use hotadvisor::measured::trips::{TripDirection, TripOptions};
use hotadvisor::measured::witsml::trip_log;
use hotadvisor::measured::{parse_measured, LogFormat};
use hotadvisor::scenario::Scenario;
use hotadvisor::time::parse_iso8601_s;
use hotadvisor::witsml::{read_log_files, read_objects, read_well_dir, WitsmlObject};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

/// The Volve WITSML folder of a well, in the shared data folder.
fn volve(well: &str) -> PathBuf {
    common::shared_data_dir().join("volve-witsml").join(well)
}

fn gwdtime() -> Vec<PathBuf> {
    // Deliberately out of order: parts are joined on the index.
    [3, 1, 4, 2]
        .iter()
        .map(|i| volve("f4").join(format!("log-gwdtime-{i}.xml")))
        .collect()
}

fn f4_scenario() -> Scenario {
    Scenario::from_path(&repo("scenarios/volve-f4-tubing-on-dp.toml"))
        .expect("the F-4 scenario loads")
}

/// Imports `well` with `flags` into a temporary scenario, checks the survey against the
/// trajectory file's own TVD, north and east at every station (0.1 m), returns the scenario
/// and its text.
fn import_and_check_positions(well: &str, flags: &[&str]) -> (Scenario, String) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("imported.toml");
    hotadvisor(dir.path())
        .args(["import", "witsml"])
        .arg(volve(well))
        .args(flags)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    let scenario = Scenario::from_path(&out).unwrap_or_else(|e| panic!("{e}"));
    let objects = read_objects(&volve(well).join("trajectory.xml")).unwrap();
    let [WitsmlObject::Trajectory(t)] = objects.as_slice() else {
        panic!("not a trajectory")
    };
    for s in &t.stations {
        let p = scenario.survey.at(s.md_m);
        let (tvd, n, e) = (s.tvd_m.unwrap(), s.disp_ns_m.unwrap(), s.disp_ew_m.unwrap());
        assert!(
            (p.tvd_m - tvd).abs() < 0.1,
            "{well} TVD at {} m: {} vs {tvd}",
            s.md_m,
            p.tvd_m
        );
        assert!(
            (p.north_m - n).abs() < 0.1,
            "{well} N at {} m: {} vs {n}",
            s.md_m,
            p.north_m
        );
        assert!(
            (p.east_m - e).abs() < 0.1,
            "{well} E at {} m: {} vs {e}",
            s.md_m,
            p.east_m
        );
    }
    (scenario, std::fs::read_to_string(&out).unwrap())
}

#[test]
fn imported_survey_matches_the_files_own_positions() {
    // F-7, the near-vertical check: the spear assembly on drill pipe, 1030 kg/m3 from MWIN.
    let (f7, _) = import_and_check_positions("f7", &["--tubular", "41VFNI35"]);
    assert!((f7.fluid.mud_density_kg_per_m3 - 1030.0).abs() < 1e-9);
    let (scenario, text) = import_and_check_positions("f4", &["--at", "2016-10-05T07:00:00Z"]);
    // The run-3 string: 2054 m of 7 in tubing under 562 m of 5 1/2 in drill pipe.
    assert!((scenario.operation.bit_md_m - 2616.0).abs() < 1e-6);
    assert!(scenario.wellbore.is_cased_at(2600.0) && !scenario.wellbore.is_cased_at(2700.0));
    assert!(
        text.contains("ASSUMED from OD/ID") && text.contains("ASSUMED (seawater)"),
        "{text}"
    );
    // The committed scenario is what the importer writes.
    let committed = std::fs::read_to_string(repo("scenarios/volve-f4-tubing-on-dp.toml")).unwrap();
    let strip = |t: &str| {
        t.lines()
            .filter(|l| !l.starts_with("# -") && !l.starts_with("name ="))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(strip(&text), strip(&committed));
}

/// (start, end, direction) of the trip windows A–E of the data README (UTC).
const WINDOWS: [(&str, &str, TripDirection); 5] = [
    (
        "2016-10-04T17:01:00Z",
        "2016-10-04T23:40:00Z",
        TripDirection::TripOut,
    ),
    (
        "2016-10-05T00:15:00Z",
        "2016-10-05T02:25:00Z",
        TripDirection::TripIn,
    ),
    (
        "2016-10-05T07:00:00Z",
        "2016-10-05T08:30:00Z",
        TripDirection::TripOut,
    ),
    (
        "2016-10-05T10:00:00Z",
        "2016-10-05T12:35:00Z",
        TripDirection::TripOut,
    ),
    (
        "2016-10-05T13:55:00Z",
        "2016-10-05T14:55:00Z",
        TripDirection::TripIn,
    ),
];

#[test]
fn f4_trip_windows_are_found_with_their_directions() {
    let log = read_log_files(&gwdtime()).unwrap();
    // 39,864 rows in the parts, 39,861 distinct time stamps (data README).
    assert_eq!(log.index.len() + log.repeated_rows_dropped, 39_864);
    assert_eq!(log.index.len(), 39_861);
    let trips = trip_log(&log, TripOptions::with_block_weight(0.0)).unwrap();
    assert!(
        (trips.empty_hook_n - 659e3).abs() < 5e3,
        "{}",
        trips.empty_hook_n
    );
    for (start, end, direction) in WINDOWS {
        let (a, b) = (
            parse_iso8601_s(start).unwrap(),
            parse_iso8601_s(end).unwrap(),
        );
        let inside: Vec<_> = trips
            .segmentation
            .segments
            .iter()
            .filter(|s| s.span.start_s >= a && s.span.end_s <= b)
            .collect();
        assert_eq!(
            inside.len(),
            1,
            "window {start}..{end}: {:?}",
            trips
                .segmentation
                .segments
                .iter()
                .map(|s| (s.span.number, s.span.start_s))
                .collect::<Vec<_>>()
        );
        assert_eq!(inside[0].span.direction, direction, "window {start}");
        assert!(
            inside[0].samples.len() >= 30,
            "window {start}: {} points",
            inside[0].samples.len()
        );
        // Every kept row moves the right way, off slips (well above the ~659 kN block).
        assert!(inside[0].samples.iter().all(|s| s.hook_load_n > 900e3));
    }
}

#[test]
fn f4_calibration_is_repeatable_and_the_directions_agree_only_with_the_block_weight_free() {
    let segments = common::f4_same_string_trips();
    let scenario = f4_scenario();
    let options = |fit_block_weight| HookLoadFitOptions {
        separate: false,
        block_weight_n: 659.4e3,
        fit_block_weight,
        efficiency: Efficiency::Fixed {
            trip_out: 1.0,
            trip_in: 1.0,
        },
    };
    let never = AtomicBool::new(false);
    let quiet = JobContext::quiet(&never);
    let held = calibrate_trips(&scenario, &segments, 20.0, &options(false), &quiet).unwrap();
    let again = calibrate_trips(&scenario, &segments, 20.0, &options(false), &quiet).unwrap();
    assert_eq!(held, again, "same inputs, same result");
    let (out, inn) = (
        held.trip_out.as_ref().unwrap(),
        held.trip_in.as_ref().unwrap(),
    );
    assert!(
        inn.params.mu_cased - out.params.mu_cased > 0.1,
        "held block weight: out {} in {}",
        out.params.mu_cased,
        inn.params.mu_cased
    );
    // Stopped once the joint fit is reported (Ctrl-C mid-job): the joint fit is the whole
    // one's, the fits after it are not run, and it says it was interrupted.
    let stop = AtomicBool::new(false);
    let stop_after_joint = |p: Progress<'_>| {
        assert_eq!((p.stage, p.total), ("fitting", 3 + segments.len()));
        stop.store(true, Ordering::SeqCst);
    };
    let cut = calibrate_trips(
        &scenario,
        &segments,
        20.0,
        &options(false),
        &JobContext::new(&stop, &stop_after_joint),
    )
    .unwrap();
    assert_eq!(cut.termination, Termination::Interrupted);
    assert_eq!(cut.joint, held.joint);
    assert!(cut.trip_out.is_none() && cut.trip_in.is_none() && cut.leave_one_out.is_empty());
    assert_eq!(held.termination, Termination::Completed);
    let free = calibrate_trips(&scenario, &segments, 20.0, &options(true), &quiet).unwrap();
    let (out, inn) = (
        free.trip_out.as_ref().unwrap(),
        free.trip_in.as_ref().unwrap(),
    );
    assert!(
        (inn.params.mu_cased - out.params.mu_cased).abs() < 0.02,
        "fitted block weight: out {} in {}",
        out.params.mu_cased,
        inn.params.mu_cased
    );
    assert!(free.joint.rms_n < 0.7 * held.joint.rms_n);
    assert!(
        free.joint.correlation[0][1].abs() < 0.6,
        "{:?}",
        free.joint.correlation
    );
    assert_eq!(free.leave_one_out.len(), 5);
}

#[test]
fn calibrate_cli_on_the_f4_log_is_the_same_for_any_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let run = |threads: &str| {
        let mut cmd = hotadvisor(dir.path());
        cmd.args(["--threads", threads, "calibrate", "friction-factor"])
            .arg(repo("scenarios/volve-f4-tubing-on-dp.toml"))
            .arg("--measured")
            .args(gwdtime())
            .args([
                "--segments",
                "2,3,4,5,6",
                "--fit-block-weight",
                "--json",
                "-",
                "--out",
            ])
            .arg(dir.path().join("r"));
        json_stdout(&mut cmd)
    };
    let (one, two) = (run("1"), run("2"));
    for key in ["friction_factor", "block_weight_N", "rms_N"] {
        assert_eq!(one[key], two[key], "{key}");
    }
    assert!(one["by_direction"]["trip_out"]["friction_factor"].is_f64());
    assert_eq!(one["segments"].as_array().unwrap().len(), 5);
    assert!(one["leave_one_out"]["rms_N"].is_f64());
    for f in [
        "calibrate-friction-factor.svg",
        "calibrate-friction-factor.html",
    ] {
        assert!(dir.path().join("r").join(f).exists(), "{f}");
    }
}

/// Issue 14 item 6: 100,000 samples cost the same model solves as their 200 distinct depths.
#[test]
fn friction_factor_fit_bins_the_log() {
    let scenario = common::well_xx1();
    let depths: Vec<f64> = (0..200).map(|i| 2800.0 + 4.5 * i as f64).collect();
    let truth: Vec<f64> = depths
        .iter()
        .map(|&d| {
            let mesh = scenario.mesh_at_bit_depth(d).unwrap();
            predict_hook_load_n(&scenario, &mesh, HookLoadOperation::SlackOff, 0.27, 0.27)
        })
        .collect();
    let csv = |repeats: usize| {
        let mut text = String::from("md_m,hook_load_N\n");
        for (d, h) in depths.iter().zip(&truth) {
            for k in 0..repeats {
                // Symmetric scatter about the true value: the median is the truth.
                let noise = if k == 0 {
                    0.0
                } else if k % 2 == 1 {
                    500.0
                } else {
                    -500.0
                };
                text.push_str(&format!("{d},{}\n", h + noise));
            }
        }
        parse_measured(&text, "log.csv", LogFormat::Csv).unwrap()
    };
    let small =
        fit_friction_factor(&scenario, &csv(1), HookLoadOperation::SlackOff, false).unwrap();
    let big =
        fit_friction_factor(&scenario, &csv(501), HookLoadOperation::SlackOff, false).unwrap();
    assert_eq!(big.samples, 100_200);
    assert_eq!(big.points.len(), 200);
    assert!(
        (big.friction_factor - 0.27).abs() < 1e-3,
        "{}",
        big.friction_factor
    );
    assert_eq!(big.model_solves, small.model_solves);
    assert!(big.model_solves < 10_000, "{} solves", big.model_solves);
}

// ---------------------------------------------------------------- bad input

/// A well folder made of the hand-made fixtures, with `replace` swapped in.
fn folder(replace: &[(&str, &str)]) -> tempfile::TempDir {
    common::witsml_well(|f| {
        let source = replace
            .iter()
            .find(|(name, _)| *name == f)
            .map_or(f, |(_, with)| *with);
        std::fs::read_to_string(common::witsml_fixture(source)).unwrap()
    })
}

#[test]
fn the_hand_made_folder_imports() {
    let dir = folder(&[]);
    let objects = read_well_dir(dir.path()).unwrap();
    assert_eq!(
        objects.tubulars[0].components[0].kind,
        "heavy weight drill pipe"
    );
    // 1640.42 ft is 500 m.
    assert!((objects.trajectories[0].stations[1].md_m - 500.0).abs() < 1e-9);
    let work = tempfile::tempdir().unwrap();
    let out = work.path().join("s.toml");
    hotadvisor(work.path())
        .args(["import", "witsml"])
        .arg(dir.path())
        .args([
            "--at",
            "2016-10-05T12:00:00Z",
            "--mud-density",
            "1200 kg/m3",
            "--block-weight",
            "300 kN",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let s = Scenario::from_path(&out).unwrap();
    assert!((s.operation.block_weight_n - 300e3).abs() < 1.0);
    assert!((s.fluid.mud_density_kg_per_m3 - 1200.0).abs() < 1e-9);
    // Without --force an existing file is kept (usage error, exit 2).
    let again = hotadvisor(work.path())
        .args(["import", "witsml"])
        .arg(dir.path())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(again.status.code(), Some(2));
}

#[test]
fn bad_witsml_files_name_file_and_element() {
    let cases: [(&str, &str, &[&str]); 6] = [
        ("not-xml.xml", "not well-formed XML", &["not-xml.xml:1:"]),
        ("witsml-2.xml", "WITSML 2.x", &["<Trajectory>"]),
        ("version-1.3.xml", "version `1.3.1.1`", &["<trajectorys>"]),
        (
            "unknown-uom.xml",
            "unit `furlong`",
            &["<trajectoryStation/md>", ":8:"],
        ),
        ("one-station.xml", "1 trajectoryStation", &["<trajectory>"]),
        ("tubular-empty.xml", "no tubularComponent", &["<tubular>"]),
    ];
    for (file, what, places) in cases {
        let err = read_objects(&common::witsml_fixture(file))
            .unwrap_err()
            .to_string();
        assert!(err.contains(file) && err.contains(what), "{file}: {err}");
        for p in places {
            assert!(err.contains(p), "{file}: `{p}` not in {err}");
        }
    }
    let swap = |name: &'static str, with: &'static str| folder(&[(name, with)]);
    for (name, with) in [
        ("trajectory.xml", "not-xml.xml"),
        ("trajectory.xml", "witsml-2.xml"),
        ("trajectory.xml", "unknown-uom.xml"),
        ("trajectory.xml", "one-station.xml"),
        ("tubular.xml", "tubular-empty.xml"),
    ] {
        let dir = swap(name, with);
        let err = common::import_refused(dir.path(), &[]);
        assert!(err.contains(name), "{with}: {err}");
    }
    let err = common::import_refused(folder(&[]).path(), &["--at", "2015-01-01T00:00:00Z"]);
    assert!(err.contains("falls in no bhaRun"), "{err}");
}

#[test]
fn bad_witsml_logs_fail_cleanly_in_calibrate() {
    let work = tempfile::tempdir().unwrap();
    let scenario = repo("scenarios/well-xx1.toml");
    for (file, expected) in [
        ("log-no-hookload.xml", &["no hook-load curve"][..]),
        ("log-no-bitdepth.xml", &["no bit-depth curve"]),
        (
            "log-bad-row.xml",
            &["2 values on a row", "log-bad-row.xml:7:", "<logData/data>"],
        ),
        ("not-xml.xml", &["not well-formed XML"]),
    ] {
        let path = common::witsml_fixture(file);
        let err = failure(
            work.path(),
            &[
                "calibrate",
                "friction-factor",
                scenario.to_str().unwrap(),
                "--measured",
                path.to_str().unwrap(),
            ],
        );
        for e in expected {
            assert!(
                err.contains(file) && err.contains(e),
                "{file}: `{e}` not in {err}"
            );
        }
    }
}

#[test]
fn validate_on_f4_trips_and_separate_factors_refused_inside_casing() {
    let dir = tempfile::tempdir().unwrap();
    let mut cmd = hotadvisor(dir.path());
    cmd.arg("validate")
        .arg(repo("scenarios/volve-f4-tubing-on-dp.toml"))
        .arg("--measured")
        .args(gwdtime())
        .args(["--segments", "2,3,4,5,6", "--json", "-", "--out"])
        .arg(dir.path().join("v"));
    let v = json_stdout(&mut cmd);
    assert_eq!(v["kind"], "trips");
    assert_eq!(v["compared_points"], 246);
    let mre = v["schemes"]["coulomb"]["mre"].as_f64().unwrap();
    assert!(mre > 0.0 && mre < 0.1, "{mre}");
    let scenario = repo("scenarios/volve-f4-tubing-on-dp.toml");
    let mut args = vec![
        "calibrate".to_string(),
        "friction-factor".into(),
        scenario.display().to_string(),
        "--measured".into(),
    ];
    args.extend(gwdtime().iter().map(|p| p.display().to_string()));
    args.extend(["--segments".into(), "3,5".into(), "--separate".into()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let err = failure(dir.path(), &args);
    assert!(
        err.contains("open-hole friction factor cannot be fitted"),
        "{err}"
    );
}
