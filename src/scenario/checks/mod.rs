//! From the file as written ([`super::file`]) to the validated, SI [`Scenario`]: every value
//! converted to SI and checked, every error naming the file, line and key.
//!
//! - `ctx`: [`Ctx`], the file's context and the checks of one value.
//! - `well_tables`: survey, friction, wellbore.
//! - `string_tables`: string sections, operation, the string's time window.
//! - `run_tables`: dynamics, optimize.

mod ctx;
mod hot;
mod hot_tool;
mod hydraulic_string;
mod hydraulics;
mod plan;
mod run_tables;
mod string_tables;
mod tortuosity;
mod unknowns;
mod well_tables;

use ctx::shown;
pub(super) use ctx::{Ctx, Sign};
use run_tables::{dynamics_of, optimize_of};
use string_tables::{operation_of, sections_of};
use well_tables::{friction_of, survey_of, wellbore_of};

use super::defaults::*;
use super::error::{Location, ScenarioError};
use super::file::{self, Quantity, ScenarioFile};
use super::locate::line_of;
use super::model::*;
use super::Origin;
use crate::dynamics::{
    BitMode, DynamicsSettings, ExcitationMode, FrictionParams, FrictionScheme, TimeStep,
};
use crate::friction::{Dahl, DieterichRuina, Empirical, EmpiricalReading};
use crate::limits::{
    ValueLimit, AVERAGING_S, BLOCK_WEIGHT_N, DAHL_DELTA0_MM, DURATION_S, ELEMENT_LENGTH_M,
    FREQUENCY_HZ, HOT_AMPLITUDE_N, HOT_PLACEMENT_M, OPTIMIZER_BUDGET, RECOMMENDATIONS, SETTLE_S,
    TIME_STEP_S,
};
use crate::statics::StaticsModel;
use crate::string::{Section, SectionKind};
use crate::survey::{self, LengthUnit, Station, Survey};
use crate::units::number_text as number;
use crate::units::{self, Dimension, UnitSystem};
use crate::wellbore::{Casing, Wellbore};
use sha2::{Digest, Sha256};
use std::path::Path;

pub(super) type Result<T> = std::result::Result<T, ScenarioError>;

/// Deepest bit and longest section accepted (m): beyond any well drilled (about 15 km), and it
/// bounds the mesh size (a hostile 1e300 m would never finish).
const MAX_MD_M: f64 = 25_000.0;

/// Young's moduli accepted (Pa): from soft composites to tungsten carbide.
const YOUNGS_MODULUS_RANGE_PA: (f64, f64) = (1e9, 1e12);

/// Pipe material densities accepted (kg/m³): from composites to tungsten.
const STEEL_DENSITY_RANGE_KG_PER_M3: (f64, f64) = (1000.0, 25_000.0);

/// The words of an excitation mode.
pub(super) const EXCITATIONS: [(&str, ExcitationMode); 2] = [
    ("external", ExcitationMode::External),
    ("pair", ExcitationMode::Pair),
];

/// The words of a reading of the empirical law's lab velocities (MODEL.md Section 12).
const READINGS: [(&str, EmpiricalReading); 2] = [
    ("as-printed", EmpiricalReading::AsPrinted),
    ("scaled", EmpiricalReading::Scaled),
];

/// Parse scenario text as the file format (unknown keys and TOML syntax refused).
pub(super) fn parse(text: &str, path: &Path) -> Result<ScenarioFile> {
    toml::from_str(text).map_err(|e| syntax_error(e, text, path))
}

/// Validate a parsed file (the base case, or a `[[variant]]` merged into it); its variants
/// are left empty.
pub(super) fn from_raw(raw: &ScenarioFile, text: &str, path: &Path) -> Result<Scenario> {
    let ctx = Ctx {
        file: path,
        text,
        units: raw.units,
    };
    let name = name_of(&ctx, raw, path)?;
    let survey = survey_of(&ctx, &raw.survey)?;
    let friction = friction_of(&ctx, &raw.friction)?;
    let wellbore = wellbore_of(&ctx, &raw.wellbore, friction.coulomb_mu)?;
    let rotating_friction_factor = rotating_friction_factor_of(&ctx, raw)?;
    let fluid = fluid_of(&ctx, raw)?;
    let (mut sections, rest_index) = sections_of(&ctx, &raw.string, fluid.mud_density_kg_per_m3)?;
    let operation = operation_of(
        &ctx,
        &raw.operation,
        &mut sections,
        rest_index,
        &survey,
        friction.scheme,
    )?;
    let hot = hot::hot_of(&ctx, &raw.hot, &mut sections)?;
    let dynamics = dynamics_of(&ctx, &raw.dynamics)?;
    let tortuosity = tortuosity::tortuosity_of(
        &ctx,
        raw.survey.tortuosity.as_ref(),
        &survey,
        raw.survey.csv.is_some(),
        dynamics.element_length_m,
    )?;
    let optimize = optimize_of(
        &ctx,
        &raw.optimize,
        length_without_tools_m(&sections),
        friction.scheme,
    )?;
    let (buckling, statics_model) = statics_choices_of(&ctx, raw)?;
    let vertical_section_azimuth_rad = vertical_section_azimuth_of(&ctx, raw)?;
    let survey = std::sync::Arc::new(survey);
    let scenario = Scenario {
        name,
        description: raw.description.clone().unwrap_or_default(),
        file: Some(path.to_path_buf()),
        survey_file: survey_file_of(raw, path),
        sha256: format!("{:x}", Sha256::digest(text.as_bytes())),
        units: raw.units,
        display_units: raw.units,
        survey: survey.clone(),
        survey_as_given: survey,
        tortuosity: None,
        vertical_section_azimuth_rad,
        wellbore,
        sections,
        fluid,
        operation,
        hot,
        friction,
        dynamics,
        time_step_origin: time_step_origin(dynamics.time_step, text, path),
        optimize,
        buckling,
        statics_model,
        rotating_friction_factor,
        plan: plan::plan_of(&ctx, &raw.plan)?,
        hydraulics: hydraulics::hydraulics_of(&ctx, raw, fluid.mud_density_kg_per_m3)?,
        variants: Vec::new(),
    };
    match tortuosity {
        None => Ok(scenario),
        Some(t) => scenario
            .with_tortuosity(Some(t))
            .map_err(|m| ctx.err("survey.tortuosity", m)),
    }
}

/// `[fluid]`: the mud density (kg/m³), not negative.
fn fluid_of(ctx: &Ctx, raw: &ScenarioFile) -> Result<Fluid> {
    Ok(Fluid {
        mud_density_kg_per_m3: ctx.signed(
            Sign::NonNegative,
            "fluid.mud_density",
            &raw.fluid.mud_density,
            Dimension::Density,
            "mud density",
        )?,
    })
}

/// The string's length without its HOT sections (m): the farthest a tool can sit from the bit.
fn length_without_tools_m(sections: &[Section]) -> f64 {
    let string_length: f64 = sections.iter().map(|s| s.length_m).sum();
    let hot_length: f64 = sections
        .iter()
        .filter(|s| s.kind == SectionKind::Hot)
        .map(|s| s.length_m)
        .sum();
    string_length - hot_length
}

/// `buckling` (default `check`) and `statics.model` (default soft string).
fn statics_choices_of(ctx: &Ctx, raw: &ScenarioFile) -> Result<(BucklingMode, StaticsModel)> {
    let buckling = ctx.choice(
        "buckling",
        raw.buckling.as_deref(),
        &[
            ("check", BucklingMode::Check),
            ("contact", BucklingMode::Contact),
        ],
        BucklingMode::Check,
    )?;
    let statics_model = ctx.choice(
        "statics.model",
        raw.statics.model.as_deref(),
        &StaticsModel::CHOICES,
        StaticsModel::Soft,
    )?;
    Ok((buckling, statics_model))
}

/// `survey.csv` resolved against the scenario file's folder, where given.
fn survey_file_of(raw: &ScenarioFile, path: &Path) -> Option<std::path::PathBuf> {
    raw.survey
        .csv
        .as_ref()
        .map(|csv| path.parent().unwrap_or_else(|| Path::new(".")).join(csv))
}

/// `name`: the scenario's name, which names its report folder (the file's stem unless given).
fn name_of(ctx: &Ctx, raw: &ScenarioFile, path: &Path) -> Result<String> {
    match &raw.name {
        Some(n) if !n.trim().is_empty() && n.chars().all(|c| c.is_alphanumeric() || "-_.".contains(c)) => Ok(n.clone()),
        Some(n) => Err(ctx.err("name", format!("the name names the report folder: use letters, digits, `-`, `_` or `.`, found `{n}`"))),
        None => Ok(path.file_stem().map_or("scenario".into(), |s| s.to_string_lossy().into_owned())),
    }
}

/// `friction.rotating_friction_factor`, where given.
fn rotating_friction_factor_of(ctx: &Ctx, raw: &ScenarioFile) -> Result<Option<f64>> {
    match raw.friction.rotating_friction_factor {
        Some(mu) => Ok(Some(ctx.limited(
            "friction.rotating_friction_factor",
            Some(mu),
            &FRICTION_FACTOR,
        )?)),
        None => Ok(None),
    }
}

/// `survey.vertical_section_azimuth_deg` (rad), where given.
fn vertical_section_azimuth_of(ctx: &Ctx, raw: &ScenarioFile) -> Result<Option<f64>> {
    match raw.survey.vertical_section_azimuth_deg {
        Some(a) if a.is_finite() => Ok(Some(a.to_radians())),
        Some(a) => Err(ctx.err(
            "survey.vertical_section_azimuth_deg",
            format!("expected degrees, found {a}"),
        )),
        None => Ok(None),
    }
}

/// Where the time step comes from: the default, or the file's `dynamics.dt` line.
fn time_step_origin(time_step: TimeStep, text: &str, path: &Path) -> Origin {
    match time_step {
        TimeStep::Auto => Origin::Default,
        TimeStep::Fixed(_) => Origin::File {
            location: Location {
                file: path.to_path_buf(),
                line: line_of(text, "dynamics.dt"),
                column: None,
            },
            key: "dynamics.dt",
        },
    }
}

/// A TOML syntax, unknown-key or type error with its line and column.
fn syntax_error(e: toml::de::Error, text: &str, path: &Path) -> ScenarioError {
    let (line, column) = match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            (Some(line), Some(column))
        }
        None => (None, None),
    };
    let mut message = e.message().trim().to_string();
    if message.starts_with("unknown field") {
        message.push_str(" (check the spelling; see docs/scenario-format.md)");
    }
    if message.contains("untagged enum Quantity") {
        message = "expected a number or a string with a unit, e.g. 80000 or \"80 kN\"".to_string();
    }
    let value_error = [
        "invalid type",
        "expected a number",
        "invalid floating-point",
        "number too large",
        "invalid integer",
    ];
    if let (Some(line), true) = (line, value_error.iter().any(|m| message.starts_with(m))) {
        if let Some(key) = text
            .lines()
            .nth(line - 1)
            .and_then(|l| l.split_once('='))
            .map(|(k, _)| k.trim())
            .filter(|k| !k.is_empty())
        {
            message = format!("key `{key}`: {message}");
        }
    }
    ScenarioError::Syntax {
        location: Location {
            file: path.to_path_buf(),
            line,
            column,
        },
        message,
    }
}
