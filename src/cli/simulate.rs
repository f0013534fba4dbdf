//! `hotadvisor simulate`: one dynamic run of the scenario (MODEL.md Sections 5–8).

use super::common;
use super::overrides::{self, ModelOverrides};
use anyhow::Result;
use clap::Args;
use hotadvisor::analysis::evaluate;
use hotadvisor::dynamics::RunSpec;
use hotadvisor::limits::{DURATION_S, FREQUENCY_HZ};
use hotadvisor::pages::simulate as simulate_page;
use hotadvisor::report::text_table;
use std::path::PathBuf;

/// Simulate the string with the HOT: hook load, WOB, drag reduction, propagation.
#[derive(Debug, Args)]
#[command(
    after_help = "Writes reports/<scenario>/simulate.html (open it in a browser), simulate-timeseries.csv,\nsimulate-nodes.csv, simulate-hook-wob.svg, simulate-amplitude.svg, simulate-friction.svg and\nsimulate.json.\n\nExample:\n  hotadvisor simulate scenarios/well-xx1.toml --amplitude 20kN --frequency 15 --placement 400 --duration 30"
)]
pub struct SimulateArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// HOT force amplitude Fa: N, or with a unit (20kN, 4.5klbf) [default: the scenario's
    /// `hot.amplitude`].
    #[arg(long, value_name = "FORCE", allow_hyphen_values = true)]
    pub amplitude: Option<String>,
    /// HOT frequency f in Hz (the `help` text gives the range).
    #[arg(
        long,
        value_name = "HZ",
        allow_negative_numbers = true,
        help = FREQUENCY_HZ.help_for_key("HOT frequency f in Hz", "hot.frequency")
    )]
    pub frequency: Option<f64>,
    /// Distance from the bit to the HOT's lower end: m, or with a unit (400, 1300ft)
    /// [default: the scenario's `hot.placement`].
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub placement: Option<String>,
    /// Simulated time in s (the `help` text gives the range).
    #[arg(
        long,
        value_name = "S",
        allow_negative_numbers = true,
        help = DURATION_S.help_for_key("Simulated time in s, rounded up to whole excitation periods (and then printed)", "dynamics.duration")
    )]
    pub duration: Option<f64>,
    /// Run the optimizer's reduced-time run (`dynamics.reduced`) instead of the full run
    /// [default: the full run].
    #[arg(long, conflicts_with = "duration")]
    pub reduced: bool,
    #[command(flatten)]
    pub model: ModelOverrides,
    #[command(flatten)]
    pub tortuosity: super::tortuosity_flag::TortuosityFlag,
    #[command(flatten)]
    pub output: common::ReportOutput,
}

/// Run `simulate`.
pub fn run(args: SimulateArgs) -> Result<()> {
    let mut scenario = common::load_scenario(&args.scenario)?;
    args.model.apply(&mut scenario)?;
    args.tortuosity.apply(&mut scenario)?;
    let targets = args.output.targets(&scenario, &[])?;
    let console = args.output.console();
    // With several tools the others move with tool 1 (`--placement`), keeping the spacing.
    let setting = hotadvisor::compare::AtSetting {
        amplitude_n: match &args.amplitude {
            Some(a) => Some(overrides::setting_value("--amplitude", "amplitude", a)?),
            None => None,
        },
        frequency_hz: match args.frequency {
            Some(f) => Some(
                FREQUENCY_HZ
                    .check(f)
                    .map_err(|e| super::common::usage("--frequency", e))?,
            ),
            None => None,
        },
        placement_m: match &args.placement {
            Some(p) => Some(overrides::setting_value("--placement", "placement", p)?),
            None => None,
        },
    }
    .resolve(&scenario);
    if scenario.hot.tool_count() > 1 {
        console.line(format!(
            "{} tools at {} from the bit, run at relative phase 0 (optimize and plan average over phase); left out: {}",
            scenario.hot.tool_count(),
            hotadvisor::pages::optimize::placements_cell(&setting),
            hotadvisor::optimize::phases::MUD_COUPLING_LEFT_OUT
        ));
    }
    let mut spec = if args.reduced {
        RunSpec::reduced(&scenario)
    } else {
        RunSpec::full(&scenario)
    };
    spec.record_series = true;
    if let Some(d) = args.duration {
        spec.duration_s = DURATION_S
            .check(d)
            .map_err(|e| super::common::usage("--duration", e))?;
        spec.averaging_s = spec.averaging_s.min(d / 2.0);
    }
    let result = evaluate(&scenario, setting, &spec).map_err(|e| match (&e, &args.placement) {
        (
            hotadvisor::analysis::EvaluationError::Placement(_)
            | hotadvisor::analysis::EvaluationError::Mesh(_),
            Some(p),
        ) => {
            anyhow::anyhow!("--placement {p}: {e}")
        }
        _ => anyhow::Error::new(e),
    })?;
    for w in &result.warnings {
        console.warn(w);
    }
    let requested = spec.with_hot(setting.amplitude_n, setting.frequency_hz);
    if requested.simulated_s() > requested.duration_s * (1.0 + 1e-9) {
        let source = if args.duration.is_some() {
            "--duration"
        } else {
            "the duration"
        };
        console.line(format!(
            "{source} {} s rounded up to {} s: a run is a whole number of excitation periods ({} at {} Hz)",
            requested.duration_s,
            (requested.simulated_s() * 1e6).round() / 1e6,
            requested.whole_periods(),
            setting.frequency_hz
        ));
    }
    if result.stick_slip {
        console.warn(simulate_page::STICK_SLIP_NOTE);
    }
    console.line(format!(
        "Simulation: {} ({}, bit {:?}, excitation {}, {} nodes, dt {:.3e} s of bound {:.3e} s, {} s simulated, averaged over the last {:.3} s)",
        scenario.name,
        result.scheme,
        result.spec.bit,
        result.spec.excitation.name(),
        result.nodes,
        result.dt_s,
        result.dt_bound_s,
        (result.duration_s * 1e6).round() / 1e6,
        result.averaging_s
    ));
    console.line(scenario.field_factor_line());
    let rows = simulate_page::summary_rows(&result, scenario.display_units);
    console.line(text_table(&["quantity", "value"], &rows));
    let page = simulate_page::simulate_page(&scenario, &result)?;
    targets.commit(&page.files, "simulate.html", &console, || page.json)?;
    Ok(())
}
