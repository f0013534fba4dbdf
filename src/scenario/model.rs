//! The validated scenario (SI units throughout).

use super::hot_setting::{FurtherPlacements, HotSetting};
use crate::dynamics::{DynamicsSettings, ExcitationMode, FrictionParams};
use crate::hydraulics::{Bit, FlowDatum, HotTool, HydraulicLimits, Motor, Rheology};
use crate::string::Section;
use crate::survey::{Survey, Tortuosity};
use crate::units::UnitSystem;
use crate::wellbore::Wellbore;
use serde::Serialize;
use std::path::PathBuf;
use std::sync::Arc;

/// Drilling fluid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Fluid {
    /// Mud density ρm (kg/m³), same inside and outside the pipe.
    pub mud_density_kg_per_m3: f64,
}

/// The operating point while sliding.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Operation {
    /// Bit depth (m MD).
    pub bit_md_m: f64,
    /// WOB set point (N).
    pub wob_n: f64,
    /// Rate of penetration = sliding velocity vs (m/s).
    pub rop_m_per_s: f64,
    /// Planned flow rate (m³/s).
    pub flow_rate_m3_per_s: Option<f64>,
    /// Travelling-block weight added to hook loads (N).
    pub block_weight_n: f64,
    /// Bit torque while rotating on bottom (N·m), MODEL.md Section 4.1.
    pub bit_torque_n_m: f64,
    /// When the string was in the hole (s since the Unix epoch): (start, end); measured trips
    /// outside it were made with another string.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub string_in_hole_s: Option<(f64, f64)>,
}

impl Operation {
    /// The string's time window (s since the Unix epoch) when `time_s` lies outside it: a
    /// reading then was made with another string. `None` inside it or without a window.
    pub fn outside_string_window(&self, time_s: f64) -> Option<(f64, f64)> {
        self.string_in_hole_s
            .filter(|&(start, end)| time_s < start || time_s > end)
    }
}

/// HOT excitation (MODEL.md Section 5); the tool's length and mass are its `hot` section.
/// With several tools (MODEL.md Section 15) the setting's amplitude and the spring are tool
/// 1's, the one nearest the bit, and `further` holds the tools above it, bit first.
#[derive(Debug, Clone, PartialEq)]
pub struct Hot {
    /// Tool 1's amplitude, every tool's frequency and every tool's placement.
    pub setting: HotSetting,
    /// Equivalent spring stiffness κ of tool 1 (N/m).
    pub stiffness_n_per_m: f64,
    /// How the force enters the string.
    pub excitation: ExcitationMode,
    /// Tools 2 and 3, bit first (empty for one tool); their placements are the setting's.
    pub further: Vec<FurtherTool>,
    /// Least distance between the lower ends of two tools (m), MODEL.md Section 15.
    pub min_spacing_m: f64,
}

/// A HOT above tool 1 (MODEL.md Section 15).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FurtherTool {
    /// Force amplitude Fa (N).
    pub amplitude_n: f64,
    /// Equivalent spring stiffness κ (N/m).
    pub stiffness_n_per_m: f64,
}

/// The scenario's JSON keeps the keys it has had since several tools came (MODEL.md v4):
/// tool 1's `amplitude_n`, `frequency_hz` and `placement_from_bit_m` beside its spring, and
/// each further tool with its own placement, so a reader of the JSON sees no change.
impl Serialize for Hot {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct Tool {
            amplitude_n: f64,
            placement_from_bit_m: f64,
            stiffness_n_per_m: f64,
        }
        #[derive(Serialize)]
        struct Written<'a> {
            amplitude_n: f64,
            frequency_hz: f64,
            placement_from_bit_m: f64,
            stiffness_n_per_m: f64,
            excitation: &'a ExcitationMode,
            #[serde(skip_serializing_if = "Vec::is_empty")]
            further: Vec<Tool>,
            min_spacing_m: f64,
        }
        let placements = self.setting.further_placements_m.to_vec();
        Written {
            amplitude_n: self.setting.amplitude_n,
            frequency_hz: self.setting.frequency_hz,
            placement_from_bit_m: self.setting.placement_m,
            stiffness_n_per_m: self.stiffness_n_per_m,
            excitation: &self.excitation,
            further: self
                .further
                .iter()
                .zip(placements)
                .map(|(t, d)| Tool {
                    amplitude_n: t.amplitude_n,
                    placement_from_bit_m: d,
                    stiffness_n_per_m: t.stiffness_n_per_m,
                })
                .collect(),
            min_spacing_m: self.min_spacing_m,
        }
        .serialize(serializer)
    }
}

impl Hot {
    /// Number of tools in the string (1 to 3).
    pub fn tool_count(&self) -> usize {
        1 + self.further.len()
    }

    /// Each tool's distance from the bit to its lower end (m), bit first.
    pub fn placements_m(&self) -> Vec<f64> {
        self.setting.placements_m()
    }

    /// Each tool's force amplitude (N), bit first.
    pub fn amplitudes_n(&self) -> Vec<f64> {
        std::iter::once(self.setting.amplitude_n)
            .chain(self.further.iter().map(|t| t.amplitude_n))
            .collect()
    }

    /// Each tool's spring stiffness κ (N/m), bit first.
    pub fn stiffnesses_n_per_m(&self) -> Vec<f64> {
        std::iter::once(self.stiffness_n_per_m)
            .chain(self.further.iter().map(|t| t.stiffness_n_per_m))
            .collect()
    }
}

/// What a candidate with several tools is ranked by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum PhaseObjective {
    /// The mean over the phase set: what drifting tools give over time (the default).
    #[default]
    Mean,
    /// The worst phase.
    Worst,
}

impl PhaseObjective {
    /// `mean` or `worst`.
    pub fn name(self) -> &'static str {
        match self {
            PhaseObjective::Mean => "mean",
            PhaseObjective::Worst => "worst",
        }
    }

    /// Parse `mean` or `worst`.
    pub fn parse(text: &str) -> Option<PhaseObjective> {
        match text.trim().to_ascii_lowercase().as_str() {
            "mean" => Some(PhaseObjective::Mean),
            "worst" => Some(PhaseObjective::Worst),
            _ => None,
        }
    }

    /// The objective of per-phase values: their mean, or their least.
    pub fn of(self, values: &[f64]) -> f64 {
        match self {
            PhaseObjective::Mean => values.iter().sum::<f64>() / values.len() as f64,
            PhaseObjective::Worst => values.iter().copied().fold(f64::INFINITY, f64::min),
        }
    }
}

/// Where optimizer placements are snapped to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PlacementSnap {
    /// Multiples of the element length h.
    Element,
    /// Pipe-joint boundaries of the section the tool sits in.
    Joint,
}

/// One point of a HOT tool curve: what the tool delivers at a flow rate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ToolCurvePoint {
    /// Flow rate (m³/s).
    pub flow_rate_m3_per_s: f64,
    /// Excitation frequency (Hz).
    pub frequency_hz: f64,
    /// Force amplitude (N).
    pub amplitude_n: f64,
}

/// What the model does not know, re-evaluated for the top recommendations.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Uncertainty {
    /// How many top recommendations to re-evaluate.
    pub recommendations: usize,
}

/// The optimizer's search box and constraints (MODEL.md Section 10).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OptimizeSettings {
    /// Amplitude range (N).
    pub amplitude_n: (f64, f64),
    /// Frequency range (Hz).
    pub frequency_hz: (f64, f64),
    /// Placement range, distance from bit (m).
    pub placement_m: (f64, f64),
    /// What several tools are ranked by over their relative phase (MODEL.md Section 15):
    /// `optimize.phase` or `--phase`, default the mean.
    #[serde(skip)]
    pub phase_objective: PhaseObjective,
    /// Placement snapping.
    pub snap: PlacementSnap,
    /// WOB fluctuation ratio limit (default 0.15).
    pub wob_fluctuation_limit: f64,
    /// Resonance relative margin (default 0.05).
    pub resonance_margin: f64,
    /// Resonance coupling threshold, `None` = the modal module's default.
    pub resonance_coupling: Option<f64>,
    /// Random seed.
    pub seed: u64,
    /// Evaluation budget, `None` = automatic.
    pub budget: Option<usize>,
    /// Number of recommendations to report.
    pub top: usize,
    /// Model-uncertainty re-evaluation.
    pub uncertainty: Uncertainty,
    /// Tool curve, sorted by flow rate (empty = none).
    pub tool_curve: Vec<ToolCurvePoint>,
    /// `[optimize.unknowns]`: the ranges stated for the unknowns of MODEL.md 10.1 (the others
    /// take 10.1's defaults), in name order.
    pub unknowns: Vec<super::unknown_entry::UnknownEntry>,
}

/// How buckling enters the model (issue: buckling).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BucklingMode {
    /// Limits and warnings only (default).
    Check,
    /// Also add the helical-buckling wall contact force to the normal force.
    Contact,
}

/// A validated scenario in SI units.
#[derive(Debug, Clone, Serialize)]
pub struct Scenario {
    /// Name; the report folder is `reports/<name>/`.
    pub name: String,
    /// Free text.
    pub description: String,
    /// The file it came from.
    pub file: Option<PathBuf>,
    /// The survey CSV it reads (`survey.csv`), if any.
    #[serde(skip)]
    pub survey_file: Option<PathBuf>,
    /// SHA-256 of the scenario text (hex), recorded in every report.
    pub sha256: String,
    /// Unit system the file used for bare numbers.
    pub units: UnitSystem,
    /// Unit system its pages, charts and console summaries show: the file's `units`, or
    /// the command line's `--units`.
    #[serde(skip)]
    pub display_units: UnitSystem,
    /// The trajectory every model sees (MODEL.md 2.1): the survey as given with the
    /// tortuosity added where it is on, else the same shared survey. Shared, so the meshes
    /// that carry it (the stiff string) do not copy it.
    #[serde(skip)]
    pub survey: Arc<Survey>,
    /// The survey as given (read from the file), for the well-path chart, the provenance and
    /// to add another tortuosity to ([`Scenario::with_tortuosity`]).
    #[serde(skip)]
    pub survey_as_given: Arc<Survey>,
    /// The tortuosity added to the survey (`[survey.tortuosity]` or `--tortuosity`, MODEL.md
    /// 2.1), `None` when off. The reports state it beside the provenance.
    #[serde(skip)]
    pub tortuosity: Option<Tortuosity>,
    /// Azimuth of the vertical-section plane (rad), if given.
    pub vertical_section_azimuth_rad: Option<f64>,
    /// Casing and open hole.
    pub wellbore: Wellbore,
    /// Sections from the bit upward, with the HOT at `hot.placement_from_bit_m`.
    pub sections: Vec<Section>,
    /// Drilling fluid.
    pub fluid: Fluid,
    /// Operating point.
    pub operation: Operation,
    /// HOT excitation.
    pub hot: Hot,
    /// Friction scheme and law parameters.
    pub friction: FrictionParams,
    /// Solver settings.
    pub dynamics: DynamicsSettings,
    /// Where `dynamics.time_step` came from, for the error of a step above the stability
    /// bound.
    #[serde(skip)]
    pub time_step_origin: super::Origin,
    /// Optimizer settings.
    pub optimize: OptimizeSettings,
    /// Buckling treatment.
    pub buckling: BucklingMode,
    /// Static model, soft or stiff string (`statics.model`, MODEL.md Section 4.2); left out of
    /// the effective parameters when soft, so the soft string's reports stay as they were.
    #[serde(skip_serializing_if = "crate::statics::StaticsModel::is_soft")]
    pub statics_model: crate::statics::StaticsModel,
    /// Rotating friction factor μr (MODEL.md Section 4.1); `None` = the sliding μ of each
    /// interval.
    pub rotating_friction_factor: Option<f64>,
    /// The section plan's settings (`[plan]`, MODEL.md Section 13).
    pub plan: super::plan_settings::PlanSettings,
    /// The circulating system's inputs (MODEL.md Section 14), `None` without hydraulics
    /// tables. Left out of the serialized scenario (the provenance of every report), which
    /// the hydraulics outputs carry in their own terms.
    #[serde(skip)]
    pub hydraulics: Option<HydraulicsInputs>,
    /// The file's `[[variant]]` cases, each a full scenario named after its variant (empty
    /// for a variant itself).
    #[serde(skip)]
    pub variants: Vec<Scenario>,
}

/// The scenario's circulating-system inputs (SI), made of [`crate::hydraulics`] types.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HydraulicsInputs {
    /// The mud's power laws.
    pub rheology: Rheology,
    /// The bit's nozzles.
    pub bit: Bit,
    /// The motor's sheet, if given.
    pub motor: Option<Motor>,
    /// The MWD datum, if given.
    pub mwd: Option<FlowDatum>,
    /// The surface equipment datum, if given.
    pub surface: Option<FlowDatum>,
    /// The HOT catalogue (empty: the HOT section is a plain pipe in the budget).
    pub tools: Vec<HotTool>,
    /// The constraints' limits.
    pub limits: HydraulicLimits,
}

impl Scenario {
    /// The `[[variant]]` cases as (name, scenario), in file order.
    pub fn variants(&self) -> Vec<(String, Scenario)> {
        self.variants
            .iter()
            .map(|v| (v.name.clone(), v.clone()))
            .collect()
    }

    /// Every file the scenario was read from (its own file and its survey CSV): the inputs a
    /// command on it must not overwrite.
    pub fn input_files(&self) -> Vec<&std::path::Path> {
        self.file
            .iter()
            .chain(&self.survey_file)
            .map(PathBuf::as_path)
            .collect()
    }

    /// The base case followed by its variants, as (name, scenario).
    pub fn cases(&self) -> Vec<(String, Scenario)> {
        let base = Scenario {
            variants: Vec::new(),
            ..self.clone()
        };
        std::iter::once((self.name.clone(), base))
            .chain(self.variants())
            .collect()
    }

    /// Sliding velocity vs = ROP (m/s).
    pub fn sliding_velocity_m_per_s(&self) -> f64 {
        self.operation.rop_m_per_s
    }

    /// The scenario with `tools` HOTs (MODEL.md Section 15, `--tools`): tools beyond the count
    /// are taken out; missing ones are copies of tool 1 (its section, amplitude and spring),
    /// each one least spacing above the tool below. The top section gives or takes their
    /// length, so the bit stays where it is. The reason when the string cannot hold them.
    pub fn with_tool_count(&self, tools: usize) -> Result<Scenario, String> {
        use crate::string::{hot_indices, hot_placements_m, place_hots, MAX_TOOLS};
        if !(1..=MAX_TOOLS).contains(&tools) {
            return Err(format!(
                "{tools} tools: a string carries one to {MAX_TOOLS} HOTs (MODEL.md Section 15)"
            ));
        }
        let mut at = self.clone();
        let indices = hot_indices(&at.sections).map_err(|e| e.to_string())?;
        let have = indices.len();
        if tools == have {
            return Ok(at);
        }
        let tool_1 = at.sections[indices[0]].clone();
        let top = at.sections.len() - 1;
        if tools < have {
            let removed: f64 = indices[tools..]
                .iter()
                .map(|&i| at.sections[i].length_m)
                .sum();
            for &i in indices[tools..].iter().rev() {
                at.sections.remove(i);
            }
            if let Some(top) = at.sections.last_mut() {
                top.length_m += removed;
            }
            at.hot.further.truncate(tools - 1);
            at.hot.setting.further_placements_m =
                FurtherPlacements::new(&at.hot.placements_m()[1..tools]).unwrap_or_default();
            return Ok(at);
        }
        let mut placements = hot_placements_m(&at.sections).map_err(|e| e.to_string())?;
        let step = self.hot.min_spacing_m.max(tool_1.length_m);
        for _ in have..tools {
            let d = placements[placements.len() - 1] + step;
            placements.push(d);
            at.hot.further.push(FurtherTool {
                amplitude_n: self.hot.setting.amplitude_n,
                stiffness_n_per_m: self.hot.stiffness_n_per_m,
            });
            at.sections[top].length_m -= tool_1.length_m;
            at.sections.insert(top, tool_1.clone());
        }
        if at.sections.last().is_none_or(|t| t.length_m <= 0.0) {
            return Err(format!("the string is too short for {tools} tools"));
        }
        at.sections = place_hots(&at.sections, &placements)
            .map_err(|e| format!("{tools} tools do not fit in the string: {e}"))?;
        at.hot.setting.further_placements_m =
            FurtherPlacements::new(&placements[1..]).unwrap_or_default();
        Ok(at)
    }

    /// The scenario with its bit at `bit_md_m`: the top ("rest") section cut or lengthened
    /// (MODEL.md Section 13); `None` when the top section would vanish.
    pub fn at_bit_depth(&self, bit_md_m: f64) -> Option<Scenario> {
        let mut at = Scenario {
            variants: Vec::new(),
            ..self.clone()
        };
        let top = at.sections.last_mut()?;
        top.length_m += bit_md_m - self.operation.bit_md_m;
        if top.length_m <= 0.0 {
            return None;
        }
        at.operation.bit_md_m = bit_md_m;
        Some(at)
    }
}
