//! Why a section plan cannot be made. Each variant says what failed; the CLI prefixes the
//! scenario file.

use crate::analysis::hydraulics::HydraulicsError;
use crate::optimize::OptimizeError;

/// Why [`super::plan_section`] cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The plan was given no bit depth.
    #[error("the plan has no depths")]
    NoDepths,
    /// The string cannot be built with the bit at one depth.
    #[error("the string cannot be built with the bit at {bit_md_m:.1} m MD")]
    StringNotBuilt {
        /// The bit depth (m MD).
        bit_md_m: f64,
    },
    /// The roadmap (the drag-chart loads) cannot be formed at one of the depths.
    #[error("the string cannot be built at one of the plan's depths")]
    RoadmapNotFormed,
    /// The hydraulics cannot be evaluated with the bit at one depth.
    #[error("the hydraulics with the bit at {bit_md_m:.1} m MD: {source}")]
    Hydraulics {
        /// The bit depth (m MD).
        bit_md_m: f64,
        /// What failed.
        source: HydraulicsError,
    },
    /// The pressure budget of a recommendation's flow cannot be evaluated at one depth.
    #[error("the hydraulics of the recommended flow: {0}")]
    RecommendedFlow(HydraulicsError),
    /// No catalogue tool's flow window holds at every depth.
    #[error("no catalogue tool has a flow rate at which every hydraulic constraint holds at every depth of the plan")]
    NoCommonFlowRate,
    /// The placement search cannot be set up at one depth.
    #[error(transparent)]
    Search(#[from] OptimizeError),
    /// The one-tool plan of a several-tools plan cannot be formed (the scenario's message).
    #[error("{0}")]
    SingleTool(String),
}
