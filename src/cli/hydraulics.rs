//! `hotadvisor hydraulics`: the circulating system at one flow rate (MODEL.md Section 14):
//! the pressure budget per component, SPP, ECD, every constraint with its margin and the
//! operating window of flow rates.

use super::common::{self, usage};
use anyhow::Result;
use clap::Args;
use hotadvisor::analysis::{HydraulicsAnalysis, HydraulicsError};
use hotadvisor::limits::hydraulics::FLOW_RATE_M3_S;
use hotadvisor::pages::hydraulics as page;
use hotadvisor::report::text_table;
use hotadvisor::scenario::{key_error, Scenario};
use hotadvisor::units::{parse_quantity, Dimension, UnitSystem};
use std::path::PathBuf;

/// The pressure budget: SPP, ECD, constraints with margins, the operating window of flow rates.
#[derive(Debug, Args)]
#[command(
    after_help = "Writes reports/<scenario>/hydraulics.html (open it in a browser), spp-flow.svg and hydraulics.json.\n\nExample:\n  hotadvisor hydraulics scenarios/well-xx1.toml --flow 26L/s"
)]
pub struct HydraulicsArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// Flow rate, e.g. `26L/s`, `412gpm` or `0.026` (m³/s) [default: operation.flow_rate].
    #[arg(long, value_name = "Q")]
    pub flow: Option<String>,
    /// Bit depth, e.g. `3500` (m) or `11500ft` [default: operation.bit_md].
    #[arg(long, value_name = "MD")]
    pub bit_depth: Option<String>,
    /// The [[hot_tool]] catalogue entry in the HOT's place [default: the first].
    #[arg(long, value_name = "NAME")]
    pub tool: Option<String>,
    #[command(flatten)]
    pub output: common::ReportOutput,
}

/// Run `hydraulics`.
pub fn run(args: HydraulicsArgs) -> Result<()> {
    let flow_flag = match &args.flow {
        Some(text) => Some(
            parse_quantity(text, Dimension::FlowRate, UnitSystem::Si)
                .map_err(|e| usage("--flow", e))
                .and_then(|q| {
                    FLOW_RATE_M3_S
                        .check_shown(q, &format!("`{text}`"))
                        .map_err(|e| usage("--flow", e))
                })?,
        ),
        None => None,
    };
    // A bad hydraulics table is a usage error here (exit 2, issue 19 item 6).
    let mut scenario = Scenario::from_path(&args.scenario).map_err(common::exit_2)?;
    common::apply_display_units(&mut scenario);
    let scenario = match &args.bit_depth {
        None => scenario,
        Some(text) => {
            let md = parse_quantity(text, Dimension::Length, UnitSystem::Si)
                .map_err(|e| usage("--bit-depth", e))?;
            // As operation.bit_md and plan --to: the bit stays within the survey (issue 32).
            let survey_end_m = scenario.survey.final_md_m();
            if md > survey_end_m + 1e-6 {
                return Err(usage(
                    "--bit-depth",
                    format!("the bit depth {text} ({md:.1} m MD) is beyond the survey, which ends at {survey_end_m:.1} m MD: give a depth within the survey or extend it"),
                ));
            }
            scenario.at_bit_depth(md).ok_or_else(|| {
                usage(
                    "--bit-depth",
                    format!(
                        "at {md} m the top section would vanish: give a depth the string reaches"
                    ),
                )
            })?
        }
    };
    let Some(flow) = flow_flag.or(scenario.operation.flow_rate_m3_per_s) else {
        return Err(usage(
            "--flow",
            "give the flow rate (or operation.flow_rate in the scenario)",
        ));
    };
    let targets = args.output.targets(&scenario, &[])?;
    let analysis = HydraulicsAnalysis::compute(&scenario, flow, args.tool.as_deref())
        .map_err(|e| fix_for(e, &args, flow_flag.is_some()))?;
    let console = args.output.console();
    console.line(format!(
        "Hydraulics: {} (bit at {:.1} m MD, {:.1} m TVD)",
        scenario.name, scenario.operation.bit_md_m, analysis.system.bit_tvd_m
    ));
    let units = scenario.display_units;
    console.line(text_table(
        &["quantity", "value"],
        &page::summary_rows(&analysis, units),
    ));
    let headers = page::budget_headers(units);
    console.line(text_table(
        &headers.iter().map(String::as_str).collect::<Vec<_>>(),
        &page::budget_rows(&analysis, units),
    ));
    console.line(text_table(
        &page::CONSTRAINT_HEADERS,
        &page::constraint_rows(&analysis.constraints, units),
    ));
    for c in analysis.constraints.iter().filter(|c| !c.ok) {
        console.warn(format!(
            "constraint `{}` is violated at this flow (margin {:.4e} {})",
            c.name, c.margin, c.unit
        ));
    }
    let page = page::hydraulics_page(&scenario, &analysis)?;
    targets.commit(
        &page.files,
        " (hydraulics.html, spp-flow.svg, hydraulics.json)",
        &console,
        || page.json,
    )?;
    Ok(())
}

/// A library error as the flag or the scenario key that fixes it (exit 2).
fn fix_for(e: HydraulicsError, args: &HydraulicsArgs, flow_from_flag: bool) -> anyhow::Error {
    match e {
        HydraulicsError::UnknownTool { .. } => usage("--tool", e),
        HydraulicsError::FlowOutsideRange { .. } | HydraulicsError::Tool(_) if flow_from_flag => {
            usage("--flow", e)
        }
        HydraulicsError::FlowOutsideRange { .. } | HydraulicsError::Tool(_) => common::exit_2(
            key_error(&args.scenario, "operation.flow_rate", e.to_string()),
        ),
        HydraulicsError::NoInputs
        | HydraulicsError::Window(_)
        | HydraulicsError::NotFinite { .. } => {
            common::exit_2(format!("{}: {e}", args.scenario.display()))
        }
    }
}
