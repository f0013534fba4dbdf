//! What every subcommand shares: loading a scenario, where reports go, `--json` output,
//! the progress bar every job reports to (quiet when piped), and turning errors into exit
//! codes.

use anyhow::{Context, Result};
use hotadvisor::job::{JobContext, Observer, Progress};
use hotadvisor::output::OutputPlan;
use hotadvisor::scenario::Scenario;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// An error that should exit with a particular code (e.g. 130 after Ctrl-C).
#[derive(Debug, thiserror::Error)]
#[error("{message}")]
pub struct Exit {
    /// Process exit code.
    pub code: u8,
    /// Message for stderr.
    pub message: String,
}

impl Exit {
    /// The exit after Ctrl-C (code 130), saying where the partial results are.
    pub fn interrupted(message: String) -> anyhow::Error {
        Exit {
            code: 130,
            message: format!("interrupted: {message}"),
        }
        .into()
    }

    /// The exit after Ctrl-C of a job whose partial result is not written (a calibration, a
    /// validation): code 130, saying nothing was written to `dir`.
    pub fn interrupted_unwritten(job: &str, dir: &Path) -> anyhow::Error {
        Exit::interrupted(format!(
            "the {job} stopped before it was done; nothing was written to {}",
            dir.display()
        ))
    }
}

/// A usage error (exit code 2) naming the flag: `--duration: expected ...`.
pub fn usage(flag: &str, message: impl std::fmt::Display) -> anyhow::Error {
    Exit {
        code: 2,
        message: format!("{flag}: {message}"),
    }
    .into()
}

/// An input error (exit code 2) whose message names the file and key itself.
pub fn exit_2(message: impl std::fmt::Display) -> anyhow::Error {
    Exit {
        code: 2,
        message: message.to_string(),
    }
    .into()
}

/// Print the error chain and pick the exit code.
pub fn finish(outcome: Result<()>) -> ExitCode {
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let code = e.downcast_ref::<Exit>().map_or(1, |x| x.code);
            let mut message = format!("error: {e}");
            if let Some(flag) = flag_hint(&e) {
                message.push_str(&format!(" ({flag})"));
            }
            for cause in e.chain().skip(1) {
                message.push_str(&format!("\n  caused by: {cause}"));
            }
            eprintln!("{message}");
            ExitCode::from(code)
        }
    }
}

/// The flag that applies a library error's fix, where there is one: the library says what is
/// wrong in its own terms ("write the report elsewhere"), the command line knows its flags.
fn flag_hint(e: &anyhow::Error) -> Option<&'static str> {
    use hotadvisor::calibrate::FrictionFactorError;
    use hotadvisor::output::OutputError;
    use hotadvisor::report::ReportError;
    e.chain().find_map(|cause| {
        // An output error travels alone or inside a page's error.
        let output =
            cause
                .downcast_ref::<OutputError>()
                .or(match cause.downcast_ref::<ReportError>() {
                    Some(ReportError::Output(e)) => Some(e),
                    _ => None,
                });
        if let Some(OutputError::Io { .. }) = output {
            Some("--out DIR")
        } else if let Some(FrictionFactorError::NotIdentifiable { .. }) =
            cause.downcast_ref::<FrictionFactorError>()
        {
            Some("without --separate")
        } else {
            None
        }
    })
}

/// Load and validate a scenario file.
pub fn load_scenario(path: &Path) -> Result<Scenario> {
    // A scenario the checks refuse is bad input: exit code 2, like a bad flag.
    let mut scenario = Scenario::from_path(path).map_err(|e| -> anyhow::Error {
        Exit {
            code: 2,
            message: e.to_string(),
        }
        .into()
    })?;
    apply_display_units(&mut scenario);
    Ok(scenario)
}

/// `--units`, once the command line is read: the unit system every page and console summary
/// shows, over each scenario's own.
static DISPLAY_UNITS: std::sync::OnceLock<hotadvisor::units::UnitSystem> =
    std::sync::OnceLock::new();

/// Set `--units` (first call wins; the command line is read once).
pub fn set_display_units(units: hotadvisor::units::UnitSystem) {
    let _ = DISPLAY_UNITS.set(units);
}

/// A loaded scenario's display units set to `--units` where given.
pub fn apply_display_units(scenario: &mut Scenario) {
    if let Some(&units) = DISPLAY_UNITS.get() {
        scenario.display_units = units;
    }
}

/// `--free-box`: the scenario's `[[hot_tool]]` catalogue set aside, so the search runs over
/// the free (Fa, f) box of `[optimize]` (a study, MODEL.md Section 10).
pub fn set_catalogue_aside(scenario: &mut Scenario) {
    if let Some(h) = scenario.hydraulics.as_mut() {
        h.tools.clear();
    }
}

/// The two output flags of every scenario report command.
#[derive(Debug, clap::Args)]
pub struct ReportOutput {
    /// Write the command's JSON summary to PATH too (`-` = stdout; then nothing else goes to
    /// stdout) [default: no JSON].
    #[arg(long, value_name = "PATH")]
    pub json: Option<String>,
    /// Report folder [default: reports/<scenario name>/].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

impl ReportOutput {
    /// The console for this command's output (human text to stderr when `--json -`).
    pub fn console(&self) -> Console {
        Console::new(&self.json, false)
    }

    /// The report folder of `scenario` and `--json`, checked now, before any work, against
    /// the scenario's files and `inputs` (see [`ReportTargets`]).
    pub fn targets(&self, scenario: &Scenario, inputs: &[&Path]) -> Result<ReportTargets> {
        let mut read: Vec<&Path> = scenario.input_files();
        read.extend_from_slice(inputs);
        ReportTargets::check(&read, report_dir(&self.out, scenario), &self.json)
    }
}

/// Where a command's report goes (its folder and `--json`), checked before the command works
/// and written together at its end, so a failing command writes nothing and none overwrites
/// one of its inputs ([`OutputPlan`]).
pub struct ReportTargets {
    plan: OutputPlan,
    dir: PathBuf,
    json: Option<String>,
}

impl ReportTargets {
    /// Checks the report folder `dir` (`--out DIR`) and `json` (`--json`) against `inputs`.
    pub fn check(inputs: &[&Path], dir: PathBuf, json: &Option<String>) -> Result<ReportTargets> {
        let mut plan = OutputPlan::new();
        plan.read_all(inputs.iter().copied())
            .folder("--out DIR", &dir);
        if let Some(target) = json.as_deref().filter(|t| *t != "-") {
            plan.file("--json", Path::new(target));
        }
        checked(&plan)?;
        Ok(ReportTargets {
            plan,
            dir,
            json: json.clone(),
        })
    }

    /// The report folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Writes `files` into the report folder and `json()` to `--json`, all or none, then prints
    /// `report: <folder>/<shown>` (and the JSON when `--json -`).
    pub fn commit(
        &self,
        files: &hotadvisor::output::OutputSet,
        shown: &str,
        console: &Console,
        json: impl FnOnce() -> serde_json::Value,
    ) -> Result<()> {
        let mut writes = files.in_folder("--out DIR", &self.dir)?;
        let value = self.json.as_ref().map(|_| json());
        let text = match (&self.json, &value) {
            (Some(target), Some(v)) => Some(hotadvisor::output::json_text(target, v)?),
            _ => None,
        };
        if let (Some(target), Some(text)) = (self.json.as_deref().filter(|t| *t != "-"), &text) {
            writes.push(("--json", PathBuf::from(target), text.as_bytes()));
        }
        commit(&self.plan, &writes)?;
        console.line(format!("report: {}/{shown}", self.dir.display()));
        if let (Some("-"), Some(v)) = (self.json.as_deref(), &value) {
            write_json("-", v)?;
        }
        Ok(())
    }
}

/// Prints a log's warnings and records them in the command's `json` as `log_warnings` (only
/// when there are some: a clean log's JSON is unchanged).
pub fn record_log_warnings(console: &Console, warnings: &[String], json: &mut serde_json::Value) {
    for w in warnings {
        console.warn(w);
    }
    if let (false, Some(map)) = (warnings.is_empty(), json.as_object_mut()) {
        map.insert("log_warnings".into(), serde_json::json!(warnings));
    }
}

/// Checks `plan` before any work: an output it refuses is a usage error (exit code 2).
pub fn checked(plan: &OutputPlan) -> Result<()> {
    plan.check().map_err(usage_error)
}

/// The plan of a command that writes single files (no report folder): `inputs` read and
/// `outputs` (flag, path) written, checked now, before any work.
pub fn file_targets(inputs: &[&Path], outputs: &[(&str, &Path)]) -> Result<OutputPlan> {
    let mut plan = OutputPlan::new();
    plan.read_all(inputs.iter().copied());
    for (flag, path) in outputs {
        plan.file(flag, path);
    }
    checked(&plan)?;
    Ok(plan)
}

/// Writes `files` all or none after checking them against `plan` (a refused path is a usage
/// error, exit code 2).
pub fn commit(plan: &OutputPlan, files: &[hotadvisor::output::OutputFile]) -> Result<()> {
    plan.commit(files).map_err(|e| match e {
        hotadvisor::output::OutputError::Target { .. } => usage_error(e),
        other => anyhow::Error::new(other).context("writing the outputs (nothing was written)"),
    })
}

fn usage_error(e: hotadvisor::output::OutputError) -> anyhow::Error {
    Exit {
        code: 2,
        message: e.to_string(),
    }
    .into()
}

/// The report folder: `--out DIR`, or `reports/<scenario name>/` under the current directory.
pub fn report_dir(out: &Option<PathBuf>, scenario: &Scenario) -> PathBuf {
    out.clone()
        .unwrap_or_else(|| Path::new("reports").join(&scenario.name))
}

/// Where human-readable output goes: stdout, or stderr when `--json -` owns stdout. A
/// closed pipe (`hotadvisor ... | head`) silences it instead of failing the run.
pub struct Console {
    to_stderr: bool,
    quiet: bool,
    closed: std::cell::Cell<bool>,
}

impl Console {
    /// A console for a command whose `--json` target is `json`.
    pub fn new(json: &Option<String>, quiet: bool) -> Console {
        Console {
            to_stderr: json.as_deref() == Some("-"),
            quiet,
            closed: std::cell::Cell::new(false),
        }
    }

    /// Print a line of human output.
    pub fn line(&self, text: impl AsRef<str>) {
        use std::io::Write;
        if self.quiet || self.closed.get() {
            return;
        }
        let written = if self.to_stderr {
            writeln!(std::io::stderr().lock(), "{}", text.as_ref())
        } else {
            writeln!(std::io::stdout().lock(), "{}", text.as_ref())
        };
        if written.is_err() {
            self.closed.set(true);
        }
    }

    /// Print a warning (always to stderr).
    pub fn warn(&self, text: impl AsRef<str>) {
        eprintln!("warning: {}", text.as_ref());
    }
}

/// Write a JSON value to `--json PATH` (`-` = stdout), atomically for files.
pub fn write_json(target: &str, value: &serde_json::Value) -> Result<()> {
    hotadvisor::output::write_json_to(target, value)
        .with_context(|| format!("writing --json {target}"))
}

/// The one observer of every command's job: a progress bar on a terminal whose message is the
/// job's stage; hidden when stderr is not a terminal (piped, CI).
pub struct ProgressBar(indicatif::ProgressBar);

impl ProgressBar {
    /// A bar of `total` units in stage `what` until the job reports.
    pub fn new(total: usize, what: &str) -> Self {
        if !std::io::stderr().is_terminal() {
            return ProgressBar(indicatif::ProgressBar::hidden());
        }
        let bar = indicatif::ProgressBar::new(total as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{msg:12} [{bar:40}] {pos}/{len} ({eta} left)")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        bar.set_message(what.to_string());
        ProgressBar(bar)
    }

    /// The job context of a command: Ctrl-C's flag ([`crate::interrupt`]), this bar.
    pub fn context(&self) -> JobContext<'_> {
        JobContext::new(crate::interrupt::flag(), self)
    }

    /// Clear the bar once the job is done.
    pub fn finish(&self) {
        self.0.finish_and_clear();
    }
}

/// Runs a command's `job` in its context: Ctrl-C's handler installed, a [`ProgressBar`] of
/// `total` units in stage `what`, cleared when the job returns.
pub fn run_job<T>(total: usize, what: &str, job: impl FnOnce(&JobContext) -> T) -> Result<T> {
    crate::interrupt::install().map_err(|e| anyhow::anyhow!(e))?;
    let bar = ProgressBar::new(total, what);
    let out = job(&bar.context());
    bar.finish();
    Ok(out)
}

impl Observer for ProgressBar {
    fn progress(&self, p: Progress<'_>) {
        if self.0.is_hidden() {
            return;
        }
        self.0.set_message(p.stage.to_string());
        self.0.set_length(p.total as u64);
        self.0.set_position(p.done as u64);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A report-writing failure says the fix in library terms and the CLI adds its flag; other
    /// errors get no hint.
    #[test]
    fn report_write_failures_get_the_out_flag() {
        let io = std::io::Error::from(std::io::ErrorKind::PermissionDenied);
        let e = anyhow::Error::from(hotadvisor::output::OutputError::io("write", "r/s.csv", io))
            .context("writing the static report");
        assert_eq!(flag_hint(&e), Some("--out DIR"));
        assert_eq!(flag_hint(&anyhow::anyhow!("other")), None);
    }
}
