//! What one simulation run is asked to do: HOT settings, friction, bit, numerics, run length.

use super::{BitMode, ExcitationMode, FrictionParams, FrictionScheme, TimeStep};
use serde::Serialize;

/// One run's inputs (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunSpec {
    /// Friction scheme and law parameters.
    pub friction: FrictionParams,
    /// HOT force amplitude Fa (N).
    pub amplitude_n: f64,
    /// HOT frequency f (Hz); also the lock-in frequency, so it must be > 0 even when Fa = 0.
    pub frequency_hz: f64,
    /// How the HOT force enters.
    pub excitation: ExcitationMode,
    /// Bit boundary.
    pub bit: BitMode,
    /// Bit–rock spring kb (N/m).
    pub bit_stiffness_n_per_m: f64,
    /// Bit–rock dashpot cb (N·s/m).
    pub bit_damping_n_s_per_m: f64,
    /// Mass-proportional damping α (1/s).
    pub damping_alpha_per_s: f64,
    /// Time step choice.
    pub time_step: TimeStep,
    /// Courant factor for the automatic step.
    pub courant: f64,
    /// Simulated time (s).
    pub duration_s: f64,
    /// Averaging window at the end (s).
    pub averaging_s: f64,
    /// Keep decimated time series (for `simulate`); off inside the optimizer.
    pub record_series: bool,
    /// Excitation sources beside tool 1's `Fa·sin(ωt)` (MODEL.md Section 15): the further
    /// tools, each at its relative phase; none for one tool.
    #[serde(skip_serializing_if = "ExtraSources::is_empty")]
    pub extra_sources: ExtraSources,
}

/// Most excitation sources beside tool 1's a run may have.
pub const MAX_EXTRA_SOURCES: usize = 3;

/// One more excitation source (MODEL.md Section 15): `Fa·sin(r·ω·t + φ)` on a tool of the
/// model, ω = 2π·f the run's frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Source {
    /// The tool it drives: index into [`super::DynamicModel::hot_nodes`], bit first (0 is
    /// tool 1; a source on tool 1 adds to its force).
    pub tool: usize,
    /// Force amplitude Fa (N).
    pub amplitude_n: f64,
    /// Relative phase φ to tool 1's force (rad).
    pub relative_phase_rad: f64,
    /// Its frequency over the run's, r (1: one frequency; the diagnostic of a tool running
    /// 2 % faster, 1.02). The lock-in stays at the run's frequency.
    pub frequency_ratio: f64,
}

/// The extra sources of a run: up to [`MAX_EXTRA_SOURCES`], in a fixed array so a
/// [`RunSpec`] stays `Copy`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ExtraSources {
    sources: [Option<Source>; MAX_EXTRA_SOURCES],
}

impl ExtraSources {
    /// The sources given, at most [`MAX_EXTRA_SOURCES`] (`None` beyond that).
    pub fn new(sources: &[Source]) -> Option<ExtraSources> {
        if sources.len() > MAX_EXTRA_SOURCES {
            return None;
        }
        let mut out = ExtraSources::default();
        for (slot, s) in out.sources.iter_mut().zip(sources) {
            *slot = Some(*s);
        }
        Some(out)
    }

    /// The sources, in order.
    pub fn iter(&self) -> impl Iterator<Item = &Source> {
        self.sources.iter().flatten()
    }

    /// No extra source.
    pub fn is_empty(&self) -> bool {
        self.sources[0].is_none()
    }
}

impl Serialize for ExtraSources {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.iter())
    }
}

/// The reduced run length used inside the optimizer (MODEL.md Section 8): settle and
/// averaging times for a scheme and bit mode, as measured on the reference well.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReducedRun {
    /// Settle time before averaging (s).
    pub settle_s: f64,
    /// Averaging window (s).
    pub averaging_s: f64,
}

impl ReducedRun {
    /// Defaults by scheme and bit mode (see docs/performance.md, "Reduced-time runs", for the measurements).
    pub fn default_for(scheme: FrictionScheme, bit: BitMode) -> ReducedRun {
        let (settle_s, averaging_s) = match (scheme, bit) {
            (FrictionScheme::DrEmpirical, BitMode::Rock) => (20.0, 4.0),
            (FrictionScheme::DrEmpirical, BitMode::Force) => (80.0, 24.0),
            (_, BitMode::Rock) => (8.0, 4.0),
            (_, BitMode::Force) => (60.0, 10.0),
        };
        ReducedRun {
            settle_s,
            averaging_s,
        }
    }
}

impl RunSpec {
    /// Whole excitation periods the run covers (MODEL.md Section 7: the run is a whole number
    /// of periods, the duration rounded up), as a float so a hostile duration cannot wrap.
    pub fn whole_periods(&self) -> f64 {
        let period = 1.0 / self.frequency_hz;
        ((self.duration_s / period) - 1e-9).ceil().max(1.0)
    }

    /// The simulated time as run (s): [`RunSpec::whole_periods`] periods, at least
    /// `duration_s`.
    pub fn simulated_s(&self) -> f64 {
        self.whole_periods() / self.frequency_hz
    }

    /// The ground spring at the bit (N/m): the bit–rock spring kb for a rock bit, 0 for a
    /// force-controlled bit (MODEL.md Section 5).
    pub fn bit_spring_n_per_m(&self) -> f64 {
        match self.bit {
            BitMode::Rock => self.bit_stiffness_n_per_m,
            BitMode::Force => 0.0,
        }
    }

    /// The same run at other HOT settings.
    pub fn with_hot(self, amplitude_n: f64, frequency_hz: f64) -> RunSpec {
        RunSpec {
            amplitude_n,
            frequency_hz,
            ..self
        }
    }

    /// The same run with no HOT force at all (the no-HOT baseline, MODEL.md Section 8).
    pub fn without_hot(self) -> RunSpec {
        RunSpec {
            amplitude_n: 0.0,
            extra_sources: ExtraSources::default(),
            record_series: false,
            ..self
        }
    }
}
