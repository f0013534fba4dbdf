//! `hotadvisor static`: soft- or stiff-string torque and drag of the scenario's string
//! (MODEL.md Sections 4, 4.2): hook loads, compression, per-node CSV and charts.

use super::common;
use anyhow::Result;
use clap::Args;
use hotadvisor::analysis::StaticAnalysis;
use hotadvisor::pages::static_page;
use hotadvisor::report::text_table;
use std::path::PathBuf;

/// Static torque and drag: hook load while sliding, pick-up and slack-off, compression.
#[derive(Debug, Args)]
#[command(
    after_help = "Writes reports/<scenario>/static.html (open it in a browser), static.csv, well-path.svg,\ntension.svg, normal-force.svg, bending-stress.svg, drag-chart.svg and static.json; with a tortuosity\n([survey.tortuosity] or --tortuosity, MODEL.md 2.1) also dogleg-severity.svg, its dogleg severity against MD with and without.\nWith --statics stiff (or statics.model = \"stiff\"), the stiff string of MODEL.md 4.2: each hook load and torque beside the soft string's and the difference, the curvature smoothing window used, and the JSON keys statics_model, element_length_m, smoothing_window_m, max_bending_stress_Pa, max_bending_stress_md_m, soft_string, stiff_minus_soft, largest_contact_change.\n\nExample:\n  hotadvisor static scenarios/well-xx1.toml --json -"
)]
pub struct StaticArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    #[command(flatten)]
    pub statics: super::overrides::StaticsFlag,
    #[command(flatten)]
    pub element_length: super::overrides::ElementLengthFlag,
    #[command(flatten)]
    pub tortuosity: super::tortuosity_flag::TortuosityFlag,
    #[command(flatten)]
    pub output: common::ReportOutput,
    /// Coulomb friction factors (dimensionless, 0 to 2) of the drag (broomstick) chart,
    /// comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0.1,0.2,0.3,0.4",
        value_name = "MU,..."
    )]
    pub friction_factors: Vec<f64>,
}

/// Run `static`.
pub fn run(args: StaticArgs) -> Result<()> {
    if let Some(bad) = args
        .friction_factors
        .iter()
        .find(|m| !(m.is_finite() && **m >= 0.0 && **m <= 2.0))
    {
        return Err(super::common::usage(
            "--friction-factors",
            format!("each factor must be between 0 and 2, found {bad}"),
        ));
    }
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.statics.apply(&mut scenario)?;
    args.element_length.apply(&mut scenario)?;
    args.tortuosity.apply(&mut scenario)?;
    let targets = args.output.targets(&scenario, &[])?;
    let console = args.output.console();
    let analysis = StaticAnalysis::compute(&scenario, &args.friction_factors)?;
    let s = &analysis.summary;
    console.line(format!(
        "Static torque and drag: {} ({} string, {} nodes, friction scheme {})",
        scenario.name,
        scenario.statics_model.name(),
        s.nodes,
        scenario.friction.scheme,
    ));
    console.line(scenario.field_factor_line());
    let rows = static_page::summary_rows(&analysis, scenario.display_units);
    console.line(text_table(&static_page::summary_headers(&analysis), &rows));
    for w in analysis
        .buckling
        .warnings()
        .into_iter()
        .chain(analysis.statics_warnings())
    {
        console.warn(w);
    }
    let page = static_page::static_page(&scenario, &analysis)?;
    targets.commit(
        &page.files,
        " (static.html, static.csv, well-path.svg, tension.svg, normal-force.svg, bending-stress.svg, drag-chart.svg, torque.svg, static.json)",
        &console,
        || page.json,
    )?;
    Ok(())
}
