//! The HOT placement problem as an [`Objective`]: decision variables (amplitude,
//! frequency, placement) in the scenario's search box, each evaluation a reduced-time run,
//! and the constraints of MODEL.md Sections 9–10.

use super::error::OptimizeError;
use super::phases::{self, PhaseObjective, PhaseOutcome};
use super::Rejection;
use crate::analysis::hydraulics::ToolWindow;
use crate::analysis::{axial_chain, model_with_tools_at, resonance_rule, RunMetrics};
use crate::dynamics::{simulate, DynamicModel, RunSpec, SimulationResult};
use crate::modal::{Mode, ResonanceRule};
use crate::scenario::HotSetting;
use crate::scenario::{PlacementSnap, Scenario};
use crate::solve::Objective;
use crate::string::SectionKind;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

/// The resonance check of one candidate (MODEL.md Section 9).
#[derive(Debug, Clone, Serialize)]
pub struct ResonanceSummary {
    /// Relative distance to the nearest strongly coupled mode, `min |f − fn|/fn` (∞ if none).
    pub margin: f64,
    /// That mode's frequency (Hz).
    pub nearest_mode_hz: Option<f64>,
    /// Its coupling |φ(bit)|·|φ(HOT)|.
    pub coupling: f64,
    /// Whether the frequency is inside the resonance margin.
    pub violates: bool,
}

/// The flow rate and catalogue tool of a candidate searched on the flow (MODEL.md Section 14):
/// its amplitude and frequency are what the tool delivers at this flow.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlowChoice {
    /// Flow rate Q (m³/s), inside the tool's operating window.
    pub flow_rate_m3_s: f64,
    /// The tool's index in the `[[hot_tool]]` catalogue.
    pub tool_index: usize,
    /// The tool's name.
    pub tool: String,
}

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

/// One evaluated HOT setting.
#[derive(Debug, Clone, Serialize)]
pub struct Candidate {
    /// The setting (placement snapped).
    pub setting: HotSetting,
    /// The run's metrics (NaN when the setting could not be run).
    pub metrics: RunMetrics,
    /// Mean WOB minus the set point (N).
    pub wob_gain_n: f64,
    /// Resonance check.
    pub resonance: ResonanceSummary,
    /// Whether every constraint holds.
    pub feasible: bool,
    /// Why it is infeasible (empty when feasible).
    pub rejections: Vec<Rejection>,
    /// The flow rate and tool, when the search is on the flow.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow: Option<FlowChoice>,
    /// Every tool's placement (m from the bit), bit first, with several tools.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub placements_m: Vec<f64>,
    /// Each relative phase's outcome, with several tools (MODEL.md Section 15).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub phases: Vec<PhaseOutcome>,
    /// What `metrics.drag_reduction` is over the phases (`mean` or `worst`), with several
    /// tools.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub objective: Option<PhaseObjective>,
}

/// The optimization problem on one scenario.
pub struct HotProblem<'a> {
    scenario: &'a Scenario,
    spec: RunSpec,
    rule: ResonanceRule,
    fixed_hot: Option<(f64, f64)>,
    search_box: SearchBox,
    modes: Mutex<BTreeMap<Vec<u64>, Arc<Vec<Mode>>>>,
    tools: usize,
    phase_objective: PhaseObjective,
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
    fn base_dims(&self) -> usize {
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

    fn unit(&self, setting: &HotSetting, flow: Option<&FlowChoice>) -> Vec<f64> {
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

    /// Axial modes of the string with the HOTs at `placements_m` (the model's), in the band
    /// the box needs; shared by every phase of a candidate.
    pub fn modes_at(&self, model: &DynamicModel, placements_m: &[f64]) -> Arc<Vec<Mode>> {
        let key: Vec<u64> = placements_m.iter().map(|d| d.to_bits()).collect();
        if let Some(m) = self.modes.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return m;
        }
        let chain = axial_chain(model, &self.spec);
        let rho = self.scenario.fluid.mud_density_kg_per_m3;
        let top = match &self.search_box {
            SearchBox::Flow(windows) => windows
                .iter()
                .filter_map(|w| w.tool.at(rho, w.window.q_max_m3_s).ok())
                .map(|p| p.frequency_hz)
                .fold(0.0, f64::max),
            _ => self
                .fixed_hot
                .map_or(self.scenario.optimize.frequency_hz.1, |(_, f)| f),
        };
        let modes = Arc::new(
            chain
                .modes_in_band(0.0, top * (1.0 + self.rule.relative_margin) + 1.0)
                .unwrap_or_default(),
        );
        if let Ok(mut cache) = self.modes.lock() {
            cache.insert(key, modes.clone());
        }
        modes
    }

    /// Evaluate one setting with a given run spec (the optimizer's, or another for the
    /// uncertainty re-evaluation).
    pub fn evaluate_setting(&self, setting: HotSetting, spec: &RunSpec) -> Candidate {
        let limit = self.scenario.optimize.wob_fluctuation_limit;
        let failed = |why: Rejection| Candidate {
            setting,
            metrics: RunMetrics::not_run(),
            wob_gain_n: f64::NAN,
            resonance: ResonanceSummary {
                margin: f64::NAN,
                nearest_mode_hz: None,
                coupling: f64::NAN,
                violates: true,
            },
            feasible: false,
            rejections: vec![why],
            flow: None,
            placements_m: Vec::new(),
            phases: Vec::new(),
            objective: None,
        };
        let placements = setting.placements_m();
        let (_, model) = match model_with_tools_at(self.scenario, &placements) {
            Ok(m) => m,
            Err(e) => return failed(Rejection::Placement(e)),
        };
        let run_spec = spec.with_hot(setting.amplitude_n, setting.frequency_hz);
        // Every phase on the one model (MODEL.md Section 15); one tool: one run.
        let phase_set = phases::phase_set(self.tools);
        let runs: Result<Vec<SimulationResult>, _> = phase_set
            .par_iter()
            .map(|phase| {
                let spec = RunSpec {
                    extra_sources: phases::extra_sources(setting.amplitude_n, phase, 1.0),
                    ..run_spec
                };
                simulate(&model, &spec, setting.placement_m, Vec::new())
            })
            .collect();
        let runs = match runs {
            Ok(r) => r,
            Err(e) => {
                return failed(Rejection::Run(crate::analysis::with_origin(
                    self.scenario,
                    e,
                )));
            }
        };
        let several = self.tools > 1;
        let metrics = match several {
            true => phases::metrics_over_phases(&runs, self.phase_objective),
            false => RunMetrics::of(&runs[0]),
        };
        let wob_gain_n = runs.iter().map(|r| r.wob_gain_n).sum::<f64>() / runs.len() as f64;
        let modes = self.modes_at(&model, &placements);
        let check = self
            .rule
            .check(setting.frequency_hz, &modes, &model.hot_force_nodes());
        let mut rejections = Vec::new();
        if metrics.wob_fluctuation_ratio > limit {
            rejections.push(Rejection::WobFluctuation {
                ratio: metrics.wob_fluctuation_ratio,
                limit,
            });
        }
        if check.violates {
            rejections.push(Rejection::Resonance {
                frequency_hz: setting.frequency_hz,
                relative_margin: self.rule.relative_margin,
                mode_hz: check.nearest_strong_mode_hz,
                coupling: check.nearest_strong_coupling,
            });
        }
        Candidate {
            setting,
            metrics,
            wob_gain_n,
            resonance: ResonanceSummary {
                margin: check.margin,
                nearest_mode_hz: check.nearest_strong_mode_hz,
                coupling: check.nearest_strong_coupling,
                violates: check.violates,
            },
            feasible: rejections.is_empty(),
            rejections,
            flow: None,
            placements_m: if several { placements } else { Vec::new() },
            phases: match several {
                true => phase_set
                    .iter()
                    .zip(&runs)
                    .map(|(phase, run)| phases::outcome(phase, run))
                    .collect(),
                false => Vec::new(),
            },
            objective: several.then_some(self.phase_objective),
        }
    }
}

impl Objective for HotProblem<'_> {
    type Output = Candidate;

    fn dims(&self) -> usize {
        self.base_dims() + self.tools - 1
    }

    fn snap(&self, x: &[f64]) -> Vec<f64> {
        self.unit(&self.setting_of(x), self.flow_of(x).as_ref())
    }

    fn evaluate(&self, snapped: &[f64]) -> (Candidate, f64, bool) {
        let mut candidate = self.evaluate_setting(self.setting_of(snapped), &self.spec);
        candidate.flow = self.flow_of(snapped);
        let limit = self.scenario.optimize.wob_fluctuation_limit;
        let mut score = if candidate.metrics.drag_reduction.is_finite() {
            candidate.metrics.drag_reduction
        } else {
            -1.0
        };
        if candidate.metrics.wob_fluctuation_ratio > limit {
            score -= 0.2 + 2.0 * (candidate.metrics.wob_fluctuation_ratio - limit);
        }
        if candidate.resonance.violates && candidate.resonance.margin.is_finite() {
            score -= 0.2 + (self.rule.relative_margin - candidate.resonance.margin);
        }
        let feasible = candidate.feasible;
        (candidate, score, feasible)
    }
}
