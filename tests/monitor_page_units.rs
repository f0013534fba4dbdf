//! The monitor's page in the display units and in words (issue 30 items 1, 2, 7): on F-4 with
//! `--units oilfield` the page's hook loads and depths are klbf and ft first with SI beside,
//! with the scenario's own units (SI) kN and m first, and no state, kind or operation reads
//! as a snake_case identifier. The numbers are checked against the alarm's SI values in
//! `alarms.jsonl` and the log's own bit depth, converted by the units' definitions
//! (1 lbf = 4.4482216152605 N, 1 ft = 0.3048 m), not against earlier output.

mod common;

use common::page_text::{code_in_text, page_text, Charts};
use common::{hotadvisor, repo, shared_data_dir, succeed};
use std::path::Path;

const F4: &str = "scenarios/volve-f4-tubing-on-dp.toml";
const LBF_N: f64 = 4.448_221_615_260_5;
const FOOT_M: f64 = 0.3048;

/// Runs the monitor on F-4's WITSML log into `out` (with `--units units` when given); returns
/// the page's visible text and the alarms written.
fn monitor_f4(out: &Path, units: Option<&str>) -> (String, Vec<serde_json::Value>, String) {
    let mut cmd = hotadvisor(&repo(""));
    if let Some(u) = units {
        cmd.args(["--units", u]);
    }
    cmd.arg("monitor")
        .arg(F4)
        .arg("--log")
        .arg(shared_data_dir().join("volve-witsml/f4"))
        .arg("--out")
        .arg(out);
    let console = String::from_utf8_lossy(&succeed(&mut cmd).stdout).into_owned();
    let html = std::fs::read_to_string(out.join("monitor.html")).unwrap();
    let alarms = std::fs::read_to_string(out.join("alarms.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    (page_text(&html, Charts::Kept), alarms, console)
}

/// The first outside-band pick-up or slack-off alarm: its hook load (N) and bit depth (m).
fn band_alarm(alarms: &[serde_json::Value]) -> (f64, f64) {
    let a = alarms
        .iter()
        .find(|a| a["kind"] == "outside_band")
        .expect("F-4 raises outside-band alarms");
    (
        a["value"].as_f64().unwrap(),
        a["bit_md_m"].as_f64().unwrap(),
    )
}

#[test]
fn f4_with_units_oilfield_is_in_klbf_and_ft_with_si_beside_and_in_words() {
    let tmp = tempfile::tempdir().unwrap();
    let (text, alarms, console) = monitor_f4(tmp.path(), Some("oilfield"));
    let (value_n, bit_md_m) = band_alarm(&alarms);
    // The alarm's hook load by hand: N / 4448.2216 = klbf, N / 1000 = kN.
    let force = format!(
        "{:.2} klbf ({:.1} kN)",
        value_n / (1e3 * LBF_N),
        value_n / 1e3
    );
    assert!(text.contains(&force), "no `{force}` on the page");
    // Its bit depth in the alarm table: m / 0.3048 = ft, whole feet and metres.
    let depth = format!("{:.0} ft ({:.0} m)", bit_md_m / FOOT_M, bit_md_m);
    assert!(text.contains(&depth), "no `{depth}` on the page");
    // The charts' axes and the alarm's kind in words.
    assert!(text.contains("Bit depth (ft MD)") && text.contains("Hook load (klbf)"));
    assert!(text.contains("outside the expected band") && text.contains("in slips"));
    // The JSON keeps its names and SI.
    assert!(alarms
        .iter()
        .all(|a| a["kind"].as_str().is_some_and(|k| !k.contains(' '))));
    assert!(alarms[0]["reason"].as_str().unwrap().contains(" kN ("));
    let code = code_in_text(&text);
    assert!(code.is_empty(), "code on the page: {code:?}");
    // The console's plan updates are in feet too.
    assert!(
        console.contains("ft MD") && !console.contains("m MD"),
        "{console}"
    );
}

#[test]
fn f4_in_its_own_si_units_is_in_kn_and_m_first() {
    let tmp = tempfile::tempdir().unwrap();
    let (text, alarms, _) = monitor_f4(tmp.path(), None);
    let (value_n, bit_md_m) = band_alarm(&alarms);
    let force = format!(
        "{:.1} kN ({:.2} klbf)",
        value_n / 1e3,
        value_n / (1e3 * LBF_N)
    );
    assert!(text.contains(&force), "no `{force}` on the page");
    let depth = format!("{:.0} m ({:.0} ft)", bit_md_m, bit_md_m / FOOT_M);
    assert!(text.contains(&depth), "no `{depth}` on the page");
    assert!(text.contains("Bit depth (m MD)") && text.contains("Hook load (kN)"));
    assert!(
        !text.contains("klbf ("),
        "an oilfield number first on an SI page"
    );
    let code = code_in_text(&text);
    assert!(code.is_empty(), "code on the page: {code:?}");
}
