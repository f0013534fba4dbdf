//! `hotadvisor init`: write a commented starter scenario to edit, so a first run needs no
//! hand-written TOML.

use super::common::Exit;
use anyhow::{Context, Result};
use clap::Args;
use hotadvisor::output::write_atomic;
use hotadvisor::scenario::starter::starter_scenario;
use std::path::PathBuf;

/// Write a commented starter scenario (a small horizontal well) to edit.
#[derive(Debug, Args)]
#[command(
    after_help = "The file documents every key with its meaning, unit and default, and runs as written.\n\nExample:\n  hotadvisor init my-well.toml\n  hotadvisor static my-well.toml"
)]
pub struct InitArgs {
    /// Where to write the scenario (TOML), relative to the current directory.
    #[arg(default_value = "scenario.toml", value_name = "PATH")]
    pub path: PathBuf,
    /// Overwrite PATH if it exists (refused by default).
    #[arg(long)]
    pub force: bool,
}

/// Run `init`.
pub fn run(args: InitArgs) -> Result<()> {
    if args.path.exists() && !args.force {
        return Err(Exit {
            code: 2,
            message: format!(
                "{} already exists: choose another PATH or pass --force to overwrite it",
                args.path.display()
            ),
        }
        .into());
    }
    let text = starter_scenario().context("filling in the starter scenario's defaults")?;
    write_atomic(&args.path, text.as_bytes())
        .with_context(|| format!("writing the starter scenario {}", args.path.display()))?;
    println!(
        "wrote {}: a commented starter scenario; next: hotadvisor static {}",
        args.path.display(),
        args.path.display()
    );
    Ok(())
}
