//! The files of `hotadvisor hydraulics` (MODEL.md Section 14): `hydraulics.html` with the
//! pressure budget, the constraints and the SPP-against-flow chart with the window and the
//! limits, `spp-flow.svg`, and `hydraulics.json`.

use super::{json_bytes, Page};
use crate::analysis::hydraulics::HydraulicsAnalysis;
use crate::hydraulics::{Component, ComponentKind, Constraint, ToolModel};
use crate::output::OutputSet;
use crate::pages::{job_page, provenance};
use crate::report::{LineChart, Marker, ReportError, Series, SeriesStyle};
use crate::scenario::Scenario;
use crate::units::{format_flow_rate, format_pressure};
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

fn optional(x: Option<f64>, scale: f64, digits: usize) -> String {
    x.map_or("-".into(), |v| format!("{:.*}", digits, v * scale))
}

/// The pressure budget table: one row per component, then the SPP.
pub fn budget_rows(analysis: &HydraulicsAnalysis) -> Vec<Vec<String>> {
    let b = &analysis.budget;
    let row = |c: &Component| {
        let kind = serde_json::to_value(c.kind)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default();
        let md = if c.kind == ComponentKind::Surface {
            "-".into()
        } else {
            format!("{:.1}–{:.1}", c.md_from_m, c.md_to_m)
        };
        vec![
            c.name.clone(),
            kind,
            md,
            optional(c.diameter_m, 1e3, 1),
            optional(c.velocity_m_s, 1.0, 2),
            optional(c.reynolds, 1.0, 0),
            optional(c.fanning, 1.0, 5),
            format_pressure(c.pressure_drop_pa),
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
        format_pressure(b.spp_pa),
    ]);
    rows
}

/// The headers of [`budget_rows`].
pub const BUDGET_HEADERS: [&str; 8] = [
    "component",
    "kind",
    "MD m",
    "D or Dh mm",
    "V m/s",
    "Re",
    "Fanning f",
    "pressure drop",
];

/// The constraints table, each value in the unit a driller reads it in.
pub fn constraint_rows(constraints: &[Constraint]) -> Vec<Vec<String>> {
    constraints
        .iter()
        .map(|c| {
            let side = if c.side == crate::hydraulics::Side::Upper {
                "≤"
            } else {
                "≥"
            };
            let (scale, unit, digits) = match c.unit {
                "Pa" => (1e-6, "MPa", 2),
                "W" => (1e-3, "kW", 0),
                "m3/s" => (1e3, "L/s", 2),
                "m/s" => (1.0, "m/s", 2),
                "kg/m3" => (1.0, "kg/m³", 0),
                other => (1.0, other, 1),
            };
            vec![
                constraint_in_words(&c.name),
                format!("{:.*}", digits, c.value * scale),
                format!("{side} {:.*}", digits, c.limit * scale),
                format!("{:.*}", digits, c.margin * scale),
                unit.to_string(),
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

/// The headers of [`constraint_rows`].
pub const CONSTRAINT_HEADERS: [&str; 6] =
    ["constraint", "value", "limit", "margin", "unit", "status"];

/// The summary lines: flow, SPP, ECD, window, tools.
pub fn summary_rows(analysis: &HydraulicsAnalysis) -> Vec<Vec<String>> {
    let b = &analysis.budget;
    let w = &analysis.window;
    let mut rows = vec![
        vec!["flow rate".into(), format_flow_rate(b.flow_rate_m3_s)],
        vec!["standpipe pressure (SPP)".into(), format_pressure(b.spp_pa)],
        vec![
            "ECD at the bit".into(),
            format!(
                "{:.1} kg/m³ ({:.2} ppg; mud {:.1} kg/m³)",
                b.ecd_kg_m3,
                b.ecd_kg_m3 / 119.826_427_316_897,
                b.mud_density_kg_m3
            ),
        ],
        vec![
            "operating window".into(),
            format!(
                "{} to {} (bound by {} / {})",
                format_flow_rate(w.q_min_m3_s),
                format_flow_rate(w.q_max_m3_s),
                constraint_in_words(&w.binding.q_min),
                constraint_in_words(&w.binding.q_max)
            ),
        ],
    ];
    for t in &b.tools {
        rows.push(vec![
            format!("tool {}", t.name),
            format!(
                "{:.2} Hz, Fa {:.1} kN, ΔP {}",
                t.frequency_hz,
                t.amplitude_n / 1e3,
                format_pressure(t.pressure_drop_pa)
            ),
        ]);
    }
    rows
}

/// SPP against flow rate, with the window shaded, the pressure limit, the power limit's curve
/// `η·Ppump/Q` and the flow of the report.
pub fn spp_chart(scenario: &Scenario, analysis: &HydraulicsAnalysis) -> LineChart {
    let mut chart = LineChart::new(
        &format!(
            "Standpipe pressure against flow rate: {} (bit at {:.0} m MD)",
            scenario.name, scenario.operation.bit_md_m
        ),
        "Flow rate (L/s)",
        "SPP (MPa)",
    );
    let points = analysis
        .spp_curve
        .iter()
        .map(|&(q, p)| (q * 1e3, p / 1e6))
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
            .map(|&(q, _)| (q * 1e3, hydraulic / q / 1e6))
            .collect();
        chart.series.push(Series::new(
            "pump power limit η·P/Q",
            curve,
            SeriesStyle::Dashed,
        ));
    }
    if let Some(p) = limits.max_pressure_pa {
        chart.horizontal_markers.push(Marker::new(
            p * limits.pressure_safety_factor / 1e6,
            "pressure limit (rated pressure times the safety factor)",
        ));
    }
    for c in analysis.constraints.iter().filter(|c| c.unit == "m3/s") {
        chart.vertical_markers.push(Marker::new(
            c.limit * 1e3,
            &format!("{} {:.1} L/s", constraint_in_words(&c.name), c.limit * 1e3),
        ));
    }
    let w = &analysis.window;
    chart.shaded_x_ranges.push((
        w.q_min_m3_s * 1e3,
        w.q_max_m3_s * 1e3,
        "operating window".to_string(),
    ));
    chart.vertical_markers.push(Marker::new(
        analysis.budget.flow_rate_m3_s * 1e3,
        &format!("flow {:.1} L/s", analysis.budget.flow_rate_m3_s * 1e3),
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
    let mut page = job_page("Hydraulics: the pressure budget", scenario);
    page.table(&["quantity", "value"], &summary_rows(analysis));
    page.heading(2, "Pressure budget");
    page.table(&BUDGET_HEADERS, &budget_rows(analysis));
    page.heading(2, "Constraints");
    page.table(&CONSTRAINT_HEADERS, &constraint_rows(&analysis.constraints));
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
