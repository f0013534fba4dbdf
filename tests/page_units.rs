//! Units follow the scenario on every page (issue 30 item 2): an oilfield scenario's
//! optimize page and an oilfield hydraulics page show ft, klbf, psi and gpm first with SI
//! beside, and `--units si` turns the same pages to SI first. Each shown number is checked
//! against the JSON's SI value by the unit's definition (1 lbf = 4.4482216152605 N,
//! 1 ft = 0.3048 m, 1 psi = 6894.757 Pa, 1 gal = 3.785411784 L), not against earlier output.

mod common;

use common::page_text::{page_text, unit_pairs, Charts};
use std::path::Path;

/// The visible text of `file` in `dir`, without the charts.
fn page(dir: &Path, file: &str) -> String {
    page_text(
        &std::fs::read_to_string(dir.join(file)).unwrap(),
        Charts::Removed,
    )
}

#[test]
fn hydraulics_page_is_in_gpm_and_psi_on_an_oilfield_run_and_si_with_units_si() {
    let out = tempfile::tempdir().unwrap();
    let (oil, si) = (out.path().join("oil"), out.path().join("si"));
    common::report_run(
        &[
            "hydraulics",
            "scenarios/well-xx1.toml",
            "--units",
            "oilfield",
        ],
        &oil,
    );
    common::report_run(
        &["hydraulics", "scenarios/well-xx1.toml", "--units", "si"],
        &si,
    );
    let json = common::read_json(&oil.join("hydraulics.json"));
    let (q, spp) = (
        json["flow_rate_m3_s"].as_f64().unwrap(),
        json["spp_Pa"].as_f64().unwrap(),
    );
    let text = page(&oil, "hydraulics.html");
    let (gpm, lps) = unit_pairs(&text, "gpm", "L/s")
        .first()
        .copied()
        .expect("a flow in gpm (L/s)");
    assert!(
        (gpm - q / 3.785411784e-3 * 60.0).abs() <= 0.5,
        "{gpm} gpm for {q} m³/s"
    );
    assert!((lps - q * 1e3).abs() <= 0.05);
    let (psi, _) = unit_pairs(&text, "psi", "MPa")
        .first()
        .copied()
        .expect("a pressure in psi (MPa)");
    assert!(
        (psi - spp / 6894.757).abs() <= 0.5,
        "{psi} psi for SPP {spp} Pa"
    );
    assert!(
        text.contains("MD ft") && text.contains("D or Dh in"),
        "budget headers"
    );
    let text = page(&si, "hydraulics.html");
    assert!(
        unit_pairs(&text, "L/s", "gpm").first().copied().is_some()
            && unit_pairs(&text, "MPa", "psi").first().copied().is_some()
    );
    assert!(
        unit_pairs(&text, "gpm", "L/s").first().copied().is_none(),
        "an SI page leads with L/s"
    );
    assert!(text.contains("MD m") && text.contains("D or Dh mm"));
}

#[test]
fn optimize_page_of_an_oilfield_scenario_is_in_klbf_and_ft_and_si_with_units_si() {
    let out = tempfile::tempdir().unwrap();
    let (oil, si) = (out.path().join("oil"), out.path().join("si"));
    let run = ["optimize", "scenarios/volve-f5.toml", "--budget", "8"];
    common::report_run(&run, &oil);
    common::report_run(&[&run[..], &["--units", "si"]].concat(), &si);
    let json = common::read_json(&oil.join("optimize.json"));
    let best = &json["recommendations"][0];
    let amplitude_n = best["amplitude_N"].as_f64().unwrap();
    // The recommendations table: its first row follows its last header.
    let recommendations = |text: &str| {
        let at = text
            .find("HOT in buckled interval")
            .expect("the recommendations table");
        text[at..].to_string()
    };
    let text = recommendations(&page(&oil, "index.html"));
    let (klbf, kn) = unit_pairs(&text, "klbf", "kN")
        .first()
        .copied()
        .expect("a force in klbf (kN)");
    assert!(
        (klbf - amplitude_n / 4448.2216152605).abs() <= 0.005,
        "{klbf} klbf for {amplitude_n} N"
    );
    assert!((kn - amplitude_n / 1e3).abs() <= 0.05);
    let (ft, m) = unit_pairs(&text, "ft", "m")
        .first()
        .copied()
        .expect("a placement in ft (m)");
    let placement_m = best["placement_m"].as_f64().unwrap();
    assert!((ft - placement_m / 0.3048).abs() <= 0.5 && (m - placement_m).abs() <= 0.5);
    let text = recommendations(&page(&si, "index.html"));
    assert!(
        unit_pairs(&text, "kN", "klbf").first().copied().is_some()
            && unit_pairs(&text, "m", "ft").first().copied().is_some()
    );
    assert!(
        unit_pairs(&text, "klbf", "kN").first().copied().is_none(),
        "an SI page leads with kN"
    );
}

#[test]
fn plan_console_of_an_oilfield_scenario_is_in_ft_and_klbf_and_si_with_units_si() {
    let out = tempfile::tempdir().unwrap();
    let console = |units: &str, dir: &Path| {
        let mut cmd = common::hotadvisor(&common::repo(""));
        cmd.args([
            "plan",
            "scenarios/volve-f5.toml",
            "--no-band",
            "--units",
            units,
        ]);
        let stdout = common::succeed(cmd.arg("--out").arg(dir)).stdout;
        String::from_utf8(stdout).unwrap()
    };
    let (oil, si) = (out.path().join("oil"), out.path().join("si"));
    let text = console("oilfield", &oil);
    let json = common::read_json(&oil.join("plan.json"));
    let depths: Vec<f64> = (json["depths_m"].as_array().unwrap().iter())
        .map(|d| d.as_f64().unwrap())
        .collect();
    let h_min_n = json["h_min_N"].as_f64().unwrap();
    // By the units' definitions: 1 ft = 0.3048 m, 1 klbf = 4448.2216 N.
    let (from_ft, to_ft) = (depths[0] / 0.3048, depths[depths.len() - 1] / 0.3048);
    let section = format!("from {from_ft:.0} ft to {to_ft:.0} ft MD");
    assert!(text.contains(&section), "no `{section}` in {text}");
    let h_min = format!("H_min {:.2} klbf (", h_min_n / 4_448.221_615_260_5);
    assert!(text.contains(&h_min), "no `{h_min}` in {text}");
    assert!(!text.contains(" m MD") && !text.contains(" kN ("), "{text}");
    let text = console("si", &si);
    let h_min = format!("H_min {:.1} kN (", h_min_n / 1e3);
    assert!(text.contains(&h_min) && text.contains(&format!("from {:.0} m to", depths[0])));
}
