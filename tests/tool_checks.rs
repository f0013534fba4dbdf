//! Every tool checked, end to end (issue 30 item 5): with `--tools 2` on the reference well
//! each tool's buckling is checked against the sliding string's own buckled intervals
//! (recomputed here from the assessment, not from the page), each tool's pressure drop is the
//! tool law of MODEL.md 14 at the recommended flow, `plan` and `optimize` give the same
//! buckling statement at TD for the same placement, and a best run whose mean WOB leaves the
//! set-point band says so in words.

mod common;

use common::*;
use hotadvisor::analysis::{check, tool_checks};
use hotadvisor::dynamics::RunSpec;
use hotadvisor::pages::tool_words::buckling_statement;
use hotadvisor::scenario::{FurtherPlacements, HotSetting, Scenario};
use hotadvisor::units::UnitSystem;
use serde_json::Value;

/// The reference well with the two tools `--tools 2` runs.
fn two_tools() -> Scenario {
    well_xx1().with_tool_count(2).expect("two tools")
}

/// The setting of a recommendation's JSON: tool 1's placement, the others', the frequency.
fn setting_of(rec: &Value) -> HotSetting {
    let placements: Vec<f64> = rec["placements_m"]
        .as_array()
        .expect("placements_m")
        .iter()
        .map(|p| p.as_f64().unwrap())
        .collect();
    let mut setting = HotSetting::single(
        rec["amplitude_N"].as_f64().unwrap(),
        rec["frequency_Hz"].as_f64().unwrap(),
        placements[0],
    );
    setting.further_placements_m = FurtherPlacements::new(&placements[1..]).unwrap();
    setting
}

/// `optimize --tools 2`, small budget: the console, `optimize.json` and `index.html`.
fn optimize_two_tools(dir: &std::path::Path) -> (String, Value, String) {
    let out = succeed(
        hotadvisor(&repo(""))
            .args(["optimize", "scenarios/well-xx1.toml", "--tools", "2"])
            .args(["--budget", "12", "--no-extras", "--out"])
            .arg(dir),
    );
    let console = String::from_utf8_lossy(&out.stdout).to_string();
    let json = read_json(&dir.join("optimize.json"));
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    (console, json, html)
}

#[test]
fn with_two_tools_each_tool_is_checked_and_tool_2_in_the_buckled_lateral_is_said_so() {
    let dir = tempfile::tempdir().unwrap();
    let (console, json, html) = optimize_two_tools(dir.path());
    let scenario = two_tools();
    let recs = json["recommendations"].as_array().unwrap();
    assert!(!recs.is_empty());
    let mut tool_2_buckled = 0;
    for rec in recs {
        let checks = rec["tool_checks"].as_array().expect("tool_checks");
        assert_eq!(checks.len(), 2, "{rec}");
        // The string of this recommendation, assessed here: a tool is in a buckled interval
        // exactly when its span overlaps one of the sliding string's intervals.
        let setting = setting_of(rec);
        let mesh = scenario.mesh_with_hots_at(&setting.placements_m()).unwrap();
        let sliding = check(&scenario, &mesh).sliding;
        for (i, (tool, (upper, lower))) in checks.iter().zip(mesh.hot_nodes()).enumerate() {
            assert_eq!(tool["tool"], i + 1);
            let (top, bottom) = (mesh.node_md_m[upper], mesh.node_md_m[lower]);
            let md = tool["md_m"].as_array().unwrap();
            assert!((md[0].as_f64().unwrap() - top).abs() < 1e-9);
            assert!((md[1].as_f64().unwrap() - bottom).abs() < 1e-9);
            let inside = sliding
                .sinusoidal
                .iter()
                .chain(&sliding.helical)
                .find(|iv| iv.top_md_m <= bottom && top <= iv.bottom_md_m);
            assert_eq!(
                inside.is_some(),
                !tool["buckled_interval_md_m"].is_null(),
                "tool {} at {top:.0}–{bottom:.0} m MD",
                i + 1
            );
            if i == 1 && inside.is_some() {
                tool_2_buckled += 1;
            }
            // Each tool's drop once: ΔP = ΔPref·(ρ/ρref)·(Q/Qref)² with the catalogue's
            // 5 MPa at 26 L/s and the mud at the reference density (MODEL.md 14).
            let q = rec["flow_rate_m3_s"].as_f64().unwrap();
            let expected = 5e6 * (q / 0.026).powi(2);
            let drop = tool["pressure_drop_Pa"].as_f64().unwrap();
            assert!((drop - expected).abs() < 1.0, "{drop} vs {expected}");
        }
    }
    // The case the issue saw: tool 2 about 700 m above the bit sits in the sinusoidally
    // buckled interval 2880–3240 m MD, and the page, the console and the JSON say so.
    assert!(
        tool_2_buckled > 0,
        "no recommendation puts tool 2 in the lateral's interval"
    );
    let best = &recs[0];
    let statement = best["buckling_statement"].as_str().unwrap();
    let t2 = &best["tool_checks"][1];
    if let Some(iv) = t2["buckled_interval_md_m"].as_array() {
        let md = t2["md_m"].as_array().unwrap();
        let clause = format!(
            "tool 2 ({:.0}–{:.0} m MD) sits in {} buckling {:.0}–{:.0} m MD",
            md[0].as_f64().unwrap(),
            md[1].as_f64().unwrap(),
            t2["buckling"].as_str().unwrap(),
            iv[0].as_f64().unwrap(),
            iv[1].as_f64().unwrap()
        );
        assert!(statement.contains(&clause), "{statement}");
    }
    assert!(
        console.contains(&format!("buckling: {statement}")),
        "{console}"
    );
    assert!(html.contains(statement), "the page's first screen");
    assert!(html.contains("Recommendation 1: every tool checked"));
    // The budget names each tool once, with its number.
    for n in [1, 2] {
        let line = format!("tool {n}, agitator 4.75 in (");
        assert_eq!(console.matches(&line).count(), 1, "{line} in {console}");
    }
    // The chart-free search line says what was searched: the flow window, not Fa and f.
    assert!(html.contains("flow rate 22.0 L/s"), "search box");
}

/// `plan` at TD and `optimize` at the scenario's bit depth (TD) word the buckling of one
/// placement alike: the plan's statement is the one the shared function gives for the
/// optimizer's scenario with the plan's tools.
#[test]
fn plan_and_optimize_give_the_same_buckling_statement_at_td() {
    let dir = tempfile::tempdir().unwrap();
    let plan = json_run(
        dir.path(),
        &[
            "plan",
            &repo("scenarios/well-xx1.toml").display().to_string(),
            "--tools",
            "2",
            "--depths",
            "2",
            "--budget",
            "8",
            "--no-band",
        ],
    );
    let rec = &plan["recommendations"][0];
    let at_td = &rec["tool_checks_at_td"];
    let scenario = two_tools();
    let depths = plan["depths_m"].as_array().unwrap();
    let td = depths[depths.len() - 1].as_f64().unwrap();
    assert!(
        (td - scenario.operation.bit_md_m).abs() < 1e-9,
        "the plan ends at TD"
    );
    let spec = RunSpec::reduced(&scenario);
    let optimize_side = tool_checks(&scenario, &spec, &setting_of(rec), None).unwrap();
    assert_eq!(
        at_td["buckling_statement"].as_str().unwrap(),
        buckling_statement(&optimize_side, UnitSystem::Si)
    );
    assert!(at_td["buckling_statement"]
        .as_str()
        .unwrap()
        .starts_with("sliding with WOB 80.0 kN (17.98 klbf) at 3778 m MD: "));
}

#[test]
fn a_best_run_whose_wob_leaves_the_set_point_band_says_so_in_words() {
    let dir = tempfile::tempdir().unwrap();
    let (console, json, html) = optimize_two_tools(dir.path());
    // The band is set point × (1 ± WOB fluctuation limit), 80 kN ± 15 %: the rock bit turns
    // the drag the tools save into WOB, and the mean WOB gained is in the JSON.
    let gain = json["recommendations"][0]["wob_gain_N"].as_f64().unwrap();
    let off = gain / 80e3;
    assert!(off > 0.15, "this case leaves the band: {off}");
    let words = format!(
        "{:.0} % above, outside the ±15 % the WOB fluctuation limit allows",
        100.0 * off
    );
    let line = console
        .lines()
        .find(|l| l.starts_with("WOB in the best run: "))
        .expect("the WOB line");
    assert!(
        line.contains("against the set point 80.0 kN (17.98 klbf)"),
        "{line}"
    );
    assert!(line.contains(&words), "{line} lacks {words}");
    assert!(html.contains(&words), "the page says it too");
}
