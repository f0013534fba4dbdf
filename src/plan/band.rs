//! The plan's uncertainty band (MODEL.md Section 10.1): every recommendation at every depth
//! over the model's unknowns, through the optimizer's one [`Band`]; its one-at-a-time runs at
//! the depth of the lowest DR and at TD are the recommendation's sensitivity.

use super::runs::parallel_runs;
use super::section_plan::{DepthSensitivity, PlanRecommendation};
use super::verify::Depths;
use crate::job::JobContext;
use crate::optimize::Band;
use crate::scenario::Scenario;
use std::sync::atomic::AtomicUsize;

/// Fill each recommendation's per-depth band, its worst-case band (the worst case of each
/// end of the band over the depths) and its sensitivity at the worst depth and at TD.
pub(super) fn add_band(
    scenario: &Scenario,
    at: &Depths,
    recommendations: &mut [PlanRecommendation],
    ctx: &JobContext,
    runs: &AtomicUsize,
) {
    let band = Band::of(scenario, &at.spec);
    let n = at.depths_m.len();
    let jobs: Vec<(usize, usize)> = (0..recommendations.len())
        .flat_map(|r| (0..n).map(move |d| (r, d)))
        .collect();
    let ranges = parallel_runs(&jobs, "uncertainty", ctx, (runs, band.len()), |&(r, d)| {
        let rec = &recommendations[r];
        band.range(
            &at.problems[d],
            rec.setting,
            rec.per_depth[d].drag_reduction,
        )
    });
    for (rec, per_rec) in recommendations.iter_mut().zip(ranges.chunks(n)) {
        rec.sensitivity = sensitivity(rec, per_rec, at.depths_m);
        for (p, range) in rec.per_depth.iter_mut().zip(per_rec) {
            p.drag_reduction_band = Some((range.drag_reduction_min, range.drag_reduction_max));
        }
        rec.worst_drag_reduction_band = Some(
            rec.per_depth
                .iter()
                .filter_map(|p| p.drag_reduction_band)
                .fold((f64::INFINITY, f64::INFINITY), |(lo, hi), b| {
                    (lo.min(b.0), hi.min(b.1))
                }),
        );
    }
}

/// The sensitivity at the depth of the lowest nominal DR and at TD (once when they are one).
fn sensitivity(
    rec: &PlanRecommendation,
    ranges: &[crate::optimize::UncertaintyRange],
    depths_m: &[f64],
) -> Vec<DepthSensitivity> {
    let td = depths_m.len() - 1;
    let dr = |d: usize| rec.per_depth[d].drag_reduction;
    let worst = (0..depths_m.len()).fold(td, |w, d| if dr(d) < dr(w) { d } else { w });
    let at = |d: usize, at: &'static str| DepthSensitivity {
        bit_md_m: depths_m[d],
        at,
        unknowns: ranges[d].sensitivity.clone(),
    };
    match worst == td {
        true => vec![at(td, "worst and TD")],
        false => vec![at(worst, "worst"), at(td, "TD")],
    }
}
