//! Friction calibration (MODEL.md Section 12): recovery of known parameters from synthetic
//! data, the fits on the real lab files, TOML fragments, chart data and bad input.

use std::path::PathBuf;

use hotadvisor::calibrate::{
    dahl_cycle_mean_coefficient, fit_dahl, fit_dieterich_ruina, fit_empirical, parse_sliding_lab,
    parse_vibration_lab, read_sliding_lab, read_vibration_lab, CalibrationError, DahlFitOptions,
    DrFitOptions, SlidingPoint, VibrationPoint,
};
use hotadvisor::friction::{DieterichRuina, Empirical, EmpiricalReading};
use hotadvisor::solve::{linear_least_squares, minimize, MinimizeOptions};

/// Shared lab data: `CARGO_MANIFEST_DIR/../shared/data/<file>` (the repo at /work/main), else
/// `/work/shared/data/<file>` (a worktree).
fn lab_file(file: &str) -> PathBuf {
    let beside = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/data")
        .join(file);
    if beside.exists() {
        beside
    } else {
        PathBuf::from("/work/shared/data").join(file)
    }
}

fn fixture(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/calibrate")
        .join(file)
}

fn sliding_lab() -> Vec<SlidingPoint> {
    read_sliding_lab(lab_file("lab-sliding-friction.csv")).expect("sliding lab file")
}

fn vibration_lab() -> Vec<VibrationPoint> {
    read_vibration_lab(lab_file("lab-vibration-friction.csv")).expect("vibration lab file")
}

/// Log-spaced velocity grid 0.05–20 mm/s: wide enough that μ*, a, b and c are separately
/// identifiable (on 0.3–2.1 mm/s alone a, b and c are strongly correlated).
fn velocity_grid() -> Vec<f64> {
    (0..25)
        .map(|i| 0.05 * (400.0f64).powf(i as f64 / 24.0))
        .collect()
}

fn synthetic_sliding(law: &DieterichRuina, noise: f64) -> Vec<SlidingPoint> {
    velocity_grid()
        .into_iter()
        .enumerate()
        .map(|(i, v)| SlidingPoint {
            normal_load_n: 30.0,
            velocity_mm_s: v,
            // Deterministic zero-mean-ish noise.
            mu: law.mu_mm_s(v) + noise * (1.7 * i as f64).sin(),
        })
        .collect()
}

const SYNTHETIC_DR: DieterichRuina = DieterichRuina {
    mu_star: 0.31,
    v_star_mm_s: 0.3,
    a: 0.015,
    b: 0.045,
    c: 0.2,
    eps_mm_s: 0.1,
};

/// The Dieterich–Ruina fit of `points` with the default options changed by `change`.
fn fit_dr_with(
    points: &[SlidingPoint],
    change: impl FnOnce(&mut DrFitOptions),
) -> hotadvisor::calibrate::DrFit {
    let mut options = DrFitOptions::default();
    change(&mut options);
    fit_dieterich_ruina(points, options).unwrap()
}

/// μ*, a and b of `law` are within `tolerance` of `SYNTHETIC_DR`'s.
fn assert_near_synthetic_dr(law: &DieterichRuina, tolerance: f64) {
    for (name, got, truth) in [
        ("mu_star", law.mu_star, SYNTHETIC_DR.mu_star),
        ("a", law.a, SYNTHETIC_DR.a),
        ("b", law.b, SYNTHETIC_DR.b),
    ] {
        assert!((got - truth).abs() < tolerance, "{name}: {law:?}");
    }
}

// ---------------------------------------------------------------- synthetic recovery

#[test]
fn dr_recovers_exact_synthetic_parameters() {
    let fit = fit_dr_with(&synthetic_sliding(&SYNTHETIC_DR, 0.0), |_| {});
    let l = fit.law;
    assert!(fit.rmse < 1e-9, "rmse {}", fit.rmse);
    assert_near_synthetic_dr(&l, 1e-6);
    assert!((l.c - 0.2).abs() < 1e-5, "{l:?}");
    assert_eq!((l.v_star_mm_s, l.eps_mm_s), (0.3, 0.1));
}

#[test]
fn dr_recovers_synthetic_parameters_under_small_noise() {
    // Noise amplitude 2e-4 (lab scatter is ~5e-3): the fit stays within the noise and the
    // parameters move by a few times 1e-4 (c, relative, by a few per cent).
    let fit = fit_dr_with(&synthetic_sliding(&SYNTHETIC_DR, 2e-4), |_| {});
    let l = fit.law;
    assert!(fit.rmse < 2e-4, "rmse {}", fit.rmse);
    assert_near_synthetic_dr(&l, 1e-3);
    assert!((l.c / 0.2 - 1.0).abs() < 0.05, "{l:?}");
}

#[test]
fn dr_recovers_free_eps() {
    let truth = DieterichRuina {
        eps_mm_s: 0.25,
        ..SYNTHETIC_DR
    };
    let fit = fit_dr_with(&synthetic_sliding(&truth, 0.0), |o| o.free_eps = true);
    assert!(fit.rmse < 1e-8, "rmse {}", fit.rmse);
    assert!((fit.law.eps_mm_s - 0.25).abs() < 1e-4, "{:?}", fit.law);
    assert!((fit.law.a - 0.015).abs() < 1e-5, "{:?}", fit.law);
}

#[test]
fn empirical_recovers_synthetic_parameters() {
    let truth = Empirical { k: 0.09, c: -0.08 };
    let points: Vec<VibrationPoint> = (0..6)
        .map(|i| {
            let p = VibrationPoint {
                amplitude_mm: 2.0 + i as f64,
                frequency_hz: 10.0 + 3.0 * i as f64,
                sliding_velocity_mm_s: 15.0 + 20.0 * i as f64,
                normal_load_n: 40.0,
                sliding_friction_n: 12.0,
                mu_df: 1.0,
            };
            VibrationPoint {
                mu_df: truth.power_law(p.velocity_ratio(EmpiricalReading::AsPrinted)),
                ..p
            }
        })
        .collect();
    let fit = fit_empirical(&points, EmpiricalReading::AsPrinted).unwrap();
    assert!((fit.law.k - 0.09).abs() < 1e-12, "{:?}", fit.law);
    assert!((fit.law.c + 0.08).abs() < 1e-12, "{:?}", fit.law);
    assert!(fit.rmse < 1e-14);
    // The scaled reading keeps c and multiplies k by 100^(−c).
    let scaled = fit_empirical(&points, EmpiricalReading::Scaled).unwrap();
    assert!((scaled.law.c + 0.08).abs() < 1e-12);
    assert!((scaled.law.k - 0.09 * 100f64.powf(0.08)).abs() < 1e-12);
}

/// The lab tests with μdf replaced by the Dahl simulation at known parameters.
fn synthetic_dahl(delta0_mm: f64, mu0: Option<f64>, steps: usize) -> Vec<VibrationPoint> {
    vibration_lab()
        .into_iter()
        .map(|p| {
            let mu0 = mu0.unwrap_or(p.sliding_mu());
            VibrationPoint {
                mu_df: dahl_cycle_mean_coefficient(
                    &p,
                    EmpiricalReading::AsPrinted,
                    delta0_mm,
                    mu0,
                    steps,
                ),
                ..p
            }
        })
        .collect()
}

#[test]
fn dahl_recovers_synthetic_delta0() {
    let options = DahlFitOptions {
        steps_per_cycle: 400,
        ..DahlFitOptions::default()
    };
    for truth in [0.3, 1.5, 6.0] {
        let fit = fit_dahl(&synthetic_dahl(truth, None, 400), options).unwrap();
        assert!(
            (fit.delta0_mm / truth - 1.0).abs() < 1e-4,
            "δ0 {truth}: {}",
            fit.delta0_mm
        );
        assert!(fit.rmse < 1e-8 && fit.mu0.is_none() && !fit.at_search_bound);
    }
}

#[test]
fn dahl_recovers_synthetic_delta0_and_mu0() {
    let options = DahlFitOptions {
        steps_per_cycle: 400,
        fit_mu0: true,
        ..DahlFitOptions::default()
    };
    let fit = fit_dahl(&synthetic_dahl(0.8, Some(0.3), 400), options).unwrap();
    assert!(
        (fit.delta0_mm / 0.8 - 1.0).abs() < 1e-4,
        "{}",
        fit.delta0_mm
    );
    let mu0 = fit.mu0.unwrap();
    assert!((mu0 - 0.3).abs() < 1e-5, "{mu0}");
    assert!(fit.rmse < 1e-8);
}

// ---------------------------------------------------------------- least-squares helper

#[test]
fn least_squares_helper_finds_known_minimum() {
    // Minimum 0.5 at (1, −2, 0.5); the scales differ by 100.
    let f = |p: &[f64]| {
        (p[0] - 1.0).powi(2) + 100.0 * (p[1] + 2.0).powi(2) + 0.01 * (p[2] - 0.5).powi(2) + 0.5
    };
    let m = minimize(
        &f,
        &[vec![0.0, 0.0, 0.0], vec![5.0, 5.0, 5.0]],
        &[1.0, 1.0, 1.0],
        MinimizeOptions::default(),
    )
    .unwrap();
    assert!((m.cost - 0.5).abs() < 1e-12, "{m:?}");
    assert!((m.params[0] - 1.0).abs() < 1e-5, "{m:?}");
    assert!((m.params[1] + 2.0).abs() < 1e-6, "{m:?}");
    assert!((m.params[2] - 0.5).abs() < 1e-4, "{m:?}");
    // Linear least squares: a parabola through exact data.
    let design: Vec<Vec<f64>> = (0..6)
        .map(|i| vec![1.0, i as f64, (i * i) as f64])
        .collect();
    let y: Vec<f64> = (0..6)
        .map(|i| 2.0 - 0.5 * i as f64 + 0.25 * (i * i) as f64)
        .collect();
    let x = linear_least_squares(&design, &y).unwrap();
    for (got, want) in x.iter().zip([2.0, -0.5, 0.25]) {
        assert!((got - want).abs() < 1e-12);
    }
    // No starting point: an error, not a panic.
    assert!(minimize(&f, &[], &[1.0], MinimizeOptions::default()).is_err());
}

// ---------------------------------------------------------------- real lab files

#[test]
fn dr_on_lab_file_is_no_worse_than_the_paper() {
    let points = sliding_lab();
    assert_eq!(points.len(), 28);
    let fit = fit_dr_with(&points, |_| {});
    // MODEL.md: the paper's parameters give RMSE 0.0115 on this table.
    assert!(
        (fit.paper_rmse - 0.0115).abs() < 5e-5,
        "paper {}",
        fit.paper_rmse
    );
    assert!(fit.rmse <= 0.0115, "fit {}", fit.rmse);
    assert!(
        fit.rmse <= fit.paper_rmse,
        "fit {} paper {}",
        fit.rmse,
        fit.paper_rmse
    );
    assert!(fit.law.c > 0.0 && fit.law.a >= 0.0 && fit.law.b >= 0.0);
    assert_eq!(fit.n_points, 28);
    // The table pulls c to its lower bound (a pure log law): reported, not hidden.
    assert!(fit.c_at_bound && fit.sign_constrained);
    // The default (sign-constrained) law stays a sane friction coefficient up to 10 m/s.
    for v in [0.0, 3.33, 100.0, 1e3, 1e4] {
        let mu = fit.law.mu_mm_s(v);
        assert!(mu > 0.0 && mu < 0.5, "μ({v}) = {mu}");
    }
}

#[test]
fn dr_unconstrained_on_lab_file_runs_down_the_valley() {
    // Plain least squares (MODEL.md Section 12) lowers the RMSE a little by sending a and b
    // to large negative values, and the law goes negative at high speed.
    let points = sliding_lab();
    let constrained = fit_dr_with(&points, |_| {});
    let free = fit_dr_with(&points, |o| o.sign_constrained = false);
    let rmse = free.rmse;
    assert!(rmse <= constrained.rmse && rmse > 0.0053, "{rmse}");
    assert!(free.law.a < 0.0 && free.law.b < 0.0, "{:?}", free.law);
    assert!(free.law.mu_mm_s(100.0) < 0.0);
}

#[test]
fn dr_free_v_star_and_eps_on_lab_file() {
    let points = sliding_lab();
    let fixed = fit_dr_with(&points, |_| {});
    let free_v = fit_dr_with(&points, |o| o.free_v_star = true);
    // V* is redundant with μ* and c: freeing it cannot lower the RMSE.
    assert!(
        (free_v.rmse - fixed.rmse).abs() < 1e-6,
        "{} {}",
        free_v.rmse,
        fixed.rmse
    );
    let free_eps = fit_dr_with(&points, |o| o.free_eps = true);
    assert!(free_eps.rmse <= fixed.rmse + 1e-9);
    assert!(free_eps.law.eps_mm_s >= 0.0 && free_eps.law.v_star_mm_s > 0.0);
}

#[test]
fn empirical_on_lab_file_matches_model_md() {
    // MODEL.md Section 6: k ≈ 0.083, c ≈ −0.062 as printed; k ≈ 0.110 scaled. Least squares
    // in ln μ reproduces them to within 0.0005 (the quoted values' last digit).
    let points = vibration_lab();
    let printed = fit_empirical(&points, EmpiricalReading::AsPrinted).unwrap();
    assert!((printed.law.k - 0.083).abs() < 5e-4, "{:?}", printed.law);
    assert!((printed.law.c + 0.062).abs() < 5e-4, "{:?}", printed.law);
    let scaled = fit_empirical(&points, EmpiricalReading::Scaled).unwrap();
    assert!((scaled.law.k - 0.110).abs() < 5e-4, "{:?}", scaled.law);
    assert!((scaled.law.c + 0.062).abs() < 5e-4, "{:?}", scaled.law);
    // Same exponent, same residuals: the reading only rescales ξ.
    assert!((printed.law.c - scaled.law.c).abs() < 1e-12);
    assert!((printed.rmse - scaled.rmse).abs() < 1e-12);
}

#[test]
fn dahl_on_lab_file_both_readings() {
    let points = vibration_lab();
    let printed = fit_dahl(&points, DahlFitOptions::default()).unwrap();
    assert_eq!(printed.tests.len(), 5);
    assert!(printed.rmse.is_finite() && printed.delta0_mm > 0.0);
    let scaled = fit_dahl(
        &points,
        DahlFitOptions {
            reading: EmpiricalReading::Scaled,
            ..DahlFitOptions::default()
        },
    )
    .unwrap();
    // Scaled reading (ξ = 300–2500): Dahl's cycle mean stays far below the measured μdf.
    assert!(scaled.rmse > printed.rmse);
    for t in &scaled.tests {
        assert!(t.simulated_mu_df < 0.5 * t.measured_mu_df, "{t:?}");
    }
}

// ---------------------------------------------------------------- fragments and charts

#[test]
fn scenario_fragments_are_toml_with_the_fitted_values() {
    let dr = fit_dieterich_ruina(&sliding_lab(), DrFitOptions::default()).unwrap();
    let doc: toml::Value = toml::from_str(&dr.scenario_fragment()).unwrap();
    let t = &doc["friction"]["dr"];
    let get = |k: &str| t[k].as_float().unwrap();
    assert!((get("mu_star") - dr.law.mu_star).abs() < 1e-5);
    assert!((get("a") - dr.law.a).abs() < 1e-6);
    assert!((get("b") - dr.law.b).abs() < 1e-6);
    assert!((get("c") / dr.law.c - 1.0).abs() < 1e-5);
    assert_eq!(get("v_star_mm_s"), 0.3);
    assert_eq!(get("eps_mm_s"), 0.1);

    let points = vibration_lab();
    let emp = fit_empirical(&points, EmpiricalReading::Scaled).unwrap();
    let doc: toml::Value = toml::from_str(&emp.scenario_fragment()).unwrap();
    let t = &doc["friction"]["empirical"];
    assert!((t["k"].as_float().unwrap() - emp.law.k).abs() < 1e-6);
    assert!((t["c"].as_float().unwrap() - emp.law.c).abs() < 1e-6);
    assert_eq!(t["reading"].as_str(), Some("scaled"));

    let options = DahlFitOptions {
        steps_per_cycle: 200,
        fit_mu0: true,
        ..DahlFitOptions::default()
    };
    // The lab table's Dahl fit is not sound (δ0 at its search bound, R² < 0): its table is
    // written commented out under the verdict, so a merge never takes it as a value.
    let lab = fit_dahl(&points, options).unwrap();
    assert!(
        !lab.soundness.sound && lab.soundness.reasons.len() == 2,
        "{:?}",
        lab.soundness
    );
    let fragment = lab.scenario_fragment();
    let doc: toml::Value = toml::from_str(&fragment).unwrap();
    assert!(doc.get("friction").is_none(), "{fragment}");
    assert!(
        fragment.contains("# NOT SOUND: δ0 ended at 1000.0 mm"),
        "{fragment}"
    );
    // A sound fit (synthetic tests written at δ0 0.8 mm, μ0 0.3) gives the table.
    let dahl = fit_dahl(&synthetic_dahl(0.8, Some(0.3), 200), options).unwrap();
    assert!(dahl.soundness.sound, "{:?}", dahl.soundness);
    let doc: toml::Value = toml::from_str(&dahl.scenario_fragment()).unwrap();
    let t = &doc["friction"]["dahl"];
    assert!((t["delta0_mm"].as_float().unwrap() / dahl.delta0_mm - 1.0).abs() < 1e-5);
    assert!((t["mu0"].as_float().unwrap() - dahl.mu0.unwrap()).abs() < 1e-6);
    let no_mu0 = fit_dahl(
        &synthetic_dahl(0.8, None, 200),
        DahlFitOptions {
            fit_mu0: false,
            ..options
        },
    )
    .unwrap();
    assert!(no_mu0.soundness.sound);
    assert!(!no_mu0.scenario_fragment().contains("mu0"));
}

#[test]
fn curves_span_the_data_and_results_serialise() {
    let dr = fit_dieterich_ruina(&sliding_lab(), DrFitOptions::default()).unwrap();
    let curve = dr.curve(50);
    assert_eq!(curve.len(), 50);
    assert_eq!(curve[0].0, 0.3);
    assert!((curve[49].0 - 2.1).abs() < 1e-12);
    assert_eq!(dr.data_points().len(), 28);
    assert!(dr.curve(0).is_empty() && dr.curve(1).len() == 1);

    let points = vibration_lab();
    let emp = fit_empirical(&points, EmpiricalReading::AsPrinted).unwrap();
    let c = emp.curve(20);
    let xs: Vec<f64> = emp.data_points().iter().map(|p| p.0).collect();
    let (lo, hi) = (
        xs.iter().cloned().fold(f64::INFINITY, f64::min),
        xs.iter().cloned().fold(0.0, f64::max),
    );
    assert!((c[0].0 - lo).abs() < 1e-9 && (c[19].0 - hi).abs() < 1e-9);
    assert!((c[0].1 - emp.law.power_law(lo)).abs() < 1e-15);

    let dahl = fit_dahl(
        &points,
        DahlFitOptions {
            steps_per_cycle: 200,
            ..DahlFitOptions::default()
        },
    )
    .unwrap();
    let dc = dahl.curve(8);
    assert_eq!(dc.len(), 8);
    assert!(dc
        .iter()
        .all(|(x, y)| x.is_finite() && y.is_finite() && *y > 0.0));
    assert_eq!(dahl.data_points().len(), 5);

    let json = serde_json::to_value(&dr).unwrap();
    assert_eq!(json["law"]["v_star_mm_s"], 0.3);
    let json = serde_json::to_value(&emp).unwrap();
    assert_eq!(json["reading"], "as-printed");
    let json = serde_json::to_value(&dahl).unwrap();
    assert_eq!(json["tests"].as_array().unwrap().len(), 5);
}

// ---------------------------------------------------------------- bad input

fn message(err: CalibrationError) -> String {
    err.to_string()
}

#[test]
fn too_few_points_for_the_free_parameters() {
    let points = read_sliding_lab(fixture("sliding-too-few.csv")).unwrap();
    let err = fit_dieterich_ruina(&points, DrFitOptions::default()).unwrap_err();
    let msg = message(err);
    assert!(
        msg.contains("4 free parameters") && msg.contains("got 3"),
        "{msg}"
    );
    let one = &vibration_lab()[..1];
    assert!(fit_empirical(one, EmpiricalReading::AsPrinted).is_err());
    let options = DahlFitOptions {
        fit_mu0: true,
        ..DahlFitOptions::default()
    };
    assert!(matches!(
        fit_dahl(one, options),
        Err(CalibrationError::TooFewPoints { .. })
    ));
    assert!(fit_dahl(&[], DahlFitOptions::default()).is_err());
    assert!(fit_dieterich_ruina(&[], DrFitOptions::default()).is_err());
}

#[test]
fn bad_files_name_file_line_and_column() {
    let cases = [
        (
            "sliding-negative-velocity.csv",
            "line 4, column `velocity_mm_s`",
            "-0.6",
        ),
        (
            "sliding-missing-column.csv",
            "line 2: no column `velocity_mm_s` in the header",
            "speed",
        ),
        ("sliding-not-a-number.csv", "line 3, column `cosf`", "abc"),
        (
            "sliding-short-row.csv",
            "line 4: the row has 2 fields but the header",
            "a value is missing",
        ),
        ("empty.csv", "empty.csv: no header line", "velocity_mm_s"),
    ];
    for (file, location, detail) in cases {
        let err = read_sliding_lab(fixture(file)).unwrap_err();
        let msg = message(err);
        assert!(msg.contains(file), "{file}: {msg}");
        assert!(msg.contains(location), "{file}: {msg}");
        assert!(msg.contains(detail), "{file}: {msg}");
    }
    let cases = [
        (
            "vibration-zero-amplitude.csv",
            "line 3, column `amplitude_mm`",
        ),
        (
            "vibration-infinite-frequency.csv",
            "line 3, column `frequency_Hz`",
        ),
    ];
    for (file, location) in cases {
        let msg = message(read_vibration_lab(fixture(file)).unwrap_err());
        assert!(
            msg.contains(file) && msg.contains(location),
            "{file}: {msg}"
        );
        assert!(msg.contains("positive finite number"), "{msg}");
    }
    let msg = message(read_sliding_lab(fixture("no-such-file.csv")).unwrap_err());
    assert!(msg.contains("no-such-file.csv"), "{msg}");
}

#[test]
fn header_only_and_comment_only_texts_are_errors() {
    let msg = message(parse_sliding_lab("# only\n# comments\n", "c.csv").unwrap_err());
    assert!(msg.contains("c.csv") && msg.contains("no header"), "{msg}");
    let msg = message(
        parse_vibration_lab(
            "amplitude_mm,frequency_Hz,sliding_velocity_mm_s,normal_load_N,sliding_friction_N,mu_df\n",
            "h.csv",
        )
        .unwrap_err(),
    );
    assert!(
        msg.contains("h.csv") && msg.contains("no data rows"),
        "{msg}"
    );
}

#[test]
fn invalid_points_passed_directly_are_errors() {
    let mut points = sliding_lab();
    points[5].velocity_mm_s = f64::NAN;
    let msg = message(fit_dieterich_ruina(&points, DrFitOptions::default()).unwrap_err());
    assert!(
        msg.contains("point 5") && msg.contains("velocity_mm_s"),
        "{msg}"
    );
    let mut vib = vibration_lab();
    vib[2].frequency_hz = -1.0;
    assert!(fit_empirical(&vib, EmpiricalReading::Scaled).is_err());
    assert!(fit_dahl(&vib, DahlFitOptions::default()).is_err());
    let bad_start = DrFitOptions {
        start: DieterichRuina {
            c: 0.0,
            ..DieterichRuina::PAPER
        },
        ..DrFitOptions::default()
    };
    assert!(fit_dieterich_ruina(&sliding_lab(), bad_start).is_err());
}

proptest::proptest! {
    #[test]
    fn parsers_never_panic(text in "[ -~\n#,]{0,200}") {
        let _ = parse_sliding_lab(&text, "p.csv");
        let _ = parse_vibration_lab(&text, "p.csv");
    }

    #[test]
    fn parsers_never_panic_after_a_valid_header(rows in "[-0-9.,eEinfa \n]{0,120}") {
        let text = format!("normal_load_N,velocity_mm_s,cosf\n{rows}");
        if let Ok(points) = parse_sliding_lab(&text, "p.csv") {
            proptest::prop_assert!(points.iter().all(|p| p.velocity_mm_s > 0.0 && p.mu.is_finite()));
        }
    }
}

/// Prints the lab fits (run with `--nocapture` to see them).
#[test]
fn print_lab_fits() {
    let dr = fit_dieterich_ruina(&sliding_lab(), DrFitOptions::default()).unwrap();
    println!("{dr:?}\n{}", dr.scenario_fragment());
    let points = vibration_lab();
    for reading in [EmpiricalReading::AsPrinted, EmpiricalReading::Scaled] {
        let e = fit_empirical(&points, reading).unwrap();
        println!(
            "{reading:?}: k {} c {} rmse {} r2 {}",
            e.law.k, e.law.c, e.rmse, e.r_squared
        );
        for fit_mu0 in [false, true] {
            let d = fit_dahl(
                &points,
                DahlFitOptions {
                    reading,
                    fit_mu0,
                    ..DahlFitOptions::default()
                },
            )
            .unwrap();
            println!(
                "Dahl {reading:?} fit_mu0 {fit_mu0}: δ0 {} mm μ0 {:?} rmse {} r2 {} bound {}",
                d.delta0_mm, d.mu0, d.rmse, d.r_squared, d.at_search_bound
            );
            for t in &d.tests {
                println!("   {t:?}");
            }
        }
    }
}
