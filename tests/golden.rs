//! Golden outputs: the JSON of `static`, `simulate`, `optimize`, `sweep`, `compare`, `plan`,
//! `modes`, `validate` and `calibrate` (dr, empirical, dahl, friction-factor) on the reference
//! scenarios, pinned byte for byte in `tests/golden/<case>.json` (issue 11, first "Done when"
//! item: the layer refactor must leave every one of them unchanged).
//!
//! Each case runs the built binary with `--threads 2` (results do not depend on the thread
//! count) and cheap settings. Before comparing, the output is normalised: the wall times
//! (`wall_s`, the only timing key in these outputs; physics times such as `dt_s`, `duration_s`
//! or `averaging_s` are kept) and the tool version (`tool_version`) are removed, and the
//! shared-data folder, the repository root and the run's temporary folder are replaced by
//! `<data>`, `<repo>` and `<tmp>` in every string. Every physics number is kept; objects are
//! written with their keys sorted, so the text is independent of serde_json's map order.
//!
//! Kernel path: the fast dynamics kernels give bit-identical results on the AVX-512 and AVX2
//! paths (`HOTADVISOR_SIMD=avx2` forces the latter), so these files hold on either; the baseline
//! SSE2 path (no fused multiply-add, `HOTADVISOR_SIMD=baseline`) agrees only to round-off and
//! fails this test (9 of the cases differ, e.g. the `dr` simulation's DR in the fifth digit: its
//! stick-slip amplifies the round-off). The files were written on an AVX-512 machine, the kind
//! CI runs on.
//!
//! To accept an intended change, rewrite the files and review the diff before committing:
//!
//!     HOTADVISOR_UPDATE_GOLDEN=1 cargo test --release --test golden
//!
//! Without the variable a mismatch fails with the case name, the first differing line and the
//! path of the new output (under the target folder) to diff against the golden file.

mod common;

use common::{hotadvisor, json_stdout, repo, shared_data_dir};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// The environment variable that makes the test rewrite the golden files.
const UPDATE: &str = "HOTADVISOR_UPDATE_GOLDEN";

/// Where a case's JSON comes from.
enum Output {
    /// `--json -` (added to the command line) on stdout.
    Stdout,
    /// A JSON-lines file the command writes in the temporary folder, read as an array.
    JsonLines(&'static str),
}

/// One golden case: its file name and its command line (split at spaces), with `{repo}`,
/// `{data}` and `{tmp}` standing for the repository root, the shared data folder and the run's
/// temporary folder, and `{f4-log}` for the four parts of the Volve F-4 GwdTime log.
struct Case {
    name: &'static str,
    command: &'static str,
    output: Output,
}

/// A case whose JSON is its stdout.
const fn stdout(name: &'static str, command: &'static str) -> Case {
    Case {
        name,
        command,
        output: Output::Stdout,
    }
}

/// The argument that stands for the Volve F-4 GwdTime log, as the README's "Real well data"
/// section reads it.
const F4_LOG: &str = "{f4-log}";
const F4_PARTS: [&str; 4] = [
    "{data}/volve-witsml/f4/log-gwdtime-1.xml",
    "{data}/volve-witsml/f4/log-gwdtime-2.xml",
    "{data}/volve-witsml/f4/log-gwdtime-3.xml",
    "{data}/volve-witsml/f4/log-gwdtime-4.xml",
];

const CASES: &[Case] = &[
    stdout("static-well-xx1", "static {repo}/scenarios/well-xx1.toml"),
    stdout("static-volve-f5", "static {repo}/scenarios/volve-f5.toml"),
    stdout(
        "simulate-well-xx1-dr-dahl",
        "simulate {repo}/scenarios/well-xx1.toml --duration 4",
    ),
    stdout(
        "simulate-well-xx1-coulomb",
        "simulate {repo}/scenarios/well-xx1.toml --duration 4 --scheme coulomb",
    ),
    stdout(
        "simulate-well-xx1-dr",
        "simulate {repo}/scenarios/well-xx1.toml --duration 4 --scheme dr",
    ),
    stdout(
        "simulate-well-xx1-dahl-force-bit-pair",
        "simulate {repo}/scenarios/well-xx1.toml --duration 4 --scheme dahl --bit force \
         --excitation pair",
    ),
    stdout(
        "simulate-well-xx1-dr-empirical",
        "simulate {repo}/scenarios/well-xx1.toml --scheme dr+empirical --amplitude 20kN \
         --frequency 15 --placement 400 --duration 4",
    ),
    stdout(
        "simulate-well-xx1-reduced",
        "simulate {repo}/scenarios/well-xx1.toml --reduced",
    ),
    stdout(
        "simulate-volve-f5",
        "simulate {repo}/scenarios/volve-f5.toml --duration 4",
    ),
    stdout(
        "optimize-well-xx1",
        "optimize {repo}/scenarios/well-xx1.toml --budget 24 --no-extras --free-box",
    ),
    Case {
        name: "sweep-well-xx1",
        command: "sweep {repo}/scenarios/well-xx1.toml \
                  --grid amplitude=10kN;20kN,placement=100:400:2,scheme=dr+dahl;coulomb \
                  --settle 0.3 --averaging 0.2 -o {tmp}/sweep.jsonl -q",
        output: Output::JsonLines("sweep.jsonl"),
    },
    stdout(
        "compare-well-xx1-bhas",
        "compare {repo}/scenarios/well-xx1-bhas.toml --budget 8",
    ),
    stdout(
        "compare-well-xx1-bhas-at",
        "compare {repo}/scenarios/well-xx1-bhas.toml \
         --at amplitude=20kN,frequency=15,placement=400",
    ),
    stdout(
        "plan-well-xx1",
        "plan {repo}/scenarios/well-xx1.toml --depths 3 --budget 12 --free-box",
    ),
    stdout("modes-well-xx1", "modes {repo}/scenarios/well-xx1.toml"),
    stdout(
        "calibrate-dr",
        "calibrate dr {data}/lab-sliding-friction.csv",
    ),
    stdout(
        "calibrate-empirical",
        "calibrate empirical {data}/lab-vibration-friction.csv",
    ),
    stdout(
        "calibrate-dahl",
        "calibrate dahl {data}/lab-vibration-friction.csv",
    ),
    stdout(
        "calibrate-friction-factor-f4-held",
        "calibrate friction-factor {repo}/scenarios/volve-f4-tubing-on-dp.toml \
         --measured {f4-log} --segments 2,3,4,5,6 --block-weight 659.4kN",
    ),
    stdout(
        "calibrate-friction-factor-f4-fit-block-weight",
        "calibrate friction-factor {repo}/scenarios/volve-f4-tubing-on-dp.toml \
         --measured {f4-log} --segments 2,3,4,5,6 --fit-block-weight",
    ),
    stdout(
        "calibrate-friction-factor-f4-efficiency",
        "calibrate friction-factor {repo}/scenarios/volve-f4-tubing-on-dp.toml \
         --measured {f4-log} --segments 2,3,4,5,6 --block-weight 659.4kN --efficiency fit",
    ),
    stdout(
        "validate-f4",
        "validate {repo}/scenarios/volve-f4-tubing-on-dp.toml --measured {f4-log} \
         --segments 2,3,4,5,6",
    ),
];

/// The folder of the golden files.
fn golden_dir() -> PathBuf {
    repo("tests/golden")
}

/// The folders a case sees and their names, most specific first (the data folder may lie
/// inside the repository): `{name}` in a case's arguments, `<name>` in its normalised output.
fn folders(tmp: &Path) -> [(String, &'static str); 3] {
    [
        (shared_data_dir().display().to_string(), "data"),
        (tmp.display().to_string(), "tmp"),
        (env!("CARGO_MANIFEST_DIR").to_string(), "repo"),
    ]
}

/// The case's command line: `--threads 2`, then its arguments with the folders filled in,
/// `F4_LOG` expanded to the log's parts, and `--json -` for a stdout case.
fn command_line(case: &Case, tmp: &Path) -> Vec<String> {
    let fill = |arg: &str| {
        folders(tmp)
            .iter()
            .fold(arg.to_string(), |arg, (path, name)| {
                arg.replace(&format!("{{{name}}}"), path)
            })
    };
    let mut args = vec!["--threads".to_string(), "2".to_string()];
    for arg in case.command.split_whitespace() {
        match arg {
            F4_LOG => args.extend(F4_PARTS.iter().map(|part| fill(part))),
            _ => args.push(fill(arg)),
        }
    }
    if matches!(case.output, Output::Stdout) {
        args.extend(["--json".to_string(), "-".to_string()]);
    }
    args
}

/// The JSON a case produces, normalised.
fn run_case(case: &Case) -> Value {
    let tmp = tempfile::tempdir().unwrap();
    eprintln!("golden case {}", case.name);
    let mut cmd = hotadvisor(tmp.path());
    cmd.args(command_line(case, tmp.path()));
    let value = match case.output {
        Output::Stdout => json_stdout(&mut cmd),
        Output::JsonLines(file) => {
            let run = cmd.output().unwrap();
            assert!(
                run.status.success(),
                "{}: {}",
                case.name,
                String::from_utf8_lossy(&run.stderr)
            );
            let text = std::fs::read_to_string(tmp.path().join(file)).unwrap();
            Value::Array(
                text.lines()
                    .map(|line| serde_json::from_str(line).unwrap())
                    .collect(),
            )
        }
    };
    normalise(value, &folders(tmp.path()))
}

/// Drops the timing and version keys, replaces the folders by placeholders, sorts the keys.
fn normalise(value: Value, folders: &[(String, &str)]) -> Value {
    match value {
        Value::Object(map) => {
            let mut entries: Vec<(String, Value)> = map
                .into_iter()
                .filter(|(key, _)| key != "wall_s" && key != "tool_version")
                .map(|(key, v)| (key, normalise(v, folders)))
                .collect();
            entries.sort_by(|a, b| a.0.cmp(&b.0));
            Value::Object(entries.into_iter().collect())
        }
        Value::Array(items) => {
            Value::Array(items.into_iter().map(|v| normalise(v, folders)).collect())
        }
        Value::String(text) => Value::String(folders.iter().fold(text, |text, (path, name)| {
            text.replace(path.as_str(), &format!("<{name}>"))
        })),
        other => other,
    }
}

/// Where `expected` and `actual` first differ: line number and both lines, with context.
fn first_difference(expected: &str, actual: &str) -> String {
    let (e, a): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    let line = (0..e.len().max(a.len()))
        .find(|&i| e.get(i) != a.get(i))
        .unwrap_or(0);
    let context = line.saturating_sub(3)..line;
    let mut out = format!("first difference at line {}:\n", line + 1);
    for i in context {
        out += &format!("    {:>6}   {}\n", i + 1, e[i]);
    }
    out += &format!(
        "  - {:>6}   {}\n",
        line + 1,
        e.get(line).unwrap_or(&"<end of file>")
    );
    out += &format!(
        "  + {:>6}   {}\n",
        line + 1,
        a.get(line).unwrap_or(&"<end of file>")
    );
    out
}

#[test]
fn outputs_match_the_golden_files() {
    let update = std::env::var_os(UPDATE).is_some_and(|v| v == "1");
    let new_dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("golden");
    std::fs::create_dir_all(&new_dir).unwrap();
    let mut failures = Vec::new();
    for case in CASES {
        let text = serde_json::to_string_pretty(&run_case(case)).unwrap() + "\n";
        let golden = golden_dir().join(format!("{}.json", case.name));
        if update {
            std::fs::write(&golden, &text).unwrap();
            continue;
        }
        let Ok(expected) = std::fs::read_to_string(&golden) else {
            failures.push(format!(
                "case {}: {} is missing",
                case.name,
                golden.display()
            ));
            continue;
        };
        if expected != text {
            let new = new_dir.join(format!("{}.json", case.name));
            std::fs::write(&new, &text).unwrap();
            failures.push(format!(
                "case {}: output differs from {}\n{}  new output: {} (diff -u the two files)",
                case.name,
                golden.display(),
                first_difference(&expected, &text),
                new.display()
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} golden cases differ:\n\n{}\n\nIf the change is intended, rewrite the files \
         with `{UPDATE}=1 cargo test --release --test golden` and review the diff.",
        failures.len(),
        CASES.len(),
        failures.join("\n\n")
    );
}

#[test]
fn every_golden_file_has_a_case() {
    let names: Vec<String> = CASES.iter().map(|c| format!("{}.json", c.name)).collect();
    let orphans: Vec<String> = std::fs::read_dir(golden_dir())
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|file| !names.contains(file))
        .collect();
    assert!(
        orphans.is_empty(),
        "tests/golden/ has files no case writes (delete them): {orphans:?}"
    );
}
