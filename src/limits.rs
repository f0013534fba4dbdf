//! Every bounded size a user can give (issue 14), each defined once: the flag checks (through
//! [`CountLimit::parser`], so clap refuses a value out of range with exit code 2 before
//! anything is allocated or spawned), the file checks and the `--help` texts
//! ([`CountLimit::help`]) all read these constants, and the README's "Limits" table lists
//! them.

/// An inclusive range of a count a user gives, with what it counts (for messages).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CountLimit {
    /// What is counted, plural (`worker threads`).
    pub what: &'static str,
    /// Smallest value accepted.
    pub min: usize,
    /// Largest value accepted.
    pub max: usize,
}

impl CountLimit {
    /// `Ok(value)` inside the range, else the message "expected MIN to MAX WHAT, found V".
    pub fn check(&self, value: usize) -> Result<usize, String> {
        if (self.min..=self.max).contains(&value) {
            Ok(value)
        } else {
            Err(format!(
                "expected {} to {} {}, found {value}",
                self.min, self.max, self.what
            ))
        }
    }

    /// A clap value parser: a whole number (also written `1e4`) inside the range, else a
    /// usage error (exit 2) saying the range, before anything is allocated or spawned.
    pub fn parser(self) -> impl Fn(&str) -> Result<usize, String> + Clone + Send + Sync + 'static {
        move |text: &str| {
            let t = text.trim();
            let whole = t.parse::<usize>().ok().or_else(|| {
                let v = t.parse::<f64>().ok()?;
                // Within the range, a float holds every whole number exactly.
                (v.fract() == 0.0 && v >= 0.0 && v <= self.max as f64).then_some(v as usize)
            });
            whole.and_then(|v| self.check(v).ok()).ok_or_else(|| {
                format!(
                    "expected {} to {} {}, found `{t}`",
                    self.min, self.max, self.what
                )
            })
        }
    }

    /// `text` followed by the accepted range, for a flag's `--help`.
    pub fn help(&self, text: &str) -> String {
        format!("{text} ({} to {})", self.min, self.max)
    }
}

/// `--threads`: a fixed cap rather than a multiple of the cores, so the same command line is
/// accepted on every machine, and as large as the biggest common node (256 cores). Measured
/// on 2 cores (a one-point sweep, `hotadvisor --threads N sweep ...`): 128 and 256 threads
/// add under 0.05 s, 512 add 0.3 s, 1024 add 3 s and 10000 took 48 s. Results never depend
/// on the thread count.
pub const THREADS: CountLimit = CountLimit {
    what: "worker threads",
    min: 1,
    max: 256,
};

/// Points of one sweep (the product of the grid's counts, or the rows of a points file, or a
/// sweep file's `points`): a million reduced runs is days of CPU on a cluster, and the grid
/// itself stays below about 200 MB.
pub const SWEEP_POINTS: CountLimit = CountLimit {
    what: "sweep points",
    min: 1,
    max: 1_000_000,
};

/// Values of one `--grid` range `start:stop:count`.
pub const GRID_RANGE_VALUES: CountLimit = CountLimit {
    what: "values in a grid range",
    min: 1,
    max: 100_000,
};

/// `calibrate dahl --steps-per-cycle`: below 16 a cycle is not resolved; 100000 is already 50
/// times the default (2000) and keeps each fit within minutes.
pub const DAHL_STEPS_PER_CYCLE: CountLimit = CountLimit {
    what: "time steps per cycle",
    min: 16,
    max: 100_000,
};

/// `bench --repeats`: at least one timed run; the best of 100 is as good as it gets.
pub const BENCH_REPEATS: CountLimit = CountLimit {
    what: "repeats",
    min: 1,
    max: 100,
};

/// `optimize --budget`, `compare --budget` and the scenario's `optimize.budget`: the search
/// needs 8 evaluations to start (MODEL.md Section 10).
pub const OPTIMISER_BUDGET: CountLimit = CountLimit {
    what: "evaluations",
    min: 8,
    max: 100_000,
};

/// Bit depths of a section plan (`plan --depths`, `--step`, `[plan]`): every depth is a
/// roadmap solve and a verification run per candidate (MODEL.md Section 13).
pub const PLAN_DEPTHS: CountLimit = CountLimit {
    what: "bit depths",
    min: 2,
    max: 1000,
};

/// The largest hook load a value may give (N): 20 MN (≈ 2000 t) is above the hoisting capacity
/// of any rig, so a larger minimum hook load (`plan --h-min`, `plan.h_min`) is a typing error.
pub const MAX_HOOK_LOAD_N: f64 = 2e7;

/// `optimize.top` (recommendations reported) and `optimize.uncertainty.recommendations`
/// (recommendations re-evaluated over the model's unknowns, several runs each).
pub const RECOMMENDATIONS: CountLimit = CountLimit {
    what: "recommendations",
    min: 1,
    max: 100,
};

/// `validate --max-points`: one dynamic run per scheme and sample.
pub const VALIDATE_SAMPLES: CountLimit = CountLimit {
    what: "compared samples",
    min: 1,
    max: 10_000,
};

/// Excitation periods of one dynamic run (duration × frequency): the run keeps one zone count
/// per period, so this bounds that memory (40 MB) as well as the run time.
pub const RUN_PERIODS: CountLimit = CountLimit {
    what: "excitation periods per run",
    min: 1,
    max: 10_000_000,
};

/// Longest simulated time accepted (s): `--duration`, `dynamics.duration`, sweep run lengths.
pub const MAX_DURATION_S: f64 = 1e5;

/// Accepted element lengths h (m): `--element-length` and `dynamics.element_length`; with the
/// deepest bit accepted (25 km) they bound the mesh to 500000 elements.
pub const ELEMENT_LENGTH_RANGE_M: (f64, f64) = (0.05, 100.0);

/// Highest HOT frequency accepted (Hz): far above any hydraulic oscillator (5–30 Hz).
pub const MAX_FREQUENCY_HZ: f64 = 1e3;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_names_the_range_and_help_shows_it() {
        assert_eq!(THREADS.check(8), Ok(8));
        assert_eq!(
            THREADS.check(100_000).unwrap_err(),
            "expected 1 to 256 worker threads, found 100000"
        );
        assert!(DAHL_STEPS_PER_CYCLE.check(0).is_err());
        assert_eq!(BENCH_REPEATS.help("Repeats"), "Repeats (1 to 100)");
        let parse = DAHL_STEPS_PER_CYCLE.parser();
        assert_eq!(parse("2e3"), Ok(2000));
        assert_eq!(parse(" 16 "), Ok(16));
        for bad in ["1e10", "0", "15", "-5", "2.5", "many", "1e400"] {
            let e = parse(bad).unwrap_err();
            assert!(
                e.starts_with("expected 16 to 100000 time steps per cycle, found"),
                "{e}"
            );
        }
    }
}
