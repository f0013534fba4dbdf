//! One HOT placement for the whole section (MODEL.md Section 13), in stages: prepare (the
//! scenario, roadmap and slide limit at every depth, one problem per depth), search (over a
//! coarse subset of the depths), select the best distinct candidates, verify them at every
//! depth, the uncertainty band over the model's unknowns, and assemble the plan.

use super::band::add_band;
use super::error::PlanError;
use super::force_bit::force_bit_check_n;
use super::prepare::{cases_at, problems, without_hot};
use super::section_plan::{PlanOptions, SectionPlan, StageWalls};
use super::subset_search::{search_subset, spread};
use super::verify::{select, verify, Depths};
use crate::analysis::hydraulics::left_out_notes;
use crate::dynamics::RunSpec;
use crate::job::JobContext;
use crate::optimize::SearchBox;
use crate::optimize::SearchMode;
use crate::scenario::Scenario;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// The search of [`super::plan_section`] (see there) without the comparison of several tools
/// with the best single one, which runs this search again for one tool.
pub(super) fn search_section(
    scenario: &Scenario,
    depths_m: &[f64],
    line_factors: &[f64],
    h_min_n: Option<f64>,
    options: PlanOptions,
    ctx: &JobContext,
) -> Result<SectionPlan, PlanError> {
    let start = Instant::now();
    let cases = cases_at(scenario, depths_m)?;
    let without = without_hot(scenario, &cases, depths_m, line_factors, h_min_n)?;
    let spec = RunSpec::reduced(scenario);
    let runs = AtomicUsize::new(0);
    let all = problems(&cases, spec)?;
    let at = Depths {
        depths_m,
        cases: &cases,
        problems: &all,
        roadmap: &without.roadmap,
        h_min_n: without.h_min_n,
        spec,
    };
    let subset = spread(depths_m.len(), options.search_depths);
    let stage = Instant::now();
    let log = search_subset(&all, &subset, options, scenario.optimize.seed, ctx, &runs);
    let search_s = stage.elapsed().as_secs_f64();
    let termination = ctx.termination();
    let selected = select(
        &log,
        options.recommendations,
        scenario.dynamics.element_length_m,
    );
    let stage = Instant::now();
    // The fast search takes the search's own runs at its depths (issue 33).
    let reuse = (options.search == SearchMode::Fast).then_some(subset.as_slice());
    let mut recommendations = verify(&at, &selected, reuse, options, ctx, &runs)?;
    let verification_s = stage.elapsed().as_secs_f64();
    let stage = Instant::now();
    if options.uncertainty && !termination.is_interrupted() && !recommendations.is_empty() {
        let search = options.search;
        add_band(scenario, &at, &mut recommendations, search, ctx, &runs);
    }
    let band_s = stage.elapsed().as_secs_f64();
    let force_bit_check_n = force_bit_check_n(&at, recommendations.first(), &runs)?;
    // The diagnostic at TD, beside the phases the verification ran there.
    let n = depths_m.len();
    let several = (all[0].tools() > 1).then(|| {
        let best = recommendations
            .first()
            .map(|b| (&b.setting, b.per_depth[n - 1].phases.as_slice()));
        crate::optimize::versus_single::several_tools(&cases[n - 1], &spec, best)
    });
    Ok(SectionPlan {
        search_box: all[0].search_box().label(),
        depths_m: depths_m.to_vec(),
        friction_factor_lines: line_factors.to_vec(),
        h_min_n: without.h_min_n,
        h_min_basis: without.h_min_basis,
        slide_limit_md_without_hot: without.slide_limit_md,
        roadmap: without.roadmap,
        recommendations,
        search_depths_m: subset.iter().map(|&i| depths_m[i]).collect(),
        objective: options.objective,
        spec,
        unknowns: crate::optimize::UnknownRange::of(scenario, &spec),
        hook_load_basis: spec.bit,
        force_bit_check_n,
        evaluations: log.trials.len(),
        search: options.search,
        stage_wall_s: StageWalls {
            search_s,
            verification_s,
            band_s,
        },
        runs: runs.load(Ordering::Relaxed),
        termination,
        several,
        notes: match all[0].search_box() {
            SearchBox::Flow(kept) => left_out_notes(&cases, kept),
            _ => Vec::new(),
        },
        wall_s: start.elapsed().as_secs_f64(),
    })
}
