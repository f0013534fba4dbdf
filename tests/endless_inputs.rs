//! Issue 23 class 8: no hang on an endless input. Every input path of every command (the
//! scenario, its survey CSV, lab tables, measured and rig logs, points files, WITSML folders)
//! given a device that never ends (`/dev/zero`) or a FIFO nobody writes to is refused at once,
//! naming the path and what to give instead, exit 2 or 1, nothing written; a FIFO inside a
//! WITSML folder is passed over like any file that is not XML.

mod common;

use std::path::Path;
use std::time::Duration;

/// Runs `args` in `dir` with a 30 s bound (a hang fails the test instead of stalling it) and
/// returns the exit code and stderr.
fn run_bounded(dir: &Path, args: &[&str]) -> (Option<i32>, String) {
    let out = common::hotadvisor(dir)
        .args(args)
        .timeout(Duration::from_secs(30))
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn fifo(dir: &Path, name: &str) -> String {
    let path = dir.join(name);
    let made = std::process::Command::new("mkfifo")
        .arg(&path)
        .status()
        .unwrap();
    assert!(made.success(), "mkfifo {}", path.display());
    path.to_str().unwrap().to_string()
}

#[test]
fn devices_and_fifos_are_refused_at_once_by_every_reader() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let pipe = fifo(d, "pipe");
    let xx1 = common::WELL_XX1_TOML;
    let f4 = common::repo("scenarios/volve-f4-tubing-on-dp.toml");
    let f4 = f4.to_str().unwrap();
    let survey_on_a_device = common::write_file(
        d,
        "csv-survey.toml",
        &std::fs::read_to_string(common::repo("scenarios/volve-f5.toml"))
            .unwrap()
            .replace("csv = \"volve-f5-survey.csv\"", "csv = \"/dev/zero\""),
    );
    let sweep_out = d.join("s.jsonl");
    let cases: Vec<Vec<&str>> = vec![
        vec!["static", "/dev/zero"],
        vec!["simulate", &pipe],
        vec!["static", survey_on_a_device.to_str().unwrap()],
        vec!["calibrate", "dr", "/dev/zero"],
        vec!["calibrate", "empirical", &pipe],
        vec![
            "calibrate",
            "friction-factor",
            f4,
            "--measured",
            "/dev/zero",
            "--operation",
            "pickup",
        ],
        vec!["monitor", f4, "--log", "/dev/zero"],
        vec!["monitor", f4, "--log", &pipe],
        vec!["monitor", f4, "--log", &pipe, "--follow"],
        vec!["validate", f4, "--measured", &pipe],
        vec![
            "sweep",
            xx1,
            "--points",
            "/dev/zero",
            "-o",
            sweep_out.to_str().unwrap(),
        ],
    ];
    for args in &cases {
        let (code, stderr) = run_bounded(d, args);
        assert!(matches!(code, Some(1 | 2)), "{args:?}: {code:?} {stderr}");
        assert!(
            stderr.contains("not a regular file") && !stderr.contains("panicked"),
            "{args:?}: {stderr}"
        );
        assert!(
            !d.join("reports").exists() && !sweep_out.exists(),
            "{args:?} wrote"
        );
    }

    // A FIFO among a WITSML folder's files is not opened: the import reads the rest.
    let well = d.join("f4");
    std::fs::create_dir(&well).unwrap();
    for entry in std::fs::read_dir(common::shared_data_dir().join("volve-witsml/f4")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "xml") {
            std::fs::copy(&path, well.join(path.file_name().unwrap())).unwrap();
        }
    }
    fifo(&well, "zz-pipe.xml");
    let out = d.join("f4.toml");
    let (code, stderr) = run_bounded(
        d,
        &[
            "import",
            "witsml",
            well.to_str().unwrap(),
            "--at",
            "2016-10-05T07:00:00Z",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(code, Some(0), "{stderr}");
    assert!(out.exists());
}
