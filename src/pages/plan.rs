//! The section plan's report (MODEL.md Section 13): `plan.html` (the advice on its first
//! screen, the roadmap and DR charts, then behind collapsed blocks how the plan was made,
//! every recommendation, torque and slide margin, the roadmap table and each
//! recommendation's depths and hydraulics), the job sheet and `plan.json`.

use super::quantity::{self, Kind};
use super::{plan_charts, wording, Page};
use crate::output::OutputSet;
use crate::pages::provenance;
use crate::plan::{PlanRecommendation, SectionPlan};
use crate::report::{HtmlReport, ReportError};
use crate::scenario::Scenario;
use crate::units::UnitSystem;
use serde_json::{json, Value};

/// A depth in `units` with the other beside, or `beyond TD`.
fn md_or_beyond(md: Option<f64>, units: UnitSystem) -> String {
    md.map_or("beyond TD".to_string(), |m| quantity::length(m, units))
}

/// A force in `units` alone, e.g. `17.98 klbf` (a table of many force columns stays inside
/// the page; the recommendation table and the first screen give the other system beside).
fn force_one(newtons: f64, units: UnitSystem) -> String {
    quantity::one(newtons, Kind::Force, units)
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

/// One row per recommendation, in `units`.
pub fn recommendation_rows(
    recommendations: &[PlanRecommendation],
    units: UnitSystem,
) -> Vec<Vec<String>> {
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
                super::optimize::placements_in(&r.setting, units),
                format!("{:.2} Hz", r.setting.frequency_hz),
                quantity::force(r.setting.amplitude_n, units),
                format!("{:.1} %{band}", 100.0 * r.worst_drag_reduction),
                format!("{:.1} %", 100.0 * r.mean_drag_reduction),
                md_or_beyond(r.slide_limit_md_with_hot, units),
                quantity::force(r.margin_gained_at_td_n, units),
                format!(
                    "{}, {}",
                    quantity::one(r.binding_md_m, Kind::Depth, units),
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

/// One row per depth of a recommendation, in `units`.
pub fn per_depth_rows(rec: &PlanRecommendation, units: UnitSystem) -> Vec<Vec<String>> {
    rec.per_depth
        .iter()
        .map(|p| {
            vec![
                quantity::length(p.bit_md_m, units),
                format!("{:.1} %", 100.0 * p.drag_reduction),
                p.drag_reduction_band.map_or("-".into(), |(lo, hi)| {
                    format!("{:.1}–{:.1} %", 100.0 * lo, 100.0 * hi)
                }),
                quantity::one(p.propagation_m, Kind::Depth, units),
                quantity::force(p.hook_load_with_hot_n, units),
                format!("{:.3}", p.wob_fluctuation_ratio),
                if p.resonance_margin.is_finite() {
                    format!("{:.1} %", 100.0 * p.resonance_margin)
                } else {
                    "no coupled mode".into()
                },
                force_one(p.slide_margin_without_hot_n, units),
                force_one(p.slide_margin_with_hot_n, units),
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
        "h_min_basis": wording::h_min_basis_in(&plan.h_min_basis, UnitSystem::Si),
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
            "tool_checks_at_td": r.tool_checks_at_td.as_ref().map(|c| Value::Object(super::tool_words::json_keys(Some(c)))),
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
        "search": plan.search,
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

/// The several-tools section of the plan page (MODEL.md Section 15).
fn several_tools_section(page: &mut HtmlReport, plan: &SectionPlan, units: UnitSystem) {
    let Some(several) = &plan.several else {
        return;
    };
    super::optimize::several_tools_intro(page, several, " at every depth");
    if let Some(best) = plan.recommendations.first() {
        if let Some(v) = &best.versus_single {
            let limit = |x: Option<f64>| {
                x.map_or("beyond TD".to_string(), |m| {
                    format!("{} MD", quantity::length(m, units))
                })
            };
            let margin =
                |x: Option<f64>| x.map_or("–".to_string(), |n| quantity::force(n, units));
            page.table(
                &["", "tools", "best single tool at the same flow"],
                &[
                    vec![
                        "placement".into(),
                        super::optimize::placements_in(&best.setting, units),
                        quantity::length(v.placement_m, units),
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
                            .map_or("–".into(), |p| quantity::pressure(p, units)),
                        "0".into(),
                    ],
                ],
            );
        }
        if let Some(td) = best.per_depth.last() {
            page.heading(
                3,
                &format!(
                    "The first recommendation at each relative phase, bit at {} MD",
                    quantity::length(td.bit_md_m, units)
                ),
            );
            page.table(
                &super::optimize::PHASE_HEADERS,
                &super::optimize::phase_rows(&td.phases, units),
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
    method_lines(&mut page, plan, units);
    page.end_details();
    page.details("Every recommendation");
    super::table_section(
        &mut page,
        "Recommended placements for the section",
        &RECOMMENDATION_HEADERS,
        &recommendation_rows(&plan.recommendations, units),
        "No setting in the search box meets the resonance and WOB-fluctuation constraints at every depth: widen the search box of the scenario's optimize table, or relax the constraints.",
    );
    several_tools_section(&mut page, plan, units);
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
    let headers = roadmap_headers(units);
    page.table(
        &headers.iter().map(String::as_str).collect::<Vec<_>>(),
        &roadmap_rows(plan, units),
    );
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
fn method_lines(page: &mut HtmlReport, plan: &SectionPlan, units: UnitSystem) {
    let depth = quantity::shown(Kind::Depth, units);
    let best = plan.recommendations.first();
    page.key_values(&[
        (
            "bit depths".into(),
            format!(
                "{:.0} to {:.0} {} MD, {} depths (search at {})",
                plan.depths_m[0] * depth.per_si,
                plan.depths_m[plan.depths_m.len() - 1] * depth.per_si,
                depth.unit,
                plan.depths_m.len(),
                plan.search_depths_m
                    .iter()
                    .map(|d| format!("{:.0}", d * depth.per_si))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ),
        (
            "lowest hook load to slide with".into(),
            format!(
                "{}: {}",
                quantity::force(plan.h_min_n, units),
                wording::h_min_basis_in(&plan.h_min_basis, units)
            ),
        ),
        (
            "slide limit without the tool".into(),
            md_or_beyond(plan.slide_limit_md_without_hot, units),
        ),
        (
            "slide limit with the tool".into(),
            best.map_or("no feasible placement".into(), |b| {
                md_or_beyond(b.slide_limit_md_with_hot, units)
            }),
        ),
        (
            "hook load with the tool".into(),
            wording::hook_load_basis(plan.hook_load_basis).to_string(),
        ),
        (
            "runs".into(),
            format!(
                "{} reduced runs ({} s + {} s, {} friction, {} bit), {} search evaluations, {} search",
                plan.runs,
                plan.spec.duration_s - plan.spec.averaging_s,
                plan.spec.averaging_s,
                plan.spec.friction.scheme,
                format!("{:?}", plan.spec.bit).to_lowercase(),
                plan.evaluations,
                plan.search.name()
            ),
        ),
    ]);
    if let Some((rock, force)) = plan.force_bit_check_n {
        page.paragraph(&format!(
            "Hook load with the tool at TD, recommendation 1: {} from the rock-bit run (mean hook load + WOB gain), {} from a force-bit run at the planned WOB ({:+.1} %).",
            quantity::force(rock, units),
            quantity::force(force, units),
            100.0 * (rock / force - 1.0)
        ));
    }
}

/// Headers of the roadmap table, the columns' units in `units`.
fn roadmap_headers(units: UnitSystem) -> Vec<String> {
    let force = quantity::shown(Kind::Force, units).unit;
    let torque = quantity::shown(Kind::Torque, units).unit;
    let mut out = vec!["bit MD".to_string()];
    for name in ["trip out", "trip in", "sliding", "rot. off", "rot. on"] {
        out.push(format!("{name} {force}"));
    }
    out.push(format!("torque off {torque}"));
    out.push(format!("torque on {torque}"));
    out.push("helical lock-up".into());
    out
}

/// One row per depth of the roadmap, in `units`.
fn roadmap_rows(plan: &SectionPlan, units: UnitSystem) -> Vec<Vec<String>> {
    let number = |si: f64, kind| {
        let s = quantity::shown(kind, units);
        format!("{:.*}", s.digits, si * s.per_si)
    };
    plan.roadmap
        .iter()
        .map(|r| {
            let l = &r.loads;
            let mut row = vec![quantity::length(r.bit_md_m, units)];
            for n in [
                l.trip_out_n,
                l.trip_in_n,
                l.sliding_n,
                l.rotating_off_n,
                l.rotating_on_n,
            ] {
                row.push(number(n, Kind::Force));
            }
            row.push(number(l.torque_off_n_m, Kind::Torque));
            row.push(number(l.torque_on_n_m, Kind::Torque));
            row.push(if r.lock_up { "lock-up" } else { "no" }.into());
            row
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
        "Recommendation {} at each depth: tool {} from the bit, {:.2} Hz, {}",
        rec.rank,
        super::optimize::placements_in(&rec.setting, units),
        rec.setting.frequency_hz,
        quantity::force(rec.setting.amplitude_n, units)
    ));
    page.table(&PER_DEPTH_HEADERS, &per_depth_rows(rec, units));
    super::tool_words::tool_section(page, "At TD", rec.tool_checks_at_td.as_ref(), units);
    if let (Some(flow), Some(at_td)) = (&rec.flow, rec.hydraulics.last()) {
        page.paragraph(&format!(
            "Tool {} at {}: the pressure budget at TD ({} MD); every hydraulic constraint holds at every depth.",
            flow.tool,
            quantity::flow_rate(flow.flow_rate_m3_s, units),
            quantity::length(plan.depths_m[plan.depths_m.len() - 1], units)
        ));
        super::hydraulics::budget_tables(page, at_td, units);
        page.svg(
            "Standpipe pressure against bit depth at the recommended flow, with the pressure limit.",
            &plan_charts::spp_depth_chart(plan, rec, units).to_svg()?,
        );
    }
    page.end_details();
    Ok(())
}
