//! `[[variant]]` tables and `hotadvisor compare`: variants change the string as written, bad
//! variants are errors naming the file, line and key, and the command writes a parseable
//! report and one JSON entry per case, independent of the thread count.

mod common;

use common::*;
use hotadvisor::compare::{compare, AtSetting, CompareMode};
use hotadvisor::job::JobContext;
use hotadvisor::scenario::HotSetting;
use hotadvisor::scenario::{Scenario, ScenarioError};
use hotadvisor::string::SectionKind;
use std::sync::atomic::AtomicBool;

fn reference_text() -> String {
    std::fs::read_to_string(repo("scenarios/well-xx1.toml")).unwrap()
}

/// The reference well with `extra` appended, loaded as `variants.toml`.
fn with_variants(extra: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_text(
        &format!("{}\n{extra}", reference_text()),
        &repo("variants.toml"),
    )
}

fn error_of(extra: &str) -> (String, String) {
    let e = with_variants(extra).expect_err("the variant is rejected");
    let key = match &e {
        ScenarioError::Invalid { key, .. } => key.clone(),
        _ => String::new(),
    };
    (e.to_string(), key)
}

/// 1-based line of the first line of `extra` containing `needle`, in the combined text.
fn line_of(extra: &str, needle: &str) -> usize {
    let base = format!("{}\n", reference_text()).lines().count();
    base + 1 + extra.lines().position(|l| l.contains(needle)).unwrap()
}

fn length_of(s: &Scenario, kind: SectionKind, name: &str) -> Vec<f64> {
    s.sections
        .iter()
        .filter(|x| x.kind == kind && x.name == name)
        .map(|x| x.length_m)
        .collect()
}

#[test]
fn the_example_variants_change_the_string_as_written() {
    let s = Scenario::from_path(&repo("scenarios/well-xx1-bhas.toml")).unwrap();
    let base = well_xx1();
    let cases = s.cases();
    let names: Vec<&str> = cases.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "well-xx1-bhas",
            "hwdp-216",
            "short-dp-below-hot",
            "heavier-hot"
        ]
    );
    let (b, hwdp, short, heavy) = (&cases[0].1, &cases[1].1, &cases[2].1, &cases[3].1);
    assert_eq!(
        b.sections, base.sections,
        "the base case is the reference well"
    );
    assert_eq!(b.hot, base.hot);
    assert!(b.variants.is_empty() && hwdp.variants.is_empty());
    let rest = |s: &Scenario| s.sections.last().unwrap().length_m;
    for (_, c) in &cases {
        let total: f64 = c.sections.iter().map(|x| x.length_m).sum();
        assert!(
            (total - 3778.1).abs() < 1e-6,
            "{}: string length {total}",
            c.name
        );
    }
    assert_eq!(length_of(hwdp, SectionKind::Hwdp, "HWDP"), [54.0, 216.0]);
    assert!((rest(b) - rest(hwdp) - 108.0).abs() < 1e-9);
    assert!((hwdp.hot.setting.placement_m - 206.3).abs() < 1e-9);
    assert!(
        (short.hot.setting.placement_m - 161.3).abs() < 1e-9,
        "the HOT follows the shorter DP below it"
    );
    assert_eq!(short.hot.setting.amplitude_n, 20e3);
    let tool = heavy
        .sections
        .iter()
        .find(|x| x.kind == SectionKind::Hot)
        .unwrap();
    assert_eq!((tool.length_m, tool.linear_mass_kg_per_m), (5.5, 95.0));
    assert_eq!(heavy.hot.setting.amplitude_n, 25e3);
    assert!((rest(b) - rest(heavy) - 1.5).abs() < 1e-9);
    assert_eq!(heavy.sha256, b.sha256, "every case records the file's hash");
    assert_eq!(
        heavy.description,
        "A longer, heavier HOT: 5.5 m at 95 kg/m, 25 kN"
    );
}

#[test]
fn a_variant_can_give_a_whole_string_inline_or_as_tables_and_move_the_hot() {
    let section = |kind: &str, length: &str, od: &str, id: &str, mass: f64| {
        format!("{{ kind = \"{kind}\", length = {length}, od = \"{od}\", id = \"{id}\", linear_mass = {mass} }}")
    };
    let inline = format!(
        "[[variant]]\nname = \"slim\"\nstring = [\n  {},\n  {},\n  {},\n  {},\n]\nhot = {{ placement = 300 }}\n",
        section("bit", "0.3", "171.5 mm", "50 mm", 100.0),
        section("hwdp", "200", "101.6 mm", "65.1 mm", 44.5),
        section("hot", "4", "120.7 mm", "50.8 mm", 70.0),
        section("dp", "\"rest\"", "101.6 mm", "84.8 mm", 23.4),
    );
    let tables = "[[variant]]\nname = \"tables\"\n[[variant.string]]\nkind = \"bit\"\nlength = 0.3\nod = \"171.5 mm\"\n[[variant.string]]\nkind = \"hot\"\nlength = 4\nod = \"120.7 mm\"\nid = \"50 mm\"\n[[variant.string]]\nkind = \"dp\"\nlength = \"rest\"\nod = \"101.6 mm\"\nid = \"84.8 mm\"\n[variant.hot]\nfrequency = 18\n";
    let s = with_variants(&format!("{inline}\n{tables}")).unwrap();
    let slim = &s.variants[0];
    assert_eq!(slim.name, "slim");
    assert!((slim.hot.setting.placement_m - 300.0).abs() < 1e-9);
    assert_eq!(length_of(slim, SectionKind::Hwdp, "hwdp"), [200.0]);
    let t = &s.variants[1];
    assert_eq!(t.sections.len(), 3);
    assert!(
        (t.hot.setting.placement_m - 0.3).abs() < 1e-9,
        "the HOT where the variant's string lists it"
    );
    assert_eq!(t.hot.setting.frequency_hz, 18.0);
    assert_eq!(
        s.hot.setting.frequency_hz, 16.0,
        "the base case is unchanged"
    );
}

#[test]
fn bad_variants_name_the_file_line_and_key() {
    let cases: [(&str, &str, &str, &str); 9] = [
        ("[[variant]]\nname = \"a\"\nreplace = [\n  { section = 3, od = \"-5 mm\" },\n]\n", "variant[0].replace[0].od", "od = \"-5", "must be greater than zero"),
        ("[[variant]]\nname = \"a\"\nreplace = [ { section = 12, length = 5 } ]\n", "variant[0].replace[0].section", "section = 12", "there is no section 12"),
        ("[[variant]]\nname = \"a\"\nreplace = [ { section = 4, length = 5 }, { section = 4, od = 0.1 } ]\n", "variant[0].replace[1].section", "section = 4", "changed twice"),
        ("[[variant]]\nname = \"a\"\nreplace = [ { section = 2, length = \"rest\" } ]\n", "variant[0].replace[0].length", "\"rest\"", "only the top"),
        ("[[variant]]\nname = \"a\"\nhot = { placement = 9000 }\n", "variant[0].hot.placement", "9000", "outside the string"),
        ("[[variant]]\nname = \"a\"\nhot = { placement = 100 }\n[[variant]]\nname = \"b\"\n[[variant.string]]\nkind = \"bit\"\nlength = 0.3\nod = 0.17\n[[variant.string]]\nkind = \"drillpipe\"\nlength = \"rest\"\nod = 0.1\n", "variant[1].string[1].kind", "drillpipe", "expected one of"),
        ("[[variant]]\nname = \"well-xx1\"\nhot = { frequency = 12 }\n", "variant[0].name", "name = \"well-xx1\"", "scenario's own name"),
        ("[[variant]]\nname = \"a\"\nhot = { frequency = 12 }\n[[variant]]\nname = \"a\" # again\nhot = { frequency = 13 }\n", "variant[1].name", "# again", "unique"),
        ("[[variant]]\nname = \"nothing\"\n", "variant[0].name", "nothing", "changes nothing"),
    ];
    for (extra, key, needle, message) in cases {
        let (text, found_key) = error_of(extra);
        assert_eq!(found_key, key, "{text}");
        let line = line_of(extra, needle);
        assert!(
            text.contains(&format!("variants.toml:{line}: key `{key}`")),
            "{text} (expected line {line})"
        );
        assert!(text.contains(message), "{text}");
    }
    // A value that is only wrong together with the variant keeps its base key and says so.
    let (text, key) =
        error_of("[[variant]]\nname = \"thick\"\nreplace = [ { section = 3, od = \"60 mm\" } ]\n");
    assert_eq!(key, "string[3].id");
    assert!(
        text.contains("with variant `thick` (variant[0])") && text.contains("variants.toml:"),
        "{text}"
    );
    // Unknown keys are rejected by the parser with their line.
    let extra = "[[variant]]\nname = \"a\"\nreplace = [ { section = 4, lenght = 5 } ]\n";
    let e = with_variants(extra).unwrap_err().to_string();
    assert!(
        e.contains(&format!("variants.toml:{}:", line_of(extra, "lenght"))) && e.contains("lenght"),
        "{e}"
    );
    let e = with_variants("[[variant]]\nname = \"a\"\nstrings = []\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("unknown field `strings`"), "{e}");
}

#[test]
fn the_library_compares_cases_in_order_at_a_given_setting() {
    let s = Scenario::from_path(&repo("scenarios/well-xx1-bhas.toml")).unwrap();
    let cases: Vec<(String, Scenario)> = s.cases().into_iter().take(2).collect();
    let setting = HotSetting {
        amplitude_n: 20e3,
        frequency_hz: 15.0,
        placement_m: 400.0,
        further_placements_m: Default::default(),
    };
    let mode = CompareMode::At {
        setting: AtSetting::from(setting),
        full_run: false,
    };
    let c = compare(&cases, mode, &JobContext::quiet(&AtomicBool::new(false)));
    assert_eq!(c.rows.len(), 2);
    assert!(!c.termination.is_interrupted());
    assert_eq!(c.rows[0].name, "well-xx1-bhas");
    for r in &c.rows {
        assert_eq!(r.setting, setting);
        assert!(
            r.metrics.drag_reduction > 0.0 && r.metrics.drag_reduction < 1.0,
            "{r:?}"
        );
        assert!(
            r.metrics.hook_load_static_n > 100e3
                && r.metrics.hook_load_mean_n.is_finite()
                && r.metrics.propagation_m > 0.0,
            "{r:?}"
        );
    }
    assert!(
        c.rows[1].metrics.hook_load_static_n > c.rows[0].metrics.hook_load_static_n + 5e3,
        "108 m more HWDP weighs on the hook"
    );
}

/// The cases without the run-dependent wall time.
fn cases_of(json: &serde_json::Value) -> serde_json::Value {
    json["cases"].clone()
}

#[test]
fn compare_at_writes_a_parseable_report_and_is_independent_of_threads() {
    let scenario = repo("scenarios/well-xx1-bhas.toml");
    let mut results = Vec::new();
    for threads in ["1", "2"] {
        let dir = tempfile::tempdir().unwrap();
        let stdout = json_run(
            dir.path(),
            &[
                "compare",
                scenario.to_str().unwrap(),
                "--at",
                "amplitude=20kN,frequency=15,placement=400",
                "--threads",
                threads,
            ],
        );
        let report = dir.path().join("reports/well-xx1-bhas");
        let html = std::fs::read_to_string(report.join("compare.html")).unwrap();
        let doc = parse_html(&html, "compare.html");
        assert_eq!(
            doc.descendants().filter(|n| n.has_tag_name("svg")).count(),
            5 + 4,
            "DR, placement, WOB, hook load and propagation charts, and a strip per case"
        );
        for name in ["hwdp-216", "short-dp-below-hot", "heavier-hot"] {
            assert!(html.contains(name));
        }
        let json = read_json(&report.join("compare.json"));
        assert_eq!(cases_of(&json), cases_of(&stdout));
        let cases = json["cases"].as_array().unwrap();
        assert_eq!(cases.len(), 4);
        for c in cases {
            assert_eq!(c["placement_m"], 400.0);
            for key in [
                "drag_reduction",
                "propagation_length_m",
                "wob_fluctuation_ratio",
                "hook_load_static_N",
                "hook_load_mean_N",
            ] {
                assert!(c[key].is_f64(), "{key} in {c}");
            }
            assert!(
                c["feasible"].is_boolean() && c["scenario_sha256"].as_str().unwrap().len() == 64
            );
        }
        results.push(cases_of(&json));
    }
    assert_eq!(results[0], results[1], "results do not depend on --threads");
}

#[test]
fn compare_optimizes_each_case_of_several_files() {
    let dir = tempfile::tempdir().unwrap();
    let quick = "\n[dynamics.reduced]\nsettle = 3\naveraging = 1\n";
    let text = reference_text() + quick;
    write_file(
        dir.path(),
        "a.toml",
        &text.replace("name = \"well-xx1\"", "name = \"a\""),
    );
    let b = text.replace("name = \"well-xx1\"", "name = \"b\"")
        + "\n[[variant]]\nname = \"b-long-hwdp\"\nreplace = [ { section = 3, length = 108 } ]\n";
    write_file(dir.path(), "b.toml", &b);
    succeed(hotadvisor(dir.path()).args([
        "compare", "a.toml", "b.toml", "--budget", "8", "--name", "a-vs-b",
    ]));
    let json = read_json(&dir.path().join("reports/a-vs-b/compare.json"));
    assert_eq!(json["run"]["mode"], "optimise"); // the JSON value as pinned by tests/golden
    let names: Vec<&str> = json["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["a", "b", "b-long-hwdp"]);
    for c in json["cases"].as_array().unwrap() {
        let placement = c["placement_m"].as_f64().unwrap();
        assert!((100.0..=800.0).contains(&placement), "{c}");
        assert!(c["drag_reduction"].as_f64().unwrap() > 0.0, "{c}");
    }
    assert_eq!(
        json["cases"][0]["drag_reduction"], json["cases"][1]["drag_reduction"],
        "the same well gives the same answer"
    );
    assert!(dir.path().join("reports/a-vs-b/compare.html").is_file());
}

#[test]
fn bad_input_is_a_clear_error_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let bad =
        reference_text() + "\n[[variant]]\nname = \"a\"\nreplace = [ { section = 3, od = -1 } ]\n";
    write_file(dir.path(), "bad.toml", &bad);
    let bhas = repo("scenarios/well-xx1-bhas.toml");
    let runs: [(Vec<&str>, &str); 7] = [
        (vec!["bad.toml", "--at", "hot"], "bad.toml:"),
        (vec!["bad.toml", "--at", "hot"], "variant[0].replace[0].od"),
        (vec![WELL_XX1_TOML, "--at", "hot"], "nothing to compare"),
        (
            vec![WELL_XX1_TOML, WELL_XX1_TOML, "--at", "hot"],
            "two cases are named `well-xx1`",
        ),
        (
            vec![bhas.to_str().unwrap(), "--at", "amplitude=20kN,speed=3"],
            "unknown key `speed`",
        ),
        (
            vec![bhas.to_str().unwrap(), "--at", "placement=9000"],
            "outside the string",
        ),
        (
            vec![bhas.to_str().unwrap(), "--name", "../x", "--at", "hot"],
            "--name",
        ),
    ];
    for (args, expected) in runs {
        let args: Vec<&str> = std::iter::once("compare").chain(args).collect();
        fails_with(dir.path(), &args, &[expected]);
    }
    // --budget with --at is a usage error.
    let budget_at = [
        "compare",
        bhas.to_str().unwrap(),
        "--budget",
        "8",
        "--at",
        "hot",
    ];
    refused(dir.path(), &budget_at, 2);
}
