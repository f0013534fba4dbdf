//! `hotadvisor import witsml DIR --out SCENARIO.toml`: an editable scenario from a WITSML
//! 1.4.1.1 well folder, over [`hotadvisor::import::import_scenario`].

use super::common::Exit;
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use hotadvisor::import::{import_scenario, ImportOptions, OptionNames, StringChoice};
use hotadvisor::scenario::Scenario;
use hotadvisor::survey::{Station, Survey, SurveyError};
use hotadvisor::time::parse_iso8601_s;
use hotadvisor::units::{parse_quantity, Dimension, UnitSystem};
use hotadvisor::witsml::read_well_dir;
use hotadvisor::witsml::{Trajectory, WitsmlError};
use std::path::PathBuf;

/// Import well data into a scenario.
#[derive(Debug, Args)]
pub struct ImportArgs {
    /// What to import from.
    #[command(subcommand)]
    pub command: ImportCommand,
}

/// The import sources.
#[derive(Debug, Subcommand)]
pub enum ImportCommand {
    /// A WITSML 1.4.1.1 well folder (trajectory, wbGeometry, tubular, bhaRun, log objects).
    Witsml(WitsmlArgs),
}

/// `import witsml`.
#[derive(Debug, Args)]
#[command(
    after_help = "Every file directly in DIR whose contents start with `<` is read; the object type comes from the root element (file names carry no meaning). The survey comes from the trajectory, the casing from the wbGeometry, the string from the tubular named by --tubular (uid or name) or the one in the hole at --at TIME (its bhaRun). What came from which file and what was assumed is written as a comment at the top of SCENARIO.toml and printed.\nAn existing --out file is not overwritten without --force.\n\nExample:\n  hotadvisor import witsml ../shared/data/volve-witsml/f4 --at 2016-10-05T07:00:00Z --out scenarios/volve-f4-tubing-on-dp.toml"
)]
pub struct WitsmlArgs {
    /// The well folder.
    pub dir: PathBuf,
    /// The scenario file to write.
    #[arg(long, value_name = "SCENARIO.toml")]
    pub out: PathBuf,
    /// The tubular to import, by uid or name.
    #[arg(long, value_name = "ID", conflicts_with = "at")]
    pub tubular: Option<String>,
    /// Import the tubular in the hole at this time (ISO 8601, e.g. 2016-10-05T07:00:00Z).
    #[arg(long, value_name = "TIME")]
    pub at: Option<String>,
    /// Mud density, e.g. "1025 kg/m3" or "8.55 ppg" [default: the logs' MWIN, else 1025 kg/m3 seawater].
    #[arg(long, value_name = "QTY", allow_hyphen_values = true)]
    pub mud_density: Option<String>,
    /// Travelling-block weight, e.g. "659 kN" [default: the time log's empty-hook reading].
    #[arg(long, value_name = "QTY", allow_hyphen_values = true)]
    pub block_weight: Option<String>,
    /// Scenario name [default: the --out file stem].
    #[arg(long)]
    pub name: Option<String>,
    /// Overwrite an existing --out file.
    #[arg(long)]
    pub force: bool,
}

fn usage(message: String) -> anyhow::Error {
    Exit { code: 2, message }.into()
}

/// Run `import`.
pub fn run(args: ImportArgs) -> Result<()> {
    match args.command {
        ImportCommand::Witsml(a) => run_witsml(a),
    }
}

fn run_witsml(args: WitsmlArgs) -> Result<()> {
    // Never one of the folder's files, whatever --force says.
    let targets = super::common::file_targets(&[&args.dir], &[("--out", &args.out)])?;
    if args.out.exists() && !args.force {
        return Err(usage(format!(
            "{} already exists: choose another --out or pass --force to overwrite it",
            args.out.display()
        )));
    }
    let quantity = |flag: &str, text: &Option<String>, dim| -> Result<Option<f64>> {
        match text {
            None => Ok(None),
            Some(t) => {
                let v = parse_quantity(t, dim, UnitSystem::Si)
                    .map_err(|e| usage(format!("{flag}: {e}")))?;
                if v <= 0.0 {
                    return Err(usage(format!("{flag}: must be positive, found `{t}`")));
                }
                Ok(Some(v))
            }
        }
    };
    let mud_density_kg_per_m3 = quantity("--mud-density", &args.mud_density, Dimension::Density)?;
    if let Some(m) = mud_density_kg_per_m3 {
        if !(500.0..=3000.0).contains(&m) {
            return Err(usage(format!(
                "--mud-density: expected 500 to 3000 kg/m3, found {m:.1} kg/m3"
            )));
        }
    }
    let block_weight_n = quantity("--block-weight", &args.block_weight, Dimension::Force)?;
    if let Some(w) = block_weight_n {
        hotadvisor::limits::BLOCK_WEIGHT_N
            .check(w)
            .map_err(|e| usage(format!("--block-weight: {e}")))?;
    }
    let string = match (&args.tubular, &args.at) {
        (Some(id), _) => StringChoice::Tubular(id.clone()),
        (None, Some(t)) => StringChoice::At(parse_iso8601_s(t).ok_or_else(|| {
            usage(format!(
                "--at: expected an ISO 8601 date-time such as 2016-10-05T07:00:00Z, found `{t}`"
            ))
        })?),
        (None, None) => StringChoice::Only,
    };
    let name = args.name.clone().unwrap_or_else(|| {
        args.out
            .file_stem()
            .map_or_else(|| "imported".into(), |s| s.to_string_lossy().into_owned())
    });
    if name.contains('"') || name.contains('\\') {
        bail!("--name: a name without quotes or backslashes, found `{name}`");
    }
    let objects = read_well_dir(&args.dir)?;
    for t in &objects.trajectories {
        check_survey(t)?;
    }
    let imported = import_scenario(
        &objects,
        &ImportOptions {
            name,
            string,
            mud_density_kg_per_m3,
            block_weight_n,
            names: OptionNames {
                tubular: "--tubular ID",
                at: "--at TIME",
                mud_density: "--mud-density",
                block_weight: "--block-weight",
            },
        },
    )?;
    // The written file must load: check it before anything is written.
    Scenario::from_text(&imported.toml, &args.out).with_context(|| {
        format!(
            "the imported scenario does not validate (nothing written to {})",
            args.out.display()
        )
    })?;
    super::common::commit(
        &targets,
        &[("--out", args.out.clone(), imported.toml.as_bytes())],
    )?;
    println!("wrote {} from {}:", args.out.display(), args.dir.display());
    for n in &imported.notes {
        println!("  - {n}");
    }
    println!(
        "next: hotadvisor static {}   (skipped: {} file(s) of other object types or not XML)",
        args.out.display(),
        objects.skipped.len()
    );
    Ok(())
}

/// The trajectory's stations checked by the survey's rules (MODEL.md Section 2: MD ≥ 0 and
/// strictly increasing, inclination 0–180°, no reversal), a breach named at its station's
/// element (file, line, 1-based number, uid) with its MD, never in the scenario not written.
fn check_survey(trajectory: &Trajectory) -> Result<(), WitsmlError> {
    let stations: Vec<Station> = trajectory
        .stations
        .iter()
        .map(|s| Station {
            md_m: s.md_m,
            inclination_rad: s.incl_rad,
            azimuth_rad: s.azi_rad,
        })
        .collect();
    let Err(e) = Survey::new(stations) else {
        return Ok(());
    };
    let k = e
        .location()
        .station
        .unwrap_or(0)
        .min(trajectory.stations.len() - 1);
    let here = &trajectory.stations[k];
    let md = here.md_m;
    let before = || trajectory.stations[k.saturating_sub(1)].place.describe();
    let message = match e {
        SurveyError::NegativeMd { md_m, .. } => {
            format!("md {md_m} m is negative; expected 0 m or deeper")
        }
        SurveyError::MdNotIncreasing { .. } => format!(
            "md {md} m is the MD of {} too: two stations at one depth; remove one",
            before()
        ),
        SurveyError::InclinationOutOfRange {
            inclination_deg, ..
        } => format!(
            "at MD {md:.2} m: incl {}° is outside 0 to 180°",
            (inclination_deg * 1e6).round() / 1e6
        ),
        SurveyError::Reversal { dogleg_deg, .. } => format!(
            "at MD {md:.2} m: the dogleg from {} is {dogleg_deg:.1}°, a reversal: no minimum-curvature arc joins the two stations",
            before()
        ),
        other => format!("at MD {md:.2} m: {other}"),
    };
    Err(here.place.err(message))
}
