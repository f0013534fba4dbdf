//! Every bounded size a user can give (issue 14), each defined once: the flag checks (through
//! [`CountLimit::parser`], so clap refuses a value out of range with exit code 2 before
//! anything is allocated or spawned), the file checks and the `--help` texts
//! ([`CountLimit::help`]) all read these constants, and the README's "Limits" table lists
//! them.

use crate::units::compact_number;

pub mod hydraulics;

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
pub const OPTIMIZER_BUDGET: CountLimit = CountLimit {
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

/// A value a user gives, in a scenario file or on the command line: what it is, its SI unit,
/// the values accepted and its default. Defined once here, each is read by the file check
/// (`scenario`), the flag check and its `--help` text (the CLI) and `hotadvisor init`'s starter
/// file, so the three cannot disagree.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValueLimit {
    /// What the value is, for messages (`the element length`).
    pub what: &'static str,
    /// SI unit of `min`, `max` and `default` (`m`, `s`, `N`; empty for a number).
    pub unit: &'static str,
    /// Smallest value accepted.
    pub min: f64,
    /// Whether `min` itself is refused (a value must be above it).
    pub above_min: bool,
    /// Largest value accepted.
    pub max: f64,
    /// The default where the key or flag is left out (`None`: required or derived).
    pub default: Option<f64>,
    /// Why the range ends there, added to the message (`no rig lifts more`; may be empty).
    pub why: &'static str,
}

impl ValueLimit {
    /// Whether `value` is accepted (finite and inside the range).
    pub fn accepts(&self, value: f64) -> bool {
        let above = if self.above_min {
            value > self.min
        } else {
            value >= self.min
        };
        value.is_finite() && above && value <= self.max
    }

    /// `Ok(value)` when accepted, else "WHAT must be RANGE, found SHOWN", where `shown` is
    /// the value as the user wrote it (`"2 cm"`, `0.01`).
    pub fn check_shown(&self, value: f64, shown: &str) -> Result<f64, String> {
        if self.accepts(value) {
            Ok(value)
        } else {
            let why = if self.why.is_empty() {
                String::new()
            } else {
                format!(" ({})", self.why)
            };
            Err(format!(
                "{} must be {}, found {shown}{why}",
                self.what,
                self.range_text()
            ))
        }
    }

    /// [`ValueLimit::check_shown`] with the value shown in SI.
    pub fn check(&self, value: f64) -> Result<f64, String> {
        self.check_shown(value, &self.with_unit(value))
    }

    /// The accepted values in words: `within 0.05 to 100 m`, `above 0 and at most 1000 Hz`.
    pub fn range_text(&self) -> String {
        let (lo, hi) = (compact_number(self.min), self.with_unit(self.max));
        if self.above_min {
            format!("above {lo} and at most {hi}")
        } else {
            format!("within {lo} to {hi}")
        }
    }

    /// The default as text with its unit (`5 m`, `0.9`), or `none`.
    pub fn default_text(&self) -> String {
        self.default
            .map_or_else(|| "none".to_string(), |d| self.with_unit(d))
    }

    /// `text`, the accepted range and the default, for the `--help` of a flag that overrides
    /// the scenario key `key`: `Target element length h, within 0.05 to 100 m [default: the
    /// scenario's `dynamics.element_length`, else 5 m]`.
    pub fn help_for_key(&self, text: &str, key: &str) -> String {
        let default = match self.default {
            Some(_) => format!("the scenario's `{key}`, else {}", self.default_text()),
            None => format!("the scenario's `{key}`"),
        };
        format!("{text}, {} [default: {default}]", self.range_text())
    }

    /// A value in SI followed by this limit's unit.
    fn with_unit(&self, value: f64) -> String {
        if self.unit.is_empty() {
            compact_number(value)
        } else {
            format!("{} {}", compact_number(value), self.unit)
        }
    }
}

/// Longest simulated time accepted (s): `--duration`, `dynamics.duration`, sweep run lengths.
pub const MAX_DURATION_S: f64 = 1e5;

/// Simulated time of a full run (`dynamics.duration`, `simulate --duration`); 120 s is the
/// paper's run (MODEL.md Section 7).
pub const DURATION_S: ValueLimit = ValueLimit {
    what: "the simulated time",
    unit: "s",
    min: 0.0,
    above_min: true,
    max: MAX_DURATION_S,
    default: Some(120.0),
    why: "",
};

/// A settle time before averaging (`dynamics.reduced.settle`, `sweep --settle`).
pub const SETTLE_S: ValueLimit = ValueLimit {
    what: "the settle time",
    unit: "s",
    min: 0.0,
    above_min: false,
    max: MAX_DURATION_S,
    default: None,
    why: "",
};

/// An averaging window (`dynamics.reduced.averaging`, `sweep --averaging`).
pub const AVERAGING_S: ValueLimit = ValueLimit {
    what: "the averaging window",
    unit: "s",
    min: 0.0,
    above_min: true,
    max: MAX_DURATION_S,
    default: None,
    why: "",
};

/// Element length h (m): `--element-length` and `dynamics.element_length`; with the deepest
/// bit accepted (25 km) the range bounds the mesh to 500000 elements.
pub const ELEMENT_LENGTH_M: ValueLimit = ValueLimit {
    what: "the element length",
    unit: "m",
    min: 0.05,
    above_min: false,
    max: 100.0,
    default: Some(5.0),
    why: "",
};

/// A fixed time step (s): `dynamics.dt` and `--dt` (the default is `auto`, the Courant factor
/// times the stability bound).
pub const TIME_STEP_S: ValueLimit = ValueLimit {
    what: "the time step",
    unit: "s",
    min: 1e-7,
    above_min: false,
    max: 1.0,
    default: None,
    why: "",
};

/// HOT frequency (Hz): `hot.frequency`, `--frequency`, sweep and compare frequencies; the top
/// is far above any hydraulic oscillator (5–30 Hz).
pub const FREQUENCY_HZ: ValueLimit = ValueLimit {
    what: "the HOT frequency",
    unit: "Hz",
    min: 0.0,
    above_min: true,
    max: 1e3,
    default: None,
    why: "far above any hydraulic oscillator, 5–30 Hz",
};

/// HOT force amplitude Fa (N): `hot.amplitude`, the optimizer's box, sweep grids and points,
/// `simulate --amplitude`.
pub const HOT_AMPLITUDE_N: ValueLimit = ValueLimit {
    what: "the HOT force amplitude",
    unit: "N",
    min: 0.0,
    above_min: false,
    max: 2e6,
    default: None,
    why: "far above any hydraulic oscillator, whose force is 10–200 kN",
};

/// Distance from the bit to a HOT's lower end D (m): `hot.placement`, the optimizer's box,
/// sweep grids and points, `simulate --placement`.
pub const HOT_PLACEMENT_M: ValueLimit = ValueLimit {
    what: "the HOT placement from the bit",
    unit: "m",
    min: 0.0,
    above_min: false,
    max: 2e4,
    default: None,
    why: "no well is longer than 20 km",
};

/// Dahl pre-sliding distance δ0 (mm): `friction.dahl.delta0_mm` and `--delta0-mm`; 0.1 mm is
/// MODEL.md Section 3's value.
pub const DAHL_DELTA0_MM: ValueLimit = ValueLimit {
    what: "the Dahl pre-sliding distance δ0 (mm)",
    unit: "",
    min: 1e-6,
    above_min: false,
    max: 1e3,
    default: Some(0.1),
    why: "",
};

/// A hook load or block weight (N): 20 MN (≈ 2000 t) is above the hoisting capacity of any rig,
/// so more is a typing error (`plan --h-min`, `plan.h_min`, `operation.block_weight`,
/// `--block-weight`).
pub const HOOK_LOAD_N: ValueLimit = ValueLimit {
    what: "the hook load",
    unit: "N",
    min: 0.0,
    above_min: false,
    max: 2e7,
    default: None,
    why: "20 MN: no rig lifts more",
};

/// The travelling-block weight (N): `operation.block_weight`, `--block-weight`.
pub const BLOCK_WEIGHT_N: ValueLimit = ValueLimit {
    what: "the block weight",
    ..HOOK_LOAD_N
};

/// The lowest hook load to slide with (N): `plan --h-min` and `plan.h_min` (MODEL.md
/// Section 13); above 0, at most [`HOOK_LOAD_N`]'s top.
pub const H_MIN_N: ValueLimit = ValueLimit {
    what: "the minimum hook load",
    above_min: true,
    ..HOOK_LOAD_N
};

/// A tortuosity amplitude (deg), inclination or azimuth: `survey.tortuosity.amplitude_deg`,
/// `…azimuth_amplitude_deg` and `--tortuosity` (MODEL.md 2.1). Commercial torque-and-drag
/// tools add 0.5–3°; 10° would be a hole no one drills.
pub const TORTUOSITY_AMPLITUDE_DEG: ValueLimit = ValueLimit {
    what: "the tortuosity amplitude",
    unit: "deg",
    min: 0.0,
    above_min: false,
    max: 10.0,
    default: None,
    why: "a drilled hole's small doglegs are a few degrees",
};

/// The tortuosity period P (m): `survey.tortuosity.period` and `--tortuosity` (MODEL.md 2.1).
/// It must also be at least the element length h (a wave shorter than an element is not
/// modelled); above 1000 m it is no longer a small dogleg but the plan's own curve.
pub const TORTUOSITY_PERIOD_M: ValueLimit = ValueLimit {
    what: "the tortuosity period",
    unit: "m",
    min: 0.0,
    above_min: true,
    max: 1000.0,
    default: Some(30.0),
    why: "a longer wave is the plan's own curve",
};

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
