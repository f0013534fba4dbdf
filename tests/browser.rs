//! The report a person reads, checked in a real browser: every HTML page the tool writes is
//! loaded in headless Chromium (Debian's `chromium`, installed by `.ci/run`) and must load
//! without a console error, draw every chart, keep every table inside the page's content
//! column of a 1280-px window, and carry print rules. Each page is saved as a screenshot
//! (`<name>.png`, 1280 px wide, the whole page) and printed to PDF (`<name>.pdf`, A4) under
//! `target/tmp/browser-check/`.
//!
//! Ignored (listed as such in the test summary) where `build.rs` finds no Chromium, unless
//! `HOTADVISOR_REQUIRE_TOOLS` names `chromium`: then a missing Chromium fails the tests.

mod common;

use common::page_text::code_in_text;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// One page to check: a name (screenshot and folder name), the command line that writes it
/// (scenario paths relative to the repository; `--out` is added) and the page file it writes.
struct Page {
    name: &'static str,
    args: &'static [&'static str],
    file: &'static str,
}

/// Every HTML page the tool writes, each from a quick run. A new page is one more row.
const PAGES: &[Page] = &[
    Page {
        name: "optimize",
        args: &["optimize", "scenarios/well-xx1.toml", "--budget", "40"],
        file: "index.html",
    },
    Page {
        name: "optimize-two-tools",
        args: &[
            "optimize",
            "scenarios/well-xx1.toml",
            "--tools",
            "2",
            "--budget",
            "12",
        ],
        file: "index.html",
    },
    Page {
        name: "plan-two-tools",
        args: &[
            "plan",
            "scenarios/well-xx1.toml",
            "--tools",
            "2",
            "--depths",
            "2",
            "--budget",
            "8",
            "--no-band",
        ],
        file: "plan.html",
    },
    Page {
        name: "compare",
        args: &["compare", "scenarios/well-xx1-bhas.toml", "--budget", "8"],
        file: "compare.html",
    },
    Page {
        name: "static",
        args: &["static", "scenarios/well-xx1.toml"],
        file: "static.html",
    },
    Page {
        name: "static-stiff",
        args: &["static", "scenarios/well-xx1.toml", "--statics", "stiff"],
        file: "static.html",
    },
    Page {
        name: "plan",
        args: &[
            "plan",
            "scenarios/well-xx1.toml",
            "--depths",
            "3",
            "--budget",
            "12",
        ],
        file: "plan.html",
    },
    Page {
        name: "job-sheet",
        args: &[
            "plan",
            "scenarios/well-xx1.toml",
            "--depths",
            "3",
            "--budget",
            "12",
            "--units",
            "oilfield",
        ],
        file: "job-sheet.html",
    },
    Page {
        name: "calibrate-friction-factor",
        args: &[
            "calibrate",
            "friction-factor",
            "scenarios/volve-f4-tubing-on-dp.toml",
            "--measured",
            "../shared/data/volve-witsml/f4/log-gwdtime-1.xml",
            "../shared/data/volve-witsml/f4/log-gwdtime-2.xml",
            "../shared/data/volve-witsml/f4/log-gwdtime-3.xml",
            "../shared/data/volve-witsml/f4/log-gwdtime-4.xml",
            "--segments",
            "2,3,4,5,6",
            "--fit-block-weight",
        ],
        file: "calibrate-friction-factor.html",
    },
    Page {
        name: "hydraulics",
        args: &["hydraulics", "scenarios/well-xx1.toml"],
        file: "hydraulics.html",
    },
    Page {
        name: "simulate",
        args: &["simulate", "scenarios/well-xx1.toml", "--duration", "4"],
        file: "simulate.html",
    },
];

/// What the first screen of a page must name (MODEL.md Section 13 and issue 30 item 1): the
/// tool, its flow, where it goes, what it gives, the DR, the SPP, what limits it, the margin
/// gained and what to watch on the weight indicator.
const PLAN_FIRST_SCREEN: &[&str] = &[
    "tool",
    "flow rate",
    "placement from the bit",
    "what that flow gives",
    "drag reduction",
    "standpipe pressure",
    "what limits it",
    "slide margin gained at TD",
    "what to watch",
];

/// The pages whose first screen must hold [`PLAN_FIRST_SCREEN`].
const FIRST_SCREEN_PAGES: &[&str] = &["plan", "plan-two-tools", "job-sheet"];

/// The browser window width the pages must fit (px).
const WINDOW_WIDTH_PX: f64 = 1280.0;
/// Longest one Chromium run may take before it counts as hung.
const BROWSER_TIMEOUT: Duration = Duration::from_secs(90);
/// The script injected into a copy of each page to measure it (see its header).
const MEASURE_JS: &str = include_str!("browser/measure.js");
/// The element the script writes its JSON into.
const RESULT_TAG: &str = "<pre id=\"hotadvisor-browser-check\">";

/// Chromium: `$HOTADVISOR_CHROMIUM`, Debian's `/usr/bin/chromium`, or `chromium` /
/// `chromium-browser` on the PATH.
fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("HOTADVISOR_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::iter::once(PathBuf::from("/usr/bin/chromium"))
        .chain(std::env::split_paths(&path).flat_map(|dir| {
            ["chromium", "chromium-browser"]
                .into_iter()
                .map(move |name| dir.join(name))
        }))
        .find(|p| p.is_file())
}

/// Run Chromium headless on `url` with `extra` flags and a fresh profile; kill it after
/// [`BROWSER_TIMEOUT`]. The background-networking flags keep it from dialling out (the
/// network is closed here and connection errors would slow it down).
fn browse(chromium: &Path, url: &str, extra: &[String]) -> Output {
    let profile = tempfile::tempdir().unwrap();
    let mut child = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(extra)
        .arg(url)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {}: {e}", chromium.display()));
    // Drain both pipes while waiting: a dumped DOM fills a pipe buffer long before the end.
    let drain = |pipe: Option<Box<dyn std::io::Read + Send>>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut p) = pipe {
                p.read_to_end(&mut bytes).ok();
            }
            bytes
        })
    };
    let stdout = drain(child.stdout.take().map(|p| Box::new(p) as _));
    let stderr = drain(child.stderr.take().map(|p| Box::new(p) as _));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > BROWSER_TIMEOUT {
            child.kill().ok();
            panic!(
                "{} hung on {url} for {BROWSER_TIMEOUT:?}",
                chromium.display()
            );
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let out = Output {
        status,
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
    };
    assert!(
        out.status.success(),
        "{} {extra:?} {url} failed: {}",
        chromium.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Console messages Chromium logged for the page (the pages have no scripts of their own,
/// so any message is a problem: a parse error, a blocked resource, a deprecation).
fn console_lines(stderr: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(stderr)
        .lines()
        .filter(|l| l.contains(":CONSOLE"))
        .map(str::to_string)
        .collect()
}

/// The page with the measuring script first in `<head>`.
fn instrumented(html: &str) -> String {
    let at = html.find("<head>").expect("page has a <head>") + "<head>".len();
    format!(
        "{}\n<script>\n{MEASURE_JS}</script>\n{}",
        &html[..at],
        &html[at..]
    )
}

/// The measurements the script wrote into the dumped DOM.
fn measurements(dom: &str) -> serde_json::Value {
    let start = dom
        .rfind(RESULT_TAG)
        .unwrap_or_else(|| panic!("the measuring script left no result in the DOM:\n{dom}"))
        + RESULT_TAG.len();
    let end = start + dom[start..].find("</pre>").unwrap();
    let text = dom[start..end]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&nbsp;", "\u{a0}")
        .replace("&amp;", "&");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("bad measurement JSON ({e}): {text}"))
}

/// What is wrong with the text a reader sees on `name` (every block closed): code words
/// anywhere, and on a page with a first screen, a missing line of it.
fn text_problems(name: &str, m: &serde_json::Value) -> Vec<String> {
    let visible = m["visible_text"].as_str().unwrap_or_default();
    let mut out: Vec<String> = code_in_text(visible)
        .into_iter()
        .map(|w| format!("visible text shows `{w}`"))
        .collect();
    if FIRST_SCREEN_PAGES.contains(&name) {
        let first = m["first_screen_text"].as_str().unwrap_or_default();
        for line in PLAN_FIRST_SCREEN {
            if !first.contains(line) {
                out.push(format!("the first screen has no `{line}` line: {first:?}"));
            }
        }
    }
    out
}

/// How many pages a PDF that Chromium printed has (its `/Type /Page` objects).
fn pdf_pages(pdf: &[u8]) -> usize {
    let text = String::from_utf8_lossy(pdf);
    text.matches("/Type /Page").count() - text.matches("/Type /Pages").count()
}

/// What is wrong with one measured page (empty when nothing).
fn problems(m: &serde_json::Value) -> Vec<String> {
    let num = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let mut out = Vec::new();
    for e in m["errors"].as_array().unwrap() {
        out.push(format!("console: {}", e.as_str().unwrap_or_default()));
    }
    if m["print_rules"] != true {
        out.push("no @media print rules".into());
    }
    let viewport = num(&m["viewport_px"]);
    let content_right = num(&m["content_right_px"]);
    if num(&m["page_width_px"]) > viewport + 0.5 {
        out.push(format!(
            "the page scrolls sideways: {} px wide in a {viewport} px viewport",
            m["page_width_px"]
        ));
    }
    let tables = m["tables"].as_array().unwrap();
    if tables.is_empty() {
        out.push("no table".into());
    }
    for t in tables {
        let (right, width) = (num(&t["right_px"]), num(&t["width_px"]));
        if !(width <= WINDOW_WIDTH_PX && right <= content_right + 1.0) {
            out.push(format!(
                "table starting with `{}` is {width:.0} px wide and ends at {right:.0} px, past the content column's right edge at {content_right:.0} px",
                t["first_header"].as_str().unwrap_or_default()
            ));
        }
    }
    let charts = m["charts"].as_array().unwrap();
    if charts.is_empty() {
        out.push("no chart".into());
    }
    for c in charts {
        let title = c["title"].as_str().unwrap_or_default();
        let (w, h) = (num(&c["width_px"]), num(&c["height_px"]));
        let listed = c["series_listed"].as_u64().unwrap();
        let drawn = if listed > 0 {
            c["series_drawn"].as_u64().unwrap()
        } else {
            c["colours_drawn"].as_u64().unwrap()
        };
        if !(w >= 200.0 && h >= 60.0) {
            out.push(format!("chart `{title}` renders {w:.0}×{h:.0} px"));
        }
        if c["no_data_label"] == true || drawn == 0 {
            out.push(format!(
                "chart `{title}` renders empty (no data label: {}, {listed} series listed, {drawn} drawn)",
                c["no_data_label"]
            ));
        }
        if w > content_right {
            out.push(format!("chart `{title}` is {w:.0} px wide"));
        }
    }
    out
}

/// Write the page with its command, then check it in the browser.
fn check_page(chromium: &Path, page: &Page, out: &Path) -> Vec<String> {
    let dir = out.join(page.name);
    common::report_run(page.args, &dir);
    check_html(chromium, page.name, &dir.join(page.file), out)
        .into_iter()
        .map(|p| format!("{} ({}): {p}", page.name, page.file))
        .collect()
}

/// Measure the page `file`, screenshot it to `out/<name>.png` and print it to
/// `out/<name>.pdf`; return its problems.
fn check_html(chromium: &Path, name: &str, file: &Path, out: &Path) -> Vec<String> {
    let html = std::fs::read_to_string(file)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", file.display()));
    let probe = file.with_file_name(format!("{name}-browser-check.html"));
    std::fs::write(&probe, instrumented(&html)).unwrap();
    let measured = browse(
        chromium,
        &format!("file://{}", probe.display()),
        &[
            format!("--window-size={WINDOW_WIDTH_PX},1000"),
            "--virtual-time-budget=10000".into(),
            "--dump-dom".into(),
        ],
    );
    let m = measurements(&String::from_utf8_lossy(&measured.stdout));
    let mut found = problems(&m);
    found.extend(text_problems(name, &m));
    let url = format!("file://{}", file.display());
    let height = m["page_height_px"]
        .as_f64()
        .unwrap_or(1000.0)
        .clamp(600.0, 30000.0);
    let png = out.join(format!("{name}.png"));
    let shot = browse(
        chromium,
        &url,
        &[
            format!("--window-size={WINDOW_WIDTH_PX},{}", height.ceil()),
            format!("--screenshot={}", png.display()),
        ],
    );
    let pdf = out.join(format!("{name}.pdf"));
    browse(
        chromium,
        &url,
        &[
            "--no-pdf-header-footer".into(),
            format!("--print-to-pdf={}", pdf.display()),
        ],
    );
    for stderr in [&measured.stderr, &shot.stderr] {
        found.extend(
            console_lines(stderr)
                .into_iter()
                .map(|l| format!("console: {l}")),
        );
    }
    if !std::fs::read(&png)
        .unwrap_or_default()
        .starts_with(b"\x89PNG")
    {
        found.push(format!("no screenshot at {}", png.display()));
    }
    let printed = std::fs::read(&pdf).unwrap_or_default();
    if !printed.starts_with(b"%PDF") {
        found.push(format!("no PDF at {}", pdf.display()));
    } else if name == "job-sheet" && pdf_pages(&printed) != 1 {
        found.push(format!(
            "the job sheet prints on {} A4 pages, not one ({})",
            pdf_pages(&printed),
            pdf.display()
        ));
    }
    found
}

/// The browser's output folder, emptied.
fn fresh_output(sub: &str) -> PathBuf {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(sub);
    std::fs::remove_dir_all(&out).ok();
    std::fs::create_dir_all(&out).unwrap();
    out
}

/// Chromium; a failure where none is found. The test is marked ignored where `build.rs` found
/// no Chromium (cfg `no_chromium`), so it reaches here without one only when
/// `HOTADVISOR_REQUIRE_TOOLS` names `chromium` (as `.ci/run` does): then it must fail.
fn chromium_required(test: &str) -> PathBuf {
    chromium().unwrap_or_else(|| {
        panic!(
            "{test} (tests/browser.rs): no Chromium found ($HOTADVISOR_CHROMIUM, \
             /usr/bin/chromium, chromium on PATH) and HOTADVISOR_REQUIRE_TOOLS requires it. \
             Install Debian's `chromium` package (.ci/run does)."
        )
    })
}

#[test]
#[cfg_attr(
    no_chromium,
    ignore = "chromium not installed: apt-get install chromium"
)]
fn every_page_loads_cleanly_draws_its_charts_and_fits_the_window() {
    let chromium = chromium_required("browser check of every page");
    let out = fresh_output("browser-check");
    let found: Vec<String> = PAGES
        .iter()
        .flat_map(|page| check_page(&chromium, page, &out))
        .collect();
    assert!(
        found.is_empty(),
        "{} problem(s) in the browser (screenshots in {}):\n{}",
        found.len(),
        out.display(),
        found.join("\n")
    );
}

/// The check itself finds what it is meant to find: on a page with an empty chart, a table
/// wider than the window, a script error and no print rules, each is reported.
#[test]
#[cfg_attr(
    no_chromium,
    ignore = "chromium not installed: apt-get install chromium"
)]
fn the_check_reports_an_empty_chart_a_wide_table_and_a_console_error() {
    use hotadvisor::report::{HtmlReport, LineChart, Series};
    let chromium = chromium_required("browser check's own test");
    let out = fresh_output("browser-check-broken");
    let mut page = HtmlReport::new("A broken page");
    let wide: Vec<String> = (0..40).map(|i| format!("{:.3}", 1e6 + i as f64)).collect();
    let headers: Vec<&str> = (0..40).map(|_| "value").collect();
    page.table(&headers, &[wide]);
    let mut empty = LineChart::new("Nothing to draw", "x", "y");
    empty
        .series
        .push(Series::line("all NaN", vec![(f64::NAN, f64::NAN); 3]));
    page.svg("an empty chart", &empty.to_svg().unwrap());
    let mut drawn = LineChart::new("A drawn line", "x", "y");
    drawn.series.push(Series::line(
        "ramp",
        (0..10).map(|i| (i as f64, i as f64)).collect(),
    ));
    page.svg("a drawn chart", &drawn.to_svg().unwrap());
    let html = page
        .to_html()
        .replace(
            "</main>",
            "<script>console.error('broken on purpose'); undefinedFunction();</script></main>",
        )
        .replace("@media print", "@media speech");
    let file = out.join("broken.html");
    std::fs::write(&file, html).unwrap();
    let found = check_html(&chromium, "broken", &file, &out).join("\n");
    for expected in [
        "table starting with `value`",
        "chart `Nothing to draw` renders empty",
        "console.error: broken on purpose",
        "undefinedFunction is not defined",
        "no @media print rules",
    ] {
        assert!(found.contains(expected), "`{expected}` not in:\n{found}");
    }
    assert!(!found.contains("A drawn line"), "{found}");
}

/// The text check finds code in visible text and only there.
#[test]
fn code_words_are_found_in_text() {
    assert_eq!(
        code_in_text("the `agitator` at hole_cleaning_flow, DR NaN %, well-xx1 and H_min"),
        vec!["`agitator`", "hole_cleaning_flow", "NaN", "H_min"]
    );
    assert!(code_in_text(
        "trip out, 3.5 kN, μ 0.25, well-xx1.toml, _ alone, set dynamics.element_length."
    )
    .is_empty());
}
