//! Tortuosity (MODEL.md 2.1 v6, issue 29): the tortuous path against the two closed forms of
//! MODEL.md 2.1 (corkscrew and inclination only, a weightless string pulled up in tension),
//! a zero amplitude giving the survey's own results bit for bit, the resampled path through
//! every original station, the resampling converged, a measured survey kept as measured, and
//! every bad value of `[survey.tortuosity]` and `--tortuosity` refused with its file, line
//! and key or its flag, exit code 2 and nothing written.

mod common;

use hotadvisor::analysis::StaticAnalysis;
use hotadvisor::scenario::Scenario;
use hotadvisor::statics::{solve, TripMode};
use hotadvisor::string::{Mesh, Section};
use hotadvisor::survey::{Station, Survey, Tortuosity};
use std::sync::Arc;

/// A tortuosity of `a` (inclination) and `b` (azimuth) degrees, period 30 m, over
/// `[from, to]` m MD, phase 0.
fn wave(a: f64, b: f64, from_md_m: f64, to_md_m: f64) -> Tortuosity {
    Tortuosity {
        amplitude_deg: a,
        azimuth_amplitude_deg: b,
        period_m: 30.0,
        from_md_m,
        to_md_m,
        phase_deg: 0.0,
    }
}

/// `T(top)/T0` over the whole periods 30–630 m MD (`w = 1` there, L = 600 m) of a horizontal
/// (θ0 = 90°, constant azimuth) well made tortuous by `t` over 0–660 m, for a weightless pipe
/// (mud density = steel density) picked up with μ, in tension from a heavy pipe lying on the
/// straight hole below 660 m.
fn pulled_up_ratio(t: Tortuosity, mu: f64) -> f64 {
    let smooth = Survey::new(vec![
        Station::from_degrees(0.0, 90.0, 40.0),
        Station::from_degrees(1000.0, 90.0, 40.0),
    ])
    .unwrap();
    let path = t.apply(&smooth).unwrap();
    let anchor = Section {
        name: "anchor".into(),
        linear_mass_kg_per_m: 3000.0,
        steel_density_kg_per_m3: 25_000.0,
        ..common::drill_pipe(40.0, None)
    };
    let bit_md_m = 700.0;
    let pipe = common::drill_pipe(bit_md_m - 40.0, None);
    let mesh = Mesh::build(&[anchor, pipe], bit_md_m, &path, 5.0, &[2e6], 7850.0).unwrap();
    let state = solve(&mesh, &vec![mu; mesh.elements()], TripMode::PickUp, None);
    let node = |md: f64| {
        let j = mesh
            .node_md_m
            .iter()
            .position(|&m| (m - md).abs() < 1e-6)
            .unwrap_or_else(|| panic!("no node at {md} m"));
        state.node_tension_n[j]
    };
    let (bottom, top) = (node(630.0), node(30.0));
    assert!(bottom > 1e4, "the anchor should pull: {bottom} N");
    top / bottom
}

#[test]
fn corkscrew_matches_the_helix_closed_form() {
    let (a, p, l, mu) = (1f64.to_radians(), 30.0, 600.0, 0.25);
    let closed = (mu * std::f64::consts::TAU * a * l / p).exp();
    let ratio = pulled_up_ratio(wave(1.0, 1.0, 0.0, 660.0), mu);
    let error = ratio / closed - 1.0;
    println!(
        "corkscrew: T(top)/T0 {ratio:.5}, closed form {closed:.5}, error {:+.3} %",
        100.0 * error
    );
    assert!(error.abs() < 5e-3, "{:+.3} %", 100.0 * error);
}

#[test]
fn inclination_only_matches_its_closed_form() {
    let (a, p, l, mu) = (1f64.to_radians(), 30.0, 600.0, 0.25);
    let closed = (mu * 4.0 * a * l / p).exp();
    let ratio = pulled_up_ratio(wave(1.0, 0.0, 0.0, 660.0), mu);
    let error = ratio / closed - 1.0;
    println!(
        "inclination only: T(top)/T0 {ratio:.5}, closed form {closed:.5}, error {:+.3} %",
        100.0 * error
    );
    assert!(error.abs() < 5e-3, "{:+.3} %", 100.0 * error);
}

/// Every figure of the static summary (hook loads, torques, compression, drag), as JSON.
fn static_figures(scenario: &Scenario) -> serde_json::Value {
    let analysis = StaticAnalysis::compute(scenario, &[0.2]).unwrap();
    serde_json::to_value(&analysis.summary).unwrap()
}

#[test]
fn zero_amplitude_gives_the_surveys_own_results_bit_for_bit() {
    let base = common::well_xx1();
    let zero = base
        .with_tortuosity(Some(wave(0.0, 0.0, 322.0, 4550.0)))
        .unwrap();
    assert_eq!(*zero.survey, *base.survey);
    assert_eq!(static_figures(&zero), static_figures(&base));
    let on = base
        .with_tortuosity(Some(wave(0.5, 0.5, 322.0, 4550.0)))
        .unwrap();
    assert_ne!(
        static_figures(&on),
        static_figures(&base),
        "a real tortuosity must change the loads"
    );
    // The same through the command line: only the provenance's `tortuosity` differs.
    let json = |extra: &[&str]| {
        let mut cmd = common::hotadvisor(&common::repo(""));
        cmd.args(["static", common::WELL_XX1_TOML, "--json", "-"])
            .args(extra);
        let mut v = common::json_stdout(&mut cmd);
        v["provenance"]["tortuosity"] = serde_json::Value::Null;
        v
    };
    assert_eq!(json(&["--tortuosity", "0deg,100m"]), json(&[]));
}

#[test]
fn the_resampled_path_passes_through_every_original_station() {
    let base = common::well_xx1();
    let t = wave(0.5, 0.5, 322.0, 4550.0);
    let path = t.apply(&base.survey_as_given).unwrap();
    let given = base.survey_as_given.stations();
    for s in given {
        let found = path.stations().iter().find(|p| p.md_m == s.md_m);
        let p = found.unwrap_or_else(|| panic!("station at {} m missing", s.md_m));
        let (d_inc, d_azi) = t.offsets_rad(s.md_m);
        if s.md_m <= t.from_md_m {
            assert_eq!(p, s, "above the interval the station is as given");
            assert_eq!(path.at(s.md_m), base.survey_as_given.at(s.md_m));
        } else if s.inclination_rad > 0.1 {
            // Away from vertical the station is the smooth direction plus the wave.
            let azimuth = (s.azimuth_rad + d_azi).rem_euclid(std::f64::consts::TAU);
            assert!((p.inclination_rad - (s.inclination_rad + d_inc)).abs() < 1e-12);
            assert!((p.azimuth_rad - azimuth).abs() < 1e-12);
        }
    }
    let step = path
        .stations()
        .windows(2)
        .filter(|w| w[0].md_m >= t.from_md_m && w[1].md_m <= t.to_md_m)
        .map(|w| w[1].md_m - w[0].md_m)
        .fold(0.0, f64::max);
    assert!(
        step <= 30.0 / 16.0 + 1e-9,
        "largest step {step} m inside the interval"
    );
}

#[test]
fn halving_the_resampling_step_changes_hook_loads_by_under_0_05_percent() {
    let base = common::well_xx1();
    let t = Tortuosity {
        period_m: 100.0,
        ..wave(0.5, 0.5, 322.0, 4550.0)
    };
    let with_steps = |steps: usize| {
        let mut s = base.with_tortuosity(Some(t)).unwrap();
        s.survey = Arc::new(t.apply_with_steps(&base.survey_as_given, steps).unwrap());
        let mesh = s.mesh().unwrap();
        let mu = s.element_mu(&mesh);
        s.operation_loads(&mesh, &mu, &mu)
    };
    // Halving the step of MODEL.md 2.1's P/16 (P/64 is printed for the record).
    let (p16, p32, p64) = (with_steps(16), with_steps(32), with_steps(64));
    for (name, a, b, c) in [
        ("pick-up", p16.trip_out_n, p32.trip_out_n, p64.trip_out_n),
        ("slack-off", p16.trip_in_n, p32.trip_in_n, p64.trip_in_n),
        ("sliding", p16.sliding_n, p32.sliding_n, p64.sliding_n),
        (
            "rotating off",
            p16.rotating_off_n,
            p32.rotating_off_n,
            p64.rotating_off_n,
        ),
    ] {
        let change = (a / b - 1.0).abs();
        println!(
            "{name}: P/16 {a:.1} N, P/32 {b:.1} N (change {:.4} %), P/64 {c:.1} N",
            100.0 * change
        );
        assert!(change < 5e-4, "{name}: {:.4} %", 100.0 * change);
    }
}

/// The Volve F-5 scenario (a survey CSV) with `table` appended as `[survey.tortuosity]`.
fn volve_with(table: &str) -> Scenario {
    let path = common::repo("scenarios/volve-f5.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    Scenario::from_text(&format!("{text}\n[survey.tortuosity]\n{table}\n"), &path)
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_measured_survey_keeps_what_it_measured_unless_from_is_given() {
    let plain = Scenario::from_path(&common::repo("scenarios/volve-f5.toml")).unwrap();
    let kept = volve_with("amplitude_deg = 1.0");
    let t = kept.tortuosity.expect("the table is read");
    assert_eq!(t.from_md_m, plain.survey.final_md_m());
    assert_eq!(t.to_md_m, plain.survey.final_md_m());
    assert_eq!(
        *kept.survey, *plain.survey,
        "nothing added above the last station"
    );
    let from = 1000.0;
    let added = volve_with("amplitude_deg = 1.0\nfrom = \"1000 m\"");
    assert_ne!(*added.survey, *plain.survey);
    for s in plain.survey.stations() {
        let at = added
            .survey
            .stations()
            .iter()
            .find(|p| p.md_m == s.md_m)
            .unwrap();
        if s.md_m <= from {
            assert_eq!(at, s);
        }
    }
}

#[test]
fn a_plan_gets_it_from_the_kick_off() {
    let text = std::fs::read_to_string(common::repo("scenarios/well-xx1.toml")).unwrap();
    let text = text.replacen(
        "[wellbore]",
        "[survey.tortuosity]\namplitude_deg = 0.5\nperiod = \"100 m\"\n\n[wellbore]",
        1,
    );
    let s = Scenario::from_text(&text, &common::repo("scenarios/x.toml")).unwrap();
    let t = s.tortuosity.unwrap();
    assert_eq!((t.from_md_m, t.to_md_m, t.period_m), (322.0, 4550.0, 100.0));
    assert_eq!(t.azimuth_amplitude_deg, 0.5);
}

/// The reference well with `table` as its `[survey.tortuosity]`, written to `dir`.
fn bad_file(dir: &std::path::Path, name: &str, table: &str) -> (String, usize) {
    let text = std::fs::read_to_string(common::repo("scenarios/well-xx1.toml")).unwrap();
    let text = text.replacen(
        "[wellbore]",
        &format!("[survey.tortuosity]\n{table}\n\n[wellbore]"),
        1,
    );
    let line = text
        .lines()
        .position(|l| l.starts_with("[survey.tortuosity]"))
        .unwrap()
        + 2;
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    (path.display().to_string(), line)
}

#[test]
fn bad_tortuosity_in_the_file_names_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "negative",
            "amplitude_deg = -1.0",
            "amplitude_deg",
            "found -1 deg",
        ),
        (
            "above-10",
            "amplitude_deg = 11.0",
            "amplitude_deg",
            "within 0 to 10 deg",
        ),
        (
            "azimuth-above-10",
            "amplitude_deg = 1.0\nazimuth_amplitude_deg = 12.0",
            "azimuth_amplitude_deg",
            "within 0 to 10 deg",
        ),
        (
            "period-below-element",
            "amplitude_deg = 1.0\nperiod = 2.0",
            "period",
            "at least the element length 5 m",
        ),
        (
            "period-above-1000",
            "amplitude_deg = 1.0\nperiod = \"1200 m\"",
            "period",
            "at most 1000 m",
        ),
        (
            "from-below-to",
            "amplitude_deg = 1.0\nfrom = 3000.0\nto = 2000.0",
            "to",
            "from (3000 m) must be above to (2000 m)",
        ),
        (
            "to-beyond-survey",
            "amplitude_deg = 1.0\nto = 5000.0",
            "to",
            "inside the survey, 0 to 4550 m",
        ),
        (
            "phase-nan",
            "amplitude_deg = 1.0\nphase_deg = nan",
            "phase_deg",
            "finite",
        ),
        (
            "phase-inf",
            "amplitude_deg = 1.0\nphase_deg = inf",
            "phase_deg",
            "finite",
        ),
    ];
    for (name, table, key, why) in cases {
        let (path, first) = bad_file(dir.path(), name, table);
        let line = first + table.lines().position(|l| l.starts_with(key)).unwrap();
        let stderr = common::refused(dir.path(), &["static", &path, "--out", "out"], 2);
        for want in [
            format!("{name}.toml:{line}"),
            format!("key `survey.tortuosity.{key}`"),
            why.to_string(),
        ] {
            assert!(stderr.contains(&want), "{name}: `{want}` not in {stderr}");
        }
        assert!(!dir.path().join("out").exists(), "{name} wrote a report");
    }
}

#[test]
fn bad_tortuosity_flags_name_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("-1", "found -1 deg"),
        ("11deg", "within 0 to 10 deg"),
        ("1deg,2m", "at least the element length"),
        ("1deg,2000m", "at most 1000 m"),
        ("1deg,100m,from=3000m,to=2000m", "must be above to"),
        ("1deg,100m,from=-5m", "inside the survey"),
        ("1deg,100m,to=9000m", "inside the survey"),
        ("1deg,100m,phase=nan", "finite"),
        ("1deg,100m,phase=inf", "finite"),
        ("lots", "expected an angle in degrees"),
        ("1deg,100m,speed=3", "expected AMP[,PERIOD]"),
    ];
    for command in ["static", "simulate", "optimize", "plan"] {
        for (value, why) in cases {
            if command != "static" && value != "11deg" {
                continue;
            }
            let args = ["--tortuosity", value, "--out", "out"];
            let all: Vec<&str> = [command, common::WELL_XX1_TOML]
                .into_iter()
                .chain(args)
                .collect();
            let stderr = common::refused(dir.path(), &all, 2);
            assert!(
                stderr.contains("--tortuosity") && stderr.contains(why),
                "{command} {value}: {stderr}"
            );
            assert!(!dir.path().join("out").exists());
        }
    }
}
