//! The monitor's HOT check (MODEL.md Section 16, issue 21 item 4): a slide reading's measured
//! drag (frictionless hook load at the surface WOB less the reading) against the model's
//! drag without the HOT and with it. A synthetic XX-1 log slides twice: once with the hook
//! load the model gives with the tool working, once with the no-tool hook load. The first
//! raises no alarm, the second raises `hot_not_reducing_drag`; each reading's measured drag is
//! the one written into the log; without a tool in the string there is no check.

mod common;

use hotadvisor::job::JobContext;

use hotadvisor::measured::rig_log::{parse_rig_csv, RigLog};
use hotadvisor::monitor::{
    monitor_log, AlarmKind, DragReductions, ModelAt, Monitor, MonitorOptions, Operation,
};
use hotadvisor::scenario::Scenario;
use std::sync::atomic::AtomicBool;

const WOB_N: f64 = 60e3;
const DT_S: f64 = 2.0;

/// The sliding hook loads a working tool (drag D1) and a dead one (D0) give at `bit_md_m`.
struct SlideTruth {
    bit_md_m: f64,
    working_n: f64,
    dead_n: f64,
    frictionless_n: f64,
}

fn truth(scenario: &Scenario, bit_md_m: f64) -> SlideTruth {
    let at = ModelAt::new(scenario, bit_md_m).unwrap();
    let d0 = at.slide_drag_n(at.planned_factor(Operation::Slide), WOB_N);
    let dr = DragReductions::default()
        .at(scenario, bit_md_m, 28.0)
        .unwrap();
    assert!(dr > 0.1, "XX-1's HOT reduces drag: {dr}");
    let h0 = at.frictionless_hook_load_n(WOB_N);
    SlideTruth {
        bit_md_m,
        working_n: h0 - (1.0 - dr) * d0,
        dead_n: h0 - d0,
        frictionless_n: h0,
    }
}

/// A CSV log: in slips, slide with the tool working, in slips, slide with it dead, in slips.
fn slide_log(scenario: &Scenario, first: &SlideTruth, second: &SlideTruth) -> String {
    let block_kn = scenario.operation.block_weight_n / 1e3;
    let mut text = String::from(
        "time_s,bit_depth_m,hole_depth_m,hook_load_kN,rpm,torque_kNm,flow_L_min,spp_kPa,wob_kN\n",
    );
    let mut t = 0.0;
    let mut row = |bit: f64, hook_n: f64, flow: f64, wob_n: f64, t: &mut f64| {
        let k = (*t / DT_S) as usize;
        let noise_n = 3e3 * ((k * 7919 % 13) as f64 / 6.0 - 1.0);
        text.push_str(&format!(
            "{t},{bit:.3},{:.3},{:.3},0,3.0,{flow},{},{:.3}\n",
            bit + 0.05,
            (hook_n + noise_n) / 1e3,
            if flow > 0.0 { 15000 } else { 0 },
            wob_n / 1e3
        ));
        *t += DT_S;
    };
    for (slide, hook) in [(first, first.working_n), (second, second.dead_n)] {
        for _ in 0..30 {
            row(slide.bit_md_m - 1.0, block_kn * 1e3, 0.0, 0.0, &mut t);
        }
        for k in 0..150 {
            // 0.002 m/s of sliding, well below the moving threshold.
            let bit = slide.bit_md_m + 0.002 * DT_S * k as f64;
            row(bit, hook, 1800.0, WOB_N, &mut t);
        }
    }
    for _ in 0..30 {
        row(second.bit_md_m, block_kn * 1e3, 0.0, 0.0, &mut t);
    }
    text
}

#[test]
fn a_slide_with_the_no_tool_drag_raises_the_hot_alarm_and_a_working_tool_does_not() {
    let scenario = common::well_xx1();
    let first = truth(&scenario, 3650.2);
    let second = truth(&scenario, 3700.2);
    let text = slide_log(&scenario, &first, &second);
    let log = parse_rig_csv(&text, "slides.csv").unwrap();
    let m = run(&scenario, &log);
    let slides: Vec<_> = m
        .readings
        .iter()
        .filter(|r| r.raw.operation == Operation::Slide)
        .collect();
    assert_eq!(slides.len(), 2, "{:?}", m.readings);
    for (reading, truth, hook) in [
        (slides[0], &first, first.working_n),
        (slides[1], &second, second.dead_n),
    ] {
        let drag = reading.slide_drag.as_ref().expect("a slide drag");
        assert_eq!(drag.sliding_factor_basis, "planned");
        let written = truth.frictionless_n - hook;
        assert!(
            (drag.measured_n - written).abs() < 3e3,
            "measured drag {} N, written {written} N",
            drag.measured_n
        );
        assert!(drag.model_with_hot_n.unwrap() < drag.model_without_hot_n);
    }
    let hot_alarms: Vec<_> = m
        .alarms
        .iter()
        .filter(|a| a.kind == AlarmKind::HotNotReducingDrag)
        .collect();
    assert_eq!(hot_alarms.len(), 1, "{hot_alarms:?}");
    let alarm = hot_alarms[0];
    assert!((alarm.bit_md_m - second.bit_md_m).abs() < 1.0);
    assert!(alarm.value > alarm.expected_high && alarm.reason.contains("is the tool working"));
    let json = hotadvisor::monitor::json::reading_json(slides[1]);
    assert!(json["slide_drag"]["drag_reduction"].as_f64().unwrap() > 0.1);

    // Without a tool (amplitude 0) the drags are given and no check is made.
    let mut no_tool = scenario.clone();
    no_tool.hot.setting.amplitude_n = 0.0;
    let m = run(&no_tool, &log);
    let drags: Vec<_> = m
        .readings
        .iter()
        .filter_map(|r| r.slide_drag.as_ref())
        .collect();
    assert_eq!(drags.len(), 2);
    assert!(drags
        .iter()
        .all(|d| d.model_with_hot_n.is_none()
            && d.note.as_deref().is_some_and(|n| n.contains("no HOT"))));
    assert!(m
        .alarms
        .iter()
        .all(|a| a.kind != AlarmKind::HotNotReducingDrag));
}

fn run<'a>(scenario: &'a Scenario, log: &RigLog) -> Monitor<'a> {
    monitor_log(
        scenario,
        log,
        MonitorOptions::default(),
        &JobContext::quiet(&AtomicBool::new(false)),
    )
}

/// The plan update with a HOT checks the tool's setting over the remaining depths: the tool
/// adds sliding hook load at every depth (it frees drag), so its slide limit is deeper than
/// the static one or beyond TD; the recommendation keeps the setting only where the tool
/// slides to TD. Without a tool there is no such check.
#[test]
fn the_plan_update_checks_the_hot_over_the_remaining_depths() {
    let scenario = common::well_xx1();
    let mut limits_without = Vec::new();
    for mu in [0.25, 0.8] {
        let p = common::plan_update_at(&scenario, 3000.0, mu);
        assert_eq!(p.sliding_hook_load_with_hot_n.len(), p.depths_m.len());
        for (with, without) in p
            .sliding_hook_load_with_hot_n
            .iter()
            .zip(&p.sliding_hook_load_n)
        {
            assert!(
                with > without,
                "at μ {mu}: {with} N with the HOT, {without} N without"
            );
        }
        if let Some(with) = p.slide_limit_md_with_hot {
            assert!(
                p.slide_limit_md_without_hot.is_some_and(|w| with >= w),
                "{p:?}"
            );
        }
        assert_eq!(
            p.hot_recommendation.contains("keep the tool's setting"),
            p.slide_limit_md_with_hot.is_none(),
            "{}",
            p.hot_recommendation
        );
        limits_without.push(p.slide_limit_md_without_hot);
    }
    assert_eq!(
        limits_without[0], None,
        "XX-1 slides to TD at 0.25 without a tool"
    );
    assert!(
        limits_without[1].is_some(),
        "at 0.8 the static slide limit is inside the section"
    );

    let mut no_tool = scenario.clone();
    no_tool.hot.setting.amplitude_n = 0.0;
    let p = common::plan_update_at(&no_tool, 3000.0, 0.8);
    assert!(p.sliding_hook_load_with_hot_n.is_empty() && p.slide_limit_md_with_hot.is_none());
    assert!(p.hot_recommendation.contains("a HOT is needed beyond it"));
}
