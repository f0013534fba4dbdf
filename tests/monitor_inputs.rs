//! The monitor on real logs (issue 31, MODEL.md 16.1 v6) and its use of the scenario's one
//! factor resolution and the plan's slide limit (issue 34 items 1 and 2):
//!
//! - the planned factor under `dr+dahl` with no factors given is μDR(vs) (0.2432 on XX-1), and
//!   a measured cased factor moves the plan update (checked against the statics solved here);
//! - the plan update's slide limit is the plan's, helical lock-up included;
//! - the trend follows the readings it is drawn over (F-4), drawn in depth order;
//! - implausible samples are dropped with a count and the first line; bad flags and logs are
//!   refused naming the flag, file or line, exit 2, nothing written.

mod common;

use common::{fails_with, hotadvisor, refused, repo, well_xx1, write_file};
use hotadvisor::measured::rig_log::read_rig_log;
use hotadvisor::monitor::{ModelAt, Operation};
use hotadvisor::plan::{bit_depths, roadmap_at, slide_limit_md, DepthRequest};
use hotadvisor::scenario::defaults::h_min_default_n;
use hotadvisor::scenario::Scenario;
use hotadvisor::statics::{solve, TripMode};

const F4: &str = "scenarios/volve-f4-tubing-on-dp.toml";

/// XX-1 with a 9 5/8 in casing to `shoe_md_m` (the reference well has none).
fn xx1_cased(shoe_md_m: f64) -> Scenario {
    let text = std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap();
    let casing = format!(
        "[[wellbore.casing]]\nname = \"9 5/8 in\"\nshoe_md = \"{shoe_md_m} m\"\nid = \"8.535 in\"\n\n[[string]]"
    );
    let text = text.replacen("[[string]]", &casing, 1);
    Scenario::from_text(&text, &repo("scenarios/well-xx1.toml")).unwrap()
}

#[test]
fn planned_factor_under_dr_dahl_without_factors_is_the_dr_law_at_the_sliding_velocity() {
    let xx1 = well_xx1();
    // μDR(vs) of the lab law at vs = ROP (12 m/h), MODEL.md Section 6: 0.2432, not the
    // Coulomb μ 0.25 the monitor read from the raw field before.
    let vs = xx1.operation.rop_m_per_s;
    let dr = xx1.friction.dieterich_ruina.mu(vs);
    assert!((dr - 0.2432).abs() < 5e-5, "{dr}");
    let at = ModelAt::new(&xx1, 3400.0).unwrap();
    for op in [Operation::PickUp, Operation::SlackOff, Operation::Slide] {
        assert!((at.planned_factor(op) - dr).abs() < 1e-12, "{op:?}");
    }
}

/// The static sliding hook load (N) of `scenario` with the bit at `d`, the cased elements at
/// `mu_cased` and the open-hole ones at `mu_open`, solved here element by element.
fn sliding_hook_load_n(scenario: &Scenario, d: f64, mu_cased: f64, mu_open: f64) -> f64 {
    let at = scenario.at_bit_depth(d).unwrap();
    let mesh = at.mesh().unwrap();
    let mus: Vec<f64> = (0..mesh.elements())
        .map(|e| {
            if at.wellbore.is_cased_at(mesh.element_mid_md_m(e)) {
                mu_cased
            } else {
                mu_open
            }
        })
        .collect();
    solve(
        &mesh,
        &mus,
        TripMode::Sliding {
            wob_n: at.operation.wob_n,
        },
        None,
    )
    .hook_load_n(at.operation.block_weight_n)
}

#[test]
fn a_measured_cased_factor_moves_the_plan_update() {
    let (shoe, bit, mu) = (3000.0, 2950.0, 0.40);
    let scenario = xx1_cased(shoe);
    // Without a HOT: the update is the static part alone.
    let mut scenario = scenario;
    scenario.hot.setting.amplitude_n = 0.0;
    let open = scenario
        .friction
        .dieterich_ruina
        .mu(scenario.operation.rop_m_per_s);
    let update = common::plan_update_at(&scenario, bit, mu);
    assert_eq!(update.applies_to, "cased");
    assert!(!update.depths_m.is_empty(), "{:?}", update.note);
    for (&d, &h) in update.depths_m.iter().zip(&update.sliding_hook_load_n) {
        let expected = sliding_hook_load_n(&scenario, d, mu, open);
        assert!(
            (h - expected).abs() < 1.0,
            "at {d} m: {h} against {expected}"
        );
        // ... and it is not the load at the planned cased factor (the old update's).
        let planned = sliding_hook_load_n(&scenario, d, open, open);
        assert!(
            (h - planned).abs() > 1e3,
            "at {d} m the measured factor changed nothing"
        );
    }
}

#[test]
fn the_plan_update_slide_limit_is_the_plan_one_with_helical_lock_up() {
    let mut scenario = well_xx1();
    scenario.hot.setting.amplitude_n = 0.0;
    for mu in [0.25, 0.45, 0.7] {
        let bit = 3000.0;
        let update = common::plan_update_at(&scenario, bit, mu);
        // The plan's own pieces at the same factor: its depths, roadmap rows, H_min default
        // and limit indicator.
        let at = scenario.with_field_factor(false, mu);
        let depths = bit_depths(
            &at,
            DepthRequest {
                from_md_m: Some(bit),
                ..DepthRequest::default()
            },
        )
        .unwrap();
        assert_eq!(update.depths_m, depths);
        let rows: Vec<_> = depths
            .iter()
            .map(|&d| roadmap_at(&at.at_bit_depth(d).unwrap(), &[]).unwrap())
            .collect();
        let h_min = scenario.plan.h_min_n.unwrap_or_else(|| {
            h_min_default_n(
                scenario.operation.block_weight_n,
                rows.last().unwrap().buoyed_weight_n,
            )
        });
        assert_eq!(update.h_min_n, h_min);
        let indicator: Vec<f64> = rows
            .iter()
            .map(|r| r.limit_indicator_n(r.loads.sliding_n - h_min))
            .collect();
        assert_eq!(
            update.slide_limit_md_without_hot,
            slide_limit_md(&depths, &indicator),
            "μ {mu}"
        );
        // Lock-up ends the slide: no limit beyond a depth where it is reported.
        if let Some(r) = rows.iter().find(|r| r.lock_up) {
            let limit = update.slide_limit_md_without_hot.expect("a limit");
            assert!(
                limit <= r.bit_md_m + 1e-9,
                "μ {mu}: {limit} beyond lock-up at {}",
                r.bit_md_m
            );
        }
    }
}

#[test]
fn f4_trend_follows_the_readings_and_no_reading_is_at_a_negative_depth() {
    let tmp = tempfile::tempdir().unwrap();
    let log = common::shared_data_dir().join("volve-witsml/f4");
    let out = tmp.path().join("out");
    let json = common::json_stdout(
        hotadvisor(&repo(""))
            .args(["monitor", F4, "--log"])
            .arg(&log)
            .arg("--out")
            .arg(&out)
            .args(["--json", "-"]),
    );
    let readings = json["readings"].as_array().unwrap();
    assert!(readings
        .iter()
        .all(|r| r["bit_md_m"].as_f64().unwrap() >= 0.0));
    let dropped = json["dropped_samples"].as_array().unwrap();
    assert!(
        dropped.iter().any(|d| d["rule"] == "negative_bit_depth"
            && d["count"].as_u64().unwrap() > 0
            && d["first"].as_str().unwrap().contains(", line ")),
        "{dropped:?}"
    );
    for op in ["pick_up", "slack_off"] {
        let points = json["trend"][op]["points"].as_array().unwrap();
        assert!(points.len() > 5, "{op}");
        let depth = |p: &serde_json::Value| p["bit_md_m"].as_f64().unwrap();
        assert!(
            points.windows(2).all(|w| depth(&w[0]) <= depth(&w[1])),
            "{op}: not in depth order"
        );
        // Every smoothed point lies within the factors of the readings within the window
        // (three stands of 28 m) around it: a line drawn over the readings, never above them all.
        for p in points {
            let near: Vec<f64> = points
                .iter()
                .filter(|q| (depth(q) - depth(p)).abs() <= 84.0 + 1e-9)
                .map(|q| q["friction_factor"].as_f64().unwrap())
                .collect();
            let (lo, hi) = near
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &f| {
                    (a.min(f), b.max(f))
                });
            let s = p["smoothed"].as_f64().unwrap();
            assert!(
                s >= lo - 1e-9 && s <= hi + 1e-9,
                "{op} at {}: {s} outside {lo}..{hi}",
                depth(p)
            );
        }
    }
    // The v5 rule froze the slack-off trend at 0.464 on six early pumps-off readings.
    let so = json["trend"]["slack_off"]["smoothed"].as_f64().unwrap();
    assert!((so - 0.464).abs() > 0.02, "{so}");
    let note = json["plan_update"]["note"].as_str().unwrap_or("");
    assert!(!note.contains("must be above"), "{note}");
}

fn csv_log(rows: &[(f64, f64, f64)]) -> String {
    let mut csv = String::from("time_s,bit_depth_m,hole_depth_m,hook_load_kN,rpm,flow_L_min\n");
    for (t, bit, hole) in rows {
        csv.push_str(&format!("{t},{bit},{hole},900,0,0\n"));
    }
    csv
}

#[test]
fn implausible_samples_are_dropped_counted_and_the_first_named() {
    let tmp = tempfile::tempdir().unwrap();
    let mut rows: Vec<(f64, f64, f64)> = (0..5)
        .map(|k| (15.0 * k as f64, -10.5 + k as f64, 2616.0))
        .collect();
    rows.extend((5..40).map(|k| (15.0 * k as f64, 2000.0 + 0.1 * k as f64, 2616.0)));
    rows.push((600.0, 2650.0, 2616.0));
    let path = write_file(tmp.path(), "neg.csv", &csv_log(&rows));
    let json = common::json_stdout(
        hotadvisor(tmp.path())
            .args(["monitor", &repo(F4).display().to_string(), "--log"])
            .arg(&path)
            .arg("--out")
            .arg(tmp.path().join("out"))
            .args(["--json", "-"]),
    );
    let dropped = json["dropped_samples"].as_array().unwrap();
    assert_eq!(dropped[0]["rule"], "negative_bit_depth");
    assert_eq!(dropped[0]["count"], 5);
    assert!(dropped[0]["first"]
        .as_str()
        .unwrap()
        .ends_with("neg.csv, line 2"));
    assert_eq!(dropped[1]["rule"], "below_hole_bottom");
    assert_eq!(dropped[1]["count"], 1);
    assert!(dropped[1]["first"]
        .as_str()
        .unwrap()
        .ends_with("neg.csv, line 42"));
    assert_eq!(json["rows"], 35);
}

#[test]
fn bad_flags_and_logs_are_refused_naming_the_flag_file_or_line() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let scenario = repo(F4).display().to_string();
    let good: Vec<(f64, f64, f64)> = (0..40).map(|k| (15.0 * k as f64, 2000.0, 2616.0)).collect();
    let log = write_file(dir, "good.csv", &csv_log(&good));
    let log = log.to_str().unwrap();
    for (flag, value) in [
        ("--stand-length", "0"),
        ("--stand-length", "-28"),
        ("--stand-length", "nan"),
        ("--stand-length", "inf"),
        ("--min-samples", "0"),
        ("--min-samples", "-3"),
        ("--min-samples", "nan"),
        ("--min-samples", "inf"),
        ("--replay-idle", "0"),
    ] {
        let arg = format!("{flag}={value}");
        let stderr = refused(dir, &["monitor", &scenario, "--log", log, &arg], 2);
        assert!(stderr.contains(flag), "{arg}: {stderr}");
    }
    let only_time = write_file(dir, "time.csv", "time_s\n0\n15\n30\n");
    fails_with(
        dir,
        &["monitor", &scenario, "--log", only_time.to_str().unwrap()],
        &["time.csv", "no rig curve"],
    );
    let no_bit = write_file(
        dir,
        "nobit.csv",
        "time_s,hook_load_kN,rpm\n0,900,0\n15,900,0\n",
    );
    fails_with(
        dir,
        &["monitor", &scenario, "--log", no_bit.to_str().unwrap()],
        &["nobit.csv", "no bit-depth curve"],
    );
    let las = write_file(
        dir,
        "empty.las",
        "~VERSION\nVERS. 2.0 :\nWRAP. NO :\n~WELL\nNULL. -999.25 :\n~CURVE\nTIME.S :\nDBTM.M :\nHKLD.KN :\n~A\n",
    );
    fails_with(
        dir,
        &["monitor", &scenario, "--log", las.to_str().unwrap()],
        &["empty.las", "no data rows"],
    );
    let dup = write_file(
        dir,
        "dup.csv",
        "time_s,bit_depth_m,hole_depth_m,hook_load_kN\n0,2000,2616,900\n15,2000,2616,900\n15,2000,2616,905\n",
    );
    fails_with(
        dir,
        &["monitor", &scenario, "--log", dup.to_str().unwrap()],
        &[
            "dup.csv, line 4",
            "line 3",
            "hook_load",
            "905.0 kN",
            "900.0 kN",
        ],
    );
    let dup_las = write_file(
        dir,
        "dup.las",
        "~VERSION\nVERS. 2.0 :\nWRAP. NO :\n~WELL\nNULL. -999.25 :\n~CURVE\nTIME.S :\nDBTM.M :\nHKLD.KN :\n~A\n0 2000 900\n15 2000 900\n15 2001 900\n",
    );
    fails_with(
        dir,
        &["monitor", &scenario, "--log", dup_las.to_str().unwrap()],
        &["dup.las, line 13", "line 12", "bit_depth"],
    );
    // The same row twice is dropped (counted), not refused.
    let same = write_file(
        dir,
        "same.csv",
        "time_s,bit_depth_m,hole_depth_m,hook_load_kN,rpm,flow_L_min\n0,2000,2616,900,0,0\n15,2000,2616,900,0,0\n15,2000,2616,900,0,0\n",
    );
    assert_eq!(read_rig_log(&[same]).unwrap().repeated_rows_dropped, 1);
    let huge: Vec<(f64, f64, f64)> = (0..40).map(|k| (15.0 * k as f64, 1e12, 2616.0)).collect();
    let huge = write_file(dir, "huge.csv", &csv_log(&huge));
    fails_with(
        dir,
        &["monitor", &scenario, "--log", huge.to_str().unwrap()],
        &[
            "huge.csv, line 2",
            "no sample with a plausible bit depth",
            "beyond the survey",
        ],
    );
    let deep: Vec<(f64, f64, f64)> = (0..40).map(|k| (15.0 * k as f64, 2500.0, 1500.0)).collect();
    let deep = write_file(dir, "deep.csv", &csv_log(&deep));
    fails_with(
        dir,
        &["monitor", &scenario, "--log", deep.to_str().unwrap()],
        &["deep.csv, line 2", "deeper than the hole depth"],
    );
}

#[test]
fn replay_plays_idle_stretches_short_and_says_so() {
    let tmp = tempfile::tempdir().unwrap();
    // Two hours still in the slips (hook load at the block), then 20 minutes moving.
    let mut csv = String::from("time_s,bit_depth_m,hole_depth_m,hook_load_kN,rpm,flow_L_min\n");
    for k in 0..480 {
        csv.push_str(&format!("{},2000,2616,300,0,0\n", 15 * k));
    }
    for k in 0..80 {
        csv.push_str(&format!(
            "{},{},2616,900,0,0\n",
            7200 + 15 * k,
            2000.0 + 0.3 * k as f64
        ));
    }
    let path = write_file(tmp.path(), "idle.csv", &csv);
    let start = std::time::Instant::now();
    let out = common::succeed(
        hotadvisor(tmp.path())
            .args(["monitor", &repo(F4).display().to_string(), "--log"])
            .arg(&path)
            .args(["--replay", "600", "--replay-idle", "60", "--out"])
            .arg(tmp.path().join("out")),
    );
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    // 8400 s of log at 600x is 14 s; with the idle stretch played as 60 s, about 2.2 s.
    assert!(start.elapsed().as_secs_f64() < 8.0, "{:?}", start.elapsed());
    assert!(
        text.contains("replay: 1 idle stretch(es) longer than 60 s")
            && text.contains("2.0 h of log skipped"),
        "{text}"
    );
}
