//! What a section plan is (MODEL.md Section 13): how it searches, and what it finds per
//! depth and per recommendation, as data with numbers; the pages word it.

use super::roadmap::RoadmapRow;
use crate::analysis::HydraulicsAnalysis;
use crate::dynamics::{BitMode, RunSpec};
use crate::job::Termination;
use crate::optimize::SearchMode;
use crate::optimize::{Constraint, FlowChoice, Rejection, StartPoint};
use crate::scenario::HotSetting;
use crate::scenario::PlanObjective;
use serde::Serialize;

/// How `H_min`, the lowest surface hook load the driller can slide with, was set (MODEL.md
/// Section 13).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum HMinBasis {
    /// Given (`--h-min` or the scenario).
    Given,
    /// The default: the block weight plus 10 % of the string's buoyed weight at the plan's
    /// last depth.
    BlockWeightAndBuoyedWeight {
        /// The block weight (N).
        block_weight_n: f64,
        /// The depth whose string's buoyed weight is taken (m MD).
        bit_md_m: f64,
        /// That string's buoyed weight (N).
        buoyed_weight_n: f64,
    },
}

/// How the plan searches.
#[derive(Debug, Clone, Copy)]
pub struct PlanOptions {
    /// Worst-case or mean DR over the depths.
    pub objective: PlanObjective,
    /// Search evaluations (each one reduced run at each search depth).
    pub budget: usize,
    /// How many depths the search itself runs at (both ends and evenly between; ≥ 2).
    pub search_depths: usize,
    /// Recommendations to verify at every depth and report.
    pub recommendations: usize,
    /// Re-evaluate the recommendations over the model's unknowns (the uncertainty band).
    pub uncertainty: bool,
    /// The fast search or the full one (issue 33; [`SearchMode`]).
    pub search: SearchMode,
    /// A setting the search evaluates first, beside its space-filling start (the advice
    /// standing before a re-plan in `monitor`); `None` for a cold start.
    pub start_from: Option<StartPoint>,
}

impl PlanOptions {
    /// The search `hotadvisor plan` runs by default for `objective`: the fast search
    /// ([`PlanOptions::of`] with [`SearchMode::Fast`]).
    pub fn standard(objective: PlanObjective) -> Self {
        PlanOptions::of(objective, SearchMode::Fast)
    }

    /// The plan `hotadvisor plan --search MODE` runs for `objective` (and `hotadvisor bench
    /// --plan` times, both modes): 48 evaluations at 3 search depths (the fast search: at 2,
    /// both ends), 3 recommendations, band included.
    pub fn of(objective: PlanObjective, search: SearchMode) -> Self {
        PlanOptions {
            objective,
            budget: 48,
            search_depths: match search {
                SearchMode::Fast => 2,
                SearchMode::Full => 3,
            },
            recommendations: 3,
            uncertainty: true,
            search,
            start_from: None,
        }
    }
}

/// The wall time of each stage of a plan (s; with several tools the one-tool plan's stages
/// added in), for `bench --plan`'s shares; "other" is the plan's wall time less these.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageWalls {
    /// The placement search over the search depths (s).
    pub search_s: f64,
    /// The verification of the selected candidates at every depth (s).
    pub verification_s: f64,
    /// The uncertainty band and the sensitivity (s).
    pub band_s: f64,
}

impl StageWalls {
    /// Both plans' stages together (a plan with several tools and its one-tool plan).
    pub fn plus(self, other: StageWalls) -> StageWalls {
        StageWalls {
            search_s: self.search_s + other.search_s,
            verification_s: self.verification_s + other.verification_s,
            band_s: self.band_s + other.band_s,
        }
    }
}

/// One recommendation at one bit depth.
#[derive(Debug, Clone, Serialize)]
pub struct DepthResult {
    /// Bit depth (m MD).
    pub bit_md_m: f64,
    /// Drag reduction rate.
    pub drag_reduction: f64,
    /// Lowest and highest DR over the model's unknowns (when the band was computed).
    pub drag_reduction_band: Option<(f64, f64)>,
    /// Propagation length (m).
    #[serde(rename = "propagation_m")]
    pub propagation_m: f64,
    /// Mean surface hook load while sliding at the planned WOB with the HOT (N): the static
    /// sliding hook load plus the run's change of hook load, plus its WOB gain with the rock
    /// bit (the load the driller picks up to bring the WOB back to the set point).
    #[serde(rename = "hook_load_with_hot_N")]
    pub hook_load_with_hot_n: f64,
    /// WOB fluctuation ratio.
    pub wob_fluctuation_ratio: f64,
    /// Relative distance to the nearest strongly coupled mode (∞ when none in the band).
    pub resonance_margin: f64,
    /// Slide margin without the HOT, static sliding hook load − H_min (N).
    #[serde(rename = "slide_margin_without_hot_N")]
    pub slide_margin_without_hot_n: f64,
    /// Slide margin with the HOT (N).
    #[serde(rename = "slide_margin_with_hot_N")]
    pub slide_margin_with_hot_n: f64,
    /// Whether every constraint holds at this depth.
    pub feasible: bool,
    /// Each relative phase's outcome at this depth, with several tools (MODEL.md 15).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub phases: Vec<crate::optimize::phases::PhaseOutcome>,
    /// The constraints violated here (empty when feasible).
    pub rejections: Vec<Rejection>,
    /// Each constraint with its numbers at this depth (the binding one is chosen from them).
    #[serde(skip)]
    pub constraints: Vec<Constraint>,
}

/// The sensitivity of a recommendation's DR to the unknowns at one depth.
#[derive(Debug, Clone, Serialize)]
pub struct DepthSensitivity {
    /// Bit depth (m MD).
    pub bit_md_m: f64,
    /// Why this depth: `worst` (the lowest DR), `TD`, or `worst and TD` when they are one.
    pub at: &'static str,
    /// Each unknown's swing there, the largest first.
    pub unknowns: Vec<crate::optimize::UnknownSwing>,
}

/// One recommended placement for the section.
#[derive(Debug, Clone, Serialize)]
pub struct PlanRecommendation {
    /// 1 = best.
    pub rank: usize,
    /// The setting.
    pub setting: HotSetting,
    /// The flow rate and tool, when the plan searched the flow (MODEL.md Section 14).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow: Option<FlowChoice>,
    /// The pressure budget at each depth at that flow (empty for the free box).
    #[serde(skip)]
    pub hydraulics: Vec<HydraulicsAnalysis>,
    /// Lowest DR over the depths.
    pub worst_drag_reduction: f64,
    /// Mean DR over the depths.
    pub mean_drag_reduction: f64,
    /// Lowest and highest worst-case DR over the model's unknowns.
    pub worst_drag_reduction_band: Option<(f64, f64)>,
    /// The sensitivity to the unknowns (MODEL.md 10.1) at the depth of the lowest DR and at
    /// TD, the largest swing first (empty without the band).
    pub sensitivity: Vec<DepthSensitivity>,
    /// Per depth.
    pub per_depth: Vec<DepthResult>,
    /// The depth where the tightest constraint binds (m MD; the first depth when none has
    /// a finite slack).
    pub binding_md_m: f64,
    /// The constraint with the least slack over the depths, with its numbers there (`None`
    /// when none has a finite slack).
    pub binding: Option<Constraint>,
    /// Slide limit depth with this placement (m MD), `None` = beyond TD.
    pub slide_limit_md_with_hot: Option<f64>,
    /// Slide margin gained at TD (N).
    pub margin_gained_at_td_n: f64,
    /// With several tools: against the best single tool at the same flow (MODEL.md 15).
    pub versus_single: Option<crate::optimize::versus_single::VersusSingle>,
    /// Every tool checked at TD (buckled interval, resonance, pressure drop): the same
    /// checks as `optimize`'s at its bit depth; `None` when the tools cannot be placed.
    #[serde(skip)]
    pub tool_checks_at_td: Option<crate::analysis::ToolChecks>,
}

/// The plan of a section.
#[derive(Debug, Clone, Serialize)]
pub struct SectionPlan {
    /// Bit depths (m MD).
    pub depths_m: Vec<f64>,
    /// What the search varied ([`crate::optimize::SearchBox::label`]).
    pub search_box: &'static str,
    /// The roadmap at each depth.
    pub roadmap: Vec<RoadmapRow>,
    /// Open-hole friction factors of the roadmap's lines.
    pub friction_factor_lines: Vec<f64>,
    /// Minimum surface hook load for sliding (N).
    pub h_min_n: f64,
    /// How `h_min_n` was set.
    pub h_min_basis: HMinBasis,
    /// Slide limit without the HOT (m MD), `None` = beyond TD.
    pub slide_limit_md_without_hot: Option<f64>,
    /// Recommendations, best first (empty when nothing is feasible at every depth).
    pub recommendations: Vec<PlanRecommendation>,
    /// Depths the search ran at (m MD).
    pub search_depths_m: Vec<f64>,
    /// The objective.
    pub objective: PlanObjective,
    /// The run used at every depth (reduced-time run).
    pub spec: RunSpec,
    /// The unknowns of MODEL.md 10.1 with their ranges and sources (the band's inputs).
    pub unknowns: Vec<crate::optimize::UnknownRange>,
    /// The bit mode the hook load with the HOT comes from (the rock bit: the run's mean hook
    /// load plus its WOB gain; the force bit: the run's mean hook load), checked against the
    /// force bit in `force_bit_check_n`.
    pub hook_load_basis: BitMode,
    /// At TD for the first recommendation: (rock-bit equivalent, force-bit) hook load (N).
    pub force_bit_check_n: Option<(f64, f64)>,
    /// Search evaluations.
    pub evaluations: usize,
    /// The search it ran, `fast` or `full`.
    pub search: SearchMode,
    /// Each stage's wall time (not in the JSON: timings are not results).
    #[serde(skip)]
    pub stage_wall_s: StageWalls,
    /// Dynamic runs in all.
    pub runs: usize,
    /// Whether it ran to the end or the stop flag cut the search short.
    #[serde(rename = "interrupted")]
    pub termination: Termination,
    /// With several tools: the phase set, the objective, what is left out and the
    /// diagnostic at TD (MODEL.md Section 15).
    pub several: Option<crate::optimize::versus_single::SeveralTools>,
    /// Inputs the plan left out, each named with why (catalogue tools without a flow window
    /// at every depth; issue 32): printed, listed on the page and `notes[]` in the JSON.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
    /// Wall time (s).
    pub wall_s: f64,
}

impl PlanRecommendation {
    /// The DR it is ranked by: the worst or the mean over the depths.
    pub fn objective_value(&self, objective: PlanObjective) -> f64 {
        match objective {
            PlanObjective::Worst => self.worst_drag_reduction,
            PlanObjective::Mean => self.mean_drag_reduction,
        }
    }
}
