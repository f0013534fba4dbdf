//! The monitor re-plans the placement at every stand (issue 33 item 4, issue 28 item 4):
//! - F-4's GwdTime log read whole gives one plan update per stand of the string's new depth,
//!   each with the placement searched again at the measured factor (the same advice as the
//!   section plan run by hand on the scenario with that factor) and the statement of whether
//!   it moved against the pre-job plan and the previous stand, by the stated rule;
//! - followed, the refit and the update run on the worker: the reader reads the whole log
//!   while the first search runs, and newer stands supersede the searches still running;
//! - a sound learned δ0 is what the update runs with (the same update as the scenario with
//!   that δ0 written in), and the update says so;
//! - a `--plan` that is not a plan.json is refused naming the file and the key.

mod common;
#[allow(dead_code)] // the slide log writer is the learning tests'
#[path = "common/hot_slides.rs"]
mod hot_slides;

use common::{fails_with, repo, write_file};
use hotadvisor::calibrate::{fit_hot, HotFitOptions, HotUnknown};
use hotadvisor::job::JobContext;
use hotadvisor::measured::rig_log::read_rig_log;
use hotadvisor::monitor::{
    monitor_plan_options, plan_update, with_worker, Advice, Monitor, MonitorJob, MonitorOptions,
    PlanRequest, HOLD_DRAG_REDUCTION,
};
use hotadvisor::plan::plan_section;
use hotadvisor::scenario::Scenario;
use std::sync::atomic::AtomicBool;

const F4: &str = "scenarios/volve-f4-tubing-on-dp.toml";

fn f4() -> Scenario {
    Scenario::from_path(&repo(F4)).unwrap()
}

/// A pre-job plan's advice: the tool 400 m from the bit, 30 kN at 15 Hz (the paper's base).
fn pre_job() -> Advice {
    Advice {
        placement_from_bit_m: 400.0,
        amplitude_n: 30e3,
        frequency_hz: 15.0,
        flow_m3_s: None,
        tool: None,
        worst_drag_reduction: f64::NAN,
        slide_limit_md_with_hot: None,
        tool_index: None,
    }
}

/// `scenario` with the measured factor `mu` in place of the cased one (F-4's string is in
/// casing to TD), as the plan update runs it.
fn with_cased_factor(scenario: &Scenario, mu: f64) -> Scenario {
    let mut at = scenario.clone();
    at.wellbore.friction_factor_cased = mu;
    at.wellbore.friction_factor_cased_given = true;
    at
}

#[test]
fn f4_replans_the_placement_at_every_stand_and_says_whether_it_moved() {
    let scenario = f4();
    let log = read_rig_log(&common::f4_gwdtime_parts()).unwrap();
    let stop = AtomicBool::new(false);
    let mut m = Monitor::new(&scenario, MonitorOptions::default());
    m.pre_job = Some(pre_job());
    m.push(&log, 0..log.len());
    m.advance(true, &stop);
    let stand = m.options.stand_length_m;
    let updates = &m.plan_updates;
    // The string runs in from about 2090 m to TD (2616 m) in the window: a dozen stands.
    assert!(updates.len() >= 10, "{} plan updates", updates.len());
    for pair in updates.windows(2) {
        assert!(
            pair[1].bit_md_m >= pair[0].bit_md_m + stand,
            "one per stand"
        );
    }
    let mut previous: Option<&Advice> = None;
    let (mut advised, mut held) = (0, 0);
    for u in updates {
        println!(
            "{:.1} m: μ {:.3}: {:?} {:?} ({} runs, {:.2} s)",
            u.bit_md_m,
            u.friction_factor,
            u.advice.as_ref().map(Advice::describe),
            u.advice_note,
            u.replan_runs,
            u.replan_wall_s
        );
        assert_eq!(u.hot_effect.source, "scenario", "F-4 has no HOT to learn");
        let Some(a) = &u.advice else {
            assert!(u.advice_note.is_some(), "no advice without a reason");
            continue;
        };
        advised += 1;
        assert!(u.replan_runs > 0);
        // The moves, by the rule: more than 15 m of placement, 1 kN of Fa or 0.2 Hz (the
        // free box: no flow).
        let pre = pre_job();
        let mut expected = vec![("pre_job_plan", &pre)];
        if let Some(p) = previous {
            expected.push(("previous_stand", p));
        }
        assert_eq!(u.moves.len(), expected.len());
        for (mv, (against, from)) in u.moves.iter().zip(expected) {
            assert_eq!(mv.against, against);
            let dp = a.placement_from_bit_m - from.placement_from_bit_m;
            assert!((mv.placement_moved_m - dp).abs() < 1e-9);
            let moved = dp.abs() > 15.0
                || (a.amplitude_n - from.amplitude_n).abs() > 1e3
                || (a.frequency_hz - from.frequency_hz).abs() > 0.2;
            assert_eq!(mv.moved, moved, "{}", mv.text);
            let says = if mv.moved {
                "the advice moved"
            } else {
                "did not move"
            };
            assert!(mv.text.contains(says), "{}", mv.text);
            assert!(mv.text.contains(" ft"), "oilfield units too: {}", mv.text);
        }
        // A hold keeps the standing advice against a best that gains at most 1 pp.
        if let Some(h) = &u.held_against {
            held += 1;
            let p = previous.expect("only a standing advice can hold");
            assert_eq!(a.placement_from_bit_m, p.placement_from_bit_m);
            assert!((0.0..=HOLD_DRAG_REDUCTION).contains(&h.gain), "{h:?}");
            let apart = (h.searched.placement_from_bit_m - a.placement_from_bit_m).abs() > 15.0
                || (h.searched.amplitude_n - a.amplitude_n).abs() > 1e3
                || (h.searched.frequency_hz - a.frequency_hz).abs() > 0.2;
            assert!(apart, "the search's best is other advice: {h:?}");
            let note = u.held_note_in(&hotadvisor::monitor::Recorded).unwrap();
            assert!(note.contains("the advice holds"), "{note}");
        }
        previous = Some(a);
    }
    assert!(advised >= 8, "{advised} re-planned updates");
    // F-4's objective is flat near its best: the advice holds at least once.
    assert!(held >= 1, "no update held its advice");

    // The first update's advice is the section plan's, run by hand with the measured factor
    // in place of the cased one (the string is in casing to TD on F-4).
    let first = updates.iter().find(|u| u.advice.is_some()).unwrap();
    assert_eq!(first.applies_to, "cased");
    let at = with_cased_factor(&scenario, first.friction_factor);
    let ctx = JobContext::quiet(&stop);
    let options = monitor_plan_options(&at, None);
    let by_hand = plan_section(
        &at,
        &first.depths_m,
        &[],
        Some(first.h_min_n),
        options,
        &ctx,
    )
    .unwrap();
    let again = Advice::of_plan(&by_hand).unwrap();
    assert_eq!(first.advice.as_ref(), Some(&again));
    // At the scenario's own factor (0.25) the section is another one: the factor is used.
    let own = plan_section(
        &scenario,
        &first.depths_m,
        &[],
        Some(first.h_min_n),
        options,
        &ctx,
    )
    .unwrap();
    assert_ne!(
        own.recommendations[0].worst_drag_reduction,
        again.worst_drag_reduction
    );

    // A held update, by hand: the plan from the standing advice verifies the search's best
    // first and the standing advice second, at most 1 pp below it.
    let i = updates
        .iter()
        .position(|u| u.held_against.is_some())
        .unwrap();
    let (u, standing) = (
        &updates[i],
        updates[..i].iter().rev().find_map(|p| p.advice.as_ref()),
    );
    let at = with_cased_factor(&scenario, u.friction_factor);
    let options = monitor_plan_options(&at, standing);
    assert_eq!(options.recommendations, 2);
    let by_hand = plan_section(&at, &u.depths_m, &[], Some(u.h_min_n), options, &ctx).unwrap();
    let [best, kept] = &by_hand.recommendations[..] else {
        panic!("two recommendations verified")
    };
    let held = u.held_against.as_ref().unwrap();
    assert_eq!(held.searched, Advice::of_recommendation(best));
    assert_eq!(u.advice.as_ref(), Some(&Advice::of_recommendation(kept)));
    assert_eq!(
        held.gain,
        best.worst_drag_reduction - kept.worst_drag_reduction
    );

    // The JSON and the live page carry it.
    let json = hotadvisor::monitor::json::monitor_json(&m);
    let advice_json = updates
        .iter()
        .rev()
        .find(|u| u.advice.is_some())
        .map(|u| serde_json::to_value(u).unwrap())
        .unwrap();
    assert!(advice_json["advice"]["placement_from_bit_m"].is_number());
    assert!(advice_json["moves"][0]["moved"].is_boolean());
    assert_eq!(json["plan_updates"], updates.len());
    let by_stand = json["advice_by_stand"].as_array().unwrap();
    assert_eq!(by_stand.len(), updates.len());
    assert!(by_stand.iter().any(|u| u["moves"][0]["text"]
        .as_str()
        .is_some_and(|t| t.contains("pre-job plan"))));
    let page = hotadvisor::pages::monitor::live_html(&scenario, &m);
    assert!(page.contains("re-planned placement") && page.contains("moved?"));
    assert!(page.contains("tool&#39;s effect used") || page.contains("tool's effect used"));
}

#[test]
fn followed_the_reader_keeps_reading_while_a_search_runs_and_newer_stands_supersede_it() {
    let scenario = f4();
    let log = read_rig_log(&common::f4_gwdtime_parts()).unwrap();
    let stop = AtomicBool::new(false);
    let mut m = Monitor::new(&scenario, MonitorOptions::default());
    m.defer_jobs();
    let (requested, readings_at_first, updates_when_read, superseded, last_requested) =
        with_worker(&scenario, |worker| {
            let (mut requested, mut readings_at_first, mut last_requested) = (0, None, None);
            let mut feed = |m: &mut Monitor, rows: std::ops::Range<usize>, finished: bool| {
                m.push(&log, rows);
                m.advance(finished, &stop);
                let jobs = m.take_jobs();
                for job in &jobs {
                    if let MonitorJob::Plan(request) = job {
                        requested += 1;
                        readings_at_first.get_or_insert(m.readings.len());
                        last_requested = Some(request.bit_md_m);
                    }
                }
                worker.post(jobs);
                worker.apply(m);
            };
            for from in (0..log.len()).step_by(1024) {
                feed(&mut m, from..(from + 1024).min(log.len()), false);
            }
            feed(&mut m, log.len()..log.len(), true);
            // The reader is through the whole log; the worker is still on the searches.
            let updates_when_read = m.plan_updates.len();
            while worker.busy() {
                std::thread::sleep(std::time::Duration::from_millis(50));
                worker.apply(&mut m);
            }
            worker.apply(&mut m);
            (
                requested,
                readings_at_first.unwrap(),
                updates_when_read,
                worker.superseded(),
                last_requested.unwrap(),
            )
        });
    println!(
        "{requested} updates asked, {} recorded ({updates_when_read} when the log was read), {superseded} superseded; readings {readings_at_first} at the first request, {} at the end",
        m.plan_updates.len(),
        m.readings.len()
    );
    assert!(requested >= 10);
    assert!(
        m.readings.len() > readings_at_first,
        "the reader went on reading after the first search started"
    );
    assert!(
        updates_when_read < requested,
        "the reader did not wait for every search"
    );
    assert!(superseded >= 1, "a newer stand superseded a search");
    assert_eq!(m.plan_updates.len() + superseded, requested);
    assert_eq!(m.plan_updates.last().unwrap().bit_md_m, last_requested);
}

#[test]
fn a_sound_learned_delta0_is_what_the_plan_update_runs_with() {
    let scenario = common::well_xx1();
    // Slides written at δ0 = 0.15 mm (the `calibrate hot` tests' generator), fitted.
    let slides: Vec<_> = hot_slides::SLIDES
        .iter()
        .map(|&(md, wob)| {
            let (free, drag) = hot_slides::truth(&scenario, md, wob, Some(0.15));
            hot_slides::reading(md, wob, free - drag)
        })
        .collect();
    let stop = AtomicBool::new(false);
    let ctx = JobContext::quiet(&stop);
    let fit = fit_hot(
        &scenario,
        &slides,
        HotFitOptions::new(HotUnknown::Delta0),
        &ctx,
    )
    .unwrap();
    assert!(!fit.at_low_end && !fit.at_high_end && fit.standard_error.is_finite());
    let td_m = scenario.plan.to_md_m.unwrap_or(scenario.operation.bit_md_m);
    let request = |learned| PlanRequest {
        time_s: 0.0,
        bit_md_m: td_m - 60.0,
        mu: 0.25,
        basis: "slack_off",
        learned,
        standing: None,
    };
    let learned = plan_update(
        &scenario,
        &request(Ok((HotUnknown::Delta0, fit.value))),
        &ctx,
    );
    assert_eq!(learned.hot_effect.source, "learned");
    assert_eq!(learned.hot_effect.value, fit.value);
    assert!(learned
        .hot_effect
        .describe()
        .contains("learned from the slides"));
    // The same update as the scenario with that δ0 written in, keeping its own.
    let mut written = scenario.clone();
    written.friction.dahl.presliding_distance_m = fit.value * 1e-3;
    let own = plan_update(&written, &request(Err("not fitted".into())), &ctx);
    assert_eq!(own.hot_effect.source, "scenario");
    assert_eq!(
        learned.sliding_hook_load_with_hot_n,
        own.sliding_hook_load_with_hot_n
    );
    assert_eq!(learned.advice, own.advice);
    assert!(learned.advice.is_some(), "{:?}", learned.advice_note);
    // And not the update at the scenario's own δ0.
    let plain = plan_update(&scenario, &request(Err("not fitted".into())), &ctx);
    assert_ne!(
        plain.sliding_hook_load_with_hot_n,
        learned.sliding_hook_load_with_hot_n
    );
}

#[test]
fn a_pre_job_plan_that_is_not_a_plan_json_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = repo(F4);
    let log = write_file(
        dir.path(),
        "log.csv",
        "time,bit_depth_m,hook_load_kN\n0,100,800\n15,101,800\n",
    );
    let not_json = write_file(dir.path(), "plan.json", "{ recommendations: ");
    let args = |plan: &std::path::Path| {
        vec![
            "monitor".to_string(),
            scenario.display().to_string(),
            "--log".into(),
            log.display().to_string(),
            "--plan".into(),
            plan.display().to_string(),
        ]
    };
    let run = |plan: &std::path::Path, needles: &[&str]| {
        let a = args(plan);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        fails_with(dir.path(), &a, needles);
    };
    run(&not_json, &["plan.json, line 1", "not JSON"]);
    let no_rec = write_file(dir.path(), "empty.json", "{\"recommendations\": []}");
    run(&no_rec, &["empty.json", "recommendations[0]"]);
    let no_key = write_file(
        dir.path(),
        "nokey.json",
        "{\"recommendations\": [{\"amplitude_N\": 1, \"frequency_Hz\": 15}]}",
    );
    run(&no_key, &["nokey.json", "recommendations[0].placement_m"]);
    run(
        &dir.path().join("missing.json"),
        &["--plan", "missing.json"],
    );
}
