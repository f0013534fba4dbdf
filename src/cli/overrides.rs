//! Command-line overrides of a scenario's model settings, shared by `simulate`, `optimize`,
//! `plan`, `modes` and `compare`; `--statics` also by `static`, `sweep`, `validate` and
//! `calibrate friction-factor`.

use super::common::usage;
use anyhow::Result;
use clap::Args;
use hotadvisor::dynamics::{BitMode, ExcitationMode, FrictionScheme, TimeStep};
use hotadvisor::limits::{DAHL_DELTA0_MM, ELEMENT_LENGTH_M, TIME_STEP_S};
use hotadvisor::scenario::{Origin, Scenario};
use hotadvisor::statics::StaticsModel;
use hotadvisor::units::{parse_quantity, Dimension, UnitSystem};

/// `--statics soft|stiff`: the static model (MODEL.md Section 4.2) of every command that
/// builds a static state.
#[derive(Debug, Clone, Args)]
pub struct StaticsFlag {
    /// Static model: soft (the soft string, a cable on the hole's path) or stiff (with each
    /// section's bending stiffness EI, MODEL.md 4.2) [default: the scenario's
    /// `statics.model`, soft].
    #[arg(long, value_name = "soft|stiff")]
    pub statics: Option<String>,
}

impl StaticsFlag {
    /// Apply to a scenario.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<()> {
        if let Some(word) = &self.statics {
            scenario.statics_model = StaticsModel::CHOICES
                .iter()
                .find(|(w, _)| word.trim().eq_ignore_ascii_case(w))
                .map(|&(_, m)| m)
                .ok_or_else(|| {
                    usage(
                        "--statics",
                        format!("expected soft or stiff, found `{word}`"),
                    )
                })?;
        }
        Ok(())
    }
}

/// `--element-length`: the target element length h (MODEL.md Section 3), shared by the model
/// overrides and `static` (whose stiff string asks for it where the mesh is coarse).
#[derive(Debug, Clone, Args)]
pub struct ElementLengthFlag {
    /// Target element length h (m; the `help` text gives the range).
    #[arg(
        long,
        value_name = "LENGTH",
        allow_hyphen_values = true,
        help = ELEMENT_LENGTH_M.help_for_key(
            "Target element length h: m or with a unit (e.g. 5, 16ft)",
            "dynamics.element_length"
        )
    )]
    pub element_length: Option<String>,
}

impl ElementLengthFlag {
    /// Apply to a scenario.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<()> {
        if let Some(h) = &self.element_length {
            let h = parse_quantity(h, Dimension::Length, UnitSystem::Si)
                .map_err(|e| usage("--element-length", e))?;
            scenario.dynamics.element_length_m = ELEMENT_LENGTH_M
                .check(h)
                .map_err(|e| usage("--element-length", e))?;
        }
        Ok(())
    }
}

/// Model overrides (each replaces the scenario's value).
#[derive(Debug, Clone, Args)]
pub struct ModelOverrides {
    #[command(flatten)]
    pub statics: StaticsFlag,
    /// Friction scheme: coulomb, dr, dahl, dr+dahl, dr+empirical [default: the scenario's
    /// `friction.scheme`, dr+dahl].
    #[arg(long, value_name = "SCHEME")]
    pub scheme: Option<String>,
    /// Bit boundary: rock (spring-dashpot, WOB fluctuates) or force (constant WOB)
    /// [default: the scenario's `dynamics.bit`, rock].
    #[arg(long, value_name = "MODE")]
    pub bit: Option<String>,
    /// HOT excitation: external (force on the tool's upper node) or pair (equal and opposite on
    /// both ends) [default: the scenario's `hot.excitation`, external].
    #[arg(long, value_name = "MODE")]
    pub excitation: Option<String>,
    #[command(flatten)]
    pub element_length: ElementLengthFlag,
    /// Time step: auto (Courant factor × stability bound) or seconds, e.g. 1e-4 or 0.1ms
    /// [default: the scenario's `dynamics.dt`, auto].
    #[arg(long, value_name = "S|auto", allow_hyphen_values = true)]
    pub dt: Option<String>,
    /// Dahl pre-sliding distance δ0 in mm (the `help` text gives the range).
    #[arg(
        long,
        value_name = "MM",
        allow_negative_numbers = true,
        help = DAHL_DELTA0_MM
            .help_for_key("Dahl pre-sliding distance δ0 in mm", "friction.dahl.delta0_mm")
    )]
    pub delta0_mm: Option<f64>,
}

impl ModelOverrides {
    /// Apply to a scenario.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<()> {
        self.statics.apply(scenario)?;
        if let Some(s) = &self.scheme {
            scenario.friction.scheme = FrictionScheme::parse(s).ok_or_else(|| {
                usage(
                    "--scheme",
                    format!("expected one of {}, found `{s}`", FrictionScheme::NAMES),
                )
            })?;
        }
        if let Some(b) = &self.bit {
            scenario.dynamics.bit = BitMode::parse(b)
                .ok_or_else(|| usage("--bit", format!("expected rock or force, found `{b}`")))?;
        }
        if let Some(e) = &self.excitation {
            scenario.hot.excitation = ExcitationMode::parse(e).ok_or_else(|| {
                usage(
                    "--excitation",
                    format!("expected external or pair, found `{e}`"),
                )
            })?;
        }
        self.element_length.apply(scenario)?;
        if let Some(dt) = &self.dt {
            scenario.dynamics.time_step = if dt.trim().eq_ignore_ascii_case("auto") {
                TimeStep::Auto
            } else {
                let v = parse_quantity(dt, Dimension::Time, UnitSystem::Si)
                    .map_err(|e| usage("--dt", format!("{e} (or `auto`)")))?;
                TimeStep::Fixed(
                    TIME_STEP_S
                        .check(v)
                        .map_err(|e| usage("--dt", format!("{e} (or `auto`)")))?,
                )
            };
            scenario.time_step_origin = Origin::Flag {
                flag: "--dt",
                value: dt.trim().to_string(),
            };
        }
        if let Some(d) = self.delta0_mm {
            scenario.friction.dahl.presliding_distance_m = DAHL_DELTA0_MM
                .check(d)
                .map_err(|e| usage("--delta0-mm", e))?
                * 1e-3;
        }
        Ok(())
    }
}

/// Parse a value of a HOT setting (`amplitude`: `20kN`, `4.5klbf`, `20000` N; `frequency`:
/// `16`, `16 Hz`; `placement`: `400`, `1300ft`), inside its limit
/// ([`hotadvisor::scenario::SETTING_VALUES`]).
pub fn setting_value(flag: &str, name: &str, text: &str) -> Result<f64> {
    let (dimension, limit) = hotadvisor::scenario::setting_value(name)
        .ok_or_else(|| usage(flag, format!("`{name}` is not a value of a HOT setting")))?;
    let v = parse_quantity(text, dimension, UnitSystem::Si).map_err(|e| usage(flag, e))?;
    limit
        .check_shown(v, &format!("`{}`", text.trim()))
        .map_err(|e| usage(flag, e))
}

/// Parse a length like `400`, `400m` or `1300ft` (m).
pub fn length(flag: &str, text: &str) -> Result<f64> {
    parse_quantity(text, Dimension::Length, UnitSystem::Si).map_err(|e| usage(flag, e))
}
