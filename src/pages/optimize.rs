//! The placement report of `hotadvisor optimize`: `index.html` (self-contained, SVGs
//! inline) and `optimize.json`.

use super::simulate::{amplitude_chart, friction_chart, time_chart};
use super::wording;
use super::Page;
use crate::buckling::PlacementBuckling;
use crate::optimize::{DrMap, OptimizeResult, Recommendation};
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::report::{HeatMap, LineChart, Marker, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use serde_json::{json, Value};

fn kn(n: f64) -> String {
    format!("{:.1} kN ({:.2} klbf)", n / 1e3, n / 4448.221615)
}

fn pct(x: f64) -> String {
    if x.is_finite() {
        format!("{:.1} %", 100.0 * x)
    } else {
        "–".into()
    }
}

fn margin(x: f64) -> String {
    if x.is_infinite() {
        "no strong mode".into()
    } else {
        pct(x)
    }
}

/// The short buckling cell of a recommendation: `no`, or the buckled interval the HOT sits
/// in, e.g. `sinusoidal 2880–3233 m MD` (`–` when the placement could not be assessed).
/// The sentence behind it is in [`buckling_details`].
pub fn buckling_cell(buckling: Option<&PlacementBuckling>) -> String {
    match buckling {
        None => "–".into(),
        Some(b) => match &b.interval {
            None => "no".into(),
            Some(i) => format!(
                "{} {:.0}–{:.0} m MD",
                i.kind.name(),
                i.top_md_m,
                i.bottom_md_m
            ),
        },
    }
}

/// One sentence per recommendation on where its HOT sits against the buckled intervals.
pub fn buckling_details(recommendations: &[Recommendation]) -> Vec<String> {
    recommendations
        .iter()
        .map(|r| match &r.buckling {
            Some(b) => format!("Rank {}: {}.", r.rank, b.describe()),
            None => format!(
                "Rank {}: the string with the HOT at this placement could not be assessed for buckling.",
                r.rank
            ),
        })
        .collect()
}

/// Table rows of the recommendations (shared by the terminal and the HTML page).
pub fn recommendation_rows(recommendations: &[Recommendation]) -> Vec<Vec<String>> {
    recommendations
        .iter()
        .map(|r| {
            let c = &r.candidate;
            vec![
                r.rank.to_string(),
                kn(c.setting.amplitude_n),
                format!("{:.2} Hz", c.setting.frequency_hz),
                placements_cell(&c.setting),
                pct(c.metrics.drag_reduction),
                r.uncertainty.as_ref().map_or("–".into(), |u| {
                    format!(
                        "{:.1}–{:.1} %",
                        100.0 * u.drag_reduction_min,
                        100.0 * u.drag_reduction_max
                    )
                }),
                format!("{:.0} m", c.metrics.propagation_m),
                format!("{:.3}", c.metrics.wob_fluctuation_ratio),
                margin(c.resonance.margin),
                format!("{:+.1} kN", c.metrics.hook_load_change_n() / 1e3),
                buckling_cell(r.buckling.as_ref()),
            ]
        })
        .collect()
}

/// Each tool's distance from the bit, `330 m (1083 ft)` or `110 + 560 m (361 + 1837 ft)`.
pub fn placements_cell(setting: &crate::scenario::HotSetting) -> String {
    let d = setting.placements_m();
    let join = |f: &dyn Fn(f64) -> String| d.iter().map(|&x| f(x)).collect::<Vec<_>>().join(" + ");
    format!(
        "{} m ({} ft)",
        join(&|x| format!("{x:.0}")),
        join(&|x| format!("{:.0}", x / 0.3048))
    )
}

/// The several-tools keys of a recommendation's JSON (MODEL.md Section 15): `placements_m`,
/// `phases`, `objective`, `versus_single`; nothing for one tool.
pub fn several_tools_json(
    candidate: &super::super::optimize::Candidate,
    versus: Option<&crate::optimize::versus_single::VersusSingle>,
) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    if candidate.placements_m.len() > 1 {
        m.insert("placements_m".into(), json!(candidate.placements_m));
        m.insert("phases".into(), json!(candidate.phases));
        m.insert("objective".into(), json!(candidate.objective));
        m.insert("versus_single".into(), json!(versus));
    }
    m
}

/// Column headers of [`recommendation_rows`].
pub const RECOMMENDATION_HEADERS: [&str; 11] = [
    "rank",
    "amplitude",
    "frequency",
    "HOT from bit",
    "DR",
    "DR range (unknowns)",
    "propagation",
    "WOB fluct.",
    "resonance margin",
    "hook-load change",
    "HOT in buckled interval",
];

/// Each flow-searched recommendation's pressure budget and constraints (MODEL.md Section 14).
fn hydraulics_sections(page: &mut crate::report::HtmlReport, recommendations: &[Recommendation]) {
    use super::hydraulics as h;
    for rec in recommendations {
        let (Some(analysis), Some(flow)) = (&rec.hydraulics, &rec.candidate.flow) else {
            continue;
        };
        page.heading(
            2,
            &format!(
                "Recommendation {}: pressure budget ({}, {})",
                rec.rank,
                flow.tool,
                crate::units::format_flow_rate(flow.flow_rate_m3_s)
            ),
        );
        page.table(&["quantity", "value"], &h::summary_rows(analysis));
        page.table(&h::BUDGET_HEADERS, &h::budget_rows(analysis));
        page.table(
            &h::CONSTRAINT_HEADERS,
            &h::constraint_rows(&analysis.constraints),
        );
    }
}

/// Rows of what the extra tools buy, per recommendation (MODEL.md Section 15).
pub fn versus_single_rows(recommendations: &[Recommendation]) -> Vec<Vec<String>> {
    recommendations
        .iter()
        .filter_map(|r| r.versus_single.as_ref().map(|v| (r, v)))
        .map(|(r, v)| {
            vec![
                r.rank.to_string(),
                placements_cell(&r.candidate.setting),
                pct(v.drag_reduction),
                format!("{:.0} m", v.placement_m),
                pct(v.drag_reduction_single),
                format!(
                    "{:+.1} pp",
                    100.0 * (v.drag_reduction - v.drag_reduction_single)
                ),
                v.extra_pressure_drop_pa.map_or("–".into(), |p| {
                    format!("{:.2} MPa ({:.0} psi)", p / 1e6, p / 6894.757)
                }),
            ]
        })
        .collect()
}

/// Headers of [`versus_single_rows`].
pub const VERSUS_SINGLE_HEADERS: [&str; 7] = [
    "rank",
    "tools from bit",
    "DR (tools)",
    "best single tool at the same flow",
    "DR (single)",
    "gain",
    "extra pressure drop",
];

/// Rows of each relative phase of a candidate: phase, DR, WOB fluctuation, zones, merges.
pub fn phase_rows(phases: &[crate::optimize::phases::PhaseOutcome]) -> Vec<Vec<String>> {
    phases
        .iter()
        .map(|p| {
            vec![
                p.relative_phase_rad.degrees(),
                pct(p.drag_reduction),
                format!("{:.3}", p.wob_fluctuation),
                p.zones
                    .iter()
                    .map(|z| {
                        format!(
                            "tool {}: {:.0}–{:.0} m MD",
                            z.tool, z.top_md_m, z.bottom_md_m
                        )
                    })
                    .collect::<Vec<_>>()
                    .join("; "),
                match p.zones_merge.as_slice() {
                    [] => "separate".into(),
                    m => m
                        .iter()
                        .map(|z| {
                            format!(
                                "tools {}–{} at {:.0} m MD",
                                z.lower_tool,
                                z.lower_tool + 1,
                                z.md_m
                            )
                        })
                        .collect::<Vec<_>>()
                        .join("; "),
                },
            ]
        })
        .collect()
}

/// Headers of [`phase_rows`].
pub const PHASE_HEADERS: [&str; 5] = ["relative phase", "DR", "WOB fluct.", "zones", "zones merge"];

/// The heading and note a page's several-tools section opens with (MODEL.md Section 15):
/// the phases run (`where_run`, e.g. ` at every depth`), the objective and what is left out.
pub(super) fn several_tools_intro(
    page: &mut crate::report::HtmlReport,
    several: &crate::optimize::versus_single::SeveralTools,
    where_run: &str,
) {
    page.heading(
        2,
        &format!(
            "{} tools: relative phase and what the extra tools buy",
            several.tools
        ),
    );
    page.note(&format!(
        "Each candidate is run at {} relative phases of the tools{where_run}; DR is their {} ({}). Every constraint holds at every phase. Left out: {}.",
        several.phase_set_rad.len(),
        several.objective.name(),
        if several.objective == crate::scenario::PhaseObjective::Mean {
            "what tools whose phase drifts give over time"
        } else {
            "the worst phase"
        },
        several.left_out
    ));
}

/// The diagnostic's sentence (MODEL.md Section 15), `at` where it was run (e.g. ` at TD`).
pub(super) fn diagnostic_paragraph(
    page: &mut crate::report::HtmlReport,
    d: &crate::optimize::versus_single::Diagnostic,
    at: &str,
) {
    page.paragraph(&format!(
        "Diagnostic{at} (not optimised): with tool 2 running {:.0} % faster, so the phase drifts through the run, DR is {} against the phase mean {}.",
        100.0 * (d.frequency_ratio - 1.0),
        pct(d.drag_reduction),
        pct(d.drag_reduction_phase_mean)
    ));
}

/// The several-tools section of the page: what is left out, what the tools buy, the best's
/// phases and the diagnostic (MODEL.md Section 15).
fn several_tools_section(
    page: &mut crate::report::HtmlReport,
    scenario: &Scenario,
    r: &OptimizeResult,
) {
    let Some(several) = &r.several else {
        return;
    };
    several_tools_intro(page, several, "");
    let rows = versus_single_rows(&r.recommendations);
    if !rows.is_empty() {
        page.table(&VERSUS_SINGLE_HEADERS, &rows);
    }
    if let Some(best) = r.recommendations.first() {
        let placements = best.candidate.setting.placements_m();
        let sections = super::bha_strip::string_as_run(scenario, &placements);
        let top = placements.iter().copied().fold(0.0, f64::max);
        page.svg(
            &format!(
                "The string with the tools at {} from the bit",
                placements_cell(&best.candidate.setting)
            ),
            &crate::pages::bha_strip_svg(
                "The string from the bit, each HOT where the best recommendation runs it",
                &sections,
                1.5 * top + 50.0,
            ),
        );
        page.heading(3, "The best recommendation at each relative phase");
        page.table(&PHASE_HEADERS, &phase_rows(&best.candidate.phases));
    }
    if let Some(d) = &several.diagnostic {
        diagnostic_paragraph(page, d, "");
    }
}

/// The JSON export of an optimization.
pub fn optimize_json(scenario: &Scenario, r: &OptimizeResult) -> Value {
    let recs: Vec<Value> = r
        .recommendations
        .iter()
        .map(|rec| {
            let c = &rec.candidate;
            let mut v = json!({
                "rank": rec.rank,
                "amplitude_N": c.setting.amplitude_n,
                "frequency_Hz": c.setting.frequency_hz,
                "placement_m": c.setting.placement_m,
                "drag_reduction": c.metrics.drag_reduction,
                "drag_reduction_min": rec.uncertainty.as_ref().map(|u| u.drag_reduction_min),
                "drag_reduction_max": rec.uncertainty.as_ref().map(|u| u.drag_reduction_max),
                "uncertainty_variants": rec.uncertainty.as_ref().map(|u| &u.variants),
                "unknowns_sensitivity": rec.uncertainty.as_ref().map(|u| &u.sensitivity),
                "propagation_length_m": c.metrics.propagation_m,
                "propagation_above_m": c.metrics.propagation_above_m,
                "propagation_below_m": c.metrics.propagation_below_m,
                "wob_fluctuation_ratio": c.metrics.wob_fluctuation_ratio,
                "resonance_margin": if c.resonance.margin.is_finite() { json!(c.resonance.margin) } else { Value::Null },
                "nearest_strong_mode_Hz": c.resonance.nearest_mode_hz,
                "hook_load_change_N": c.metrics.hook_load_change_n(),
                "wob_gain_N": c.wob_gain_n,
                "buckling": rec.buckling.as_ref().map(|b| b.describe()),
                "buckled_interval_md_m": rec.buckling.as_ref().and_then(|b| b.interval.as_ref()).map(|i| [i.top_md_m, i.bottom_md_m]),
                "feasible": c.feasible,
                "flow_rate_m3_s": c.flow.as_ref().map(|f| f.flow_rate_m3_s),
                "tool": c.flow.as_ref().map(|f| &f.tool),
                "hydraulics": rec.hydraulics.as_ref().map(super::hydraulics::hydraulics_object),
            });
            if let Value::Object(o) = &mut v {
                o.extend(several_tools_json(c, rec.versus_single.as_ref()));
            }
            v
        })
        .collect();
    let mut out = json!({
        "scenario": scenario.name,
        "search_box": r.search_box,
        "scheme": r.spec.friction.scheme.name(),
        "recommendations": recs,
        "rejections": r.rejections,
        "evaluations": r.evaluations,
        "total_evaluations": r.total_evaluations,
        "wall_s": r.wall_s,
        "interrupted": r.termination,
        "reduced_run": { "duration_s": r.spec.duration_s, "averaging_s": r.spec.averaging_s, "bit": r.spec.bit },
        "tool_curve_setting": r.tool_curve_setting.map(|(a, f)| json!({"amplitude_N": a, "frequency_Hz": f})),
        "sensitivity": r.sensitivity,
        "unknowns": r.unknowns,
        "convergence": r.convergence.iter().map(|v| if v.is_finite() { json!(v) } else { Value::Null }).collect::<Vec<_>>(),
        "friction_factors": scenario.field_factors(),
        "provenance": provenance::provenance(scenario),
    });
    if let (Value::Object(o), Some(several)) = (&mut out, &r.several) {
        o.insert("several_tools".into(), json!(several));
    }
    super::add_notes_json(&mut out, &r.notes);
    out
}

/// A DR map as a heat map (DR in %, amplitude in kN), the best point marked.
fn dr_map_chart(map: &DrMap, title: &str, best: &Recommendation) -> HeatMap {
    let (placements, amplitudes, values) = map;
    let mut chart = HeatMap::new(
        title,
        "HOT distance from bit (m)",
        "Amplitude (kN)",
        "DR (%)",
    );
    chart.x = placements.clone();
    chart.y = amplitudes.iter().map(|a| a / 1e3).collect();
    chart.values = values
        .iter()
        .map(|row| row.iter().map(|v| 100.0 * v).collect())
        .collect();
    chart.highlight = Some((
        best.candidate.setting.placement_m,
        best.candidate.setting.amplitude_n / 1e3,
    ));
    chart
}

fn frequency_chart(r: &OptimizeResult, coupling_threshold: f64) -> LineChart {
    let mut chart = LineChart::new(
        "Drag reduction against frequency at the best amplitude and placement",
        "Frequency (Hz)",
        "DR (%)",
    );
    let feasible: Vec<(f64, f64)> = r
        .dr_vs_frequency
        .iter()
        .filter(|p| p.2)
        .map(|p| (p.0, 100.0 * p.1))
        .collect();
    let rejected: Vec<(f64, f64)> = r
        .dr_vs_frequency
        .iter()
        .filter(|p| !p.2)
        .map(|p| (p.0, 100.0 * p.1))
        .collect();
    chart.series.push(Series::line(
        "DR (all)",
        r.dr_vs_frequency
            .iter()
            .map(|p| (p.0, 100.0 * p.1))
            .collect(),
    ));
    // Rejected before feasible: the palette then draws them orange and green.
    chart
        .series
        .push(Series::new("rejected", rejected, SeriesStyle::Points));
    chart
        .series
        .push(Series::new("feasible", feasible, SeriesStyle::Points));
    for (f, coupling) in &r.modes_at_best {
        if *coupling >= coupling_threshold {
            chart
                .vertical_markers
                .push(Marker::new(*f, &format!("mode {f:.2} Hz")));
        }
    }
    chart
}

fn convergence_chart(r: &OptimizeResult) -> LineChart {
    let mut chart = LineChart::new(
        "Optimizer convergence",
        "Evaluation",
        "Best feasible DR (%)",
    );
    chart.series.push(Series::new(
        "best so far",
        r.convergence
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, v)| ((i + 1) as f64, 100.0 * v))
            .collect(),
        SeriesStyle::Step,
    ));
    chart.series.push(Series::new(
        "each evaluation (feasible)",
        r.candidates
            .iter()
            .enumerate()
            .filter(|(_, c)| c.feasible)
            .map(|(i, c)| ((i + 1) as f64, 100.0 * c.metrics.drag_reduction))
            .collect(),
        SeriesStyle::Points,
    ));
    chart
}

/// The search box as searched: the free (Fa, f) box with the placement, or the placement
/// alone where Fa and f follow from a flow or a tool curve.
fn search_box_text(scenario: &Scenario, r: &OptimizeResult) -> String {
    let o = &scenario.optimize;
    let placement = format!(
        "placement {:.0}–{:.0} m from the bit",
        o.placement_m.0, o.placement_m.1
    );
    if r.search_box.starts_with("free") {
        format!(
            "force amplitude {:.0}–{:.0} kN, frequency {}–{} Hz, {placement}",
            o.amplitude_n.0 / 1e3,
            o.amplitude_n.1 / 1e3,
            o.frequency_hz.0,
            o.frequency_hz.1,
        )
    } else {
        format!("{placement}; {}", r.search_box)
    }
}

/// All files of the placement report (`index.html`, `optimize.json`).
pub fn optimize_page(
    scenario: &Scenario,
    r: &OptimizeResult,
    coupling_threshold: f64,
) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    let title = format!("HOT placement report: {}", scenario.name);
    let mut page =
        crate::report::HtmlReport::for_job(&title, &scenario.name, &crate::time::today_utc());
    page.first_screen(
        "The advice",
        &super::first_screen::optimize_advice(scenario, r, scenario.display_units),
    );
    page.details("How the search was made");
    if !scenario.description.is_empty() {
        page.paragraph(&format!("Scenario: {}", scenario.description));
    }
    page.key_values(&[
        (
            "friction scheme".into(),
            r.spec.friction.scheme.name().into(),
        ),
        (
            "bit model".into(),
            format!("{:?}", r.spec.bit).to_lowercase(),
        ),
        (
            "bit depth".into(),
            format!("{:.1} m MD", scenario.operation.bit_md_m),
        ),
        (
            "WOB set point, ROP".into(),
            format!(
                "{}, {:.1} m/h",
                kn(scenario.operation.wob_n),
                scenario.operation.rop_m_per_s * 3600.0
            ),
        ),
        ("search box".into(), search_box_text(scenario, r)),
        (
            "constraints".into(),
            format!(
                "WOB fluctuation ≤ {}, no strongly coupled mode within ±{:.0} % (coupling ≥ {})",
                scenario.optimize.wob_fluctuation_limit,
                100.0 * scenario.optimize.resonance_margin,
                coupling_threshold
            ),
        ),
        (
            "evaluations".into(),
            format!(
                "{} search + {} re-evaluations, reduced runs of {:.0} s ({:.1} s wall)",
                r.evaluations,
                r.total_evaluations - r.evaluations,
                r.spec.duration_s,
                r.wall_s
            ),
        ),
    ]);
    page.paragraph(&format!("Search: {}.", r.search_box));
    for n in &r.notes {
        page.note(n);
    }
    page.end_details();
    if r.termination.is_interrupted() {
        page.note("The optimization was interrupted: these are the best results found so far.");
    }
    if super::table_section(
        &mut page,
        "Recommendations",
        &RECOMMENDATION_HEADERS,
        &recommendation_rows(&r.recommendations),
        "No feasible setting was found in the search box: widen the box or relax the constraints.",
    ) {
        page.list(&buckling_details(&r.recommendations));
        page.paragraph("DR is the drag reduction rate 1 − D1/D0 of a reduced-time run. The DR range re-evaluates each recommendation over what the model does not know: the Dahl pre-sliding distance δ0, the excitation mode (external force or pressure pair) and, for dr+empirical, the reading of the lab table.");
    }
    several_tools_section(&mut page, scenario, r);
    hydraulics_sections(&mut page, &r.recommendations);
    if !r.rejections.is_empty() {
        page.heading(2, "Rejected candidates");
        page.table(
            &["reason", "candidates"],
            &r.rejections
                .iter()
                .map(|(k, n)| vec![k.to_string(), n.to_string()])
                .collect::<Vec<_>>(),
        );
    }
    if let Some(best) = r.recommendations.first() {
        if let Some(map) = &r.dr_map {
            let f = best.candidate.setting.frequency_hz;
            page.heading(2, "Drag reduction map");
            let whole = dr_map_chart(
                map,
                &format!("Drag reduction over the search box at {f:.2} Hz (grey: infeasible)"),
                best,
            );
            page.svg(
                "DR over placement × amplitude at the best frequency; the best's own placement and amplitude are a column and a row of the grid, so the marked cell is the best itself",
                &whole.to_svg()?,
            );
            if let Some(near) = &r.dr_map_near_best {
                let near = dr_map_chart(
                    near,
                    &format!("Drag reduction near the best point at {f:.2} Hz (grey: infeasible)"),
                    best,
                );
                page.svg(
                    "The same map resolved around the best point (half a grid step either side): the feasible island between the string's axial modes",
                    &near.to_svg()?,
                );
            }
        }
        if !r.dr_vs_frequency.is_empty() {
            page.heading(2, "Frequency and the string's axial modes");
            page.svg(
                "DR against frequency; vertical lines are modes that couple the HOT to the bit",
                &frequency_chart(r, coupling_threshold).to_svg()?,
            );
        }
        if let Some(run) = &r.best_run {
            page.heading(2, "The best candidate");
            page.svg(
                "Vibration velocity amplitude along the string",
                &amplitude_chart(scenario, run).to_svg()?,
            );
            page.svg(
                "Mean friction per node with and without the HOT",
                &friction_chart(scenario, run).to_svg()?,
            );
            if let Some(chart) = time_chart(scenario, run) {
                page.svg("Hook load and WOB against time", &chart.to_svg()?);
            }
            for w in &run.warnings {
                page.note(w);
            }
        }
        if !r.sensitivity.is_empty() {
            page.heading(2, "Sensitivity around the best point");
            let rows: Vec<Vec<String>> = r
                .sensitivity
                .iter()
                .map(|s| {
                    let (variable, step) = wording::sensitivity_step(s.variable, s.step);
                    vec![
                        variable,
                        step,
                        format!("{:+.2} pp", 100.0 * s.drag_reduction_change.0),
                        format!("{:+.2} pp", 100.0 * s.drag_reduction_change.1),
                    ]
                })
                .collect();
            page.table(
                &[
                    "variable",
                    "step",
                    "DR change, step down",
                    "DR change, step up",
                ],
                &rows,
            );
        }
        if let Some(u) = &best.uncertainty {
            page.heading(2, "The best recommendation under the model's unknowns");
            page.table(
                &["variant", "DR"],
                &u.variants
                    .iter()
                    .map(|(l, v)| vec![l.to_string(), pct(*v)])
                    .collect::<Vec<_>>(),
            );
        }
    }
    super::unknowns::optimize_section(&mut page, r)?;
    page.heading(2, "Optimizer convergence");
    page.svg(
        "Best feasible DR against evaluations",
        &convergence_chart(r).to_svg()?,
    );
    page.paragraph(&provenance::provenance_line(scenario));
    files.add("index.html", page.to_html().into_bytes());
    let json = optimize_json(scenario, r);
    files.add("optimize.json", super::json_bytes(&json));
    Ok(Page { files, json })
}
