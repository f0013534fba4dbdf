//! Issue 14, hardening round 2: one test per class of hostile input that used to get through
//! (the command-line cases are in `tests/corpus/EXPECTATIONS.toml`; these check what the
//! corpus cannot: results equal to the clean file's, files left unwritten).

mod common;

use assert_cmd::Command;
use hotadvisor::calibrate::parse_sliding_lab;
use hotadvisor::measured::{parse_csv as parse_log_csv, parse_las};
use hotadvisor::survey::{parse_csv, LengthUnit};
use hotadvisor::sweep::Grid;
use std::path::Path;

const CLEAN_SURVEY: &str = "md,inc,azi\n0,0,0\n1000,0,0\n2880,90,0\n3500,90,0\n";

fn hotadvisor() -> Command {
    Command::cargo_bin("hotadvisor").expect("binary")
}

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Class 1: a decimal-comma survey in a comma-separated file is an error naming the line, not
/// a vertical well; the legal decimal-comma form (semicolon-separated) reads exactly as the
/// clean file.
#[test]
fn survey_rows_must_match_the_header() {
    let decimal_commas = "md,inc,azi\n0,0,0,0,0,0\n1000,0,0,0,0,0\n2880,0,90,000000,0,0\n";
    let e = parse_csv(decimal_commas, "w.csv", LengthUnit::Metre)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("w.csv, line 2: the row has 6 fields but the header (line 1) has 3")
            && e.contains("decimal comma"),
        "{e}"
    );
    let clean = parse_csv(CLEAN_SURVEY, "w.csv", LengthUnit::Metre).unwrap();
    let semicolons = CLEAN_SURVEY
        .replace(',', ";")
        .replace("2880;90", "2880,0;90,0");
    let legal = parse_csv(&semicolons, "w.csv", LengthUnit::Metre).unwrap();
    assert_eq!(legal, clean);
    // A comment line above a bad row does not shift the line number.
    let e = parse_csv(
        "# survey\nmd,inc,azi\n0,0,0\n# note\n1000,0\n",
        "w.csv",
        LengthUnit::Metre,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("w.csv, line 5: the row has 2 fields but the header (line 2) has 3"),
        "{e}"
    );
}

/// Class 1 in the other readers: lab tables, measured CSV, LAS (wrapped rows stay legal, a
/// wrapped row that ends mid-line is an error), sweep points files.
#[test]
fn every_table_reader_checks_the_row_width() {
    let e = parse_sliding_lab("normal_load_N,velocity_mm_s,cosf\n20,0,3,0.3\n", "lab.csv")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("lab.csv, line 2: the row has 4 fields but the header (line 1) has 3"),
        "{e}"
    );
    let e = parse_log_csv("md_m,hook_load_kN\n100,1\n200,1,5\n", "log.csv")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("log.csv, line 3") && e.contains("the row has 3 fields but the header"),
        "{e}"
    );

    let header = |wrap: &str| {
        format!("~VERSION INFORMATION\n VERS. 2.0 :\n WRAP. {wrap} :\n~WELL INFORMATION\n NULL. -999.25 :\n~CURVE INFORMATION\n DEPT.M :\n HKLD.KN :\n ROP.M/H :\n~A\n")
    };
    let flat = parse_las(&(header("NO") + "3000 120 12\n3050 119 12\n"), "flat.las").unwrap();
    let wrapped = parse_las(
        &(header("YES") + "3000\n120 12\n3050\n119 12\n"),
        "wrapped.las",
    )
    .unwrap();
    let values = |log: &hotadvisor::measured::MeasuredLog| {
        log.points
            .iter()
            .map(|p| (p.md_m, p.hook_load_n))
            .collect::<Vec<_>>()
    };
    assert_eq!(values(&wrapped), values(&flat));
    // One value missing from the first wrapped row: the second row's depth would become its
    // ROP and every later value would shift.
    let e = parse_las(
        &(header("YES") + "3000\n120\n3050\n119 12\n12\n"),
        "wrapped.las",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("wrapped.las, line 14") && e.contains("index value alone on a line"),
        "{e}"
    );

    let dir = tempfile::tempdir().unwrap();
    let points = dir.path().join("points.csv");
    std::fs::write(&points, "placement_m,amplitude_N\n100,20kN\n200,20,5kN\n").unwrap();
    let e = Grid::listed(&points, &common::well_xx1())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("points.csv, line 3: the row has 3 fields but the header (line 1) has 2"),
        "{e}"
    );
    // Comment lines do not shift the line numbers.
    std::fs::write(&points, "# listed\nplacement_m\n100\n# note\nabc\n").unwrap();
    let e = Grid::listed(&points, &common::well_xx1())
        .unwrap_err()
        .to_string();
    assert!(e.contains("points.csv line 5: column placement_m"), "{e}");
}

/// Class 2: a grid whose counts are each within their limit but whose product is not is
/// refused before the points are made.
#[test]
fn grid_size_is_bounded_before_allocation() {
    let s = common::well_xx1();
    let e = Grid::factorial(
        "scheme=coulomb;dr;dahl;dr+dahl,amplitude=1:2:100000,frequency=1:2:100000,placement=1:2:100000",
        &s,
    )
    .unwrap_err();
    assert!(e.is_usage());
    assert!(
        e.to_string()
            .contains("4 × 100000 × 100000 × 100000 points"),
        "{e}"
    );
    let at_limit = Grid::factorial("amplitude=1:2:1000,placement=1:2:1000", &s).unwrap();
    assert_eq!(at_limit.len(), hotadvisor::limits::SWEEP_POINTS.max);
}

/// Class 3: a duration that is not a whole number of periods says what was run.
#[test]
fn rounded_duration_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let out = common::succeed(
        hotadvisor()
            .args([
                "simulate",
                "scenarios/well-xx1.toml",
                "--duration",
                "0.2",
                "--out",
            ])
            .arg(dir.path())
            .current_dir(env!("CARGO_MANIFEST_DIR")),
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("--duration 0.2 s rounded up to 0.25 s") && text.contains("0.25 s simulated"),
        "{text}"
    );
}

fn corpus(file: &str) -> String {
    common::repo("tests/corpus/sweep")
        .join(file)
        .display()
        .to_string()
}

fn merge(args: &[&str]) -> std::process::Output {
    let mut all = vec![
        "merge".to_string(),
        corpus("shard-1.jsonl"),
        corpus("shard-2.jsonl"),
    ];
    all.extend(args.iter().map(|a| a.to_string()));
    hotadvisor().args(&all).output().unwrap()
}

/// Class 4: `merge` writes --output, --csv and --history all or none.
#[test]
fn merge_writes_every_output_or_none() {
    let dir = tempfile::tempdir().unwrap();
    let merged = dir.path().join("merged.jsonl");
    let csv = dir.path().join("merged.csv");
    let history = dir.path().join("history.jsonl");
    let p = |path: &Path| path.display().to_string();

    // A --csv path that is a directory: refused before any shard is read (issue 23), so the
    // merged file is not written either.
    let out = merge(&["-o", &p(&merged), "--csv", &p(dir.path())]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("that is a folder"),
        "{}",
        stderr(&out)
    );
    assert!(!merged.exists());

    // A corrupt history: neither the merged file nor the CSV is written.
    std::fs::write(&history, "not a history line\n").unwrap();
    let args = [
        "-o",
        &p(&merged),
        "--csv",
        &p(&csv),
        "--history",
        &p(&history),
    ];
    let out = merge(&args);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("history.jsonl line 1"),
        "{}",
        stderr(&out)
    );
    assert!(!merged.exists() && !csv.exists());
    assert_eq!(
        std::fs::read_to_string(&history).unwrap(),
        "not a history line\n"
    );

    // All good: all three are written, and no temp file is left.
    std::fs::remove_file(&history).unwrap();
    let out = merge(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(merged.exists() && csv.exists() && history.exists());
    let names = common::file_names(dir.path());
    assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
}

/// Loads and lengths given as flags: a negative value reaches the flag's own check (not clap's
/// "unexpected argument"), and a hook or block load above any rig's capacity is refused.
#[test]
fn negative_and_absurd_loads_name_their_flag() {
    let dir = tempfile::tempdir().unwrap();
    let f4 = common::repo("scenarios/volve-f4-tubing-on-dp.toml");
    let f4 = f4.to_str().unwrap();
    let witsml = common::shared_data_dir().join("volve-witsml/f4");
    let log = witsml.join("log-gwdtime-1.xml");
    let log = log.to_str().unwrap();
    let out = dir.path().join("x.toml");
    let fit = ["calibrate", "friction-factor", f4, "--measured", log];
    for (args, needle) in [
        (
            [&fit[..], &["--block-weight", "-5kN"]].concat(),
            "--block-weight",
        ),
        (
            [&fit[..], &["--block-weight", "1e30kN"]].concat(),
            "no rig lifts more",
        ),
        ([&fit[..], &["--bin-width", "-3"]].concat(), "--bin-width"),
        (
            vec![
                "import",
                "witsml",
                witsml.to_str().unwrap(),
                "--at",
                "2016-10-05T07:00:00Z",
                "--block-weight",
                "1e9kN",
                "--out",
                out.to_str().unwrap(),
            ],
            "no rig lifts more",
        ),
    ] {
        common::fails_with(dir.path(), &args, &[needle]);
        assert!(!out.exists(), "{args:?} wrote the scenario");
    }
}
