//! What the report pages show a drilling engineer: the best point of the DR map sits on its
//! own feasible cell, the buckling column holds `no` or an interval, the BHA comparison says
//! what each candidate changes and draws each string, and every page carries the print
//! stylesheet and the job header. (tests/browser.rs checks the same pages in a browser.)

mod common;

use common::*;
use hotadvisor::analysis::tool_checks;
use hotadvisor::job::JobContext;
use hotadvisor::optimize::{optimize, DrMap, OptimizeOptions};
use hotadvisor::pages::tool_words::buckling_cell;
use hotadvisor::scenario::Scenario;
use hotadvisor::units::UnitSystem;
use std::sync::atomic::AtomicBool;

/// The value of the map cell that contains `(placement_m, amplitude_n)`: cell edges lie
/// half-way between neighbouring centres, so it is the cell of the nearest centre on each axis.
fn cell_at(map: &DrMap, placement_m: f64, amplitude_n: f64) -> f64 {
    let nearest = |axis: &[f64], v: f64| {
        (0..axis.len())
            .min_by(|&a, &b| (axis[a] - v).abs().total_cmp(&(axis[b] - v).abs()))
            .unwrap()
    };
    let (placements, amplitudes, values) = map;
    values[nearest(amplitudes, amplitude_n)][nearest(placements, placement_m)]
}

#[test]
fn the_best_point_sits_on_its_own_feasible_cell_of_both_dr_maps() {
    let scenario = well_xx1();
    let r = optimize(
        &scenario,
        OptimizeOptions {
            budget: 40,
            robust: false,
            report_extras: true,
            search: hotadvisor::optimize::SearchMode::Full,
        },
        &JobContext::quiet(&AtomicBool::new(false)),
    )
    .unwrap();
    let best = &r.recommendations[0].candidate;
    let (d, a) = (best.setting.placement_m, best.setting.amplitude_n);
    let whole = r.dr_map.as_ref().expect("whole-box map");
    let near = r.dr_map_near_best.as_ref().expect("map near the best");
    for (name, map) in [("whole box", whole), ("near the best", near)] {
        let v = cell_at(map, d, a);
        assert!(
            v.is_finite(),
            "{name}: the best's cell is infeasible (grey)"
        );
        assert!(
            (v - best.metrics.drag_reduction).abs() < 1e-12,
            "{name}: the best's cell shows DR {v}, the best has {}",
            best.metrics.drag_reduction
        );
    }
    // The whole-box map spans the search box; the near map is finer and lies around the best.
    let o = &scenario.optimize;
    let spacing = |axis: &[f64]| {
        axis.windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    };
    assert!(whole.0.first().unwrap() - o.placement_m.0 < 5.0 + 1e-9);
    assert!(o.placement_m.1 - whole.0.last().unwrap() < 5.0 + 1e-9);
    let coarse_step = (o.placement_m.1 - o.placement_m.0) / 7.0;
    assert!(spacing(&near.0) < coarse_step / 4.0, "{:?}", near.0);
    assert!(near
        .0
        .iter()
        .all(|p| (p - d).abs() <= coarse_step / 2.0 + 5.0));
    assert!(near.0.len() >= 5 && near.1.len() >= 2);
}

#[test]
fn the_buckling_column_holds_no_or_the_interval_and_the_sentences_go_below() {
    // A real buckled placement: the hwdp-216 candidate with the HOT at 620 m from the bit
    // sits in the sinusoidally buckled lateral (the comparison's note says so).
    let file = Scenario::from_path(&repo("scenarios/well-xx1-bhas.toml")).unwrap();
    let (_, hwdp) = file
        .cases()
        .into_iter()
        .find(|(n, _)| n == "hwdp-216")
        .unwrap();
    let spec = hotadvisor::dynamics::RunSpec::reduced(&hwdp);
    let at = |d: f64| {
        let setting = hotadvisor::scenario::HotSetting::single(20e3, 15.0, d);
        tool_checks(&hwdp, &spec, &setting, None).unwrap()
    };
    let buckled = at(620.0);
    let interval = buckled.tools[0]
        .buckling
        .interval
        .expect("620 m is in a buckled interval");
    assert_eq!(
        buckling_cell(Some(&buckled), UnitSystem::Si),
        format!(
            "sinusoidal {:.0}–{:.0} m MD",
            interval.top_md_m, interval.bottom_md_m
        )
    );
    // The same interval on an oilfield page, by hand: 1 ft = 0.3048 m.
    assert_eq!(
        buckling_cell(Some(&buckled), UnitSystem::Oilfield),
        format!(
            "sinusoidal {:.0}–{:.0} ft MD",
            interval.top_md_m / 0.3048,
            interval.bottom_md_m / 0.3048
        )
    );
    let free = at(100.0);
    assert!(free.tools[0].buckling.interval.is_none());
    assert_eq!(buckling_cell(Some(&free), UnitSystem::Oilfield), "no");

    // On the optimize page: every cell of the column is `no` or an interval, one sentence
    // per recommendation below the table.
    let dir = tempfile::tempdir().unwrap();
    report_run(
        &[
            "optimize",
            "scenarios/well-xx1.toml",
            "--budget",
            "24",
            "--no-extras",
        ],
        dir.path(),
    );
    let html = std::fs::read_to_string(dir.path().join("index.html")).unwrap();
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("optimize.json")).unwrap()).unwrap();
    let recs = json["recommendations"].as_array().unwrap();
    assert!(!recs.is_empty());
    let table = &html[html.find("<th scope=\"col\">rank</th>").unwrap()..];
    let table = &table[..table.find("</table>").unwrap()];
    let cells: Vec<&str> = table
        .split("<tr>")
        .skip(1)
        .filter_map(|row| row.rsplit("<td").next())
        .filter_map(|cell| cell.split('>').nth(1))
        .filter_map(|cell| cell.strip_suffix("</td"))
        .collect();
    assert_eq!(cells.len(), recs.len(), "{table}");
    for (cell, rec) in cells.iter().zip(recs) {
        let ok = *cell == "no" || is_interval(cell);
        assert!(ok, "buckling cell `{cell}`");
        assert_eq!(*cell == "no", rec["buckled_interval_md_m"].is_null());
    }
    for rank in 1..=recs.len() {
        assert!(
            html.contains(&format!("<li>Rank {rank}: HOT at ")),
            "no sentence for rank {rank}"
        );
    }
    assert!(
        !table.contains("from the bit"),
        "sentences stay out of the table"
    );
}

/// `sinusoidal 2880–3233 m MD` or `helical …`.
fn is_interval(cell: &str) -> bool {
    let Some((kind, rest)) = cell.split_once(' ') else {
        return false;
    };
    let Some(range) = rest.strip_suffix(" m MD") else {
        return false;
    };
    let Some((a, b)) = range.split_once('–') else {
        return false;
    };
    matches!(kind, "sinusoidal" | "helical")
        && matches!((a.parse::<f64>(), b.parse::<f64>()), (Ok(a), Ok(b)) if a < b)
}

/// compare.html and compare.json of the reference well's candidates, at one HOT setting (a
/// quick run).
fn compare_page() -> (String, serde_json::Value) {
    let dir = tempfile::tempdir().unwrap();
    report_run(
        &[
            "compare",
            "scenarios/well-xx1-bhas.toml",
            "--at",
            "amplitude=20kN,frequency=15,placement=400",
        ],
        dir.path(),
    );
    let json = std::fs::read(dir.path().join("compare.json")).unwrap();
    (
        std::fs::read_to_string(dir.path().join("compare.html")).unwrap(),
        serde_json::from_slice(&json).unwrap(),
    )
}

#[test]
fn the_comparison_lists_what_each_candidate_changes_and_draws_each_string() {
    let (html, json) = compare_page();
    // In the JSON, in SI: the heavier HOT's 4 m → 5.5 m and 70 → 95 kg/m, each variant listed.
    assert_eq!(json["base_case"], "well-xx1-bhas");
    let changes = &json["changes_from_base"];
    for case in ["hwdp-216", "short-dp-below-hot", "heavier-hot"] {
        assert!(!changes[case].as_array().unwrap().is_empty(), "{case}");
    }
    let heavier = changes["heavier-hot"].as_array().unwrap();
    let change = |field: &str| {
        heavier
            .iter()
            .find(|d| d["section"] == 5 && d["field"] == field)
            .map(|d| {
                (
                    d["base_value"].as_f64().unwrap(),
                    d["candidate_value"].as_f64().unwrap(),
                )
            })
    };
    assert_eq!(change("length_m"), Some((4.0, 5.5)));
    assert_eq!(change("linear_mass_kg_per_m"), Some((70.0, 95.0)));
    // The changes the scenario file's [[variant]] tables make, as table rows.
    let row = |cells: &[&str]| {
        let tds: String = cells
            .iter()
            .map(|c| {
                let class = if c.starts_with(|ch: char| ch.is_ascii_digit()) {
                    " class=\"num\""
                } else {
                    ""
                };
                let c = if class.is_empty() {
                    c.to_string()
                } else {
                    c.replace(" m", "&#160;m")
                        .replace(" ft", "&#160;ft")
                        .replace(" kg", "&#160;kg")
                        .replace(" kN", "&#160;kN")
                        .replace(" klbf", "&#160;klbf")
                };
                format!("<td{class}>{c}</td>")
            })
            .collect();
        format!("<tr>{tds}</tr>")
    };
    for expected in [
        [
            "hwdp-216",
            "section 7 (HWDP)",
            "length",
            "108.0 m (354 ft)",
            "216.0 m (709 ft)",
        ],
        [
            "short-dp-below-hot",
            "section 4 (DP below HOT)",
            "length",
            "135.0 m (443 ft)",
            "90.0 m (295 ft)",
        ],
        [
            "heavier-hot",
            "section 5 (HOT)",
            "length",
            "4.0 m (13 ft)",
            "5.5 m (18 ft)",
        ],
        [
            "heavier-hot",
            "section 5 (HOT)",
            "linear mass",
            "70.0 kg/m",
            "95.0 kg/m",
        ],
        [
            "heavier-hot",
            "hot",
            "amplitude",
            "20.0 kN (4.50 klbf)",
            "25.0 kN (5.62 klbf)",
        ],
    ] {
        assert!(html.contains(&row(&expected)), "no row {expected:?}");
    }
    // The top section absorbs the length change of hwdp-216: 1839.8 − 108 = 1731.8 m.
    assert!(html.contains(&row(&[
        "hwdp-216",
        "section 8 (DP 114.3 to surface)",
        "length",
        "1839.8 m (6036 ft)",
        "1731.8 m (5682 ft)",
    ])));
    // The buckling column of the side-by-side table is short; the sentences go below it.
    for case in [
        "well-xx1-bhas",
        "hwdp-216",
        "short-dp-below-hot",
        "heavier-hot",
    ] {
        assert!(
            html.contains(&format!("<li>{case}: HOT at 400 m from the bit (")),
            "no buckling sentence for {case}"
        );
    }
    let side_by_side = &html[html
        .find("<th scope=\"col\">HOT in buckled interval</th>")
        .unwrap()..];
    let side_by_side = &side_by_side[..side_by_side.find("</table>").unwrap()];
    assert!(!side_by_side.contains("from the bit"), "{side_by_side}");
    // The base case is not listed against itself.
    assert!(!html.contains("<tr><td>well-xx1-bhas</td><td>section"));

    // One strip per case, each with its HOT where the comparison put it (400 m from the bit),
    // the whole string reaching the surface (bit at 3778.1 m MD).
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    let doc = roxmltree::Document::parse_with_options(&html, options).unwrap();
    let strips: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("svg"))
        .filter(|svg| {
            svg.children()
                .find(|c| c.has_tag_name("desc"))
                .and_then(|d| d.text())
                .is_some_and(|t| t.starts_with("hotadvisor BHA strip"))
        })
        .collect();
    assert_eq!(strips.len(), 4, "one strip per case");
    for svg in strips {
        let desc = svg
            .children()
            .find(|c| c.has_tag_name("desc"))
            .and_then(|d| d.text())
            .unwrap();
        let hot_line = desc
            .lines()
            .find(|l| l.contains("kind=Hot"))
            .expect("the HOT is drawn");
        assert!(hot_line.contains("from_bit_m=400 "), "{hot_line}");
        let hot_boxes = svg
            .descendants()
            .filter(|n| n.attribute("class") == Some("hot"))
            .count();
        assert_eq!(
            hot_boxes, 1,
            "the HOT is highlighted once in the magnified row"
        );
        let string_m: f64 = desc
            .split("string_m=")
            .nth(1)
            .and_then(|t| t.split_whitespace().next())
            .and_then(|t| t.parse().ok())
            .unwrap();
        assert!((string_m - 3778.1).abs() < 1e-6, "{string_m}");
    }
}

#[test]
fn every_page_prints_as_a_job_document() {
    let (html, _) = compare_page();
    let dir = tempfile::tempdir().unwrap();
    report_run(&["static", "scenarios/well-xx1.toml"], dir.path());
    report_run(
        &["simulate", "scenarios/well-xx1.toml", "--duration", "2"],
        dir.path(),
    );
    let pages = [
        ("well-xx1-bhas", html),
        (
            "well-xx1",
            std::fs::read_to_string(dir.path().join("static.html")).unwrap(),
        ),
        (
            "well-xx1",
            std::fs::read_to_string(dir.path().join("simulate.html")).unwrap(),
        ),
    ];
    for (scenario, page) in pages {
        for rule in [
            "@media print",
            "size: A4",
            "h2 { font-size: 13pt; break-before: page;",
            "tr, figure, .note, pre, table.kv { break-inside: avoid; }",
            "thead { display: table-header-group; }",
            "@top-left { content: ",
            "counter(pages)",
        ] {
            assert!(page.contains(rule), "{scenario}: no `{rule}`");
        }
        let header = &page[page.find("<header class=\"job\">").expect("job header")..];
        let header = &header[..header.find("</header>").unwrap()];
        let tail = format!("scenario {scenario} · ");
        let date = &header[header.find(&tail).unwrap() + tail.len()..];
        let date = &date[..date.find('<').unwrap()];
        let parts: Vec<&str> = date.split('-').collect();
        assert!(
            parts.len() == 3
                && parts.iter().map(|p| p.len()).collect::<Vec<_>>() == [4, 2, 2]
                && parts.iter().all(|p| p.parse::<u32>().is_ok()),
            "date `{date}`"
        );
    }
}
