//! Survey / trajectory integration tests (MODEL.md Section 2): closed forms, the Volve
//! 15/9-F-5 well, CSV input and its errors, and no-panic properties.

use hotadvisor::survey::{
    deg_per_100ft, deg_per_30m, dogleg_angle_rad, parse_csv, parse_csv_bytes, read_csv, LengthUnit,
    Station, Survey, SurveyError, FOOT_M,
};
use proptest::prelude::*;
use std::f64::consts::{PI, TAU};
use std::path::PathBuf;

/// The Volve 15/9-F-5 survey: `CARGO_MANIFEST_DIR/../shared/...` (crate at /work/main), else
/// the absolute shared path (crate in a worktree).
fn volve_survey_path() -> PathBuf {
    let rel = "shared/data/volve-15-9-F-5/survey.csv";
    let near = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(rel);
    if near.is_file() {
        near
    } else {
        PathBuf::from("/work").join(rel)
    }
}

fn volve() -> Survey {
    Survey::from_csv(&volve_survey_path(), LengthUnit::Metre).expect("Volve survey reads")
}

fn st(md_m: f64, inc_deg: f64, azi_deg: f64) -> Station {
    Station::from_degrees(md_m, inc_deg, azi_deg)
}

fn err_text(r: Result<impl std::fmt::Debug, SurveyError>) -> String {
    match r {
        Ok(v) => panic!("expected an error, got {v:?}"),
        Err(e) => e.to_string(),
    }
}

fn assert_rel(actual: f64, expected: f64, rel: f64, what: &str) {
    let tol = rel * expected.abs().max(1.0);
    assert!(
        (actual - expected).abs() <= tol,
        "{what}: {actual} vs {expected} (tol {tol})"
    );
}

// ---------------------------------------------------------------- closed forms

/// Textbook minimum-curvature example: (3500 ft, 15°, 20°) → (3600 ft, 25°, 45°).
#[test]
fn hand_computed_interval() {
    let a = st(3500.0 * FOOT_M, 15.0, 20.0);
    let b = st(3600.0 * FOOT_M, 25.0, 45.0);
    assert!((dogleg_angle_rad(&a, &b).to_degrees() - 12.95).abs() < 0.01);
    let s = Survey::new(vec![a, b]).unwrap();
    let p = s.points();
    let (p1, p2) = (&p[1], &p[2]);
    let ft = |m: f64| m / FOOT_M;
    assert!((ft(p2.north_m - p1.north_m) - 27.22).abs() < 0.01);
    assert!((ft(p2.east_m - p1.east_m) - 19.45).abs() < 0.01);
    assert!((ft(p2.tvd_m - p1.tvd_m) - 94.01).abs() < 0.01);
    // Prepended straight tangent to MD 0 along the first station's direction.
    assert_eq!(s.stations().len(), 3);
    assert_eq!(s.stations()[0].md_m, 0.0);
    assert_rel(
        p1.tvd_m,
        3500.0 * FOOT_M * 15f64.to_radians().cos(),
        1e-12,
        "tangent TVD",
    );
    // DLS 12.95°/100 ft.
    let (dls, md_end) = s.max_dogleg_severity();
    assert!((deg_per_100ft(dls) - 12.95).abs() < 0.01);
    assert_eq!(md_end, 3600.0 * FOOT_M);
}

/// Constant build from vertical in a vertical plane: TVD = R sin θ, HD = R (1 − cos θ).
#[test]
fn circular_arc_in_vertical_plane() {
    let build_deg_per_30m = 3.0f64;
    let k = build_deg_per_30m.to_radians() / 30.0; // rad/m
    let r = 1.0 / k;
    let azi_deg = 30.0;
    let stations: Vec<Station> = (0..=30)
        .map(|i| {
            let md = 30.0 * i as f64;
            st(md, (k * md).to_degrees(), azi_deg)
        })
        .collect();
    let s = Survey::new(stations).unwrap();
    let check = |md: f64| {
        let theta = k * md;
        let p = s.at(md);
        assert_rel(p.tvd_m, r * theta.sin(), 1e-9, "TVD");
        let hd = r * (1.0 - theta.cos());
        assert_rel(p.north_m.hypot(p.east_m), hd, 1e-9, "HD");
        assert_rel(
            s.vertical_section_m(md, azi_deg.to_radians()),
            hd,
            1e-9,
            "VS",
        );
        assert_rel(p.inclination_rad, theta, 1e-9, "inclination");
        if md > 0.0 {
            assert_rel(p.azimuth_rad, azi_deg.to_radians(), 1e-12, "azimuth");
        }
        assert_rel(p.dogleg_severity_rad_per_m, k, 1e-9, "DLS");
    };
    for i in 0..=30 {
        check(30.0 * i as f64);
    }
    for md in [0.5, 7.3, 15.0, 44.9, 301.7, 449.99, 612.0, 899.0] {
        check(md);
    }
    // Points at the stations equal `at` at the stations.
    for p in s.points() {
        assert_eq!(s.at(p.md_m), *p);
    }
}

/// Stations on a circle in a tilted plane: every interpolated point lies on that circle.
#[test]
fn circular_arc_in_tilted_plane() {
    // Orthonormal e1 (start direction) and e2 (towards the centre), (north, east, down).
    let e1 = [0.3f64, 0.4, (1.0f64 - 0.25).sqrt()];
    let w = [0.9f64, -0.2, 0.1];
    let d = w[0] * e1[0] + w[1] * e1[1] + w[2] * e1[2];
    let mut e2 = [w[0] - d * e1[0], w[1] - d * e1[1], w[2] - d * e1[2]];
    let n = (e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]).sqrt();
    e2 = [e2[0] / n, e2[1] / n, e2[2] / n];
    let r = 400.0;
    let dir = |s: f64| {
        let (sn, cs) = (s / r).sin_cos();
        [
            cs * e1[0] + sn * e2[0],
            cs * e1[1] + sn * e2[1],
            cs * e1[2] + sn * e2[2],
        ]
    };
    let pos = |s: f64| {
        let (a, b) = (r * (s / r).sin(), r * (1.0 - (s / r).cos()));
        [
            a * e1[0] + b * e2[0],
            a * e1[1] + b * e2[1],
            a * e1[2] + b * e2[2],
        ]
    };
    let stations: Vec<Station> = [0.0, 25.0, 80.0, 81.0, 200.0, 333.0]
        .iter()
        .map(|&s| {
            let t = dir(s);
            Station {
                md_m: s,
                inclination_rad: t[0].hypot(t[1]).atan2(t[2]),
                azimuth_rad: t[1].atan2(t[0]),
            }
        })
        .collect();
    let sv = Survey::new(stations).unwrap();
    for s in [0.0, 3.0, 25.0, 52.5, 80.5, 150.0, 199.0, 333.0] {
        let p = sv.at(s);
        let q = pos(s);
        for (a, b, what) in [
            (p.north_m, q[0], "N"),
            (p.east_m, q[1], "E"),
            (p.tvd_m, q[2], "TVD"),
        ] {
            assert!((a - b).abs() < 1e-9 * r, "{what} at {s}: {a} vs {b}");
        }
        let t = dir(s);
        let inc = t[0].hypot(t[1]).atan2(t[2]);
        assert!((p.inclination_rad - inc).abs() < 1e-12);
        assert!((p.dogleg_severity_rad_per_m - 1.0 / r).abs() < 1e-12);
    }
}

/// 359° → 1° at 90° inclination is a 2° turn, not 358°.
#[test]
fn azimuth_crossing_north() {
    let a = st(1000.0, 90.0, 359.0);
    let b = st(1030.0, 90.0, 1.0);
    let dogleg = dogleg_angle_rad(&a, &b);
    assert!(
        (dogleg.to_degrees() - 2.0).abs() < 1e-12,
        "{}",
        dogleg.to_degrees()
    );
    let s = Survey::new(vec![a, b]).unwrap();
    let (dls, md) = s.max_dogleg_severity();
    assert_eq!(md, 1030.0);
    assert!((deg_per_30m(dls) - 2.0).abs() < 1e-12);
    assert!((deg_per_100ft(dls) - 2.0 * 30.48 / 30.0).abs() < 1e-12);
    // Symmetric about north: mid-interval heads due north, the interval's easting nets 0.
    let mid = s.at(1015.0);
    let az = mid.azimuth_rad;
    assert!(az.min(TAU - az) < 1e-12, "mid azimuth {az}");
    let end = s.at(1030.0);
    let start = s.at(1000.0);
    assert!((end.east_m - start.east_m).abs() < 1e-9);
    let chord = 30.0 * (2.0 / dogleg) * (dogleg / 2.0).sin();
    assert!((end.north_m - start.north_m - chord).abs() < 1e-9);
    assert!((end.tvd_m - start.tvd_m).abs() < 1e-9);
}

#[test]
fn dls_unit_conversions() {
    let one_deg_per_30m = 1f64.to_radians() / 30.0;
    assert!((deg_per_30m(one_deg_per_30m) - 1.0).abs() < 1e-12);
    assert!((deg_per_100ft(one_deg_per_30m) - 1.016).abs() < 1e-12);
    let one_deg_per_100ft = 1f64.to_radians() / (100.0 * 0.3048);
    assert!((deg_per_100ft(one_deg_per_100ft) - 1.0).abs() < 1e-12);
    assert!((deg_per_30m(one_deg_per_100ft) - 30.0 / 30.48).abs() < 1e-12);
}

#[test]
fn tiny_doglegs_are_exact_and_straight_hole_is_exact() {
    let a = st(100.0, 45.0, 120.0);
    let b = Station {
        md_m: 200.0,
        inclination_rad: a.inclination_rad + 1e-12,
        ..a
    };
    let d = dogleg_angle_rad(&a, &b);
    assert!(
        (d - (b.inclination_rad - a.inclination_rad)).abs() < 1e-16,
        "{d}"
    );
    // Same station: exactly 0.
    assert_eq!(dogleg_angle_rad(&a, &a), 0.0);
    let s = Survey::new(vec![st(0.0, 45.0, 120.0), st(100.0, 45.0, 120.0)]).unwrap();
    let p = s.at(37.0);
    let h = 37.0 * 45f64.to_radians().sin();
    assert_rel(p.tvd_m, 37.0 * 45f64.to_radians().cos(), 1e-14, "TVD");
    assert_rel(p.north_m, h * 120f64.to_radians().cos(), 1e-14, "N");
    assert_rel(p.east_m, h * 120f64.to_radians().sin(), 1e-14, "E");
    assert_eq!(p.dogleg_severity_rad_per_m, 0.0);
}

#[test]
fn outside_the_survey() {
    let s = Survey::new(vec![st(0.0, 0.0, 0.0), st(100.0, 30.0, 90.0)]).unwrap();
    let last = *s.points().last().unwrap();
    let p = s.at(150.0);
    let (si, ci) = 30f64.to_radians().sin_cos();
    assert_rel(p.tvd_m, last.tvd_m + 50.0 * ci, 1e-12, "TVD beyond");
    assert_rel(p.east_m, last.east_m + 50.0 * si, 1e-12, "E beyond");
    assert!((p.north_m - last.north_m).abs() < 1e-9);
    assert_eq!(p.inclination_rad, last.inclination_rad);
    assert_eq!(p.dogleg_severity_rad_per_m, 0.0);
    assert_eq!(p.md_m, 150.0);
    assert_eq!(s.at(-5.0), s.points()[0]);
    assert_eq!(s.at(f64::NEG_INFINITY), s.points()[0]);
    assert!(s.at(f64::NAN).tvd_m.is_nan());
    assert!(s.at(f64::INFINITY).tvd_m.is_infinite());
    assert_eq!(s.final_md_m(), 100.0);
}

#[test]
fn vertical_stations_keep_their_azimuth() {
    let s = Survey::new(vec![
        st(0.0, 0.0, 40.0),
        st(50.0, 0.0, 40.0),
        st(100.0, 10.0, 80.0),
    ])
    .unwrap();
    let p = s.at(25.0);
    assert_eq!(p.inclination_rad, 0.0);
    assert_rel(p.azimuth_rad, 40f64.to_radians(), 1e-15, "azimuth");
    // From vertical the hole turns straight towards the next station's azimuth.
    assert_rel(s.at(75.0).azimuth_rad, 80f64.to_radians(), 1e-12, "azimuth");
    assert_rel(
        s.at(75.0).inclination_rad,
        5f64.to_radians(),
        1e-12,
        "inclination",
    );
}

// ---------------------------------------------------------------- Volve 15/9-F-5

#[test]
fn volve_tvd_at_td() {
    let s = volve();
    assert_eq!(
        s.stations().len(),
        101,
        "100 stations plus the one prepended at MD 0"
    );
    assert_eq!(s.final_md_m(), 3790.0);
    // Riser interval treated as vertical: TVD = MD at the first station.
    assert_rel(s.at(145.9).tvd_m, 145.9, 1e-15, "TVD at 145.9 m");
    let tvd = s.at(3790.0).tvd_m;
    assert!((tvd - 3245.22).abs() < 0.01, "TVD at TD {tvd}");
}

#[test]
fn volve_max_inclination() {
    let s = volve();
    let p = s
        .points()
        .iter()
        .max_by(|a, b| a.inclination_rad.total_cmp(&b.inclination_rad))
        .unwrap();
    assert!((p.inclination_rad.to_degrees() - 55.13).abs() < 0.005);
    assert_eq!(p.md_m, 3682.4);
}

#[test]
fn volve_max_dls() {
    let (dls, md) = volve().max_dogleg_severity();
    assert!(
        (deg_per_30m(dls) - 4.71).abs() < 0.005,
        "{}",
        deg_per_30m(dls)
    );
    assert_eq!(md, 2995.2);
}

#[test]
fn volve_interpolation_is_continuous_and_monotone() {
    let s = volve();
    let mut prev = s.at(0.0);
    let mut md = 1.0;
    while md <= 3800.0 {
        let p = s.at(md);
        let step = ((p.tvd_m - prev.tvd_m).powi(2)
            + (p.north_m - prev.north_m).powi(2)
            + (p.east_m - prev.east_m).powi(2))
        .sqrt();
        assert!(step <= 1.0 + 1e-9 && step > 0.999, "step {step} at {md}");
        prev = p;
        md += 1.0;
    }
}

// ---------------------------------------------------------------- validation

#[test]
fn survey_new_validation_messages() {
    let e = err_text(Survey::new(vec![st(0.0, 0.0, 0.0)]));
    assert!(
        e.contains("stations") && e.contains("at least 2") && e.contains("found 1"),
        "{e}"
    );
    let e = err_text(Survey::new(vec![]));
    assert!(e.contains("found 0"), "{e}");

    let e = err_text(Survey::new(vec![
        st(0.0, 0.0, 0.0),
        st(100.0, 1.0, 0.0),
        st(90.0, 2.0, 0.0),
    ]));
    assert!(
        e.contains("station 1 is at 100 m and station 2 at 90 m"),
        "{e}"
    );
    let e = err_text(Survey::new(vec![st(0.0, 0.0, 0.0), st(0.0, 1.0, 0.0)]));
    assert!(e.contains("increase strictly"), "{e}");

    let e = err_text(Survey::new(vec![st(0.0, 0.0, 0.0), st(100.0, 190.0, 0.0)]));
    assert!(
        e.contains("inclination must be within 0–180°, found 190°"),
        "{e}"
    );
    assert!(e.starts_with("stations station 1"), "{e}");
    let e = err_text(Survey::new(vec![st(0.0, -1.0, 0.0), st(100.0, 1.0, 0.0)]));
    assert!(e.contains("found -1°"), "{e}");

    let e = err_text(Survey::new(vec![st(-1.0, 0.0, 0.0), st(100.0, 1.0, 0.0)]));
    assert!(e.contains("≥ 0") && e.contains("-1 m"), "{e}");

    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = err_text(Survey::new(vec![st(0.0, 0.0, 0.0), st(100.0, 1.0, bad)]));
        assert!(e.contains("azimuth must be a finite number"), "{e}");
        let e = err_text(Survey::new(vec![st(0.0, 0.0, 0.0), st(bad, 1.0, 0.0)]));
        assert!(e.contains("measured depth must be a finite number"), "{e}");
    }

    let e = err_text(Survey::new(vec![
        st(0.0, 90.0, 0.0),
        st(100.0, 90.0, 180.0),
    ]));
    assert!(e.contains("reversal"), "{e}");

    let e = err_text(Survey::with_source(vec![st(0.0, 0.0, 0.0)], "plan.csv"));
    assert!(e.starts_with("plan.csv"), "{e}");
}

#[test]
fn azimuths_are_normalised_and_inclination_limits_accepted() {
    let s = Survey::new(vec![
        st(0.0, 0.0, -90.0),
        st(10.0, 180.0, 720.0),
        st(20.0, 170.0, 0.0),
    ]);
    // 0° → 180° is a reversal.
    assert!(s.is_err());
    let s = Survey::new(vec![
        st(0.0, 0.0, -90.0),
        st(10.0, 1.0, 720.0),
        st(20.0, 180.0, 1.0),
    ])
    .unwrap();
    assert_rel(s.stations()[0].azimuth_rad, 1.5 * PI, 1e-15, "−90° → 270°");
    assert!(s.stations()[1].azimuth_rad.abs() < 1e-12, "720° → 0°");
    assert!(s
        .stations()
        .iter()
        .all(|x| (0.0..TAU).contains(&x.azimuth_rad)));
    assert_eq!(s.stations()[2].inclination_rad, PI);
}

// ---------------------------------------------------------------- CSV

const M_CSV: &str = "md_m,inc_deg,azi_deg\n0,0,0\n500,10,45\n1000,30,60\n";

fn stations_close(a: &[Station], b: &[Station]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!((x.md_m - y.md_m).abs() < 1e-9, "{x:?} {y:?}");
        assert!(
            (x.inclination_rad - y.inclination_rad).abs() < 1e-12,
            "{x:?} {y:?}"
        );
        assert!((x.azimuth_rad - y.azimuth_rad).abs() < 1e-12, "{x:?} {y:?}");
    }
}

#[test]
fn csv_aliases_and_units() {
    let reference = parse_csv(M_CSV, "m.csv", LengthUnit::Foot).unwrap();
    assert_eq!(reference[1].md_m, 500.0);
    assert_eq!(reference[2].inclination_rad, 30f64.to_radians());
    let ft = |m: f64| m / FOOT_M;
    let in_feet = format!(
        "MD (ft),Inclination (deg),Azimuth\n0,0,0\n{},10,45\n{},30,60\n",
        ft(500.0),
        ft(1000.0)
    );
    let variants = [
        in_feet.clone(),
        format!("md_ft,inc,azi\n0,0,0\n{},10,45\n{},30,60\n", ft(500.0), ft(1000.0)),
        "MD,Inc,Az\n0,0,0\n500,10,45\n1000,30,60\n".to_string(), // default unit m
        "Measured_Depth,INCL,AZIM\n0,0,0\n500,10,45\n1000,30,60\n".to_string(),
        "depth,inclination,azimuth\n0,0,0\n500,10,45\n1000,30,60\n".to_string(),
        "DMEA,incl,Azimuth (deg)\n0,0,0\n500,10,45\n1000,30,60\n".to_string(),
        "MD (m),Inclination,azi_deg\n0,0,0\n500,10,45\n1000,30,60\n".to_string(),
        format!(
            "md,inc_rad,azi_rad\n0,0,0\n500,{},{}\n1000,{},{}\n",
            10f64.to_radians(),
            45f64.to_radians(),
            30f64.to_radians(),
            60f64.to_radians()
        ),
        // Extra columns, column order, comments, blank lines, spaces, a BOM.
        "\u{feff}# exported survey\ntvd, azi_deg , dls,md_m, inc_deg,ns,ew\n\n# comment\n0,0,0,0,0,0,0\n  \n9,45,1,500,10,2,3\n  # indented comment\n9,60,1,1000,30,2,3\n"
            .to_string(),
        "md_m;inc_deg;azi_deg\n0;0;0\n500;10;45\n1000;30;60\n".to_string(),
        "md_m;inc_deg;azi_deg\n0;0;0\n500,0;10,0;45\n1000;30;60\n".to_string(),
        "md_m\tinc_deg\tazi_deg\n0\t0\t0\n500\t10\t45\n1000\t30\t60\n".to_string(),
        "\"md_m\",\"inc_deg\",\"azi_deg\"\r\n0,0,0\r\n500,10,45\r\n1000,30,60\r\n".to_string(),
    ];
    for (i, text) in variants.iter().enumerate() {
        let got =
            parse_csv(text, "v.csv", LengthUnit::Metre).unwrap_or_else(|e| panic!("{i}: {e}"));
        stations_close(&got, &reference);
    }
    // The MD default unit applies to a bare MD column.
    let feet = parse_csv("md,inc,azi\n0,0,0\n100,1,1\n", "f.csv", LengthUnit::Foot).unwrap();
    assert!((feet[1].md_m - 30.48).abs() < 1e-12);
    // A survey from the feet file equals the survey from the metre file.
    let a = Survey::from_csv_text(M_CSV, "m.csv", LengthUnit::Metre).unwrap();
    let b = Survey::from_csv_text(&in_feet, "ft.csv", LengthUnit::Metre).unwrap();
    let (pa, pb) = (a.at(1000.0), b.at(1000.0));
    assert!((pa.tvd_m - pb.tvd_m).abs() < 1e-9 && (pa.east_m - pb.east_m).abs() < 1e-9);
}

#[test]
fn csv_bad_number_names_file_line_column() {
    let mut text = String::from("md_m,inc_deg,azi_deg\n");
    for i in 0..10 {
        text.push_str(&format!("{},{},0\n", i * 10, i));
    }
    text.push_str("100,abc,0\n"); // line 12
    let e = err_text(parse_csv(&text, "volve.csv", LengthUnit::Metre));
    assert_eq!(
        e,
        "volve.csv, line 12, column `inc_deg`: expected a number (degrees), found `abc`"
    );
}

#[test]
fn csv_error_messages() {
    let cases: &[(&str, &[&str])] = &[
        ("", &["w.csv", "empty"]),
        ("# only a comment\n\n   \n", &["w.csv", "empty"]),
        (
            "md_m,inc_deg,azi_deg\n# nothing\n",
            &["w.csv, line 1", "no survey stations"],
        ),
        (
            "md_m,azi_deg\n0,0\n",
            &[
                "w.csv, line 1",
                "missing column",
                "inclination",
                "inc_deg",
                "inc_rad",
                "`md_m`, `azi_deg`",
            ],
        ),
        (
            "depth,tvd\n0,0\n",
            &[
                "inclination (accepted, any case:",
                "azimuth (accepted, any case:",
                "azi_deg",
            ],
        ),
        (
            "md_m,inc_deg,azi_deg\n0,0,0\n10,NaN,0\n",
            &["w.csv, line 3, column `inc_deg`: expected a finite number (degrees), found `NaN`"],
        ),
        (
            "md_m,inc_deg,azi_deg\n0,0,0\n10,1,inf\n",
            &["line 3, column `azi_deg`", "finite", "`inf`"],
        ),
        (
            "md_ft,inc_deg,azi_deg\n0,0,0\n-infinity,1,0\n",
            &["line 3, column `md_ft`", "finite number (feet)"],
        ),
        (
            "md_m,inc_deg,azi_deg\n0,0,0\n,1,0\n",
            &[
                "line 3, column `md_m`",
                "a number (metres), found an empty field",
            ],
        ),
        (
            "md_m,inc_deg,azi_deg\n0,0,0\n10,1\n",
            &["line 3: the row has 2 fields but the header (line 1) has 3"],
        ),
        (
            "md_m,inc_deg,azi_deg\n0,0,0\n\n# c\n100,1,0\n90,2,0\n",
            &[
                "w.csv, line 6, column `md_m`",
                "station 1 is at 100 m and station 2 at 90 m",
            ],
        ),
        (
            "md_m,inc_deg,azi_deg\n0,0,0\n10,190,0\n",
            &["w.csv, line 3, column `inc_deg`: inclination must be within 0–180°, found 190°"],
        ),
        (
            "md_m,inc_rad,azi_deg\n0,0,0\n10,4,0\n",
            &["line 3, column `inc_rad`", "found 229.183118°"],
        ),
        (
            "md_m,inc_deg,azi_deg\n-5,0,0\n10,1,0\n",
            &["line 2, column `md_m`", "-5 m"],
        ),
        (
            "md_m,md_ft,inc,azi\n0,0,0,0\n",
            &["line 1", "`md_m` and `md_ft` both give the measured depth"],
        ),
        (
            "md_deg,inc,azi\n0,0,0\n",
            &["line 1, column `md_deg`", "unit `deg`", "m, km, cm, mm, ft"],
        ),
        (
            "MD (furlong),inc,azi\n0,0,0\n",
            &["column `MD (furlong)`", "unit `furlong`"],
        ),
        ("md,inc_ft,azi\n0,0,0\n", &["column `inc_ft`", "rad, deg"]),
    ];
    for (text, needles) in cases {
        let e = err_text(parse_csv(text, "w.csv", LengthUnit::Metre));
        for n in *needles {
            assert!(e.contains(n), "message for {text:?} lacks {n:?}: {e}");
        }
    }
}

#[test]
fn csv_binary_garbage_and_files() {
    let mut bytes = b"md_m,inc_deg,azi_deg\n0,0,0\n10,".to_vec();
    bytes.extend_from_slice(&[0xff, 0xfe, 0x00, 0x81]);
    let e = err_text(parse_csv_bytes(&bytes, "bin.csv", LengthUnit::Metre));
    assert!(
        e.contains("bin.csv, line 3") && e.contains("not UTF-8"),
        "{e}"
    );

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("garbage.csv");
    std::fs::write(&path, [0u8, 159, 146, 150, 0xc3, 0x28]).unwrap();
    let e = err_text(read_csv(&path, LengthUnit::Metre));
    assert!(e.contains("garbage.csv") && e.contains("UTF-8"), "{e}");

    let path = dir.path().join("ok.csv");
    std::fs::write(&path, M_CSV).unwrap();
    assert_eq!(read_csv(&path, LengthUnit::Metre).unwrap().len(), 3);

    let missing = dir.path().join("nope.csv");
    let e = read_csv(&missing, LengthUnit::Metre).unwrap_err();
    assert!(matches!(e, SurveyError::Io { .. }));
    assert!(e.to_string().contains("nope.csv"), "{e}");
    assert!(e.location().file.ends_with("nope.csv"));

    let one = dir.path().join("one.csv");
    std::fs::write(&one, "md,inc,azi\n100,0,0\n").unwrap();
    let e = err_text(Survey::from_csv(&one, LengthUnit::Metre));
    assert!(e.contains("one.csv") && e.contains("at least 2"), "{e}");
}

#[test]
fn volve_csv_reads_as_stored() {
    let stations = read_csv(&volve_survey_path(), LengthUnit::Metre).unwrap();
    assert_eq!(stations.len(), 100);
    assert_eq!(stations[0].md_m, 145.9);
    assert_eq!(stations[99].md_m, 3790.0);
}

// ---------------------------------------------------------------- properties

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1e4f64..1e4,
        1 => any::<f64>(),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(PI),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn parse_csv_never_panics_on_strings(text in any::<String>()) {
        let _ = parse_csv(&text, "p.csv", LengthUnit::Metre);
    }

    #[test]
    fn parse_csv_never_panics_on_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let _ = parse_csv_bytes(&bytes, "p.csv", LengthUnit::Foot);
    }

    #[test]
    fn parse_csv_never_panics_on_csv_like_text(
        header in "(md|MD \\(ft\\)|inc_rad|azi|depth|x|#|;|\t| |,){0,8}",
        body in "([0-9.eE+\\-,;#\t \n]|NaN|inf|\r){0,200}",
    ) {
        let text = format!("{header}\n{body}");
        if let Ok(stations) = parse_csv(&text, "p.csv", LengthUnit::Metre) {
            let _ = Survey::new(stations);
        }
    }

    #[test]
    fn survey_new_never_panics(values in proptest::collection::vec((any_f64(), any_f64(), any_f64()), 0..8)) {
        let stations: Vec<Station> = values
            .iter()
            .map(|&(md_m, inclination_rad, azimuth_rad)| Station { md_m, inclination_rad, azimuth_rad })
            .collect();
        if let Ok(s) = Survey::new(stations) {
            for md in [-1.0, 0.0, s.final_md_m() * 0.5, s.final_md_m(), s.final_md_m() + 1.0, f64::NAN] {
                let _ = s.at(md);
            }
            let _ = s.max_dogleg_severity();
        }
    }

    #[test]
    fn valid_surveys_interpolate_finitely_and_on_arcs(
        steps in proptest::collection::vec((0.1f64..200.0, 0.0f64..PI, -10.0f64..10.0), 2..10),
        fractions in proptest::collection::vec(0.0f64..1.0, 1..10),
    ) {
        let mut md = 0.0;
        let stations: Vec<Station> = steps
            .iter()
            .map(|&(dmd, inc, azi)| { md += dmd; Station { md_m: md, inclination_rad: inc, azimuth_rad: azi } })
            .collect();
        let Ok(s) = Survey::new(stations) else { return Ok(()); };
        for f in fractions {
            let p = s.at(f * s.final_md_m());
            prop_assert!(p.tvd_m.is_finite() && p.north_m.is_finite() && p.east_m.is_finite());
            prop_assert!((0.0..=PI).contains(&p.inclination_rad));
            prop_assert!((0.0..TAU).contains(&p.azimuth_rad));
            // The hole is never shorter than its chord from the surface.
            let r = (p.tvd_m.powi(2) + p.north_m.powi(2) + p.east_m.powi(2)).sqrt();
            prop_assert!(r <= p.md_m * (1.0 + 1e-12) + 1e-9);
        }
    }
}

/// Any length unit of the one unit catalogue reads as an MD column's unit (issue 11).
#[test]
fn md_columns_take_any_length_unit_of_the_unit_table() {
    for (header, metres_per_unit) in [("MD (km)", 1000.0), ("md_in", 0.0254), ("md_feet", 0.3048)] {
        let text = format!("{header},inc,azi\n0,0,0\n2,1,0\n");
        let stations = parse_csv(&text, "u.csv", LengthUnit::Metre).unwrap();
        assert_eq!(stations[1].md_m, 2.0 * metres_per_unit, "{header}");
    }
}
