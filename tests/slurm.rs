//! The nightly sweep on a real Slurm cluster (issue 14): the test starts a one-node cluster on
//! localhost (munged, slurmctld and slurmd from Debian's `munge` and `slurm-wlm`, every file in
//! a temporary directory), submits `slurm/sweep.sbatch` as a job array (one shard per task)
//! and `slurm/merge.sbatch` after it (`--dependency=afterok`), and checks the merged file is
//! byte-identical to the unsharded sweep; then it cancels one array task mid-run with
//! `scancel`, resubmits that task alone (it resumes its shard file) and checks the merge is
//! still identical. The daemons are shut down at the end, also when the test fails.
//!
//! Ignored (listed as such in the test summary) where `build.rs` finds no Slurm daemons or
//! munge, unless `HOTADVISOR_REQUIRE_TOOLS` names `slurm` (as `.ci/run` does, after installing
//! them): then a missing program fails the test.

use std::io::Read;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// A 64-point grid: 2 shards of 32 reduced runs, about 1 s each on one thread.
const GRID: &str = "amplitude=10kN:40kN:4,placement=100:800:16";
const SHARDS: usize = 2;
const SCENARIO: &str = "scenarios/well-xx1.toml";
/// The Slurm commands the test runs, exactly as the Sweeps guide (docs/sweeps.md) shows them
/// (`$JOB` and `$AGAIN` are the job ids sbatch printed; the test adds `--output=` to keep the
/// job logs in its temporary directory).
const SUBMIT_ARRAY: &str = "sbatch --parsable --array=1-2 --export=ALL,SHARDS=2 slurm/sweep.sbatch";
const SUBMIT_MERGE: &str =
    "sbatch --parsable --dependency=afterok:$JOB --export=ALL,SHARDS=2 slurm/merge.sbatch";
const CANCEL_TASK: &str = "scancel ${JOB}_1";
const RESUBMIT_TASK: &str = "sbatch --parsable --array=1 --export=ALL,SHARDS=2 slurm/sweep.sbatch";
const MERGE_AFTER_RESUBMIT: &str =
    "sbatch --parsable --dependency=afterok:$AGAIN --export=ALL,SHARDS=2 slurm/merge.sbatch";
/// Longest wait for a job, or for the cluster to come up.
const TIMEOUT: Duration = Duration::from_secs(180);

/// The programs the test needs, looked up on PATH and in the sbin directories.
const PROGRAMS: [&str; 8] = [
    "munged",
    "slurmctld",
    "slurmd",
    "sbatch",
    "scancel",
    "scontrol",
    "sinfo",
    "squeue",
];

fn find(program: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path)
        .chain(["/usr/sbin", "/usr/bin", "/sbin", "/usr/local/sbin"].map(PathBuf::from))
        .map(|dir| dir.join(program))
        .find(|p| p.is_file())
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// stdout of a command that must succeed.
fn checked(output: std::io::Result<Output>, what: &str) -> String {
    let output = output.unwrap_or_else(|e| panic!("{what}: cannot run: {e}"));
    assert!(
        output.status.success(),
        "{what}: {}\n{}",
        output.status,
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).trim().to_string()
}

/// A free TCP port on localhost (bound, then released for the daemon).
fn free_port() -> u16 {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").expect("bind a free port");
    listener.local_addr().expect("local address").port()
}

/// A running one-node cluster; dropping it shuts the daemons down.
struct Cluster {
    dir: tempfile::TempDir,
    programs: Vec<PathBuf>,
}

impl Cluster {
    fn program(&self, name: &str) -> &Path {
        let i = PROGRAMS
            .iter()
            .position(|p| *p == name)
            .expect("known program");
        &self.programs[i]
    }

    fn conf(&self) -> PathBuf {
        self.dir.path().join("slurm.conf")
    }

    /// A Slurm client command talking to this cluster, run from the repository root.
    fn client(&self, name: &str) -> Command {
        let mut cmd = Command::new(self.program(name));
        cmd.env("SLURM_CONF", self.conf()).current_dir(repo());
        cmd
    }

    /// Start munged, slurmctld and slurmd; a failure naming a missing program.
    fn start() -> Cluster {
        let programs: Vec<Option<PathBuf>> = PROGRAMS.iter().map(|p| find(p)).collect();
        let missing: Vec<&str> = PROGRAMS
            .iter()
            .zip(&programs)
            .filter(|(_, p)| p.is_none())
            .map(|(name, _)| *name)
            .collect();
        assert!(
            missing.is_empty(),
            "tests/slurm.rs: {} not installed; install Debian's slurm-wlm and munge (`apt-get install slurm-wlm munge`, which .ci/run does)",
            missing.join(", ")
        );
        let cluster = Cluster {
            dir: tempfile::tempdir().expect("temp dir"),
            programs: programs.into_iter().flatten().collect(),
        };
        let d = cluster.dir.path();
        for sub in ["state", "spool", "log"] {
            std::fs::create_dir_all(d.join(sub)).unwrap();
        }
        let mut key = vec![0u8; 1024];
        std::fs::File::open("/dev/urandom")
            .and_then(|mut f| f.read_exact(&mut key))
            .expect("read /dev/urandom");
        let key_file = d.join("munge.key");
        std::fs::write(&key_file, &key).unwrap();
        std::fs::set_permissions(&key_file, std::fs::Permissions::from_mode(0o600)).unwrap();
        let socket = d.join("munge.socket");
        checked(
            Command::new(cluster.program("munged"))
                .arg(format!("--socket={}", socket.display()))
                .arg(format!("--key-file={}", key_file.display()))
                .arg(format!("--pid-file={}", d.join("munged.pid").display()))
                .arg(format!("--log-file={}", d.join("log/munged.log").display()))
                .arg(format!("--seed-file={}", d.join("munge.seed").display()))
                .arg("--force")
                .output(),
            "munged",
        );
        let user = checked(Command::new("id").arg("-un").output(), "id -un");
        let conf = format!(
            "ClusterName=hot{port}\n\
             SlurmctldHost=localhost\n\
             SlurmUser={user}\n\
             SlurmctldPort={port}\n\
             SlurmdPort={slurmd_port}\n\
             AuthType=auth/munge\n\
             CredType=cred/munge\n\
             AuthInfo=socket={socket}\n\
             StateSaveLocation={d}/state\n\
             SlurmdSpoolDir={d}/spool\n\
             SlurmctldPidFile={d}/slurmctld.pid\n\
             SlurmdPidFile={d}/slurmd.pid\n\
             SlurmctldLogFile={d}/log/slurmctld.log\n\
             SlurmdLogFile={d}/log/slurmd.log\n\
             ProctrackType=proctrack/linuxproc\n\
             TaskPlugin=task/none\n\
             SelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\n\
             ReturnToService=2\n\
             MpiDefault=none\n\
             JobAcctGatherType=jobacct_gather/none\n\
             AccountingStorageType=accounting_storage/none\n\
             NodeName=localhost CPUs=2 RealMemory=1000 State=UNKNOWN\n\
             PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n",
            port = free_port(),
            slurmd_port = free_port(),
            socket = socket.display(),
            d = d.display(),
        );
        std::fs::write(cluster.conf(), conf).unwrap();
        for daemon in ["slurmctld", "slurmd"] {
            checked(
                Command::new(cluster.program(daemon))
                    .arg("-f")
                    .arg(cluster.conf())
                    .env("SLURM_CONF", cluster.conf())
                    .output(),
                daemon,
            );
        }
        let start = Instant::now();
        loop {
            let state = cluster.client("sinfo").args(["-h", "-o", "%T"]).output();
            if state.is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "idle") {
                break;
            }
            assert!(
                start.elapsed() < TIMEOUT,
                "the node did not come up: see {}/log",
                d.display()
            );
            std::thread::sleep(Duration::from_millis(200));
        }
        cluster
    }

    /// Run one of docs/sweeps.md's `sbatch` lines (`$JOB`/`$AGAIN` replaced by `job`), with its
    /// log in `log` and the nightly environment (output folder `out`); returns the job id.
    fn sbatch(&self, line: &str, job: &str, log: &Path, out: &Path) -> String {
        let line = line.replace("$JOB", job).replace("$AGAIN", job);
        let words: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(words[..2], ["sbatch", "--parsable"]);
        let mut cmd = self.client("sbatch");
        cmd.arg("--parsable")
            .arg(format!("--output={}", log.display()))
            .args(&words[2..])
            .env("HOTADVISOR", env!("CARGO_BIN_EXE_hotadvisor"))
            .env("SCENARIO", SCENARIO)
            .env("GRID", GRID)
            .env("OUT", out)
            .env("DATE", "2026-01-01")
            .env("LABEL", "slurm-test")
            .env("RAYON_NUM_THREADS", "1");
        checked(cmd.output(), "sbatch")
    }

    /// Job states of `job` (every task of an array), from `scontrol show job`.
    fn states(&self, job: &str) -> Vec<String> {
        let text = checked(
            self.client("scontrol").args(["show", "job", job]).output(),
            "scontrol show job",
        );
        text.split_whitespace()
            .filter_map(|w| w.strip_prefix("JobState="))
            .map(str::to_string)
            .collect()
    }

    /// Wait until every task of `job` has ended; returns their states.
    fn wait(&self, job: &str) -> Vec<String> {
        let start = Instant::now();
        loop {
            let states = self.states(job);
            let ended = |s: &String| {
                ![
                    "PENDING",
                    "RUNNING",
                    "CONFIGURING",
                    "COMPLETING",
                    "SUSPENDED",
                ]
                .contains(&s.as_str())
            };
            if !states.is_empty() && states.iter().all(ended) {
                return states;
            }
            assert!(
                start.elapsed() < TIMEOUT,
                "job {job} still {states:?} after {TIMEOUT:?}; logs in {}",
                self.dir.path().display()
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = self.client("scontrol").arg("shutdown").output();
        let d = self.dir.path().to_path_buf();
        let start = Instant::now();
        let pid_files = ["slurmctld.pid", "slurmd.pid", "munged.pid"].map(|f| d.join(f));
        // The Slurm daemons remove their pid files on exit; munged is stopped by its pid.
        while pid_files[..2].iter().any(|p| p.exists()) && start.elapsed() < TIMEOUT {
            std::thread::sleep(Duration::from_millis(100));
        }
        for pid_file in &pid_files {
            if let Ok(pid) = std::fs::read_to_string(pid_file) {
                let _ = Command::new("kill").arg(pid.trim()).output();
            }
        }
    }
}

fn lines(path: &Path) -> usize {
    std::fs::read_to_string(path).map_or(0, |t| t.lines().count())
}

#[test]
#[cfg_attr(
    no_slurm,
    ignore = "slurm not installed: apt-get install slurm-wlm munge"
)]
fn nightly_sweep_as_a_slurm_job_array_merges_identical_to_the_unsharded_sweep() {
    let cluster = Cluster::start();
    let work = tempfile::tempdir().unwrap();
    let reference = work.path().join("unsharded.jsonl");
    checked(
        Command::new(env!("CARGO_BIN_EXE_hotadvisor"))
            .args(["sweep", SCENARIO, "--grid", GRID, "--quiet", "--output"])
            .arg(&reference)
            .current_dir(repo())
            .output(),
        "unsharded sweep",
    );
    let reference = std::fs::read(&reference).unwrap();
    let log = |name: &str| work.path().join(name);

    // The array (one shard per task), then the merge after every task.
    let out = work.path().join("nightly");
    let job = cluster.sbatch(SUBMIT_ARRAY, "", &log("shard-%a.out"), &out);
    let merge = cluster.sbatch(SUBMIT_MERGE, &job, &log("merge.out"), &out);
    assert_eq!(cluster.wait(&job), vec!["COMPLETED"; SHARDS]);
    assert_eq!(cluster.wait(&merge), vec!["COMPLETED"]);
    assert!(
        std::fs::read(out.join("sweep.jsonl")).unwrap() == reference,
        "the merged sweep differs from the unsharded one"
    );
    assert!(out.join("history.jsonl").exists() && out.join("trend.svg").exists());

    // Task 1 cancelled mid-run, resubmitted alone: it resumes, and the merge is identical.
    let out = work.path().join("killed");
    let shard_rows = 64 / SHARDS;
    let shard_file = out.join(format!("shards/shard-1-of-{SHARDS}.jsonl"));
    let job = cluster.sbatch(SUBMIT_ARRAY, "", &log("killed-%a.out"), &out);
    let start = Instant::now();
    while lines(&shard_file) < 2 {
        assert!(start.elapsed() < TIMEOUT, "shard 1 wrote no row");
        std::thread::sleep(Duration::from_millis(10));
    }
    let cancel = CANCEL_TASK.replace("${JOB}", &job);
    let words: Vec<&str> = cancel.split_whitespace().collect();
    checked(cluster.client(words[0]).args(&words[1..]).output(), &cancel);
    let states = cluster.wait(&job);
    assert!(states.contains(&"CANCELLED".to_string()), "{states:?}");
    let kept = lines(&shard_file);
    assert!(
        kept < 1 + shard_rows,
        "task 1 finished before scancel ({kept} lines)"
    );
    let again = cluster.sbatch(RESUBMIT_TASK, "", &log("again-%a.out"), &out);
    let merge = cluster.sbatch(MERGE_AFTER_RESUBMIT, &again, &log("merge2.out"), &out);
    assert_eq!(cluster.wait(&again), vec!["COMPLETED"]);
    assert_eq!(cluster.wait(&merge), vec!["COMPLETED"]);
    assert_eq!(lines(&shard_file), 1 + shard_rows);
    assert!(
        std::fs::read(out.join("sweep.jsonl")).unwrap() == reference,
        "the merge after the resumed task differs from the unsharded sweep"
    );
}

#[test]
fn readme_shows_the_slurm_commands_this_test_runs() {
    let readme = std::fs::read_to_string(repo().join("docs/sweeps.md")).unwrap();
    for line in [
        format!("JOB=$({SUBMIT_ARRAY})"),
        SUBMIT_MERGE.to_string(),
        CANCEL_TASK.to_string(),
        format!("AGAIN=$({RESUBMIT_TASK})"),
        MERGE_AFTER_RESUBMIT.to_string(),
        format!("export GRID='{GRID}'"),
    ] {
        assert!(readme.contains(&line), "docs/sweeps.md lacks `{line}`");
    }
    assert!(SUBMIT_ARRAY.contains(&format!("--array=1-{SHARDS} ")));
}
