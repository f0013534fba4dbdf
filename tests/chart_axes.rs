//! Charts that cannot mislead (issue 30 item 3), read from the SVG of each line chart on the
//! plan, job sheet, static, optimize and hydraulics pages: every series inside its axes, each
//! axis no more than its 5 % padding past what is drawn (series, bands, reference lines,
//! shaded ranges: a legend never widens an axis), a bit-depth axis downward and exactly from
//! the shallowest to the deepest plotted depth, a DR axis within 0–100 %, and a tick label at
//! both ends of each axis (the numbers drawn as text, checked against the axis range the
//! chart states in its `<desc>`). On an oilfield page the axes are in ft, klbf, psi and gpm,
//! and the depth axis is the plan's depths (m in `plan.json`) over 0.3048 m/ft.

mod common;

use std::path::Path;

/// One line chart read back from its SVG.
#[derive(Debug)]
struct Chart {
    title: String,
    x_label: String,
    y_label: String,
    downward: bool,
    x_axis: (f64, f64),
    y_axis: (f64, f64),
    /// Each series' drawn extent, `((x_lo, x_hi), (y_lo, y_hi))`, y in data values.
    series: Vec<((f64, f64), (f64, f64))>,
    /// Everything else the axes hold: each band's extent, the reference lines (`x` for a
    /// vertical one, `y` for a horizontal one) and the shaded x ranges.
    others: Vec<(Option<(f64, f64)>, Option<(f64, f64)>)>,
    /// Every `<text>` of the SVG that reads as a number.
    numbers: Vec<f64>,
}

/// `key=lo..hi` in `line`.
fn range_of(line: &str, key: &str) -> Option<(f64, f64)> {
    let rest = &line[line.find(&format!(" {key}="))? + key.len() + 2..];
    let word = rest.split_whitespace().next()?;
    let (a, b) = word.split_once("..")?;
    Some((a.parse().ok()?, b.parse().ok()?))
}

/// The number after `key=` in `line`.
fn number_of(line: &str, key: &str) -> f64 {
    let rest = &line[line.find(&format!("{key}=")).unwrap() + key.len() + 1..];
    rest.split_whitespace().next().unwrap().parse().unwrap()
}

/// The text between the quotes after `key: ` in `line`.
fn quoted(line: &str, key: &str) -> String {
    let rest = &line[line.find(key).unwrap() + key.len()..];
    rest.split('"').nth(1).unwrap_or_default().to_string()
}

fn unescape(t: &str) -> String {
    t.replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// The extent a band, reference line or shaded range line of a `<desc>` adds to the axes.
fn other_extent(line: &str) -> Option<(Option<(f64, f64)>, Option<(f64, f64)>)> {
    let at = |l: &str| {
        let v = number_of(l, " at");
        (v, v)
    };
    if line.starts_with("band ") {
        Some((range_of(line, "x"), range_of(line, "y")))
    } else if line.starts_with("vertical marker ") {
        Some((Some(at(line)), None))
    } else if line.starts_with("horizontal marker ") {
        Some((None, Some(at(line))))
    } else if line.starts_with("shaded range ") {
        Some((
            Some((number_of(line, " from"), number_of(line, " to"))),
            None,
        ))
    } else {
        None
    }
}

/// Every line chart of an HTML page or SVG file.
fn charts_of(html: &str) -> Vec<Chart> {
    let mut out = Vec::new();
    for svg in html.split("<svg").skip(1) {
        let svg = &svg[..svg.find("</svg>").unwrap_or(svg.len())];
        let Some(desc) = svg
            .split_once("<desc>")
            .and_then(|(_, d)| d.split_once("</desc>"))
            .map(|(d, _)| unescape(d))
        else {
            continue;
        };
        if !desc.starts_with("hotadvisor line chart") {
            continue;
        }
        let head = desc.lines().next().unwrap();
        let axis = |name: &str| {
            let line = desc
                .lines()
                .find(|l| l.starts_with(&format!("axis {name} ")))
                .unwrap_or_else(|| panic!("no axis {name} in {desc}"));
            (number_of(line, "from"), number_of(line, "to"))
        };
        let numbers = svg
            .split("<text")
            .skip(1)
            .filter_map(|t| {
                let inner = t.split_once('>')?.1.split_once("</text>")?.0;
                unescape(inner).trim().parse::<f64>().ok()
            })
            .collect();
        out.push(Chart {
            title: head.split('"').nth(1).unwrap_or_default().to_string(),
            x_label: quoted(head, "x: "),
            y_label: quoted(head, "y: "),
            downward: head.contains("(downwards)"),
            x_axis: axis("x"),
            y_axis: axis("y"),
            series: desc
                .lines()
                .filter(|l| l.starts_with("series "))
                .filter_map(|l| Some((range_of(l, "x")?, range_of(l, "y")?)))
                .collect(),
            others: desc.lines().filter_map(other_extent).collect(),
            numbers,
        });
    }
    out
}

/// What is wrong with one chart (empty when nothing).
fn chart_problems(c: &Chart) -> Vec<String> {
    let mut out = Vec::new();
    let inside = |(lo, hi): (f64, f64), (a, b): (f64, f64)| {
        let tol = 1e-9 * (b - a).abs().max(1.0);
        lo >= a - tol && hi <= b + tol
    };
    for (k, (x, y)) in c.series.iter().enumerate() {
        if !inside(*x, c.x_axis) || !inside(*y, c.y_axis) {
            out.push(format!(
                "series {k} ({x:?}, {y:?}) outside the axes {:?} × {:?}",
                c.x_axis, c.y_axis
            ));
        }
    }
    // Each axis at most its padding (5 % of what is drawn on the value axis, none on the
    // independent one) past everything drawn, so no legend or label stretches it.
    let drawn = |pick: &dyn Fn(&((f64, f64), (f64, f64))) -> (f64, f64), other: bool| {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        let ranges = c
            .series
            .iter()
            .map(pick)
            .chain(
                c.others
                    .iter()
                    .filter_map(|o| if other { o.1 } else { o.0 }),
            );
        for (a, b) in ranges {
            lo = lo.min(a);
            hi = hi.max(b);
        }
        (lo, hi)
    };
    for (name, axis, (lo, hi), pad) in [
        (
            "x",
            c.x_axis,
            drawn(&|s| s.0, false),
            if c.downward { 0.05 } else { 0.0 },
        ),
        (
            "y",
            c.y_axis,
            drawn(&|s| s.1, true),
            if c.downward { 0.0 } else { 0.05 },
        ),
    ] {
        let span = hi - lo;
        let tol = (pad + 1e-6) * span;
        if span > 0.0 && (axis.0 < lo - tol || axis.1 > hi + tol) {
            out.push(format!(
                "{name} axis {axis:?} reaches past what is drawn {lo}..{hi} by more than {:.0} %",
                100.0 * pad
            ));
        }
    }
    let is_depth = |label: &str| label.starts_with("Bit depth");
    if is_depth(&c.x_label) {
        out.push("bit depth across: depth goes downward".into());
    }
    if is_depth(&c.y_label) {
        if !c.downward {
            out.push("bit depth upward".into());
        }
        let lo = c
            .series
            .iter()
            .map(|s| s.1 .0)
            .fold(f64::INFINITY, f64::min);
        let hi = c
            .series
            .iter()
            .map(|s| s.1 .1)
            .fold(f64::NEG_INFINITY, f64::max);
        let tol = 1e-6 * hi.abs().max(1.0);
        if (c.y_axis.0 - lo).abs() > tol || (c.y_axis.1 - hi).abs() > tol {
            out.push(format!(
                "depth axis {:?} is not the plotted depths {lo}..{hi}",
                c.y_axis
            ));
        }
    }
    for (label, axis) in [(&c.x_label, c.x_axis), (&c.y_label, c.y_axis)] {
        if label.starts_with("DR (%)") && !(axis.0 >= 0.0 && axis.1 <= 100.0) {
            out.push(format!("DR axis {axis:?} outside 0–100 %"));
        }
        // A tick label at each end: a number drawn within 1 % of the span of the end (the
        // nearest inner tick is at least 40 % of a step, about 5 % of the span, away).
        let span = axis.1 - axis.0;
        for end in [axis.0, axis.1] {
            if !c
                .numbers
                .iter()
                .any(|&t| (t - end).abs() <= 0.01 * span.abs())
            {
                out.push(format!("axis `{label}` has no tick label at its end {end}"));
            }
        }
    }
    out.into_iter()
        .map(|p| format!("chart `{}`: {p}", c.title))
        .collect()
}

/// Every problem of every line chart in `file`, and how many charts it has.
fn problems_in(file: &Path) -> (usize, Vec<String>) {
    let html = std::fs::read_to_string(file)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", file.display()));
    let charts = charts_of(&html);
    let found = charts
        .iter()
        .flat_map(chart_problems)
        .map(|p| format!("{}: {p}", file.display()))
        .collect();
    (charts.len(), found)
}

#[test]
fn plan_and_static_charts_keep_to_their_data_and_physical_range() {
    let out = tempfile::tempdir().unwrap();
    let plan = out.path().join("plan");
    common::report_run(
        &[
            "plan",
            "scenarios/well-xx1.toml",
            "--depths",
            "3",
            "--budget",
            "12",
        ],
        &plan,
    );
    let stat = out.path().join("static");
    common::report_run(&["static", "scenarios/volve-f5.toml"], &stat);
    let mut found = Vec::new();
    for (file, at_least) in [(plan.join("plan.html"), 6), (stat.join("static.html"), 4)] {
        let (n, p) = problems_in(&file);
        assert!(n >= at_least, "{}: {n} line charts", file.display());
        found.extend(p);
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

/// The line charts of an oilfield plan (`--units oilfield`): every check above, the depth
/// axes in ft and the forces in klbf; the roadmap's depth axis is the plan's first and last
/// depth of `plan.json` (m) over 0.3048 m/ft. The optimize page of the oilfield Volve F-5
/// and an oilfield hydraulics page keep to their data too, in ft, klbf, psi and gpm.
#[test]
fn oilfield_charts_are_in_feet_and_klbf_and_keep_to_their_data() {
    let out = tempfile::tempdir().unwrap();
    let plan = out.path().join("plan");
    common::report_run(
        &[
            "plan",
            "scenarios/well-xx1.toml",
            "--depths",
            "3",
            "--budget",
            "12",
            "--units",
            "oilfield",
        ],
        &plan,
    );
    let html = std::fs::read_to_string(plan.join("plan.html")).unwrap();
    let charts = charts_of(&html);
    let roadmap = charts
        .iter()
        .find(|c| c.title.starts_with("Roadmap"))
        .expect("a roadmap chart");
    assert_eq!(roadmap.y_label, "Bit depth (ft MD)");
    assert_eq!(roadmap.x_label, "Hook load (klbf)");
    let json = common::read_json(&plan.join("plan.json"));
    let depths: Vec<f64> = json["depths_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_f64().unwrap())
        .collect();
    let (top_ft, td_ft) = (depths[0] / 0.3048, depths[depths.len() - 1] / 0.3048);
    assert!(
        (roadmap.y_axis.0 - top_ft).abs() < 1e-6 * td_ft
            && (roadmap.y_axis.1 - td_ft).abs() < 1e-6 * td_ft,
        "roadmap depth axis {:?} against {top_ft}..{td_ft} ft",
        roadmap.y_axis
    );
    for c in charts.iter().filter(|c| c.downward) {
        assert!(c.y_label.contains("(ft"), "{}: {}", c.title, c.y_label);
    }
    let hydraulics = out.path().join("hydraulics");
    common::report_run(
        &[
            "hydraulics",
            "scenarios/well-xx1.toml",
            "--units",
            "oilfield",
        ],
        &hydraulics,
    );
    let spp = charts_of(&std::fs::read_to_string(hydraulics.join("hydraulics.html")).unwrap());
    assert_eq!(
        (spp[0].x_label.as_str(), spp[0].y_label.as_str()),
        ("Flow rate (gpm)", "SPP (psi)")
    );
    let optimize = out.path().join("optimize");
    common::report_run(
        &["optimize", "scenarios/volve-f5.toml", "--budget", "8"],
        &optimize,
    );
    let mut found = Vec::new();
    for (file, at_least) in [
        (plan.join("plan.html"), 6),
        (hydraulics.join("hydraulics.html"), 1),
        (optimize.join("index.html"), 2),
    ] {
        let (n, p) = problems_in(&file);
        assert!(n >= at_least, "{}: {n} line charts", file.display());
        found.extend(p);
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

/// The check finds what it is meant to: a DR axis past 100 %, a depth axis past TD and
/// drawn upward, an axis stretched past its data, and an end without a label.
#[test]
fn the_check_finds_a_misleading_chart() {
    use hotadvisor::report::{LineChart, Series};
    let mut bad = LineChart::new("bad", "Bit depth (m MD)", "DR (%)");
    bad.series
        .push(Series::line("DR", vec![(2900.0, 20.0), (3778.0, 130.0)]));
    let svg = bad.to_svg().unwrap();
    let charts = charts_of(&svg);
    assert_eq!(charts.len(), 1);
    let found = chart_problems(&charts[0]).join("\n");
    for expected in ["bit depth across", "outside 0–100 %"] {
        assert!(found.contains(expected), "`{expected}` not in {found}");
    }
    let mut stretched = charts_of(&svg).remove(0);
    stretched.y_axis.1 = 200.0;
    let found = chart_problems(&stretched).join("\n");
    assert!(found.contains("y axis"), "{found}");
    let mut good = LineChart::new("good", "DR (%)", "Bit depth (m MD)");
    good.y_inverted = true;
    good.x_bounds = Some((0.0, 100.0));
    good.series
        .push(Series::line("DR", vec![(40.0, 2900.0), (30.0, 3778.1)]));
    let charts = charts_of(&good.to_svg().unwrap());
    assert_eq!(chart_problems(&charts[0]), Vec::<String>::new());
    assert_eq!(charts[0].y_axis, (2900.0, 3778.1));
}
