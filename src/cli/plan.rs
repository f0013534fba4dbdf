//! `hotadvisor plan`: the section plan (MODEL.md Section 13). One HOT placement for the
//! section from the shoe to TD, the roadmap, torque, and how much further it lets you slide.

use super::common::{self, Exit};
use super::overrides::ModelOverrides;
use anyhow::{anyhow, Result};
use clap::Args;
use hotadvisor::limits::H_MIN_N;
use hotadvisor::measured::read_measured_files;
use hotadvisor::pages::plan as plan_page;
use hotadvisor::plan::{
    bit_depths, plan_section, DepthRequest, PlanInput, PlanInputError, PlanOptions, SearchMode,
};
use hotadvisor::report::text_table;
use hotadvisor::scenario::PlanObjective;
use hotadvisor::units::{parse_quantity, Dimension, UnitSystem};
use std::path::PathBuf;

/// The section plan: one HOT placement from the shoe to TD, the roadmap (every drag-chart
/// operation and torque), and the slide limit with and without the HOT.
#[derive(Debug, Args)]
#[command(
    after_help = "Writes reports/<scenario>/plan.html (open it in a browser), job-sheet.html (one printed A4 page for the rig floor) and plan.json.\n\nExamples:\n  hotadvisor plan scenarios/well-xx1.toml\n  hotadvisor plan scenarios/well-xx1.toml --from 2900 --to 3778.1 --depths 10 --json -"
)]
pub struct PlanArgs {
    /// Scenario file (TOML); its [plan] table sets the defaults below.
    pub scenario: PathBuf,
    /// First bit depth (m MD, or with a unit: 9500ft) [default: plan.from_md, else the
    /// deepest casing shoe, else 1000 m above the scenario's bit].
    #[arg(long, value_name = "MD", allow_hyphen_values = true)]
    pub from: Option<String>,
    /// Last bit depth [default: plan.to_md, else the scenario's bit depth].
    #[arg(long, value_name = "MD", allow_hyphen_values = true)]
    pub to: Option<String>,
    /// Number of bit depths, both ends included (≥ 2) [default: plan.depths, else 10].
    #[arg(
        long,
        value_name = "N",
        conflicts_with = "step",
        value_parser = hotadvisor::limits::PLAN_DEPTHS.parser()
    )]
    pub depths: Option<usize>,
    /// Distance between bit depths instead of --depths (m, or with a unit).
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub step: Option<String>,
    /// Rank placements by the worst or the mean DR over the depths [default: plan.objective, else worst].
    #[arg(long, value_name = "worst|mean")]
    pub objective: Option<String>,
    /// A measured hook-load log drawn over the roadmap: one CSV or LAS 2.0 file, or the parts
    /// of one WITSML log (a time log is cut into trips; their samples are drawn), as `validate`
    /// reads.
    #[arg(long, value_name = "LOG", num_args = 1..)]
    pub measured: Vec<PathBuf>,
    /// Lowest surface hook load the driller can slide with (N, or with a unit: 250kN, 56klbf)
    /// [default: plan.h_min, else the block weight + 10 % of the string's buoyed weight at TD].
    #[arg(long, value_name = "FORCE", allow_hyphen_values = true)]
    pub h_min: Option<String>,
    #[arg(
        long,
        value_name = "N",
        value_parser = hotadvisor::limits::OPTIMIZER_BUDGET.parser(),
        help = hotadvisor::limits::OPTIMIZER_BUDGET.help("Search evaluations (each a reduced run at each search depth) [default: 48]")
    )]
    pub budget: Option<usize>,
    /// Search the free (Fa, f) box of [optimize] even when the scenario has a [[hot_tool]]
    /// catalogue (a study: amplitude and frequency as knobs, no hydraulics).
    #[arg(long)]
    pub free_box: bool,
    /// Skip the uncertainty band (re-evaluation over the model's unknowns).
    #[arg(long)]
    pub no_band: bool,
    /// The fast search (fewer runs, the same advice; docs/performance.md) or the full one,
    /// the reference [default: fast].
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

fn usage(message: String) -> anyhow::Error {
    Exit { code: 2, message }.into()
}

/// A flag's quantity in SI (a bare number is SI), or a usage error naming the flag.
fn quantity(
    flag: &str,
    text: &Option<String>,
    dimension: Dimension,
    example: &str,
) -> Result<Option<f64>> {
    text.as_ref()
        .map(|t| {
            parse_quantity(t, dimension, UnitSystem::Si)
                .map_err(|e| usage(format!("{flag}: {e} (expected e.g. {example})")))
        })
        .transpose()
}

/// The `--search` flag's mode (fast when not given), or a usage error naming the flag.
pub(super) fn search_mode(text: &Option<String>) -> Result<SearchMode> {
    match text {
        None => Ok(SearchMode::default()),
        Some(t) => SearchMode::parse(t)
            .ok_or_else(|| usage(format!("--search: expected `fast` or `full`, found `{t}`"))),
    }
}

fn length(flag: &str, text: &Option<String>) -> Result<Option<f64>> {
    quantity(
        flag,
        text,
        Dimension::Length,
        "a measured depth, 2900 or 9500ft",
    )
}

/// Run `plan`.
pub fn run(args: PlanArgs) -> Result<()> {
    let request = DepthRequest {
        from_md_m: length("--from", &args.from)?,
        to_md_m: length("--to", &args.to)?,
        depths: args.depths,
        step_m: length("--step", &args.step)?,
    };
    let search = search_mode(&args.search)?;
    let budget = args
        .budget
        .unwrap_or(PlanOptions::standard(PlanObjective::Worst).budget);
    let h_min_n = quantity("--h-min", &args.h_min, Dimension::Force, "250kN")?;
    if let Some(h) = h_min_n {
        H_MIN_N
            .check(h)
            .map_err(|e| usage(format!("--h-min: {e}")))?;
    }
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.model.apply(&mut scenario)?;
    args.tortuosity.apply(&mut scenario)?;
    args.tools.apply(&mut scenario)?;
    if args.free_box {
        common::set_catalogue_aside(&mut scenario);
    }
    let objective = match &args.objective {
        Some(text) => PlanObjective::parse(text).ok_or_else(|| {
            usage(format!(
                "--objective: expected `worst` or `mean`, found `{text}`"
            ))
        })?,
        None => scenario.plan.objective,
    };
    let measured_files: Vec<&std::path::Path> =
        args.measured.iter().map(PathBuf::as_path).collect();
    let targets = args.output.targets(&scenario, &measured_files)?;
    let depths = bit_depths(&scenario, request).map_err(|e| depth_error(&args, e))?;
    let (from, to) = (depths[0], depths[depths.len() - 1]);
    let mut log_warnings = Vec::new();
    let measured = measured_points(&args.measured, from, to, &mut log_warnings)?;
    let console = args.output.console();
    let options = PlanOptions {
        budget,
        uncertainty: !args.no_band,
        ..PlanOptions::of(objective, search)
    };
    let h_min_n = h_min_n.or(scenario.plan.h_min_n);
    let plan = common::run_job(budget, "searching", |ctx| {
        let factors = &scenario.plan.friction_factors;
        plan_section(&scenario, &depths, factors, h_min_n, options, ctx)
    })?
    .map_err(|e| anyhow!("{}: {e}", args.scenario.display()))?;
    print_summary(&console, &scenario, &plan, &depths);
    let mut page = plan_page::plan_page(&scenario, &plan, &measured)?;
    common::record_log_warnings(&console, &log_warnings, &mut page.json);
    targets.commit(&page.files, "plan.html", &console, || page.json)?;
    let dir = targets.dir();
    if plan.termination.is_interrupted() {
        return Err(Exit::interrupted(format!(
            "the best placement so far is in {}",
            dir.display()
        )));
    }
    Ok(())
}

/// The error of the plan's bit depths, on the flag where the flag gave the value (and for a
/// clash of two flags), else on the `[plan]` key of the scenario file, at its line.
fn depth_error(args: &PlanArgs, e: PlanInputError) -> anyhow::Error {
    let flag = match e.input {
        PlanInput::From if args.from.is_some() => Some("--from"),
        PlanInput::To if args.to.is_some() => Some("--to"),
        PlanInput::Depths if args.depths.is_some() => Some("--depths"),
        PlanInput::Step if args.step.is_some() => Some("--step"),
        _ => None,
    };
    match flag {
        Some(flag) => usage(format!("{flag}: {}", e.message)),
        None => {
            let line = std::fs::read_to_string(&args.scenario)
                .ok()
                .and_then(|text| hotadvisor::scenario::line_of(&text, &e.input.to_string()));
            match line {
                Some(line) => usage(format!("{}:{line}: {e}", args.scenario.display())),
                None => usage(format!("{}: {e}", args.scenario.display())),
            }
        }
    }
}

/// The measured (bit depth, hook load) points of `files` inside the plan's interval
/// `from`..`to` (m MD), the log's warnings added to `warnings`; none when no file is given.
fn measured_points(
    files: &[PathBuf],
    from: f64,
    to: f64,
    warnings: &mut Vec<String>,
) -> Result<Vec<(f64, f64)>> {
    if files.is_empty() {
        return Ok(Vec::new());
    }
    let log = read_measured_files(files).map_err(|e| anyhow!("{e}"))?;
    warnings.clone_from(&log.warnings);
    let inside: Vec<(f64, f64)> = log
        .points
        .iter()
        .filter_map(|p| p.md_m.map(|md| (md, p.hook_load_n)))
        .filter(|(md, _)| *md >= from && *md <= to)
        .collect();
    if inside.is_empty() {
        anyhow::bail!(
                "{}: no sample with a bit depth between {from:.1} and {to:.1} m MD (the plan's interval): give a log that overlaps it, or change --from/--to",
                log.source
            );
    }
    Ok(inside)
}

/// The plan's console summary: the first screen, the run line, the factors, notes, H_min and
/// the slide limits, the recommendations and the TD table, and what the advice rests on.
fn print_summary(
    console: &common::Console,
    scenario: &hotadvisor::scenario::Scenario,
    plan: &hotadvisor::plan::SectionPlan,
    depths: &[f64],
) {
    use hotadvisor::pages::quantity::{one, Kind};
    let units = scenario.display_units;
    let shown = |si: f64, kind: Kind| one(si, kind, units);
    let md = |m: Option<f64>| {
        m.map_or("beyond TD".to_string(), |m| {
            format!("{} MD", shown(m, Kind::Depth))
        })
    };
    for (name, value) in hotadvisor::pages::first_screen::plan_advice(plan, units) {
        console.line(format!("{name}: {value}"));
    }
    console.line(String::new());
    console.line(format!(
        "Section plan: {} from {} to {} MD, {} depths ({}, bit {:?}; {} search, {} runs, {:.1} s)",
        scenario.name,
        shown(depths[0], Kind::Depth),
        shown(depths[depths.len() - 1], Kind::Depth),
        depths.len(),
        plan.spec.friction.scheme,
        plan.spec.bit,
        plan.search.name(),
        plan.runs,
        plan.wall_s
    ));
    console.line(scenario.field_factor_line());
    for n in &plan.notes {
        console.warn(n);
    }
    console.line(format!(
        "H_min {} ({}); slide limit without the HOT: {}",
        shown(plan.h_min_n, Kind::Force),
        hotadvisor::pages::wording::h_min_basis_in(&plan.h_min_basis, units),
        md(plan.slide_limit_md_without_hot)
    ));
    match plan.recommendations.first() {
        None => console.warn("no setting meets the constraints at every depth: widen [optimize] amplitude/frequency/placement or relax wob_fluctuation_limit / resonance_margin"),
        Some(best) => {
            console.line(format!(
                "slide limit with the HOT: {}; margin gained at TD {}",
                md(best.slide_limit_md_with_hot),
                shown(best.margin_gained_at_td_n, Kind::Force)
            ));
            console.line(text_table(
                &plan_page::RECOMMENDATION_HEADERS,
                &plan_page::recommendation_rows(&plan.recommendations, units),
            ));
            console.line(text_table(&plan_page::PER_DEPTH_HEADERS, &plan_page::per_depth_rows(best, units)));
            if let (Some(several), Some(v)) = (&plan.several, &best.versus_single) {
                console.line(format!(
                    "{} tools, DR = {} over {} relative phases; against the best single tool at the same flow ({}): DR {:.1} % vs {:.1} %, slide margin at TD {} vs {}, extra pressure drop {}",
                    several.tools,
                    several.objective.name(),
                    several.phase_set_rad.len(),
                    shown(v.placement_m, Kind::Depth),
                    100.0 * v.drag_reduction,
                    100.0 * v.drag_reduction_single,
                    v.slide_margin_at_td_n.map_or("–".into(), |n| shown(n, Kind::Force)),
                    v.slide_margin_at_td_single_n.map_or("–".into(), |n| shown(n, Kind::Force)),
                    v.extra_pressure_drop_pa.map_or("–".into(), |p| shown(p, Kind::Pressure)),
                ));
            }
            if let Some(several) = &plan.several {
                console.line(format!("left out: {}", several.left_out));
            }
        }
    }
    let unknowns = hotadvisor::pages::unknowns::plan_sensitivities(plan);
    for line in hotadvisor::pages::unknowns::console_blocks(&plan.unknowns, &unknowns) {
        console.line(line);
    }
}
