//! `--tools` and `--phase` of `optimize`, `plan` and `compare`: how many HOTs the string
//! carries and what several tools are ranked by over their unknown relative phase (MODEL.md
//! Section 15).

use super::common::usage;
use anyhow::Result;
use clap::Args;
use hotadvisor::scenario::{PhaseObjective, Scenario};
use hotadvisor::string::MAX_TOOLS;

/// The tool count and the phase objective.
#[derive(Debug, Clone, Args)]
pub struct ToolsFlags {
    /// HOTs in the string, 1 to 3; tools added are copies of tool 1, one least spacing
    /// (hot.min_spacing) above the tool below, and every placement is searched [default: the
    /// scenario's `hot` sections].
    #[arg(long, value_name = "1|2|3")]
    pub tools: Option<usize>,
    /// With several tools, rank by the mean DR over their relative phase (what drifting
    /// tools give) or by the worst phase [default: the scenario's optimize.phase, mean].
    #[arg(long, value_name = "mean|worst")]
    pub phase: Option<String>,
}

impl ToolsFlags {
    /// Apply to a scenario: its tool count and phase objective.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<()> {
        if let Some(word) = &self.phase {
            scenario.optimize.phase_objective = PhaseObjective::parse(word).ok_or_else(|| {
                usage("--phase", format!("expected mean or worst, found `{word}`"))
            })?;
        }
        let Some(tools) = self.tools else {
            return Ok(());
        };
        if !(1..=MAX_TOOLS).contains(&tools) {
            return Err(usage(
                "--tools",
                format!("expected 1, 2 or 3 HOTs (MODEL.md Section 15 allows at most {MAX_TOOLS}), found {tools}"),
            ));
        }
        let (lo, hi) = scenario.optimize.placement_m;
        let spacing = scenario.hot.min_spacing_m;
        let spread = (tools - 1) as f64 * spacing;
        if spread > hi - lo + 1e-9 {
            return Err(usage(
                "--tools",
                format!("{tools} tools need {spread:.1} m of the placement box ({tools} − 1 spacings of {spacing:.1} m, hot.min_spacing), but optimize.placement spans only {lo:.1}–{hi:.1} m: widen optimize.placement, lower hot.min_spacing or use fewer tools"),
            ));
        }
        *scenario = scenario
            .with_tool_count(tools)
            .map_err(|e| usage("--tools", e))?;
        Ok(())
    }
}
