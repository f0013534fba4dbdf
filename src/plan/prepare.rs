//! The first stage of a section plan (MODEL.md Section 13): the scenario at every bit depth,
//! the roadmap there, `H_min` and the slide limit without the HOT, and one HOT problem per
//! depth on the flow windows common to every depth.

use super::error::PlanError;
use super::roadmap::{roadmap_at, RoadmapRow};
use super::section_plan::HMinBasis;
use super::slide_limit::slide_limit_md;
use crate::analysis::hydraulics::{common_windows, tool_windows, ToolWindow};
use crate::dynamics::RunSpec;
use crate::optimize::HotProblem;
use crate::scenario::Scenario;
use rayon::prelude::*;

/// The plan's loads without the HOT.
pub(super) struct WithoutHot {
    /// The roadmap at each depth.
    pub roadmap: Vec<RoadmapRow>,
    /// `H_min` (N) and how it was set.
    pub h_min_n: f64,
    /// How `h_min_n` was set.
    pub h_min_basis: HMinBasis,
    /// Slide limit without the HOT (m MD), `None` = beyond TD.
    pub slide_limit_md: Option<f64>,
}

/// The scenario with the bit at each depth.
pub(super) fn cases_at(scenario: &Scenario, depths_m: &[f64]) -> Result<Vec<Scenario>, PlanError> {
    depths_m
        .iter()
        .map(|&d| {
            scenario
                .at_bit_depth(d)
                .ok_or(PlanError::StringNotBuilt { bit_md_m: d })
        })
        .collect()
}

/// The default `H_min` (MODEL.md Section 13): the block weight plus 10 % of the string's
/// buoyed weight at the last depth (N), with its basis.
fn default_h_min(block_weight_n: f64, last: &RoadmapRow) -> (f64, HMinBasis) {
    (
        crate::scenario::defaults::h_min_default_n(block_weight_n, last.buoyed_weight_n),
        HMinBasis::BlockWeightAndBuoyedWeight {
            block_weight_n,
            bit_md_m: last.bit_md_m,
            buoyed_weight_n: last.buoyed_weight_n,
        },
    )
}

/// The roadmap with `line_factors` at each of `cases` (at `depths_m`), `H_min` (`None` = the
/// default) and the slide limit without the HOT.
pub(super) fn without_hot(
    scenario: &Scenario,
    cases: &[Scenario],
    depths_m: &[f64],
    line_factors: &[f64],
    h_min_n: Option<f64>,
) -> Result<WithoutHot, PlanError> {
    let roadmap: Vec<RoadmapRow> = cases
        .par_iter()
        .map(|at| roadmap_at(at, line_factors))
        .collect::<Option<Vec<_>>>()
        .ok_or(PlanError::RoadmapNotFormed)?;
    let last = roadmap.last().ok_or(PlanError::NoDepths)?;
    let (h_min_n, h_min_basis) = match h_min_n {
        Some(h) => (h, HMinBasis::Given),
        None => default_h_min(scenario.operation.block_weight_n, last),
    };
    let margin_without: Vec<f64> = roadmap
        .iter()
        .map(|r| r.limit_indicator_n(r.loads.sliding_n - h_min_n))
        .collect();
    Ok(WithoutHot {
        slide_limit_md: slide_limit_md(depths_m, &margin_without),
        roadmap,
        h_min_n,
        h_min_basis,
    })
}

/// One HOT problem per depth, shared by the search and the verification (its cache of modes
/// carries over). With a tool catalogue the flow windows are the ones that hold at every
/// depth (MODEL.md Section 14: the hydraulics hold at every bit depth of a plan; TD usually
/// binds).
pub(super) fn problems<'a>(
    cases: &'a [Scenario],
    spec: RunSpec,
) -> Result<Vec<HotProblem<'a>>, PlanError> {
    let per_depth_windows: Vec<Option<Vec<ToolWindow>>> = cases
        .iter()
        .map(|case| {
            tool_windows(case).map_err(|source| PlanError::Hydraulics {
                bit_md_m: case.operation.bit_md_m,
                source,
            })
        })
        .collect::<Result<_, _>>()?;
    let windows = match per_depth_windows.into_iter().collect::<Option<Vec<_>>>() {
        Some(per_depth) => {
            let common = common_windows(&per_depth);
            if common.is_empty() {
                return Err(PlanError::NoCommonFlowRate);
            }
            Some(common)
        }
        None => None,
    };
    let problems = cases
        .iter()
        .map(|case| HotProblem::with_windows(case, spec, windows.clone()))
        .collect::<Result<_, _>>()?;
    Ok(problems)
}
