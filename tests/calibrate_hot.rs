//! `calibrate hot`: the tool's effect learned from slides (MODEL.md 16.1, issue 28 item 4).
//!
//! Slides are written from the model itself at a known value, each slide's hook load
//! `H = Hfree(W) − D1(δ0)` with `D1` the mean friction of a reduced force-bit run at the
//! slide's depth and WOB (the same quantity the fit matches), plus noise; the fit must give
//! δ0 back within 20 %. Slides with the tool off (`H = Hfree(W) − D0`, the static sliding
//! drag) must give the range's low end and the alarm. Too few slides, or one bit depth, give
//! "not enough slides" and no number; a log without a WOB curve is refused with exit 2 and
//! nothing written.

mod common;
#[path = "common/hot_slides.rs"]
mod hot_slides;

use hot_slides::{reading, slide_log, truth, SLIDES};

use hotadvisor::calibrate::{fit_hot, HotFitError, HotFitOptions, HotUnknown, SlideReading};
use hotadvisor::dynamics::RunSpec;
use hotadvisor::job::JobContext;
use hotadvisor::optimize::{
    h_min_at_bit_n, Band, HotProblem, UncertaintyRange, Unknown, UnknownSwing, UnknownValue,
};
use hotadvisor::scenario::Scenario;
use std::sync::atomic::AtomicBool;

fn fit(
    scenario: &Scenario,
    slides: &[SlideReading],
) -> Result<hotadvisor::calibrate::HotFit, HotFitError> {
    let stop = AtomicBool::new(false);
    fit_hot(
        scenario,
        slides,
        HotFitOptions::new(HotUnknown::Delta0),
        &JobContext::quiet(&stop),
    )
}

/// Slides written at δ0 = 0.15 mm with noise on every sample (±3 kN) and on each slide's
/// level (±1.5 kN), read from a rig log by the monitor's reading extraction: `calibrate hot`
/// gives δ0 back within 20 %, with an interval narrower than the range, without the alarm, and
/// writes the fragment `[optimize.unknowns]` takes; merged into the scenario, it narrows the
/// band of the scenario's own setting (the δ0 swing shrinks) and moves its DR (issue 28 item 4).
#[test]
fn slides_written_at_a_known_delta0_give_it_back_and_narrow_the_band() {
    let scenario = common::well_xx1();
    let written = 0.15;
    let level = [1.5e3, -1.5e3, -0.75e3, 0.75e3];
    let slides: Vec<(f64, f64, f64)> = SLIDES
        .iter()
        .zip(level)
        .map(|(&(md, wob), offset)| {
            let (free, drag) = truth(&scenario, md, wob, Some(written));
            (md, wob, free - drag + offset)
        })
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("slides.csv");
    std::fs::write(&log, slide_log(&scenario, &slides, 3e3)).unwrap();
    let out = dir.path().join("report");
    common::succeed(
        common::hotadvisor(dir.path())
            .args(["calibrate", "hot", common::WELL_XX1_TOML, "--measured"])
            .arg(&log)
            .arg("--out")
            .arg(&out),
    );
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("calibrate-hot.json")).unwrap()).unwrap();
    let value = json["value"].as_f64().unwrap();
    println!(
        "written δ0 {written} mm: fitted {value} mm ({}–{} mm), DR {}, {} runs",
        json["low"], json["high"], json["drag_reduction"], json["runs"]
    );
    assert!(
        (value / written - 1.0).abs() < 0.2,
        "δ0 {value} mm, written {written} mm"
    );
    let (low, high) = (
        json["low"].as_f64().unwrap(),
        json["high"].as_f64().unwrap(),
    );
    // The slides narrow the range (0.05–0.2 mm) around the value.
    assert!(
        low < value && value < high && high - low < 0.5 * 0.15,
        "{low}–{high} mm"
    );
    assert_eq!(json["n_slides"], 4);
    assert_eq!(json["n_depths"], 2);
    assert!(json["alarm"].is_null());
    let dr = json["drag_reduction"].as_f64().unwrap();
    assert!(dr > 0.1 && dr < 0.6, "DR {dr}");
    // Each slide's measured drag is the one written into the log (the median of its samples).
    for (slide, &(md, wob, hook)) in json["slides"].as_array().unwrap().iter().zip(&slides) {
        let (free, _) = truth(&scenario, md, wob, None);
        let measured = slide["measured_drag_N"].as_f64().unwrap();
        assert!(
            (measured - (free - hook)).abs() < 3e3,
            "{measured} vs {}",
            free - hook
        );
    }
    let fragment = std::fs::read_to_string(out.join("calibrate-hot.toml")).unwrap();
    assert!(
        fragment.contains("[optimize.unknowns]\ndelta0 = { base = "),
        "{fragment}"
    );
    assert!(
        fragment.contains("source = \"calibrate hot on "),
        "{fragment}"
    );
    assert!(
        fragment.contains("[friction.dahl]\ndelta0_mm = "),
        "{fragment}"
    );
    for file in [
        "calibrate-hot.html",
        "calibrate-hot-drag.svg",
        "calibrate-hot-cost.svg",
    ] {
        assert!(out.join(file).exists(), "{file}");
    }
    println!("fragment:\n{fragment}");
    narrows_the_band(&merged(&fragment), (low, high));
}

/// The reference well with `fragment` merged: its `delta0_mm` in `[friction.dahl]` and its
/// `[optimize.unknowns]` block appended.
fn merged(fragment: &str) -> Scenario {
    let text = std::fs::read_to_string(common::repo(common::WELL_XX1_TOML)).unwrap();
    let value = fragment
        .lines()
        .find_map(|l| l.strip_prefix("delta0_mm = "))
        .expect("delta0_mm in the fragment");
    let old = text
        .lines()
        .find(|l| l.starts_with("delta0_mm = "))
        .expect("delta0_mm in well-xx1");
    let unknowns = &fragment[fragment.find("[optimize.unknowns]").unwrap()..];
    let text = format!(
        "{}\n{unknowns}",
        text.replace(old, &format!("delta0_mm = {value}"))
    );
    common::scenario_from(&text)
}

/// The band of the scenario's own setting at its bit depth (MODEL.md 10.1), before (the
/// reference well, δ0 0.05–0.2 mm by default) and after the merge (δ0 over the fit's
/// interval `fitted_mm`, its base the fitted value): the δ0 swing shrinks, the band does
/// not widen, and the base DR moves with δ0.
fn narrows_the_band(after: &Scenario, fitted_mm: (f64, f64)) {
    let before = common::well_xx1();
    let band_of = |s: &Scenario| {
        let spec = RunSpec::reduced(s);
        let problem = HotProblem::new(s, spec).expect("problem");
        let run = problem.evaluate_setting(s.hot.setting, &spec);
        let band = Band::of(s, &spec, h_min_at_bit_n(s));
        let range = band.range(&problem, s.hot.setting, band.at_base(&problem, &run));
        let d0 = range
            .sensitivity
            .iter()
            .find(|x| x.low.unknown == Unknown::PreslidingDistance)
            .cloned()
            .expect("δ0");
        (run.metrics.drag_reduction, range, d0)
    };
    let (dr0, band0, d0_before) = band_of(&before);
    let (dr1, band1, d0_after) = band_of(after);
    let ends_mm = |s: &UnknownSwing| match (s.low.value, s.high.value) {
        (UnknownValue::Number(a), UnknownValue::Number(b)) => (a * 1e3, b * 1e3),
        other => panic!("{other:?}"),
    };
    for (when, dr, band, d0) in [
        ("before", dr0, &band0, &d0_before),
        ("after", dr1, &band1, &d0_after),
    ] {
        let (lo, hi) = ends_mm(d0);
        println!(
            "{when}: DR {:.1} %, band {:.1}–{:.1} %; δ0 {lo:.4}–{hi:.4} mm: DR {:.1}–{:.1} % ({:.1} pp), slide margin {:.1}–{:.1} kN",
            100.0 * dr,
            100.0 * band.drag_reduction_min,
            100.0 * band.drag_reduction_max,
            100.0 * d0.dr_low,
            100.0 * d0.dr_high,
            100.0 * d0.swing(),
            d0.slide_margin_low_n / 1e3,
            d0.slide_margin_high_n / 1e3
        );
    }
    // δ0's range is the fit's interval, and its swing of DR shrinks with it.
    let (lo, hi) = ends_mm(&d0_after);
    assert!(
        (lo - fitted_mm.0).abs() < 1e-3 && (hi - fitted_mm.1).abs() < 1e-3,
        "{lo}–{hi}"
    );
    assert_eq!(ends_mm(&d0_before), (0.05, 0.2));
    assert!(
        d0_after.swing() < 0.5 * d0_before.swing(),
        "{d0_after:?} vs {d0_before:?}"
    );
    // The band's width over the unknowns does not grow, and the base DR moves with δ0
    // (0.1 mm → the fitted value; DR rises with δ0 on this well, MODEL.md 10.1).
    let width = |r: &UncertaintyRange| r.drag_reduction_max - r.drag_reduction_min;
    assert!(
        width(&band1) <= width(&band0) + 1e-9,
        "{band1:?} vs {band0:?}"
    );
    assert!(dr1 > dr0, "DR {dr0} → {dr1}");
}

/// Slides with the tool off (the static sliding drag measured): δ0 at the range's low end
/// and the alarm that the tool is not working as modelled.
#[test]
fn slides_with_the_tool_off_give_the_low_end_and_the_alarm() {
    let scenario = common::well_xx1();
    let slides: Vec<SlideReading> = SLIDES
        .iter()
        .map(|&(md, wob)| {
            let (free, drag) = truth(&scenario, md, wob, None);
            reading(md, wob, free - drag)
        })
        .collect();
    let fit = fit(&scenario, &slides).unwrap();
    assert_eq!(fit.value, 0.05, "{fit:?}");
    assert!(fit.at_low_end && !fit.at_high_end);
    let alarm = fit.alarm.as_deref().expect("the alarm");
    assert!(alarm.contains("not working as modelled"), "{alarm}");
    assert!(fit.scenario_fragment("log.csv").contains("# ALARM: "));
    // Every slide's measured drag is above the model with the tool even at its weakest.
    assert!(fit
        .slides
        .iter()
        .all(|s| s.drags.measured_drag_n > s.with_hot.drag_with_hot_n));
}

/// Fewer than 3 slides, or 3 at one bit depth, give "not enough slides" and no number,
/// before any run.
#[test]
fn too_few_slides_or_one_bit_depth_are_not_enough() {
    let scenario = common::well_xx1();
    let two = [reading(3450.0, 5e4, 9e5), reading(3600.0, 5e4, 9e5)];
    let one_depth = [
        reading(3450.0, 5e4, 9e5),
        reading(3452.0, 6e4, 9e5),
        reading(3455.0, 7e4, 9e5),
    ];
    for (slides, depths) in [(&two[..], 2), (&one_depth[..], 1)] {
        let err = fit(&scenario, slides).unwrap_err();
        assert!(
            matches!(err, HotFitError::NotEnoughSlides { depths: d, .. } if d == depths),
            "{err:?}"
        );
        assert!(err.to_string().starts_with("not enough slides"), "{err}");
    }
    let mut no_tool = scenario.clone();
    no_tool.hot.setting.amplitude_n = 0.0;
    assert_eq!(fit(&no_tool, &one_depth).unwrap_err(), HotFitError::NoTool);
    let mut empirical = scenario.clone();
    empirical.friction.scheme = hotadvisor::dynamics::FrictionScheme::DrEmpirical;
    let err = fit(&empirical, &one_depth).unwrap_err();
    assert!(err.to_string().contains("use --fit force"), "{err}");
}

/// Bad input on the command line: a log without a WOB curve (the key and the flag named),
/// too few slides, a reversed range; each exit 2 with nothing written.
#[test]
fn bad_slide_logs_and_flags_exit_2_with_nothing_written() {
    let scenario = common::well_xx1();
    let dir = tempfile::tempdir().unwrap();
    let with_wob = slide_log(&scenario, &[(3450.0, 5e4, 9e5), (3600.0, 5e4, 9e5)], 0.0);
    let without: String = with_wob
        .lines()
        .map(|l| l.rsplit_once(',').unwrap().0.to_string() + "\n")
        .collect();
    std::fs::write(dir.path().join("no-wob.csv"), without).unwrap();
    std::fs::write(dir.path().join("two.csv"), with_wob).unwrap();
    let run = |log: &str, extra: &[&str]| {
        let mut args = vec!["calibrate", "hot", common::WELL_XX1_TOML, "--measured", log];
        args.extend_from_slice(extra);
        common::refused(dir.path(), &args, 2)
    };
    let err = run("no-wob.csv", &[]);
    assert!(
        err.contains("no-wob.csv") && err.contains("`wob`") && err.contains("--measured"),
        "{err}"
    );
    let err = run("two.csv", &[]);
    assert!(
        err.contains("not enough slides: 2 slide reading(s)"),
        "{err}"
    );
    let err = run("two.csv", &["--range", "0.2,0.05"]);
    assert!(
        err.contains("--range") && err.contains("0 < LOW < HIGH"),
        "{err}"
    );
    let err = run("two.csv", &["--range", "0.05"]);
    assert!(err.contains("--range: expected LOW,HIGH"), "{err}");
}
