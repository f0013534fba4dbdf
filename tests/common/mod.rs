//! Shared helpers for the integration tests.
#![allow(dead_code)]

pub mod page_text;

use hotadvisor::dynamics::DynamicModel;
use hotadvisor::scenario::Scenario;
use std::path::{Path, PathBuf};

/// Path of a file in the repository.
pub fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// The shared data folder: `../shared/data` beside the crate (the repo at /work/main, or a
/// worktree with the `shared` symlink), else `/work/shared/data`.
pub fn shared_data_dir() -> PathBuf {
    let beside = repo("../shared/data");
    if beside.exists() {
        beside
    } else {
        PathBuf::from("/work/shared/data")
    }
}

/// The reference well's scenario file, as a command-line argument.
pub const WELL_XX1_TOML: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/well-xx1.toml");

/// The reference well.
pub fn well_xx1() -> Scenario {
    Scenario::from_path(&repo("scenarios/well-xx1.toml")).expect("well-xx1 loads")
}

/// A scenario from TOML text (relative paths resolve against the repository root).
pub fn scenario_from(text: &str) -> Scenario {
    Scenario::from_text(text, &repo("inline.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// The sliding dynamic model of a scenario with the HOT where the scenario puts it.
pub fn model_of(scenario: &Scenario) -> DynamicModel {
    let mesh = scenario.mesh().expect("mesh");
    let state = scenario.sliding_state(&mesh);
    let vs = scenario.operation.rop_m_per_s;
    DynamicModel::new(&mesh, &state, scenario.operation.wob_n, vs)
        .scaled_to_field_factors(&state, scenario.friction.dieterich_ruina.mu(vs))
}

/// A uniform frictionless, weightless bar of `elements` elements over `length_m`, fixed at
/// the hook (node 0) and free at the bit, with the excitation at the free end.
/// E = 206 GPa, A = 2.46e-3 m², ρ = 7850 kg/m³ (c = sqrt(E/ρ)).
pub fn uniform_bar(length_m: f64, elements: usize, sliding_velocity: f64) -> DynamicModel {
    let (e, a, rho) = (206e9, 2.46e-3, 7850.0);
    let h = length_m / elements as f64;
    let element_mass = rho * a * h;
    let mut mass = vec![element_mass; elements + 1];
    mass[0] = 0.5 * element_mass;
    mass[elements] = 0.5 * element_mass;
    let mut stiffness = vec![e * a / h; elements];
    stiffness.push(0.0);
    DynamicModel {
        node_md_m: (0..=elements).map(|j| j as f64 * h).collect(),
        node_mass_kg: mass,
        element_stiffness_n_per_m: stiffness,
        node_axial_weight_n: vec![0.0; elements + 1],
        node_normal_force_n: vec![0.0; elements + 1],
        node_dr_normal_force_n: vec![0.0; elements + 1],
        node_sliding_friction_n: vec![0.0; elements + 1],
        initial_displacement_m: vec![0.0; elements + 1],
        hot_nodes: vec![(elements, elements)],
        sliding_velocity_m_per_s: sliding_velocity,
        wob_set_point_n: 0.0,
        static_top_element_tension_n: 0.0,
        static_hook_load_n: 0.0,
        static_element_tension_n: vec![0.0; elements],
    }
}

/// Bar wave speed of `uniform_bar` (m/s).
pub fn uniform_bar_wave_speed() -> f64 {
    (206e9f64 / 7850.0).sqrt()
}

/// The `hotadvisor` binary, run in `dir` (so reports land there).
pub fn hotadvisor(dir: &Path) -> assert_cmd::Command {
    let mut cmd = assert_cmd::Command::cargo_bin("hotadvisor").unwrap();
    cmd.current_dir(dir);
    cmd
}

/// Runs `hotadvisor args --out out` in the repository (scenario paths relative to it) and
/// expects success.
pub fn report_run(args: &[&str], out: &Path) {
    succeed(hotadvisor(&repo("")).args(args).arg("--out").arg(out));
}

/// Runs `hotadvisor args` in `dir`, expects exit code 1 (bad data) or 2 (a bad flag value), a
/// message and no panic, and nothing written under `dir/reports`; returns stderr.
pub fn failure(dir: &Path, args: &[&str]) -> String {
    refused_where(dir, args, |code| matches!(code, Some(1 | 2)))
}

/// Like [`failure`], with exactly the exit code `code`.
pub fn refused(dir: &Path, args: &[&str], code: i32) -> String {
    refused_where(dir, args, |found| found == Some(code))
}

/// Runs `hotadvisor args` in `dir`, expects an exit code `expected` accepts, no panic, and
/// nothing written under `dir/reports`; returns stderr.
fn refused_where(dir: &Path, args: &[&str], expected: impl Fn(Option<i32>) -> bool) -> String {
    let out = hotadvisor(dir).args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        expected(out.status.code()),
        "{args:?}: {:?} {stderr}",
        out.status.code()
    );
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    assert!(!dir.join("reports").exists(), "{args:?} wrote reports");
    stderr
}

/// Runs `cmd`, expects success, and returns its stdout parsed as JSON (a command run with
/// `--json -` writes nothing else there).
pub fn json_stdout(cmd: &mut assert_cmd::Command) -> serde_json::Value {
    let out = succeed(cmd);
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not JSON ({e}): {}",
            String::from_utf8_lossy(&out.stdout)
        )
    })
}

/// A 127 mm drill pipe (ID 108.6 mm, 29 kg/m, steel) of `length_m`, with an optional
/// tool-joint OD (m).
pub fn drill_pipe(length_m: f64, tool_joint_od_m: Option<f64>) -> hotadvisor::string::Section {
    hotadvisor::string::Section {
        name: "dp".into(),
        kind: hotadvisor::string::SectionKind::Dp,
        length_m,
        outer_diameter_m: 0.127,
        inner_diameter_m: 0.1086,
        linear_mass_kg_per_m: 29.0,
        youngs_modulus_pa: 206e9,
        steel_density_kg_per_m3: 7850.0,
        joint_length_m: None,
        tool_joint_od_m,
    }
}

/// A circular arc in the vertical plane from inclination `from_rad` to `to_rad` (radius
/// `radius_m`, starting at MD 0): the survey and the arc length (m).
pub fn arc_survey(from_rad: f64, to_rad: f64, radius_m: f64) -> (hotadvisor::survey::Survey, f64) {
    let arc = radius_m * (to_rad - from_rad);
    let station = |md_m: f64, inclination_rad: f64| hotadvisor::survey::Station {
        md_m,
        inclination_rad,
        azimuth_rad: 0.0,
    };
    let survey =
        hotadvisor::survey::Survey::new(vec![station(0.0, from_rad), station(arc, to_rad)])
            .unwrap();
    (survey, arc)
}

/// A scenario text: a straight hole at `inclination_deg` to 3000 m (8.5 in open hole, mud
/// 1200 kg/m³), a string of one 127 mm pipe (`pipe_extra` lines added to each section) with a
/// 5 m HOT of the same pipe `hot_from_bit_m` above the bit, then `rest` (the `[operation]`,
/// `[hot]`, `[friction]`… tables).
pub fn straight_hole(
    inclination_deg: f64,
    hot_from_bit_m: f64,
    pipe_extra: &str,
    rest: &str,
) -> String {
    let pipe = format!("od = 0.127\nid = 0.1086\nlinear_mass = 29\n{pipe_extra}");
    format!(
        r#"
[survey]
stations = [[0, {inclination_deg}, 0], [3000, {inclination_deg}, 0]]
[wellbore]
open_hole_diameter = "8.5 in"
[[string]]
kind = "dp"
length = {hot_from_bit_m}
{pipe}
[[string]]
kind = "hot"
length = 5
{pipe}
[[string]]
kind = "dp"
length = "rest"
{pipe}
[fluid]
mud_density = 1200
{rest}"#
    )
}

/// Runs `cmd`, expects success (the message names the command and gives its stderr) and
/// returns its output.
pub fn succeed(cmd: &mut assert_cmd::Command) -> std::process::Output {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{cmd:?} exited with {:?}: {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Runs `hotadvisor args --json -` in `dir`, expects success, and returns the JSON on stdout.
pub fn json_run(dir: &Path, args: &[&str]) -> serde_json::Value {
    json_stdout(hotadvisor(dir).args(args).args(["--json", "-"]))
}

/// Like [`failure`], and the message contains every one of `needles`; returns stderr.
pub fn fails_with(dir: &Path, args: &[&str], needles: &[&str]) -> String {
    let stderr = failure(dir, args);
    for needle in needles {
        assert!(
            stderr.contains(needle),
            "{args:?}: `{needle}` not in {stderr}"
        );
    }
    stderr
}

/// Writes `text` to `dir/name` and returns the path.
pub fn write_file(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    path
}

/// A JSON file, parsed.
pub fn read_json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// An HTML report parsed as XML (its `<!DOCTYPE html>` allowed); panics naming `what`.
pub fn parse_html<'a>(html: &'a str, what: &str) -> roxmltree::Document<'a> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    roxmltree::Document::parse_with_options(html, options)
        .unwrap_or_else(|e| panic!("{what} is not well-formed: {e}"))
}

/// The names of the entries of `dir`.
pub fn file_names(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}

/// Sends SIGTERM to `child` (as a scheduler or `kill` would) and expects `kill` to succeed.
pub fn sigterm(child: &std::process::Child) {
    let killed = std::process::Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success(), "kill -TERM {}", child.id());
}

/// Sends SIGTERM to `child` (stderr piped), waits and expects the clean stop of an
/// interrupted job: exit code 130, `interrupted:` in the message, no panic. Returns stderr.
pub fn interrupted(child: std::process::Child) -> String {
    sigterm(&child);
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert_eq!(output.status.code(), Some(130), "{stderr}");
    assert!(
        stderr.contains("interrupted:") && !stderr.contains("panicked"),
        "{stderr}"
    );
    stderr
}

/// Every one of `keys` of `v` is a JSON number (`what` names `v` in the message).
pub fn assert_numbers(v: &serde_json::Value, keys: &[&str], what: &str) {
    for key in keys {
        assert!(v[key].is_number(), "{what} lacks the number {key}: {v}");
    }
}

/// `import witsml DIR --out <tmp>/s.toml` with `extra`: the refusal's stderr (exit 1 or 2,
/// no panic), nothing written.
pub fn import_refused(dir: &Path, extra: &[&str]) -> String {
    let work = tempfile::tempdir().unwrap();
    let out = work.path().join("s.toml");
    let mut args = vec![
        "import",
        "witsml",
        dir.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let stderr = failure(work.path(), &args);
    assert!(!out.exists(), "{args:?} wrote {}", out.display());
    assert!(
        !stderr.contains(".toml:"),
        "blames the unwritten scenario: {stderr}"
    );
    stderr
}

/// A hand-made WITSML fixture (tests/data/witsml).
pub fn witsml_fixture(name: &str) -> PathBuf {
    repo("tests/data/witsml").join(name)
}

/// A well folder of the four hand-made WITSML object files, each written with the text
/// `text_of(file name)`.
pub fn witsml_well(text_of: impl Fn(&str) -> String) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for f in [
        "trajectory.xml",
        "wbgeometry.xml",
        "tubular.xml",
        "bharun.xml",
    ] {
        std::fs::write(dir.path().join(f), text_of(f)).unwrap();
    }
    dir
}

/// The trips of Volve F-4's GwdTime log (read from the shared data) run with the tubing on
/// drill pipe of `scenarios/volve-f4-tubing-on-dp.toml`: segments 2 to 6.
pub fn f4_same_string_trips() -> Vec<hotadvisor::measured::trips::TripSegment> {
    let log = hotadvisor::witsml::read_log_files(&f4_gwdtime_parts()).unwrap();
    let options = hotadvisor::measured::trips::TripOptions::with_block_weight(0.0);
    let trips = hotadvisor::measured::witsml::trip_log(&log, options).unwrap();
    trips
        .segmentation
        .segments
        .into_iter()
        .filter(|s| (2..=6).contains(&s.span.number))
        .collect()
}

/// The four parts of Volve F-4's GwdTime log (WITSML, shared data), in order.
pub fn f4_gwdtime_parts() -> Vec<PathBuf> {
    (1..=4)
        .map(|k| shared_data_dir().join(format!("volve-witsml/f4/log-gwdtime-{k}.xml")))
        .collect()
}

/// The plan update at `bit_md_m` with the measured factor `mu` (slack-off), the scenario's
/// own tool effect, no standing advice.
pub fn plan_update_at(
    scenario: &Scenario,
    bit_md_m: f64,
    mu: f64,
) -> hotadvisor::monitor::PlanUpdate {
    let request = hotadvisor::monitor::PlanRequest {
        time_s: 0.0,
        bit_md_m,
        mu,
        basis: "slack_off",
        learned: Err("none given".into()),
        standing: None,
    };
    let stop = std::sync::atomic::AtomicBool::new(false);
    hotadvisor::monitor::plan_update(
        scenario,
        &request,
        &hotadvisor::job::JobContext::quiet(&stop),
    )
}
