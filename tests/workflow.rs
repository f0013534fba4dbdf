//! `.github/workflows/nightly.yml` checked for what can be checked here (issue 14): the shard
//! matrix is 1..=SHARDS, SHARDS divides the point count of the grid `.ci/nightly` sweeps,
//! every command the workflow runs exists, and every `hotadvisor` command line those run
//! parses. The file is read with a few string rules rather than a YAML crate: it is written
//! in one plain style (this test is its only reader), and the rules fail loudly if it changes.

mod common;

// The command line is the binary's own module, so the test compiles the same source: every
// command line below is parsed by the real CLI definition.
#[allow(dead_code)]
#[path = "../src/cli/mod.rs"]
mod cli;
#[allow(dead_code)]
#[path = "../src/interrupt.rs"]
mod interrupt;

use clap::Parser;
use cli::Cli;
use hotadvisor::sweep::{Grid, Shard};
use std::path::Path;

fn workflow() -> String {
    std::fs::read_to_string(common::repo(".github/workflows/nightly.yml")).expect("workflow file")
}

/// The value of the first `key: value` line with a value (quotes removed).
fn value_of<'a>(text: &'a str, key: &str) -> &'a str {
    text.lines()
        .filter_map(|l| l.trim().strip_prefix(key)?.strip_prefix(':'))
        .map(|v| v.trim().trim_matches('"'))
        .find(|v| !v.is_empty())
        .unwrap_or_else(|| panic!("nightly.yml has no `{key}: VALUE` line"))
}

fn shards() -> usize {
    value_of(&workflow(), "SHARDS")
        .parse()
        .expect("SHARDS is a number")
}

/// `.ci/nightly`'s default grid (`GRID=${GRID:-...}`).
fn nightly_grid() -> String {
    let script = std::fs::read_to_string(common::repo(".ci/nightly")).unwrap();
    let line = script
        .lines()
        .find_map(|l| l.strip_prefix("GRID=${GRID:-"))
        .expect(".ci/nightly sets a default GRID");
    line.trim_end_matches('}').to_string()
}

#[test]
fn matrix_covers_every_shard_and_the_shards_divide_the_grid() {
    let text = workflow();
    let matrix: Vec<usize> = value_of(&text, "shard")
        .trim_matches(['[', ']'])
        .split(',')
        .map(|k| k.trim().parse().expect("shard numbers"))
        .collect();
    let n = shards();
    assert_eq!(matrix, (1..=n).collect::<Vec<_>>());
    let grid = Grid::factorial(&nightly_grid(), &common::well_xx1()).expect("the nightly grid");
    assert_eq!(grid.len(), 128);
    Shard { k: 1, n }
        .check_divides(grid.len())
        .expect("SHARDS divides the grid");
    // Artifacts and the cached history live where .ci/nightly writes them.
    let out = value_of(&text, "OUT");
    for line in text.lines().filter_map(|l| l.trim().strip_prefix("path:")) {
        assert!(
            line.trim().starts_with(out),
            "path {line} outside OUT={out}"
        );
    }
}

/// Every `run:` command, with the matrix and env expressions substituted (one per shard).
fn commands() -> Vec<String> {
    let text = workflow();
    let n = shards().to_string();
    let mut out = Vec::new();
    for run in text.lines().filter_map(|l| l.trim().strip_prefix("- run:")) {
        let run = run.trim().replace("${{ env.SHARDS }}", &n);
        if run.contains("${{ matrix.shard }}") {
            out.extend((1..=shards()).map(|k| run.replace("${{ matrix.shard }}", &k.to_string())));
        } else {
            out.push(run);
        }
    }
    for c in &out {
        assert!(!c.contains("${{"), "unknown expression in `{c}`");
    }
    out
}

#[test]
fn every_command_exists_and_every_hotadvisor_call_parses() {
    let dir = tempfile::tempdir().unwrap();
    // A stand-in binary recording each call's arguments, one per line, calls separated by a
    // blank line.
    let log = dir.path().join("calls.txt");
    let stub = dir.path().join("hotadvisor");
    std::fs::write(
        &stub,
        format!(
            "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> '{}'\necho >> '{}'\n",
            log.display(),
            log.display()
        ),
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&stub, std::fs::Permissions::from_mode(0o755)).unwrap();

    let commands = commands();
    assert!(commands.iter().any(|c| c.starts_with(".ci/nightly shard")));
    assert!(commands.iter().any(|c| c.starts_with(".ci/nightly merge")));
    for command in &commands {
        let words: Vec<&str> = command.split_whitespace().collect();
        match words[0] {
            "cargo" => assert_eq!(words, ["cargo", "build", "--release", "--locked"]),
            ".ci/nightly" => {
                assert!(Path::new(&common::repo(".ci/nightly")).is_file());
                let status = std::process::Command::new(common::repo(".ci/nightly"))
                    .args(&words[1..])
                    .env("HOTADVISOR", &stub)
                    .env("OUT", dir.path().join("nightly"))
                    .env_remove("GRID")
                    .env_remove("SHARD")
                    .status()
                    .unwrap();
                assert!(status.success(), "`{command}` failed");
            }
            other => panic!("unexpected command `{other}` in nightly.yml"),
        }
    }
    let calls = std::fs::read_to_string(&log).unwrap();
    let calls: Vec<Vec<&str>> = calls
        .split("\n\n")
        .filter(|c| !c.trim().is_empty())
        .map(|c| c.lines().collect())
        .collect();
    let subcommands: Vec<&str> = calls.iter().map(|c| c[0]).collect();
    assert_eq!(
        subcommands.iter().filter(|s| **s == "sweep").count(),
        shards()
    );
    assert!(subcommands.contains(&"merge") && subcommands.contains(&"sweep-trend"));
    for call in &calls {
        let argv = std::iter::once("hotadvisor").chain(call.iter().copied());
        if let Err(e) = Cli::try_parse_from(argv) {
            panic!("`hotadvisor {}` does not parse: {e}", call.join(" "));
        }
    }
}
