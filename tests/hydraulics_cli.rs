//! `hotadvisor hydraulics` end to end (issue 19 items 1, 2 and 6): the reference well's
//! budget and JSON keys, oilfield inputs, and every bad input refused with file, line and key
//! (or the flag), exit 2 and nothing written.

mod common;

use common::{hotadvisor, json_run, refused, repo, write_file};
use serde_json::Value;
use std::path::Path;

fn well_text() -> String {
    std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap()
}

/// `well-xx1.toml` with `from` replaced by `to` (which must occur), written to `dir/well.toml`.
fn edited(dir: &Path, from: &str, to: &str) -> (String, String) {
    let text = well_text();
    assert!(text.contains(from), "`{from}` not in well-xx1.toml");
    let text = text.replacen(from, to, 1);
    let path = write_file(dir, "well.toml", &text);
    (path.display().to_string(), text)
}

/// 1-based line of the first line of `text` that starts with `start`.
fn line_of(text: &str, start: &str) -> usize {
    text.lines()
        .position(|l| l.trim_start().starts_with(start))
        .unwrap()
        + 1
}

fn keys(v: &Value) -> Vec<String> {
    v.as_object().unwrap().keys().cloned().collect()
}

#[test]
fn the_reference_well_has_a_budget_a_window_and_the_papers_field_setting() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_run(
        dir.path(),
        &["hydraulics", common::WELL_XX1_TOML, "--out", "out"],
    );
    for key in [
        "flow_rate_m3_s",
        "mud_density_kg_m3",
        "spp_Pa",
        "ecd_kg_m3",
        "window",
        "components",
        "constraints",
        "tools",
    ] {
        assert!(
            v.get(key).is_some(),
            "top-level `{key}` missing: {:?}",
            keys(&v)
        );
    }
    for key in ["q_min_m3_s", "q_max_m3_s", "binding"] {
        assert!(v["window"].get(key).is_some(), "window.{key}");
    }
    let components = v["components"].as_array().unwrap();
    for c in components {
        for key in [
            "name",
            "kind",
            "md_from_m",
            "md_to_m",
            "diameter_m",
            "velocity_m_s",
            "n",
            "K_Pa_sn",
            "reynolds",
            "fanning",
            "pressure_drop_Pa",
        ] {
            assert!(
                c.get(key).is_some(),
                "component {} lacks `{key}`",
                c["name"]
            );
        }
    }
    let kinds: Vec<&str> = components
        .iter()
        .map(|c| c["kind"].as_str().unwrap())
        .collect();
    for kind in ["surface", "pipe", "annulus", "motor", "mwd", "hot", "bit"] {
        assert!(kinds.contains(&kind), "no `{kind}` component: {kinds:?}");
    }
    let bit = components.iter().find(|c| c["kind"] == "bit").unwrap();
    assert_eq!(bit["cd"], 0.95);
    // 3x13 + 2x12 in 32nds of an inch.
    let tfa = std::f64::consts::PI / 4.0
        * (3.0 * 13f64.powi(2) + 2.0 * 12f64.powi(2))
        * (0.0254f64 / 32.0).powi(2);
    assert!((bit["tfa_m2"].as_f64().unwrap() / tfa - 1.0).abs() < 1e-12);
    for c in v["constraints"].as_array().unwrap() {
        for key in ["name", "value", "limit", "margin", "ok"] {
            assert!(c.get(key).is_some(), "constraint lacks `{key}`");
        }
        assert_eq!(c["ok"], true, "{c}");
    }
    // The paper's field setting: 20 kN at 16 Hz at 26 L/s (Apo·ζ·ΔPref = 0.008 · 0.5 · 5 MPa).
    let tool = &v["tools"][0];
    assert!((v["flow_rate_m3_s"].as_f64().unwrap() - 0.026).abs() < 1e-15);
    assert!(
        (tool["amplitude_N"].as_f64().unwrap() - 20e3).abs() < 1e-6,
        "{tool}"
    );
    assert!((tool["frequency_Hz"].as_f64().unwrap() - 16.0).abs() < 1e-12);
    assert!((tool["pressure_drop_Pa"].as_f64().unwrap() - 5e6).abs() < 1e-6);
    // SPP is the sum of the components; the flow sits inside the window.
    let sum: f64 = components
        .iter()
        .map(|c| c["pressure_drop_Pa"].as_f64().unwrap())
        .sum();
    assert!((v["spp_Pa"].as_f64().unwrap() / sum - 1.0).abs() < 1e-12);
    let (lo, hi) = (
        v["window"]["q_min_m3_s"].as_f64().unwrap(),
        v["window"]["q_max_m3_s"].as_f64().unwrap(),
    );
    assert!(lo <= 0.026 && 0.026 <= hi, "{lo} {hi}");
    for file in ["hydraulics.html", "spp-flow.svg", "hydraulics.json"] {
        assert!(dir.path().join("out").join(file).exists(), "{file}");
    }
}

/// A flow and a bit depth from the flags, in oilfield units, and a Bingham mud.
#[test]
fn flags_and_oilfield_units_are_read() {
    let dir = tempfile::tempdir().unwrap();
    let (path, _) = edited(
        dir.path(),
        "fann_600 = 48\nfann_300 = 30\nfann_100 = 20\nfann_3 = 4\n",
        "plastic_viscosity = \"18 cP\"\nyield_point = \"12 lbf/100ft2\"\n",
    );
    let v = json_run(
        dir.path(),
        &[
            "hydraulics",
            &path,
            "--flow",
            "400gpm",
            "--bit-depth",
            "3000",
            "--out",
            "out",
        ],
    );
    assert!((v["flow_rate_m3_s"].as_f64().unwrap() - 400.0 * 3.785411784e-3 / 60.0).abs() < 1e-9);
    assert_eq!(v["bit_md_m"], 3000.0);
    // θ600 = 2·18 + 12 = 48, θ300 = 30: the same pipe law as the Fann readings give.
    let n = v["rheology"]["pipe"]["flow_behaviour_index"]
        .as_f64()
        .unwrap();
    assert!((n - 3.32 * (48.0f64 / 30.0).log10()).abs() < 1e-3, "{n}");
    assert_eq!(v["rheology"]["pipe"], v["rheology"]["annulus"]);
}

/// One bad input: the edited file is refused with exit 2, naming the file, the line of `at`
/// and `key`, and the `needle`.
fn refused_at(from: &str, to: &str, at: &str, key: &str, needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let (path, text) = edited(dir.path(), from, to);
    let stderr = refused(dir.path(), &["hydraulics", &path], 2);
    let line = line_of(&text, at);
    for expected in [
        format!("well.toml:{line}"),
        key.to_string(),
        needle.to_string(),
    ] {
        assert!(stderr.contains(&expected), "`{expected}` not in {stderr}");
    }
}

#[test]
fn fann_readings_out_of_order_are_refused() {
    refused_at(
        "fann_600 = 48",
        "fann_600 = 28",
        "fann_600",
        "fluid.fann_600",
        "must rise with speed",
    );
    refused_at(
        "fann_3 = 4",
        "fann_3 = 25",
        "fann_3 =",
        "fluid.fann_3",
        "must rise with speed",
    );
}

#[test]
fn a_flow_behaviour_index_outside_the_range_is_refused() {
    refused_at(
        "fann_600 = 48",
        "fann_600 = 70",
        "fann_600",
        "fluid.fann_600",
        "outside (0.1, 1]",
    );
}

#[test]
fn bad_nozzles_and_a_zero_tfa_are_refused() {
    refused_at(
        "nozzles = \"3x13, 2x12\"",
        "nozzles = \"3x13, 2y12\"",
        "nozzles",
        "bit.nozzles",
        "2y12",
    );
    refused_at(
        "nozzles = \"3x13, 2x12\"",
        "tfa = 0",
        "tfa",
        "bit.tfa",
        "the total flow area must be within 5e-7 to 0.05 m², found 0",
    );
}

#[test]
fn a_datum_without_its_flow_rate_is_refused() {
    let mwd = "[mwd]                    # mud-pulse MWD (assumed)\npressure_drop = \"1.0 MPa\"\n";
    refused_at(
        &format!("{mwd}flow_rate = \"26 L/s\"\n"),
        mwd,
        "[mwd]",
        "mwd.flow_rate",
        "needs the flow rate",
    );
    refused_at(
        "no_load_flow_rate = \"26 L/s\"\n",
        "",
        "[motor]",
        "motor.no_load_flow_rate",
        "needs the flow rate",
    );
}

#[test]
fn a_flow_outside_the_ranges_is_refused_naming_the_flag_or_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let stderr = refused(
        dir.path(),
        &["hydraulics", common::WELL_XX1_TOML, "--flow", "40L/s"],
        2,
    );
    assert!(
        stderr.contains("--flow") && stderr.contains("outside the motor flow range"),
        "{stderr}"
    );
    refused_at(
        "rop = \"12 m/h\"\nflow_rate = \"26 L/s\"",
        "rop = \"12 m/h\"\nflow_rate = \"35 L/s\"",
        "flow_rate = \"35",
        "operation.flow_rate",
        "outside the motor flow range",
    );
    let stderr = refused(
        dir.path(),
        &["hydraulics", common::WELL_XX1_TOML, "--flow", "fast"],
        2,
    );
    assert!(stderr.contains("--flow"), "{stderr}");
    let stderr = refused(
        dir.path(),
        &["hydraulics", common::WELL_XX1_TOML, "--tool", "none such"],
        2,
    );
    assert!(
        stderr.contains("--tool") && stderr.contains("agitator 4.75 in"),
        "{stderr}"
    );
}

#[test]
fn an_empty_window_reports_the_conflicting_constraints() {
    let dir = tempfile::tempdir().unwrap();
    let (path, _) = edited(
        dir.path(),
        "max_pressure = \"5000 psi\"",
        "max_pressure = \"3000 psi\"",
    );
    let stderr = refused(dir.path(), &["hydraulics", &path], 2);
    for needle in [
        "well.toml",
        "operating window is empty",
        "hole_cleaning_flow",
        "`spp`",
    ] {
        assert!(stderr.contains(needle), "`{needle}` not in {stderr}");
    }
    let (path, _) = edited(
        dir.path(),
        "min_flow_rate = \"22 L/s\"",
        "min_flow_rate = \"29 L/s\"",
    );
    let stderr = refused(dir.path(), &["hydraulics", &path, "--flow", "27L/s"], 2);
    assert!(
        stderr.contains("hole_cleaning_flow") && stderr.contains("motor_flow_max"),
        "{stderr}"
    );
}

#[test]
fn a_tool_range_beyond_its_curve_is_refused() {
    let reference = "reference_flow_rate = \"26 L/s\"\nreference_density = 1200\nreference_pressure_drop = \"5 MPa\"\nreference_frequency = 16\npump_open_area = \"0.008 m2\"   # shock tool (12.4 in2)\npulse_ratio = 0.5\n";
    let curve = "curve = [[\"20 L/s\", \"3 MPa\", 12, \"12 kN\"], [\"28 L/s\", \"6 MPa\", 17, \"24 kN\"]]\n";
    refused_at(
        reference,
        curve,
        "flow_range = [\"18 L/s\"",
        "hot_tool[0].flow_range",
        "never extrapolated",
    );
}

/// The other commands still read the reference well (the hydraulics tables are optional
/// inputs they ignore).
#[test]
fn a_scenario_without_hydraulics_is_refused_by_the_hydraulics_command_only() {
    let dir = tempfile::tempdir().unwrap();
    let text = well_text();
    let cut = text.find("\n# Hydraulics (MODEL.md Section 14)").unwrap();
    let text = text[..cut].replace(
        "fann_600 = 48\nfann_300 = 30\nfann_100 = 20\nfann_3 = 4\n",
        "",
    );
    let path = write_file(dir.path(), "plain.toml", &text);
    let stderr = refused(dir.path(), &["hydraulics", path.to_str().unwrap()], 2);
    assert!(
        stderr.contains("no hydraulics inputs") && stderr.contains("[bit]"),
        "{stderr}"
    );
    hotadvisor(dir.path())
        .args(["static", path.to_str().unwrap(), "--out", "out"])
        .assert()
        .success();
}
