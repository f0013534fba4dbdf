//! Integration tests of the report module: charts parse as XML and hold their data, degenerate
//! data never panics, the HTML page is self-contained and well-formed, writes are atomic.
//!
//! Set `REPORT_SVG_DIR=/some/dir` to keep the rendered SVGs/HTML for viewing.

use std::path::Path;

use hotadvisor::output::*;
use hotadvisor::report::*;

/// Keep a copy of a rendered file when `REPORT_SVG_DIR` is set.
fn keep(name: &str, text: &str) {
    if let Ok(dir) = std::env::var("REPORT_SVG_DIR") {
        write_atomic(&Path::new(&dir).join(name), text.as_bytes()).unwrap();
    }
}

/// Parse `svg`, check `<desc>` comes first, and return the desc text.
fn parse_svg(svg: &str) -> (roxmltree::Document<'_>, String) {
    let doc = roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("bad XML: {e}\n{svg}"));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    let first = root.first_element_child().expect("svg has children");
    assert_eq!(first.tag_name().name(), "desc", "<desc> right after <svg>");
    let desc = first.text().unwrap_or("").to_string();
    (doc, desc)
}

/// The `key=value` field of the desc line for series `name`.
fn desc_field(desc: &str, name: &str, key: &str) -> String {
    let prefix = format!("series {name:?} ");
    let line = desc
        .lines()
        .find(|l| l.starts_with(&prefix))
        .unwrap_or_else(|| panic!("no desc line for {name:?} in\n{desc}"));
    line.split_whitespace()
        .find_map(|f| f.strip_prefix(&format!("{key}=")))
        .unwrap_or_else(|| panic!("no {key} in {line}"))
        .to_string()
}

/// Point lists of the polylines stroked with `colour`.
fn polylines(doc: &roxmltree::Document, colour: &str) -> Vec<Vec<(f64, f64)>> {
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(colour))
        .map(|n| {
            n.attribute("points")
                .unwrap_or("")
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

fn count(doc: &roxmltree::Document, tag: &str, attr: &str, value: &str) -> usize {
    doc.descendants()
        .filter(|n| n.has_tag_name(tag) && n.attribute(attr) == Some(value))
        .count()
}

fn all_text(doc: &roxmltree::Document) -> String {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .collect::<Vec<_>>()
        .join("\n")
}

fn sample_chart() -> LineChart {
    let mut c = LineChart::new(
        "Static tension along the string",
        "Measured depth (m)",
        "Tension (kN)",
    );
    let line: Vec<(f64, f64)> = (0..200)
        .map(|i| (i as f64 * 25.0, 300.0 - i as f64 * 1.2))
        .collect();
    let dashed: Vec<(f64, f64)> = (0..50)
        .map(|i| (i as f64 * 100.0, 250.0 - i as f64 * 3.0))
        .collect();
    let points: Vec<(f64, f64)> = (0..30)
        .map(|i| (i as f64 * 160.0, 120.0 + (i as f64).sin() * 30.0))
        .collect();
    let step: Vec<(f64, f64)> = (0..10)
        .map(|i| (i as f64 * 500.0, 50.0 + i as f64 * 8.0))
        .collect();
    c.series = vec![
        Series::line("Tension, tripping out", line),
        Series::new("Tension, sliding", dashed, SeriesStyle::Dashed),
        Series::new("Field data <survey & log>", points, SeriesStyle::Points),
        Series::new("Buckling limit", step, SeriesStyle::Step),
    ];
    c.vertical_markers = vec![
        Marker::new(2450.0, "HOT at 2450 m"),
        Marker::new(4600.0, "Bit"),
    ];
    c.horizontal_markers = vec![Marker::new(100.0, "Pick-up limit")];
    c.shaded_x_ranges = vec![(1900.0, 3100.0, "HOT propagation extent".to_string())];
    c
}

#[test]
fn line_chart_holds_its_series() {
    let c = sample_chart();
    let svg = c.to_svg().unwrap();
    keep("line.svg", &svg);
    let (doc, desc) = parse_svg(&svg);
    let text = all_text(&doc);
    for s in &c.series {
        assert!(text.contains(&s.name), "legend lacks {:?}", s.name);
        assert_eq!(
            desc_field(&desc, &s.name, "points"),
            s.points.len().to_string()
        );
    }
    assert!(text.contains("HOT at 2450 m") && text.contains("Pick-up limit"));
    assert!(text.contains("HOT propagation extent"));
    assert!(text.contains("Measured depth (m)") && text.contains("Tension (kN)"));

    // Solid line: one polyline with every point (the legend swatch has 2).
    let colour = desc_field(&desc, "Tension, tripping out", "colour");
    let lines = polylines(&doc, &colour);
    assert!(
        lines.iter().any(|l| l.len() == 200),
        "{:?}",
        lines.iter().map(Vec::len).collect::<Vec<_>>()
    );
    assert_eq!(desc_field(&desc, "Tension, tripping out", "drawn"), "200");

    // Points: one circle per point plus the legend's.
    let colour = desc_field(&desc, "Field data <survey & log>", "colour");
    assert_eq!(count(&doc, "circle", "fill", &colour), 31);

    // Step: 10 points become 19 vertices.
    let colour = desc_field(&desc, "Buckling limit", "colour");
    assert!(polylines(&doc, &colour).iter().any(|l| l.len() == 19));
    assert_eq!(desc_field(&desc, "Buckling limit", "drawn"), "19");

    // Dashed: drawn as dash segments.
    let colour = desc_field(&desc, "Tension, sliding", "colour");
    assert!(polylines(&doc, &colour).len() > 10);
    assert_eq!(desc_field(&desc, "Tension, sliding", "drawn"), "50");
}

#[test]
fn long_series_are_downsampled_keeping_peaks() {
    let mut c = LineChart::new("Axial vibration", "Time (s)", "Acceleration (m/s²)");
    let mut pts: Vec<(f64, f64)> = (0..100_000)
        .map(|i| (i as f64 * 1e-3, (i as f64 * 0.05).sin()))
        .collect();
    pts[61_234].1 = 100.0;
    c.series = vec![Series::line("a", pts)];
    let svg = c.to_svg().unwrap();
    assert!(svg.len() < 200_000, "svg is {} bytes", svg.len());
    let (doc, desc) = parse_svg(&svg);
    assert_eq!(desc_field(&desc, "a", "points"), "100000");
    let drawn: usize = desc_field(&desc, "a", "drawn").parse().unwrap();
    assert!((3000..=MAX_DRAWN_POINTS).contains(&drawn), "{drawn}");
    let lines = polylines(&doc, &desc_field(&desc, "a", "colour"));
    let main = lines
        .iter()
        .find(|l| l.len() == drawn)
        .expect("main polyline");
    // The spike survives: one vertex far above the ±1 band (near the plot's top).
    let top = main.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    assert!(top < 0.3 * c.height as f64, "spike lost: top pixel {top}");
}

#[test]
fn degenerate_line_charts_never_panic() {
    let cases: Vec<(&str, Vec<(f64, f64)>)> = vec![
        ("empty", vec![]),
        ("one point", vec![(3.0, 4.0)]),
        ("constant", vec![(1.0, 7.0), (2.0, 7.0), (3.0, 7.0)]),
        ("zero everywhere", vec![(0.0, 0.0), (0.0, 0.0)]),
        (
            "nan and inf",
            vec![
                (f64::NAN, 1.0),
                (1.0, f64::INFINITY),
                (2.0, 3.0),
                (f64::NEG_INFINITY, 0.0),
            ],
        ),
        ("all nan", vec![(f64::NAN, f64::NAN)]),
        ("huge", vec![(0.0, 1e300), (1.0, -1e300), (2.0, 1.0)]),
        ("tiny span", vec![(0.0, 1.0), (1.0, 1.0 + 1e-15)]),
    ];
    for style in [
        SeriesStyle::Line,
        SeriesStyle::Dashed,
        SeriesStyle::Points,
        SeriesStyle::Step,
    ] {
        for inverted in [false, true] {
            for (name, pts) in &cases {
                let mut c = LineChart::new(name, "x", "y");
                c.y_inverted = inverted;
                c.series = vec![Series::new(name, pts.clone(), style)];
                c.vertical_markers = vec![Marker::new(f64::NAN, "nan marker")];
                c.shaded_x_ranges = vec![(f64::NAN, 1.0, "nan range".into())];
                let svg = c.to_svg().unwrap();
                if style == SeriesStyle::Line && !inverted {
                    keep(&format!("degenerate-{}.svg", name.replace(' ', "-")), &svg);
                }
                let (_, desc) = parse_svg(&svg);
                assert_eq!(desc_field(&desc, name, "points"), pts.len().to_string());
            }
        }
    }
    // No series at all, odd sizes, control characters in text.
    let mut c = LineChart::new("", "", "");
    c.width = 0;
    c.height = 1;
    let svg = c.to_svg().unwrap();
    let (doc, _) = parse_svg(&svg);
    assert!(all_text(&doc).contains("no data"));
    let mut c = LineChart::new("bell\u{7}", "x\u{0}", "y");
    c.series = vec![Series::line("nul\u{0}name", vec![(0.0, 1.0), (1.0, 2.0)])];
    parse_svg(&c.to_svg().unwrap());
}

#[test]
fn inverted_depth_axis_labels_are_positive_depths() {
    let mut c = LineChart::new("Well path", "Horizontal displacement (m)", "TVD (m)");
    c.y_inverted = true;
    c.series = vec![Series::line(
        "Well",
        (0..=30)
            .map(|i| (i as f64 * 50.0, i as f64 * 100.0))
            .collect(),
    )];
    c.horizontal_markers = vec![Marker::new(1500.0, "Kick-off")];
    let svg = c.to_svg().unwrap();
    keep("inverted.svg", &svg);
    let (doc, desc) = parse_svg(&svg);
    let labels = all_text(&doc);
    assert!(labels.lines().any(|l| l.trim() == "3000"), "{labels}");
    assert!(
        !labels.lines().any(|l| l.trim().starts_with("-3")),
        "{labels}"
    );
    // Depth increases downwards: the last (deepest) point is lowest on the page.
    let line = polylines(&doc, &desc_field(&desc, "Well", "colour"))
        .into_iter()
        .find(|l| l.len() == 31)
        .unwrap();
    assert!(line[30].1 > line[0].1);
}

fn sample_heatmap() -> HeatMap {
    let mut m = HeatMap::new(
        "Drag reduction by HOT placement and amplitude",
        "HOT distance from bit (m)",
        "Pressure-pulse amplitude (bar)",
        "DR (%)",
    );
    m.x = (0..12).map(|i| 300.0 + i as f64 * 150.0).collect();
    m.y = (0..8).map(|i| 5.0 + i as f64 * 5.0).collect();
    m.values =
        m.y.iter()
            .map(|&a| {
                m.x.iter()
                    .map(|&d| {
                        if d > 1600.0 && a > 30.0 {
                            f64::NAN
                        } else {
                            40.0 * (-((d - 1200.0) / 700.0).powi(2)).exp() * a / 40.0
                        }
                    })
                    .collect()
            })
            .collect();
    m.highlight = Some((1200.0, 40.0));
    m
}

#[test]
fn heatmap_holds_its_cells() {
    let m = sample_heatmap();
    let svg = m.to_svg().unwrap();
    keep("heatmap.svg", &svg);
    let (doc, desc) = parse_svg(&svg);
    let nan = m.values.iter().flatten().filter(|v| v.is_nan()).count();
    assert_eq!(nan, 6);
    assert_eq!(desc_field(&desc, "DR (%)", "points"), "96");
    assert_eq!(desc_field(&desc, "DR (%)", "missing"), nan.to_string());
    assert_eq!(desc_field(&desc, "DR (%)", "grid"), "12x8");
    assert!(desc.contains("best x=1200 y=40"));
    // Grey cells plus the legend swatch.
    assert_eq!(count(&doc, "rect", "fill", "#BEBEBE"), nan + 1);
    let rects = doc.descendants().filter(|n| n.has_tag_name("rect")).count();
    assert!(rects >= 96 + 128, "{rects}");
    let text = all_text(&doc);
    assert!(text.contains("DR (%)") && text.contains("infeasible / missing"));
    assert!(text.contains("best: 1200, 40"), "{text}");
}

#[test]
fn degenerate_heatmaps_never_panic() {
    let base = HeatMap::new("t", "x", "y", "v");
    let mut cases = vec![base.clone()];
    let mut one = base.clone();
    one.x = vec![1.0];
    one.y = vec![2.0];
    one.values = vec![vec![3.0]];
    one.highlight = Some((1.0, 2.0));
    cases.push(one);
    let mut all_nan = base.clone();
    all_nan.x = vec![1.0, 2.0];
    all_nan.y = vec![1.0, 2.0];
    all_nan.values = vec![vec![f64::NAN; 2]; 2];
    cases.push(all_nan);
    let mut constant = base.clone();
    constant.x = vec![3.0, 1.0, 2.0, 2.0, f64::NAN];
    constant.y = vec![0.0, 0.0];
    constant.values = vec![vec![5.0; 9], vec![5.0]];
    constant.highlight = Some((f64::NAN, 1e9));
    cases.push(constant);
    for m in cases {
        let svg = m.to_svg().unwrap();
        parse_svg(&svg);
    }
}

#[test]
fn bar_chart_holds_its_groups() {
    let mut b = BarChart::new("Candidate BHAs", "Drag reduction (%)");
    b.x_label = "BHA".into();
    b.categories = vec![
        "A: HOT 1200 m".into(),
        "B: HOT 1800 m".into(),
        "C: no HOT".into(),
    ];
    b.groups = vec![
        ("Flow 1800 L/min".into(), vec![32.5, 41.0, 0.0]),
        ("Flow 2200 L/min".into(), vec![38.0, f64::NAN, 2.5]),
    ];
    b.horizontal_markers = vec![Marker::new(30.0, "Target 30 %")];
    let svg = b.to_svg().unwrap();
    keep("bar.svg", &svg);
    let (doc, desc) = parse_svg(&svg);
    let text = all_text(&doc);
    for c in &b.categories {
        assert!(text.contains(c.as_str()), "{c} in {text}");
    }
    for (name, _) in &b.groups {
        assert!(text.contains(name.as_str()));
        assert_eq!(desc_field(&desc, name, "points"), "3");
    }
    assert_eq!(desc_field(&desc, "Flow 2200 L/min", "finite"), "2");
    let c0 = desc_field(&desc, "Flow 1800 L/min", "colour");
    let c1 = desc_field(&desc, "Flow 2200 L/min", "colour");
    assert_eq!(count(&doc, "rect", "fill", &c0), 3 + 1);
    assert_eq!(count(&doc, "rect", "fill", &c1), 2 + 1);
    assert!(text.contains("n/a") && text.contains("Target 30 %"));
}

#[test]
fn degenerate_bar_charts_never_panic() {
    let mut b = BarChart::new("", "");
    parse_svg(&b.to_svg().unwrap());
    b.categories = vec![
        "only".into(),
        "a much longer category name than fits".into(),
    ];
    parse_svg(&b.to_svg().unwrap());
    b.groups = vec![("neg".into(), vec![-5.0, f64::INFINITY, 3.0])];
    parse_svg(&b.to_svg().unwrap());
    b.groups = vec![("nan".into(), vec![f64::NAN])];
    parse_svg(&b.to_svg().unwrap());
    b.groups = vec![("zero".into(), vec![0.0, 0.0])];
    b.width = 10;
    parse_svg(&b.to_svg().unwrap());
}

#[test]
fn html_report_is_self_contained_and_well_formed() {
    let mut r = HtmlReport::new("Well XX-1 <HOT> & \"agitator\" plan");
    r.heading(2, "Summary");
    r.paragraph("Drag reduction 41 % at 1800 m < 2000 m & more.");
    r.note("Buckling predicted between 3100 m and 3400 m: check WOB.");
    r.key_values(&[
        ("Scenario".into(), "xx1.toml".into()),
        ("Hash".into(), "ab&cd".into()),
    ]);
    r.table(
        &["BHA", "DR (%)"],
        &[
            vec!["A <1>".into(), "32.5".into()],
            vec!["B".into(), "41".into()],
        ],
    );
    r.preformatted("hotadvisor optimize xx1.toml --out reports/");
    let line = sample_chart().to_svg().unwrap();
    r.svg(
        "Tension & limits",
        &format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{line}"),
    );
    r.svg("DR map", &sample_heatmap().to_svg().unwrap());
    let html = r.to_html();
    keep("report.html", &html);
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(!html.contains("<?xml"));
    assert!(
        !html.contains("src=") && !html.contains("href="),
        "external resource"
    );
    for external in ["url(", "@import", "<script", "<link", "<img", "<iframe"] {
        assert!(!html.contains(external), "{external} in page");
    }
    let doc = roxmltree::Document::parse_with_options(
        &html,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .unwrap_or_else(|e| panic!("page is not well-formed: {e}"));
    assert_eq!(doc.root_element().tag_name().name(), "html");
    let svgs = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "svg")
        .count();
    assert_eq!(svgs, 2);
    let texts: Vec<&str> = doc.descendants().filter_map(|n| n.text()).collect();
    assert!(texts.contains(&"Well XX-1 <HOT> & \"agitator\" plan"));
    assert!(texts.contains(&"A <1>") && texts.contains(&"ab&cd"));
    let note = doc
        .descendants()
        .find(|n| n.attribute("class") == Some("note"))
        .expect("note box");
    assert!(note
        .descendants()
        .any(|n| n.text() == Some("Buckling predicted between 3100 m and 3400 m: check WOB.")));
    let num = doc
        .descendants()
        .filter(|n| n.has_tag_name("td") && n.attribute("class") == Some("num"))
        .count();
    assert_eq!(num, 2);
}

/// Files in `dir` (names only), sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn write_atomic_replaces_whole_and_leaves_no_temp() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out/nested/static.csv");
    write_atomic(&path, b"a long first version of the file\n").unwrap();
    write_atomic(&path, b"short\n").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"short\n");
    assert_eq!(listing(path.parent().unwrap()), vec!["static.csv"]);
}

#[test]
fn write_atomic_failures_name_the_path_and_clean_up() {
    let dir = tempfile::tempdir().unwrap();
    // Parent is a regular file (works even as root).
    let blocker = dir.path().join("blocker");
    std::fs::write(&blocker, b"x").unwrap();
    let err = write_atomic(&blocker.join("static.csv"), b"data").unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("blocker/static.csv"), "{msg}");
    assert!(
        msg.contains("check the directory or write the report elsewhere"),
        "{msg}"
    );
    // Target is a directory: the temp file is created, then the rename fails.
    let target = dir.path().join("static.csv");
    std::fs::create_dir(&target).unwrap();
    std::fs::write(target.join("keep"), b"k").unwrap();
    let err = write_atomic(&target, b"data").unwrap_err();
    assert!(err.to_string().contains("cannot write"), "{err}");
    assert_eq!(listing(dir.path()), vec!["blocker", "static.csv"]);
    // No file name at all.
    assert!(write_atomic(Path::new("/"), b"x").is_err());
}

#[test]
fn output_set_commits_all_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("reports/well-xx1");
    let mut set = OutputSet::new();
    set.add(
        "static.csv",
        csv_text(&["md_m", "t_kN"], &[vec![0.0, 1.5]]).into_bytes(),
    );
    set.add(
        "charts/tension.svg",
        sample_chart().to_svg().unwrap().into_bytes(),
    );
    set.add(
        "summary.txt",
        text_table(&["a"], &[vec!["1".into()]]).into_bytes(),
    );
    assert_eq!(
        set.names(),
        vec!["static.csv", "charts/tension.svg", "summary.txt"]
    );
    let written = set.commit(&out).unwrap();
    assert_eq!(written.len(), 3);
    assert_eq!(listing(&out), vec!["charts", "static.csv", "summary.txt"]);
    assert_eq!(listing(&out.join("charts")), vec!["tension.svg"]);
    assert_eq!(
        std::fs::read_to_string(out.join("static.csv")).unwrap(),
        "md_m,t_kN\n0,1.5\n"
    );
}

#[test]
fn output_set_failure_keeps_complete_files_and_names_the_failed_one() {
    let dir = tempfile::tempdir().unwrap();
    let mut set = OutputSet::new();
    set.add("a.csv", b"complete\n".to_vec());
    set.add("a.csv/b.csv", b"cannot exist\n".to_vec());
    let err = set.commit(dir.path()).unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, OutputError::PartialCommit { .. }), "{err:?}");
    assert!(
        msg.contains("a.csv/b.csv") && msg.contains("already written"),
        "{msg}"
    );
    assert_eq!(
        std::fs::read(dir.path().join("a.csv")).unwrap(),
        b"complete\n"
    );
    assert_eq!(listing(dir.path()), vec!["a.csv"]);
    // Bad names are refused before anything is written.
    let mut set = OutputSet::new();
    set.add("first.csv", b"x".to_vec());
    set.add("../escape.csv", b"x".to_vec());
    assert!(matches!(
        set.commit(&dir.path().join("new")),
        Err(OutputError::InvalidFileName { .. })
    ));
    assert!(!dir.path().join("new").exists());
}

#[test]
fn json_written_atomically() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("j/result.json");
    let v = serde_json::json!({"dr": 0.41, "name": "xx1", "x": [1, 2]});
    write_json_to(path.to_str().unwrap(), &v).unwrap();
    let back: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(back, v);
    assert!(write_json_to("", &v).is_err());
}

#[test]
fn csv_round_trips_f64_exactly() {
    let values = [
        0.1 + 0.2,
        std::f64::consts::PI,
        -0.0,
        1e-300,
        f64::MIN_POSITIVE / 3.0,
        f64::MAX,
        -123456789.12345679,
        2.5e21,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut rows: Vec<Vec<f64>> = values.chunks(3).map(|c| c.to_vec()).collect();
    for _ in 0..200 {
        let row = (0..3)
            .map(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                f64::from_bits(seed)
            })
            .collect();
        rows.push(row);
    }
    let text = csv_text(&["a", "b", "c"], &rows);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("a,b,c"));
    for (line, row) in lines.zip(&rows) {
        let parsed: Vec<f64> = line
            .split(',')
            .filter(|f| !f.is_empty())
            .map(|f| f.parse().unwrap())
            .collect();
        assert_eq!(parsed.len(), row.len());
        for (p, v) in parsed.iter().zip(row) {
            if v.is_nan() {
                assert!(p.is_nan());
            } else {
                assert_eq!(p.to_bits(), v.to_bits(), "{v} written as {line}");
            }
        }
    }
}

#[test]
fn text_table_aligns() {
    let t = text_table(
        &["Candidate", "DR (%)", "Max WOB (kN)"],
        &[
            vec!["A".into(), "32.5".into(), "120".into()],
            vec!["B: HOT at 1800 m".into(), "41".into(), "95.25".into()],
        ],
    );
    let lines: Vec<&str> = t.lines().collect();
    assert_eq!(lines.len(), 4);
    assert!(lines[2].ends_with("  32.5           120"), "{t}");
    assert!(lines.iter().all(|l| !l.ends_with(' ')));
}

/// A family of lines shares one legend entry and one colour; each line's end label is drawn
/// at its last point (how a drag chart reads: the friction factor at each line's end).
#[test]
fn a_family_of_lines_has_one_legend_entry_and_end_labels() {
    let mut c = LineChart::new("Roadmap", "Hook load (kN)", "Bit depth (m MD)");
    c.y_inverted = true;
    c.series.push(Series::line(
        "trip out",
        vec![(300.0, 2900.0), (400.0, 3800.0)],
    ));
    for (k, mu) in [0.1, 0.2, 0.3].into_iter().enumerate() {
        let line = Series::new(
            "trip out, open hole μ lines",
            vec![
                (250.0 + 100.0 * k as f64, 2900.0),
                (350.0 + 120.0 * k as f64, 3800.0),
            ],
            SeriesStyle::Dashed,
        )
        .coloured_as(0)
        .labelled_at_end(&format!("{mu}"));
        c.series.push(if k == 0 { line } else { line.unlisted() });
    }
    let svg = c.to_svg().unwrap();
    let (doc, desc) = parse_svg(&svg);
    let text = all_text(&doc);
    assert_eq!(
        text.matches("trip out, open hole μ lines").count(),
        1,
        "one legend entry"
    );
    for mu in ["0.1", "0.2", "0.3"] {
        assert!(
            doc.descendants()
                .any(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(mu)),
            "end label {mu}"
        );
    }
    let colour = desc_field(&desc, "trip out", "colour");
    assert!(!colour.is_empty());
}

/// The boxes `(left, top, right, bottom)` of a chart's reference-line labels: the
/// translucent white rectangles drawn behind them.
fn label_boxes(doc: &roxmltree::Document) -> Vec<(f64, f64, f64, f64)> {
    doc.descendants()
        .filter(|n| {
            n.has_tag_name("rect")
                && n.attribute("fill") == Some("#FFFFFF")
                && n.attribute("opacity") == Some("0.8")
        })
        .map(|n| {
            let g = |a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
            (g("x"), g("y"), g("x") + g("width"), g("y") + g("height"))
        })
        .collect()
}

/// Reference-line labels never overlap: six flow limits crowded at both ends of an SPP
/// chart and a pressure limit near its top each get a place of their own (issue 30: the
/// hydraulics page's limit labels overlapped at the top).
#[test]
fn reference_line_labels_never_overlap() {
    let mut c = LineChart::new("SPP against flow", "Flow rate (L/s)", "SPP (MPa)");
    c.series.push(Series::line(
        "SPP",
        (10..=32)
            .map(|q| (q as f64, 0.02 * (q * q) as f64))
            .collect(),
    ));
    for (at, label) in [
        (15.0, "least flow for hole cleaning 15.0 L/s"),
        (18.0, "tool's least flow 18.0 L/s"),
        (20.0, "motor's least flow 20.0 L/s"),
        (26.0, "flow 26.0 L/s"),
        (28.4, "motor's highest flow 28.4 L/s"),
        (30.0, "tool's highest flow 30.0 L/s"),
    ] {
        c.vertical_markers.push(Marker::new(at, label));
    }
    c.horizontal_markers.push(Marker::new(
        20.0,
        "pressure limit (rated pressure times the safety factor)",
    ));
    let svg = c.to_svg().unwrap();
    keep("crowded-markers.svg", &svg);
    let (doc, _) = parse_svg(&svg);
    let boxes = label_boxes(&doc);
    assert_eq!(boxes.len(), 7, "{boxes:?}");
    for (i, a) in boxes.iter().enumerate() {
        for b in &boxes[i + 1..] {
            let apart = a.2 <= b.0 || b.2 <= a.0 || a.3 <= b.1 || b.3 <= a.1;
            assert!(apart, "labels {a:?} and {b:?} overlap");
        }
    }
}

/// End labels of close lines are stacked, not drawn on each other: three μ lines ending
/// 4 kN apart on a 300 kN axis each get their own row (issue 30: the roadmap's μ labels
/// crowded).
#[test]
fn end_labels_of_close_lines_do_not_overlap() {
    let mut c = LineChart::new("Roadmap", "Hook load (kN)", "Bit depth (m MD)");
    c.y_inverted = true;
    for (k, mu) in [0.1, 0.2, 0.3].into_iter().enumerate() {
        c.series.push(
            Series::new(
                "trip out, open hole μ lines",
                vec![
                    (100.0 + 4.0 * k as f64, 2900.0),
                    (400.0 + 4.0 * k as f64, 3800.0),
                ],
                SeriesStyle::Dashed,
            )
            .labelled_at_end(&format!("μ {mu}")),
        );
    }
    let svg = c.to_svg().unwrap();
    let (doc, _) = parse_svg(&svg);
    let labels: Vec<(f64, f64, f64)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text") && n.text().is_some_and(|t| t.trim().starts_with("μ ")))
        .map(|n| {
            let g = |a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
            (g("x"), g("y"), g("font-size"))
        })
        .collect();
    assert_eq!(labels.len(), 3);
    for (i, a) in labels.iter().enumerate() {
        for b in &labels[i + 1..] {
            // "μ 0.1" is about 5 characters of 0.6 em: closer than that across, they
            // must be a line apart.
            let width = 5.0 * 0.6 * a.2;
            assert!(
                (a.0 - b.0).abs() >= width || (a.1 - b.1).abs() >= a.2,
                "end labels at {a:?} and {b:?} overlap"
            );
        }
    }
}

/// A legend that finds no free corner goes below the plot and leaves the axes on the data:
/// a roadmap's hook-load axis stays within 5 % of its lines (issue 30: the legend pushed it
/// to about 1800 kN).
#[test]
fn a_legend_without_a_free_corner_does_not_widen_the_axis() {
    let mut c = LineChart::new("Roadmap", "Hook load (kN)", "Bit depth (m MD)");
    c.y_inverted = true;
    c.x_bounds = Some((0.0, f64::INFINITY));
    for k in 0..10 {
        let shift = 40.0 * k as f64;
        c.series.push(Series::line(
            &format!("operation number {k} with a long legend name"),
            vec![
                (200.0 + shift, 2900.0),
                (900.0 - shift, 3300.0),
                (300.0 + shift, 3778.0),
            ],
        ));
    }
    let svg = c.to_svg().unwrap();
    keep("legend-below.svg", &svg);
    let (doc, desc) = parse_svg(&svg);
    let axis_x: Vec<f64> = desc
        .lines()
        .find(|l| l.starts_with("axis x "))
        .unwrap()
        .split_whitespace()
        .filter_map(|w| w.split_once('=').and_then(|(_, v)| v.parse().ok()))
        .collect();
    // The lines span 200..900 kN: the axis is that span padded by 5 % (165..935).
    assert!(
        (axis_x[0] - 165.0).abs() < 1e-9 && (axis_x[1] - 935.0).abs() < 1e-9,
        "{axis_x:?}"
    );
    let text = all_text(&doc);
    for k in 0..10 {
        assert!(text.contains(&format!("operation number {k} with a long legend name")));
    }
    let height: f64 = doc
        .root_element()
        .attribute("height")
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        height > 500.0,
        "the legend band makes the chart taller: {height}"
    );
}
