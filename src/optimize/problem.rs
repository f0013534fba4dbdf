//! The HOT placement problem as an [`Objective`]: decision variables (amplitude,
//! frequency, placement) in the scenario's search box, each evaluation a reduced-time run,
//! and the constraints of MODEL.md Sections 9–10.

use super::candidate::FlowChoice;
use super::error::OptimizeError;
use super::phases::PhaseObjective;
use crate::analysis::hydraulics::ToolWindow;
use crate::analysis::resonance_rule;
use crate::dynamics::RunSpec;
use crate::modal::{Mode, ResonanceRule};
use crate::scenario::HotSetting;
use crate::scenario::{PlacementSnap, Scenario};
use crate::string::SectionKind;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

/// What the optimizer's decision variables are.
#[derive(Debug, Clone, PartialEq)]
pub enum SearchBox {
    /// The free (Fa, f) box of MODEL.md Section 10 and the placement: for studies.
    Free,
    /// Fa and f fixed by `[[optimize.tool_curve]]` at the planned flow; the placement only.
    ToolCurve(f64, f64),
    /// The flow rate within each catalogue tool's window, the tool and the placement; Fa and
    /// f follow from the flow (MODEL.md Sections 10 and 14).
    Flow(Vec<ToolWindow>),
}

impl SearchBox {
    /// The label of the search in pages and JSON.
    pub fn label(&self) -> &'static str {
        match self {
            SearchBox::Free => "free (Fa, f) box (study)",
            SearchBox::ToolCurve(..) => "tool curve at the planned flow rate",
            SearchBox::Flow(_) => "flow rate, tool and placement (Fa and f follow from the flow)",
        }
    }
}

/// Flow rates searched are rounded to this (m³/s, 0.01 L/s).
const FLOW_STEP_M3_S: f64 = 1e-5;

/// The optimization problem on one scenario.
pub struct HotProblem<'a> {
    pub(super) scenario: &'a Scenario,
    pub(super) spec: RunSpec,
    pub(super) rule: ResonanceRule,
    fixed_hot: Option<(f64, f64)>,
    pub(super) search_box: SearchBox,
    /// Axial modes by what they depend on (see `modes_at`).
    pub(super) modes: Mutex<BTreeMap<Vec<u64>, Arc<Vec<Mode>>>>,
    tools: usize,
    pub(super) phase_objective: PhaseObjective,
}

impl<'a> HotProblem<'a> {
    /// The problem with the scenario's box and constraints, evaluated with `spec` (normally
    /// the reduced run). With a tool curve, amplitude and frequency are fixed to what the
    /// tool delivers at the planned flow rate and only the placement is searched; with a
    /// `[[hot_tool]]` catalogue the flow rate (within each tool's window at the scenario's bit
    /// depth), the tool and the placement are.
    pub fn new(scenario: &'a Scenario, spec: RunSpec) -> Result<HotProblem<'a>, OptimizeError> {
        let windows = crate::analysis::hydraulics::tool_windows(scenario)?;
        Self::with_windows(scenario, spec, windows)
    }

    /// [`HotProblem::new`] with the tools' flow windows given (a plan's, common to every
    /// depth); `None` = the free box (or the tool curve).
    pub fn with_windows(
        scenario: &'a Scenario,
        spec: RunSpec,
        windows: Option<Vec<ToolWindow>>,
    ) -> Result<HotProblem<'a>, OptimizeError> {
        let o = &scenario.optimize;
        let rule = resonance_rule(scenario);
        let fixed_hot = match o.tool_curve.as_slice() {
            [] => None,
            curve => {
                let q = scenario
                    .operation
                    .flow_rate_m3_per_s
                    .ok_or(OptimizeError::NoPlannedFlowRate)?;
                let (lo, hi) = (
                    curve[0].flow_rate_m3_per_s,
                    curve[curve.len() - 1].flow_rate_m3_per_s,
                );
                if q < lo || q > hi {
                    return Err(OptimizeError::FlowRateOutsideToolCurve {
                        flow_rate_m3_s: q,
                        curve_low_m3_s: lo,
                        curve_high_m3_s: hi,
                    });
                }
                let i = curve
                    .windows(2)
                    .position(|w| q <= w[1].flow_rate_m3_per_s)
                    .unwrap_or(0);
                let (a, b) = (curve[i], curve[i + 1]);
                let t = (q - a.flow_rate_m3_per_s) / (b.flow_rate_m3_per_s - a.flow_rate_m3_per_s);
                Some((
                    a.amplitude_n + t * (b.amplitude_n - a.amplitude_n),
                    a.frequency_hz + t * (b.frequency_hz - a.frequency_hz),
                ))
            }
        };
        let search_box = match (fixed_hot, windows) {
            (Some((a, f)), _) => SearchBox::ToolCurve(a, f),
            (None, Some(w)) if !w.is_empty() => SearchBox::Flow(w),
            (None, Some(_)) => return Err(OptimizeError::NoFeasibleFlowRate),
            (None, None) => SearchBox::Free,
        };
        let tools = scenario.hot.tool_count();
        let (lo, hi) = o.placement_m;
        let spread_m = (tools - 1) as f64 * scenario.hot.min_spacing_m;
        if spread_m > hi - lo + 1e-9 {
            return Err(OptimizeError::PlacementBoxTooShort {
                low_m: lo,
                high_m: hi,
                tools,
                min_spacing_m: scenario.hot.min_spacing_m,
                spread_m,
            });
        }
        Ok(HotProblem {
            scenario,
            spec,
            rule,
            fixed_hot,
            search_box,
            modes: Mutex::new(BTreeMap::new()),
            tools,
            phase_objective: scenario.optimize.phase_objective,
        })
    }

    /// Number of tools searched (the scenario's HOT sections).
    pub fn tools(&self) -> usize {
        self.tools
    }

    /// The placement box of tool `i` (0 = tool 1) given the tool below at `below_m`: tool 1
    /// leaves room above it for the others at the least spacing; tool i+1 starts one spacing
    /// above tool i (MODEL.md Section 15).
    fn tool_box(&self, i: usize, below_m: f64) -> (f64, f64) {
        let (lo, hi) = self.scenario.optimize.placement_m;
        let s = self.scenario.hot.min_spacing_m;
        let hi_i = hi - (self.tools - 1 - i) as f64 * s;
        match i {
            0 => (lo, hi_i),
            _ => (below_m + s, hi_i.max(below_m + s)),
        }
    }

    /// Decision variables of the tool-1 search (flow or Fa, f, and tool 1's placement).
    pub(super) fn base_dims(&self) -> usize {
        match &self.search_box {
            SearchBox::ToolCurve(..) => 1,
            SearchBox::Free => 3,
            SearchBox::Flow(windows) => 2 + usize::from(windows.len() > 1),
        }
    }

    /// The further tools' placements of a point of the unit cube, tool 1 at `placement_m`:
    /// each in its box above the one below, snapped.
    fn further_of(&self, x: &[f64], placement_m: f64) -> crate::scenario::FurtherPlacements {
        let mut below = placement_m;
        let mut out = Vec::new();
        for i in 1..self.tools {
            let t = x.get(self.base_dims() + i - 1).copied().unwrap_or(0.0);
            let (lo, hi) = self.tool_box(i, below);
            below = self.snap_in(lo + (hi - lo) * t.clamp(0.0, 1.0), (lo, hi));
            out.push(below);
        }
        crate::scenario::FurtherPlacements::new(&out).unwrap_or_default()
    }

    /// The resonance rule in force.
    pub fn rule(&self) -> ResonanceRule {
        self.rule
    }

    /// Amplitude and frequency fixed by the tool curve, if any.
    pub fn fixed_hot(&self) -> Option<(f64, f64)> {
        self.fixed_hot
    }

    /// What the search varies.
    pub fn search_box(&self) -> &SearchBox {
        &self.search_box
    }

    /// The flow rate and tool of a point of the unit cube (flow search only): x[0] the flow
    /// within the tool's window, x[2] the tool when the catalogue has several.
    pub fn flow_of(&self, x: &[f64]) -> Option<FlowChoice> {
        let SearchBox::Flow(windows) = &self.search_box else {
            return None;
        };
        let pick = x.get(2).map_or(0, |&t| {
            ((t.clamp(0.0, 1.0) * windows.len() as f64) as usize).min(windows.len() - 1)
        });
        let w = &windows[pick];
        let (lo, hi) = (w.window.q_min_m3_s, w.window.q_max_m3_s);
        let q = lo + (hi - lo) * x[0].clamp(0.0, 1.0);
        // Rounded to the step, inside the window.
        let q = ((q / FLOW_STEP_M3_S).round() * FLOW_STEP_M3_S).clamp(lo, hi);
        Some(FlowChoice {
            flow_rate_m3_s: q,
            tool_index: w.tool_index,
            tool: w.tool.name.clone(),
        })
    }

    /// The HOT setting of a point in the unit cube (snapped).
    pub fn setting_of(&self, x: &[f64]) -> HotSetting {
        let o = &self.scenario.optimize;
        if let Some(flow) = self.flow_of(x) {
            let windows = match &self.search_box {
                SearchBox::Flow(w) => w,
                _ => unreachable!("flow_of is Some only for a flow search"),
            };
            let w = windows
                .iter()
                .find(|w| w.tool_index == flow.tool_index)
                .unwrap_or(&windows[0]);
            let at = w.tool.at(
                self.scenario.fluid.mud_density_kg_per_m3,
                flow.flow_rate_m3_s,
            );
            let (amplitude_n, frequency_hz) =
                at.map_or((f64::NAN, f64::NAN), |p| (p.amplitude_n, p.frequency_hz));
            let lerp = |(lo, hi): (f64, f64), t: f64| lo + (hi - lo) * t.clamp(0.0, 1.0);
            let placement_m =
                self.snap_in(lerp(self.tool_box(0, 0.0), x[1]), self.tool_box(0, 0.0));
            return HotSetting {
                amplitude_n,
                frequency_hz,
                placement_m,
                further_placements_m: self.further_of(x, placement_m),
            };
        }
        let lerp = |(lo, hi): (f64, f64), t: f64| lo + (hi - lo) * t.clamp(0.0, 1.0);
        let tool_1 = self.tool_box(0, 0.0);
        let (amplitude, frequency, placement) = match self.fixed_hot {
            Some((a, f)) => (a, f, lerp(tool_1, x[0])),
            None => (
                lerp(o.amplitude_n, x[0]),
                lerp(o.frequency_hz, x[1]),
                lerp(tool_1, x[2]),
            ),
        };
        let placement_m = self.snap_in(placement, tool_1);
        HotSetting {
            amplitude_n: if self.fixed_hot.is_some() {
                amplitude
            } else {
                (amplitude / 100.0).round() * 100.0
            },
            frequency_hz: if self.fixed_hot.is_some() {
                frequency
            } else {
                (frequency * 100.0).round() / 100.0
            },
            placement_m,
            further_placements_m: self.further_of(x, placement_m),
        }
    }

    /// A placement snapped to an element or pipe-joint position inside the box (m).
    pub fn snap_placement(&self, placement_m: f64) -> f64 {
        self.snap_in(placement_m, self.scenario.optimize.placement_m)
    }

    /// A placement snapped to an element or pipe-joint position inside `(lo, hi)` (m).
    fn snap_in(&self, placement_m: f64, (lo, hi): (f64, f64)) -> f64 {
        let o = &self.scenario.optimize;
        let (origin, step) = match o.snap {
            PlacementSnap::Element => (0.0, self.scenario.dynamics.element_length_m),
            PlacementSnap::Joint => {
                let sections = &self.scenario.sections;
                let first = sections
                    .iter()
                    .position(|s| s.joint_length_m.is_some() && s.kind != SectionKind::Hot);
                match first {
                    Some(i) => (
                        sections[..i]
                            .iter()
                            .filter(|s| s.kind != SectionKind::Hot)
                            .map(|s| s.length_m)
                            .sum(),
                        sections[i].joint_length_m.unwrap_or(9.144),
                    ),
                    None => (0.0, self.scenario.dynamics.element_length_m),
                }
            }
        };
        let snapped = origin + ((placement_m - origin) / step).round() * step;
        if snapped < lo - 1e-9 {
            snapped + step
        } else if snapped > hi + 1e-9 {
            snapped - step
        } else {
            snapped
        }
        .clamp(lo.min(hi), hi.max(lo))
    }

    /// The point of the unit cube of `start` (a warm start for the search; the inverse of
    /// [`HotProblem::setting_of`], clamped into the box).
    pub fn point_of(&self, start: &StartPoint) -> Vec<f64> {
        let flow = start.flow.map(|(tool_index, flow_rate_m3_s)| FlowChoice {
            flow_rate_m3_s,
            tool_index,
            tool: String::new(),
        });
        let unit = self.unit(&start.setting, flow.as_ref());
        unit.into_iter().map(|u| u.clamp(0.0, 1.0)).collect()
    }

    /// A setting's point in the unit cube (the inverse of [`HotProblem::setting_of`]).
    pub(super) fn unit(&self, setting: &HotSetting, flow: Option<&FlowChoice>) -> Vec<f64> {
        let mut unit = self.tool_1_unit(setting, flow);
        let mut below = setting.placement_m;
        for (i, d) in setting
            .further_placements_m
            .to_vec()
            .into_iter()
            .enumerate()
        {
            let (lo, hi) = self.tool_box(i + 1, below);
            unit.push(if hi > lo {
                ((d - lo) / (hi - lo)).clamp(0.0, 1.0)
            } else {
                0.0
            });
            below = d;
        }
        unit
    }

    /// The tool-1 coordinates of a setting in the unit cube.
    fn tool_1_unit(&self, setting: &HotSetting, flow: Option<&FlowChoice>) -> Vec<f64> {
        let o = &self.scenario.optimize;
        let tool_1 = self.tool_box(0, 0.0);
        let inv = |(lo, hi): (f64, f64), v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.0 };
        if let (SearchBox::Flow(windows), Some(flow)) = (&self.search_box, flow) {
            let pick = windows
                .iter()
                .position(|w| w.tool_index == flow.tool_index)
                .unwrap_or(0);
            let w = &windows[pick].window;
            let mut unit = vec![
                inv((w.q_min_m3_s, w.q_max_m3_s), flow.flow_rate_m3_s),
                inv(tool_1, setting.placement_m),
            ];
            if windows.len() > 1 {
                unit.push((pick as f64 + 0.5) / windows.len() as f64);
            }
            return unit;
        }
        match self.fixed_hot {
            Some(_) => vec![inv(tool_1, setting.placement_m)],
            None => vec![
                inv(o.amplitude_n, setting.amplitude_n),
                inv(o.frequency_hz, setting.frequency_hz),
                inv(tool_1, setting.placement_m),
            ],
        }
    }
}

/// A setting given by its values for the search to start from (a warm start): the advice
/// standing before a re-plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartPoint {
    /// Amplitude, frequency and placements.
    pub setting: HotSetting,
    /// On a flow search, the catalogue tool's index and the flow rate (m³/s).
    pub flow: Option<(usize, f64)>,
}
