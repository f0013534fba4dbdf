//! The calibrate pages and compare's charts follow the scenario's units (issue 30 item 2): an
//! oilfield scenario (or `--units oilfield`) shows klbf and ft first with SI beside in the
//! tables and klbf and ft on the chart axes; `--units si` (or an SI scenario) kN and m. Each
//! checked number is the input's own value converted by hand (1 lbf = 4.4482216152605 N,
//! 1 ft = 0.3048 m), not earlier output.

mod common;
#[path = "common/hot_slides.rs"]
mod hot_slides;

use common::page_text::{page_text, unit_pairs, Charts};
use common::{hotadvisor, repo, succeed, write_file};
use hotadvisor::calibrate::{predict_hook_load_n, HookLoadOperation};
use hotadvisor::scenario::Scenario;
use std::path::Path;

/// Newtons per kilopound-force, by definition.
const KLBF_N: f64 = 4_448.221_615_260_5;
/// Metres per foot, by definition.
const FT_M: f64 = 0.3048;

/// The texts of the `<text>` elements of an SVG that parse as numbers.
fn numbers_drawn(svg: &str) -> Vec<f64> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let inner = t.split_once('>')?.1.split_once("</text>")?.0;
            inner.trim().parse().ok()
        })
        .collect()
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Runs `hotadvisor args --out out` in the repository and returns its stdout.
fn run(args: &[&str], out: &Path) -> String {
    let output = succeed(hotadvisor(&repo("")).args(args).arg("--out").arg(out));
    String::from_utf8(output.stdout).unwrap()
}

/// A slack-off log of Volve F-5 (an oilfield scenario) in kN against metres, written from the
/// soft-string model at μ = 0.25: (bit depth m, hook load kN) and the CSV's path.
fn f5_slack_off_log(dir: &Path) -> (Vec<(f64, f64)>, String) {
    let scenario = Scenario::from_path(&repo("scenarios/volve-f5.toml")).unwrap();
    let points: Vec<(f64, f64)> = (0..5)
        .map(|i| {
            let md_m = 3000.0 + 150.0 * i as f64;
            let mesh = scenario.mesh_at_bit_depth(md_m).unwrap();
            let h_n =
                predict_hook_load_n(&scenario, &mesh, HookLoadOperation::SlackOff, 0.25, 0.25);
            // The hook load in kN to the newton, as a rig log would give it.
            (md_m, h_n.round() / 1e3)
        })
        .collect();
    let mut text = String::from("md_m,hook_load_kN\n");
    for (md, kn) in &points {
        text.push_str(&format!("{md},{kn}\n"));
    }
    let path = write_file(dir, "slackoff.csv", &text);
    (points, path.display().to_string())
}

#[test]
fn friction_factor_on_an_oilfield_scenario_is_in_klbf_and_ft_and_si_with_units_si() {
    let dir = tempfile::tempdir().unwrap();
    let (points, log) = f5_slack_off_log(dir.path());
    let args = [
        "calibrate",
        "friction-factor",
        "scenarios/volve-f5.toml",
        "--measured",
        &log,
        "--operation",
        "slackoff",
    ];
    let (oil, si) = (dir.path().join("oil"), dir.path().join("si"));
    let console = run(&args, &oil);
    // The first log row by hand: 3000 m = 3000 / 0.3048 = 9843 ft; its hook load in klbf.
    let (md_m, kn) = points[0];
    let depth = format!("{:.0} ft ({md_m:.0} m)", md_m / FT_M);
    let hook = format!("{:.2} klbf ({kn:.1} kN)", kn * 1e3 / KLBF_N);
    let row = console
        .lines()
        .find(|l| l.contains(&depth))
        .unwrap_or_else(|| panic!("no row at {depth} in\n{console}"));
    assert!(row.contains(&hook), "{hook} not in the row {row}");
    let rmse = console.lines().find(|l| l.contains("RMSE")).unwrap();
    assert!(!unit_pairs(rmse, "klbf", "kN").is_empty(), "{rmse}");
    let svg = read(&oil.join("calibrate-friction-factor.svg"));
    assert!(svg.contains("Hook load (klbf)") && svg.contains("Bit depth (ft MD)"));

    let console = run(&[&args[..], &["--units", "si"]].concat(), &si);
    let depth = format!("{md_m:.0} m ({:.0} ft)", md_m / FT_M);
    let row = console.lines().find(|l| l.contains(&depth)).unwrap();
    assert!(
        row.contains(&format!("{kn:.1} kN ({:.2} klbf)", kn * 1e3 / KLBF_N)),
        "{row}"
    );
    let svg = read(&si.join("calibrate-friction-factor.svg"));
    assert!(svg.contains("Hook load (kN)") && svg.contains("Bit depth (m MD)"));
}

#[test]
fn trip_calibration_follows_units_oilfield_and_si() {
    let dir = tempfile::tempdir().unwrap();
    let parts = common::f4_gwdtime_parts();
    let mut args = vec![
        "calibrate".to_string(),
        "friction-factor".into(),
        "scenarios/volve-f4-tubing-on-dp.toml".into(),
        "--measured".into(),
    ];
    args.extend(parts.iter().map(|p| p.display().to_string()));
    args.extend(["--segments", "2,3,4,5,6", "--fit-block-weight"].map(String::from));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let (oil, si) = (dir.path().join("oil"), dir.path().join("si"));
    run(&[&args[..], &["--units", "oilfield"]].concat(), &oil);
    let json = common::read_json(&oil.join("calibrate-friction-factor.json"));
    let block_n = json["block_weight_N"].as_f64().unwrap();
    let text = page_text(
        &read(&oil.join("calibrate-friction-factor.html")),
        Charts::Removed,
    );
    // The bins of the default --bin-width 20 m: 20 / 0.3048 = 65.6 ft.
    assert!(text.contains("binned every 66 ft (20 m)"), "{text}");
    let joint = &text[text.find("joint (both directions)").expect("the fit table")..];
    let (klbf, kn) = unit_pairs(joint, "klbf", "kN")[0];
    assert!(
        (klbf - block_n / KLBF_N).abs() <= 0.005 && (kn - block_n / 1e3).abs() <= 0.05,
        "block weight {klbf} klbf ({kn} kN) for {block_n} N"
    );
    assert!(
        unit_pairs(&text, "kN", "klbf").is_empty(),
        "an oilfield page leads with klbf"
    );
    let svg = read(&oil.join("calibrate-friction-factor.svg"));
    assert!(svg.contains("Hook load (klbf)") && svg.contains("Bit depth (ft MD)"));
    let fragment = read(&oil.join("calibrate-friction-factor.toml"));
    assert!(
        fragment.contains(&format!("block_weight = \"{:.2} klbf\"", block_n / KLBF_N)),
        "{fragment}"
    );

    run(&[&args[..], &["--units", "si"]].concat(), &si);
    let text = page_text(
        &read(&si.join("calibrate-friction-factor.html")),
        Charts::Removed,
    );
    assert!(text.contains("binned every 20 m (66 ft)"));
    assert!(
        !unit_pairs(&text, "kN", "klbf").is_empty() && unit_pairs(&text, "klbf", "kN").is_empty()
    );
    let svg = read(&si.join("calibrate-friction-factor.svg"));
    assert!(svg.contains("Hook load (kN)") && svg.contains("Bit depth (m MD)"));
}

#[test]
fn calibrate_hot_with_units_oilfield_shows_the_slides_in_klbf_and_ft() {
    let scenario = common::well_xx1();
    let slides: Vec<(f64, f64, f64)> = hot_slides::SLIDES
        .iter()
        .map(|&(md, wob)| {
            let (free, drag) = hot_slides::truth(&scenario, md, wob, Some(0.15));
            (md, wob, free - drag)
        })
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("slides.csv");
    std::fs::write(&log, hot_slides::slide_log(&scenario, &slides, 0.0)).unwrap();
    let out = dir.path().join("report");
    let log = log.display().to_string();
    run(
        &[
            "calibrate",
            "hot",
            "scenarios/well-xx1.toml",
            "--measured",
            &log,
            "--units",
            "oilfield",
        ],
        &out,
    );
    let text = page_text(&read(&out.join("calibrate-hot.html")), Charts::Removed);
    // The first slide of the log by hand: 3450 m = 11319 ft, WOB 50 kN = 11.24 klbf.
    let (md, wob, _) = slides[0];
    assert!(
        text.contains(&format!("{:.0} ft ({md:.0} m)", md / FT_M)),
        "{text}"
    );
    let wob_kn = wob / 1e3;
    assert!(
        unit_pairs(&text, "klbf", "kN")
            .iter()
            .any(|&(klbf, kn)| (kn - wob_kn).abs() < 0.05 && (klbf - wob / KLBF_N).abs() <= 0.005),
        "no WOB {:.2} klbf ({wob_kn:.1} kN) in {text}",
        wob / KLBF_N
    );
    assert!(
        unit_pairs(&text, "kN", "klbf").is_empty(),
        "an oilfield page leads with klbf"
    );
    let drag = read(&out.join("calibrate-hot-drag.svg"));
    assert!(drag.contains("Slide drag (klbf)") && drag.contains("Bit depth (ft MD)"));
    assert!(read(&out.join("calibrate-hot-cost.svg")).contains("(klbf²)"));
}

/// The inline chart of `html` whose text contains `title`.
fn chart_of<'a>(html: &'a str, title: &str) -> &'a str {
    html.split("<svg")
        .find(|s| {
            s.split_once("</svg>")
                .is_some_and(|(svg, _)| svg.contains(title))
        })
        .unwrap_or_else(|| panic!("no chart titled {title}"))
}

#[test]
fn compare_charts_follow_units_oilfield() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "compare",
        "scenarios/well-xx1-bhas.toml",
        "--at",
        "amplitude=20kN,frequency=15,placement=400",
    ];
    let (oil, si) = (dir.path().join("oil"), dir.path().join("si"));
    run(&[&args[..], &["--units", "oilfield"]].concat(), &oil);
    let html = read(&oil.join("compare.html"));
    let placement = chart_of(&html, "HOT placement");
    assert!(placement.contains("distance from bit to HOT (ft)"));
    // Every case at the flag's placement, 400 m = 1312.3 ft, printed above its bar.
    assert!(
        numbers_drawn(placement)
            .iter()
            .any(|v| (v - 400.0 / FT_M).abs() < 0.6),
        "no bar at 1312 ft: {:?}",
        numbers_drawn(placement)
    );
    assert!(chart_of(&html, "Hook load").contains("hook load (klbf)"));
    assert!(chart_of(&html, "Propagation of the vibration").contains("length (ft)"));
    // The table and the sentence per case on where its tool sits, and the buckling
    // warnings under each per-tool table.
    let text = page_text(&html, Charts::Removed);
    let oil_compressions = compressions(&text, "klbf", "ft");
    let side_by_side =
        &text[text.find("Side by side").unwrap()..text.find("DR is the drag").unwrap()];
    assert!(
        side_by_side.contains("ft from the bit") && side_by_side.contains("ft MD"),
        "{side_by_side}"
    );
    assert!(!side_by_side.contains(" m MD"), "{side_by_side}");

    run(&args, &si);
    let html = read(&si.join("compare.html"));
    assert!(chart_of(&html, "HOT placement").contains("distance from bit to HOT (m)"));
    assert!(chart_of(&html, "Hook load").contains("hook load (kN)"));
    // The same warnings in SI: klbf = kN / 4.4482, ft = m / 0.3048, within the rounding of
    // whole kN and m.
    let si_compressions = compressions(&page_text(&html, Charts::Removed), "kN", "m");
    assert!(!si_compressions.is_empty());
    assert_eq!(oil_compressions.len(), si_compressions.len());
    for ((klbf, ft), (kn, m)) in oil_compressions.iter().zip(&si_compressions) {
        assert!(
            (klbf - kn * 1e3 / KLBF_N).abs() <= 0.5e3 / KLBF_N + 0.05,
            "{klbf} klbf against {kn} kN"
        );
        assert!(
            (ft - m / FT_M).abs() <= 0.5 / FT_M + 0.5,
            "{ft} ft against {m} m"
        );
    }
}

/// Every "compression up to <force> <force_unit> at <depth> <depth_unit>" of a buckling
/// warning in `text`, as (force, depth).
fn compressions(text: &str, force_unit: &str, depth_unit: &str) -> Vec<(f64, f64)> {
    let words: Vec<&str> = text.split_whitespace().collect();
    words
        .windows(8)
        .filter(|w| w[..3] == ["compression", "up", "to"] && w[5] == "at")
        .filter(|w| w[4] == force_unit && w[7] == depth_unit)
        .filter_map(|w| Some((w[3].parse().ok()?, w[6].parse().ok()?)))
        .collect()
}
