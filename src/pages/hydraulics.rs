//! The files of `hotadvisor hydraulics` (MODEL.md Section 14): `hydraulics.html` with the
//! pressure budget, the constraints and the SPP-against-flow chart with the window and the
//! limits, `spp-flow.svg`, and `hydraulics.json`.

use super::{json_bytes, Page};
use crate::analysis::hydraulics::HydraulicsAnalysis;
use crate::hydraulics::{Component, ComponentKind, Constraint, ToolModel};
use crate::output::OutputSet;
use crate::pages::quantity::{self, Kind};
use crate::pages::{job_page, provenance};
use crate::report::{HtmlReport, LineChart, Marker, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::{format_flow_rate, format_pressure, UnitSystem};
use serde_json::{json, Value};

/// The hydraulics object (`hydraulics --json`, and each recommendation's `hydraulics` later):
/// flow, mud, SPP, ECD, the window, every component, constraint and tool.
pub fn hydraulics_object(analysis: &HydraulicsAnalysis) -> Value {
    let b = &analysis.budget;
    json!({
        "flow_rate_m3_s": b.flow_rate_m3_s,
        "mud_density_kg_m3": b.mud_density_kg_m3,
        "spp_Pa": b.spp_pa,
        "ecd_kg_m3": b.ecd_kg_m3,
        "annulus_pressure_drop_Pa": b.annulus_pressure_drop_pa,
        "bit_tvd_m": analysis.system.bit_tvd_m,
        "window": analysis.window,
        "components": b.components,
        "constraints": analysis.constraints,
        "tools": b.tools,
        "rheology": analysis.system.rheology,
        "assumptions": assumptions(analysis),
    })
}

/// The JSON of the command: the hydraulics object plus the scenario, bit depth and provenance.
pub fn hydraulics_json(scenario: &Scenario, analysis: &HydraulicsAnalysis) -> Value {
    let mut v = hydraulics_object(analysis);
    if let Value::Object(map) = &mut v {
        map.insert("scenario".into(), json!(scenario.name));
        map.insert("bit_md_m".into(), json!(scenario.operation.bit_md_m));
        map.insert("provenance".into(), provenance::provenance(scenario));
    }
    v
}

/// The model's assumptions stated in every report (MODEL.md Section 14: "State the defaults
/// as assumptions in every report").
pub fn assumptions(analysis: &HydraulicsAnalysis) -> Vec<String> {
    let system = &analysis.system;
    let mut out = vec![
        "mud: API RP 13D (2006) power law; pipe from θ600/θ300, annulus from θ100/θ3 (the pipe's law in both when only PV/YP are given)".to_string(),
        "friction factor: laminar 16/Re, transitional 16·Re/(3470−1370n)², turbulent a/Re^b, blended as API RP 13D; Re = 8ρV²/τw".into(),
        format!("bit: ΔP = ρQ²/(2·Cd²·At²), Cd {}", system.bit.item.discharge_coefficient),
        "motor no-load, MWD: datum scaled as ρ·Q²; surface equipment: datum scaled as ρ·Q^1.86; motor adds its differential pressure".into(),
        "ECD at the bit = ρ + ΣΔPann/(g·TVD); the HOT changes the pressure inside the string, not the ECD".into(),
        "tool joints, pipe eccentricity, rotation, cuttings load and temperature are left out".into(),
    ];
    for tool in &system.tools {
        out.push(match &tool.item.model {
            ToolModel::Reference(r) => format!(
                "tool `{}`: ΔP = ΔPref·(ρ/ρref)·(Q/Qref)², f = fref·Q/Qref, Fa = Apo·ζ·ΔP with ΔPref {}, fref {} Hz at Qref {}, ρref {} kg/m³, Apo {:.5} m², ζ {}",
                tool.item.name,
                format_pressure(r.pressure_drop_pa),
                r.frequency_hz,
                format_flow_rate(r.flow_rate_m3_s),
                r.density_kg_m3,
                r.pump_open_area_m2,
                r.pulse_ratio
            ),
            ToolModel::Curve { density_kg_m3, .. } => format!(
                "tool `{}`: measured curve interpolated linearly, never extrapolated; ΔP and Fa scaled by ρ/{density_kg_m3} kg/m³, f not",
                tool.item.name
            ),
        });
    }
    out
}

/// A value of a budget column in `units` alone (`-` where the component has none).
fn optional(x: Option<f64>, kind: Option<Kind>, units: UnitSystem, digits: usize) -> String {
    let per_si = kind.map_or(1.0, |k| quantity::shown(k, units).per_si);
    x.map_or("-".into(), |v| format!("{:.*}", digits, v * per_si))
}

/// The pressure budget table in `units` (pressure drops with the other system beside): one
/// row per component, then the SPP.
pub fn budget_rows(analysis: &HydraulicsAnalysis, units: UnitSystem) -> Vec<Vec<String>> {
    let b = &analysis.budget;
    let depth = quantity::shown(Kind::Depth, units);
    let row = |c: &Component| {
        let kind = serde_json::to_value(c.kind)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default();
        let md = if c.kind == ComponentKind::Surface {
            "-".into()
        } else {
            format!(
                "{:.0}–{:.0}",
                c.md_from_m * depth.per_si,
                c.md_to_m * depth.per_si
            )
        };
        let diameter = quantity::shown(Kind::Diameter, units);
        let velocity = quantity::shown(Kind::Velocity, units);
        vec![
            c.name.clone(),
            kind,
            md,
            optional(c.diameter_m, Some(Kind::Diameter), units, diameter.digits),
            optional(c.velocity_m_s, Some(Kind::Velocity), units, velocity.digits),
            optional(c.reynolds, None, units, 0),
            optional(c.fanning, None, units, 5),
            quantity::pressure(c.pressure_drop_pa, units),
        ]
    };
    let mut rows: Vec<Vec<String>> = b.components.iter().map(row).collect();
    let blank = || "".to_string();
    rows.push(vec![
        "SPP (standpipe pressure)".into(),
        blank(),
        blank(),
        blank(),
        blank(),
        blank(),
        blank(),
        quantity::pressure(b.spp_pa, units),
    ]);
    rows
}

/// The headers of [`budget_rows`], the columns' units in `units`.
pub fn budget_headers(units: UnitSystem) -> [String; 8] {
    let unit = |k| quantity::shown(k, units).unit;
    [
        "component".into(),
        "kind".into(),
        format!("MD {}", unit(Kind::Depth)),
        format!("D or Dh {}", unit(Kind::Diameter)),
        format!("V {}", unit(Kind::Velocity)),
        "Re".into(),
        "Fanning f".into(),
        "pressure drop".into(),
    ]
}

/// The constraints table, each value in `units` (the unit column names it).
pub fn constraint_rows(constraints: &[Constraint], units: UnitSystem) -> Vec<Vec<String>> {
    constraints
        .iter()
        .map(|c| {
            let side = if c.side == crate::hydraulics::Side::Upper {
                "≤"
            } else {
                "≥"
            };
            let shown = quantity::kind_of_si_unit(c.unit).map_or(
                quantity::Shown {
                    unit: c.unit,
                    per_si: 1.0,
                    digits: 1,
                },
                |k| quantity::shown(k, units),
            );
            let digits = shown.digits;
            vec![
                constraint_in_words(&c.name),
                format!("{:.*}", digits, c.value * shown.per_si),
                format!("{side} {:.*}", digits, c.limit * shown.per_si),
                format!("{:.*}", digits, c.margin * shown.per_si),
                shown.unit.to_string(),
                if c.ok { "ok".into() } else { "VIOLATED".into() },
            ]
        })
        .collect()
}

/// A hydraulic constraint's name (its JSON identifier, MODEL.md Section 14) in words, e.g.
/// `hole_cleaning_flow` → `least flow for hole cleaning`; a tool's window keeps its tool's
/// name.
pub fn constraint_in_words(name: &str) -> String {
    let (id, tool) = match name.split_once(" (") {
        Some((id, rest)) => (id, Some(rest.trim_end_matches(')'))),
        None => (name, None),
    };
    let words = match id {
        "spp" => "standpipe pressure under the pressure limit",
        "hydraulic_power" => "pump hydraulic power",
        "hole_cleaning_flow" => "least flow for hole cleaning",
        "annular_velocity" => "least annular velocity",
        "motor_flow_min" => "motor's least flow",
        "motor_flow_max" => "motor's highest flow",
        "tool_flow_min" => "tool's least flow",
        "tool_flow_max" => "tool's highest flow",
        "ecd" => "equivalent circulating density at the bit",
        other => return other.replace('_', " "),
    };
    match tool {
        Some(t) => format!("{words} ({t})"),
        None => words.to_string(),
    }
}

/// The pressure budget and the constraints of `analysis` as two tables of `page`, in `units`
/// (the hydraulics page, and each recommendation of optimize and plan).
pub fn budget_tables(page: &mut HtmlReport, analysis: &HydraulicsAnalysis, units: UnitSystem) {
    let headers = budget_headers(units);
    let headers: Vec<&str> = headers.iter().map(String::as_str).collect();
    page.table(&headers, &budget_rows(analysis, units));
    page.table(
        &CONSTRAINT_HEADERS,
        &constraint_rows(&analysis.constraints, units),
    );
}

/// The headers of [`constraint_rows`].
pub const CONSTRAINT_HEADERS: [&str; 6] =
    ["constraint", "value", "limit", "margin", "unit", "status"];

/// The summary lines: flow, SPP, ECD, window, tools.
pub fn summary_rows(analysis: &HydraulicsAnalysis, units: UnitSystem) -> Vec<Vec<String>> {
    let b = &analysis.budget;
    let w = &analysis.window;
    let mut rows = vec![
        vec![
            "flow rate".into(),
            quantity::flow_rate(b.flow_rate_m3_s, units),
        ],
        vec![
            "standpipe pressure (SPP)".into(),
            quantity::pressure(b.spp_pa, units),
        ],
        vec![
            "ECD at the bit".into(),
            format!(
                "{}; mud {}",
                quantity::both(b.ecd_kg_m3, Kind::Density, units),
                quantity::one(b.mud_density_kg_m3, Kind::Density, units)
            ),
        ],
        vec![
            "operating window".into(),
            format!(
                "{} to {} (bound by {} / {})",
                quantity::flow_rate(w.q_min_m3_s, units),
                quantity::flow_rate(w.q_max_m3_s, units),
                constraint_in_words(&w.binding.q_min),
                constraint_in_words(&w.binding.q_max)
            ),
        ],
    ];
    let mut tools: Vec<(usize, Vec<String>)> = b
        .tools
        .iter()
        .zip(tool_labels(b))
        .map(|(t, (number, label))| {
            let value = format!(
                "{:.2} Hz, Fa {}, ΔP {}",
                t.frequency_hz,
                quantity::force(t.amplitude_n, units),
                quantity::pressure(t.pressure_drop_pa, units)
            );
            (number, vec![label, value])
        })
        .collect();
    tools.sort_by_key(|(number, _)| *number);
    rows.extend(tools.into_iter().map(|(_, row)| row));
    rows
}

/// Each tool's number (1 nearest the bit) and label in the budget summary, in the budget's
/// order: `tool agitator 4.75 in` for one; with several, each with its number and MD span,
/// e.g. `tool 2, agitator 4.75 in (3069–3073 m MD)`, since the same tool twice would read
/// as one line repeated.
fn tool_labels(b: &crate::hydraulics::PressureBudget) -> Vec<(usize, String)> {
    use crate::hydraulics::ComponentKind;
    let spans: Vec<(f64, f64)> = b
        .components
        .iter()
        .filter(|c| c.kind == ComponentKind::Hot)
        .map(|c| (c.md_from_m, c.md_to_m))
        .collect();
    if b.tools.len() < 2 || spans.len() != b.tools.len() {
        let one = |(i, t): (usize, &crate::hydraulics::ToolOperatingPoint)| {
            (i + 1, format!("tool {}", t.name))
        };
        return b.tools.iter().enumerate().map(one).collect();
    }
    b.tools
        .iter()
        .zip(&spans)
        .map(|(t, &(top, bottom))| {
            let number = 1 + spans.iter().filter(|s| s.1 > bottom).count();
            let label = format!("tool {number}, {} ({top:.0}–{bottom:.0} m MD)", t.name);
            (number, label)
        })
        .collect()
}

/// SPP against flow rate in the scenario's units, with the window shaded, the pressure
/// limit, the power limit's curve `η·Ppump/Q`, every flow limit and the flow of the report
/// (MODEL.md Section 14).
pub fn spp_chart(scenario: &Scenario, analysis: &HydraulicsAnalysis) -> LineChart {
    let units = scenario.display_units;
    let (flow_unit, per_flow) = quantity::flow_axis(units);
    let (pressure_unit, per_pa) = quantity::pressure_axis(units);
    let mut chart = LineChart::new(
        &format!(
            "Standpipe pressure against flow rate: {} (bit at {})",
            scenario.name,
            quantity::one(scenario.operation.bit_md_m, Kind::Depth, units)
        ),
        &format!("Flow rate ({flow_unit})"),
        &format!("SPP ({pressure_unit})"),
    );
    let points = analysis
        .spp_curve
        .iter()
        .map(|&(q, p)| (q * per_flow, p * per_pa))
        .collect();
    chart.series.push(Series::line("SPP", points));
    let limits = &analysis.limits;
    if let Some(power) = limits.pump_power_w {
        let hydraulic = power * limits.pump_efficiency;
        // Drawn up to 1.3 × the highest SPP or pressure limit, so the low-flow end of the
        // hyperbola does not flatten the SPP curve.
        let top = analysis
            .spp_curve
            .iter()
            .map(|&(_, p)| p)
            .fold(limits.max_pressure_pa.unwrap_or(0.0), f64::max)
            * 1.3;
        let curve = analysis
            .spp_curve
            .iter()
            .filter(|&&(q, _)| q > 0.0 && hydraulic / q <= top)
            .map(|&(q, _)| (q * per_flow, hydraulic / q * per_pa))
            .collect();
        chart.series.push(Series::new(
            "pump power limit η·P/Q",
            curve,
            SeriesStyle::Dashed,
        ));
    }
    if let Some(p) = limits.max_pressure_pa {
        chart.horizontal_markers.push(Marker::new(
            p * limits.pressure_safety_factor * per_pa,
            "pressure limit (rated pressure times the safety factor)",
        ));
    }
    let flow_text = |q: f64| quantity::one(q, Kind::FlowRate, units);
    for c in analysis.constraints.iter().filter(|c| c.unit == "m3/s") {
        chart.vertical_markers.push(Marker::new(
            c.limit * per_flow,
            &format!("{} {}", constraint_in_words(&c.name), flow_text(c.limit)),
        ));
    }
    let w = &analysis.window;
    chart.shaded_x_ranges.push((
        w.q_min_m3_s * per_flow,
        w.q_max_m3_s * per_flow,
        "operating window".to_string(),
    ));
    chart.vertical_markers.push(Marker::new(
        analysis.budget.flow_rate_m3_s * per_flow,
        &format!("flow {}", flow_text(analysis.budget.flow_rate_m3_s)),
    ));
    chart
}

/// All files of the hydraulics report.
pub fn hydraulics_page(
    scenario: &Scenario,
    analysis: &HydraulicsAnalysis,
) -> Result<Page, ReportError> {
    let mut files = OutputSet::new();
    let json = hydraulics_json(scenario, analysis);
    let svg = spp_chart(scenario, analysis).to_svg()?;
    let units = scenario.display_units;
    let mut page = job_page("Hydraulics: the pressure budget", scenario);
    page.table(&["quantity", "value"], &summary_rows(analysis, units));
    page.heading(2, "Pressure budget and constraints");
    budget_tables(&mut page, analysis, units);
    page.heading(2, "SPP against flow rate");
    page.svg(
        &format!(
            "Standpipe pressure against flow rate; shaded: the operating window, bound by the {} and the {}; dashed: the pressure limit, the pump power limit and every flow limit.",
            constraint_in_words(&analysis.window.binding.q_min),
            constraint_in_words(&analysis.window.binding.q_max)
        ),
        &svg,
    );
    page.heading(2, "Assumptions");
    let in_words: Vec<String> = assumptions(analysis)
        .iter()
        .map(|a| a.replace('`', ""))
        .collect();
    page.list(&in_words);
    page.paragraph(&provenance::provenance_line(scenario));
    files.add("hydraulics.html", page.to_html().into_bytes());
    files.add("spp-flow.svg", svg.into_bytes());
    files.add("hydraulics.json", json_bytes(&json));
    Ok(Page { files, json })
}
