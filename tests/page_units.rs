//! Units follow the scenario on every page (issue 30 item 2): an oilfield scenario's
//! optimize page and an oilfield hydraulics page show ft, klbf, psi and gpm first with SI
//! beside, and `--units si` turns the same pages to SI first. Each shown number is checked
//! against the JSON's SI value by the unit's definition (1 lbf = 4.4482216152605 N,
//! 1 ft = 0.3048 m, 1 psi = 6894.757 Pa, 1 gal = 3.785411784 L), not against earlier output.

mod common;

use std::path::Path;

/// The page's text with its tags removed (cells and values as a reader sees them).
fn text_of(html: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in html
        .split("<svg")
        .map(|p| p.split_once("</svg>").map_or(p, |x| x.1))
        .collect::<String>()
        .chars()
    {
        match c {
            '<' => in_tag = true,
            '>' => {
                in_tag = false;
                out.push(' ');
            }
            _ if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.replace("&nbsp;", " ")
        .replace("&#160;", " ")
        .replace("&amp;", "&")
}

/// The numbers `a` and `b` of the first `<a> <unit_a> (<b> <unit_b>)` in `text`.
fn pair(text: &str, unit_a: &str, unit_b: &str) -> Option<(f64, f64)> {
    let words: Vec<&str> = text.split_whitespace().collect();
    words.windows(4).find_map(|w| {
        let b = w[2].strip_prefix('(')?;
        let unit = w[3].strip_suffix(')').or_else(|| w[3].strip_suffix("),"))?;
        (w[1] == unit_a && unit == unit_b)
            .then(|| Some((w[0].parse().ok()?, b.parse().ok()?)))
            .flatten()
    })
}

fn page(dir: &Path, file: &str) -> String {
    text_of(&std::fs::read_to_string(dir.join(file)).unwrap())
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
    let (gpm, lps) = pair(&text, "gpm", "L/s").expect("a flow in gpm (L/s)");
    assert!(
        (gpm - q / 3.785411784e-3 * 60.0).abs() <= 0.5,
        "{gpm} gpm for {q} m³/s"
    );
    assert!((lps - q * 1e3).abs() <= 0.05);
    let (psi, _) = pair(&text, "psi", "MPa").expect("a pressure in psi (MPa)");
    assert!(
        (psi - spp / 6894.757).abs() <= 0.5,
        "{psi} psi for SPP {spp} Pa"
    );
    assert!(
        text.contains("MD ft") && text.contains("D or Dh in"),
        "budget headers"
    );
    let text = page(&si, "hydraulics.html");
    assert!(pair(&text, "L/s", "gpm").is_some() && pair(&text, "MPa", "psi").is_some());
    assert!(
        pair(&text, "gpm", "L/s").is_none(),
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
    let (klbf, kn) = pair(&text, "klbf", "kN").expect("a force in klbf (kN)");
    assert!(
        (klbf - amplitude_n / 4448.2216152605).abs() <= 0.005,
        "{klbf} klbf for {amplitude_n} N"
    );
    assert!((kn - amplitude_n / 1e3).abs() <= 0.05);
    let (ft, m) = pair(&text, "ft", "m").expect("a placement in ft (m)");
    let placement_m = best["placement_m"].as_f64().unwrap();
    assert!((ft - placement_m / 0.3048).abs() <= 0.5 && (m - placement_m).abs() <= 0.5);
    let text = recommendations(&page(&si, "index.html"));
    assert!(pair(&text, "kN", "klbf").is_some() && pair(&text, "m", "ft").is_some());
    assert!(
        pair(&text, "klbf", "kN").is_none(),
        "an SI page leads with kN"
    );
}
