//! The unknowns of MODEL.md 10.1: their ranges and sources (defaults, a calibration's
//! fragment), the refusals of a bad `[optimize.unknowns]`, and the sensitivity (DR and slide
//! margin at each end) and band of one setting checked against runs made independently on a
//! scenario changed by hand.

mod common;

use common::{refused, repo, scenario_from, write_file};
use hotadvisor::dynamics::{BitMode, ExcitationMode, RunSpec};
use hotadvisor::optimize::{
    h_min_at_bit_n, Band, Candidate, HotProblem, Unknown, UnknownRange, UnknownValue,
};
use hotadvisor::plan::roadmap_at;
use hotadvisor::scenario::Scenario;

fn xx1_text() -> String {
    std::fs::read_to_string(repo("scenarios/well-xx1.toml")).expect("well-xx1")
}

fn with_unknowns(table: &str) -> String {
    format!("{}\n[optimize.unknowns]\n{table}\n", xx1_text())
}

fn range_of(ranges: &[UnknownRange], unknown: Unknown) -> &UnknownRange {
    ranges
        .iter()
        .find(|r| r.unknown == unknown)
        .unwrap_or_else(|| panic!("{unknown:?} missing"))
}

fn ends(r: &UnknownRange) -> (f64, f64) {
    match (r.points.first(), r.points.last()) {
        (Some(UnknownValue::Number(a)), Some(UnknownValue::Number(b))) => (*a, *b),
        other => panic!("not numeric: {other:?}"),
    }
}

#[test]
fn the_defaults_are_model_10_1_s() {
    let s = common::well_xx1();
    let spec = RunSpec::reduced(&s);
    let ranges = UnknownRange::of(&s, &spec);
    let mu = s.field_factor(false).mu;
    let (lo, hi) = ends(range_of(&ranges, Unknown::FrictionFactorOpenHole));
    assert!((lo - (mu - 0.05)).abs() < 1e-12 && (hi - (mu + 0.05)).abs() < 1e-12);
    assert_eq!(
        ends(range_of(&ranges, Unknown::PreslidingDistance)),
        (0.05e-3, 0.2e-3)
    );
    assert_eq!(ends(range_of(&ranges, Unknown::HotSpring)), (0.5e6, 5e6));
    assert_eq!(ends(range_of(&ranges, Unknown::Damping)), (0.25, 1.0));
    let excitation = range_of(&ranges, Unknown::Excitation);
    assert_eq!(
        excitation.points,
        vec![
            UnknownValue::Excitation(ExcitationMode::External),
            UnknownValue::Excitation(ExcitationMode::Pair)
        ]
    );
    // No tortuosity on XX-1: no phase; δ0 only under a Dahl law.
    assert!(ranges.iter().all(|r| r.unknown != Unknown::TortuosityPhase));
    let coulomb =
        scenario_from(&xx1_text().replace("scheme = \"dr+dahl\"", "scheme = \"coulomb\""));
    let spec = RunSpec::reduced(&coulomb);
    assert!(UnknownRange::of(&coulomb, &spec)
        .iter()
        .all(|r| r.unknown != Unknown::PreslidingDistance));
    // With tortuosity on, the phase takes 0, 90, 180 and 270°.
    let tortuous = scenario_from(&format!(
        "{}\n[survey.tortuosity]\namplitude_deg = 0.5\nperiod = 100\n",
        xx1_text()
    ));
    let spec = RunSpec::reduced(&tortuous);
    let phase = UnknownRange::of(&tortuous, &spec);
    let phase = range_of(&phase, Unknown::TortuosityPhase);
    let n = UnknownValue::Number;
    assert_eq!(phase.points, vec![n(0.0), n(90.0), n(180.0), n(270.0)]);
}

#[test]
fn a_calibrate_hot_fragment_supplies_its_interval_and_source() {
    // The fragment exactly as `calibrate hot` writes it (docs/decisions.md).
    let text = with_unknowns(
        "delta0 = { base = 0.1359, low = 0.121, high = 0.1509, source = \"calibrate hot on slides.csv\" }",
    );
    let s = scenario_from(&text);
    let spec = RunSpec::reduced(&s);
    let ranges = UnknownRange::of(&s, &spec);
    let d = range_of(&ranges, Unknown::PreslidingDistance);
    let (lo, hi) = ends(d);
    assert!((lo - 0.121e-3).abs() < 1e-12 && (hi - 0.1509e-3).abs() < 1e-12);
    assert_eq!(d.source, "calibrate hot on slides.csv");
    let json = serde_json::to_value(d).unwrap();
    assert_eq!(json["name"], "delta0");
    assert_eq!(json["unit"], "mm");
    assert!((json["low"].as_f64().unwrap() - 0.121).abs() < 1e-9);
    assert!((json["high"].as_f64().unwrap() - 0.1509).abs() < 1e-9);
    // The others keep 10.1's defaults.
    let k = range_of(&ranges, Unknown::HotSpring);
    assert!(k.source.contains("MODEL.md 10.1"));
}

#[test]
fn a_bad_unknowns_table_is_refused_with_file_line_and_key() {
    let cases = [
        (
            "friction_factor_open_hole = { low = 0.4, high = 0.2 }",
            "is above high",
        ),
        (
            "delta0 = { base = 0.5, low = 0.05, high = 0.2 }",
            "is outside its range",
        ),
        ("kappa = { low = 1e6, high = 2e6 }", "no unknown \"kappa\""),
        // The force factor of `calibrate hot --fit force`, checked as the others.
        (
            "hot_force_factor = { low = 0.9, high = 0.6 }",
            "low 0.9 is above high 0.6",
        ),
        (
            "hot_force_factor = { base = 1.2, low = 0.6, high = 0.9 }",
            "base 1.2 is outside its range 0.6–0.9",
        ),
    ];
    for (entry, needle) in cases {
        let text = with_unknowns(entry);
        let err = Scenario::from_text(&text, &repo("inline.toml"))
            .unwrap_err()
            .to_string();
        let line = text.lines().count();
        assert!(err.contains(needle), "{entry}: {err}");
        assert!(
            err.contains(&format!("inline.toml:{line}")),
            "{entry}: {err}"
        );
        assert!(err.contains("optimize.unknowns."), "{entry}: {err}");
    }
    // δ0 does not exist under the Coulomb scheme.
    let text = with_unknowns("delta0 = { low = 0.05, high = 0.2 }")
        .replace("scheme = \"dr+dahl\"", "scheme = \"coulomb\"");
    let err = Scenario::from_text(&text, &repo("inline.toml"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("has no unknown \"delta0\""), "{err}");
    // On the command line: exit 2, nothing written.
    let dir = tempfile::tempdir().unwrap();
    for (entry, key) in [
        (
            "damping = { low = 2, high = 1 }",
            "optimize.unknowns.damping",
        ),
        (
            "hot_force_factor = { low = 0.9, high = 0.6 }",
            "optimize.unknowns.hot_force_factor",
        ),
    ] {
        let bad = with_unknowns(entry);
        let path = write_file(dir.path(), "bad.toml", &bad);
        let path = path.display().to_string();
        for command in ["optimize", "plan"] {
            let stderr = refused(dir.path(), &[command, &path], 2);
            assert!(stderr.contains(key), "{stderr}");
            assert!(
                stderr.contains(&format!("bad.toml:{}", bad.lines().count())),
                "{stderr}"
            );
        }
    }
}

/// The slide margin of a run made by hand (MODEL.md 13): the plan's roadmap statics of
/// `scenario` (its own sliding hook load), plus the run's hook-load change and, with the rock
/// bit, its WOB gain, less `H_min`.
fn margin_by_hand(scenario: &Scenario, c: &Candidate, spec: &RunSpec, h_min_n: f64) -> f64 {
    let row = roadmap_at(scenario, &[]).expect("roadmap");
    let gain = match spec.bit {
        BitMode::Rock => c.wob_gain_n,
        _ => 0.0,
    };
    row.loads.sliding_n + c.metrics.hook_load_mean_n - c.metrics.hook_load_static_n + gain - h_min_n
}

#[test]
fn the_sensitivity_and_band_match_runs_made_on_a_scenario_changed_by_hand() {
    // The force factor of `calibrate hot --fit force` stated, so it is an unknown too.
    let s = scenario_from(&with_unknowns(
        "hot_force_factor = { base = 0.62, low = 0.5, high = 0.75, source = \"calibrate hot on slides.csv\" }",
    ));
    let spec = RunSpec::reduced(&s);
    let problem = HotProblem::new(&s, spec).expect("problem");
    let setting = s.hot.setting;
    let run = problem.evaluate_setting(setting, &spec);
    let nominal = run.metrics.drag_reduction;
    let h_min_n = h_min_at_bit_n(&s);
    let band = Band::of(&s, &spec, h_min_n);
    let base = band.at_base(&problem, &run);
    assert!((base.slide_margin_n - margin_by_hand(&s, &run, &spec, h_min_n)).abs() < 1e-6);
    let range = band.range(&problem, setting, base);
    // Ordered by swing, one entry per unknown.
    assert_eq!(range.sensitivity.len(), band.ranges().len());
    assert!(range
        .sensitivity
        .windows(2)
        .all(|w| w[0].swing() >= w[1].swing()));
    let swing_of = |u: Unknown| {
        range
            .sensitivity
            .iter()
            .find(|x| x.low.unknown == u)
            .unwrap_or_else(|| panic!("{u:?}"))
    };
    // The open-hole factor's ends, run independently: the factor set by hand on a copy, its
    // slide margin from the roadmap's statics re-solved at that factor.
    let swing = swing_of(Unknown::FrictionFactorOpenHole);
    let mu = s.field_factor(false).mu;
    let ends = [
        (mu - 0.05, swing.dr_low, swing.slide_margin_low_n),
        (mu + 0.05, swing.dr_high, swing.slide_margin_high_n),
    ];
    let mut static_n = Vec::new();
    for (mu_end, dr, margin_n) in ends {
        let mut by_hand = s.clone();
        by_hand.set_field_factor(false, mu_end);
        let p = HotProblem::new(&by_hand, spec).expect("problem");
        let direct = p.evaluate_setting(setting, &spec);
        let dr_direct = direct.metrics.drag_reduction;
        assert!(
            (dr_direct - dr).abs() < 1e-12,
            "μ {mu_end}: {dr_direct} vs {dr}"
        );
        let m = margin_by_hand(&by_hand, &direct, &spec, h_min_n);
        assert!(
            (m - margin_n).abs() < 1e-6,
            "μ {mu_end}: margin {m} vs {margin_n}"
        );
        static_n.push(roadmap_at(&by_hand, &[]).unwrap().loads.sliding_n);
    }
    // More friction, less drag reduction (MODEL.md 10.1: about −7 pp per +0.1), and a lower
    // sliding hook load: less margin, by more than the statics alone lose (the tool saves
    // less of the larger drag).
    assert!(swing.dr_high < swing.dr_low, "{swing:?}");
    assert!(static_n[1] < static_n[0], "{static_n:?}");
    assert!(
        swing.slide_margin_high_n < swing.slide_margin_low_n,
        "{swing:?}"
    );
    // δ0 changes only the dynamics: the statics stay, the margin moves with the run's
    // hook-load change alone, checked on runs with δ0 set by hand in the spec.
    let d0 = swing_of(Unknown::PreslidingDistance);
    for (delta0_m, dr, margin_n) in [
        (0.05e-3, d0.dr_low, d0.slide_margin_low_n),
        (0.2e-3, d0.dr_high, d0.slide_margin_high_n),
    ] {
        let mut by_hand = spec;
        by_hand.friction.dahl.presliding_distance_m = delta0_m;
        let direct = problem.evaluate_setting(setting, &by_hand);
        assert!(
            (direct.metrics.drag_reduction - dr).abs() < 1e-12,
            "δ0 {delta0_m}"
        );
        let m = margin_by_hand(&s, &direct, &spec, h_min_n);
        assert!(
            (m - margin_n).abs() < 1e-6,
            "δ0 {delta0_m}: {m} vs {margin_n}"
        );
    }
    // The force factor: the tool's force scaled by hand; a weaker tool saves less drag.
    let eta = swing_of(Unknown::HotForceFactor);
    for (factor, dr, margin_n) in [
        (0.5, eta.dr_low, eta.slide_margin_low_n),
        (0.75, eta.dr_high, eta.slide_margin_high_n),
    ] {
        let mut weaker = setting;
        weaker.amplitude_n *= factor;
        let direct = problem.evaluate_setting(weaker, &spec);
        assert!(
            (direct.metrics.drag_reduction - dr).abs() < 1e-12,
            "η {factor}"
        );
        let m = margin_by_hand(&s, &direct, &spec, h_min_n);
        assert!((m - margin_n).abs() < 1e-6, "η {factor}: {m} vs {margin_n}");
    }
    assert!(eta.dr_low < eta.dr_high && eta.dr_high < nominal, "{eta:?}");
    let json = serde_json::to_value(eta).unwrap();
    assert_eq!(json["name"], "hot_force_factor");
    assert_eq!(
        (json["low"].as_f64(), json["high"].as_f64()),
        (Some(0.5), Some(0.75))
    );
    assert_eq!(
        json["slide_margin_low_N"].as_f64(),
        Some(eta.slide_margin_low_n)
    );
    let eta_range = range_of(band.ranges(), Unknown::HotForceFactor);
    assert_eq!(eta_range.source, "calibrate hot on slides.csv");
    assert_eq!(eta_range.base, UnknownValue::Number(1.0));
    // The band: the lowest and highest DR over the one-at-a-time ends, the corners and the
    // base, the base inside it.
    let all: Vec<f64> = range
        .sensitivity
        .iter()
        .flat_map(|x| [x.dr_low, x.dr_high])
        .chain(range.variants.iter().map(|v| v.1))
        .chain([nominal])
        .filter(|v| v.is_finite())
        .collect();
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(
        (range.drag_reduction_min, range.drag_reduction_max),
        (lo, hi)
    );
    assert!(lo <= nominal && nominal <= hi);
    // The corners: the two largest swings together, four runs.
    let corners = range.variants.iter().filter(|v| v.0.values.len() == 2);
    assert_eq!(corners.count(), 4);
}
