//! Optimisation on the flow rate (issue 19 item 3, MODEL.md Sections 10 and 14): with a tool
//! catalogue, `optimize` and `plan` search Q, D and the tool; Fa and f follow from Q, every
//! hydraulic constraint holds (at every depth of a plan), and each recommendation carries its
//! pressure budget; `--free-box` keeps the free (Fa, f) box, labelled as a study.

mod common;

use common::json_run;
use serde_json::Value;

/// The reference well's tool: f = 16·Q/Qref, Fa = Apo·ζ·ΔPref·(Q/Qref)² (ρ = ρref).
fn tool_at(q: f64) -> (f64, f64) {
    let ratio = q / 0.026;
    (16.0 * ratio, 0.008 * 0.5 * 5e6 * ratio * ratio)
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn assert_budget_holds(h: &Value, q: f64) {
    assert!(
        (f(&h["flow_rate_m3_s"]) - q).abs() < 1e-15,
        "{}",
        h["flow_rate_m3_s"]
    );
    for c in h["constraints"].as_array().unwrap() {
        assert_eq!(c["ok"], true, "{c}");
    }
}

#[test]
fn optimize_searches_the_flow_and_each_recommendation_carries_its_budget() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_run(
        dir.path(),
        &[
            "optimize",
            common::WELL_XX1_TOML,
            "--budget",
            "10",
            "--no-extras",
            "--out",
            "out",
        ],
    );
    assert!(
        v["search_box"].as_str().unwrap().starts_with("flow rate"),
        "{}",
        v["search_box"]
    );
    let recs = v["recommendations"].as_array().unwrap();
    assert!(!recs.is_empty());
    for r in recs {
        let q = f(&r["flow_rate_m3_s"]);
        assert_eq!(r["tool"], "agitator 4.75 in");
        let (hz, fa) = tool_at(q);
        assert!(
            (f(&r["frequency_Hz"]) - hz).abs() < 1e-9
                && (f(&r["amplitude_N"]) / fa - 1.0).abs() < 1e-12,
            "{r}"
        );
        let h = &r["hydraulics"];
        assert_budget_holds(h, q);
        let w = &h["window"];
        assert!(f(&w["q_min_m3_s"]) <= q && q <= f(&w["q_max_m3_s"]));
    }
    let free = json_run(
        dir.path(),
        &[
            "optimize",
            common::WELL_XX1_TOML,
            "--budget",
            "8",
            "--no-extras",
            "--free-box",
            "--out",
            "free",
        ],
    );
    assert_eq!(free["search_box"], "free (Fa, f) box (study)");
    assert!(free["recommendations"][0]["hydraulics"].is_null());
}

#[test]
fn a_plan_searches_one_flow_that_holds_at_every_depth() {
    let dir = tempfile::tempdir().unwrap();
    let v = json_run(
        dir.path(),
        &[
            "plan",
            common::WELL_XX1_TOML,
            "--depths",
            "3",
            "--budget",
            "8",
            "--no-band",
            "--out",
            "out",
        ],
    );
    assert!(v["search_box"].as_str().unwrap().starts_with("flow rate"));
    let r = &v["recommendations"][0];
    let q = f(&r["flow_rate_m3_s"]);
    assert_budget_holds(&r["hydraulics"], q);
    let spp = r["spp_by_depth"].as_array().unwrap();
    assert_eq!(spp.len(), 3);
    // The losses grow with the string: SPP rises with bit depth, and stays under the limit.
    let limit = 5000.0 * 6894.757293168361 * 0.95;
    for pair in spp.windows(2) {
        assert!(f(&pair[1]["spp_Pa"]) > f(&pair[0]["spp_Pa"]));
    }
    assert!(spp.iter().all(|p| f(&p["spp_Pa"]) <= limit));
    assert!(std::fs::read_to_string(dir.path().join("out/plan.html"))
        .unwrap()
        .contains("Standpipe pressure against bit depth"));
}

/// Issue 19 item 5: the hydraulics of one evaluation cost under 1 % of a reduced dynamic run.
/// A flow-searched evaluation needs only the tool's drop, frequency and force at its flow (the
/// windows are found once per problem); the full pressure budget with its constraints is
/// what a recommendation adds, so that is what is timed here, against one reduced run of the
/// reference well (both on one thread).
#[test]
fn the_hydraulics_of_an_evaluation_cost_under_one_percent_of_a_reduced_run() {
    use hotadvisor::analysis::evaluate;
    use hotadvisor::analysis::hydraulics::circulating_system;
    use hotadvisor::dynamics::RunSpec;
    use hotadvisor::hydraulics::evaluate_constraints;
    use hotadvisor::scenario::HotSetting;
    use std::time::Instant;
    let scenario = common::well_xx1();
    let inputs = scenario.hydraulics.as_ref().unwrap();
    let system = circulating_system(&scenario, inputs, inputs.tools.first());
    let repeats = 200;
    let start = Instant::now();
    let mut spp = 0.0;
    for i in 0..repeats {
        let q = 0.022 + 0.006 * i as f64 / repeats as f64;
        let budget = system.budget(q).unwrap();
        spp += budget.spp_pa;
        assert!(!evaluate_constraints(&system, &inputs.limits, &budget).is_empty());
    }
    let hydraulics_s = start.elapsed().as_secs_f64() / repeats as f64;
    assert!(spp > 0.0);
    let spec = RunSpec::reduced(&scenario);
    let start = Instant::now();
    let setting = HotSetting {
        amplitude_n: 20e3,
        frequency_hz: 16.0,
        placement_m: 206.3,
        further_placements_m: Default::default(),
    };
    evaluate(&scenario, setting, &spec).unwrap();
    let run_s = start.elapsed().as_secs_f64();
    eprintln!(
        "hydraulics of one evaluation {:.2} µs, reduced run {:.3} s: {:.2e} of a run",
        hydraulics_s * 1e6,
        run_s,
        hydraulics_s / run_s
    );
    assert!(hydraulics_s < 0.01 * run_s, "{hydraulics_s} s vs {run_s} s");
}
