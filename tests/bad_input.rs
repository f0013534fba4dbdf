//! The bad-input corpus (issue 7): every malformed or hostile input in `tests/corpus/` must
//! give a clear error and a non-zero exit, never a panic or a hang, and leave no half-written
//! report file. The cases (command, expected message substrings) are listed in
//! `tests/corpus/EXPECTATIONS.toml`.

use assert_cmd::Command;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Longest a single case may run before it counts as a hang.
const TIMEOUT: Duration = Duration::from_secs(20);

/// Exit code of a Rust panic in `main`.
const PANIC_EXIT_CODE: i32 = 101;

/// `tests/corpus/EXPECTATIONS.toml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Expectations {
    case: Vec<Case>,
}

/// One corpus case.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    /// `group/name`, for messages.
    name: String,
    /// Why the case exists (shown when it fails).
    note: Option<String>,
    /// Arguments of `hotadvisor`; `{corpus}` and `{tmp}` are substituted.
    args: Vec<String>,
    /// Substrings stderr must contain.
    #[serde(default)]
    expect: Vec<String>,
    /// Exact exit code, when it matters (2 = usage error).
    code: Option<i32>,
    /// A control that must succeed.
    #[serde(default)]
    success: bool,
}

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus")
}

fn expectations() -> Expectations {
    let path = corpus_dir().join("EXPECTATIONS.toml");
    let text = std::fs::read_to_string(&path).expect("read EXPECTATIONS.toml");
    toml::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Every `*.tmp` file under `dir` (a half-written atomic write).
fn temp_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return found;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            found.extend(temp_files(&path));
        } else if path.extension().is_some_and(|e| e == "tmp") {
            found.push(path);
        }
    }
    found
}

/// Run one case; the problems found (empty = pass).
fn check(case: &Case) -> Vec<String> {
    let tmp = tempfile::tempdir().expect("temp dir");
    let corpus = corpus_dir();
    let args: Vec<String> = case
        .args
        .iter()
        .map(|a| {
            a.replace("{corpus}", &corpus.to_string_lossy())
                .replace("{tmp}", &tmp.path().to_string_lossy())
        })
        .collect();
    let output = Command::cargo_bin("hotadvisor")
        .expect("hotadvisor binary")
        .args(&args)
        .current_dir(tmp.path())
        .timeout(TIMEOUT)
        .output()
        .expect("run hotadvisor");
    let stderr = String::from_utf8_lossy(&output.stderr);
    let mut problems = Vec::new();
    let code = output.status.code();
    match (case.success, code) {
        (_, None) => problems.push(format!(
            "killed (a hang beyond {TIMEOUT:?}, or a signal): {:?}",
            output.status
        )),
        (true, Some(0)) => {}
        (true, Some(c)) => problems.push(format!("control failed with exit code {c}")),
        (false, Some(0)) => problems.push("exit code 0: the bad input was accepted".into()),
        (false, Some(PANIC_EXIT_CODE)) => problems.push("exit code 101: a panic".into()),
        (false, Some(_)) => {}
    }
    if let (Some(want), Some(got)) = (case.code, code) {
        if want != got {
            problems.push(format!("exit code {got}, expected {want}"));
        }
    }
    if stderr.contains("panicked") {
        problems.push("stderr reports a panic".into());
    }
    for want in &case.expect {
        if !stderr.contains(want.as_str()) {
            problems.push(format!("stderr lacks `{want}`"));
        }
    }
    let leftovers = temp_files(tmp.path());
    if !leftovers.is_empty() {
        problems.push(format!("half-written files left: {leftovers:?}"));
    }
    let note = case
        .note
        .as_deref()
        .map_or(String::new(), |n| format!(" ({n})"));
    problems
        .into_iter()
        .map(|p| {
            format!(
                "{}{note}: {p}\n    args: {args:?}\n    stderr: {}",
                case.name,
                stderr.trim()
            )
        })
        .collect()
}

#[test]
fn every_corpus_case_fails_cleanly_with_a_message_naming_the_input() {
    let cases = expectations().case;
    assert!(cases.len() >= 100, "the corpus lost cases: {}", cases.len());
    let failures: Vec<String> = cases.iter().flat_map(check).collect();
    assert!(
        failures.is_empty(),
        "{} problem(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn every_case_expects_the_input_named_and_names_are_unique() {
    let cases = expectations().case;
    let mut names = std::collections::HashSet::new();
    for case in &cases {
        assert!(
            names.insert(case.name.as_str()),
            "duplicate case name {}",
            case.name
        );
        assert!(
            case.success || !case.expect.is_empty(),
            "{}: a bad-input case must list expected substrings",
            case.name
        );
        assert!(
            !case.success || case.expect.is_empty(),
            "{}: a control lists no error substrings",
            case.name
        );
    }
}

#[test]
fn every_corpus_file_is_used_by_a_case() {
    let corpus = corpus_dir();
    let cases = expectations().case;
    let mut referenced = String::new();
    for case in &cases {
        referenced.push_str(&case.args.join(" "));
        referenced.push('\n');
    }
    // Survey CSV files are read through the scenario that names them.
    for entry in std::fs::read_dir(corpus.join("survey"))
        .expect("survey dir")
        .flatten()
    {
        if entry.path().extension().is_some_and(|e| e == "toml") {
            referenced.push_str(&std::fs::read_to_string(entry.path()).unwrap_or_default());
        }
    }
    let mut unused = Vec::new();
    for group in ["scenario", "survey", "sweep", "binary"] {
        for entry in std::fs::read_dir(corpus.join(group))
            .expect("corpus group")
            .flatten()
        {
            let name = entry.file_name().to_string_lossy().into_owned();
            if !referenced.contains(&format!("{group}/{name}"))
                && !referenced.contains(&format!("\"{name}\""))
            {
                unused.push(format!("{group}/{name}"));
            }
        }
    }
    assert!(unused.is_empty(), "corpus files no case runs: {unused:?}");
}
