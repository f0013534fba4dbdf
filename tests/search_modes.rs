//! The fast search against the full one (issue 33): on a short section of the reference
//! well (3 depths, 2900 m to TD), both searches run and the fast top recommendation must
//! give the same advice as the full search's: placement within 15 m, flow within 0.5 L/s,
//! worst-case DR within 0.5 pp, the same binding constraint, and a worst-case band within
//! 1 pp at each end; with fewer runs, and the same result on one thread as on two.

mod common;

use common::*;
use hotadvisor::job::JobContext;
use hotadvisor::plan::{
    bit_depths, plan_section, DepthRequest, PlanOptions, SearchMode, SectionPlan,
};
use std::sync::atomic::AtomicBool;

fn plan(search: SearchMode, depths: &[f64]) -> SectionPlan {
    let scenario = well_xx1();
    let options = PlanOptions::of(scenario.plan.objective, search);
    plan_section(
        &scenario,
        depths,
        &scenario.plan.friction_factors,
        None,
        options,
        &JobContext::quiet(&AtomicBool::new(false)),
    )
    .unwrap()
}

fn short_section() -> Vec<f64> {
    let three_from_2900 = DepthRequest {
        from_md_m: Some(2900.0),
        depths: Some(3),
        ..Default::default()
    };
    bit_depths(&well_xx1(), three_from_2900).unwrap()
}

#[test]
fn the_fast_search_gives_the_full_searchs_advice_with_fewer_runs() {
    let depths = short_section();
    let full = plan(SearchMode::Full, &depths);
    let fast = plan(SearchMode::Fast, &depths);
    let (a, b) = (&full.recommendations[0], &fast.recommendations[0]);
    println!(
        "full: {:.1} m, {:?}, DR {:.4}, band {:?}, {} runs; fast: {:.1} m, {:?}, DR {:.4}, band {:?}, {} runs",
        a.setting.placement_m, a.flow.as_ref().map(|f| f.flow_rate_m3_s), a.worst_drag_reduction,
        a.worst_drag_reduction_band, full.runs,
        b.setting.placement_m, b.flow.as_ref().map(|f| f.flow_rate_m3_s), b.worst_drag_reduction,
        b.worst_drag_reduction_band, fast.runs,
    );
    assert_eq!(full.search, SearchMode::Full);
    assert_eq!(fast.search, SearchMode::Fast);
    assert!((a.setting.placement_m - b.setting.placement_m).abs() <= 15.0);
    let flow = |r: &hotadvisor::plan::PlanRecommendation| r.flow.as_ref().unwrap().flow_rate_m3_s;
    assert!(
        (flow(a) - flow(b)).abs() <= 0.5e-3,
        "flow {} vs {} m³/s",
        flow(a),
        flow(b)
    );
    assert!((a.worst_drag_reduction - b.worst_drag_reduction).abs() <= 0.005);
    let kind =
        |r: &hotadvisor::plan::PlanRecommendation| r.binding.map(|c| std::mem::discriminant(&c));
    assert_eq!(
        kind(a),
        kind(b),
        "binding {:?} vs {:?}",
        a.binding,
        b.binding
    );
    let (band_a, band_b) = (
        a.worst_drag_reduction_band.unwrap(),
        b.worst_drag_reduction_band.unwrap(),
    );
    assert!((band_a.0 - band_b.0).abs() <= 0.01 && (band_a.1 - band_b.1).abs() <= 0.01);
    assert_eq!(a.sensitivity.len(), b.sensitivity.len());
    assert!(
        fast.runs * 2 < full.runs,
        "{} fast runs vs {} full",
        fast.runs,
        full.runs
    );
}

#[test]
fn the_fast_search_is_the_same_on_one_thread_as_on_two() {
    let depths = short_section();
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let p = pool.install(|| plan(SearchMode::Fast, &depths));
        serde_json::to_string(&p.recommendations).unwrap()
    };
    assert_eq!(on(1), on(2));
}
