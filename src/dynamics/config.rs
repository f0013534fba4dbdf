//! Run configuration of the axial dynamics (MODEL.md Sections 5–8).

use crate::friction::{Dahl, DieterichRuina, Empirical, EmpiricalReading};
use serde::Serialize;

/// Friction scheme (MODEL.md Section 6, "Schemes"); chosen once per run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum FrictionScheme {
    /// Constant μ everywhere with stick projection: the classic torque-and-drag assumption.
    #[serde(rename = "coulomb")]
    Coulomb,
    /// Dieterich–Ruina at the instantaneous velocity everywhere (may stick-slip by itself).
    #[serde(rename = "dr")]
    DieterichRuina,
    /// Dahl everywhere (μ0 = μs).
    #[serde(rename = "dahl")]
    Dahl,
    /// Zonal: Coulomb with μs outside the vibrating zone, Dahl inside (the default).
    #[serde(rename = "dr+dahl")]
    DrDahl,
    /// Zonal: Coulomb with μs outside, empirical mean force + equivalent damping inside.
    #[serde(rename = "dr+empirical")]
    DrEmpirical,
}

impl FrictionScheme {
    /// Every scheme, in the order reports list them.
    pub const ALL: [FrictionScheme; 5] = [
        FrictionScheme::Coulomb,
        FrictionScheme::DieterichRuina,
        FrictionScheme::Dahl,
        FrictionScheme::DrDahl,
        FrictionScheme::DrEmpirical,
    ];

    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            FrictionScheme::Coulomb => "coulomb",
            FrictionScheme::DieterichRuina => "dr",
            FrictionScheme::Dahl => "dahl",
            FrictionScheme::DrDahl => "dr+dahl",
            FrictionScheme::DrEmpirical => "dr+empirical",
        }
    }

    /// Parse a scheme name.
    pub fn parse(text: &str) -> Option<FrictionScheme> {
        Self::ALL
            .into_iter()
            .find(|s| s.name().eq_ignore_ascii_case(text.trim()))
    }

    /// Accepted names, for error messages.
    pub const NAMES: &'static str = "coulomb, dr, dahl, dr+dahl, dr+empirical";
}

impl std::fmt::Display for FrictionScheme {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Bit boundary condition (MODEL.md Section 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BitMode {
    /// Compression-only bit–rock spring-dashpot; the rock face advances at ROP (default).
    Rock,
    /// Constant force −WOB at the bit node (the paper's condition).
    Force,
}

impl BitMode {
    /// Parse `rock` or `force`.
    pub fn parse(text: &str) -> Option<BitMode> {
        match text.trim().to_ascii_lowercase().as_str() {
            "rock" => Some(BitMode::Rock),
            "force" => Some(BitMode::Force),
            _ => None,
        }
    }
}

/// How the HOT force enters the string (MODEL.md Section 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ExcitationMode {
    /// `Fe(t)` on the tool's upper node, downhole positive (the paper's condition; default).
    External,
    /// `+Fe` on the lower node and `−Fe` on the upper node (a pressure-driven shock tool).
    Pair,
}

impl ExcitationMode {
    /// Parse `external` or `pair`.
    pub fn parse(text: &str) -> Option<ExcitationMode> {
        match text.trim().to_ascii_lowercase().as_str() {
            "external" => Some(ExcitationMode::External),
            "pair" => Some(ExcitationMode::Pair),
            _ => None,
        }
    }

    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ExcitationMode::External => "external",
            ExcitationMode::Pair => "pair",
        }
    }
}

/// Time step choice (MODEL.md Section 7).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TimeStep {
    /// Courant factor × the Gershgorin stability bound, rounded down to a whole number of
    /// steps per excitation period.
    Auto,
    /// A given step (s); refused if above the stability bound.
    Fixed(f64),
}

/// Friction law parameters used by the schemes (MODEL.md Section 6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrictionParams {
    /// The scheme.
    pub scheme: FrictionScheme,
    /// Coulomb μ for the `coulomb` scheme when the wellbore gives no cased/open factors.
    pub coulomb_mu: f64,
    /// Dieterich–Ruina parameters.
    #[serde(skip)]
    pub dieterich_ruina: DieterichRuina,
    /// Dahl parameters.
    #[serde(skip)]
    pub dahl: Dahl,
    /// Empirical law parameters.
    #[serde(skip)]
    pub empirical: Empirical,
    /// Which reading of the lab table `empirical` comes from.
    pub empirical_reading: EmpiricalReading,
}

impl FrictionParams {
    /// The sliding coefficient μs at the sliding velocity `vs` (m/s), dimensionless (MODEL.md
    /// Section 6): the D-R steady state at vs for the D-R based schemes, the Coulomb μ for
    /// `coulomb`. The statics use it, and the node capacities of the dynamics carry it.
    pub fn sliding_mu(&self, sliding_velocity_m_per_s: f64) -> f64 {
        match self.scheme {
            FrictionScheme::Coulomb => self.coulomb_mu,
            _ => self.dieterich_ruina.mu(sliding_velocity_m_per_s),
        }
    }
}

/// Solver settings (MODEL.md Sections 5, 7, 8).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DynamicsSettings {
    /// Target element length h (m).
    pub element_length_m: f64,
    /// Time step.
    pub time_step: TimeStep,
    /// Courant factor for `TimeStep::Auto` (0 < c ≤ 1).
    pub courant: f64,
    /// Full-run simulated time (s).
    pub duration_s: f64,
    /// Full-run averaging window at the end of the run (s).
    pub averaging_s: f64,
    /// Mass-proportional damping α (1/s).
    pub damping_alpha_per_s: f64,
    /// Bit boundary.
    pub bit: BitMode,
    /// Bit–rock spring kb (N/m).
    pub bit_stiffness_n_per_m: f64,
    /// Bit–rock dashpot cb (N·s/m).
    pub bit_damping_n_s_per_m: f64,
    /// Reduced run (inside the optimizer): settle time (s); `None` = the default for the
    /// scheme and bit mode (see [`crate::dynamics::ReducedRun`]).
    pub reduced_settle_s: Option<f64>,
    /// Reduced run: averaging window (s); `None` = the default for the scheme and bit mode.
    pub reduced_averaging_s: Option<f64>,
}
