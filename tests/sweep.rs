//! Sweeps end to end: sharding, merging, resuming after a kill, thread-count determinism,
//! clean interruption and the bad-input errors (issue 5 item 2, issue 7).

mod common;

use assert_cmd::Command;
use hotadvisor::job::{JobContext, Progress, Termination};
use hotadvisor::sweep::{run_sweep, Grid, RunLength, Shard, SweepFile, SweepPlan};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// 12 points: 2 schemes × 2 amplitudes × 3 placements.
const GRID: &str = "amplitude=10kN;20kN,placement=100:400:3,scheme=dr+dahl;coulomb";
/// A very short run per point, so each point costs milliseconds.
const FAST: [&str; 4] = ["--settle", "0.3", "--averaging", "0.2"];

fn hot() -> Command {
    Command::cargo_bin("hotadvisor").expect("binary builds")
}

/// Runs `sweep` of `scenario` over `points` (`--grid …` or `--points FILE`) with short runs
/// into `dir/name`, plus `extra`; returns the output path.
fn sweep_of(scenario: &str, points: &[&str], dir: &Path, name: &str, extra: &[&str]) -> PathBuf {
    let out = dir.join(name);
    hot()
        .arg("sweep")
        .arg(scenario)
        .args(points)
        .args(FAST)
        .arg("-o")
        .arg(&out)
        .args(extra)
        .arg("-q")
        .assert()
        .success();
    out
}

/// Runs `sweep` of the reference well with the test grid and short runs, plus `extra`.
fn sweep(dir: &Path, name: &str, extra: &[&str]) -> PathBuf {
    sweep_of(common::WELL_XX1_TOML, &["--grid", GRID], dir, name, extra)
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn stderr_of(assert: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&assert.get_output().stderr).into_owned()
}

/// The command's stderr contains every one of `needles`.
fn assert_says(assert: &assert_cmd::assert::Assert, needles: &[&str]) {
    let stderr = stderr_of(assert);
    for needle in needles {
        assert!(stderr.contains(needle), "`{needle}` not in {stderr}");
    }
}

#[test]
fn union_of_shards_equals_the_unsharded_sweep_row_for_row() {
    let dir = tempfile::tempdir().unwrap();
    let all = sweep(dir.path(), "all.jsonl", &[]);
    let mut shards = Vec::new();
    for k in 1..=3 {
        let s = sweep(
            dir.path(),
            &format!("s{k}.jsonl"),
            &["--shard", &format!("{k}/3")],
        );
        let f = SweepFile::read(&s).unwrap();
        assert_eq!(f.rows.len(), 4);
        assert!(f.rows.iter().all(|l| l.row.index % 3 == k - 1));
        shards.push(s);
    }
    let merged = dir.path().join("merged.jsonl");
    hot()
        .arg("merge")
        .args(&shards)
        .arg("-o")
        .arg(&merged)
        .args(["--csv"])
        .arg(dir.path().join("merged.csv"))
        .assert()
        .success();
    let (a, m) = (read(&all), read(&merged));
    assert_eq!(a.lines().count(), 13);
    assert_eq!(
        a.lines().skip(1).collect::<Vec<_>>(),
        m.lines().skip(1).collect::<Vec<_>>(),
        "rows differ"
    );
    assert_eq!(
        a, m,
        "the merged file (header included) equals the unsharded sweep"
    );
    let csv = read(&dir.path().join("merged.csv"));
    assert_eq!(csv.lines().count(), 13);
    assert!(csv
        .starts_with("index,point_id,scheme,amplitude_N,frequency_Hz,placement_m,drag_reduction,"));
}

#[test]
fn thread_count_does_not_change_the_output() {
    let dir = tempfile::tempdir().unwrap();
    let csv1 = dir.path().join("t1.csv");
    let csv2 = dir.path().join("t2.csv");
    let one = sweep(
        dir.path(),
        "t1.jsonl",
        &["--threads", "1", "--csv", csv1.to_str().unwrap()],
    );
    let two = sweep(
        dir.path(),
        "t2.jsonl",
        &["--threads", "2", "--csv", csv2.to_str().unwrap()],
    );
    assert_eq!(read(&one), read(&two));
    assert_eq!(read(&csv1), read(&csv2));
}

#[test]
fn a_sweep_stopped_midway_and_resumed_gives_the_same_rows() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = common::well_xx1();
    let run = RunLength::Custom {
        settle_s: 0.3,
        averaging_s: 0.2,
    };
    let grid = Grid::factorial(GRID, &scenario).unwrap();
    let plan = SweepPlan::new(scenario, grid, Some(Shard { k: 1, n: 2 }), run).unwrap();
    let reference = dir.path().join("reference.jsonl");
    let never = AtomicBool::new(false);
    let quiet = JobContext::quiet(&never);
    let done = run_sweep(&plan, &reference, false, &quiet).unwrap();
    assert_eq!(
        (done.written, done.termination),
        (6, Termination::Completed)
    );

    // Stop after 2 rows (the Ctrl-C path), then cut the file mid-line (a hard kill).
    let path = dir.path().join("killed.jsonl");
    let stop = AtomicBool::new(false);
    let stop_after_two = |p: Progress<'_>| {
        if p.done == 2 {
            stop.store(true, Ordering::SeqCst);
        }
    };
    let first = run_sweep(
        &plan,
        &path,
        false,
        &JobContext::new(&stop, &stop_after_two),
    )
    .unwrap();
    assert!(
        first.termination.is_interrupted() && first.written == 2,
        "{first:?}"
    );
    let text = read(&path);
    assert!(text.ends_with('\n'));
    let next_row = read(&reference)
        .lines()
        .nth(first.written + 1)
        .unwrap()
        .to_string();
    std::fs::write(&path, format!("{text}{}", &next_row[..next_row.len() / 2])).unwrap();

    let resumed = run_sweep(&plan, &path, true, &quiet).unwrap();
    assert_eq!(resumed.already_present, first.written);
    assert_eq!(resumed.dropped_partial_line, Some(first.written + 2));
    assert_eq!(resumed.rows_in_file(), 6);
    assert_eq!(read(&path), read(&reference));
    // Resuming a complete sweep changes nothing.
    let again = run_sweep(&plan, &path, true, &quiet).unwrap();
    assert_eq!((again.already_present, again.written), (6, 0));
    assert_eq!(read(&path), read(&reference));
}

#[test]
fn sigterm_stops_cleanly_with_whole_lines_and_resume_completes() {
    let dir = tempfile::tempdir().unwrap();
    let grid = "amplitude=10kN;20kN;30kN,placement=100:800:8";
    let args = |out: &Path| {
        let mut c = std::process::Command::new(assert_cmd::cargo::cargo_bin("hotadvisor"));
        c.arg("sweep")
            .arg(common::WELL_XX1_TOML)
            .args([
                "--grid",
                grid,
                "--settle",
                "4",
                "--averaging",
                "1",
                "-q",
                "-o",
            ])
            .arg(out);
        c
    };
    let out = dir.path().join("term.jsonl");
    let child = args(&out)
        .args(["--threads", "1"])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while read_lines(&out) < 3 && start.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(5));
    }
    let stderr = common::interrupted(child);
    assert!(
        stderr.contains("of 24 points written to") && stderr.contains("--resume"),
        "{stderr}"
    );
    let text = read(&out);
    assert!(text.ends_with('\n'));
    let rows = SweepFile::read(&out).unwrap();
    assert!(
        rows.dropped_partial_line.is_none() && rows.rows.len() >= 2 && rows.rows.len() < 24,
        "{} rows",
        rows.rows.len()
    );

    let status = args(&out).arg("--resume").status().unwrap();
    assert!(status.success());
    let reference = dir.path().join("reference.jsonl");
    assert!(args(&reference).status().unwrap().success());
    assert_eq!(read(&out), read(&reference));
}

fn read_lines(path: &Path) -> usize {
    std::fs::read_to_string(path).map_or(0, |t| t.matches('\n').count())
}

#[test]
fn bad_sweep_inputs_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.jsonl");
    let run = |extra: &[&str]| {
        hot()
            .arg("sweep")
            .arg(common::WELL_XX1_TOML)
            .args(FAST)
            .arg("-o")
            .arg(&out)
            .args(extra)
            .assert()
    };
    let a = run(&["--grid", GRID, "--shard", "3/7"]).code(2);
    assert!(stderr_of(&a).contains("--shard: 3/7: the grid has 12 points, which 7 shards do not divide; use a divisor of 12 (1, 2, 3, 4, 6, 12)"), "{}", stderr_of(&a));
    let a = run(&["--grid", "amplitude=10kN:5kN:3"]).code(2);
    assert!(stderr_of(&a).contains("--grid: amplitude: a range needs start < stop"));
    assert!(!out.exists(), "nothing written on a usage error");
    run(&["--grid", GRID, "--shard", "1/2"]).success();
    let a = run(&["--grid", GRID, "--shard", "1/2"]).code(1);
    assert!(stderr_of(&a).contains("s.jsonl: the file already exists: pass --resume"));
    let a = run(&["--grid", GRID, "--shard", "2/2", "--resume"]).code(1);
    assert!(stderr_of(&a).contains("s.jsonl line 1: cannot resume: the file is from a different sweep (shard differs: 2/2 against 1/2"), "{}", stderr_of(&a));
    let before = read(&out);
    run(&["--grid", "amplitude=10kN;30kN", "--resume"]).code(1);
    assert_eq!(read(&out), before, "a refused resume leaves the file alone");
}

#[test]
fn merge_refuses_other_sweeps_and_reports_missing_and_duplicate_points() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let s1 = sweep(d, "s1.jsonl", &["--shard", "1/2"]);
    let s2 = sweep(d, "s2.jsonl", &["--shard", "2/2"]);
    let out = d.join("merged.jsonl");
    let merge = |inputs: &[&Path], extra: &[&str]| {
        hot()
            .arg("merge")
            .args(inputs)
            .arg("-o")
            .arg(&out)
            .args(extra)
            .assert()
    };

    // Another scenario (same well, different file hash).
    let other = d.join("other.toml");
    std::fs::write(
        &other,
        read(Path::new(common::WELL_XX1_TOML))
            .replace("description = \"", "description = \"copy: "),
    )
    .unwrap();
    let o2 = sweep_of(
        other.to_str().unwrap(),
        &["--grid", GRID],
        d,
        "o2.jsonl",
        &["--shard", "2/2"],
    );
    let a = merge(&[&s1, &o2], &[]).code(1);
    assert_says(
        &a,
        &[
            "o2.jsonl line 1: not from the same sweep as",
            "scenario sha256 differs",
        ],
    );
    // Another grid.
    let g = sweep_of(
        common::WELL_XX1_TOML,
        &["--grid", "amplitude=10kN;30kN"],
        d,
        "g.jsonl",
        &[],
    );
    let a = merge(&[&s1, &g], &[]).code(1);
    assert_says(
        &a,
        &["g.jsonl line 1: not from the same sweep", "grid id differs"],
    );
    // Missing points.
    let a = merge(&[&s1], &[]).code(1);
    assert_says(&a, &["6 of 12 points are missing: 1, 3, 5, 7, 9, 11"]);
    assert!(!out.exists(), "no output on error");
    merge(&[&s1], &["--allow-missing"]).success();
    assert_eq!(SweepFile::read(&out).unwrap().rows.len(), 6);
    // Identical duplicates are dropped with a note.
    let a = merge(&[&s1, &s2, &s1], &[]).success();
    assert!(stderr_of(&a).contains("dropped 6 duplicate row(s) with identical results"));
    assert_eq!(SweepFile::read(&out).unwrap().rows.len(), 12);
    // Conflicting duplicates are an error.
    let c = d.join("conflict.jsonl");
    let text = read(&s2);
    let line = text.lines().nth(1).unwrap();
    let changed = line.replacen("\"drag_reduction\":0.", "\"drag_reduction\":0.9", 1);
    assert_ne!(line, changed);
    std::fs::write(&c, text.replacen(line, &changed, 1)).unwrap();
    std::fs::remove_file(&out).unwrap();
    let a = merge(&[&s1, &s2, &c], &[]).code(1);
    assert_says(
        &a,
        &["conflicting results for point 1", "s2.jsonl line 2 and"],
    );
    assert!(!out.exists());
    // A partial last line (hard kill) is dropped with a note, and its point is missing.
    let p = d.join("partial.jsonl");
    std::fs::write(&p, &text[..text.len() - 30]).unwrap();
    let a = merge(&[&s1, &p], &[]).code(1);
    assert_says(
        &a,
        &[
            "partial.jsonl: dropped the partial last line 7",
            "1 of 12 points are missing: 11",
        ],
    );
    // Garbage in the middle of a file names the line.
    std::fs::write(&p, text.replacen(line, "{not json", 1)).unwrap();
    assert!(stderr_of(&merge(&[&s1, &p], &[]).code(1))
        .contains("partial.jsonl line 2: not a sweep row"));
}

#[test]
fn history_and_trend_chart() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let s = sweep(d, "s.jsonl", &[]);
    let history = d.join("history.jsonl");
    let merge_into_history = |extra: &[&str]| {
        hot()
            .arg("merge")
            .arg(&s)
            .arg("-o")
            .arg(d.join("m.jsonl"))
            .arg("--history")
            .arg(&history)
            .args(extra)
            .assert()
    };
    for date in ["2026-01-03", "2026-01-01"] {
        merge_into_history(&["--date", date, "--label", "abc", "-q"]).success();
    }
    assert_eq!(read(&history).lines().count(), 2);
    let a = hot().arg("sweep-trend").arg(&history).assert().success();
    let stdout = String::from_utf8_lossy(&a.get_output().stdout).into_owned();
    assert!(
        stdout.contains("2026-01-01") && stdout.contains("coulomb"),
        "{stdout}"
    );
    let svg = read(&d.join("trend.svg"));
    roxmltree::Document::parse(&svg).expect("SVG parses");
    assert!(
        svg.contains("best DR, dr+dahl (%)") && svg.contains("points=2"),
        "desc lists both sweeps"
    );
    let a = merge_into_history(&["--date", "2026-02-30"]).code(2);
    assert_says(&a, &["--date: expected YYYY-MM-DD"]);
}

#[test]
fn listed_points_sweep_keeps_the_file_order() {
    let dir = tempfile::tempdir().unwrap();
    let points = common::write_file(
        dir.path(),
        "points.csv",
        "scheme,amplitude_N,placement_m\ncoulomb,20kN,300\ndr+dahl,10000,100\ncoulomb,20kN,9999\n",
    );
    let out = sweep_of(
        common::WELL_XX1_TOML,
        &["--points", points.to_str().unwrap()],
        dir.path(),
        "listed.jsonl",
        &[],
    );
    let f = SweepFile::read(&out).unwrap();
    let rows: Vec<_> = f
        .rows
        .iter()
        .map(|l| (l.row.scheme.as_str(), l.row.placement_m))
        .collect();
    assert_eq!(
        rows,
        vec![("coulomb", 300.0), ("dr+dahl", 100.0), ("coulomb", 9999.0)]
    );
    assert!(
        f.rows[2].row.error.is_some(),
        "an impossible placement is a row with an error, not a failed sweep"
    );
    assert!(f.header.unwrap().grid.starts_with("listed: 3 points"));
}
