//! The section plan's report (MODEL.md Section 13): `plan.html` (the roadmap with depth
//! downward, the torque chart, DR and slide margin against bit depth with and without the
//! HOT, the recommendation and per-depth tables) and `plan.json`.

use super::wording;
use super::Page;
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::plan::{PlanRecommendation, SectionPlan};
use crate::report::{LineChart, Marker, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::statics::OperationLoads;
use serde_json::{json, Value};

const KN: f64 = 1e-3;

fn md_or_beyond(md: Option<f64>) -> String {
    md.map_or("beyond TD".to_string(), |m| format!("{m:.0} m"))
}

/// Headers of the recommendation table (terminal and page).
pub const RECOMMENDATION_HEADERS: [&str; 9] = [
    "rank",
    "placement",
    "frequency",
    "amplitude",
    "worst DR (band)",
    "mean DR",
    "slide limit with HOT",
    "margin gained at TD",
    "binds at",
];

/// One row per recommendation.
pub fn recommendation_rows(recommendations: &[PlanRecommendation]) -> Vec<Vec<String>> {
    recommendations
        .iter()
        .map(|r| {
            let band = r
                .worst_drag_reduction_band
                .map_or(String::new(), |(lo, hi)| {
                    format!(" ({:.1}–{:.1})", 100.0 * lo, 100.0 * hi)
                });
            vec![
                r.rank.to_string(),
                placements_text(&r.setting),
                format!("{:.2} Hz", r.setting.frequency_hz),
                format!("{:.1} kN", r.setting.amplitude_n * KN),
                format!("{:.1} %{band}", 100.0 * r.worst_drag_reduction),
                format!("{:.1} %", 100.0 * r.mean_drag_reduction),
                md_or_beyond(r.slide_limit_md_with_hot),
                format!("{:.1} kN", r.margin_gained_at_td_n * KN),
                format!(
                    "{:.0} m, {}",
                    r.binding_md_m,
                    wording::binding_short(r.binding.as_ref())
                ),
            ]
        })
        .collect()
}

/// Headers of the per-depth table.
pub const PER_DEPTH_HEADERS: [&str; 9] = [
    "bit MD",
    "DR",
    "DR band",
    "propagation",
    "hook load with HOT",
    "WOB fluct.",
    "resonance margin",
    "slide margin without",
    "slide margin with",
];

/// One row per depth of a recommendation.
pub fn per_depth_rows(rec: &PlanRecommendation) -> Vec<Vec<String>> {
    rec.per_depth
        .iter()
        .map(|p| {
            vec![
                format!("{:.0} m", p.bit_md_m),
                format!("{:.1} %", 100.0 * p.drag_reduction),
                p.drag_reduction_band.map_or("-".into(), |(lo, hi)| {
                    format!("{:.1}–{:.1} %", 100.0 * lo, 100.0 * hi)
                }),
                format!("{:.0} m", p.propagation_m),
                format!("{:.1} kN", p.hook_load_with_hot_n * KN),
                format!("{:.3}", p.wob_fluctuation_ratio),
                if p.resonance_margin.is_finite() {
                    format!("{:.1} %", 100.0 * p.resonance_margin)
                } else {
                    "no coupled mode".into()
                },
                format!("{:.1} kN", p.slide_margin_without_hot_n * KN),
                format!("{:.1} kN", p.slide_margin_with_hot_n * KN),
            ]
        })
        .collect()
}

/// `(f(i)·10⁻³, depth i)` for every depth of the plan: a kN or kN·m curve drawn with depth on
/// the vertical axis.
fn against_depth(plan: &SectionPlan, f: &dyn Fn(usize) -> f64) -> Vec<(f64, f64)> {
    plan.depths_m
        .iter()
        .enumerate()
        .map(|(i, &d)| (f(i) * KN, d))
        .collect()
}

/// A load of one operation (N, or N·m for a torque), and its name on a chart.
type Operation = (&'static str, fn(&OperationLoads) -> f64);

/// Each of `operations` against bit depth (kN or kN·m across, depth down) as a line, then for
/// each friction-factor line of the plan each of `lines`, dashed in its operation's colour and
/// labelled with its μ at its deep end, as a drag chart reads; the legend has one entry per
/// operation's family of lines, `<name>, open hole μ lines (μ at each end)`.
fn add_operation_curves(
    chart: &mut LineChart,
    plan: &SectionPlan,
    operations: &[Operation],
    lines: &[Operation],
) {
    let r = &plan.roadmap;
    let first = chart.series.len();
    for (name, load) in operations {
        let points = against_depth(plan, &|i| load(&r[i].loads));
        chart.series.push(Series::line(name, points));
    }
    for (name, load) in lines {
        let colour = operations
            .iter()
            .position(|(n, _)| n == name)
            .map_or(chart.series.len(), |i| first + i);
        for (k, mu) in plan.friction_factor_lines.iter().enumerate() {
            let line = Series::new(
                &format!("{name}, open hole μ lines (μ at each end)"),
                against_depth(plan, &|i| load(&r[i].lines[k])),
                SeriesStyle::Dashed,
            )
            .coloured_as(colour)
            .labelled_at_end(&format!("{mu}"));
            chart
                .series
                .push(if k == 0 { line } else { line.unlisted() });
        }
    }
}

/// The roadmap: hook load (x) against bit depth (y, downward), every operation, the
/// friction-factor lines, the sliding hook load with the HOT and the measured log.
pub fn roadmap_chart(
    scenario: &Scenario,
    plan: &SectionPlan,
    measured: &[(f64, f64)],
) -> LineChart {
    let mut chart = LineChart::new(
        &format!("Roadmap (hook load vs bit depth): {}", scenario.name),
        "Hook load (kN)",
        "Bit depth (m MD)",
    );
    chart.y_inverted = true;
    chart.height = 640;
    add_operation_curves(
        &mut chart,
        plan,
        &[
            ("trip out", |l| l.trip_out_n),
            ("trip in", |l| l.trip_in_n),
            ("sliding (planned WOB)", |l| l.sliding_n),
            ("rotating off bottom", |l| l.rotating_off_n),
            ("rotating on bottom", |l| l.rotating_on_n),
        ],
        &[("trip out", |l| l.trip_out_n), ("trip in", |l| l.trip_in_n)],
    );
    if let Some(best) = plan.recommendations.first() {
        chart.series.push(Series::new(
            "sliding with the HOT (recommendation 1)",
            best.per_depth
                .iter()
                .map(|p| (p.hook_load_with_hot_n * KN, p.bit_md_m))
                .collect(),
            SeriesStyle::Points,
        ));
    }
    if !measured.is_empty() {
        chart.series.push(Series::new(
            "measured",
            measured.iter().map(|&(d, h)| (h * KN, d)).collect(),
            SeriesStyle::Points,
        ));
    }
    chart
        .vertical_markers
        .push(Marker::new(plan.h_min_n * KN, "H_min"));
    chart
}

/// Surface torque (x) against bit depth (y, downward), rotating off and on bottom.
pub fn torque_chart(scenario: &Scenario, plan: &SectionPlan) -> LineChart {
    let mut chart = LineChart::new(
        &format!("Surface torque vs bit depth: {}", scenario.name),
        "Surface torque (kN·m)",
        "Bit depth (m MD)",
    );
    chart.y_inverted = true;
    add_operation_curves(
        &mut chart,
        plan,
        &[
            ("rotating off bottom", |l| l.torque_off_n_m),
            ("rotating on bottom", |l| l.torque_on_n_m),
        ],
        &[("rotating on bottom", |l| l.torque_on_n_m)],
    );
    chart
}

/// DR against bit depth for each recommendation (with the band of the first).
pub fn dr_chart(plan: &SectionPlan) -> LineChart {
    let mut chart = LineChart::new("Drag reduction vs bit depth", "Bit depth (m MD)", "DR (%)");
    for rec in &plan.recommendations {
        chart.series.push(Series::line(
            &format!(
                "recommendation {} (D {:.0} m)",
                rec.rank, rec.setting.placement_m
            ),
            rec.per_depth
                .iter()
                .map(|p| (p.bit_md_m, 100.0 * p.drag_reduction))
                .collect(),
        ));
    }
    if let Some(best) = plan.recommendations.first() {
        for (name, pick) in [("lowest", 0usize), ("highest", 1)] {
            chart.series.push(Series::new(
                &format!("recommendation 1, {name} over the unknowns"),
                best.per_depth
                    .iter()
                    .filter_map(|p| {
                        p.drag_reduction_band
                            .map(|b| (p.bit_md_m, 100.0 * if pick == 0 { b.0 } else { b.1 }))
                    })
                    .collect(),
                SeriesStyle::Dashed,
            ));
        }
    }
    chart
}

/// Slide margin against bit depth without and with the HOT (recommendation 1).
pub fn slide_margin_chart(plan: &SectionPlan) -> LineChart {
    let mut chart = LineChart::new(
        "Slide margin (sliding hook load − H_min) vs bit depth",
        "Bit depth (m MD)",
        "Slide margin (kN)",
    );
    chart.series.push(Series::line(
        "without the HOT",
        plan.roadmap
            .iter()
            .map(|r| (r.bit_md_m, (r.loads.sliding_n - plan.h_min_n) * KN))
            .collect(),
    ));
    if let Some(best) = plan.recommendations.first() {
        chart.series.push(Series::line(
            "with the HOT (recommendation 1)",
            best.per_depth
                .iter()
                .map(|p| (p.bit_md_m, p.slide_margin_with_hot_n * KN))
                .collect(),
        ));
    }
    chart
        .horizontal_markers
        .push(Marker::new(0.0, "slide limit"));
    chart
}

/// SPP against bit depth at a recommendation's flow, with the pressure limit (MODEL.md
/// Section 14: in a plan, SPP against depth).
fn spp_depth_chart(plan: &SectionPlan, rec: &crate::plan::PlanRecommendation) -> LineChart {
    let mut chart = LineChart::new(
        &format!(
            "Standpipe pressure against bit depth (recommendation {})",
            rec.rank
        ),
        "Bit depth (m MD)",
        "SPP (MPa)",
    );
    let points = plan
        .depths_m
        .iter()
        .zip(&rec.hydraulics)
        .map(|(&md, h)| (md, h.budget.spp_pa / 1e6))
        .collect();
    chart
        .series
        .push(Series::line("SPP at the recommended flow", points));
    if let Some(limits) = rec.hydraulics.first().map(|h| h.limits) {
        if let Some(p) = limits.max_pressure_pa {
            chart.horizontal_markers.push(Marker::new(
                p * limits.pressure_safety_factor / 1e6,
                "pressure limit Pmax·safety",
            ));
        }
    }
    chart
}

/// `plan.json`.
pub fn plan_json(scenario: &Scenario, plan: &SectionPlan) -> Value {
    let best = plan.recommendations.first();
    let mut out = json!({
        "scenario": scenario.name,
        "depths_m": plan.depths_m,
        "roadmap": plan.roadmap.iter().map(|r| {
            let mut row = serde_json::to_value(r.loads).unwrap_or(Value::Null);
            if let Value::Object(map) = &mut row {
                map.insert("bit_md_m".into(), json!(r.bit_md_m));
                map.insert("lock_up".into(), json!(r.lock_up));
                map.insert("lines".into(), json!(r.lines));
            }
            row
        }).collect::<Vec<_>>(),
        "friction_factor_lines": plan.friction_factor_lines,
        "h_min_N": plan.h_min_n,
        "h_min_basis": wording::h_min_basis(&plan.h_min_basis),
        "slide_limit_md_without_hot": plan.slide_limit_md_without_hot,
        "slide_limit_md_with_hot": best.and_then(|b| b.slide_limit_md_with_hot),
        "margin_gained_at_td_N": best.map(|b| b.margin_gained_at_td_n),
        "objective": plan.objective,
        "recommendations": plan.recommendations.iter().map(|r| { let mut v = json!({
            "rank": r.rank,
            "placement_m": r.setting.placement_m,
            "frequency_Hz": r.setting.frequency_hz,
            "amplitude_N": r.setting.amplitude_n,
            "worst_drag_reduction": r.worst_drag_reduction,
            "mean_drag_reduction": r.mean_drag_reduction,
            "worst_drag_reduction_band": r.worst_drag_reduction_band,
            "unknowns_sensitivity": r.sensitivity,
            "binding_md_m": r.binding_md_m,
            "binding_constraint": wording::binding_constraint(r.binding.as_ref()),
            "slide_limit_md_with_hot": r.slide_limit_md_with_hot,
            "margin_gained_at_td_N": r.margin_gained_at_td_n,
            "per_depth": r.per_depth,
            "flow_rate_m3_s": r.flow.as_ref().map(|f| f.flow_rate_m3_s),
            "tool": r.flow.as_ref().map(|f| &f.tool),
            "hydraulics": r.hydraulics.last().map(super::hydraulics::hydraulics_object),
            "spp_by_depth": r.hydraulics.iter().zip(&plan.depths_m).map(|(h, md)| json!({"bit_md_m": md, "spp_Pa": h.budget.spp_pa, "ecd_kg_m3": h.budget.ecd_kg_m3})).collect::<Vec<_>>(),
        });
        if let (Value::Object(o), true) = (&mut v, plan.several.is_some()) {
            o.insert("placements_m".into(), json!(r.setting.placements_m()));
            o.insert("phases_at_td".into(), json!(r.per_depth.last().map(|p| &p.phases)));
            o.insert("phases".into(), json!(r.per_depth.last().map(|p| &p.phases)));
            o.insert("objective".into(), json!(plan.several.as_ref().map(|s| s.objective)));
            o.insert("versus_single".into(), json!(r.versus_single));
        }
        v }).collect::<Vec<_>>(),
        "search_box": plan.search_box,
        "search_depths_m": plan.search_depths_m,
        "hook_load_basis": wording::hook_load_basis(plan.hook_load_basis),
        "force_bit_check_at_td": plan.force_bit_check_n.map(|(rock, force)| json!({
            "rock_bit_equivalent_hook_load_N": rock,
            "force_bit_hook_load_N": force,
        })),
        "scheme": plan.spec.friction.scheme,
        "bit": plan.spec.bit,
        "run_duration_s": plan.spec.duration_s,
        "run_averaging_s": plan.spec.averaging_s,
        "evaluations": plan.evaluations,
        "runs": plan.runs,
        "interrupted": plan.termination,
        "friction_factors": scenario.field_factors(),
        "unknowns": plan.unknowns,
        "provenance": provenance::provenance(scenario),
    });
    if let (Value::Object(o), Some(several)) = (&mut out, &plan.several) {
        o.insert("several_tools".into(), json!(several));
    }
    super::add_notes_json(&mut out, &plan.notes);
    out
}

/// Each tool's distance from the bit: `420.0 m` or `130.0 + 560.0 m`.
fn placements_text(setting: &crate::scenario::HotSetting) -> String {
    let d: Vec<String> = setting
        .placements_m()
        .iter()
        .map(|x| format!("{x:.1}"))
        .collect();
    format!("{} m", d.join(" + "))
}

/// The several-tools section of the plan page (MODEL.md Section 15).
fn several_tools_section(page: &mut crate::report::HtmlReport, plan: &SectionPlan) {
    let Some(several) = &plan.several else {
        return;
    };
    super::optimize::several_tools_intro(page, several, " at every depth");
    if let Some(best) = plan.recommendations.first() {
        if let Some(v) = &best.versus_single {
            let limit =
                |x: Option<f64>| x.map_or("beyond TD".to_string(), |m| format!("{m:.0} m MD"));
            let margin =
                |x: Option<f64>| x.map_or("–".to_string(), |n| format!("{:.1} kN", n / 1e3));
            page.table(
                &["", "tools", "best single tool at the same flow"],
                &[
                    vec![
                        "placement".into(),
                        placements_text(&best.setting),
                        format!("{:.1} m", v.placement_m),
                    ],
                    vec![
                        format!(
                            "{} DR over the section",
                            match plan.objective {
                                crate::scenario::PlanObjective::Worst => "worst",
                                crate::scenario::PlanObjective::Mean => "mean",
                            }
                        ),
                        format!("{:.1} %", 100.0 * v.drag_reduction),
                        format!("{:.1} %", 100.0 * v.drag_reduction_single),
                    ],
                    vec![
                        "slide limit".into(),
                        limit(v.slide_limit_md),
                        limit(v.slide_limit_md_single),
                    ],
                    vec![
                        "slide margin at TD".into(),
                        margin(v.slide_margin_at_td_n),
                        margin(v.slide_margin_at_td_single_n),
                    ],
                    vec![
                        "extra pressure drop".into(),
                        v.extra_pressure_drop_pa
                            .map_or("–".into(), |p| format!("{:.2} MPa", p / 1e6)),
                        "0".into(),
                    ],
                ],
            );
        }
        if let Some(td) = best.per_depth.last() {
            page.heading(
                3,
                &format!(
                    "The first recommendation at each relative phase, bit at {:.0} m MD",
                    td.bit_md_m
                ),
            );
            page.table(
                &super::optimize::PHASE_HEADERS,
                &super::optimize::phase_rows(&td.phases),
            );
        }
    }
    if let Some(d) = &several.diagnostic {
        super::optimize::diagnostic_paragraph(page, d, " at TD");
    }
}

/// `plan.html` and `plan.json`; the JSON of `--json` adds the wall time (`wall_s`).
pub fn plan_page(
    scenario: &Scenario,
    plan: &SectionPlan,
    measured: &[(f64, f64)],
) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    let mut page = crate::pages::job_page(&format!("Section plan: {}", scenario.name), scenario);
    let best = plan.recommendations.first();
    page.key_values(&[
        (
            "bit depths".into(),
            format!(
                "{:.0} to {:.0} m MD, {} depths (search at {})",
                plan.depths_m[0],
                plan.depths_m[plan.depths_m.len() - 1],
                plan.depths_m.len(),
                plan.search_depths_m
                    .iter()
                    .map(|d| format!("{d:.0}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ),
        (
            "H_min".into(),
            format!(
                "{:.1} kN: {}",
                plan.h_min_n * KN,
                wording::h_min_basis(&plan.h_min_basis)
            ),
        ),
        (
            "slide limit without the HOT".into(),
            md_or_beyond(plan.slide_limit_md_without_hot),
        ),
        (
            "slide limit with the HOT".into(),
            best.map_or("no feasible placement".into(), |b| {
                md_or_beyond(b.slide_limit_md_with_hot)
            }),
        ),
        (
            "margin gained at TD".into(),
            best.map_or("-".into(), |b| {
                format!("{:.1} kN", b.margin_gained_at_td_n * KN)
            }),
        ),
        (
            "hook load with the HOT".into(),
            wording::hook_load_basis(plan.hook_load_basis).to_string(),
        ),
        (
            "runs".into(),
            format!(
                "{} reduced runs ({} s + {} s, {}, bit {:?}), {} search evaluations",
                plan.runs,
                plan.spec.duration_s - plan.spec.averaging_s,
                plan.spec.averaging_s,
                plan.spec.friction.scheme,
                plan.spec.bit,
                plan.evaluations
            ),
        ),
    ]);
    if let Some((rock, force)) = plan.force_bit_check_n {
        page.paragraph(&format!(
            "Hook load with the HOT at TD, recommendation 1: {:.1} kN from the rock-bit run (mean hook load + WOB gain), {:.1} kN from a force-bit run at the planned WOB ({:+.1} %).",
            rock * KN,
            force * KN,
            100.0 * (rock / force - 1.0)
        ));
    }
    if plan.termination.is_interrupted() {
        page.note("The search was interrupted: the best placement so far is shown, without the uncertainty band.");
    }
    for n in &plan.notes {
        page.note(n);
    }
    super::table_section(
        &mut page,
        "Recommended placement for the section",
        &RECOMMENDATION_HEADERS,
        &recommendation_rows(&plan.recommendations),
        "No setting in the search box meets the resonance and WOB-fluctuation constraints at every depth: widen [optimize] or relax the constraints.",
    );
    several_tools_section(&mut page, plan);
    page.heading(2, "Roadmap");
    page.svg("Hook load of every operation against bit depth (depth downward); dashed: friction-factor lines (open hole, cased factor held).", &roadmap_chart(scenario, plan, measured).to_svg()?);
    page.svg(
        "Surface torque rotating off and on bottom.",
        &torque_chart(scenario, plan).to_svg()?,
    );
    let roadmap_rows: Vec<Vec<String>> = plan
        .roadmap
        .iter()
        .map(|r| {
            let l = &r.loads;
            vec![
                format!("{:.0} m", r.bit_md_m),
                format!("{:.1}", l.trip_out_n * KN),
                format!("{:.1}", l.trip_in_n * KN),
                format!("{:.1}", l.sliding_n * KN),
                format!("{:.1}", l.rotating_off_n * KN),
                format!("{:.1}", l.rotating_on_n * KN),
                format!("{:.2}", l.torque_off_n_m * KN),
                format!("{:.2}", l.torque_on_n_m * KN),
                if r.lock_up {
                    "lock-up".into()
                } else {
                    "no".into()
                },
            ]
        })
        .collect();
    page.table(
        &[
            "bit MD",
            "trip out kN",
            "trip in kN",
            "sliding kN",
            "rot. off kN",
            "rot. on kN",
            "torque off kN·m",
            "torque on kN·m",
            "helical lock-up",
        ],
        &roadmap_rows,
    );
    page.heading(2, "With and without the HOT");
    page.svg(
        "Drag reduction against bit depth.",
        &dr_chart(plan).to_svg()?,
    );
    page.svg(
        "Slide margin against bit depth: the slide limit is where it reaches 0.",
        &slide_margin_chart(plan).to_svg()?,
    );
    for rec in &plan.recommendations {
        page.heading(
            3,
            &format!(
                "Recommendation {}: D {:.1} m, {:.2} Hz, {:.1} kN",
                rec.rank,
                rec.setting.placement_m,
                rec.setting.frequency_hz,
                rec.setting.amplitude_n * KN
            ),
        );
        page.table(&PER_DEPTH_HEADERS, &per_depth_rows(rec));
        if let (Some(flow), Some(at_td)) = (&rec.flow, rec.hydraulics.last()) {
            page.paragraph(&format!(
                "Tool `{}` at {}: the pressure budget at TD ({:.1} m MD); every hydraulic constraint holds at every depth.",
                flow.tool,
                crate::units::format_flow_rate(flow.flow_rate_m3_s),
                plan.depths_m[plan.depths_m.len() - 1]
            ));
            page.table(
                &super::hydraulics::BUDGET_HEADERS,
                &super::hydraulics::budget_rows(at_td),
            );
            page.table(
                &super::hydraulics::CONSTRAINT_HEADERS,
                &super::hydraulics::constraint_rows(&at_td.constraints),
            );
            page.svg("Standpipe pressure against bit depth at the recommended flow, with the pressure limit.", &spp_depth_chart(plan, rec).to_svg()?);
        }
    }
    super::unknowns::plan_section(&mut page, plan)?;
    page.paragraph(&provenance::provenance_line(scenario));
    files.add("plan.html", page.to_html().into_bytes());
    let mut json = plan_json(scenario, plan);
    files.add("plan.json", super::json_bytes(&json));
    json["wall_s"] = json!(plan.wall_s);
    Ok(Page { files, json })
}
