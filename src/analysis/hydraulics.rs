//! The scenario's circulating system (MODEL.md Section 14): the string's IDs and ODs, the hole
//! and casing, the bit depth and TVD turned into a [`CirculatingSystem`], and the pressure
//! budget, constraints and operating window of one flow rate.

use crate::hydraulics::{
    evaluate_constraints, operating_window, CirculatingSystem, Conduit, Constraint, HotTool,
    Interval, MdSpan, OperatingWindow, Placed, PressureBudget, ToolError, WindowError,
};
use crate::scenario::{HydraulicsInputs, Scenario};
use crate::string::SectionKind;

/// Why the hydraulics of a scenario cannot be evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HydraulicsError {
    /// The scenario has no hydraulics tables.
    #[error("the scenario has no hydraulics inputs: add the mud's rheology to [fluid] (fann_600 ... or plastic_viscosity and yield_point), [bit] nozzles, and optionally [motor], [mwd], [surface], [[hot_tool]], [pump] and [hydraulic_limits] (see docs/hydraulics.md)")]
    NoInputs,
    /// No catalogue tool of that name.
    #[error("there is no tool `{name}` in the [[hot_tool]] catalogue; the tools are: {known}")]
    UnknownTool {
        /// The name asked for.
        name: String,
        /// The catalogue's names, comma separated.
        known: String,
    },
    /// A flow rate outside a range of the motor or a tool.
    #[error("the flow rate {flow_m3_s:.5} m³/s ({flow_gpm:.0} gpm) is outside the {what} flow range {lo:.5} to {hi:.5} m³/s")]
    FlowOutsideRange {
        /// The flow (m³/s).
        flow_m3_s: f64,
        /// The same in gpm.
        flow_gpm: f64,
        /// Whose range (`motor`, `tool X`).
        what: String,
        /// Range bottom (m³/s).
        lo: f64,
        /// Range top (m³/s).
        hi: f64,
    },
    /// No flow rate satisfies every constraint, or a tool curve fails.
    #[error(transparent)]
    Window(#[from] WindowError),
    /// A tool curve does not reach the flow.
    #[error(transparent)]
    Tool(#[from] ToolError),
    /// A value of the budget is not finite (never printed; the inputs' ranges keep it from
    /// happening, this is the guard behind them).
    #[error("the {what} is not finite ({value}) at {flow_m3_s:.5} m³/s: check the hydraulics inputs of [fluid], [bit], [motor], [mwd], [surface] and [[hot_tool]]")]
    NotFinite {
        /// Which value (`pressure drop of bit nozzles`, `SPP`).
        what: String,
        /// The value.
        value: f64,
        /// The flow (m³/s).
        flow_m3_s: f64,
    },
}

/// The budget if every drop, the SPP and the ECD are finite, else the first that is not.
fn finite(budget: PressureBudget) -> Result<PressureBudget, HydraulicsError> {
    let values = budget
        .components
        .iter()
        .map(|c| (format!("pressure drop of {}", c.name), c.pressure_drop_pa))
        .chain([
            ("SPP".to_string(), budget.spp_pa),
            ("ECD".to_string(), budget.ecd_kg_m3),
        ]);
    for (what, value) in values {
        if !value.is_finite() {
            return Err(HydraulicsError::NotFinite {
                what,
                value,
                flow_m3_s: budget.flow_rate_m3_s,
            });
        }
    }
    Ok(budget)
}

/// The circuit of `scenario` (at its own bit depth) with `tool` in the HOT's place: each
/// section from the bit up becomes the bit, the motor, the MWD, the tool or a pipe interval,
/// and its annulus is split where the casing programme changes the hole.
pub fn circulating_system(
    scenario: &Scenario,
    inputs: &HydraulicsInputs,
    tool: Option<&HotTool>,
) -> CirculatingSystem {
    let bit_md_m = scenario.operation.bit_md_m;
    let mut pipe = Vec::new();
    let mut annulus = Vec::new();
    let (mut motor, mut mwd, mut tools) = (None, None, Vec::new());
    let mut bit_span = MdSpan {
        md_from_m: bit_md_m,
        md_to_m: bit_md_m,
    };
    let mut bottom = bit_md_m;
    for section in &scenario.sections {
        let span = MdSpan {
            md_from_m: (bottom - section.length_m).max(0.0),
            md_to_m: bottom,
        };
        bottom = span.md_from_m;
        let as_pipe = |pipe: &mut Vec<Interval>| {
            if section.inner_diameter_m > 0.0 {
                pipe.push(Interval {
                    name: section.name.clone(),
                    span,
                    conduit: Conduit::Pipe {
                        inner_diameter_m: section.inner_diameter_m,
                    },
                });
            }
        };
        match section.kind {
            SectionKind::Bit => bit_span = span,
            SectionKind::Motor => match inputs.motor {
                Some(m) if motor.is_none() => motor = Some(Placed { span, item: m }),
                _ => as_pipe(&mut pipe),
            },
            SectionKind::Mwd => match inputs.mwd {
                Some(d) if mwd.is_none() => mwd = Some(Placed { span, item: d }),
                _ => as_pipe(&mut pipe),
            },
            SectionKind::Hot => match tool {
                Some(t) => tools.push(Placed {
                    span,
                    item: t.clone(),
                }),
                None => as_pipe(&mut pipe),
            },
            _ => as_pipe(&mut pipe),
        }
        // **Decision**: no annulus across the bit (the mud returns through its junk slots) nor
        // where a section fills the hole.
        if section.kind != SectionKind::Bit {
            annulus.extend(annulus_of(
                scenario,
                &section.name,
                section.outer_diameter_m,
                span,
            ));
        }
    }
    // **Decision**: an MWD datum without an `mwd` section sits at the top of the motor (or the
    // bit): its drop counts, its place only orders the budget.
    if let (None, Some(d)) = (&mwd, inputs.mwd) {
        let at = motor
            .as_ref()
            .map_or(bit_span.md_from_m, |m: &Placed<_>| m.span.md_from_m);
        mwd = Some(Placed {
            span: MdSpan {
                md_from_m: at,
                md_to_m: at,
            },
            item: d,
        });
    }
    pipe.reverse();
    CirculatingSystem {
        density_kg_m3: scenario.fluid.mud_density_kg_per_m3,
        rheology: inputs.rheology,
        surface: inputs.surface,
        pipe,
        motor,
        mwd,
        tools,
        bit: Placed {
            span: bit_span,
            item: inputs.bit,
        },
        annulus,
        bit_tvd_m: scenario.survey.at(bit_md_m).tvd_m,
    }
}

/// The annulus of one section, split at the casing tops and shoes inside its span.
fn annulus_of(scenario: &Scenario, name: &str, od_m: f64, span: MdSpan) -> Vec<Interval> {
    let wellbore = &scenario.wellbore;
    let mut cuts: Vec<f64> = wellbore
        .casings
        .iter()
        .flat_map(|c| [c.top_md_m, c.shoe_md_m])
        .filter(|&md| md > span.md_from_m && md < span.md_to_m)
        .collect();
    cuts.push(span.md_from_m);
    cuts.push(span.md_to_m);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    cuts.windows(2)
        .rev()
        .filter(|w| wellbore.hole_diameter_at(0.5 * (w[0] + w[1])) > od_m)
        .map(|w| {
            let mid = 0.5 * (w[0] + w[1]);
            let where_ = if wellbore.is_cased_at(mid) {
                "annulus, cased"
            } else {
                "annulus, open hole"
            };
            Interval {
                name: format!("{name} ({where_})"),
                span: MdSpan {
                    md_from_m: w[0],
                    md_to_m: w[1],
                },
                conduit: Conduit::Annulus {
                    hole_diameter_m: wellbore.hole_diameter_at(mid),
                    pipe_outer_diameter_m: od_m,
                },
            }
        })
        .collect()
}

/// The catalogue tool named `name`, or the first entry when `name` is `None` (`None` for an
/// empty catalogue).
pub fn catalogue_tool<'a>(
    inputs: &'a HydraulicsInputs,
    name: Option<&str>,
) -> Result<Option<&'a HotTool>, HydraulicsError> {
    match name {
        None => Ok(inputs.tools.first()),
        Some(name) => inputs
            .tools
            .iter()
            .find(|t| t.name == name)
            .map(Some)
            .ok_or_else(|| HydraulicsError::UnknownTool {
                name: name.to_string(),
                known: inputs
                    .tools
                    .iter()
                    .map(|t| format!("`{}`", t.name))
                    .collect::<Vec<_>>()
                    .join(", "),
            }),
    }
}

/// The hydraulics of one flow rate: the circuit, its budget, every constraint and the window.
#[derive(Debug, Clone, PartialEq)]
pub struct HydraulicsAnalysis {
    /// The circuit.
    pub system: CirculatingSystem,
    /// The budget at the flow.
    pub budget: PressureBudget,
    /// Every constraint at the flow.
    pub constraints: Vec<Constraint>,
    /// The operating window.
    pub window: OperatingWindow,
    /// SPP against flow rate across and around the window, (m³/s, Pa), for the chart.
    pub spp_curve: Vec<(f64, f64)>,
    /// The limits.
    pub limits: crate::hydraulics::HydraulicLimits,
}

/// Points of the SPP-against-flow chart.
const CURVE_POINTS: usize = 61;

impl HydraulicsAnalysis {
    /// The hydraulics of `scenario` (at its bit depth) at `flow_rate_m3_s` with the catalogue
    /// tool `tool` (default the first). A flow outside the motor's or a tool's range and an
    /// empty window are errors.
    pub fn compute(
        scenario: &Scenario,
        flow_rate_m3_s: f64,
        tool: Option<&str>,
    ) -> Result<HydraulicsAnalysis, HydraulicsError> {
        let inputs = scenario
            .hydraulics
            .as_ref()
            .ok_or(HydraulicsError::NoInputs)?;
        let system = circulating_system(scenario, inputs, catalogue_tool(inputs, tool)?);
        let ranges = system
            .motor
            .iter()
            .map(|m| ("motor".to_string(), m.item.flow_range_m3_s))
            .chain(
                system
                    .tools
                    .iter()
                    .map(|t| (format!("tool `{}`", t.item.name), t.item.flow_range_m3_s)),
            );
        for (what, (lo, hi)) in ranges {
            if flow_rate_m3_s < lo || flow_rate_m3_s > hi {
                return Err(HydraulicsError::FlowOutsideRange {
                    flow_m3_s: flow_rate_m3_s,
                    flow_gpm: flow_rate_m3_s / crate::units::US_GALLON_M3 * 60.0,
                    what,
                    lo,
                    hi,
                });
            }
        }
        let limits = inputs.limits;
        let budget = finite(system.budget(flow_rate_m3_s)?)?;
        let window = operating_window(&system, &limits)?;
        let constraints = evaluate_constraints(&system, &limits, &budget);
        let (lo, hi) = chart_span(&system, &window, flow_rate_m3_s);
        let spp_curve = (0..CURVE_POINTS)
            .map(|i| lo + (hi - lo) * i as f64 / (CURVE_POINTS - 1) as f64)
            .map(|q| Ok((q, finite(system.budget(q)?)?.spp_pa)))
            .collect::<Result<_, HydraulicsError>>()?;
        Ok(HydraulicsAnalysis {
            system,
            budget,
            constraints,
            window,
            spp_curve,
            limits,
        })
    }
}

/// The flow span of the chart: half the window's bottom to 1.3 × its top (and the flow), kept
/// within every tool curve (never extrapolated).
fn chart_span(system: &CirculatingSystem, window: &OperatingWindow, flow: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (
        0.5 * window.q_min_m3_s.min(flow),
        1.3 * window.q_max_m3_s.max(flow),
    );
    for tool in &system.tools {
        if let crate::hydraulics::ToolModel::Curve { rows, .. } = &tool.item.model {
            lo = lo.max(rows[0].flow_rate_m3_s);
            hi = hi.min(rows[rows.len() - 1].flow_rate_m3_s);
        }
    }
    (lo, hi)
}

/// A catalogue tool and the operating window of flow rates with it in the string.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolWindow {
    /// Its index in the `[[hot_tool]]` catalogue.
    pub tool_index: usize,
    /// The tool.
    pub tool: HotTool,
    /// Where every constraint of MODEL.md Section 14 holds (m³/s).
    pub window: OperatingWindow,
}

/// Each catalogue tool's window at the scenario's bit depth, `None` without a catalogue; a
/// tool whose window is empty is left out, and when every tool's is, the last conflict is the
/// error.
pub fn tool_windows(scenario: &Scenario) -> Result<Option<Vec<ToolWindow>>, HydraulicsError> {
    let Some(inputs) = scenario.hydraulics.as_ref().filter(|h| !h.tools.is_empty()) else {
        return Ok(None);
    };
    let mut out = Vec::new();
    let mut last_error = None;
    for (tool_index, tool) in inputs.tools.iter().enumerate() {
        match operating_window(
            &circulating_system(scenario, inputs, Some(tool)),
            &inputs.limits,
        ) {
            Ok(window) => out.push(ToolWindow {
                tool_index,
                tool: tool.clone(),
                window,
            }),
            Err(e) => last_error = Some(e),
        }
    }
    match (out.is_empty(), last_error) {
        (true, Some(e)) => Err(e.into()),
        _ => Ok(Some(out)),
    }
}

/// A note for each catalogue tool that `kept` (the windows a search uses) leaves out, naming
/// the tool and why: the first of `cases` (the scenario, or a plan's one per bit depth) where
/// its operating window is empty, else that its windows at the depths have no flow in common
/// (issue 32 item 4: an input the run does not use is reported, never dropped without a word).
pub fn left_out_notes(cases: &[Scenario], kept: &[ToolWindow]) -> Vec<String> {
    let Some(inputs) = cases.first().and_then(|c| c.hydraulics.as_ref()) else {
        return Vec::new();
    };
    let left_out = inputs
        .tools
        .iter()
        .enumerate()
        .filter(|(i, _)| !kept.iter().any(|w| w.tool_index == *i));
    left_out
        .map(|(i, tool)| {
            let why = cases.iter().find_map(|case| {
                let inputs = case.hydraulics.as_ref()?;
                let system = circulating_system(case, inputs, Some(tool));
                operating_window(&system, &inputs.limits)
                    .err()
                    .map(|e| format!("at bit depth {:.1} m MD {e}", case.operation.bit_md_m))
            });
            let why = why.unwrap_or_else(|| {
                format!(
                    "its operating windows at the {} bit depths have no flow rate in common",
                    cases.len()
                )
            });
            format!(
                "catalogue tool `{}` (hot_tool[{i}]) is left out of the search: {why}",
                tool.name
            )
        })
        .collect()
}

/// The windows that hold at every one of `per_depth` (the same tools at each bit depth of a
/// plan, MODEL.md Section 14: the constraints hold at every depth); a tool whose windows do not
/// overlap is left out.
pub fn common_windows(per_depth: &[Vec<ToolWindow>]) -> Vec<ToolWindow> {
    let Some(first) = per_depth.first() else {
        return Vec::new();
    };
    first
        .iter()
        .filter_map(|w| {
            let mut common = w.clone();
            for depth in &per_depth[1..] {
                let theirs = &depth.iter().find(|o| o.tool_index == w.tool_index)?.window;
                let mine = &mut common.window;
                if theirs.q_min_m3_s > mine.q_min_m3_s {
                    mine.q_min_m3_s = theirs.q_min_m3_s;
                    mine.binding.q_min.clone_from(&theirs.binding.q_min);
                }
                if theirs.q_max_m3_s < mine.q_max_m3_s {
                    mine.q_max_m3_s = theirs.q_max_m3_s;
                    mine.binding.q_max.clone_from(&theirs.binding.q_max);
                }
            }
            (common.window.q_min_m3_s <= common.window.q_max_m3_s).then_some(common)
        })
        .collect()
}

/// The hydraulics of a recommendation: each HOT at its placement from the bit, bit first
/// (the string rebuilt as the mesh is), at `flow_rate_m3_s` with the catalogue tool `tool`
/// in every HOT's place (MODEL.md Sections 14 and 15: every tool's drop counts).
pub fn at_placement(
    scenario: &Scenario,
    placements_m: &[f64],
    flow_rate_m3_s: f64,
    tool: &str,
) -> Result<HydraulicsAnalysis, HydraulicsError> {
    let mut at = scenario.clone();
    if let Ok(sections) = crate::string::place_hots(&scenario.sections, placements_m) {
        at.sections = sections;
    }
    HydraulicsAnalysis::compute(&at, flow_rate_m3_s, Some(tool))
}
