//! `hotadvisor monitor`: watch a well's rig log against the scenario's roadmap (MODEL.md
//! Section 16): rig states, readings and their friction factors, alarms, the plan update.
//! `readings.jsonl` and `alarms.jsonl` in the report folder are append-only and resumed
//! (a restarted monitor re-derives the readings and writes only those not yet written, after
//! checking the written ones match); `monitor.html` and `monitor.json` are written atomically
//! at the end. `--replay SPEED` plays a finished log as if live; `--follow` polls the files
//! (and the folder) for new rows and parts until Ctrl-C (one CSV or LAS file is read by its
//! appended lines, [`RigLogFollower`]).

use super::common::{self, Console, Exit};
use super::monitor_follow::{follow, print_updates};
use super::monitor_replay::{replay, ReplayClock, IDLE_BIT_M};
use super::monitor_serve::LiveServer;
use anyhow::Result;
use hotadvisor::measured::rig_log::{read_rig_log, RigLog, RigLogFollower};
use hotadvisor::monitor::json::{alarm_json, reading_json};
use hotadvisor::monitor::Quantities;
use hotadvisor::monitor::{with_worker, Advice, Monitor, MonitorOptions};
use hotadvisor::output::jsonl::JsonlFile;
use hotadvisor::pages::monitor::{operation, Shown};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Flags of `monitor`.
#[derive(Debug, clap::Args)]
pub struct MonitorArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// The rig log: one CSV or LAS file, the WITSML parts of one time log (any order), or a
    /// folder.
    #[arg(long, value_name = "FILES|DIR", num_args = 1.., required = true)]
    pub log: Vec<PathBuf>,
    /// Keep watching the files and folder for new rows and parts (until Ctrl-C).
    #[arg(long)]
    pub follow: bool,
    /// Play a finished log as if live, SPEED log seconds per second (600 = ten minutes a second).
    #[arg(long, value_name = "SPEED")]
    pub replay: Option<f64>,
    /// Serve the page live at ADDR (e.g. 127.0.0.1:8080), pushed by server-sent events; after a
    /// finished log or a replay it keeps serving until Ctrl-C.
    #[arg(long, value_name = "ADDR")]
    pub serve: Option<String>,
    /// With --replay: an idle stretch of the log (the bit within 0.5 m, no rotation, no flow)
    /// longer than S log seconds is played as S seconds, so the page shows the first
    /// readings within its first minute.
    #[arg(long, value_name = "S", default_value_t = 600.0)]
    pub replay_idle: f64,
    /// Seconds between polls with --follow.
    #[arg(long, value_name = "S", default_value_t = 1.0)]
    pub poll: f64,
    /// Width of the state window (s).
    #[arg(long, value_name = "S", default_value_t = MonitorOptions::default().window_s)]
    pub window: f64,
    /// Fewest samples of a reading.
    #[arg(long, value_name = "N", default_value_t = MonitorOptions::default().min_samples)]
    pub min_samples: usize,
    /// Stand length (m): the plan is updated at most once per stand.
    #[arg(long, value_name = "M", default_value_t = MonitorOptions::default().stand_length_m)]
    pub stand_length: f64,
    /// The pre-job plan: the `plan.json` of `hotadvisor plan`; each plan update says how far
    /// its re-planned placement and flow moved from that plan's first recommendation.
    #[arg(long, value_name = "PLAN_JSON")]
    pub plan: Option<PathBuf>,
    /// Output flags.
    #[command(flatten)]
    pub output: common::ReportOutput,
}

pub(super) fn bad_input(e: impl std::fmt::Display) -> anyhow::Error {
    Exit {
        code: 2,
        message: e.to_string(),
    }
    .into()
}

/// The append-only outputs: lines already written are checked against this run's.
pub(super) struct Journals {
    readings: JsonlFile,
    alarms: JsonlFile,
    existing_readings: Vec<String>,
    existing_alarms: Vec<String>,
}

impl Journals {
    fn open(dir: &Path, console: &Console) -> Result<Journals> {
        std::fs::create_dir_all(dir).map_err(|e| {
            anyhow::anyhow!("cannot create the report folder {}: {e}", dir.display())
        })?;
        let (readings, r) = JsonlFile::open(&dir.join("readings.jsonl"))?;
        let (alarms, a) = JsonlFile::open(&dir.join("alarms.jsonl"))?;
        for (name, torn) in [
            ("readings.jsonl", r.torn_bytes),
            ("alarms.jsonl", a.torn_bytes),
        ] {
            if torn > 0 {
                console.warn(format!(
                    "{name}: a torn last line ({torn} bytes) was cut off; it is written again"
                ));
            }
        }
        if !r.lines.is_empty() {
            console.line(format!(
                "resuming: {} reading(s) and {} alarm(s) already in {}",
                r.lines.len(),
                a.lines.len(),
                dir.display()
            ));
        }
        Ok(Journals {
            readings,
            alarms,
            existing_readings: r.lines,
            existing_alarms: a.lines,
        })
    }

    /// Writes the readings and alarms of `m` not yet in the files.
    fn write(&mut self, m: &Monitor) -> Result<()> {
        for r in &m.readings[self.readings.lines.min(m.readings.len())..] {
            self.readings.append(&reading_json(r).to_string())?;
        }
        for a in &m.alarms[self.alarms.lines.min(m.alarms.len())..] {
            self.alarms.append(&alarm_json(a).to_string())?;
        }
        Ok(())
    }
}

/// Checks the lines already written against this run's, up to what this run has.
fn check_existing(existing: &[String], produced: &[String], name: &str) -> Result<()> {
    for (k, (old, new)) in existing.iter().zip(produced).enumerate() {
        if old != new {
            return Err(bad_input(format!(
                "{name}, line {}: written by another run (another log, scenario or thresholds): expected {new}, found {old}; write to another --out folder",
                k + 1
            )));
        }
    }
    Ok(())
}

/// `--replay`, `--window`, `--poll`, `--min-samples`, `--stand-length` and `--replay-idle`.
fn check_flags(args: &MonitorArgs) -> Result<()> {
    if let Some(speed) = args.replay {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(common::usage(
                "--replay",
                format!("expected a speed > 0 (log seconds per second), found {speed}"),
            ));
        }
        if args.follow {
            return Err(common::usage(
                "--replay",
                "plays a finished log; it is not used with --follow",
            ));
        }
    }
    if !(args.window.is_finite() && args.window > 0.0) {
        return Err(common::usage(
            "--window",
            format!("expected a window > 0 s, found {}", args.window),
        ));
    }
    if !(args.poll.is_finite() && (0.01..=60.0).contains(&args.poll)) {
        return Err(common::usage(
            "--poll",
            format!("expected 0.01 to 60 s, found {}", args.poll),
        ));
    }
    if args.min_samples == 0 {
        return Err(common::usage(
            "--min-samples",
            "expected at least 1 sample per reading, found 0",
        ));
    }
    if !(args.stand_length.is_finite() && args.stand_length > 0.0) {
        return Err(common::usage(
            "--stand-length",
            format!("expected a stand length > 0 m, found {}", args.stand_length),
        ));
    }
    if !(args.replay_idle.is_finite() && args.replay_idle > 0.0) {
        return Err(common::usage(
            "--replay-idle",
            format!("expected a time > 0 s, found {}", args.replay_idle),
        ));
    }
    Ok(())
}

/// Refuses a log the monitor cannot use (before anything is written): no bit-depth curve
/// (every reading is placed by it), or, read whole, no sample that passes the plausibility
/// rules (MODEL.md 16.1).
fn check_log(
    log: &RigLog,
    scenario: &hotadvisor::scenario::Scenario,
    options: &MonitorOptions,
    follow: bool,
) -> Result<()> {
    use hotadvisor::measured::rig_log::RigCurve;
    if log.sources.is_empty() {
        return Err(bad_input(format!(
            "{}: no rig curve the monitor reads (only the time); expected at least bit depth (`bit_depth` or BITDEP, DBTM, Depth), hook load, rpm, flow and hole depth",
            log.source()
        )));
    }
    if log.curve(RigCurve::BitDepth).is_none() {
        return Err(bad_input(format!(
            "{}: no bit-depth curve (`bit_depth` in CSV, BITDEP, DBTM or Depth in LAS and WITSML); every state and reading is placed by the bit's depth",
            log.source()
        )));
    }
    let survey_end_m = scenario.survey.final_md_m();
    let rules: Vec<_> = (0..log.len())
        .filter(|&i| log.value(RigCurve::BitDepth, i).is_finite())
        .map(|i| {
            (
                i,
                hotadvisor::monitor::implausible(log, i, survey_end_m, options),
            )
        })
        .collect();
    if !follow && !rules.is_empty() && rules.iter().all(|(_, r)| r.is_some()) {
        let (i, rule) = rules[0];
        return Err(bad_input(format!(
            "{}: no sample with a plausible bit depth: every one has {} or another implausible depth (the first: {:.1} m, hole depth {:.1} m, survey to {survey_end_m:.1} m MD); is the depth curve in another unit, or the log of another well?",
            log.place(i),
            rule.map_or("", |r| r.describe()),
            log.value(RigCurve::BitDepth, i),
            log.value(RigCurve::HoleDepth, i)
        )));
    }
    Ok(())
}

/// The pre-job plan's advice from `--plan`, `None` without the flag.
fn read_pre_job_plan(path: Option<&Path>) -> Result<Option<Advice>> {
    let Some(path) = path else {
        return Ok(None);
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| common::usage("--plan", format!("cannot read {}: {e}", path.display())))?;
    let json: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
        bad_input(format!(
            "{}, line {}: not JSON ({e}); expected the plan.json of `hotadvisor plan`",
            path.display(),
            e.line()
        ))
    })?;
    Advice::from_plan_json(&json)
        .map(Some)
        .map_err(|e| bad_input(format!("{}: {e}", path.display())))
}

/// The live page's server when `--serve` asks for one (a port in use is refused).
fn bind_live(args: &MonitorArgs, console: &Console) -> Result<Option<LiveServer>> {
    let Some(address) = &args.serve else {
        return Ok(None);
    };
    let server = LiveServer::bind(address)
        .map_err(|e| common::usage("--serve", format!("cannot listen on `{address}`: {e}")))?;
    console.line(format!(
        "serving the live page at http://{}/",
        server.address
    ));
    Ok(Some(server))
}

/// Run the monitor.
pub fn run(args: MonitorArgs) -> Result<()> {
    let console = args.output.console();
    let scenario = common::load_scenario(&args.scenario)?;
    check_flags(&args)?;
    let pre_job = read_pre_job_plan(args.plan.as_deref())?;
    let options = MonitorOptions {
        window_s: args.window,
        min_samples: args.min_samples,
        stand_length_m: args.stand_length,
        ..MonitorOptions::default()
    };
    // Every output is checked against the inputs (the scenario, the logs, the pre-job plan)
    // before any work, so no output lands on an input, whatever the flags.
    let mut inputs: Vec<&Path> = args.log.iter().map(PathBuf::as_path).collect();
    inputs.extend(args.plan.as_deref());
    let targets = args.output.targets(&scenario, &inputs)?;
    let (follower, log) = if args.follow {
        let (follower, log) = RigLogFollower::open(&args.log).map_err(bad_input)?;
        (Some(follower), log)
    } else {
        (None, read_rig_log(&args.log).map_err(bad_input)?)
    };
    check_log(&log, &scenario, &options, args.follow)?;
    let mut live = bind_live(&args, &console)?;
    report_curves(&console, &log);
    crate::interrupt::install().map_err(|e| anyhow::anyhow!(e))?;
    let stop = crate::interrupt::flag();
    let dir = targets.dir().to_path_buf();
    let mut journals = Journals::open(&dir, &console)?;
    let start = Instant::now();
    let mut m = Monitor::new(&scenario, options);
    m.pre_job = pre_job;
    let mut io = Io {
        journals: &mut journals,
        stop,
        console: &console,
        live: &mut live,
    };
    watch(&args, &mut m, &log, follower, &mut io)?;
    if let Some(server) = live
        .as_mut()
        .filter(|_| !args.follow && !stop.load(Ordering::Relaxed))
    {
        console.line("the log is done; serving until Ctrl-C");
        server.tick(&m, true);
        while !stop.load(Ordering::Relaxed) {
            server.tick(&m, false);
            std::thread::sleep(Duration::from_millis(50));
        }
    }
    summary(&console, &m, start.elapsed().as_secs_f64());
    let page = hotadvisor::pages::monitor::monitor_page(&scenario, &m);
    targets.commit(
        &page.files,
        " (monitor.html, monitor.json, readings.jsonl, alarms.jsonl)",
        &console,
        || page.json,
    )?;
    if stop.load(Ordering::Relaxed) && !args.follow && live.is_none() {
        return Err(Exit::interrupted(format!(
            "the readings so far are in {}",
            dir.display()
        )));
    }
    Ok(())
}

/// What the watching loops write to and poll: the journals, Ctrl-C, the console, the page.
pub(super) struct Io<'a> {
    pub(super) journals: &'a mut Journals,
    pub(super) stop: &'a AtomicBool,
    pub(super) console: &'a Console,
    pub(super) live: &'a mut Option<LiveServer>,
}

/// Watches the log as the flags say: replayed, followed (the slow steps on a worker beside
/// the reader), or read whole.
fn watch(
    args: &MonitorArgs,
    m: &mut Monitor,
    log: &RigLog,
    follower: Option<RigLogFollower>,
    io: &mut Io,
) -> Result<()> {
    if let Some(speed) = args.replay {
        let play = ReplayClock::new(log, args.replay_idle);
        if play.skipped_s > 0.0 {
            io.console.line(format!(
                "replay: {} idle stretch(es) longer than {} s (the bit within {IDLE_BIT_M} m, no rotation, no flow) each played as {} s: {:.1} h of log skipped",
                play.stretches,
                args.replay_idle,
                args.replay_idle,
                play.skipped_s / 3600.0
            ));
        }
        return replay(m, log, speed, &play, io);
    }
    m.push(log, 0..log.len());
    match follower {
        Some(follower) => {
            m.defer_jobs();
            let scenario = m.scenario();
            with_worker(scenario, |worker| {
                follow(m, follower, args.poll, io, worker)
            })
        }
        None => {
            m.advance(true, io.stop);
            write_checked(io.journals, m)
        }
    }
}

/// Checks what the files already hold against this run, then appends the rest.
pub(super) fn write_checked(journals: &mut Journals, m: &Monitor) -> Result<()> {
    let n = journals.existing_readings.len().min(m.readings.len());
    let produced: Vec<String> = m.readings[..n]
        .iter()
        .map(|r| reading_json(r).to_string())
        .collect();
    check_existing(&journals.existing_readings, &produced, "readings.jsonl")?;
    let n = journals.existing_alarms.len().min(m.alarms.len());
    let produced: Vec<String> = m.alarms[..n]
        .iter()
        .map(|a| alarm_json(a).to_string())
        .collect();
    check_existing(&journals.existing_alarms, &produced, "alarms.jsonl")?;
    journals.write(m)
}

fn report_curves(console: &Console, log: &RigLog) {
    let found: Vec<String> = log
        .sources
        .iter()
        .map(|(c, n)| format!("{} ← {n}", c.name()))
        .collect();
    console.line(format!(
        "{}: {} rows; curves {}",
        log.source(),
        log.len(),
        found.join(", ")
    ));
    for note in hotadvisor::monitor::missing_curve_notes(log) {
        console.warn(note);
    }
}

/// The console summary, quantities in the display units (`--units` overrides the scenario's).
fn summary(console: &Console, m: &Monitor, wall_s: f64) {
    let q = Shown(m.scenario().display_units);
    console.line(format!(
        "{} rows, {} state intervals, {} readings ({} with a friction factor), {} alarms, {} plan update(s) in {wall_s:.2} s",
        m.log.len(),
        m.intervals.len() + usize::from(m.open_interval().is_some()),
        m.readings.len(),
        m.readings.iter().filter(|r| r.friction_factor.is_some()).count(),
        m.alarms.len(),
        m.plan_updates.len()
    ));
    for op in hotadvisor::monitor::TREND_OPERATIONS {
        if let Some(mu) = m.trend.smoothed(op) {
            console.line(format!(
                "  {} friction factor (smoothed, latest): {mu:.3} from {} readings",
                operation(op),
                m.trend.points(op).len()
            ));
        }
    }
    print_updates(console, m, 0);
    if let Some(p) = m.plan_updates.last() {
        console.line(format!(
            "  plan update: {}",
            p.hot_recommendation_in(m.scenario(), &q)
        ));
    }
    if let Some(learning) = &m.hot_learning {
        console.line(format!(
            "  HOT learned from the slides: {}",
            learning.describe()
        ));
    }
    if let Some(line) = pumps_on_line(m, &q) {
        console.line(line);
    }
    for line in hotadvisor::monitor::describe_dropped(&m.dropped, &q) {
        console.warn(line);
    }
}

/// The pumps-on hook loads and what the hydraulics did to them (MODEL.md 16.1): the range of
/// the corrections added (in the display units `q`), or how many stayed uncorrected and why;
/// `None` without any.
fn pumps_on_line(m: &Monitor, q: &Shown) -> Option<String> {
    let corrections: Vec<f64> = m
        .readings
        .iter()
        .filter_map(|r| r.pumps_on_correction.map(|c| c.total_n))
        .collect();
    let uncorrected: Vec<&str> = m
        .readings
        .iter()
        .filter_map(|r| r.pumps_on_note.as_deref())
        .collect();
    let mut parts = Vec::new();
    if !corrections.is_empty() {
        let lo = corrections.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = corrections
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        parts.push(format!(
            "{} pumps-on hook load(s) corrected by the hydraulics (jet impact, annular pressure and shear): +{} to +{}",
            corrections.len(),
            q.force(lo),
            q.force(hi)
        ));
    }
    if let Some(first) = uncorrected.first() {
        parts.push(format!(
            "{} pumps-on hook load(s) {first}",
            uncorrected.len()
        ));
    }
    (!parts.is_empty()).then(|| format!("  {}", parts.join("; ")))
}
