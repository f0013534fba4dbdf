//! The plan's uncertainty band (MODEL.md Section 10.1): recommendations at the depths over
//! the model's unknowns, through the optimizer's one [`Band`]; its one-at-a-time runs at the
//! depth of the lowest DR and at TD are the recommendation's sensitivity.
//!
//! The full search bands every recommendation at every depth. The fast search (issue 33)
//! bands only the top recommendation (the one the advice is), the whole band at the depth of
//! its lowest DR and at TD (which the sensitivity needs anyway), and at the other depths only
//! the two extreme corners of the two largest swings there (the lowest-DR ends together and
//! the highest-DR ends together), where the band's ends fall when the swings add up; the
//! difference from the full band is measured in docs/performance.md.

use super::runs::parallel_runs;
use super::section_plan::{DepthSensitivity, PlanRecommendation};
use super::verify::Depths;
use crate::job::JobContext;
use crate::optimize::SearchMode;
use crate::optimize::{AtBase, Band, UncertaintyRange, UnknownSwing, Variant};
use crate::scenario::Scenario;
use std::sync::atomic::AtomicUsize;

/// Fill the per-depth band, the worst-case band (the worst case of each end of the band
/// over the depths) and the sensitivity at the worst depth and at TD: of every
/// recommendation in the full search, of the first in the fast one.
pub(super) fn add_band(
    scenario: &Scenario,
    at: &Depths,
    recommendations: &mut [PlanRecommendation],
    search: SearchMode,
    ctx: &JobContext,
    runs: &AtomicUsize,
) {
    let band = Band::of(scenario, &at.spec, at.h_min_n);
    match search {
        SearchMode::Full => full_band(&band, at, recommendations, ctx, runs),
        SearchMode::Fast => {
            if let Some(first) = recommendations.first_mut() {
                fast_band(&band, at, first, ctx, runs);
            }
        }
    }
}

/// Every recommendation's whole band at every depth.
fn full_band(
    band: &Band,
    at: &Depths,
    recommendations: &mut [PlanRecommendation],
    ctx: &JobContext,
    runs: &AtomicUsize,
) {
    let n = at.depths_m.len();
    let jobs: Vec<(usize, usize)> = (0..recommendations.len())
        .flat_map(|r| (0..n).map(move |d| (r, d)))
        .collect();
    let ranges = parallel_runs(&jobs, "uncertainty", ctx, (runs, band.len()), |&(r, d)| {
        let (rec, p) = (&recommendations[r], &recommendations[r].per_depth[d]);
        let base = AtBase {
            drag_reduction: p.drag_reduction,
            slide_margin_n: p.slide_margin_with_hot_n,
        };
        band.range(&at.problems[d], rec.setting, base)
    });
    for (rec, per_rec) in recommendations.iter_mut().zip(ranges.chunks(n)) {
        let bands: Vec<(f64, f64)> = per_rec
            .iter()
            .map(|r| (r.drag_reduction_min, r.drag_reduction_max))
            .collect();
        let keys = sensitivity_depths(rec);
        let key_ranges: Vec<&UncertaintyRange> = keys.iter().map(|&(d, _)| &per_rec[d]).collect();
        fill(rec, &bands, &keys, &key_ranges, at.depths_m);
    }
}

/// The top recommendation's whole band at its key depths (worst and TD), the two extreme
/// corners of the worst depth's two largest swings at the others.
fn fast_band(
    band: &Band,
    at: &Depths,
    rec: &mut PlanRecommendation,
    ctx: &JobContext,
    runs: &AtomicUsize,
) {
    let n = at.depths_m.len();
    let keys = sensitivity_depths(rec);
    let key_ranges = parallel_runs(&keys, "uncertainty", ctx, (runs, band.len()), |&(d, _)| {
        let p = &rec.per_depth[d];
        let base = AtBase {
            drag_reduction: p.drag_reduction,
            slide_margin_n: p.slide_margin_with_hot_n,
        };
        band.range(&at.problems[d], rec.setting, base)
    });
    let corners = extreme_corners(&key_ranges[0].sensitivity);
    let is_key = |d: usize| keys.iter().any(|k| k.0 == d);
    let others: Vec<(usize, usize)> = (0..n)
        .filter(|&d| !is_key(d))
        .flat_map(|d| (0..corners.len()).map(move |c| (d, c)))
        .collect();
    let drs = parallel_runs(&others, "uncertainty", ctx, (runs, 1), |&(d, c)| {
        let run = at.problems[d].evaluate_variant(rec.setting, &corners[c]);
        run.metrics.drag_reduction
    });
    let bands: Vec<(f64, f64)> = (0..n)
        .map(|d| match keys.iter().position(|k| k.0 == d) {
            Some(k) => (
                key_ranges[k].drag_reduction_min,
                key_ranges[k].drag_reduction_max,
            ),
            None => {
                let at_d = others.iter().zip(&drs).filter(|(o, _)| o.0 == d);
                let nominal = rec.per_depth[d].drag_reduction;
                let finite = at_d.map(|(_, &dr)| dr).chain([nominal]);
                finite
                    .filter(|v| v.is_finite())
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                        (lo.min(v), hi.max(v))
                    })
            }
        })
        .collect();
    let key_ranges: Vec<&UncertaintyRange> = key_ranges.iter().collect();
    fill(rec, &bands, &keys, &key_ranges, at.depths_m);
}

/// The lowest-DR ends of the two largest swings together, and the highest-DR ends together
/// (one unknown's two ends when there is only one; none without unknowns).
fn extreme_corners(sensitivity: &[UnknownSwing]) -> Vec<Variant> {
    let largest = &sensitivity[..sensitivity.len().min(2)];
    if largest.is_empty() {
        return Vec::new();
    }
    let low_end = |s: &UnknownSwing| if s.dr_low <= s.dr_high { s.low } else { s.high };
    let high_end = |s: &UnknownSwing| if s.dr_low <= s.dr_high { s.high } else { s.low };
    vec![
        Variant {
            values: largest.iter().map(low_end).collect(),
        },
        Variant {
            values: largest.iter().map(high_end).collect(),
        },
    ]
}

/// Set a recommendation's per-depth bands (`bands[d]`, lowest and highest DR), its
/// worst-case band and its sensitivity at the `keys` depths from their whole bands.
fn fill(
    rec: &mut PlanRecommendation,
    bands: &[(f64, f64)],
    keys: &[(usize, &'static str)],
    key_ranges: &[&UncertaintyRange],
    depths_m: &[f64],
) {
    rec.sensitivity = keys
        .iter()
        .zip(key_ranges)
        .map(|(&(d, why), range)| DepthSensitivity {
            bit_md_m: depths_m[d],
            at: why,
            unknowns: range.sensitivity.clone(),
        })
        .collect();
    for (p, &band) in rec.per_depth.iter_mut().zip(bands) {
        p.drag_reduction_band = Some(band);
    }
    rec.worst_drag_reduction_band = Some(
        bands
            .iter()
            .fold((f64::INFINITY, f64::INFINITY), |(lo, hi), b| {
                (lo.min(b.0), hi.min(b.1))
            }),
    );
}

/// The depths of the sensitivity: the lowest nominal DR's (`worst`) and TD, once when they
/// are one (`worst and TD`); the worst first.
fn sensitivity_depths(rec: &PlanRecommendation) -> Vec<(usize, &'static str)> {
    let td = rec.per_depth.len() - 1;
    let dr = |d: usize| rec.per_depth[d].drag_reduction;
    let worst = (0..rec.per_depth.len()).fold(td, |w, d| if dr(d) < dr(w) { d } else { w });
    match worst == td {
        true => vec![(td, "worst and TD")],
        false => vec![(worst, "worst"), (td, "TD")],
    }
}
