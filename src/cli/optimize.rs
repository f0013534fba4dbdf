//! `hotadvisor optimize`: the main job. Recommend where and how to run the HOT.

use super::common;
use super::overrides::ModelOverrides;
use anyhow::{anyhow, Result};
use clap::Args;
use hotadvisor::optimize::{optimize, OptimizeOptions};
use hotadvisor::pages::optimize as optimize_page;
use hotadvisor::report::text_table;
use std::path::PathBuf;

/// Recommend HOT amplitude, frequency and placement: maximise drag reduction under the
/// WOB-fluctuation and resonance constraints, with the model's unknowns re-evaluated.
#[derive(Debug, Args)]
#[command(
    after_help = "Writes reports/<scenario>/index.html (open it in a browser) and optimize.json.\n\nExamples:\n  hotadvisor optimize scenarios/well-xx1.toml\n  hotadvisor optimize scenarios/well-xx1.toml --robust --json - > best.json"
)]
pub struct OptimizeArgs {
    /// Scenario file (TOML); its [optimize] table sets the search box and constraints.
    pub scenario: PathBuf,
    /// Rank by the worst DR over the model's unknowns (δ0, excitation mode, empirical reading) instead of the nominal DR.
    #[arg(long)]
    pub robust: bool,
    /// Search evaluations (reduced-time runs) [default: the scenario's optimize.budget, else 120].
    #[arg(
        long,
        value_name = "N",
        value_parser = hotadvisor::limits::OPTIMIZER_BUDGET.parser(),
        help = hotadvisor::limits::OPTIMIZER_BUDGET.help("Search evaluations (reduced-time runs) [default: the scenario's optimize.budget, else 120]")
    )]
    pub budget: Option<usize>,
    /// Random seed of the space-filling start [default: the scenario's optimize.seed, else 1].
    #[arg(long, value_name = "SEED")]
    pub seed: Option<u64>,
    /// Search the free (Fa, f) box of [optimize] even when the scenario has a [[hot_tool]]
    /// catalogue (a study: amplitude and frequency as knobs, no hydraulics).
    #[arg(long)]
    pub free_box: bool,
    /// Skip the report's extra evaluations (DR map, frequency sweep, sensitivity, best run series).
    #[arg(long)]
    pub no_extras: bool,
    /// The fast search (the uncertainty band on the first recommendation only, unless
    /// --robust) or the full one, the reference [default: fast].
    #[arg(long, value_name = "fast|full")]
    pub search: Option<String>,
    #[command(flatten)]
    pub model: ModelOverrides,
    #[command(flatten)]
    pub tortuosity: super::tortuosity_flag::TortuosityFlag,
    #[command(flatten)]
    pub tools: super::tools::ToolsFlags,
    #[command(flatten)]
    pub output: common::ReportOutput,
}

/// Run `optimize`.
pub fn run(args: OptimizeArgs) -> Result<()> {
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.model.apply(&mut scenario)?;
    args.tortuosity.apply(&mut scenario)?;
    args.tools.apply(&mut scenario)?;
    if args.free_box {
        common::set_catalogue_aside(&mut scenario);
    }
    if let Some(seed) = args.seed {
        scenario.optimize.seed = seed;
    }
    let budget = args.budget.or(scenario.optimize.budget).unwrap_or(120);
    let targets = args.output.targets(&scenario, &[])?;
    let console = args.output.console();
    let options = OptimizeOptions {
        budget,
        robust: args.robust,
        report_extras: !args.no_extras,
        search: super::plan::search_mode(&args.search)?,
    };
    let result = common::run_job(budget, "optimizing", |ctx| {
        optimize(&scenario, options, ctx)
    })?
    .map_err(|e| anyhow!("{}: {e}", args.scenario.display()))?;
    print_summary(&console, &scenario, &result);
    let threshold = hotadvisor::analysis::resonance_rule(&scenario).coupling_threshold;
    let page = optimize_page::optimize_page(&scenario, &result, threshold)?;
    targets.commit(&page.files, "index.html", &console, || page.json)?;
    let dir = targets.dir();
    if result.termination.is_interrupted() {
        return Err(common::Exit::interrupted(format!(
            "the best results so far are in {}",
            dir.display()
        )));
    }
    Ok(())
}

/// The console summary of `optimize`: the first screen, the run line, the factors and the
/// search, the recommendations and the best one's pressure budget, several tools, what the
/// advice rests on, the rejections and the run warnings.
fn print_summary(
    console: &common::Console,
    scenario: &hotadvisor::scenario::Scenario,
    result: &hotadvisor::optimize::OptimizeResult,
) {
    for (name, value) in
        hotadvisor::pages::first_screen::optimize_advice(scenario, result, scenario.display_units)
    {
        console.line(format!("{name}: {value}"));
    }
    console.line(String::new());
    console.line(format!(
        "HOT recommendations: {} ({}, bit {:?}; {} search, {} search evaluations, {} in all, {:.1} s)",
        scenario.name,
        result.spec.friction.scheme,
        result.spec.bit,
        result.search.name(),
        result.evaluations,
        result.total_evaluations,
        result.wall_s
    ));
    console.line(scenario.field_factor_line());
    console.line(format!("search: {}", result.search_box));
    for n in &result.notes {
        console.warn(n);
    }
    if let Some((a, f)) = result.tool_curve_setting {
        console.line(format!("tool curve at the planned flow rate: amplitude {:.1} kN, frequency {:.2} Hz (placement searched)", a / 1e3, f));
    }
    if result.recommendations.is_empty() {
        console.warn("no feasible setting in the search box: widen [optimize] amplitude/frequency/placement or relax wob_fluctuation_limit / resonance_margin");
    } else {
        console.line(text_table(
            &optimize_page::RECOMMENDATION_HEADERS,
            &optimize_page::recommendation_rows(&result.recommendations, scenario.display_units),
        ));
        if let (Some(h), Some(flow)) = (
            &result.recommendations[0].hydraulics,
            &result.recommendations[0].candidate.flow,
        ) {
            console.line(format!(
                "recommendation 1: tool {} at {}; its pressure budget:",
                flow.tool,
                hotadvisor::units::format_flow_rate(flow.flow_rate_m3_s)
            ));
            console.line(text_table(
                &["quantity", "value"],
                &hotadvisor::pages::hydraulics::summary_rows(h, scenario.display_units),
            ));
        }
    }
    if let Some(several) = &result.several {
        console.line(format!(
            "{} tools, DR = {} over {} relative phases; left out: {}",
            several.tools,
            several.objective.name(),
            several.phase_set_rad.len(),
            several.left_out
        ));
        let rows =
            optimize_page::versus_single_rows(&result.recommendations, scenario.display_units);
        if !rows.is_empty() {
            console.line(text_table(&optimize_page::VERSUS_SINGLE_HEADERS, &rows));
        }
        if let Some(d) = &several.diagnostic {
            console.line(format!(
                "diagnostic: tool 2 running {:.0} % faster gives DR {:.1} % (phase mean {:.1} %)",
                100.0 * (d.frequency_ratio - 1.0),
                100.0 * d.drag_reduction,
                100.0 * d.drag_reduction_phase_mean
            ));
        }
    }
    let unknowns = hotadvisor::pages::unknowns::optimize_sensitivities(result);
    for line in hotadvisor::pages::unknowns::console_blocks(&result.unknowns, &unknowns) {
        console.line(line);
    }
    if !result.rejections.is_empty() {
        let why: Vec<String> = result
            .rejections
            .iter()
            .map(|(k, n)| format!("{n} × {k}"))
            .collect();
        console.line(format!("rejected: {}", why.join("; ")));
    }
    if let Some(run) = &result.best_run {
        for w in &run.warnings {
            console.warn(w);
        }
    }
}
