//! The section plan's report (MODEL.md Section 13): `plan.html` (the advice on its first
//! screen, the roadmap and DR charts, then behind collapsed blocks how the plan was made,
//! every recommendation, torque and slide margin, the roadmap table and each
//! recommendation's depths and hydraulics), the job sheet and `plan.json`.

use super::{plan_charts, wording, Page};
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::plan::{PlanRecommendation, SectionPlan};
use crate::report::{HtmlReport, ReportError};
use crate::scenario::Scenario;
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
fn several_tools_section(page: &mut HtmlReport, plan: &SectionPlan) {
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

/// `plan.html` (the advice on the first screen, the roadmap and DR charts, the rest behind
/// collapsed blocks), `job-sheet.html` and `plan.json`; the JSON of `--json` adds the wall
/// time (`wall_s`).
pub fn plan_page(
    scenario: &Scenario,
    plan: &SectionPlan,
    measured: &[(f64, f64)],
) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    let units = scenario.display_units;
    let title = format!("Section plan: {}", scenario.name);
    let mut page = HtmlReport::for_job(&title, &scenario.name, &crate::time::today_utc());
    page.first_screen(
        "The advice for the section",
        &super::first_screen::plan_advice(plan, units),
    );
    if plan.termination.is_interrupted() {
        page.note("The search was interrupted: the best placement so far is shown, without the uncertainty band.");
    }
    for n in &plan.notes {
        page.note(n);
    }
    page.svg("Hook load of every operation against bit depth (depth downward); dashed: the friction-factor lines (open hole, cased factor held), each factor its own dash.", &plan_charts::roadmap_chart(scenario, plan, measured).to_svg()?);
    page.svg(
        "Drag reduction against bit depth; shaded: the first recommendation's range over the model's unknowns.",
        &plan_charts::dr_chart(plan, units).to_svg()?,
    );
    super::unknowns::plan_section(&mut page, plan)?;
    page.details("How the plan was made");
    if !scenario.description.is_empty() {
        page.paragraph(&format!("Scenario: {}", scenario.description));
    }
    method_lines(&mut page, plan);
    page.end_details();
    page.details("Every recommendation");
    super::table_section(
        &mut page,
        "Recommended placements for the section",
        &RECOMMENDATION_HEADERS,
        &recommendation_rows(&plan.recommendations),
        "No setting in the search box meets the resonance and WOB-fluctuation constraints at every depth: widen the search box of the scenario's optimize table, or relax the constraints.",
    );
    several_tools_section(&mut page, plan);
    page.end_details();
    page.details("Torque and slide margin against bit depth");
    page.svg(
        "Surface torque rotating off and on bottom.",
        &plan_charts::torque_chart(scenario, plan).to_svg()?,
    );
    page.svg(
        "Slide margin against bit depth: the slide limit is where it reaches 0.",
        &plan_charts::slide_margin_chart(plan, units).to_svg()?,
    );
    page.end_details();
    page.details("The roadmap at each depth");
    page.table(&ROADMAP_HEADERS, &roadmap_rows(plan));
    page.end_details();
    for rec in &plan.recommendations {
        recommendation_details(&mut page, plan, rec, units)?;
    }
    page.paragraph(&provenance::provenance_line(scenario));
    files.add("plan.html", page.to_html().into_bytes());
    files.add(
        "job-sheet.html",
        super::job_sheet::job_sheet(scenario, plan)?.into_bytes(),
    );
    let mut json = plan_json(scenario, plan);
    files.add("plan.json", super::json_bytes(&json));
    json["wall_s"] = json!(plan.wall_s);
    Ok(Page { files, json })
}

/// How the plan was made: the depths, the lowest hook load to slide with, the slide limits,
/// the basis of the hook load with the tool and the runs.
fn method_lines(page: &mut HtmlReport, plan: &SectionPlan) {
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
            "lowest hook load to slide with".into(),
            format!(
                "{:.1} kN: {}",
                plan.h_min_n * KN,
                wording::h_min_basis(&plan.h_min_basis)
            ),
        ),
        (
            "slide limit without the tool".into(),
            md_or_beyond(plan.slide_limit_md_without_hot),
        ),
        (
            "slide limit with the tool".into(),
            best.map_or("no feasible placement".into(), |b| {
                md_or_beyond(b.slide_limit_md_with_hot)
            }),
        ),
        (
            "hook load with the tool".into(),
            wording::hook_load_basis(plan.hook_load_basis).to_string(),
        ),
        (
            "runs".into(),
            format!(
                "{} reduced runs ({} s + {} s, {} friction, {} bit), {} search evaluations",
                plan.runs,
                plan.spec.duration_s - plan.spec.averaging_s,
                plan.spec.averaging_s,
                plan.spec.friction.scheme,
                format!("{:?}", plan.spec.bit).to_lowercase(),
                plan.evaluations
            ),
        ),
    ]);
    if let Some((rock, force)) = plan.force_bit_check_n {
        page.paragraph(&format!(
            "Hook load with the tool at TD, recommendation 1: {:.1} kN from the rock-bit run (mean hook load + WOB gain), {:.1} kN from a force-bit run at the planned WOB ({:+.1} %).",
            rock * KN,
            force * KN,
            100.0 * (rock / force - 1.0)
        ));
    }
}

/// Headers of the roadmap table.
const ROADMAP_HEADERS: [&str; 9] = [
    "bit MD",
    "trip out kN",
    "trip in kN",
    "sliding kN",
    "rot. off kN",
    "rot. on kN",
    "torque off kN·m",
    "torque on kN·m",
    "helical lock-up",
];

/// One row per depth of the roadmap.
fn roadmap_rows(plan: &SectionPlan) -> Vec<Vec<String>> {
    plan.roadmap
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
        .collect()
}

/// A recommendation's collapsed block: its per-depth table, and at its flow the pressure
/// budget at TD (once), the hydraulic constraints and the SPP against bit depth.
fn recommendation_details(
    page: &mut HtmlReport,
    plan: &SectionPlan,
    rec: &PlanRecommendation,
    units: crate::units::UnitSystem,
) -> Result<(), ReportError> {
    page.details(&format!(
        "Recommendation {} at each depth: tool {} from the bit, {:.2} Hz, {:.1} kN",
        rec.rank,
        placements_text(&rec.setting),
        rec.setting.frequency_hz,
        rec.setting.amplitude_n * KN
    ));
    page.table(&PER_DEPTH_HEADERS, &per_depth_rows(rec));
    if let (Some(flow), Some(at_td)) = (&rec.flow, rec.hydraulics.last()) {
        page.paragraph(&format!(
            "Tool {} at {}: the pressure budget at TD ({:.1} m MD); every hydraulic constraint holds at every depth.",
            flow.tool,
            super::quantity::flow_rate(flow.flow_rate_m3_s, units),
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
        page.svg(
            "Standpipe pressure against bit depth at the recommended flow, with the pressure limit.",
            &plan_charts::spp_depth_chart(plan, rec, units).to_svg()?,
        );
    }
    page.end_details();
    Ok(())
}
