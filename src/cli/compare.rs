//! `hotadvisor compare`: candidate BHAs side by side (several scenario files, or one file's
//! base case and its `[[variant]]`s).

use super::common::{self, Console};
use super::overrides::{self, ModelOverrides};
use anyhow::{anyhow, bail, Result};
use clap::Args;
use hotadvisor::compare::{check, compare, AtSetting, CompareMode};
use hotadvisor::pages::compare as page;
use hotadvisor::report::text_table;
use hotadvisor::scenario::{is_valid_name, Scenario};
use std::path::{Path, PathBuf};

/// Compare candidate BHAs: for each case, the optimizer's best HOT setting (or one given
/// setting with --at), side by side: DR, placement, WOB fluctuation, hook load, propagation.
#[derive(Debug, Args)]
#[command(
    after_help = "Cases: each file's base case, then its [[variant]] tables (a variant is the base file with\n`replace = [ { section = 7, length = 216 } ]`, a whole `string = [...]` or `hot = {...}` changed).\nWrites reports/<name>/compare.html (open it in a browser) and compare.json.\n\nExamples:\n  hotadvisor compare scenarios/well-xx1-bhas.toml\n  hotadvisor compare scenarios/well-xx1-bhas.toml --at \"amplitude=20kN,frequency=15,placement=400\"\n  hotadvisor compare a.toml b.toml --budget 60 --name a-vs-b --json -"
)]
pub struct CompareArgs {
    /// Scenario files (TOML); each contributes its base case and its [[variant]]s.
    #[arg(required = true, value_name = "SCENARIO")]
    pub scenarios: Vec<PathBuf>,
    /// Evaluate this HOT setting on every case instead of optimizing: `amplitude=20kN,frequency=15,placement=400`
    /// (force N or with a unit, Hz, distance from the bit to the tool's lower end m or with a unit);
    /// a key left out takes each case's [hot] value, `--at hot` takes them all from there.
    #[arg(long, value_name = "SETTING")]
    pub at: Option<String>,
    /// With --at: run each case for the scenario's full [dynamics] duration instead of the optimizer's reduced run.
    #[arg(long, requires = "at")]
    pub full: bool,
    /// Search evaluations per case (reduced-time runs) [default: the first scenario's optimize.budget, else 120].
    #[arg(
        long,
        value_name = "N",
        conflicts_with = "at",
        value_parser = hotadvisor::limits::OPTIMIZER_BUDGET.parser(),
        help = hotadvisor::limits::OPTIMIZER_BUDGET.help("Search evaluations per case (reduced-time runs) [default: the first scenario's optimize.budget, else 120]")
    )]
    pub budget: Option<usize>,
    /// Search the free (Fa, f) box of [optimize] even when the scenario has a [[hot_tool]]
    /// catalogue (a study: amplitude and frequency as knobs, no hydraulics).
    #[arg(long)]
    pub free_box: bool,
    /// Report folder name under reports/ [default: the single scenario's name, else `compare`].
    #[arg(long, value_name = "NAME")]
    pub name: Option<String>,
    #[command(flatten)]
    pub model: ModelOverrides,
    #[command(flatten)]
    pub tools: super::tools::ToolsFlags,
    /// Write the comparison as JSON to PATH (`-` = stdout; then nothing else goes to stdout).
    #[arg(long, value_name = "PATH")]
    pub json: Option<String>,
    /// Report folder [default: reports/<name>/].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Parse `--at`: `amplitude=20kN,frequency=15,placement=400`, any subset, or `hot`.
pub fn parse_at(text: &str) -> Result<AtSetting> {
    let mut at = AtSetting::default();
    if text.trim().eq_ignore_ascii_case("hot") {
        return Ok(at);
    }
    if text.trim().is_empty() {
        return Err(super::common::usage("--at", "expected `amplitude=20kN,frequency=15,placement=400` (any of the three) or `hot`, found an empty value"));
    }
    for part in text.split(',') {
        let Some((key, value)) = part.split_once('=') else {
            bail!(
                "--at: expected key=value, found `{}` (keys: amplitude, frequency, placement)",
                part.trim()
            );
        };
        let (key, value) = (key.trim(), value.trim());
        let slot = match key {
            "amplitude" => &mut at.amplitude_n,
            "frequency" => &mut at.frequency_hz,
            "placement" => &mut at.placement_m,
            _ => {
                return Err(super::common::usage(
                    "--at",
                    format!("unknown key `{key}`: expected amplitude, frequency or placement"),
                ))
            }
        };
        if slot.is_some() {
            return Err(super::common::usage(
                "--at",
                format!("`{key}` is given twice"),
            ));
        }
        *slot = Some(overrides::setting_value(
            &format!("--at {key}"),
            key,
            value,
        )?);
    }
    Ok(at)
}

/// Every case of every file, with the model overrides applied; case names must be unique.
fn load_cases(args: &CompareArgs) -> Result<Vec<(String, Scenario)>> {
    let mut cases: Vec<(String, Scenario)> = Vec::new();
    for path in &args.scenarios {
        let scenario = common::load_scenario(path)?;
        for (name, mut case) in scenario.cases() {
            args.model.apply(&mut case)?;
            args.tools.apply(&mut case)?;
            if args.free_box {
                common::set_catalogue_aside(&mut case);
            }
            if let Some((_, other)) = cases.iter().find(|(n, _)| *n == name) {
                let where_ = |s: &Scenario| {
                    s.file
                        .as_ref()
                        .map_or_else(String::new, |p| p.display().to_string())
                };
                bail!(
                    "two cases are named `{name}` ({} and {}): rename a scenario or a [[variant]]",
                    where_(other),
                    where_(&case)
                );
            }
            cases.push((name, case));
        }
    }
    if cases.len() < 2 {
        bail!("{}: nothing to compare: give two or more scenario files, or add [[variant]] tables (see `hotadvisor compare --help`)", args.scenarios[0].display());
    }
    // One page, one unit system: the base case's (`--units` where given), every case's
    // tool checks and warnings included.
    let units = cases[0].1.display_units;
    for (_, case) in &mut cases {
        case.display_units = units;
    }
    Ok(cases)
}

/// Run `compare`.
pub fn run(args: CompareArgs) -> Result<()> {
    let at = args.at.as_deref().map(parse_at).transpose()?;
    if let Some(n) = args.name.as_deref().filter(|n| !is_valid_name(n)) {
        return Err(super::common::usage("--name", format!("the name names the report folder: use letters, digits, `-`, `_` or `.`, found `{n}`")));
    }
    let cases = load_cases(&args)?;
    let name = args.name.clone().unwrap_or_else(|| {
        if args.scenarios.len() == 1 {
            cases[0].1.name.clone()
        } else {
            "compare".into()
        }
    });
    let mode = match at {
        Some(setting) => CompareMode::At {
            setting,
            full_run: args.full,
        },
        None => {
            let budget = args.budget.or(cases[0].1.optimize.budget).unwrap_or(120);
            CompareMode::Optimize { budget }
        }
    };
    check(&cases, mode).map_err(|e| anyhow!(e))?;
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| Path::new("reports").join(&name));
    let inputs: Vec<&Path> = cases.iter().flat_map(|(_, c)| c.input_files()).collect();
    let targets = common::ReportTargets::check(&inputs, dir, &args.json)?;
    let console = Console::new(&args.json, false);
    let result = common::run_job(mode.work(cases.len()), "comparing", |ctx| {
        compare(&cases, mode, ctx)
    })?;
    console.line(format!(
        "BHA comparison: {name} ({} cases, {:.1} s)",
        result.rows.len(),
        result.wall_s
    ));
    let units = cases.first().map(|b| b.1.display_units).unwrap_or_default();
    console.line(text_table(
        &page::HEADERS,
        &page::table_rows(&result, units),
    ));
    if page::several_tools(&cases) {
        console.line(format!(
            "several HOTs: DR is the mean over the tools' relative phase; left out: {}",
            hotadvisor::optimize::phases::MUD_COUPLING_LEFT_OUT
        ));
    }
    let page = page::compare_page(&name, &cases, &result)?;
    targets.commit(&page.files, "compare.html", &console, || page.json)?;
    if result.termination.is_interrupted() {
        return Err(common::Exit::interrupted(format!(
            "the cases done so far are in {}",
            targets.dir().display()
        )));
    }
    Ok(())
}
