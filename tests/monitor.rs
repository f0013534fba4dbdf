//! `hotadvisor monitor` (MODEL.md Section 16): a synthetic log written from the model at known
//! friction factors gives them back and its state intervals; the Volve F-4 trips give the
//! factors the trip calibration gives; a monitor killed with SIGKILL and restarted writes the
//! same readings.jsonl; bad input is refused clearly.

mod common;

use common::{fails_with, hotadvisor, repo, shared_data_dir, write_file};
use hotadvisor::calibrate::hook_load_fit::{Efficiency, HookLoadFitOptions};
use hotadvisor::calibrate::trip_calibration::calibrate_trips;
use hotadvisor::job::JobContext;
use hotadvisor::measured::rig_log::{read_rig_log, RigCurve, RigLog};
use hotadvisor::monitor::{monitor_log, ModelAt, MonitorOptions, Operation, RigState};
use hotadvisor::scenario::Scenario;
use std::sync::atomic::AtomicBool;

const F4: &str = "scenarios/volve-f4-tubing-on-dp.toml";

fn f4() -> Scenario {
    Scenario::from_path(&repo(F4)).unwrap()
}

/// The monitor of F-4's GwdTime log, read whole, with the default options.
fn monitored_f4(scenario: &Scenario) -> hotadvisor::monitor::Monitor<'_> {
    let log = read_rig_log(&common::f4_gwdtime_parts()).unwrap();
    let stop = AtomicBool::new(false);
    monitor_log(
        scenario,
        &log,
        MonitorOptions::default(),
        &JobContext::quiet(&stop),
    )
}

/// A deterministic noise in [-1, 1].
struct Noise(u64);
impl Noise {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// One segment of the synthetic program: state, duration (s), bit speed (m/s, + down), rpm,
/// flow (L/min).
struct Segment(RigState, f64, f64, f64, f64);

const MU: f64 = 0.22;
const DT: f64 = 2.0;
const WINDOW: f64 = 10.0;

/// Writes the synthetic log: at each of four stands a connection in slips, a pick-up with the
/// string's stretch and a break-over peak (and a 0.3 rpm rotation creep), a circulating stop,
/// a pump-off, rotating off bottom, a slack-off, all at friction factor `MU`, hook-load noise
/// ±4 kN and torque noise ±0.2 kN·m. Returns the log and the true segments (start, end, state).
fn synthetic(scenario: &Scenario) -> (RigLog, Vec<(f64, f64, RigState, bool)>) {
    let block = scenario.operation.block_weight_n;
    let mut noise = Noise(7);
    let mut log = RigLog {
        files: vec!["synthetic".into()],
        ..RigLog::default()
    };
    // The curves up to the flow; no slips flag, no surface WOB.
    for c in RigCurve::ALL[..6].iter().copied() {
        log.curves[c as usize] = Some(Vec::new());
        log.sources.push((c, c.name().into()));
    }
    let mut truth = Vec::new();
    let mut t = 0.0;
    let mut depth = 2200.0;
    for stand in 0..4 {
        let top = 2200.0 + 28.0 * stand as f64;
        let program = [
            Segment(RigState::InSlips, 120.0, 0.0, 0.0, 0.0),
            Segment(RigState::TrippingOut, 60.0, -0.3, 0.3, 0.0),
            Segment(RigState::StationaryOffBottom, 60.0, 0.0, 0.0, 1500.0),
            Segment(RigState::StationaryOffBottom, 60.0, 0.0, 0.0, 0.0),
            Segment(RigState::RotatingOffBottom, 120.0, 0.0, 60.0, 1500.0),
            Segment(RigState::TrippingIn, 60.0, 0.3, 0.0, 0.0),
        ];
        for seg in &program {
            let start = t;
            let steps = (seg.1 / DT).round() as usize;
            if seg.0 == RigState::InSlips {
                depth = top;
            }
            let start_depth = depth;
            let at = ModelAt::new(scenario, depth).unwrap();
            let compliance = at.compliance_m_per_n();
            let steady = match seg.0 {
                RigState::TrippingOut => Operation::PickUp,
                RigState::TrippingIn => Operation::SlackOff,
                _ => Operation::FreeRotating,
            };
            let start_hook = match seg.0 {
                RigState::TrippingOut => block,
                _ => at.value(Operation::FreeRotating, MU, 0.0),
            };
            for _ in 0..steps {
                let moved = (depth - start_depth).abs();
                let here = ModelAt::new(scenario, depth).unwrap();
                let target = here.value(steady, MU, 0.0);
                let stretch = (target - start_hook).abs() * compliance;
                let hook = match seg.0 {
                    RigState::InSlips => block,
                    RigState::TrippingOut | RigState::TrippingIn if moved < stretch => {
                        start_hook + (target - start_hook) * moved / stretch
                    }
                    RigState::TrippingOut if moved < stretch + 0.6 => target + 30e3,
                    _ => target,
                } + 4e3 * noise.next();
                let torque = if seg.0 == RigState::RotatingOffBottom {
                    here.value(Operation::OffBottomTorque, MU, 0.0) + 200.0 * noise.next()
                } else {
                    0.0
                };
                log.time_s.push(t);
                log.row_origin.push((0, log.time_s.len() as u32));
                let values = [
                    depth,
                    3000.0,
                    hook,
                    seg.3 / 60.0,
                    torque,
                    seg.4 * 1e-3 / 60.0,
                ];
                for (c, v) in RigCurve::ALL[..6].iter().zip(values) {
                    log.curves[*c as usize].as_mut().unwrap().push(v);
                }
                t += DT;
                depth += seg.2 * DT;
            }
            truth.push((start, t - DT, seg.0, seg.4 > 0.0));
        }
    }
    (log, truth)
}

#[test]
fn synthetic_log_gives_back_its_factors_and_state_intervals() {
    let mut scenario = f4();
    // The synthetic log's clock starts at 0 s, outside the F-4 string's time window.
    scenario.operation.string_in_hole_s = None;
    let (log, truth) = synthetic(&scenario);
    let options = MonitorOptions {
        window_s: WINDOW,
        ..MonitorOptions::default()
    };
    let m = monitor_log(
        &scenario,
        &log,
        options,
        &JobContext::quiet(&AtomicBool::new(false)),
    );
    let mut intervals: Vec<_> = m.intervals.clone();
    intervals.extend(m.open_interval().cloned());
    // Detected intervals of the true segment's state and pumps flag that overlap it.
    let tolerance = 0.5 * WINDOW + DT;
    for (start, end, state, pumps) in &truth {
        let found = intervals
            .iter()
            .filter(|i| {
                i.state == *state && i.pumps_on == *pumps && i.end_s >= *start && i.start_s <= *end
            })
            .fold(None, |acc: Option<(f64, f64)>, i| match acc {
                None => Some((i.start_s, i.end_s)),
                Some((a, b)) => Some((a.min(i.start_s), b.max(i.end_s))),
            });
        let (a, b) = found.unwrap_or_else(|| panic!("{state:?} at {start} s not found"));
        assert!(
            (a - start).abs() <= tolerance,
            "{state:?} starts at {a}, truth {start}"
        );
        assert!(
            (b - end).abs() <= tolerance,
            "{state:?} ends at {b}, truth {end}"
        );
    }
    for op in [
        Operation::PickUp,
        Operation::SlackOff,
        Operation::OffBottomTorque,
    ] {
        let factors: Vec<f64> = m
            .readings
            .iter()
            .filter(|r| r.raw.operation == op)
            .map(|r| r.friction_factor.expect("a factor"))
            .collect();
        assert_eq!(factors.len(), 4, "{op:?}: {factors:?}");
        for f in factors {
            assert!((f - MU).abs() < 0.01, "{op:?}: {f} against {MU}");
        }
    }
    // The pump-off: rotating readings were circulating, the slack-offs were not.
    assert!(m
        .readings
        .iter()
        .filter(|r| r.raw.operation == Operation::OffBottomTorque)
        .all(|r| r.raw.pumps_on));
    assert!(m
        .readings
        .iter()
        .filter(|r| r.raw.operation == Operation::SlackOff)
        .all(|r| !r.raw.pumps_on));
    // The free-rotating weight matches the model: no alarm of that kind.
    assert!(m
        .alarms
        .iter()
        .all(|a| a.kind != hotadvisor::monitor::AlarmKind::FreeRotatingOffModel));
    assert!(!m.plan_updates.is_empty());
}

/// The F-4 trips made with the scenario's string (2 to 6) give the factors the trip
/// calibration fits to the same trips, per direction.
#[test]
fn volve_f4_readings_agree_with_the_trip_calibration() {
    let scenario = f4();
    let m = monitored_f4(&scenario);
    let same_string = common::f4_same_string_trips();
    let options = HookLoadFitOptions {
        separate: false,
        block_weight_n: scenario.operation.block_weight_n,
        fit_block_weight: false,
        efficiency: Efficiency::Fixed {
            trip_out: 1.0,
            trip_in: 1.0,
        },
    };
    let cal = calibrate_trips(
        &scenario,
        &same_string,
        20.0,
        &options,
        &JobContext::quiet(&AtomicBool::new(false)),
    )
    .unwrap();
    for (op, fit) in [
        (Operation::PickUp, cal.trip_out.unwrap()),
        (Operation::SlackOff, cal.trip_in.unwrap()),
    ] {
        let mut factors: Vec<f64> = m
            .readings
            .iter()
            .filter(|r| r.raw.operation == op)
            .filter(|r| {
                same_string.iter().any(|s| {
                    r.raw.time_s >= s.span.start_s - 60.0 && r.raw.time_s <= s.span.end_s + 60.0
                })
            })
            .filter_map(|r| r.friction_factor)
            .collect();
        assert!(factors.len() >= 5, "{op:?}: {factors:?}");
        let median = hotadvisor::measured::bins::median(&mut factors);
        let calibrated = fit.params.mu_cased;
        assert!(
            (median - calibrated).abs() < 0.03,
            "{op:?}: readings {median:.3}, calibration {calibrated:.3}"
        );
    }
}

/// A monitor killed with SIGKILL in the middle of a replay and run again writes the same
/// readings.jsonl as one uninterrupted run.
#[test]
fn resume_after_kill_gives_identical_readings() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = repo(F4);
    let log = shared_data_dir().join("volve-witsml/f4");
    let run = |out: &std::path::Path, replay: bool| {
        let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_hotadvisor"));
        cmd.arg("monitor")
            .arg(&scenario)
            .arg("--log")
            .arg(&log)
            .arg("--out")
            .arg(out);
        if replay {
            cmd.args(["--replay", "20000"]);
        }
        cmd.stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null());
        cmd
    };
    let whole = tmp.path().join("whole");
    assert!(run(&whole, false).status().unwrap().success());
    let killed = tmp.path().join("killed");
    let mut child = run(&killed, true).spawn().unwrap();
    let lines = |p: &std::path::Path| {
        std::fs::read_to_string(p.join("readings.jsonl")).map_or(0, |t| t.lines().count())
    };
    let started = std::time::Instant::now();
    while lines(&killed) < 10 && started.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let partial = lines(&killed);
    let total = lines(&whole);
    assert!(
        partial >= 10 && partial < total,
        "killed after {partial} of {total} lines"
    );
    assert!(run(&killed, false).status().unwrap().success());
    for name in ["readings.jsonl", "alarms.jsonl"] {
        assert_eq!(
            std::fs::read_to_string(killed.join(name)).unwrap(),
            std::fs::read_to_string(whole.join(name)).unwrap(),
            "{name}"
        );
    }
}

#[test]
fn missing_curves_make_states_unknown_and_bad_rows_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = repo(F4).display().to_string();
    let mut csv = String::from("time,bit_depth_m,hole_depth_m,hook_load_kN,flow_L_min\n");
    for k in 0..40 {
        csv.push_str(&format!(
            "{},{},3000,{},0\n",
            15 * k,
            2000.0 - 0.3 * 15.0 * k as f64,
            1400
        ));
    }
    let path = write_file(tmp.path(), "no-rpm.csv", &csv);
    let out = tmp.path().join("out");
    let json = common::json_stdout(
        hotadvisor(tmp.path())
            .args(["monitor", &scenario, "--log"])
            .arg(&path)
            .arg("--out")
            .arg(&out)
            .args(["--json", "-"]),
    );
    let states = json["states"].as_array().unwrap();
    assert!(!states.is_empty());
    assert!(
        states
            .iter()
            .all(|s| s["state"] == "unknown" && s["missing"] == "rpm"),
        "{states:?}"
    );

    let back = write_file(
        tmp.path(),
        "back.csv",
        "time_s,bit_depth_m,hook_load_kN\n0,1000,800\n15,1001,800\n10,1002,800\n",
    );
    fails_with(
        tmp.path(),
        &["monitor", &scenario, "--log", back.to_str().unwrap()],
        &["back.csv, line 4", "goes back"],
    );

    let dir = tmp.path().join("parts");
    std::fs::create_dir_all(&dir).unwrap();
    for (k, part) in common::f4_gwdtime_parts().iter().take(2).enumerate() {
        let mut text = std::fs::read_to_string(part).unwrap();
        if k == 1 {
            let at = text.find("uidWell=\"").unwrap() + "uidWell=\"".len();
            text.insert_str(at, "OTHER-");
        }
        std::fs::write(dir.join(format!("part-{k}.xml")), text).unwrap();
    }
    fails_with(
        tmp.path(),
        &["monitor", &scenario, "--log", dir.to_str().unwrap()],
        &["part-1.xml", "of well `OTHER-"],
    );
}

/// The synthetic log written as CSV and as LAS 2.0 text with the same numbers (kN, kN·m,
/// L/min, rpm), row `null_row` without its torque (an empty CSV field, the LAS `NULL`).
fn csv_and_las_of(log: &RigLog, null_row: usize) -> (String, String) {
    let columns = [
        (RigCurve::BitDepth, "bit_depth_m", "DBTM.M", 1.0),
        (RigCurve::HoleDepth, "hole_depth_m", "DMEA.M", 1.0),
        (RigCurve::HookLoad, "hook_load_kN", "HKLD.KN", 1e-3),
        (RigCurve::Rpm, "rpm", "RPM.RPM", 60.0),
        (RigCurve::Torque, "torque_kNm", "TQA.KN.M", 1e-3),
        (RigCurve::Flow, "flow_L_min", "TFLO.L/MIN", 6e4),
    ];
    let mut csv = String::from("time_s");
    let mut las = String::from(
        "~VERSION INFORMATION\n VERS.   2.0 : CWLS LAS 2.0\n WRAP.   NO  : one line per time step\n\
         ~WELL INFORMATION\n STRT.S  0 : start\n NULL.   -999.25 : null value\n\
         ~CURVE INFORMATION\n TIME.S : elapsed time\n",
    );
    for (_, name, mnemonic, _) in &columns {
        csv.push_str(&format!(",{name}"));
        las.push_str(&format!(" {mnemonic} : rig curve\n"));
    }
    csv.push('\n');
    las.push_str("~PARAMETER INFORMATION\n RIG . X : rig\n~A TIME DBTM DMEA HKLD RPM TQA TFLO\n");
    for row in 0..log.len() {
        csv.push_str(&format!("{}", log.time_s[row]));
        las.push_str(&format!("{}", log.time_s[row]));
        for (curve, _, _, factor) in &columns {
            let v = format!("{}", log.value(*curve, row) * factor);
            let missing = row == null_row && *curve == RigCurve::Torque;
            csv.push_str(&format!(",{}", if missing { "" } else { &v }));
            las.push_str(&format!(" {}", if missing { "-999.25" } else { &v }));
        }
        csv.push('\n');
        las.push('\n');
    }
    (csv, las)
}

/// The F-4 scenario without its string's time window (the synthetic clock starts at 0 s) and
/// its synthetic log as CSV and LAS text ([`csv_and_las_of`]).
fn synthetic_texts(null_row: usize) -> (Scenario, String, String) {
    let mut scenario = f4();
    scenario.operation.string_in_hole_s = None;
    let (log, _) = synthetic(&scenario);
    let (csv, las) = csv_and_las_of(&log, null_row);
    (scenario, csv, las)
}

/// The monitor options of the synthetic log (its state window).
fn synthetic_options() -> MonitorOptions {
    MonitorOptions {
        window_s: WINDOW,
        ..MonitorOptions::default()
    }
}

/// The monitor's whole JSON without the source names (file and curve names).
fn result_json(m: &hotadvisor::monitor::Monitor) -> serde_json::Value {
    let mut json = hotadvisor::monitor::json::monitor_json(m);
    let map = json.as_object_mut().unwrap();
    map.remove("source");
    map.remove("curves");
    json
}

/// Item 3, LAS input: a LAS time log written with the numbers of a CSV one reads as the same
/// rig log (a `NULL` is a missing sample of its curve alone) and gives the same monitor
/// result; ISO 8601 times are read as in CSV.
#[test]
fn las_rig_log_reads_as_the_csv_it_was_written_from() {
    use hotadvisor::measured::rig_log::{parse_rig_csv, parse_rig_las};
    let (scenario, csv, las) = synthetic_texts(5);
    let from_csv = parse_rig_csv(&csv, "log.csv").unwrap();
    let from_las = parse_rig_las(&las, "log.las").unwrap();
    assert_eq!(from_las.len(), from_csv.len());
    assert!(from_las.len() > 900, "{} rows", from_las.len());
    assert_eq!(from_las.time_s, from_csv.time_s);
    for curve in RigCurve::ALL {
        let bits = |l: &RigLog| {
            l.curve(curve)
                .map(|c| c.iter().map(|v| v.to_bits()).collect::<Vec<_>>())
        };
        assert_eq!(bits(&from_las), bits(&from_csv), "{curve:?}");
    }
    assert!(from_las.value(RigCurve::Torque, 5).is_nan());
    assert!(
        from_las.value(RigCurve::HookLoad, 5).is_finite(),
        "the other curves of the NULL row stay"
    );
    // The first data row is on line 18 of the LAS text.
    assert_eq!(from_las.row_origin[0], (0, 18));
    let options = synthetic_options();
    let run = |l: &RigLog| {
        monitor_log(
            &scenario,
            l,
            options,
            &JobContext::quiet(&AtomicBool::new(false)),
        )
    };
    let (a, b) = (run(&from_csv), run(&from_las));
    assert!(a.readings.len() >= 12, "{} readings", a.readings.len());
    assert_eq!(result_json(&a), result_json(&b));

    let iso_csv = "time,bit_depth_m,hook_load_kN\n2016-10-05T00:00:00Z,1000,800\n2016-10-05T00:00:10.5Z,1001,801\n";
    let iso_las = "~V\n VERS. 2.0 :\n WRAP. NO :\n~W\n NULL. -999.25 :\n~C\n TIME. : date-time\n BITDEP.M :\n HKLA.KN :\n~A\n2016-10-05T00:00:00Z 1000 800\n2016-10-05T00:00:10.5Z 1001 801\n";
    let (c, l) = (
        parse_rig_csv(iso_csv, "i.csv").unwrap(),
        parse_rig_las(iso_las, "i.las").unwrap(),
    );
    assert_eq!(c.time_s, l.time_s);
    assert_eq!(l.time_s[1] - l.time_s[0], 10.5);
    assert_eq!(l.curve(RigCurve::HookLoad), c.curve(RigCurve::HookLoad));
}

/// Item 3 and 8, hostile LAS time logs: each a clear error naming the file, the line and
/// what was expected; never a panic.
#[test]
fn hostile_las_rig_logs_are_refused_clearly() {
    use hotadvisor::measured::rig_log::parse_rig_las;
    let head = "~VERSION\n VERS. 2.0 :\n WRAP. NO :\n~WELL\n NULL. -999.25 :\n~CURVE\n TIME.S :\n BITDEP.M :\n HKLD.KN :\n";
    let data = |rows: &str| format!("{head}~A\n{rows}");
    let huge = format!("0 1000 {}\n", "9".repeat(2_000_000));
    let many = format!("0 {}\n", "1 ".repeat(500_000));
    let cases: Vec<(String, Vec<&str>)> = vec![
        (
            head.to_string(),
            vec!["bad.las, line 9", "no ~A (data) section"],
        ),
        (
            data("0 1000 800\n1 1000\n"),
            vec![
                "bad.las, line 12",
                "expected 3 values per row",
                "TIME, BITDEP, HKLD",
                "found 2",
            ],
        ),
        (
            data("0 1000 800\n1 1000 8x0\n"),
            vec!["bad.las, line 12", "`HKLD`", "finite number", "8x0"],
        ),
        (
            data("0 1000 800\n10 1000 800\n5 1000 800\n"),
            vec!["bad.las, line 13", "goes back"],
        ),
        (
            data("0 1000 800\n-999.25 1000 800\n"),
            vec!["bad.las, line 12", "`TIME`", "may not be NULL"],
        ),
        (
            data("0 1000 800\n00:15:00 1000 800\n"),
            vec!["bad.las, line 12", "`TIME`", "ISO 8601"],
        ),
        (data(&huge), vec!["bad.las, line 11", "`HKLD`", "…"]),
        (
            data(&many),
            vec![
                "bad.las, line 11",
                "expected 3 values per row",
                "found 500001",
            ],
        ),
        (
            head.replace("HKLD.KN", "HKLD.TON") + "~A\n0 1 1\n",
            vec!["bad.las, line 9", "`HKLD`", "unit `TON`", "kN"],
        ),
        (
            head.replace("TIME.S", "ETIM.FORTNIGHT") + "~A\n0 1 1\n",
            vec!["bad.las, line 7", "`ETIM`", "unit `FORTNIGHT`"],
        ),
        (
            head.replace("TIME.S", "DEPT.M") + "~A\n0 1 1\n",
            vec!["bad.las, line 6", "time curve `TIME`"],
        ),
        (
            data("0 1000 800\n~O other\n"),
            vec!["bad.las, line 12", "section after ~A"],
        ),
        (
            format!("~V\n {}\n", "X".repeat(100_000)),
            vec!["bad.las, line 2", "malformed ~V line", "…"],
        ),
    ];
    for (text, needles) in cases {
        let e = parse_rig_las(&text, "bad.las").unwrap_err().to_string();
        for needle in needles {
            assert!(
                e.contains(needle),
                "`{needle}` not in {}",
                &e[..e.len().min(300)]
            );
        }
        assert!(e.len() < 600, "a short message: {} bytes", e.len());
    }
    // Through the command: exit 2, the file and line named.
    let tmp = tempfile::tempdir().unwrap();
    let path = write_file(
        tmp.path(),
        "back.las",
        &data("0 1000 800\n10 1000 800\n5 1000 800\n"),
    );
    fails_with(
        tmp.path(),
        &[
            "monitor",
            &repo(F4).display().to_string(),
            "--log",
            path.to_str().unwrap(),
        ],
        &["back.las, line 13", "goes back"],
    );
}

/// Item 7: a growing CSV or LAS log followed by its appended bytes (in random-sized appends
/// that cut lines anywhere) gives the rows and the monitor result of reading the finished file
/// at once; a file that shrank or was replaced is read again from the start, with a note.
#[test]
fn following_appended_bytes_gives_the_one_shot_result() {
    use hotadvisor::measured::rig_log::RigLogFollower;
    use hotadvisor::monitor::Monitor;
    use std::io::Write;
    let (scenario, csv, las) = synthetic_texts(7);
    let options = synthetic_options();
    let tmp = tempfile::tempdir().unwrap();
    let stop = AtomicBool::new(false);
    for (name, text) in [("grow.csv", csv), ("grow.las", las)] {
        let path = tmp.path().join(name);
        let bytes = text.as_bytes();
        let mut at = bytes.len() / 5;
        std::fs::write(&path, &bytes[..at]).unwrap();
        let (mut follower, first) = RigLogFollower::open(&[path.clone()]).unwrap();
        let mut m = Monitor::new(&scenario, options);
        m.push(&first, 0..first.len());
        m.advance(false, &stop);
        let mut noise = Noise(11);
        let mut file = std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .unwrap();
        let mut polls = 0;
        while at < bytes.len() {
            let step = 1 + ((noise.next() + 1.0) * 900.0) as usize;
            let to = (at + step).min(bytes.len());
            file.write_all(&bytes[at..to]).unwrap();
            file.flush().unwrap();
            at = to;
            if let Some(update) = follower.poll().unwrap() {
                assert!(update.note.is_none(), "{:?}", update.note);
                m.push(&update.rows, 0..update.rows.len());
                m.advance(false, &stop);
                polls += 1;
            }
        }
        assert!(polls > 20, "{name}: {polls} polls");
        assert!(follower.poll().unwrap().is_none(), "{name}: nothing new");
        m.advance(true, &stop);
        let whole = read_rig_log(&[path.clone()]).unwrap();
        assert_eq!(m.log.time_s, whole.time_s, "{name}");
        assert_eq!(m.log.row_origin, whole.row_origin, "{name}");
        let once = monitor_log(&scenario, &whole, options, &JobContext::quiet(&stop));
        assert_eq!(
            hotadvisor::monitor::json::monitor_json(&m),
            hotadvisor::monitor::json::monitor_json(&once),
            "{name}"
        );
        // Cut to its first half: read again from the start, with a note.
        std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
        let update = follower.poll().unwrap().expect("an update");
        assert!(
            update.note.as_deref().unwrap().contains("shrank"),
            "{:?}",
            update.note
        );
        assert!(update.rows.len() < whole.len() && !update.rows.is_empty());
        // Replaced by another file (a rename over it): read again from the start.
        let other = tmp.path().join(format!("new-{name}"));
        std::fs::write(&other, bytes).unwrap();
        std::fs::rename(&other, &path).unwrap();
        let update = follower.poll().unwrap().expect("an update");
        assert!(
            update.note.as_deref().unwrap().contains("replaced"),
            "{:?}",
            update.note
        );
        assert_eq!(update.rows.time_s, whole.time_s);
    }
}

/// A free local port (bound, then released).
fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// Chromium's flags for a headless run in a test.
const HEADLESS: [&str; 5] = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--no-first-run",
    "--disable-background-networking",
];

/// A headless Chromium driven over the DevTools protocol on a pipe: with
/// `--remote-debugging-pipe` it reads commands on its fd 3 and writes replies and events on its
/// fd 4, each a JSON text ended by a NUL byte; a shell maps the two onto the child's stdin and
/// stdout. A watchdog kills the browser (by its id) if the test hangs on it for 120 s.
struct Devtools {
    child: std::process::Child,
    commands: std::process::ChildStdin,
    replies: std::io::BufReader<std::process::ChildStdout>,
    next_id: u64,
    done: Option<std::sync::mpsc::Sender<()>>,
    _profile: tempfile::TempDir,
}

impl Devtools {
    fn launch(chromium: &str) -> Devtools {
        let profile = tempfile::tempdir().unwrap();
        let mut child = std::process::Command::new("sh")
            .arg("-c")
            .arg("exec \"$0\" \"$@\" 3<&0 4>&1 1>/dev/null 0</dev/null")
            .arg(chromium)
            .args(HEADLESS)
            .arg("--remote-debugging-pipe")
            .arg(format!("--user-data-dir={}", profile.path().display()))
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let (done, watch) = std::sync::mpsc::channel::<()>();
        let pid = child.id().to_string();
        std::thread::spawn(move || {
            if watch.recv_timeout(std::time::Duration::from_secs(120))
                == Err(std::sync::mpsc::RecvTimeoutError::Timeout)
            {
                let _ = std::process::Command::new("kill")
                    .args(["-KILL", &pid])
                    .status();
            }
        });
        Devtools {
            commands: child.stdin.take().unwrap(),
            replies: std::io::BufReader::new(child.stdout.take().unwrap()),
            child,
            next_id: 1,
            done: Some(done),
            _profile: profile,
        }
    }

    /// Calls `method` (in `session`, else on the browser) and returns its result; events and
    /// other replies on the way are passed over.
    fn call(
        &mut self,
        session: Option<&str>,
        method: &str,
        params: serde_json::Value,
    ) -> serde_json::Value {
        use std::io::{BufRead, Write};
        let id = self.next_id;
        self.next_id += 1;
        let mut command = serde_json::json!({"id": id, "method": method, "params": params});
        if let Some(s) = session {
            command["sessionId"] = s.into();
        }
        self.commands
            .write_all(format!("{command}\0").as_bytes())
            .unwrap();
        self.commands.flush().unwrap();
        loop {
            let mut message = Vec::new();
            let n = self.replies.read_until(0, &mut message).unwrap();
            assert!(n > 0, "Chromium closed the DevTools pipe during {method}");
            message.pop();
            let reply: serde_json::Value = serde_json::from_slice(&message).unwrap();
            if reply["id"] == id {
                assert!(reply.get("error").is_none(), "{method}: {reply}");
                return reply["result"].clone();
            }
        }
    }
}

impl Drop for Devtools {
    fn drop(&mut self) {
        if let Some(done) = self.done.take() {
            let _ = done.send(());
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// During a replay the served page's event stream pushes a changing live part; in Chromium the
/// page's script swaps the pushed parts in (read twice over the DevTools protocol: more
/// updates and a later row count than the page was loaded with), and a screenshot is taken;
/// a second monitor on the same port is refused (exit 2); a client that goes away does not
/// stop the monitor.
#[test]
#[cfg_attr(no_chromium, ignore = "chromium not installed")]
fn served_page_pushes_updates_and_renders_in_chromium() {
    use std::io::{Read, Write};
    let tmp = tempfile::tempdir().unwrap();
    let port = free_port();
    let address = format!("127.0.0.1:{port}");
    let log = shared_data_dir().join("volve-witsml/f4");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_hotadvisor"))
        .arg("monitor")
        .arg(repo(F4))
        .arg("--log")
        .arg(&log)
        .args(["--replay", "10000", "--serve", &address, "--out"])
        .arg(tmp.path().join("out"))
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    let connect = || std::net::TcpStream::connect(&address);
    while connect().is_err() && started.elapsed().as_secs() < 30 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    // A raw event-stream client: two events with different contents, then it hangs up.
    let mut stream = connect().unwrap();
    stream
        .write_all(b"GET /events HTTP/1.1\r\nHost: x\r\n\r\n")
        .unwrap();
    stream
        .set_read_timeout(Some(std::time::Duration::from_secs(10)))
        .unwrap();
    let mut text = String::new();
    let mut buf = [0u8; 65536];
    while text.matches("\n\ndata: ").count() < 2 {
        let n = stream.read(&mut buf).unwrap();
        assert!(n > 0, "the event stream closed");
        text.push_str(&String::from_utf8_lossy(&buf[..n]));
    }
    assert!(text.starts_with("HTTP/1.1 200") && text.contains("text/event-stream"));
    let events: Vec<&str> = text.split("\n\ndata: ").skip(1).collect();
    assert_ne!(
        events[0], events[1],
        "the pushed live part changes as the replay goes on"
    );
    drop(stream);
    // The same port again: refused with exit 2.
    let second = std::process::Command::new(env!("CARGO_BIN_EXE_hotadvisor"))
        .arg("monitor")
        .arg(repo(F4))
        .arg("--log")
        .arg(&log)
        .args(["--serve", &address, "--out"])
        .arg(tmp.path().join("second"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&second.stderr);
    assert_eq!(second.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--serve") && stderr.contains("cannot listen"),
        "{stderr}"
    );
    // Chromium loads the page, and its script swaps in the pushed updates.
    let chromium = "/usr/bin/chromium";
    // In Chromium: the live part's update count and row count, read twice, against the row
    // count the page was loaded with.
    let mut browser = Devtools::launch(chromium);
    let target = browser.call(
        None,
        "Target.createTarget",
        serde_json::json!({"url": format!("http://{address}/")}),
    );
    let attached = browser.call(
        None,
        "Target.attachToTarget",
        serde_json::json!({"targetId": target["targetId"], "flatten": true}),
    );
    let session = attached["sessionId"].as_str().unwrap().to_string();
    // The header's row count (`#log-rows`, updated by the page's script with each live
    // part), the live part's row count, and the newest reading (the first row of the last
    // table, "Latest readings").
    let expression = "(() => { const l = document.getElementById('live'); \
        if (!l || document.readyState !== 'complete') return null; \
        const th = [...l.querySelectorAll('th')].find(t => t.textContent === 'rows'); \
        const header = document.getElementById('log-rows'); \
        const tables = l.querySelectorAll('table'); \
        const newest = tables.length ? tables[tables.length - 1].querySelector('tbody tr') : null; \
        return JSON.stringify({updates: Number(l.dataset.updates || 0), \
          live_rows: th ? Number(th.nextElementSibling.textContent) : null, \
          header_rows: header ? Number(header.textContent) : null, \
          newest: newest ? newest.textContent : null, \
          state: l.textContent.includes('Current state')}); })()";
    let mut sample = || -> Option<serde_json::Value> {
        let r = browser.call(
            Some(&session),
            "Runtime.evaluate",
            serde_json::json!({"expression": expression, "returnByValue": true}),
        );
        r["result"]["value"]
            .as_str()
            .map(|v| serde_json::from_str(v).unwrap())
    };
    let waited = std::time::Instant::now();
    let first = loop {
        match sample() {
            Some(v) if v["updates"].as_u64() >= Some(1) && v["newest"].is_string() => break v,
            _ if waited.elapsed().as_secs() > 30 => {
                panic!("the page did not show a live part with a reading in 30 s")
            }
            _ => std::thread::sleep(std::time::Duration::from_millis(200)),
        }
    };
    let number =
        |v: &serde_json::Value, k: &str| v[k].as_u64().unwrap_or_else(|| panic!("{k} in {v}"));
    // Read again (at least 2 s later) until the newest reading has moved, at most 30 s.
    let later = loop {
        std::thread::sleep(std::time::Duration::from_secs(2));
        let v = sample().expect("the page is still there");
        if v["newest"] != first["newest"] || waited.elapsed().as_secs() > 60 {
            break v;
        }
    };
    assert_eq!(later["state"], true, "{later}");
    assert!(
        number(&later, "updates") > number(&first, "updates"),
        "Chromium swapped in no further update: {first} then {later}"
    );
    assert!(
        number(&later, "live_rows") > number(&first, "live_rows"),
        "the live part in Chromium shows no later row count: {first} then {later}"
    );
    assert!(
        number(&later, "header_rows") > number(&first, "header_rows")
            && number(&later, "header_rows") == number(&later, "live_rows"),
        "the header's row count does not follow the table: {first} then {later}"
    );
    assert_ne!(
        later["newest"], first["newest"],
        "the newest reading did not move: {first} then {later}"
    );
    println!("Chromium: {first} then {later}");
    drop(browser);
    let browse = |extra: &[&str]| {
        let profile = tempfile::tempdir().unwrap();
        std::process::Command::new(chromium)
            .args(HEADLESS)
            // A served replay answers between its stands, so a request may wait for a stand's
            // re-plan (several under load): give the page up to 30 s to arrive.
            .args(["--hide-scrollbars", "--timeout=30000"])
            .arg(format!("--user-data-dir={}", profile.path().display()))
            .args(extra)
            .arg(format!("http://{address}/"))
            .output()
            .unwrap()
    };
    let png = tmp.path().join("live.png");
    browse(&[
        "--window-size=1200,2600",
        &format!("--screenshot={}", png.display()),
    ]);
    let shot = std::fs::read(&png).unwrap();
    assert!(
        shot.starts_with(b"\x89PNG") && shot.len() > 20_000,
        "{} bytes",
        shot.len()
    );
    if let Ok(dir) = std::env::var("HOTADVISOR_SCREENSHOT_DIR") {
        std::fs::copy(&png, std::path::Path::new(&dir).join("monitor-live.png")).unwrap();
    }
    assert!(
        child.try_wait().unwrap().is_none(),
        "the monitor stopped when a client left"
    );
    common::sigterm(&child);
    assert!(child.wait().unwrap().success());
    assert!(tmp.path().join("out/monitor.html").exists());
}

/// Item 5: the F-4 scenario records its string's time window (as `import witsml` writes it);
/// `calibrate friction-factor` and `validate` skip the trips made with another string by
/// default (trip 1: run 2, the tubing alone; trip 7: after the spear was released) and list
/// them with the reason; `--segments` overrides; `monitor` gives no factor outside the window.
#[test]
fn trips_made_with_another_string_are_skipped_by_default() {
    let tmp = tempfile::tempdir().unwrap();
    let scenario = f4();
    let window = scenario
        .operation
        .string_in_hole_s
        .expect("the window is in the scenario");
    assert_eq!(
        hotadvisor::time::format_iso8601(window.0),
        "2016-10-05T00:15:00Z"
    );
    assert_eq!(
        hotadvisor::time::format_iso8601(window.1),
        "2016-10-06T01:07:00Z"
    );
    let parts: Vec<String> = common::f4_gwdtime_parts()
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    let run = |command: &[&str], extra: &[&str], out: &str| {
        let mut cmd = hotadvisor(tmp.path());
        cmd.args(command)
            .arg(repo(F4))
            .arg("--measured")
            .args(&parts)
            .args(extra);
        cmd.arg("--out").arg(tmp.path().join(out));
        String::from_utf8_lossy(&common::succeed(&mut cmd).stdout).into_owned()
    };
    for command in [&["calibrate", "friction-factor"][..], &["validate"][..]] {
        let text = run(command, &[], command[0]);
        for trip in [
            "skipped trip 1 (trip_out): made with another string",
            "skipped trip 7 (trip_out): made with another string",
        ] {
            assert!(text.contains(trip), "{command:?}: `{trip}` not in {text}");
        }
        assert_eq!(
            text.matches("skipped trip").count(),
            2,
            "{command:?}: {text}"
        );
    }
    let text = run(
        &["calibrate", "friction-factor"],
        &["--segments", "1,2"],
        "chosen",
    );
    assert!(!text.contains("skipped trip"), "{text}");
    let m = monitored_f4(&scenario);
    let outside: Vec<_> = m
        .readings
        .iter()
        .filter(|r| r.raw.time_s < window.0 || r.raw.time_s > window.1)
        .collect();
    assert!(!outside.is_empty());
    assert!(outside.iter().all(|r| r.friction_factor.is_none()
        && r.reason.as_deref().unwrap_or("").contains("another string")));
}
