//! The monitor learns the tool's effect as slides come in (MODEL.md 16.1, issue 28 item 4):
//! slides written from the model at δ0 = 0.15 mm (the `calibrate hot` tests' generator) are
//! fed to the monitor. After two slides at one bit depth it says what it still needs (one more
//! slide, at one more bit depth) and gives no number; after the four slides at two depths it
//! gives δ0 back within 20 % with its interval, the same value `calibrate hot`'s fit gives
//! on the same readings, in the JSON and on the page.

mod common;
#[path = "common/hot_slides.rs"]
mod hot_slides;

use hot_slides::{slide_log, truth, SLIDES};
use hotadvisor::job::JobContext;
use hotadvisor::measured::rig_log::parse_rig_csv;
use hotadvisor::monitor::{monitor_log, HotLearningState, Monitor, MonitorOptions};
use hotadvisor::scenario::Scenario;
use std::sync::atomic::AtomicBool;

const WRITTEN_DELTA0_MM: f64 = 0.15;

fn run<'a>(scenario: &'a Scenario, slides: &[(f64, f64, f64)]) -> Monitor<'a> {
    let log = parse_rig_csv(&slide_log(scenario, slides, 3e3), "slides.csv").unwrap();
    monitor_log(
        scenario,
        &log,
        MonitorOptions::default(),
        &JobContext::quiet(&AtomicBool::new(false)),
    )
}

#[test]
fn slides_as_they_come_in_give_the_tool_effect_back() {
    let scenario = common::well_xx1();
    let level = [1.5e3, -1.5e3, -0.75e3, 0.75e3];
    let slides: Vec<(f64, f64, f64)> = SLIDES
        .iter()
        .zip(level)
        .map(|(&(md, wob), offset)| {
            let (free, drag) = truth(&scenario, md, wob, Some(WRITTEN_DELTA0_MM));
            (md, wob, free - drag + offset)
        })
        .collect();

    // Two slides at one bit depth: not enough, and it says what is missing.
    let m = run(&scenario, &slides[..2]);
    let learning = m.hot_learning.as_ref().expect("XX-1 has a HOT");
    assert_eq!(learning.slides.len(), 2);
    assert_eq!(
        learning.state,
        HotLearningState::NeedsSlides {
            slides: 2,
            depths: 1,
            more_slides: 1,
            more_depths: 1
        }
    );
    let json = hotadvisor::monitor::json::monitor_json(&m);
    assert_eq!(json["hot_learning"]["status"], "needs_slides");
    assert!(json["hot_learning"]["value"].is_null());
    let text = learning.describe();
    assert!(
        text.contains("1 more slide(s), at 1 more bit depth(s) needed"),
        "{text}"
    );

    // All four: δ0 within 20 % of the written value, with an interval around it.
    let m = run(&scenario, &slides);
    let learning = m.hot_learning.as_ref().unwrap();
    let HotLearningState::Fitted(fit) = &learning.state else {
        panic!("expected a fit: {:?}", learning.state);
    };
    println!(
        "written δ0 {WRITTEN_DELTA0_MM} mm: learned {} mm ({}–{} mm), DR {}",
        fit.value, fit.low, fit.high, fit.drag_reduction
    );
    assert!((fit.value / WRITTEN_DELTA0_MM - 1.0).abs() < 0.2, "{fit:?}");
    assert!(fit.low < fit.value && fit.value < fit.high);
    assert_eq!((fit.n_slides, fit.n_depths), (4, 2));
    assert!(fit.alarm.is_none());
    // The same fit `calibrate hot` makes on the same readings.
    let again = hotadvisor::calibrate::fit_hot(
        &scenario,
        &learning.slides,
        hotadvisor::calibrate::HotFitOptions::new(learning.unknown),
        &JobContext::quiet(&AtomicBool::new(false)),
    )
    .unwrap();
    assert_eq!(again.value, fit.value);
    let json = hotadvisor::monitor::json::monitor_json(&m);
    let h = &json["hot_learning"];
    assert_eq!(h["status"], "fitted");
    assert_eq!(h["unknown"], "delta0");
    assert_eq!(h["value"].as_f64().unwrap(), fit.value);
    assert!(h["low"].as_f64().unwrap() < h["high"].as_f64().unwrap());
    let page = hotadvisor::pages::monitor::live_html(&scenario, &m);
    assert!(
        page.contains("The tool&#39;s effect learned from the slides")
            || page.contains("The tool's effect learned from the slides"),
        "no learning section"
    );
    assert!(
        page.contains(&format!("{:.3} mm", fit.value)),
        "no fitted value on the page"
    );

    // Without a tool there is nothing to learn.
    let mut no_tool = scenario.clone();
    no_tool.hot.setting.amplitude_n = 0.0;
    assert!(run(&no_tool, &slides[..1]).hot_learning.is_none());
}
