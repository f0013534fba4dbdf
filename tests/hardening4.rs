//! Issue 32, hardening round 4: the circulating system's edge cases, inputs dropped without a
//! word, and two regressions. One test per class, each on the reference well (or a file of its
//! own) edited one way at a time; every refusal is checked for its exit code (2), the file and
//! line and key (or the flag) in the message, no panic and nothing written
//! (`common::refused`, plus the `--json` file).
//!
//! 1. a hydraulics input out of its physical range (the budget would not be finite);
//! 2. `hydraulics --bit-depth` beyond the survey;
//! 3. a solid section where the mud must pass;
//! 4. a `[motor]` sheet without a motor section; a catalogue tool left out of the search;
//! 5. regressions: a points file's unknown column, a WITSML time log without a bit-depth curve.

mod common;

use common::{refused, repo, write_file, WELL_XX1_TOML};
use hotadvisor::analysis::hydraulics::{left_out_notes, tool_windows};
use hotadvisor::analysis::{HydraulicsAnalysis, HydraulicsError};
use std::path::Path;

fn well_text() -> String {
    std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap()
}

/// The reference well with each `(from, to)` applied once (`from` must occur), written to
/// `dir/well.toml`: its path and text.
fn edited(dir: &Path, edits: &[(&str, &str)]) -> (String, String) {
    let mut text = well_text();
    for (from, to) in edits {
        assert!(text.contains(from), "`{from}` not in well-xx1.toml");
        text = text.replacen(from, to, 1);
    }
    let path = write_file(dir, "well.toml", &text);
    (path.display().to_string(), text)
}

/// 1-based line of the first line of `text` that starts with `start` after the one that
/// starts with `after` (`""`: from the top).
fn line_after(text: &str, after: &str, start: &str) -> usize {
    let from = text
        .lines()
        .position(|l| l.trim_start().starts_with(after))
        .unwrap_or_else(|| panic!("no line starts with `{after}`"));
    from + text
        .lines()
        .skip(from)
        .position(|l| l.trim_start().starts_with(start))
        .unwrap_or_else(|| panic!("no line starts with `{start}` after `{after}`"))
        + 1
}

/// `hotadvisor args` in `dir` (with `--json out.json` when `json`): refused with exit 2, no
/// panic, nothing under `dir/reports`, no JSON file; stderr contains every one of `needles`.
fn refused_with(dir: &Path, args: &[&str], json: bool, needles: &[String]) -> String {
    let mut all: Vec<&str> = args.to_vec();
    if json {
        all.extend(["--json", "out.json"]);
    }
    let stderr = refused(dir, &all, 2);
    assert!(!dir.join("out.json").exists(), "{args:?} wrote out.json");
    for needle in needles {
        assert!(
            stderr.contains(needle.as_str()),
            "`{needle}` not in {stderr}"
        );
    }
    stderr
}

/// The reference well edited by `edits` is refused by `hydraulics` at `well.toml:LINE` (the
/// line starting with `start` after the one starting with `after`), naming `key` and `needle`.
fn hydraulics_refused(
    edits: &[(&str, &str)],
    (after, start): (&str, &str),
    key: &str,
    needle: &str,
) {
    let dir = tempfile::tempdir().unwrap();
    let (path, text) = edited(dir.path(), edits);
    let line = line_after(&text, after, start);
    refused_with(
        dir.path(),
        &["hydraulics", &path],
        true,
        &[format!("well.toml:{line}: key `{key}`"), needle.to_string()],
    );
}

// ------------------------------------------------- class 1: every input has a physical range

#[test]
fn a_hydraulics_input_out_of_its_range_is_refused_naming_its_key() {
    let fann = "fann_600 = 48\nfann_300 = 30\nfann_100 = 20\nfann_3 = 4";
    let bingham =
        |pv: &str, yp: &str| format!("plastic_viscosity = \"{pv}\"\nyield_point = \"{yp}\"");
    let (pv_huge, yp_huge) = (
        bingham("1e300 cP", "16 lbf/100ft2"),
        bingham("20 cP", "1e300 Pa"),
    );
    let surface = "[surface]                # standpipe, hose, swivel and top drive (assumed)\npressure_drop = \"0.7 MPa\"\nflow_rate = \"26 L/s\"";
    let mwd = "[mwd]                    # mud-pulse MWD (assumed)\npressure_drop = \"1.0 MPa\"\nflow_rate = \"26 L/s\"";
    // (from, to, the line (after, start), key, needle); one row per case.
    #[rustfmt::skip]
    let cases: Vec<(&str, String, (&str, &str), &str, &str)> = vec![
        // The issue's three: a budget of NaN, then two of inf.
        ("mud_density = 1200", "mud_density = 0".into(), ("[fluid]", "mud_density"), "fluid.mud_density", "within 500 to 3000 kg/m³, found 0"),
        (fann, pv_huge, ("[fluid]", "plastic_viscosity"), "fluid.plastic_viscosity", "found `1e300 cP`"),
        (surface, surface.replace("26 L/s", "1e-300 L/s"), ("[surface]", "flow_rate"), "surface.flow_rate", "found `1e-300 L/s`"),
        // Their kin, one per table.
        (fann, yp_huge, ("[fluid]", "yield_point"), "fluid.yield_point", "found `1e300 Pa`"),
        ("fann_600 = 48", "fann_600 = 1e300".into(), ("", "fann_600"), "fluid.fann_600", "a Fann dial reading"),
        ("no_load_flow_rate = \"26 L/s\"", "no_load_flow_rate = \"1e-300 L/s\"".into(), ("", "no_load_flow_rate"), "motor.no_load_flow_rate", "found `1e-300 L/s`"),
        ("differential_pressure = \"3.5 MPa\"", "differential_pressure = \"1e300 MPa\"".into(), ("", "differential_pressure"), "motor.differential_pressure", "found `1e300 MPa`"),
        ("flow_range = [\"19 L/s\", \"28.4 L/s\"]", "flow_range = [\"19 L/s\", \"1e300 L/s\"]".into(), ("[motor]", "flow_range"), "motor.flow_range", "found `1e300 L/s`"),
        (mwd, mwd.replace("1.0 MPa", "1e300 MPa"), ("[mwd]", "pressure_drop"), "mwd.pressure_drop", "found `1e300 MPa`"),
        (mwd, format!("{mwd}\ndensity = 1e-300"), ("[mwd]", "density"), "mwd.density", "within 500 to 3000 kg/m³"),
        ("nozzles = \"3x13, 2x12\"", "tfa = \"1e-300 in2\"".into(), ("[bit]", "tfa"), "bit.tfa", "found `1e-300 in2`"),
        ("reference_flow_rate = \"26 L/s\"", "reference_flow_rate = \"1e-300 L/s\"".into(), ("[[hot_tool]]", "reference_flow_rate"), "hot_tool[0].reference_flow_rate", "found `1e-300 L/s`"),
        ("reference_density = 1200", "reference_density = 1e-300".into(), ("[[hot_tool]]", "reference_density"), "hot_tool[0].reference_density", "within 500 to 3000 kg/m³"),
        ("pump_open_area = \"0.008 m2\"", "pump_open_area = \"1e300 m2\"".into(), ("[[hot_tool]]", "pump_open_area"), "hot_tool[0].pump_open_area", "found `1e300 m2`"),
        ("power = \"1600 hp\"", "power = \"1e300 hp\"".into(), ("[pump]", "power"), "pump.power", "found `1e300 hp`"),
        ("min_flow_rate = \"22 L/s\"", "min_flow_rate = \"1e-300 L/s\"".into(), ("[hydraulic_limits]", "min_flow_rate"), "hydraulic_limits.min_flow_rate", "found `1e-300 L/s`"),
        ("flow_rate = \"26 L/s\"", "flow_rate = \"1e-300 L/s\"".into(), ("[operation]", "flow_rate"), "operation.flow_rate", "found `1e-300 L/s`"),
    ];
    for (from, to, at, key, needle) in &cases {
        hydraulics_refused(&[(*from, to.as_str())], *at, key, needle);
    }
    // The flag as well: a flow the pumps cannot give.
    let dir = tempfile::tempdir().unwrap();
    for flow in ["1e-300L/s", "1e300gpm"] {
        refused_with(
            dir.path(),
            &["hydraulics", WELL_XX1_TOML, "--flow", flow],
            true,
            &["--flow".into(), format!("found `{flow}`")],
        );
    }
}

/// The guard behind the ranges: a budget that is not finite is an error naming the value,
/// never a result. Set past the scenario's checks, as `mud_density = 0` used to reach the
/// budget: the mud and the surface datum's density (which defaults to the mud's) both 0, so
/// the datum's drop ΔPref·(ρ/ρref)·(Q/Qref)^1.86 is 0/0.
#[test]
fn a_budget_that_is_not_finite_is_never_returned() {
    let mut scenario = common::well_xx1();
    let flow = scenario.operation.flow_rate_m3_per_s.unwrap();
    assert!(HydraulicsAnalysis::compute(&scenario, flow, None).is_ok());
    scenario.fluid.mud_density_kg_per_m3 = 0.0;
    let inputs = scenario.hydraulics.as_mut().unwrap();
    inputs.surface.as_mut().unwrap().density_kg_m3 = 0.0;
    let e = HydraulicsAnalysis::compute(&scenario, flow, None).expect_err("a NaN budget");
    let message = e.to_string();
    let HydraulicsError::NotFinite { what, value, .. } = e else {
        panic!("expected NotFinite, got {e:?}");
    };
    assert!(value.is_nan(), "{what}: {value}");
    assert_eq!(what, "pressure drop of surface equipment");
    assert!(message.contains("is not finite (NaN)"), "{message}");
}

// ---------------------------------------------- class 2: --bit-depth checked against the survey

#[test]
fn a_bit_depth_beyond_the_survey_is_refused_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let end_m = common::well_xx1().survey.final_md_m();
    refused_with(
        dir.path(),
        &["hydraulics", WELL_XX1_TOML, "--bit-depth", "5000"],
        true,
        &[
            "--bit-depth".into(),
            format!("beyond the survey, which ends at {end_m:.1} m MD"),
        ],
    );
    // At the survey's end the bit is still in the hole: the TVD is the survey's own there.
    let v = common::json_run(
        dir.path(),
        &[
            "hydraulics",
            WELL_XX1_TOML,
            "--bit-depth",
            &format!("{end_m}"),
            "--out",
            "out",
        ],
    );
    let tvd_m = common::well_xx1().survey.at(end_m).tvd_m;
    assert!(
        (v["bit_tvd_m"].as_f64().unwrap() - tvd_m).abs() < 1e-6,
        "{}",
        v["bit_tvd_m"]
    );
}

// ---------------------------------------------------- class 3: a solid pipe where mud must pass

#[test]
fn a_solid_section_the_mud_must_pass_is_refused_naming_it() {
    // string[6] is the 1620 m drill pipe above the HOT.
    let pipe = "kind = \"dp\"\nlength = 1620";
    let text = well_text();
    let at = text.find(pipe).expect("the 1620 m pipe");
    let id_line = text[at..]
        .lines()
        .find(|l| l.starts_with("id ="))
        .unwrap()
        .to_string();
    for (to, given) in [
        ("id = 0".to_string(), "(id = 0)"),
        (String::new(), "(no `id`)"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let edited_text = format!("{}{}", &text[..at], text[at..].replacen(&id_line, &to, 1));
        let path = write_file(dir.path(), "well.toml", &edited_text);
        let line = if to.is_empty() {
            // No key: the error points at the section's table header.
            let header = edited_text[..at].rfind("[[string]]").unwrap();
            edited_text[..header].lines().count() + 1
        } else {
            edited_text[..at].lines().count()
                + edited_text[at..].lines().position(|l| l == to).unwrap()
                + 1
        };
        refused_with(
            dir.path(),
            &["hydraulics", path.to_str().unwrap()],
            true,
            &[
                format!("well.toml:{line}: key `string[6].id`"),
                format!("string[6] (kind = \"dp\") is solid {given}"),
            ],
        );
    }
    // The HOT with a catalogue entry is not pipe to the mud: its drop is the tool's.
    let dir = tempfile::tempdir().unwrap();
    let (path, _) = edited(dir.path(), &[("id = \"50.8 mm\"", "id = 0")]);
    common::json_run(dir.path(), &["hydraulics", &path, "--out", "out"]);
}

// ------------------------------------------------- class 4: inputs dropped without a word

#[test]
fn a_motor_sheet_without_a_motor_section_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (path, text) = edited(dir.path(), &[("kind = \"motor\"", "kind = \"dc\"")]);
    let line = line_after(&text, "", "[motor]");
    refused_with(
        dir.path(),
        &["hydraulics", &path],
        true,
        &[
            format!("well.toml:{line}: key `motor`"),
            "no motor section".into(),
        ],
    );
}

/// A second catalogue tool whose range lies below the hole-cleaning minimum (22 L/s).
const NARROW_TOOL: &str = "\n[[hot_tool]]\nname = \"narrow\"\nreference_flow_rate = \"8 L/s\"\nreference_pressure_drop = \"2 MPa\"\nreference_frequency = 12\npump_open_area = \"0.008 m2\"\nflow_range = [\"5 L/s\", \"10 L/s\"]\n";

fn with_narrow_tool() -> String {
    let text = well_text();
    let at = text.find("\n[pump]").unwrap();
    format!("{}{NARROW_TOOL}{}", &text[..at], &text[at..])
}

/// The left-out tool is named with the conflict that empties its window, at one depth and at
/// each depth of a plan; the kept one is not mentioned.
#[test]
fn a_catalogue_tool_left_out_of_the_search_is_named_with_why() {
    let scenario = common::scenario_from(&with_narrow_tool());
    let kept = tool_windows(&scenario).unwrap().unwrap();
    assert_eq!(kept.len(), 1);
    assert_eq!(kept[0].tool.name, "agitator 4.75 in");
    let notes = left_out_notes(std::slice::from_ref(&scenario), &kept);
    assert_eq!(notes.len(), 1, "{notes:?}");
    for needle in [
        "catalogue tool `narrow` (hot_tool[1]) is left out of the search",
        "at bit depth 3778.1 m MD",
        "operating window is empty",
        "hole_cleaning_flow",
    ] {
        assert!(notes[0].contains(needle), "`{needle}` not in {}", notes[0]);
    }
    // A plan's depths: named at the first depth where the window is empty.
    let cases: Vec<_> = [3000.0, 3778.1]
        .iter()
        .map(|&d| scenario.at_bit_depth(d).unwrap())
        .collect();
    let notes = left_out_notes(&cases, &kept);
    assert_eq!(notes.len(), 1, "{notes:?}");
    assert!(
        notes[0].contains("at bit depth 3000.0 m MD"),
        "{}",
        notes[0]
    );
    // Nothing left out, nothing said.
    let well = common::well_xx1();
    let all = tool_windows(&well).unwrap().unwrap();
    assert!(left_out_notes(std::slice::from_ref(&well), &all).is_empty());
}

/// End to end: `optimize` and `plan` print the note, list it on the page and in `notes[]` of
/// the JSON.
#[test]
fn optimize_and_plan_report_the_left_out_tool() {
    let dir = tempfile::tempdir().unwrap();
    let path = write_file(dir.path(), "well.toml", &with_narrow_tool());
    let path = path.to_str().unwrap();
    let note = "catalogue tool `narrow` (hot_tool[1]) is left out of the search";
    for (command, extra, page) in [
        ("optimize", &["--no-extras"][..], "index.html"),
        ("plan", &["--depths", "2", "--no-band"][..], "plan.html"),
    ] {
        let out_dir = format!("out-{command}");
        let out = common::succeed(
            common::hotadvisor(dir.path())
                .args([command, path, "--budget", "8"])
                .args(extra)
                .args(["--out", &out_dir, "--json", "-"]),
        );
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(note), "{command}: {stderr}");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let notes = v["notes"].as_array().expect("notes[]");
        assert!(
            notes.len() == 1 && notes[0].as_str().unwrap().contains(note),
            "{command}: {notes:?}"
        );
        let html = std::fs::read_to_string(dir.path().join(&out_dir).join(page)).unwrap();
        // The page words the note without the console's backticks (report::html prose).
        assert!(
            html.contains(&note.replace('`', "")),
            "{command}: the page lacks the note"
        );
    }
}

// ------------------------------------------------------------------ class 5: two regressions

#[test]
fn a_points_file_with_an_unknown_column_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.jsonl");
    for (text, column, line) in [
        ("amplitude_N,speed\n20000,3\n", "speed", 1),
        ("# two points\nspeed\n3\n4\n", "speed", 2),
        (
            "placement_m,frequency_Hz,amplitude_N,scheme,note\n100,16,20000,dr,x\n",
            "note",
            1,
        ),
    ] {
        let points = write_file(dir.path(), "points.csv", text);
        refused_with(
            dir.path(),
            &[
                "sweep",
                WELL_XX1_TOML,
                "--points",
                points.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
            ],
            false,
            &[
                format!("points.csv line {line}: unknown column `{column}`"),
                "(columns: amplitude_N, frequency_Hz, placement_m, scheme)".into(),
            ],
        );
        assert!(!out.exists(), "wrote {}", out.display());
    }
}

/// A GwdTime-like time log whose only depth curve is `Depth` (the hole depth, still while
/// the bit trips): the missing curve is named, not "no trip segment to fit".
#[test]
fn a_time_log_without_a_bit_depth_curve_names_the_curve() {
    let dir = tempfile::tempdir().unwrap();
    let rows: String = (0..40)
        .map(|k| {
            format!(
                "      <data>2016-10-05T01:{:02}:{:02}.000Z,{},3000</data>\n",
                k / 4,
                15 * (k % 4),
                700 + 5 * k
            )
        })
        .collect();
    let log = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<logs xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">
  <log uidWell="w1" uidWellbore="b1" uid="L1">
    <name>GwdTime</name><indexType>date time</indexType><indexCurve>Time</indexCurve><nullValue>-999.25</nullValue>
    <logData><mnemonicList>Time,HKLD,Depth</mnemonicList><unitList>unitless,kN,m</unitList>
{rows}    </logData>
  </log>
</logs>
"#
    );
    let path = write_file(dir.path(), "gwd.xml", &log);
    refused_with(
        dir.path(),
        &[
            "calibrate",
            "friction-factor",
            WELL_XX1_TOML,
            "--measured",
            path.to_str().unwrap(),
        ],
        true,
        &[
            "--measured".into(),
            "gwd.xml: log `GwdTime` has no bit-depth curve (BITDEP or DBTM)".into(),
            "its `Depth` curve".into(),
        ],
    );
}
