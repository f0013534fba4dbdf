//! First use (issue 7): `hotadvisor init` writes a starter scenario that loads and runs as
//! written, refuses to overwrite, and every command's help has an example.

mod common;

use assert_cmd::Command;
use common::{file_names, succeed};
use hotadvisor::scenario::Scenario;
use std::time::Duration;

fn hotadvisor() -> Command {
    let mut cmd = Command::cargo_bin("hotadvisor").expect("hotadvisor binary");
    cmd.timeout(Duration::from_secs(30));
    cmd
}

#[test]
fn init_writes_a_starter_scenario_that_loads_and_runs_static() {
    let dir = tempfile::tempdir().unwrap();
    succeed(hotadvisor().arg("init").current_dir(dir.path()));
    let path = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    for form in [
        "\"12 m/h\"",
        "\"80 kN\"",
        "\"8.5 in\"",
        "units = \"oilfield\"",
        "[optimize]",
        "\"rest\"",
    ] {
        assert!(text.contains(form), "the starter shows {form}");
    }
    let scenario = Scenario::from_path(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scenario.name, "starter-well");
    assert_eq!(scenario.units, hotadvisor::units::UnitSystem::Si);
    let out = succeed(
        hotadvisor()
            .args(["static", "scenario.toml", "--out", "out"])
            .current_dir(dir.path()),
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("hook load, sliding with WOB"), "{stdout}");
    assert!(dir.path().join("out/static.json").is_file());
}

#[test]
fn init_refuses_to_overwrite_without_force() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mine.toml");
    std::fs::write(&path, "my own work\n").unwrap();
    let out = hotadvisor()
        .args(["init", "mine.toml"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("mine.toml already exists") && stderr.contains("--force"),
        "{stderr}"
    );
    assert_eq!(std::fs::read_to_string(&path).unwrap(), "my own work\n");
    let out = hotadvisor()
        .args(["init", "mine.toml", "--force"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(Scenario::from_path(&path).is_ok());
    let left = file_names(dir.path());
    assert_eq!(left.len(), 1, "no temp files left: {left:?}");
}

#[test]
fn every_command_help_has_an_example_and_states_defaults() {
    for command in [
        "static",
        "simulate",
        "bench",
        "plan",
        "sweep",
        "merge",
        "sweep-trend",
        "init",
    ] {
        let out = hotadvisor().args([command, "--help"]).output().unwrap();
        assert!(out.status.success(), "{command} --help");
        let help = String::from_utf8_lossy(&out.stdout);
        assert!(
            help.contains("Example"),
            "{command} --help has no example:\n{help}"
        );
        assert!(
            help.contains(&format!("hotadvisor {command}")),
            "{command}: example runs it"
        );
        assert!(
            help.contains("default"),
            "{command} --help states no default:\n{help}"
        );
    }
    let out = hotadvisor().arg("--help").output().unwrap();
    let help = String::from_utf8_lossy(&out.stdout);
    assert!(help.contains("init") && help.contains("Examples"), "{help}");
}
