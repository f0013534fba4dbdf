//! The `[plan]` table as written (MODEL.md Section 13).

use super::Quantity;
use serde::Deserialize;

/// `[plan]` as written.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanTable {
    /// First bit depth (MD); default the deepest casing shoe, else 1000 m above the bit.
    pub from_md: Option<Quantity>,
    /// Last bit depth (MD); default the scenario's bit depth.
    pub to_md: Option<Quantity>,
    /// Number of bit depths, both ends included (default 10).
    pub depths: Option<usize>,
    /// Or the distance between bit depths (the last one is `to_md`).
    pub step: Option<Quantity>,
    /// The lowest surface hook load the driller can run with; default the block weight plus
    /// 10 % of the string's buoyed weight at `to_md`.
    pub h_min: Option<Quantity>,
    /// Open-hole friction factors of the roadmap's lines (cased factor held); default 0.1–0.5.
    pub friction_factors: Option<Vec<f64>>,
    /// `"worst"` (default) or `"mean"` DR over the depths.
    pub objective: Option<String>,
}
