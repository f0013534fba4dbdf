//! `hotadvisor bench`: solver speed in ns per node-step for each friction scheme.

use super::common::{self, Console};
use anyhow::Result;
use clap::Args;
use hotadvisor::bench::{bench, BenchOptions};
use hotadvisor::report::text_table;
use std::path::PathBuf;

/// Measure the solver: ns per node-step per friction scheme, and the paper's full run.
#[derive(Debug, Args)]
#[command(
    after_help = "The schemes run on one thread; prints ns per node-step, node-steps and friction-zone nodes per scheme. --plan times the whole section plan on every worker thread (with --statics stiff, on the stiff string). Every run also times one static solve, soft and stiff string.\n\nExamples:\n  hotadvisor bench scenarios/well-xx1.toml --seconds 5 --paper-run\n  hotadvisor bench scenarios/well-xx1.toml --plan --repeats 3\n  hotadvisor bench scenarios/well-xx1.toml --seconds 5 --tortuosity 0.5deg,100m"
)]
pub struct BenchArgs {
    /// Scenario file (TOML).
    #[arg(default_value = "scenarios/well-xx1.toml")]
    pub scenario: PathBuf,
    /// Simulated time per scheme run, in s (above 0, at most 10000).
    #[arg(
        long,
        default_value_t = 10.0,
        value_name = "S",
        allow_negative_numbers = true
    )]
    pub seconds: f64,
    /// Repeats per scheme; the best is reported.
    #[arg(
        long,
        default_value_t = 3,
        value_name = "N",
        value_parser = hotadvisor::limits::BENCH_REPEATS.parser(),
        help = hotadvisor::limits::BENCH_REPEATS.help("Repeats per scheme; the best is reported")
    )]
    pub repeats: usize,
    /// Also time the paper's full run: 120 s at dt = 1e-4 s with `dr+dahl`.
    #[arg(long)]
    pub paper_run: bool,
    /// Also time the section plan as `hotadvisor plan SCENARIO` runs it (the [plan] depths,
    /// uncertainty band included), with the fast and the full search, on all --threads, best
    /// of --repeats; prints their ratio and each stage's share.
    #[arg(long)]
    pub plan: bool,
    /// Also time the optimization as `hotadvisor optimize SCENARIO` runs it, on all
    /// --threads, best of --repeats; with --tools 2|3 the one-tool optimization too.
    #[arg(long)]
    pub optimize: bool,
    /// HOTs in the string for --plan and --optimize (1 to 3, MODEL.md Section 15).
    #[arg(long, value_name = "1|2|3", default_value_t = 1)]
    pub tools: usize,
    #[command(flatten)]
    pub statics: super::overrides::StaticsFlag,
    #[command(flatten)]
    pub tortuosity: super::tortuosity_flag::TortuosityFlag,
    /// Write the figures as JSON to PATH (`-` = stdout) [default: no JSON].
    #[arg(long, value_name = "PATH")]
    pub json: Option<String>,
}

/// Run `bench`.
pub fn run(args: BenchArgs) -> Result<()> {
    if !(args.seconds.is_finite() && args.seconds > 0.0 && args.seconds <= 1e4) {
        return Err(common::usage(
            "--seconds",
            format!(
                "expected above 0 and at most 10000 s, found {}",
                args.seconds
            ),
        ));
    }
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.statics.apply(&mut scenario)?;
    args.tortuosity.apply(&mut scenario)?;
    let json_file: Vec<(&str, &std::path::Path)> = args
        .json
        .iter()
        .filter(|t| *t != "-")
        .map(|t| ("--json", std::path::Path::new(t)))
        .collect();
    let targets = common::file_targets(&scenario.input_files(), &json_file)?;
    let console = Console::new(&args.json, false);
    let report = bench(
        &scenario,
        BenchOptions {
            simulated_s: args.seconds,
            repeats: args.repeats,
            paper_run: args.paper_run,
            plan: args.plan,
            optimize: args.optimize,
            tools: args.tools,
        },
    )
    .map_err(|e| match e {
        hotadvisor::bench::BenchError::Plan(m) if m.contains("tools") => {
            common::usage("--tools", m)
        }
        e => e.into(),
    })?;
    console.line(format!(
        "Solver benchmark: {} ({} nodes, {} s simulated per run, best of {}, one thread, {} kernels)",
        report.scenario, report.nodes, report.simulated_s, report.repeats, report.simd
    ));
    let rows: Vec<Vec<String>> = report
        .schemes
        .iter()
        .map(|s| {
            vec![
                s.scheme.to_string(),
                format!("{:.2}", s.ns_per_node_step),
                format!("{:.3e}", s.node_steps),
                format!("{:.0}", s.zone_nodes_mean),
            ]
        })
        .collect();
    console.line(text_table(
        &["scheme", "ns/node-step", "node-steps", "zone nodes"],
        &rows,
    ));
    if let (Some(wall), Some(steps)) = (
        report.paper_full_run_wall_s,
        report.paper_full_run_node_steps,
    ) {
        console.line(format!("paper's full run (dr+dahl, 120 s at dt = 1e-4 s, h = 5 m): {wall:.2} s wall, {:.2} ns/node-step", wall * 1e9 / steps));
    }
    let st = &report.statics;
    console.line(format!(
        "static solve (sliding, best of batches of {}): soft string {:.1} µs, stiff string {:.1} µs ({:.2}x)",
        st.solves_per_batch, st.soft_us, st.stiff_us, st.stiff_over_soft
    ));
    if let Some(p) = &report.plan {
        for t in [&p.fast, &p.full] {
            console.line(plan_line(t));
        }
        console.line(format!(
            "section plan: the fast search is {:.1}x faster than the full one",
            p.full_over_fast
        ));
    }
    if let Some(o) = &report.optimize {
        let ratio = o.single_tool_wall_s.map_or(String::new(), |w| {
            format!("; one tool {w:.2} s, ratio {:.2}", o.wall_s / w)
        });
        console.line(format!(
            "optimize ({} tool(s), {} search evaluations, {} threads): {:.2} s wall, best of {}{ratio}",
            o.tools, o.evaluations, o.threads, o.wall_s, report.repeats
        ));
    }
    match args.json.as_deref() {
        Some("-") => common::write_json("-", &serde_json::to_value(&report)?)?,
        Some(target) => {
            let text = hotadvisor::output::json_text(target, &serde_json::to_value(&report)?)?;
            common::commit(&targets, &[("--json", target.into(), text.as_bytes())])?;
        }
        None => {}
    }
    Ok(())
}

/// One search's plan timing: runs, threads, the best wall time and each repeat's, and each
/// stage's share of the best one.
fn plan_line(t: &hotadvisor::bench::PlanTiming) -> String {
    let each: Vec<String> = t.wall_s_each.iter().map(|w| format!("{w:.2}")).collect();
    let st = &t.stages;
    let share = |s: f64| 100.0 * s / t.wall_s;
    format!(
        "section plan, {} search ({} depths, {} reduced runs, {} threads): {:.2} s wall, best of {} ({} s); search {:.0} %, verification {:.0} %, band {:.0} %, other {:.0} %",
        t.search.name(),
        t.depths,
        t.runs,
        t.threads,
        t.wall_s,
        each.len(),
        each.join(", "),
        share(st.search_s),
        share(st.verification_s),
        share(st.band_s),
        share(st.other_s),
    )
}
